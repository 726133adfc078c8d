"""Writing a full vehicle back as a vehicle file (TOML with units) that loads to an equal vehicle.

Every value is written in SI with its unit (``"1757.52 kg"``) and the shortest decimal that reads
back to the same float (``repr``), so ``full_vehicle_from_dict(tomllib.loads(text))`` equals the
vehicle written. Both axles are written out in full (no ``same_as``), with their handling
data (tire forces; ``[steering]``, ``[longitudinal]``, ``[aero]``) where the vehicle has it.
"""
from __future__ import annotations

import json
import math
import os
import re
from pathlib import Path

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


def _template_lines():
    from .fullcar import default_full_vehicle_text

    return default_full_vehicle_text().splitlines()


def _template_comments(table):
    """The comment lines right above the ``[table]`` header in the packaged default full vehicle
    file (the template ``rollplane init --model full`` writes): the one source of the handling
    tables' explanations, written also above the tables of ``init --from-half``."""
    lines = _template_lines()
    end = next(i for i, line in enumerate(lines) if line.split("#")[0].strip() == f"[{table}]")
    start = end
    while start > 0 and lines[start - 1].lstrip().startswith("#"):
        start -= 1
    return lines[start:end]


def _template_commented_table(table):
    """The packaged template's commented-out ``# [table]`` block (an optional table it shows as
    comments to fill in), with the comments around it."""
    lines = _template_lines()
    middle = next(i for i, line in enumerate(lines) if line.strip() == f"# [{table}]")
    start, end = middle, middle + 1
    while start > 0 and lines[start - 1].lstrip().startswith("#"):
        start -= 1
    while end < len(lines) and lines[end].lstrip().startswith("#"):
        end += 1
    return lines[start:end]


def _template_key_commented(key):
    """The packaged template's ``key = ...`` line with its continued comment, commented out (an
    optional key to fill in)."""
    lines = _template_lines()
    start = next(i for i, line in enumerate(lines) if line.startswith(f"{key} = "))
    end = start + 1
    while end < len(lines) and lines[end].startswith(" ") and lines[end].lstrip().startswith("#"):
        end += 1
    return ["# " + lines[start].replace("  #", "#", 1), *lines[start + 1:end]]


def _tire_forces_lines(data, table, relative_to, explain=False):
    """The ``[...tire_forces]`` table (HANDLING.md 2), with the template's explanation above it
    when ``explain``."""
    from .handling import SIGMA_Y_RULE

    sigma = json.dumps(SIGMA_Y_RULE) if data.sigma_y is None else _q(data.sigma_y, "m")
    lines = (["", *_template_comments("axles.front.tire_forces"), f"[{table}]"] if explain
             else [f"\n[{table}]"])
    lines.append(f"model = {json.dumps(data.model)}")
    if data.model == "linear":
        lines += [_kv(f"C_alpha = {_q(data.C_alpha, 'N/rad')}", "cornering stiffness per tire"),
                  _kv(f"C_gamma = {_q(data.C_gamma, 'N/rad')}", "camber stiffness per tire"),
                  _kv(f"mu = {_number(data.mu)}", "friction coefficient"),
                  _kv(f"sigma_y = {sigma}", "relaxation length"),
                  _kv(f"load_sensitive = {'true' if data.load_sensitive else 'false'}",
                      "stiffnesses proportional to F_z")]
    else:
        if data.packaged is not None:
            file = data.packaged
        elif relative_to is not None:
            file = Path(os.path.relpath(data.file, relative_to)).as_posix()
        else:
            file = str(data.file)
        lines += [_kv(f"file = {json.dumps(file)}", "tire property file (.tir)"),
                  _kv(f"sigma_y = {sigma}", "relaxation length")]
        if data.scaling:
            lines += [f"\n[{table}.scaling]"] + [f"{key} = {_number(value)}"
                                                 for key, value in data.scaling]
    return lines


def _handling_lines(vehicle, explain=False):
    """``[steering]``, ``[longitudinal]`` and ``[aero]`` where the vehicle has them; ``explain``:
    each with the template's comments above it, and a vehicle without ``[aero]`` the
    template's commented-out table to fill in."""
    def head(table):
        return ["", *_template_comments(table), f"[{table}]"] if explain else [f"\n[{table}]"]

    lines = []
    steering = vehicle.steering
    if steering is not None:
        lines += [*head("steering"),
                  _kv(f"ratio = {_number(steering.ratio)}", "i_s"),
                  _kv(f"ackermann = {_number(steering.ackermann)}", "Ackermann fraction"),
                  _kv(f"bump_steer_front = {_q(steering.bump_steer_front, 'rad/m')}",
                      "toe-in per metre of bump"),
                  _kv(f"bump_steer_rear = {_q(steering.bump_steer_rear, 'rad/m')}",
                      "toe-in per metre of bump"),
                  _kv(f"roll_steer_front = {_number(steering.roll_steer_front)}", "rad/rad"),
                  _kv(f"roll_steer_rear = {_number(steering.roll_steer_rear)}", "rad/rad")]
    longitudinal = vehicle.longitudinal
    if longitudinal is not None:
        lines += [*head("longitudinal"),
                  _kv(f"brake_balance_front = {_number(longitudinal.brake_balance_front)}",
                      "front share of braking"),
                  f"driven_axle = {json.dumps(longitudinal.driven_axle)}"]
    aero = vehicle.aero
    if aero is None and explain and steering is not None:
        lines += ["", *_template_commented_table("aero")]
    if aero is not None:
        lines += ["\n[aero]",
                  _kv(f"drag_area = {_q(aero.drag_area, 'm^2')}", "C_d A"),
                  _kv(f"lift_area_front = {_q(aero.lift_area_front, 'm^2')}", "C_l A, front"),
                  _kv(f"lift_area_rear = {_q(aero.lift_area_rear, 'm^2')}", "C_l A, rear"),
                  _kv(f"air_density = {_q(aero.air_density, 'kg/m^3')}", "rho")]
        if aero.drag_height is not None:
            lines.append(_kv(f"drag_height = {_q(aero.drag_height, 'm')}",
                             "where the drag acts, above the ground"))
    return lines


def _axle_lines(axle, relative_to=None, explain=False):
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
    if axle.tire_forces is not None:
        lines += _tire_forces_lines(axle.tire_forces, f"{prefix}.tire_forces", relative_to,
                                    explain)
    return lines


def full_vehicle_to_toml(vehicle, header=None, relative_to=None, explain=False):
    """A :class:`~rollplane.vehicle.FullVehicle` as vehicle-file text (SI values with units).

    Parameters
    ----------
    vehicle : FullVehicle
    header : str, optional
        Comment lines for the top of the file (without ``#``).
    relative_to : str or Path, optional
        The folder the file will be written to: a Magic Formula tire file is then written
        relative to it (default: its absolute path; a packaged tire by its name).
    explain : bool
        Write above the handling tables the packaged default full vehicle file's explanations
        (the template of ``rollplane init --model full``: the keys, their units, the sources of
        its values), and, without ``[aero]``, its commented-out ``[aero]`` table to fill in.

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
              *([_kv(f"width = {_q(vehicle.width, 'm')}", "overall width")]
                if vehicle.width is not None else
                _template_key_commented("width") if explain and vehicle.steering is not None
                else []),
              "\n[sprung]",
              _kv(f"mass = {_q(sprung.mass, 'kg')}", "m_s"),
              _kv(f"roll_inertia = {_q(sprung.roll_inertia, 'kg m^2')}", "I_x about the CG"),
              _kv(f"pitch_inertia = {_q(sprung.pitch_inertia, 'kg m^2')}", "I_y about the CG"),
              _kv(f"cg = {_pt(sprung.cg)}", "G0 [y, z] m"),
              _kv(f"x_to_front_axle = {_q(sprung.a, 'm')}", "a"),
              _kv(f"x_to_rear_axle = {_q(sprung.b, 'm')}", "b")]
    if sprung.yaw_inertia is not None:
        lines.append(_kv(f"yaw_inertia = {_q(sprung.yaw_inertia, 'kg m^2')}", "I_z about the CG"))
    if sprung.roll_yaw_product != 0.0 or sprung.yaw_inertia is not None:
        lines.append(_kv(f"roll_yaw_product = {_q(sprung.roll_yaw_product, 'kg m^2')}", "I_xz"))
    for axle in vehicle.axles:
        lines += _axle_lines(axle, relative_to, explain and axle.name == "front")
    lines += _handling_lines(vehicle, explain)
    return "\n".join(lines) + "\n"
