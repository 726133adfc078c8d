"""The reproduce study in words and tables: headline tables, figure texts, report pages.

:func:`headline_tables` and :func:`presets_comparison_table` (``summary.md``, ``report.html``,
the CLI), :func:`figure_descriptions` and :func:`findings` (what each figure shows with its key
numbers, each damper against the first), and the self-contained ``report.html`` and
``summary.md`` of :func:`rollplane.writers.reproduce.write_reproduction` (:mod:`rollplane.report`).
A face: it reads the study's result (:class:`rollplane.studies.reproduce.Reproduction`) and
computes nothing of the physics.
"""
from __future__ import annotations

import time

import pandas as pd

from ..models.halfcar import derived_data
from ..studies.paper_study import COMPARISON_FIGURES, FIGURES, ROAD_INPUTS, STEADY_WINDOW

# --- headline tables (summary.md, report.html, CLI) ------------------------------------------

def headline_tables(reproduction, preset=None):
    """The headline numbers of one preset as DataFrames (column names carry the units).

    Returns
    -------
    dict
        ``peaks`` (road runs at the history speed, with jacking), ``liftoff`` (lift-off speeds),
        ``lateral`` (the lateral run).
    """
    preset = preset or reproduction.preset
    s = reproduction.presets[preset].summary
    labels = reproduction.dampers
    speed = reproduction.settings["history_speed_m_s"]
    peaks = pd.DataFrame([{
        "input": inp, "damper": labels[d],
        "z_s_ddot [m/s^2]": s["peaks_3ms"][inp][d]["z_s_ddot"],
        "roll [deg]": s["peaks_3ms"][inp][d]["roll_deg"],
        "camber L [deg]": s["peaks_3ms"][inp][d]["camber_L_deg"],
        "camber R [deg]": s["peaks_3ms"][inp][d]["camber_R_deg"],
        "NLT [-]": s["peaks_3ms"][inp][d]["nlt"],
        "jacking [mm]": s["jacking_mm"][inp][d]} for inp in ROAD_INPUTS for d in labels])
    top = max(s["speeds"])
    liftoff = pd.DataFrame([{
        "damper": labels[d],
        **{f"{inp} [m/s]": (f"{v:g}" if (v := s["liftoff_speed"][inp][d]) is not None
                            else f"none up to {top:g}") for inp in ROAD_INPUTS}}
        for d in labels])
    lateral = pd.DataFrame([{
        "damper": labels[d],
        "peak roll [deg]": s["lateral"][d]["peak_roll_deg"],
        "steady roll [deg]": s["lateral"][d]["steady_roll_deg"],
        "peak roll rate [deg/s]": s["lateral"][d]["peak_roll_rate_deg_s"],
        "peak camber L [deg]": s["lateral"][d]["peak_camber_L_deg"],
        "peak camber R [deg]": s["lateral"][d]["peak_camber_R_deg"],
        "jacking [mm]": s["jacking_mm"]["lateral"][d]} for d in labels])
    return {"peaks": peaks, "liftoff": liftoff, "lateral": lateral,
            "_captions": {
                "peaks": f"Peaks (signed) of the road runs at V = {speed:g} m/s and the jacking "
                         f"(mean z_s over the last {STEADY_WINDOW:g} s), {preset} preset",
                "liftoff": "Lift-off speed: lowest speed of the sweep at which a wheel lifts "
                           f"off (peak NLT = 1), {preset} preset",
                "lateral": f"Lateral run: peaks, steady roll (mean over the last "
                           f"{STEADY_WINDOW:g} s) and jacking, {preset} preset"}}


def presets_comparison_table(reproduction):
    """Headline numbers of the two presets side by side, with the exact-paper difference."""
    first, second = list(reproduction.presets)[:2]
    a = reproduction.presets[first].summary
    b = reproduction.presets[second].summary
    speed = reproduction.settings["history_speed_m_s"]
    rows = []

    def add(quantity, damper, x, y):
        diff = None if x is None or y is None else y - x
        rel = None if diff is None or x == 0 else 100.0 * diff / abs(x)
        rows.append({"quantity": quantity, "damper": reproduction.dampers[damper], first: x,
                     second: y, f"{second} - {first}": diff, "difference [%]": rel})

    quantities = []
    for inp in ROAD_INPUTS:
        for m, text in (("z_s_ddot", "peak z_s_ddot [m/s^2]"), ("roll_deg", "peak roll [deg]"),
                        ("camber_L_deg", "peak camber L [deg]"),
                        ("camber_R_deg", "peak camber R [deg]"), ("nlt", "peak NLT [-]")):
            quantities.append((f"{inp} {speed:g} m/s: {text}",
                               lambda s, d, inp=inp, m=m: s["peaks_3ms"][inp][d][m]))
        quantities.append((f"{inp}: lift-off speed [m/s]",
                           lambda s, d, inp=inp: s["liftoff_speed"][inp][d]))
    for m, text in (("peak_roll_deg", "peak roll [deg]"), ("steady_roll_deg", "steady roll [deg]"),
                    ("peak_camber_L_deg", "peak camber L [deg]"),
                    ("peak_camber_R_deg", "peak camber R [deg]")):
        quantities.append((f"lateral: {text}", lambda s, d, m=m: s["lateral"][d][m]))
    quantities.append(("lateral: jacking [mm]", lambda s, d: s["jacking_mm"]["lateral"][d]))
    for quantity, value in quantities:
        for d in reproduction.dampers:
            add(quantity, d, value(a, d), value(b, d))
    return pd.DataFrame(rows)


# --- the figures' inputs, in words ------------------------------------------------------------

def _input_titles(reproduction):
    road = reproduction.settings["road"]
    titles = {}
    for inp in ROAD_INPUTS:
        amp_mm = 1e3 * road[inp]["amplitude_m"]
        titles[inp] = f"{inp} {amp_mm:+g} mm, {road[inp]['wheel']} wheel"
    return titles


def _lateral_a_max(reproduction):
    return reproduction.settings["lateral"]["a_max_m_s2"]


def _inner_wheel(reproduction):
    # a_y > 0 pushes the sprung mass toward +y (right): a left-hand turn, the left wheel is the
    # inner one (MODEL.md 2)
    return "left" if _lateral_a_max(reproduction) > 0 else "right"


# --- report ----------------------------------------------------------------------------------

def _fmt(value, unit="", digits=3):
    from ..report import format_value

    return "none" if value is None else f"{format_value(value, digits)}{' ' + unit if unit else ''}"


def _by_damper(reproduction, getter, unit, digits=3):
    def text(value):
        if unit == "m/s" and value is not None:   # a speed of the grid, as given
            return f"{value:g} m/s"
        return _fmt(value, unit, digits)

    return "; ".join(f"{label} {text(getter(name))}"
                     for name, label in reproduction.dampers.items())


def figure_descriptions(reproduction):
    """What each figure shows, with its key numbers (for the report): name -> (title, text)."""
    s = reproduction.summary
    inputs = _input_titles(reproduction)
    speed = reproduction.settings["history_speed_m_s"]
    speeds = s["speeds"]
    span = f"{min(speeds):g} to {max(speeds):g} m/s ({len(speeds)} speeds)"
    a_max = _lateral_a_max(reproduction)
    sigma = reproduction.settings["lateral"]["sigma_1_s"]
    inner = _inner_wheel(reproduction)
    outer = "right" if inner == "left" else "left"
    role = {inner: "inner", outer: "outer"}
    p3 = s["peaks_3ms"]
    lat = s["lateral"]
    road = f"a {inputs['bump']} (top row) and a {inputs['pothole']} (bottom row)"
    texts = {
        "fig3": ("Fig. 3 \u2014 vertical acceleration and roll at "
                 f"{speed:g} m/s",
                 f"Time histories at V = {speed:g} m/s of (a) the sprung-mass (roll-centre) "
                 f"vertical acceleration and (b) the roll angle (positive: right side down), "
                 f"under {road}, for each damper. Peak vertical acceleration, bump: "
                 + _by_damper(reproduction, lambda d: p3["bump"][d]["z_s_ddot"], "m/s\u00b2")
                 + ". Peak roll, bump: "
                 + _by_damper(reproduction, lambda d: p3["bump"][d]["roll_deg"], "deg")
                 + "; pothole: "
                 + _by_damper(reproduction, lambda d: p3["pothole"][d]["roll_deg"], "deg") + "."),
        "fig4": (f"Fig. 4 \u2014 camber variation at {speed:g} m/s",
                 "Camber variation (SAE: top of the wheel outward positive) of (a) the left, "
                 f"unexcited wheel and (b) the right, excited wheel, same runs as Fig. 3. "
                 "Peak right-wheel camber, bump: "
                 + _by_damper(reproduction, lambda d: p3["bump"][d]["camber_R_deg"], "deg")
                 + "; pothole: "
                 + _by_damper(reproduction, lambda d: p3["pothole"][d]["camber_R_deg"], "deg")
                 + "."),
        "fig5": ("Fig. 5 \u2014 peak vertical acceleration and peak roll versus speed",
                 f"Peak (signed: the sample of largest magnitude) sprung-mass vertical "
                 f"acceleration (a) and roll angle (b) of each road run versus forward speed, "
                 f"{span}; top row bump, bottom row pothole."),
        "fig6": ("Fig. 6 \u2014 peak camber variation versus speed",
                 f"Peak camber variation of the left (a) and right (b) wheel versus speed, "
                 f"{span}, same runs as Fig. 5."),
        "fig7": ("Fig. 7 \u2014 peak normalized load transfer and lift-off speeds",
                 "Peak normalized load transfer NLT = |F_tR \u2212 F_tL| / (F_tR + F_tL) versus "
                 f"speed, {span}; NLT = 1 means a wheel has left the ground. The lift-off speed "
                 "(triangles) is the lowest speed of the sweep at which NLT reaches 1, so it is "
                 f"known to the grid spacing. Bump: "
                 + _by_damper(reproduction, lambda d: s["liftoff_speed"]["bump"][d], "m/s")
                 + ". Pothole: "
                 + _by_damper(reproduction, lambda d: s["liftoff_speed"]["pothole"][d], "m/s")
                 + "."),
        "fig8": (f"Fig. 8 \u2014 roll under a {a_max:g} m/s\u00b2 lateral step",
                 f"(a) Roll angle and (b) roll rate under a rounded-step lateral acceleration "
                 f"(Eq. 20, A_max = {a_max:g} m/s\u00b2, sigma = {sigma:g} 1/s) starting at "
                 f"t = 0. Peak roll: "
                 + _by_damper(reproduction, lambda d: lat[d]["peak_roll_deg"], "deg")
                 + ". Steady roll (mean over the last "
                 f"{STEADY_WINDOW:g} s): "
                 + _by_damper(reproduction, lambda d: lat[d]["steady_roll_deg"], "deg")
                 + ". Peak roll rate: "
                 + _by_damper(reproduction, lambda d: lat[d]["peak_roll_rate_deg_s"], "deg/s")
                 + "."),
        "fig9": (f"Fig. 9 \u2014 camber under a {a_max:g} m/s\u00b2 lateral step",
                 f"Camber variation (SAE) of (a) the left ({role['left']}) and (b) the right "
                 f"({role['right']}) wheel in the run of Fig. 8; the {inner} wheel is the inner "
                 f"one since a_y pushes the body toward the {outer}. "
                 "Peak left camber: "
                 + _by_damper(reproduction, lambda d: lat[d]["peak_camber_L_deg"], "deg")
                 + ". Peak right camber: "
                 + _by_damper(reproduction, lambda d: lat[d]["peak_camber_R_deg"], "deg") + "."),
        "presets_sweep": ("Paper versus exact kinematics: peaks versus speed",
                          "Peaks of the road runs versus speed with the paper preset (solid: "
                          "small-angle chassis, linearized spindle kinematics, no convective "
                          "terms) and the exact preset (dashed), for each damper."),
        "presets_lateral": ("Paper versus exact kinematics: the lateral run",
                            "Roll, roll rate and camber of the lateral run with the two presets "
                            "(solid: paper, dashed: exact). MODEL.md 5 expects the largest "
                            "differences here: the paper's linearized linkage constraint drops "
                            "a term that grows with the chassis roll."),
    }
    return texts


def findings(reproduction, preset=None):
    """Each damper against the first one (the reference, e.g. the linear damper), in words."""
    s = reproduction.presets[preset or reproduction.preset].summary
    names = list(reproduction.dampers)
    ref, labels = names[0], reproduction.dampers
    speed = reproduction.settings["history_speed_m_s"]
    top = max(s["speeds"])

    def change(x, x_ref):
        if x_ref == 0:
            return f"{x:+.3g}"
        return f"{100.0 * (abs(x) - abs(x_ref)) / abs(x_ref):+.0f} %"

    def speed_text(v):
        return f"{v:g} m/s" if v is not None else f"none up to {top:g} m/s"

    lines = []
    for d in names[1:]:
        p, q = s["peaks_3ms"], s["lateral"]
        lines.append(
            f"{labels[d]} against {labels[ref]} (magnitudes of the peaks at {speed:g} m/s): "
            f"vertical acceleration {change(p['bump'][d]['z_s_ddot'], p['bump'][ref]['z_s_ddot'])}"
            f" on the bump, {change(p['pothole'][d]['z_s_ddot'], p['pothole'][ref]['z_s_ddot'])}"
            f" in the pothole; roll {change(p['bump'][d]['roll_deg'], p['bump'][ref]['roll_deg'])}"
            f" / {change(p['pothole'][d]['roll_deg'], p['pothole'][ref]['roll_deg'])}; "
            f"lift-off speed {speed_text(s['liftoff_speed']['bump'][d])} (bump) and "
            f"{speed_text(s['liftoff_speed']['pothole'][d])} (pothole), against "
            f"{speed_text(s['liftoff_speed']['bump'][ref])} and "
            f"{speed_text(s['liftoff_speed']['pothole'][ref])}; lateral step: peak roll "
            f"{change(q[d]['peak_roll_deg'], q[ref]['peak_roll_deg'])}, peak roll rate "
            f"{change(q[d]['peak_roll_rate_deg_s'], q[ref]['peak_roll_rate_deg_s'])}, steady "
            f"roll {q[d]['steady_roll_deg']:.3g} deg against {q[ref]['steady_roll_deg']:.3g} deg.")
    return tuple(lines)


def _headline_blocks(reproduction, report, preset=None):
    tables = headline_tables(reproduction, preset)
    captions = tables.pop("_captions")
    blocks = [report.Table(frame, caption=captions[key]) for key, frame in tables.items()]
    if len(reproduction.dampers) > 1:
        blocks.insert(0, report.Bullets(findings(reproduction, preset)))
    return blocks


def _dampers_table(reproduction):
    rows = []
    for name, row in reproduction.summary["dampers"].items():
        rows.append({"name (vehicle file)": name, "label": row["label"], "kind": row["kind"],
                     "zeta_c [-]": row["zeta_c"], "rho [-]": row["rho"],
                     "C_c [N s/m]": row["C_c_N_s_m"], "C_r [N s/m]": row["C_r_N_s_m"],
                     "equivalent linear [N s/m]": row["equivalent_linear_N_s_m"]})
    return pd.DataFrame(rows)


def _vehicle_parameters(vehicle):
    """Two tables: the vehicle-wide parameters and those of each corner."""
    body = pd.DataFrame([
        ("sprung mass", "m_s", vehicle.sprung.mass, "kg"),
        ("roll inertia about the CG", "I_x", vehicle.sprung.roll_inertia, "kg m^2"),
        ("CG height", "G_z", vehicle.sprung.cg[1], "m"),
        ("anti-roll bar rate", "K_tb", vehicle.anti_roll_bar.stiffness, "N m/rad"),
        ("anti-roll bar lever", "L_T", vehicle.anti_roll_bar.lever_length, "m"),
        ("critical damping", "C_crit", vehicle.critical_damping, "N s/m"),
        ("gravity", "g", vehicle.gravity, "m/s^2")],
        columns=["quantity", "symbol", "value", "unit"])
    corners = pd.DataFrame([
        (text, symbol, get(vehicle.left), get(vehicle.right), unit)
        for text, symbol, get, unit in (
            ("unsprung mass", "m_u", lambda c: c.unsprung_mass, "kg"),
            ("unsprung roll inertia", "I_ux", lambda c: c.unsprung_roll_inertia, "kg m^2"),
            ("spring rate (along the strut)", "K_s", lambda c: c.spring_rate, "N/m"),
            ("tire vertical stiffness", "K_t", lambda c: c.tire.vertical_stiffness, "N/m"),
            ("tire vertical damping", "C_t", lambda c: c.tire.vertical_damping, "N s/m"),
            ("tire lateral stiffness", "K_tl", lambda c: c.tire.lateral_stiffness, "N/m"),
            ("tire radius", "R", lambda c: c.tire.radius, "m"))],
        columns=["quantity", "symbol", "left", "right", "unit"])
    return body, corners


def _settings_text(reproduction):
    st = reproduction.settings
    s = reproduction.summary
    speeds = s["speeds"]
    road = st["road"]["bump"]
    return (
        f"Preset of Figs. 3-9: {reproduction.preset} (MODEL.md 5). Road runs: rounded pulse "
        f"(Eq. 19), z_0max = \u00b1{1e3 * abs(road['amplitude_m']):g} mm, x_d = "
        f"{road['x_d_m']:g} m, {road['wheel']} wheel, {st['road_duration_s']:g} s each, at "
        f"{len(speeds)} speeds from {min(speeds):g} to {max(speeds):g} m/s (peaks) and at "
        f"{st['history_speed_m_s']:g} m/s (time histories). Lateral runs: rounded step (Eq. 20), "
        f"A_max = {st['lateral']['a_max_m_s2']:g} m/s\u00b2, sigma = "
        f"{st['lateral']['sigma_1_s']:g} 1/s, {st['lateral_duration_s']:g} s. Every run starts "
        "from static equilibrium with the input at t = 0. Integration: compiled DOPRI5, rtol "
        f"{st['rtol']:g}, atol {st['atol']:g}, largest step {st['max_step']:g} s; peaks over the "
        f"output samples at {st['output_rate']:g} Hz.")


def _report(reproduction, names, report, folder):
    from .. import __version__

    s = reproduction.summary
    descriptions = figure_descriptions(reproduction)
    sections = [
        report.Section("The study", (
            report.Text(
                "The roll-plane kineto-dynamic half-car of Balike, Rakheja & Stiharu, run "
                "through the analyses of the paper (STUDIES.md): how the compression damping "
                "and the rebound/compression asymmetry of the strut damper change ride "
                "(sprung-mass vertical acceleration), roll, camber and load transfer, compared "
                "with the energy-equivalent linear damper, under a bump and a pothole at the "
                "right wheel and under a lateral-acceleration step."),
            report.Text(_settings_text(reproduction)),
            report.Bullets((
                "peak: the sample of largest magnitude over the run, with its sign",
                "roll: positive right side down; camber: SAE, top of the wheel outward positive",
                "NLT: normalized load transfer |F_tR \u2212 F_tL| / (F_tR + F_tL); 1 = a "
                "wheel has lifted off",
                f"jacking: mean roll-centre vertical displacement z_s over the last "
                f"{STEADY_WINDOW:g} s of a run (negative: the body sits lower)",
                "every figure's data is in the CSV file of the same name; all numbers are in "
                "summary.json")))),
        report.Section("Dampers compared", (
            report.Text("Both struts carry the damper; C_c and C_r are the compression and "
                        "rebound coefficients, rho = C_r / C_c, zeta_c = C_c / C_crit "
                        f"(C_crit = {reproduction.vehicle.critical_damping:g} N s/m). The "
                        "equivalent linear coefficient is (C_c + C_r) / 2 (MODEL.md 3.3)."),
            report.Table(_dampers_table(reproduction), digits=5))),
        report.Section("Headline numbers", tuple(_headline_blocks(reproduction, report))),
    ]
    for name in names:
        title, text = descriptions[name]
        if name == "presets_sweep":
            sections.append(report.Section(
                "Paper versus exact kinematics",
                (report.Text("The same runs with both presets. Differences below are exact "
                             "minus paper; percentages relative to the paper preset."),
                 report.Table(presets_comparison_table(reproduction), digits=4))))
        sections.append(figure_section(report, folder, name, title, text))
    if len(reproduction.presets) > 1:
        for p in list(reproduction.presets)[1:]:
            sections.append(report.Section(f"Headline numbers, {p} preset",
                                           tuple(_headline_blocks(reproduction, report, p))))
    sections.append(report.Section("Vehicle data", (
        report.Text(f"{s['vehicle']} (source: {s['vehicle_source']}): its parameters and the "
                    "data derived from them (rollplane.models.halfcar.derived_data: roll centre, arm "
                    "lengths, motion ratio, static equilibrium), SI units."),
        report.Table(_vehicle_parameters(reproduction.vehicle)[0], digits=6,
                     caption="Vehicle parameters (for the default vehicle: Table 1 of the paper)"),
        report.Table(_vehicle_parameters(reproduction.vehicle)[1], digits=6,
                     caption="Corner parameters"),
        report.Table(report.key_value_table(derived_data(reproduction.vehicle),
                                            exclude=("dampers", "damper", "name", "source")),
                     digits=6, zero_below=1e-12, caption="Derived data"))))
    facts = (("vehicle", s["vehicle"]), ("preset", ", ".join(reproduction.presets)),
             ("dampers", ", ".join(reproduction.dampers.values())),
             ("generated", time.strftime("%Y-%m-%d %H:%M:%S %Z")),
             ("software", f"rollplane {__version__}"))
    return report.Report("Asymmetric strut dampers on the roll-plane half-car: the paper's "
                         "analyses", tuple(sections),
                         subtitle="Figs. 3-9 of Balike, Rakheja & Stiharu, reproduced by "
                                  "'rollplane reproduce'", facts=facts)


def _write_html(reproduction, folder, names):
    from .. import report

    report.write_html(folder / "report.html", _report(reproduction, names, report, folder))


def _write_markdown(reproduction, folder):
    from .. import report

    s = reproduction.summary
    sections = [report.Section("Run", (report.Text(_settings_text(reproduction)),)),
                report.Section("Dampers compared",
                               (report.Table(_dampers_table(reproduction), digits=5),)),
                report.Section(f"Headline numbers ({reproduction.preset} preset)",
                               tuple(_headline_blocks(reproduction, report)))]
    if len(reproduction.presets) > 1:
        for p in list(reproduction.presets)[1:]:
            sections.append(report.Section(f"Headline numbers ({p} preset)",
                                           tuple(_headline_blocks(reproduction, report, p))))
        sections.append(report.Section("Paper versus exact kinematics", (
            report.Text("Exact minus paper; percentages relative to the paper preset."),
            report.Table(presets_comparison_table(reproduction)))))
    names = list(FIGURES) + [n for n in COMPARISON_FIGURES if n in reproduction.tables]
    descriptions = figure_descriptions(reproduction)
    sections.append(report.Section("Figures", (report.Bullets(tuple(
        f"{descriptions[n][0]}: {n}.png / {n}.svg, data {n}.csv" for n in names)),)))
    page = report.Report(f"rollplane reproduce: {s['vehicle']}", tuple(sections),
                         subtitle="Full report with figures: report.html; all numbers: "
                                  "summary.json.")
    report.write_markdown(folder / "summary.md", page)


def figure_section(report, folder, name, title, text):
    """A report section of one figure: its text, the PNG of ``folder/name`` embedded, links to
    its CSV and SVG (every study's report: reproduce, reproduce --model full)."""
    return report.Section(title, (
        report.Text(text),
        report.Figure.from_file(folder / f"{name}.png", caption=title,
                                links=(("data, CSV", f"{name}.csv"),
                                       ("vector image, SVG", f"{name}.svg")))),
        anchor=name)
