"""The default full vehicle with the handling data it had before issue 18's balance, for the tests
of runs that must spin out: the same linear tires front and rear (43 kN/rad, constant stiffness,
mu = 1), the rear axle driving. Neutral to oversteer at the limit (docs/handling.md, "Where the
default car fails"), so a hard step steer spins it; the default car now ploughs instead."""
from __future__ import annotations

import tomllib
from importlib import resources

import tomli_w

import rollplane


def oversteering_full_vehicle(folder):
    """The vehicle, written as a file into ``folder`` (a pathlib.Path) and loaded."""
    data = tomllib.loads(resources.files("rollplane.data").joinpath(
        "default_full_vehicle.toml").read_text())
    data["axles"]["front"]["tire_forces"].update(
        C_alpha="43000 N/rad", C_gamma="4300 N/rad", mu=1.0, load_sensitive=False)
    data["axles"]["rear"].pop("tire_forces")
    data["longitudinal"]["driven_axle"] = "rear"
    path = folder / "oversteering.toml"
    path.write_text(tomli_w.dumps(data))
    return rollplane.load_vehicle(path, model="full")
