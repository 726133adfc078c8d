"""Writing a full vehicle back as a vehicle file (TOML with units) that loads to an equal vehicle.

Every value is written in SI with its unit (``"1757.52 kg"``) and the shortest decimal that reads
back to the same float (``repr``), so ``full_vehicle_from_dict(tomllib.loads(text))`` equals the
vehicle written. Both axles are written out in full (no ``same_as``).
"""
from __future__ import annotations

import json
import math
import re

from .halfcar import HardPoints

_BARE_KEY = re.compile(r"^[A-Za-z0-9_-]+$")


def _key(name):
    return name if _BARE_KEY.match(name) else json.dumps(name)


def _number(value):
    value = float(value)
    if not math.isfinite(value):
        raise ValueError(f"cannot write the non-finite value {value!r}")
    return repr(value)


def _q(value, unit):
    """A ``"number unit"`` string in SI."""
    return json.dumps(f"{_number(value)} {unit}")


def _kv(assignment, comment):
    """``key = value`` with its comment in the column of the packaged files."""
    return f"{assignment:<38s} # {comment}"


def _pt(point):
    return f"[{_number(point[0])}, {_number(point[1])}]"


def _damper_lines(damper, critical_damping):
    """The keys of one ``[...dampers.NAME]`` table (a bilinear damper built with another C_crit
    than the axle's is written as its table, so it reads back to the same curve)."""
    parameters = damper.parameters
    if damper.kind == "linear":
        return ['type = "linear"', f"coefficient = {_q(parameters['coefficient'], 'N s/m')}"]
    if damper.kind == "bilinear" and math.isclose(parameters["C_c"],
                                                  parameters["zeta_c"] * critical_damping,
                                                  rel_tol=1e-12, abs_tol=0.0):
        return ['type = "bilinear"', f"zeta_c = {_number(parameters['zeta_c'])}",
                f"rho = {_number(parameters['rho'])}"]
    if damper.kind == "multistage":
        return ['type = "multistage"'] + [
            f"{key} = {_q(parameters[key], 'm/s' if key.endswith('knee') else 'N s/m')}"
            for key in ("compression_low", "compression_knee", "compression_high", "rebound_low",
                        "rebound_knee", "rebound_high")]
    return ['type = "tabulated"',
            "velocity = [" + ", ".join(_number(v) for v in damper.velocity) + "]   # m/s",
            "force = [" + ", ".join(_number(f) for f in damper.force) + "]   # N"]


def _corner_lines(corner, table):
    lines = [f"\n[{table}]",
             _kv(f"unsprung_mass = {_q(corner.unsprung_mass, 'kg')}", "m_u"),
             _kv(f"unsprung_roll_inertia = {_q(corner.unsprung_roll_inertia, 'kg m^2')}", "I_ux"),
             _kv(f"spring_rate = {_q(corner.spring_rate, 'N/m')}", "K_s")]
    if corner.damper is not None:
        lines.append(f"damper = {json.dumps(corner.damper)}")
    if corner.bump_stop_clearance is not None:
        lines.append(f"bump_stop_clearance = {_q(corner.bump_stop_clearance, 'm')}")
    tire = corner.tire
    lines += [f"\n[{table}.tire]",
              _kv(f"vertical_stiffness = {_q(tire.vertical_stiffness, 'N/m')}", "K_t"),
              _kv(f"vertical_damping = {_q(tire.vertical_damping, 'N s/m')}", "C_t"),
              _kv(f"lateral_stiffness = {_q(tire.lateral_stiffness, 'N/m')}", "K_tl"),
              _kv(f"radius = {_q(tire.radius, 'm')}", "R"),
              f"\n[{table}.hard_points]   # [y, z] m at design"]
    hp = corner.hard_points
    lines += [f"{name} = {_pt(getattr(hp, name))}" for name in HardPoints.POINTS]
    lines += [f"strut_lower_mount_ratio = {_number(hp.strut_lower_mount_ratio)}",
              f"arb_link_ratio = {_number(hp.arb_link_ratio)}"]
    return lines


def _axle_lines(axle):
    prefix = f"axles.{axle.name}"
    lines = [f"\n[{prefix}]   # station x = {axle.x:g} m from the CG",
             _kv(f"critical_damping = {_q(axle.critical_damping, 'N s/m')}", "C_crit of this axle"),
             f"damper = {json.dumps(axle.damper)}"]
    if axle.roll_centre_override is not None:
        lines.append(_kv(f"roll_centre = {_pt(axle.roll_centre_override)}", "[y, z] m"))
    arb = axle.anti_roll_bar
    lines += [f"\n[{prefix}.anti_roll_bar]",
              _kv(f"stiffness = {_q(arb.stiffness, 'N m/rad')}", "K_tb"),
              _kv(f"lever_length = {_q(arb.lever_length, 'm')}", "L_T")]
    lines += _corner_lines(axle.right, f"{prefix}.corners.right")
    if axle.left != axle.right.mirrored():
        lines += _corner_lines(axle.left, f"{prefix}.corners.left")
    for name, damper in axle.dampers.items():
        lines.append(f"\n[{prefix}.dampers.{_key(name)}]")
        lines += _damper_lines(damper, axle.critical_damping)
    return lines


def full_vehicle_to_toml(vehicle, header=None):
    """A :class:`~rollplane.vehicle.FullVehicle` as vehicle-file text (SI values with units).

    Parameters
    ----------
    vehicle : FullVehicle
    header : str, optional
        Comment lines for the top of the file (without ``#``).

    Returns
    -------
    str
        TOML that :func:`rollplane.vehicle.load_vehicle` reads back to an equal vehicle.
    """
    sprung = vehicle.sprung
    lines = [f"# {line}".rstrip() for line in (header or "").splitlines()]
    lines += ['model = "full"',
              f"name = {json.dumps(vehicle.name)}",
              _kv(f"gravity = {_q(vehicle.gravity, 'm/s^2')}", "g"),
              "\n[sprung]",
              _kv(f"mass = {_q(sprung.mass, 'kg')}", "m_s"),
              _kv(f"roll_inertia = {_q(sprung.roll_inertia, 'kg m^2')}", "I_x about the CG"),
              _kv(f"pitch_inertia = {_q(sprung.pitch_inertia, 'kg m^2')}", "I_y about the CG"),
              _kv(f"cg = {_pt(sprung.cg)}", "G0 [y, z] m"),
              _kv(f"x_to_front_axle = {_q(sprung.a, 'm')}", "a"),
              _kv(f"x_to_rear_axle = {_q(sprung.b, 'm')}", "b")]
    for axle in vehicle.axles:
        lines += _axle_lines(axle)
    return "\n".join(lines) + "\n"
