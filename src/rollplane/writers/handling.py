"""The folder of ``rollplane handling``: ``handling.json``, every figure as PNG + SVG with its CSV,
``summary.md`` and a self-contained ``report.html``, written as a whole and atomically
(:func:`rollplane.outputs.write_folder`). Drawn from the data of a
:class:`rollplane.studies.handling.HandlingStudy` (figures by :mod:`rollplane.plots.handling`);
no physics here.
"""
from __future__ import annotations

import math
import time

import pandas as pd

from ..outputs import check_output_folder, write_folder, write_table_and_figure
from ..results import write_atomic, write_json

MARKER_FILE = ".rollplane-handling"
COMMAND = "handling"
TEST_TITLES = {
    "ramp_steer": "ISO 4138 ramp steer (steady-state cornering)",
    "step_steer": "ISO 7401 step steer (transient response)",
    "frequency_response": "Frequency response (ISO 7401, swept sine)",
    "sine_with_dwell": "FMVSS 126 sine with dwell (S5.2)",
    "fishhook": "NHTSA fishhook (rollover resistance)",
    "lane_change": "ISO 3888-2 double lane change",
    "rollover": "Rollover thresholds",
}


def check_handling_folder(out):
    """Refuse an ``--out`` that is neither new, empty nor an earlier ``rollplane handling``."""
    check_output_folder(out, MARKER_FILE, COMMAND)


def write_handling(study, out):
    """Write the files of ``study`` into folder ``out`` (replaced as a whole); returns ``out``."""
    return write_folder(out, lambda folder: _write_files(study, folder), MARKER_FILE, COMMAND)


def _finite(value):
    """JSON-safe: non-finite numbers become None (a metric the run could not give)."""
    if isinstance(value, dict):
        return {k: _finite(v) for k, v in value.items()}
    if isinstance(value, (list, tuple)):
        return [_finite(v) for v in value]
    if isinstance(value, float) and not math.isfinite(value):
        return None
    return value


def handling_json(study):
    """The content of ``handling.json``: the metrics under the test keys, the dampers, the
    settings, the units of the metrics."""
    from .. import __version__

    units = study.to_pandas().attrs["units"]
    return _finite({
        "generator": f"rollplane {__version__} handling",
        "vehicle": study.vehicle.name, "vehicle_source": study.vehicle.source,
        "dampers": dict(study.dampers),
        **study.metrics,
        "units": units,
        "settings": study.settings,
    })


def metric_table(study, test):
    """One test's metrics as a DataFrame: a row per metric (with its unit), a column per damper
    pair (a vehicle property in every column)."""
    from ..studies.handling import unit_of

    rows = []
    for key, value in study.metrics[test].items():
        if key in ("runs", "notes", "status"):
            continue
        row = {"metric": key, "unit": unit_of(key)}
        for name, label in study.dampers.items():
            row[label] = value.get(name) if isinstance(value, dict) else value
        rows.append(row)
    return pd.DataFrame(rows)


def _figures(study):
    """name -> (builder, title, text)."""
    from ..plots import handling as plots

    st, m, labels = study.settings, study.metrics, dict(study.dampers)
    t = study.tables
    by = lambda test, key, unit: "; ".join(  # noqa: E731
        f"{label} {_fmt(m[test].get(key, {}).get(d))} {unit}".rstrip() for d, label in labels.items())
    scale = max(st["sine_with_dwell"]["scales"])
    top_amp = min(scale * st["A_deg"], st["sine_with_dwell"]["cap_deg"])
    hook_speed = max(st["fishhook"]["speeds_m_s"])
    tilt = m["rollover"].get("tilt_table_angle_deg")
    return {
        "ramp_steer": (lambda: plots.ramp_steer_figure(t["ramp_steer"], labels,
                                                       st["test_speed_m_s"], st["A_deg"],
                                                       st["ramp"]["steer_rate_deg_s"]),
                       TEST_TITLES["ramp_steer"],
                       "Steering-wheel angle, roll and sideslip against lateral acceleration, "
                       f"{st['ramp']['steer_rate_deg_s']:g} deg/s at 80 km/h (quasi-steady; A "
                       f"from the {st['ramp_sis']['steer_rate_deg_s']:g} deg/s ramp of FMVSS 126 "
                       "S7.6). Understeer gradient: "
                       + by("ramp_steer", "understeer_gradient_deg_per_g", "deg/g")
                       + ". Roll gradient: " + by("ramp_steer", "roll_gradient_deg_per_g",
                                                  "deg/g") + "."),
        "step_steer": (lambda: plots.step_steer_figure(t["step_steer"], labels,
                                                       st["test_speed_m_s"],
                                                       st["step"]["steer_deg"]),
                       TEST_TITLES["step_steer"],
                       "Yaw-rate response time (to 90 % of steady, from the 50 % steer point): "
                       + by("step_steer", "yaw_rate_response_time_s", "s")
                       + ". Yaw-rate overshoot: " + by("step_steer", "yaw_rate_overshoot_pct",
                                                       "%")
                       + ". Roll overshoot: " + by("step_steer", "roll_overshoot_pct", "%")
                       + "."),
        "frequency_response": (lambda: plots.frequency_response_figure(
            t["frequency_response"], labels, st["test_speed_m_s"]),
            TEST_TITLES["frequency_response"],
            "Gains and phases from steering-wheel angle to yaw rate and roll by cross-spectral "
            "estimates. Yaw-rate bandwidth (-3 dB): "
            + by("frequency_response", "yaw_rate_bandwidth_Hz", "Hz")
            + ". Yaw-rate phase lag at 1 Hz: "
            + by("frequency_response", "yaw_rate_phase_lag_1Hz_deg", "deg") + "."),
        "sine_with_dwell": (lambda: plots.sine_with_dwell_figure(t["sine_with_dwell"], labels,
                                                                 top_amp),
                            "Sine with dwell at the largest amplitude",
                            f"Steer, yaw rate and lateral acceleration at {top_amp:.3g} deg "
                            f"({scale:g} A, A = {st['A_deg']:.3g} deg), coasting from 80 km/h."),
        "sine_with_dwell_series": (lambda: plots.sine_with_dwell_series_figure(
            t["sine_with_dwell_series"], labels), TEST_TITLES["sine_with_dwell"],
            "Yaw-rate ratios 1.00 s and 1.75 s after completion of steer (limits 35 % and 20 %, "
            "S5.2.1-2) and the lateral displacement 1.07 s after beginning of steer (>= 1.83 m "
            "at 5 A and above, S5.2.3). Largest ratio at 1.75 s: "
            + by("sine_with_dwell", "yaw_ratio_1_75_max", "") + ". Pass: "
            + by("sine_with_dwell", "pass", "") + "."),
        "fishhook": (lambda: plots.fishhook_figure(t["fishhook"], labels, hook_speed),
                     "Fishhook at the highest entry speed",
                     f"Steer, roll, wheel lift and tire loads from {hook_speed / 0.44704:.0f} "
                     "mph, 6.5 A at 720 deg/s with the roll-rate-feedback dwell."),
        "fishhook_series": (lambda: plots.fishhook_series_figure(t["fishhook_series"], labels),
                            TEST_TITLES["fishhook"],
                            "Peak roll and smallest tire load per entry speed (x: two-wheel "
                            "lift, both wheels of a side >= 50.8 mm at once). Two-wheel lift: "
                            + by("fishhook", "two_wheel_lift", "") + "; smallest tire load: "
                            + by("fishhook", "min_tire_load_N", "N") + "."),
        "lane_change": (lambda: plots.lane_change_figure(t["lane_change"], labels,
                                                         st["lane_change"].get("lanes")),
                        TEST_TITLES["lane_change"],
                        "The path of the CG through the course at each speed (Y to the right "
                        "drawn downward). Highest speed without a cone hit: "
                        + by("lane_change", "highest_clean_speed_m_s", "m/s") + "."),
        "tilt_table": (lambda: plots.tilt_table_figure(t["tilt_table"], tilt),
                       "Tilt table",
                       f"Tire loads while gravity tilts slowly in the roll plane; first lift at "
                       f"{_fmt(tilt)} deg (tan = {_fmt(m['rollover'].get('tilt_table_ratio'))}), "
                       f"against SSF = T/2h = {_fmt(m['rollover'].get('ssf'))}."),
    }


def _fmt(value):
    from ..report import format_value

    if value is None:
        return "none"
    if isinstance(value, bool):
        return "yes" if value else "no"
    return format_value(value, 3)


def _write_files(study, folder):
    from .. import report
    from ..plots import save_figure

    figures = {name: entry for name, entry in _figures(study).items() if name in study.tables}
    for name, (build, _, _) in figures.items():
        write_table_and_figure(study.tables[name], build, folder / name, save_figure)
    write_json(folder / "handling.json", handling_json(study))
    tables = [report.Table(metric_table(study, test), caption=TEST_TITLES[test])
              for test in TEST_TITLES if study.metrics[test]]
    intro = report.Text(
        f"{study.vehicle.name}: the handling and rollover tests of HANDLING.md 5 on the "
        "kineto-dynamic full vehicle, two damper pairs side by side (each on all four struts). "
        f"A = {study.settings['A_deg']:.4g} deg (the steering-wheel angle at 0.3 g of the ramp "
        f"steer of '{study.settings['A_from']}') scales the sine with dwell, the fishhook and "
        "the step. Signs: SAE J670 in the plane (y, a_y, yaw rate positive to the right), roll "
        "positive right side down; a right turn rolls the body negative. Every number is in "
        "handling.json, every figure's data in the CSV of the same name.")
    sections = [report.Section("The study", (intro,)),
                report.Section("Metrics", tuple(tables))]
    for name, (_, title, text) in figures.items():
        sections.append(report.Section(title, (
            report.Text(text),
            report.Figure.from_file(folder / f"{name}.png", caption=title,
                                    links=(("data, CSV", f"{name}.csv"),
                                           ("vector image, SVG", f"{name}.svg")))),
            anchor=name))
    from .. import __version__

    facts = (("vehicle", study.vehicle.name), ("dampers", ", ".join(study.dampers.values())),
             ("generated", time.strftime("%Y-%m-%d %H:%M:%S %Z")),
             ("software", f"rollplane {__version__}"))
    report.write_html(folder / "report.html", report.Report(
        "Handling and rollover tests on the full vehicle", tuple(sections),
        subtitle="ISO 4138, ISO 7401, FMVSS 126, NHTSA fishhook, ISO 3888-2 and the tilt table "
                 "by 'rollplane handling'", facts=facts))
    summary = report.Report(f"rollplane handling: {study.vehicle.name}", (
        report.Section("Run", (intro,)), report.Section("Metrics", tuple(tables)),
        report.Section("Figures", (report.Bullets(tuple(
            f"{title}: {name}.png / {name}.svg, data {name}.csv"
            for name, (_, title, _) in figures.items())),))),
        subtitle="Full report with figures: report.html; all numbers: handling.json.")
    report.write_markdown(folder / "summary.md", summary)
    write_atomic(folder / MARKER_FILE, lambda h: h.write(f"rollplane {__version__} handling\n"))
