"""Output folders of ``rollplane compare`` and ``rollplane calibrate`` (docs/calibration.md).

Every file of a folder is written into a hidden temporary folder next to it, which then replaces
the folder as a whole (the pattern of ``rollplane reproduce``): a failure leaves nothing behind,
and an earlier result of the same command is replaced only when the new one is complete.

``compare``: ``metrics.csv``, ``metrics.json``, ``overlay_<run>.png|svg``, ``report.html``.
``calibrate``: ``vehicle_fitted.toml``, ``calibration.json``, ``parameters.csv``,
``correlation.csv``, ``residuals.csv``, ``metrics.csv``, ``overlay_<run>.png|svg`` (measured,
start and fitted model), ``correlation.png|svg``, ``report.html``.
"""
from __future__ import annotations

import re
from datetime import datetime, timezone

from . import __version__
from . import report as rep
from .results import write_atomic, write_json
from .outputs import check_output_folder
from .outputs import write_folder as _write_folder

COMPARE_MARKER = ".rollplane-compare"
CALIBRATE_MARKER = ".rollplane-calibrate"
FITTED_VEHICLE_FILE = "vehicle_fitted.toml"


def check_folder(out, command):
    """Refuse ``out`` unless it is new, empty or an earlier result of ``command`` (ValueError)."""
    check_output_folder(out, _marker(command), command)


def _marker(command):
    return {"compare": COMPARE_MARKER, "calibrate": CALIBRATE_MARKER}[command]


def write_folder(out, command, write_files):
    """Build a folder with ``write_files(folder)`` and put it at ``out`` atomically.

    Parameters
    ----------
    out : str or Path
    command : {"compare", "calibrate"}
    write_files : callable
        Writes every file into the folder it is given.

    Returns
    -------
    Path
    """
    def write_with_marker(folder):
        write_files(folder)
        write_atomic(folder / _marker(command),
                     lambda handle: handle.write(f"rollplane {__version__} {command}\n"))

    return _write_folder(out, write_with_marker, _marker(command), command)


def file_stem(name):
    """A run name as a safe file-name part."""
    return re.sub(r"[^A-Za-z0-9_.-]+", "_", name).strip("._") or "run"


def _write_csv(path, frame):
    write_atomic(path, lambda handle: frame.to_csv(handle, index=False, float_format="%.10g"))


def _overlays(runs, curve_sets, folder, titles):
    """Write ``overlay_<run>`` figures (``overlay_<run>_<k>`` for more than
    :data:`~rollplane.plots.calibrate.MAX_CHANNELS_PER_FIGURE` channels); returns report
    Figures."""
    from .plots import save_figure
    from .plots.calibrate import MAX_CHANNELS_PER_FIGURE, overlay_figure

    figures = []
    for run, curves, title in zip(runs, curve_sets, titles):
        names = run.channel_names
        groups = [names[i:i + MAX_CHANNELS_PER_FIGURE]
                  for i in range(0, len(names), MAX_CHANNELS_PER_FIGURE)]
        for k, group in enumerate(groups, 1):
            stem = f"overlay_{file_stem(run.name)}" + (f"_{k}" if len(groups) > 1 else "")
            caption = title + (f" ({k}/{len(groups)})" if len(groups) > 1 else "")
            save_figure(overlay_figure(run, curves, caption, group), folder / stem)
            links = (("SVG", f"{stem}.svg"),)
            if run.source != "arrays":
                links += (("measured data", run.source),)
            figures.append(rep.Figure.from_file(folder / f"{stem}.png", caption=caption,
                                                links=links))
    return figures


def _metrics_table(metrics):
    import pandas as pd

    frame = pd.DataFrame(metrics)
    return frame.rename(columns={"rms_error": "RMS error", "peak_error": "peak error",
                                 "nrms_error": "RMS error / range", "correlation": "correlation",
                                 "measured_peak": "measured peak", "model_peak": "model peak",
                                 "n_samples": "samples"})


def _run_bullets(settings):
    items = []
    for run in settings["runs"]:
        inputs = ", ".join(f"{k}: {v}" for k, v in run["inputs"].items())
        ignored = run.get("ignored_channels") or []
        items.append(f"{run['name']} ({run['source']}, {run.get('kind', 'road')} run): "
                     f"{run['samples']} samples over {run['duration_s']:.4g} s; inputs "
                     f"{inputs}; measured {', '.join(run['channels'])}"
                     + (f"; {len(ignored)} channel(s) of the file not mapped, ignored: "
                        f"{', '.join(ignored[:20])}{' ...' if len(ignored) > 20 else ''}"
                        if ignored else ""))
    return rep.Bullets(tuple(items))


def _generated():
    return (f"rollplane {__version__}, "
            f"{datetime.now(timezone.utc).strftime('%Y-%m-%d %H:%M UTC')}")


# --- compare ---------------------------------------------------------------------------------

def write_comparison(comparison, out):
    """Write the folder of ``rollplane compare`` (module docstring); returns its path."""
    def write_files(folder):
        frame = comparison.to_pandas()
        _write_csv(folder / "metrics.csv", frame)
        write_json(folder / "metrics.json", {"metrics": comparison.metrics,
                                             "settings": comparison.settings,
                                             "generator": _generated()})
        titles = [f"run {run.name}: measured and model ({comparison.settings['preset']} preset)"
                  for run in comparison.runs]
        curves = [{"model": predicted} for predicted in comparison.predictions()]
        figures = _overlays(comparison.runs, curves, folder, titles)
        s = comparison.settings
        page = rep.Report(
            f"rollplane compare: {s['vehicle_name']}",
            subtitle="The model driven by the measured inputs, against the measured outputs",
            facts=(("vehicle", s["vehicle"]), ("damper", s["damper"]), ("preset", s["preset"]),
                   ("runs", ", ".join(r.name for r in comparison.runs)),
                   ("generated", _generated())),
            sections=(
                rep.Section("Error per channel", (
                    rep.Text("Model minus measurement at the measured sample times. RMS error "
                             "/ range: the RMS error over the measured peak-to-peak range; "
                             "correlation: Pearson's, of the two signals."),
                    rep.Table(_metrics_table(comparison.metrics), caption="metrics.csv"))),
                rep.Section("Overlays", tuple(figures)),
                rep.Section("Runs", (_run_bullets(s),)),
            ))
        rep.write_html(folder / "report.html", page)

    return write_folder(out, "compare", write_files)


# --- calibrate -------------------------------------------------------------------------------

def write_calibration(result, out):
    """Write the folder of ``rollplane calibrate`` (module docstring); returns its path."""
    import pandas as pd

    from .calibrate import CONFIDENCE, CORRELATION_LIMIT, RELATIVE_CI_LIMIT, vehicle_toml
    from .plots import save_figure
    from .plots.calibrate import correlation_figure

    def write_files(folder):
        sources = ", ".join(run.source for run in result.runs)
        header = (f"{result.vehicle_data['name']}\n"
                  f"Fitted by rollplane calibrate ({_generated()}) to {sources};\n"
                  f"fitted: {', '.join(result.names)} (see calibration.json for the "
                  "intervals).\nValues are SI numbers (kg, m, N, s, rad).")
        text = vehicle_toml(result.vehicle_data, header)
        write_atomic(folder / FITTED_VEHICLE_FILE, lambda handle: handle.write(text))
        data = result.to_dict()
        data["generator"] = _generated()
        data["fitted_vehicle"] = FITTED_VEHICLE_FILE
        write_json(folder / "calibration.json", data)
        _write_csv(folder / "parameters.csv", result.to_pandas())
        corr = result.correlation_frame()
        write_atomic(folder / "correlation.csv",
                     lambda handle: corr.to_csv(handle, float_format="%.6g"))
        _write_csv(folder / "residuals.csv", result.residuals_frame())
        start_rows, fitted_rows = result.metrics("start"), result.metrics("fitted")
        metrics = pd.DataFrame([{**{k: f[k] for k in ("run", "channel", "unit")},
                                 "rms_error_start": s["rms_error"],
                                 "rms_error_fitted": f["rms_error"],
                                 "peak_error_fitted": f["peak_error"],
                                 "nrms_error_fitted": f["nrms_error"],
                                 "correlation_fitted": f["correlation"]}
                                for s, f in zip(start_rows, fitted_rows)])
        _write_csv(folder / "metrics.csv", metrics)
        save_figure(correlation_figure(result.names, result.correlation, CORRELATION_LIMIT),
                    folder / "correlation")
        curves = [{"start": start, "fitted": fitted}
                  for start, fitted in zip(result.predictions("start"),
                                           result.predictions("fitted"))]
        titles = [f"run {run.name}: measured, model at the start and fitted values"
                  for run in result.runs]
        figures = _overlays(result.runs, curves, folder, titles)
        page = _calibration_report(result, figures, metrics, CONFIDENCE, CORRELATION_LIMIT,
                                   RELATIVE_CI_LIMIT, folder)
        rep.write_html(folder / "report.html", page)

    return write_folder(out, "calibrate", write_files)


def _calibration_report(result, figures, metrics, confidence, corr_limit, ci_limit, folder):
    import pandas as pd

    rows = []
    for p in result.parameters:
        half = None if p.ci_high is None else 0.5 * (p.ci_high - p.ci_low)
        rows.append({"parameter": p.name, "unit": p.unit, "start": p.start, "fitted": p.value,
                     f"{100 * confidence:.0f} % low": p.ci_low,
                     f"{100 * confidence:.0f} % high": p.ci_high,
                     "± [%]": None if half is None or p.value == 0 else 100 * half / abs(p.value),
                     "identifiable": p.identifiable, "note": p.note or "\u2014"})
    table = pd.DataFrame(rows)
    flagged = [f"{p.name}: {p.note}" for p in result.parameters if not p.identifiable]
    verdict = (rep.Text("Every fitted parameter is determined by the data (no correlation "
                        f"above {corr_limit:g} in magnitude, every interval narrower than "
                        f"{100 * ci_limit:.0f} % of its value).") if not flagged else
               rep.Bullets(tuple(["NOT IDENTIFIABLE from these data (fix it, or measure a run "
                                  "that excites it):"] + flagged)))
    if result.excluded:
        verdict_blocks = (verdict, rep.Bullets(tuple(
            f"run {run}, channel {channel}: {why}" for (run, channel), why in
            result.excluded.items())))
    else:
        verdict_blocks = (verdict,)
    s = result.settings
    held = ", ".join(f"{k} = {v:.6g}" for k, v in {**s["held"], **s["fixed"]}.items()) or "none"
    method = rep.Text(
        "Bounded nonlinear least squares (SciPy least_squares, trust-region reflective) on the "
        "weighted residuals (model - measured) / sigma of every measured channel at the "
        "measured sample times, the model driven by the measured inputs from static "
        f"equilibrium at the first sample. Weights: {s['weighting']} "
        "(sigma per channel in calibration.json, 'weights'). Covariance s^2 (J^T J)^-1 with J "
        "the Jacobian of the weighted residuals at the solution (central differences) and "
        f"s^2 the residual variance ({result.residual_std ** 2:.4g}, {result.dof} degrees of "
        f"freedom); {100 * confidence:.0f} % intervals from Student's t. The intervals assume "
        "independent residuals: where the residuals show a pattern (model error, filtered "
        "noise) they are optimistic.\n\nHeld at a value: " + held + ".")
    corr_png = folder / "correlation.png"
    page = rep.Report(
        f"rollplane calibrate: {result.vehicle_data['name']}",
        subtitle="Vehicle parameters fitted to measured runs",
        facts=(("vehicle", s["vehicle"]), ("preset", s["preset"]),
               ("runs", ", ".join(r.name for r in result.runs)),
               ("fitted", ", ".join(result.names)),
               ("cost start -> fitted", f"{result.start_cost:.6g} -> {result.cost:.6g}"),
               ("converged", f"{'yes' if result.converged else 'NO'} ({result.message}, "
                             f"{result.nfev} evaluations)"),
               ("all identifiable", "yes" if result.identifiable else "NO"),
               ("fitted vehicle", FITTED_VEHICLE_FILE), ("generated", _generated())),
        sections=(
            rep.Section("Fitted parameters", (
                rep.Table(table, caption="parameters.csv (SI units)", digits=5),
                *verdict_blocks)),
            rep.Section("Correlation of the estimates", (
                rep.Figure.from_file(corr_png, caption="Correlation matrix (correlation.csv); "
                                     f"|r| > {corr_limit:g}: the data cannot separate the two",
                                     links=(("SVG", "correlation.svg"),)),)),
            rep.Section("Error per channel", (
                rep.Table(metrics, caption="metrics.csv: model - measured, at the start and "
                                           "fitted values"),)),
            rep.Section("Overlays", tuple(figures)),
            rep.Section("Runs", (_run_bullets(s),)),
            rep.Section("Method", (method,)),
        ))
    return page
