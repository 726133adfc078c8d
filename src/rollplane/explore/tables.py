"""The explorer's tables as HTML text: the peaks of dampers A and B and a steering test's metrics.

Pure functions of results (:mod:`.case` computes the values); every value cell carries its exact
value in ``data-value`` (``repr``), which the tests read, and shows it to four significant digits.
"""
from __future__ import annotations

import html

from . import case as cs

# |peak| in display units below which a measure is a numerical zero (the roll of a symmetric
# input, ~1e-15 deg): no B-vs-A change is computed from rounding noise
PEAK_FLOOR = 1e-9
TEST_NAMES = {"step-steer": "step steer (ISO 7401)", "sine-dwell": "sine with dwell (FMVSS 126)"}


def peaks_table(results, damper_values, selected, run):
    """The signed peak of every measure of A's model for A and B, the change of |peak| from A to
    B [%] and the dampers' descriptions; ``selected`` measures are marked, ``run`` is the run's
    number."""
    peaks = {k: cs.measure_peaks(results[k]) for k in "AB"}
    rows = []
    for name in cs.result_measures(results["A"]):
        a, b = peaks["A"][name], peaks["B"][name]
        if abs(a) > PEAK_FLOOR:
            change = (abs(b) - abs(a)) / abs(a) * 100.0
            klass = "rp-lower" if change < 0 else "rp-higher"
            diff = f"<span class='{klass}'>{change:+.1f}</span>"
            diff_value = repr(change)
        else:
            diff, diff_value = "&ndash;", ""
        rows.append(
            f"<tr class='{'rp-selected' if name in selected else ''}'>"
            f"<td>{html.escape(cs.measure_title(name))}</td>"
            f"<td data-peak='{name}' data-damper='A' data-value='{a!r}'>{a:.4g}</td>"
            f"<td data-peak='{name}' data-damper='B' data-value='{b!r}'>{b:.4g}</td>"
            f"<td data-diff='{name}' data-value='{diff_value}'>{diff}</td></tr>")
    desc = {k: html.escape(cs.describe_damper(damper_values[k])) for k in "AB"}
    return (f"<table data-run='{run}'><tr><th>measure</th><th>A</th><th>B</th>"
            f"<th>B vs A [%]</th></tr>{''.join(rows)}</table>"
            f"<p class='rp-note'>A: {desc['A']}<br>B: {desc['B']}</p>")


def metrics_table(case, results, run):
    """A steering test's metrics of A and B (:func:`.case.steering_metrics`: the peaks and the
    handling study's metrics of the run); '-' where a run does not hold one."""
    values = {k: cs.steering_metrics(case, results[k]) for k in "AB"}
    rows = []
    for key, (label, unit) in cs.STEERING_METRICS[case.input].items():
        cells = []
        for k in "AB":
            v = values[k][key]
            text = "&ndash;" if v is None else f"{v:.4g}"
            cells.append(f"<td data-metric='{key}' data-damper='{k}' "
                         f"data-value='{'' if v is None else repr(v)}'>{text}</td>")
        title = label if unit == "-" else f"{label} [{unit}]"
        rows.append(f"<tr><td>{html.escape(title)}</td>{''.join(cells)}</tr>")
    return (f"<table class='rp-metrics' data-run='{run}'><tr><th>{TEST_NAMES[case.input]}</th>"
            f"<th>A</th><th>B</th></tr>{''.join(rows)}</table><p></p>")
