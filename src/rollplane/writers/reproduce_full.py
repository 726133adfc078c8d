"""The folder of ``rollplane reproduce --model full``: figures, tables, summaries, report.

The face of :mod:`rollplane.studies.reproduce_full`: :func:`write_full_reproduction` turns a
:class:`~rollplane.studies.reproduce_full.FullReproduction` into ``<figure>.png|svg|csv`` for
each figure of the study, ``summary.json``, ``summary.md`` and ``report.html``, the folder
replaced as a whole, atomically, as the half-car's
(:func:`rollplane.writers.reproduce.write_folder`);
:func:`headline_tables` and :func:`figure_descriptions` put its numbers into tables and words
(the report, the command line). The figures are drawn by :mod:`rollplane.plots.reproduce_full`.
"""
from __future__ import annotations

import time
from importlib import import_module

import pandas as pd

from ..plots import reproduce_full as figures
from ..plots import save_figure
from ..results import write_json
from ..studies.reproduce_full import AXLES, BODY_MODES, FIGURES
from ..studies.paper_study import ROAD_INPUTS, STEADY_WINDOW
from .reproduce_report import _by_damper, figure_section
# the half-car's writer: its folder, marker and table-and-figure writer, looked up there when
# called (so that replacing them there, e.g. by a test, takes effect)
half = import_module(".reproduce", __package__)


# --- headline tables (summary.md, report.html, CLI) ------------------------------------------

def headline_tables(reproduction):
    """The headline numbers as DataFrames (column names carry the units).

    Returns
    -------
    dict
        ``peaks`` (road runs at the history speed), ``liftoff`` (per axle), ``lateral``,
        ``braking`` (pitch and dive), ``modes`` (when computed), and ``_captions``.
    """
    s = reproduction.summary
    labels = reproduction.dampers
    speed = reproduction.settings["history_speed_m_s"]
    window = STEADY_WINDOW
    top = max(s["speeds"])
    peaks = pd.DataFrame([{
        "input": inp, "damper": labels[d],
        "z_s_ddot [m/s^2]": p["z_s_ddot"], "roll [deg]": p["roll_deg"],
        "pitch [deg]": p["pitch_deg"], "camber FL [deg]": p["camber_FL_deg"],
        "camber FR [deg]": p["camber_FR_deg"], "camber RR [deg]": p["camber_RR_deg"],
        "NLT front [-]": p["nlt_front"], "NLT rear [-]": p["nlt_rear"],
        "jacking [mm]": s["jacking_mm"][inp][d]}
        for inp in ROAD_INPUTS for d in labels
        for p in (s["peaks_3ms"][inp][d],)])
    liftoff = pd.DataFrame([{
        "damper": labels[d],
        **{f"{inp}, {axle} [m/s]": (f"{v:g}" if (v := s["liftoff_speed"][inp][d][axle])
                                    is not None else f"none up to {top:g}")
           for inp in ROAD_INPUTS for axle in AXLES}} for d in labels])
    lateral = pd.DataFrame([{
        "damper": labels[d], "peak roll [deg]": q["peak_roll_deg"],
        "steady roll [deg]": q["steady_roll_deg"],
        "peak roll rate [deg/s]": q["peak_roll_rate_deg_s"],
        "peak pitch [deg]": q["peak_pitch_deg"],
        "peak camber FL [deg]": q["peak_camber_FL_deg"],
        "peak camber FR [deg]": q["peak_camber_FR_deg"],
        "jacking [mm]": s["jacking_mm"]["lateral"][d]}
        for d in labels for q in (s["lateral"][d],)])
    braking = pd.DataFrame([{
        "damper": labels[d], "peak pitch [deg]": b["peak_pitch_deg"],
        "steady pitch [deg]": b["steady_pitch_deg"],
        "peak pitch rate [deg/s]": b["peak_pitch_rate_deg_s"],
        "front dive peak [mm]": b["dive_front_mm"]["peak"],
        "front dive steady [mm]": b["dive_front_mm"]["steady"],
        "rear dive peak [mm]": b["dive_rear_mm"]["peak"],
        "rear dive steady [mm]": b["dive_rear_mm"]["steady"]}
        for d in labels for b in (s["pitch"]["braking"][d],)])
    a_x = reproduction.settings["braking"]["a_max_m_s2"]
    tables = {"peaks": peaks, "liftoff": liftoff, "lateral": lateral, "braking": braking}
    captions = {
        "peaks": f"Peaks (signed) of the road runs at V = {speed:g} m/s (pulse under the front "
                 f"right wheel) and the jacking (mean z_s over the last {window:g} s)",
        "liftoff": "Lift-off speed per axle: lowest speed of the sweep at which a wheel of that "
                   "axle lifts off (peak NLT of the axle = 1)",
        "lateral": f"Lateral run: peaks, steady roll (mean over the last {window:g} s) and "
                   "jacking",
        "braking": f"Braking run (a_x = {a_x:g} m/s\u00b2): pitch (positive nose down), "
                   "pitch rate and dive of each axle (positive: the body goes down there); "
                   f"steady = mean over the last {window:g} s"}
    if "modes" in s["pitch"]:
        tables["modes"] = pd.DataFrame([{
            "damper": labels[d], "mode": "bounce (heave)" if name == "heave" else name,
            "f_n [Hz]": m[name]["f_n_Hz"], "zeta [-]": m[name]["zeta"],
            "node x [m]": m[name]["node_x_m"]}
            for d, m in s["pitch"]["modes"].items() for name in BODY_MODES])
        captions["modes"] = ("Bounce-pitch modes of the linearized vehicle: natural frequency, "
                             "damping ratio and node (centre of oscillation, x forward from "
                             f"the CG; front axle at {reproduction.vehicle.front.x:+g} m, rear "
                             f"at {reproduction.vehicle.rear.x:+g} m)")
    tables["_captions"] = captions
    return tables


# --- writing ---------------------------------------------------------------------------------

def write_full_reproduction(reproduction, out, *, progress=False):
    """Write the figures, tables, summaries and report of ``reproduction`` into folder ``out``.

    Files: ``<figure>.png|svg|csv`` for each of :data:`FIGURES` (``modes`` only when computed),
    ``summary.json``, ``summary.md``, ``report.html``; the folder is replaced as a whole,
    atomically, as the half-car's (:func:`rollplane.writers.reproduce.write_folder`).

    Parameters
    ----------
    reproduction : FullReproduction
        :func:`rollplane.studies.reproduce_full.reproduce_full`.
    out : str or Path
        Output folder (an earlier result of ``rollplane reproduce`` there is replaced, other
        content refused).
    progress : bool
        Show a progress bar over the files.

    Returns
    -------
    Path
        ``out``.
    """
    return half.write_folder(out, lambda folder: _write_files(reproduction, folder, progress))


def figure_names(reproduction):
    """The figures of this study, in report order."""
    return [name for name in FIGURES if name in reproduction.tables]


def _write_files(reproduction, folder, progress):
    from tqdm.auto import tqdm

    names = figure_names(reproduction)
    steps = [(name, lambda name=name: half.write_table_and_figure(
        reproduction.tables[name], lambda: build_figure(reproduction, name), folder / name,
        save_figure)) for name in names]
    steps += [("summary.json", lambda: write_json(folder / "summary.json", reproduction.summary)),
              ("summary.md", lambda: _write_markdown(reproduction, folder, names)),
              ("report.html", lambda: _write_html(reproduction, folder, names)),
              (half.MARKER_FILE, lambda: half.write_marker(reproduction, folder))]
    with tqdm(steps, desc="writing", unit="file", disable=not progress, leave=False) as bar:
        for name, step in bar:
            bar.set_postfix_str(name)
            step()


def _input_titles(reproduction):
    road = reproduction.settings["road"]
    return {inp: f"{inp} {1e3 * road[inp]['amplitude_m']:+g} mm, {road[inp]['wheel']} wheel"
            for inp in ROAD_INPUTS}


def build_figure(reproduction, name):
    """The matplotlib Figure ``name`` (one of :func:`figure_names`)."""
    table = reproduction.tables[name]
    dampers = dict(reproduction.dampers)
    inputs = _input_titles(reproduction)
    st = reproduction.settings
    speed = st["history_speed_m_s"]
    a_max = st["lateral"]["a_max_m_s2"]
    a_x = st["braking"]["a_max_m_s2"]
    inner = "left" if a_max > 0 else "right"
    builders = {
        "fig3": lambda: figures.figure_3(table, dampers, inputs, speed),
        "fig4": lambda: figures.figure_4(table, dampers, inputs, speed),
        "rear_wheel": lambda: figures.rear_wheel_figure(table, dampers, inputs, speed,
                                                        st["wheelbase_delay_s"]),
        "fig5": lambda: figures.figure_5(table, dampers, inputs),
        "fig6": lambda: figures.figure_6(table, dampers, inputs),
        "fig7": lambda: figures.figure_7(table, dampers, inputs,
                                         reproduction.summary["liftoff_speed"]),
        "fig8": lambda: figures.figure_8(table, dampers, a_max),
        "fig9": lambda: figures.figure_9(table, dampers, a_max, inner),
        "braking_pitch": lambda: figures.braking_pitch_figure(table, dampers, a_x),
        "braking_dive": lambda: figures.braking_dive_figure(table, dampers, a_x),
        "modes": lambda: figures.modes_figure(table, dampers, st["x_front_axle_m"],
                                              st["x_rear_axle_m"]),
    }
    return builders[name]()


# --- report ----------------------------------------------------------------------------------

def figure_descriptions(reproduction):
    """What each figure shows, with its key numbers: name -> (title, text)."""
    s = reproduction.summary
    st = reproduction.settings
    speed = st["history_speed_m_s"]
    speeds = s["speeds"]
    span = f"{min(speeds):g} to {max(speeds):g} m/s ({len(speeds)} speeds)"
    inputs = _input_titles(reproduction)
    road = f"a {inputs['bump']} (top row) and a {inputs['pothole']} (bottom row)"
    p3, lat, brk = s["peaks_3ms"], s["lateral"], s["pitch"]["braking"]
    a_max, a_x = st["lateral"]["a_max_m_s2"], st["braking"]["a_max_m_s2"]
    sigma = st["lateral"]["sigma_1_s"]
    delay = st["wheelbase_delay_s"]
    by = lambda getter, unit: _by_damper(reproduction, getter, unit)  # noqa: E731
    liftoff = {inp: "; ".join(
        f"{label} front {_speed(s['liftoff_speed'][inp][d]['front'])}, rear "
        f"{_speed(s['liftoff_speed'][inp][d]['rear'])}"
        for d, label in reproduction.dampers.items()) for inp in ROAD_INPUTS}
    texts = {
        "fig3": (f"Fig. 3 (full vehicle) \u2014 vertical acceleration, roll and pitch at "
                 f"{speed:g} m/s",
                 f"Time histories at V = {speed:g} m/s of (a) the body's vertical acceleration "
                 "at the CG station, (b) roll (positive right side down) and (c) pitch "
                 f"(positive nose down) under {road}. Peak roll, bump: "
                 + by(lambda d: p3["bump"][d]["roll_deg"], "deg") + "; peak pitch, bump: "
                 + by(lambda d: p3["bump"][d]["pitch_deg"], "deg") + "."),
        "fig4": (f"Fig. 4 (full vehicle) \u2014 front camber at {speed:g} m/s",
                 "Camber variation (SAE) of (a) the front-left, unexcited wheel and (b) the "
                 "front-right, excited wheel, same runs as Fig. 3. Peak front-right camber, "
                 "bump: " + by(lambda d: p3["bump"][d]["camber_FR_deg"], "deg") + "; pothole: "
                 + by(lambda d: p3["pothole"][d]["camber_FR_deg"], "deg") + "."),
        "rear_wheel": (f"The rear right wheel meets the pulse L/V = {delay:.3g} s later",
                       f"Tire forces of (a) the front-right and (b) the rear-right wheel and "
                       f"(c) the rear-right camber, same runs as Fig. 3: the rear wheel runs "
                       f"over the front wheel's track and meets the pulse a wheelbase later, "
                       f"L/V = {st['wheelbase_m']:g} m / {speed:g} m/s = {delay:.3g} s "
                       "(dotted line)."),
        "fig5": ("Fig. 5 (full vehicle) \u2014 peaks versus speed",
                 f"Peak (signed) vertical acceleration (a), roll (b) and pitch (c) of each road "
                 f"run versus speed, {span}; top row bump, bottom row pothole."),
        "fig6": ("Fig. 6 (full vehicle) \u2014 peak front camber versus speed",
                 f"Peak camber variation of the front-left (a) and front-right (b) wheel versus "
                 f"speed, {span}."),
        "fig7": ("Fig. 7 (full vehicle) \u2014 peak load transfer per axle and lift-off speeds",
                 "Peak normalized load transfer of the front axle (top row) and the rear axle "
                 f"(bottom row) versus speed, {span}; NLT = 1: a wheel of that axle has left "
                 "the ground. Lift-off speeds, bump: " + liftoff["bump"] + ". Pothole: "
                 + liftoff["pothole"] + "."),
        "fig8": (f"Fig. 8 (full vehicle) \u2014 roll under a {a_max:g} m/s\u00b2 lateral step",
                 f"(a) Roll angle and (b) roll rate under the rounded-step lateral acceleration "
                 f"(Eq. 20, A_max = {a_max:g} m/s\u00b2, sigma = {sigma:g} 1/s). Peak roll: "
                 + by(lambda d: lat[d]["peak_roll_deg"], "deg") + ". Steady roll: "
                 + by(lambda d: lat[d]["steady_roll_deg"], "deg") + "."),
        "fig9": (f"Fig. 9 (full vehicle) \u2014 front camber under a {a_max:g} m/s\u00b2 "
                 "lateral step",
                 "Camber variation of the front-left and front-right wheel in the run of "
                 "Fig. 8. Peak front-right camber: "
                 + by(lambda d: lat[d]["peak_camber_FR_deg"], "deg") + "."),
        "braking_pitch": (f"Pitch under a {a_x:g} m/s\u00b2 braking step",
                          "(a) Pitch angle (positive nose down) and (b) pitch rate under a "
                          f"rounded step of longitudinal acceleration a_x = {a_x:g} m/s\u00b2 "
                          "(the inertial load at the CG, no anti-dive, FULLCAR.md 5). Peak "
                          "pitch: " + by(lambda d: brk[d]["peak_pitch_deg"], "deg")
                          + ". Steady pitch: " + by(lambda d: brk[d]["steady_pitch_deg"], "deg")
                          + ". Peak pitch rate: "
                          + by(lambda d: brk[d]["peak_pitch_rate_deg_s"], "deg/s") + "."),
        "braking_dive": ("Axle dive under braking",
                         "Dive of (a) the front and (b) the rear axle (the body's downward "
                         "displacement at the axle's roll centre, -z_axle; negative: the body "
                         "rises there), same runs. Steady front dive: "
                         + by(lambda d: brk[d]["dive_front_mm"]["steady"], "mm")
                         + ". Steady rear dive: "
                         + by(lambda d: brk[d]["dive_rear_mm"]["steady"], "mm") + "."),
    }
    if "modes" in s["pitch"]:
        m = s["pitch"]["modes"]
        texts["modes"] = (
            "Bounce and pitch modes and their nodes",
            "The body's vertical displacement along the wheelbase in the bounce (heave) and "
            "the pitch mode of the linearized vehicle (each damper by its energy-equivalent "
            "linear one), scaled to 1; the node (centre of oscillation, marked) is where the "
            "line crosses zero, Olley's flat-ride quantity. Bounce: "
            + by(lambda d: m[d]["heave"]["f_n_Hz"], "Hz") + ", node at "
            + by(lambda d: m[d]["heave"]["node_x_m"], "m") + ". Pitch: "
            + by(lambda d: m[d]["pitch"]["f_n_Hz"], "Hz") + ", node at "
            + by(lambda d: m[d]["pitch"]["node_x_m"], "m") + ".")
    return texts


def _speed(value):
    return "none" if value is None else f"{value:g} m/s"


def _dampers_table(reproduction):
    rows = []
    for name, entry in reproduction.summary["dampers"].items():
        for axle in AXLES:
            row = entry[axle]
            rows.append({"name (vehicle file)": name, "label": entry["label"], "axle": axle,
                         "kind": row["kind"], "zeta_c [-]": row["zeta_c"], "rho [-]": row["rho"],
                         "C_c [N s/m]": row["C_c_N_s_m"], "C_r [N s/m]": row["C_r_N_s_m"],
                         "equivalent linear [N s/m]": row["equivalent_linear_N_s_m"]})
    return pd.DataFrame(rows)


def _settings_text(reproduction):
    st = reproduction.settings
    speeds = reproduction.summary["speeds"]
    road = st["road"]["bump"]
    return (
        f"Preset: {reproduction.preset} (MODEL.md 5). Road runs: rounded pulse (Eq. 19), "
        f"z_0max = \u00b1{1e3 * abs(road['amplitude_m']):g} mm, x_d = {road['x_d_m']:g} m, under "
        f"the {road['wheel']} wheel (the rear right wheel meets it L/V later), "
        f"{st['road_duration_s']:g} s each, at {len(speeds)} speeds from {min(speeds):g} to "
        f"{max(speeds):g} m/s (peaks) and at {st['history_speed_m_s']:g} m/s (time histories). "
        f"Lateral runs: rounded step (Eq. 20), A_max = {st['lateral']['a_max_m_s2']:g} "
        f"m/s\u00b2, {st['lateral_duration_s']:g} s. Braking runs: rounded step of "
        f"a_x = {st['braking']['a_max_m_s2']:g} m/s\u00b2, {st['braking_duration_s']:g} s. "
        "Every run starts from static equilibrium with the input at t = 0. Integration: "
        f"compiled DOPRI5, rtol {st['rtol']:g}, atol {st['atol']:g}, largest step "
        f"{st['max_step']:g} s; peaks over the output samples at {st['output_rate']:g} Hz.")


def _headline_blocks(reproduction, report):
    tables = headline_tables(reproduction)
    captions = tables.pop("_captions")
    return [report.Table(frame, caption=captions[key]) for key, frame in tables.items()]


def _vehicle_blocks(reproduction, report):
    from ..models.fullcar import derived_data

    s = reproduction.summary
    return (report.Text(f"{s['vehicle']} (source: {s['vehicle_source']}): the data derived "
                        "from its parameters (rollplane.models.fullcar.derived_data: axle loads, roll "
                        "centres, motion ratios, static equilibrium), SI units."),
            report.Table(report.key_value_table(derived_data(reproduction.vehicle),
                                                exclude=("name", "source", "model")),
                         digits=6, zero_below=1e-12, caption="Vehicle data"))


def _report(reproduction, names, report, folder):
    from .. import __version__

    s = reproduction.summary
    descriptions = figure_descriptions(reproduction)
    window = STEADY_WINDOW
    sections = [
        report.Section("The study", (
            report.Text(
                "The paper's analyses of asymmetric strut dampers (Balike, Rakheja & Stiharu; "
                "STUDIES.md) run on the full-vehicle kineto-dynamic model (FULLCAR.md: body "
                "heave, pitch and roll on two double-wishbone axles), with the pitch analyses "
                "the roll-plane model cannot give: the braking step and the bounce-pitch "
                "modes. One damper pair on all four struts, built on each axle's critical "
                "damping."),
            report.Text(_settings_text(reproduction)),
            report.Bullets((
                "peak: the sample of largest magnitude over the run, with its sign",
                "roll: positive right side down; pitch: positive nose down; camber: SAE",
                "NLT per axle: |F_tR \u2212 F_tL| / (F_tR + F_tL) of that axle; 1 = a wheel "
                "has lifted off",
                "dive of an axle: \u2212z_axle, positive when the body goes down there",
                f"jacking and steady values: means over the last {window:g} s of a run",
                "every figure's data is in the CSV file of the same name; all numbers are in "
                "summary.json")))),
        report.Section("Dampers compared", (
            report.Text("C_c and C_r are the compression and rebound coefficients of each "
                        "axle's struts, rho = C_r / C_c, zeta_c = C_c / C_crit of that axle."),
            report.Table(_dampers_table(reproduction), digits=5))),
        report.Section("Headline numbers", tuple(_headline_blocks(reproduction, report))),
    ]
    if "modes" not in s["pitch"]:
        sections[-1] = report.Section("Headline numbers", (
            *_headline_blocks(reproduction, report),
            report.Text("The bounce-pitch modes were not computed (modes=False).")))
    for name in names:
        title, text = descriptions[name]
        sections.append(figure_section(report, folder, name, title, text))
    sections.append(report.Section("Vehicle data", _vehicle_blocks(reproduction, report)))
    facts = (("vehicle", s["vehicle"]), ("model", "full vehicle"),
             ("preset", reproduction.preset),
             ("dampers", ", ".join(reproduction.dampers.values())),
             ("generated", time.strftime("%Y-%m-%d %H:%M:%S %Z")),
             ("software", f"rollplane {__version__}"))
    return report.Report("Asymmetric strut dampers on the full vehicle: the paper's analyses "
                         "and pitch", tuple(sections),
                         subtitle="Figs. 3-9 of Balike, Rakheja & Stiharu on the whole vehicle, "
                                  "with braking and bounce-pitch, by 'rollplane reproduce "
                                  "--model full'", facts=facts)


def _write_html(reproduction, folder, names):
    from .. import report

    report.write_html(folder / "report.html", _report(reproduction, names, report, folder))


def _write_markdown(reproduction, folder, names):
    from .. import report

    s = reproduction.summary
    descriptions = figure_descriptions(reproduction)
    sections = [report.Section("Run", (report.Text(_settings_text(reproduction)),)),
                report.Section("Dampers compared",
                               (report.Table(_dampers_table(reproduction), digits=5),)),
                report.Section("Headline numbers",
                               tuple(_headline_blocks(reproduction, report))),
                report.Section("Figures", (report.Bullets(tuple(
                    f"{descriptions[n][0]}: {n}.png / {n}.svg, data {n}.csv" for n in names)),))]
    page = report.Report(f"rollplane reproduce --model full: {s['vehicle']}", tuple(sections),
                         subtitle="Full report with figures: report.html; all numbers: "
                                  "summary.json.")
    report.write_markdown(folder / "summary.md", page)
