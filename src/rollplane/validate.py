"""Validation study: rollplane's presets against an independent multibody engine (Exudyn).

For each case (bump, pothole, lateral step; the linear and an asymmetric damper; a speed at which
a wheel lifts off; for a full vehicle a bump at FR that the rear wheel meets later, a pothole at
FL, the lateral and the braking step: :data:`FULL_CASES`) the vehicle is run by the multibody
engine (:mod:`rollplane.multibody`) and by rollplane's ``exact`` and ``paper`` presets at a tight
tolerance; for every measure the largest difference on the common output samples is reported,
absolute and relative to the measure's range over the run in the multibody engine. The exact preset must agree to better than
:data:`TOLERANCE` of each range; the paper preset's difference shows what the linearization costs
(MODEL.md 5, presets). Where a wheel lifts off, the contact switch falls inside an integration
step; the study then also repeats the multibody run at coarser steps to show how the agreement
depends on the step there (docs/validation.md).

The study computes data (:class:`Validation`); figures come from :mod:`rollplane.plots.validate`
and :func:`write_validation` writes ``validation.json``, the figures and ``report.html``.
"""
from __future__ import annotations

import math
import time
from dataclasses import dataclass, field

import numpy as np

from .results import UNITS

ENGINES = ("exudyn",)
TOLERANCE = 1e-4                     # exact preset vs multibody, relative to each measure's range
REFERENCE_TOLERANCES = {"rtol": 1e-10, "atol": 1e-13}   # rollplane's side of the comparison
LIFTOFF_STEP = 2.5e-5                # [s] multibody step where a wheel lifts off
LIFTOFF_STEP_STUDY = (1e-4, 5e-5)    # [s] coarser steps repeated for a lift-off case
MEASURES = ("z_s", "z_s_ddot", "roll_deg", "roll_rate_deg_s", "z_uL", "z_uR", "camber_L_deg",
            "camber_R_deg", "y_uL", "y_uR", "s_L", "s_R", "dl_L", "dl_R", "f_damper_L",
            "f_damper_R", "theta_T", "F_tL", "F_tR")
# a measure whose range over a run is below this (in its unit) has not moved: its relative
# difference is not defined and it is left out of the worst case (e.g. roll under a symmetric
# input), its absolute difference is still reported
NO_MOTION = {"m": 1e-9, "m/s^2": 1e-6, "deg": 1e-7, "deg/s": 1e-6, "rad": 1e-9, "N": 1e-6,
             "m/s": 1e-9, "rad/s^2": 1e-6, "-": 1e-9}
# the full vehicle (FULLCAR.md 6): body, per corner, per axle
FULL_MEASURES = ("z_s", "z_s_ddot", "pitch_deg", "pitch_rate_deg_s", "theta_s_ddot", "roll_deg",
                 "roll_rate_deg_s") + tuple(
    f"{name}{c}{tail}" for name, tail in (("z_u", ""), ("camber_", "_deg"), ("y_u", ""),
                                          ("s_", ""), ("dl_", ""), ("f_damper_", ""),
                                          ("F_t", ""))
    for c in ("FL", "FR", "RL", "RR")) + ("z_front", "z_rear", "theta_T_front",
                                          "theta_T_rear", "llt")
MARKER_FILE = ".rollplane-validate"   # marks a folder this module may replace
ASYMMETRIC_DAMPER = {"damper": "bilinear", "zeta_c": 0.1, "rho": 5.0}   # the paper's damper (a)


@dataclass(frozen=True)
class Case:
    """One validation case: a name, the options of :func:`rollplane.simulate` and a text."""

    name: str
    options: dict
    description: str


DEFAULT_CASES = (
    Case("bump_linear", {"input": "bump", "speed": 3.0},
         "50 mm bump under the right wheel at 3 m/s, the vehicle's damper"),
    Case("bump_asymmetric", {"input": "bump", "speed": 3.0, **ASYMMETRIC_DAMPER},
         "50 mm bump at 3 m/s, bilinear damper zeta_c 0.1, rho 5"),
    Case("pothole_linear", {"input": "pothole", "speed": 3.0},
         "50 mm pothole under the right wheel at 3 m/s, the vehicle's damper"),
    Case("lateral_linear", {"input": "lateral"},
         "rounded step of lateral acceleration, 6 m/s^2, the vehicle's damper"),
    Case("lateral_asymmetric", {"input": "lateral", **ASYMMETRIC_DAMPER},
         "rounded step of lateral acceleration, 6 m/s^2, bilinear damper 0.1/5"),
    Case("pothole_liftoff", {"input": "pothole", "speed": 10.0, **ASYMMETRIC_DAMPER},
         "50 mm pothole at 10 m/s, bilinear damper 0.1/5: the right wheel lifts off"),
)
CASE_NAMES = tuple(case.name for case in DEFAULT_CASES)
FULL_CASES = (
    Case("bump_FR_linear", {"input": "bump", "wheel": "FR", "speed": 3.0},
         "50 mm bump under the front-right wheel at 3 m/s (the rear-right wheel meets it L/V "
         "= 0.9 s later), the vehicle's dampers"),
    Case("bump_FR_asymmetric", {"input": "bump", "wheel": "FR", "speed": 3.0,
                                **ASYMMETRIC_DAMPER},
         "50 mm bump under FR at 3 m/s (and RR 0.9 s later), bilinear dampers zeta_c 0.1, rho 5"),
    Case("pothole_FL_linear", {"input": "pothole", "wheel": "FL", "speed": 3.0},
         "50 mm pothole under the front-left wheel at 3 m/s (RL 0.9 s later), the vehicle's "
         "dampers"),
    Case("lateral_linear", {"input": "lateral"},
         "rounded step of lateral acceleration, 6 m/s^2, the vehicle's dampers"),
    Case("braking_linear", {"input": "braking"},
         "rounded step of braking, a_x = -6 m/s^2, the vehicle's dampers"),
    Case("braking_asymmetric", {"input": "braking", **ASYMMETRIC_DAMPER},
         "rounded step of braking, a_x = -6 m/s^2, bilinear dampers 0.1/5"),
    Case("pothole_FL_liftoff", {"input": "pothole", "wheel": "FL", "speed": 10.0,
                                **ASYMMETRIC_DAMPER},
         "50 mm pothole under FL at 10 m/s (RL 0.27 s later), bilinear dampers 0.1/5: both "
         "left wheels lift off"),
)
FULL_CASE_NAMES = tuple(case.name for case in FULL_CASES)
CASES = {"half": DEFAULT_CASES, "full": FULL_CASES}
MODEL_MEASURES = {"half": MEASURES, "full": FULL_MEASURES}


@dataclass(frozen=True)
class CaseResult:
    """The runs of one case and their differences.

    Attributes
    ----------
    case : Case
    multibody, exact, paper : SimulationResult
    table : list of dict
        One row per measure: ``measure``, ``unit``, ``range``, ``exact_abs_diff``,
        ``exact_rel_diff``, ``paper_abs_diff``, ``paper_rel_diff`` (relative: None if the measure
        did not move).
    lift_off : bool
        Whether a wheel left the ground in the multibody run.
    step : float
        Multibody step used [s].
    seconds : dict
        Wall time of each engine [s].
    step_study : list of dict
        For a lift-off case: ``step_s`` and the exact preset's worst relative difference at the
        coarser steps of :data:`LIFTOFF_STEP_STUDY` (and at ``step``).
    """

    case: Case
    multibody: object
    exact: object
    paper: object
    table: list
    lift_off: bool
    step: float
    seconds: dict
    step_study: list = field(default_factory=list)

    def worst(self, preset):
        """``(relative difference, measure)`` of the largest relative difference of a preset."""
        return worst_difference(self.table, preset)


def worst_difference(table, preset):
    """The largest ``<preset>_rel_diff`` of a table and its measure (``(0.0, None)`` if none)."""
    rows = [row for row in table if row[f"{preset}_rel_diff"] is not None]
    if not rows:
        return 0.0, None
    row = max(rows, key=lambda r: r[f"{preset}_rel_diff"])
    return row[f"{preset}_rel_diff"], row["measure"]


def difference_table(reference, results, measures=MEASURES):
    """Largest differences of each result against ``reference`` on the common samples.

    Parameters
    ----------
    reference : SimulationResult
        The multibody run (its ranges are the scale).
    results : dict of str to SimulationResult
        E.g. ``{"exact": ..., "paper": ...}``, on the same sample times.
    measures : sequence of str

    Returns
    -------
    list of dict
        One row per measure (see :class:`CaseResult`).
    """
    for label, result in results.items():
        if result.time.shape != reference.time.shape or not np.allclose(
                result.time, reference.time, rtol=0.0, atol=1e-9):
            raise ValueError(f"{label}: the runs do not share their output samples")
    rows = []
    for name in measures:
        ref = reference[name]
        span = float(np.ptp(ref))
        moved = span > NO_MOTION.get(UNITS[name], 0.0)
        row = {"measure": name, "unit": UNITS[name], "range": span}
        for label, result in results.items():
            difference = float(np.max(np.abs(result[name] - ref)))
            row[f"{label}_abs_diff"] = difference
            row[f"{label}_rel_diff"] = difference / span if moved else None
        rows.append(row)
    return rows


def run_case(vehicle, case, *, duration=3.0, step=None, step_study=True):
    """Run one case with the multibody engine and both presets and compare them.

    Parameters
    ----------
    vehicle : Vehicle
    case : Case
    duration : float
        Simulated time [s].
    step : float, optional
        Multibody step [s] (default: :data:`rollplane.multibody.DEFAULT_STEP`, and
        :data:`LIFTOFF_STEP` where a wheel lifts off).
    step_study : bool
        For a lift-off case, also run the coarser steps of :data:`LIFTOFF_STEP_STUDY`.

    Returns
    -------
    CaseResult
    """
    from .multibody import DEFAULT_STEP, simulate_multibody
    from .solve import simulate

    seconds = {}
    started = time.perf_counter()
    exact = simulate(vehicle, preset="exact", duration=duration, **REFERENCE_TOLERANCES,
                     **case.options).raise_for_status()
    seconds["exact"] = time.perf_counter() - started
    started = time.perf_counter()
    paper = simulate(vehicle, preset="paper", duration=duration, **REFERENCE_TOLERANCES,
                     **case.options).raise_for_status()
    seconds["paper"] = time.perf_counter() - started
    measures = MODEL_MEASURES[vehicle.model]
    lifts = _lifts_off(exact)
    chosen = step if step is not None else (LIFTOFF_STEP if lifts else DEFAULT_STEP)
    started = time.perf_counter()
    multibody = simulate_multibody(vehicle, duration=duration, step=chosen,
                                   **case.options).raise_for_status()
    seconds["multibody"] = time.perf_counter() - started
    table = difference_table(multibody, {"exact": exact, "paper": paper}, measures)
    lift_off = _lifts_off(multibody)
    study = []
    if lift_off and step_study:
        for coarse in LIFTOFF_STEP_STUDY:
            if coarse <= chosen:
                continue
            other = simulate_multibody(vehicle, duration=duration, step=coarse,
                                       **case.options).raise_for_status()
            worst = worst_difference(difference_table(other, {"exact": exact}, measures),
                                     "exact")
            study.append({"step_s": coarse, "exact_max_rel_diff": worst[0],
                          "worst_measure": worst[1]})
        worst = worst_difference(table, "exact")
        study.append({"step_s": chosen, "exact_max_rel_diff": worst[0], "worst_measure": worst[1]})
    return CaseResult(case, multibody, exact, paper, table, lift_off, chosen, seconds, study)


def _lifts_off(result):
    """Whether a wheel of the run left the ground (a ``contact_*`` column reached 0)."""
    return any(float(np.min(result[name])) == 0.0 for name in result.columns
               if name.startswith("contact_"))


@dataclass(frozen=True)
class Validation:
    """The result of :func:`validate`: the cases and the summary written to validation.json."""

    vehicle: object
    engine: str
    results: tuple
    summary: dict

    def to_pandas(self):
        """One row per case and measure (columns of :func:`difference_table` plus ``case``)."""
        import pandas as pd

        return pd.DataFrame([{"case": r.case.name, **row} for r in self.results for row in r.table])


def validate(vehicle=None, *, engine="exudyn", cases=None, duration=3.0, step=None,
             step_study=True, progress=False):
    """Run the validation study.

    Parameters
    ----------
    vehicle : Vehicle or FullVehicle, optional
        Default: the built-in half-car. A full vehicle runs the full-vehicle cases
        (:data:`FULL_CASES`, measures :data:`FULL_MEASURES`) with the multibody full vehicle.
    engine : {"exudyn"}
        The multibody engine.
    cases : sequence of str or Case, optional
        Case names of the vehicle's model (:data:`CASE_NAMES`, :data:`FULL_CASE_NAMES`) or
        :class:`Case` objects (default: all of that model's cases).
    duration : float
        Simulated time of every case [s].
    step : float, optional
        Multibody step [s] for every case (default: per case, see :func:`run_case`).
    step_study : bool
        Repeat lift-off cases at coarser steps.
    progress : bool
        Print one line per case to stderr.

    Returns
    -------
    Validation
    """
    from . import __version__
    from .multibody import import_exudyn
    from .vehicle import FullVehicle, Vehicle, load_vehicle

    if engine not in ENGINES:
        raise ValueError(f"engine must be one of {', '.join(ENGINES)}, got {engine!r}")
    if not (isinstance(duration, (int, float)) and math.isfinite(duration) and duration > 0):
        raise ValueError(f"duration must be a finite number of seconds > 0, got {duration!r}")
    vehicle = load_vehicle() if vehicle is None else vehicle
    if not isinstance(vehicle, (Vehicle, FullVehicle)):
        raise TypeError(f"vehicle must be a Vehicle or FullVehicle, got {type(vehicle).__name__}")
    selected = resolve_cases(cases, vehicle.model)
    exu = import_exudyn()
    results = []
    for case in selected:
        started = time.perf_counter()
        result = run_case(vehicle, case, duration=duration, step=step, step_study=step_study)
        results.append(result)
        if progress:
            import sys

            print(f"  {case.name}: exact {result.worst('exact')[0]:.2e}, paper "
                  f"{result.worst('paper')[0]:.2e} ({time.perf_counter() - started:.1f} s)",
                  file=sys.stderr)
    summary = _summary(vehicle, engine, results, duration, f"rollplane {__version__} validate",
                       exu.__version__)
    return Validation(vehicle, engine, tuple(results), summary)


def resolve_cases(cases, model="half"):
    """Case objects from the case names of a model (``"half"``: :data:`CASE_NAMES`, ``"full"``:
    :data:`FULL_CASE_NAMES`) or Case objects; unknown names raise."""
    if cases is None:
        return CASES[model]
    by_name = {case.name: case for case in CASES[model]}
    names = tuple(by_name)
    selected = []
    for case in cases:
        if isinstance(case, Case):
            selected.append(case)
        elif case in by_name:
            selected.append(by_name[case])
        else:
            raise ValueError(f"cases: unknown case {case!r} for the {model} model (one of "
                             f"{', '.join(names)})")
    if not selected:
        raise ValueError(f"cases: give at least one case ({', '.join(names)})")
    return tuple(selected)


def _summary(vehicle, engine, results, duration, generator, engine_version):
    cases = []
    for r in results:
        exact = r.worst("exact")
        paper = r.worst("paper")
        cases.append({
            "name": r.case.name, "description": r.case.description,
            "options": dict(r.case.options), "damper": r.multibody.metadata["damper"],
            "lift_off": r.lift_off, "multibody_step_s": r.step,
            "exact_max_rel_diff": exact[0], "exact_worst_measure": exact[1],
            "paper_max_rel_diff": paper[0], "paper_worst_measure": paper[1],
            "within_tolerance": exact[0] < TOLERANCE,
            "seconds": dict(r.seconds), "step_study": list(r.step_study),
            "measures": {row["measure"]: {k: v for k, v in row.items() if k != "measure"}
                         for row in r.table}})
    smooth = [c for c in cases if not c["lift_off"]]
    lifted = [c for c in cases if c["lift_off"]]
    return {
        "generator": generator, "vehicle": vehicle.name, "vehicle_source": vehicle.source,
        "model": vehicle.model, "engine": engine, "engine_version": engine_version,
        "duration_s": duration,
        "tolerance": TOLERANCE,
        "relative_to": "each measure's range (max - min) over the run in the multibody engine",
        "reference_tolerances": dict(REFERENCE_TOLERANCES),
        "exact_max_rel_diff": max((c["exact_max_rel_diff"] for c in cases), default=0.0),
        "paper_max_rel_diff": max((c["paper_max_rel_diff"] for c in cases), default=0.0),
        "exact_max_rel_diff_without_lift_off": max((c["exact_max_rel_diff"] for c in smooth),
                                                   default=None),
        "exact_max_rel_diff_lift_off": max((c["exact_max_rel_diff"] for c in lifted),
                                           default=None),
        "within_tolerance": all(c["within_tolerance"] for c in cases),
        "measures": list(MODEL_MEASURES[vehicle.model]),
        "cases": cases,
    }


# --- files -----------------------------------------------------------------------------------

def check_output_folder(out):
    """Refuse an output folder that is neither new, empty nor an earlier validation result."""
    from .outputs import check_output_folder as check

    check(out, MARKER_FILE, "validate")


def write_validation(validation, out):
    """Write ``validation.json``, the figures (PNG, SVG) and ``report.html`` into ``out``.

    Everything is built in a hidden folder next to ``out`` and swapped into place (the writer of
    ``rollplane reproduce``): ``out`` holds either the earlier result or the complete new one.

    Returns
    -------
    Path
        ``out``.
    """
    from .plots import save_figure
    from .plots import validate as figures
    from .results import write_atomic, write_json
    from .outputs import write_folder

    def write_files(folder):
        names = {}
        save_figure(figures.summary_figure(validation.summary), folder / "differences")
        for r in validation.results:
            save_figure(figures.overlay_figure(r), folder / f"{r.case.name}_overlay")
            save_figure(figures.difference_figure(r), folder / f"{r.case.name}_differences")
            names[r.case.name] = (f"{r.case.name}_overlay", f"{r.case.name}_differences")
        write_json(folder / "validation.json", validation.summary)
        frame = validation.to_pandas()
        write_atomic(folder / "differences.csv",
                     lambda handle: frame.to_csv(handle, index=False, float_format="%.6g"))
        _write_report(validation, folder, names)
        write_atomic(folder / MARKER_FILE,
                     lambda handle: handle.write(f"{validation.summary['generator']}\n"))

    return write_folder(out, write_files, MARKER_FILE, "validate")


_MODEL_TEXT = {
    "half": "The independent Exudyn multibody model: rigid chassis and spindles, the arms as "
            "distance constraints, struts, anti-roll bar and tires as force elements, the chassis "
            "guided in heave and roll; generalized-alpha, fixed step.",
    "full": "The independent Exudyn multibody full vehicle: one body free in heave, pitch and "
            "roll (no longitudinal motion, FULLCAR.md 1), each axle's linkage (rigid spindles, "
            "the arms as distance constraints, struts, anti-roll bar and tires as force "
            "elements) on a massless axle frame tied to the body (its roll centre heaves by "
            "z_s - x_a sin(theta_s) and rolls with it); braking as the couple -m_s a_x z_G; "
            "generalized-alpha, fixed step."}


def _write_report(validation, folder, names):
    import pandas as pd

    from . import report

    s = validation.summary
    overview = pd.DataFrame([{
        "case": c["name"], "damper": c["damper"], "lift-off": c["lift_off"],
        "step [s]": c["multibody_step_s"], "exact max rel. diff [-]": c["exact_max_rel_diff"],
        "exact worst measure": c["exact_worst_measure"],
        "paper max rel. diff [-]": c["paper_max_rel_diff"],
        "paper worst measure": c["paper_worst_measure"],
        "multibody time [s]": c["seconds"]["multibody"]} for c in s["cases"]])
    verdict = (f"Exact preset: worst difference {s['exact_max_rel_diff']:.2e} of a measure's "
               f"range over all cases (tolerance {s['tolerance']:.0e}); paper preset: "
               f"{s['paper_max_rel_diff']:.2e}.")
    if s["exact_max_rel_diff_lift_off"] is not None:
        verdict += (f" Without lift-off: {s['exact_max_rel_diff_without_lift_off']:.2e}; with "
                    f"lift-off: {s['exact_max_rel_diff_lift_off']:.2e} (the contact switch falls "
                    "inside a fixed step of the multibody integrator, see the step study).")
    sections = [
        report.Section("Summary", (
            report.Text(verdict),
            report.Text(_MODEL_TEXT[s.get("model", "half")] + " Every case is run by it and "
                        "by rollplane's exact and paper presets (rtol "
                        f"{REFERENCE_TOLERANCES['rtol']:g}). Differences are the largest over "
                        "the common 1 kHz samples, relative to each measure's range in the "
                        "multibody run."),
            report.Figure.from_file(folder / "differences.png",
                                    caption="Worst relative difference per case"),
            report.Table(overview, caption="Cases", digits=3)))]
    for r, c in zip(validation.results, s["cases"]):
        blocks = [report.Text(c["description"]),
                  report.Table(pd.DataFrame(r.table).rename(columns={
                      "range": "range", "exact_abs_diff": "exact abs. diff",
                      "exact_rel_diff": "exact rel. diff [-]", "paper_abs_diff": "paper abs. diff",
                      "paper_rel_diff": "paper rel. diff [-]"}),
                      caption="Largest differences against the multibody engine (absolute in "
                              "the measure's unit)", digits=3)]
        if r.step_study:
            blocks.append(report.Table(pd.DataFrame(r.step_study).rename(columns={
                "step_s": "multibody step [s]", "exact_max_rel_diff": "exact max rel. diff [-]",
                "worst_measure": "worst measure"}), caption="Step study (lift-off)", digits=3))
        overlay, differences = names[r.case.name]
        blocks.append(report.Figure.from_file(folder / f"{overlay}.png",
                                              caption="Multibody engine, exact and paper presets"))
        blocks.append(report.Figure.from_file(folder / f"{differences}.png",
                                              caption="Differences against the multibody engine, "
                                                      "relative to each measure's range"))
        blocks.append(report.Text(
            f"Wall time: multibody {c['seconds']['multibody']:.1f} s, exact "
            f"{c['seconds']['exact']:.2f} s, paper {c['seconds']['paper']:.2f} s."))
        sections.append(report.Section(f"Case {c['name']}", tuple(blocks)))
    facts = (("vehicle", s["vehicle"]), ("engine", f"{s['engine']} {s['engine_version']}"),
             ("duration", f"{s['duration_s']:g} s"), ("software", s["generator"]))
    title = ("Multibody cross-check of the full-vehicle model" if s.get("model") == "full"
             else "Multibody cross-check of the roll-plane model")
    page = report.Report(title, tuple(sections),
                         subtitle="rollplane's presets against an independent Exudyn model "
                                  "(docs/validation.md)", facts=facts)
    report.write_html(folder / "report.html", page)
