"""The data of the handling study's figures (:mod:`rollplane.studies.handling`): tidy DataFrames,
one row per sample (or per run, or per frequency), a ``damper`` column; no plotting here."""
from __future__ import annotations

import numpy as np
import pandas as pd

CORNERS = ("FL", "FR", "RL", "RR")
FIGURES = ("ramp_steer", "step_steer", "frequency_response", "sine_with_dwell",
           "sine_with_dwell_series", "fishhook", "fishhook_series", "lane_change", "tilt_table")


def _history(result, columns, **labels):
    frame = pd.DataFrame({"t": result.time, **{c: np.asarray(result[c], float) for c in columns}})
    for i, (key, value) in enumerate(labels.items()):
        frame.insert(i, key, value)
    return frame


def _cases(runs, test):
    return [(d, case, r) for (t, d, case), r in runs.items() if t == test]


def figure_tables(runs, dampers, curves, metrics=None):
    """``{figure: DataFrame}`` for :data:`FIGURES` from the study's runs.

    Parameters
    ----------
    runs : mapping (test, damper, case) -> SimulationResult
    dampers : sequence of str
    curves : mapping damper -> DataFrame of the frequency response
    """
    tables = {}
    steer = ("delta_sw_deg", "a_y", "r_deg_s", "roll_deg", "beta_deg")
    present = {test for test, _, _ in runs}
    for test in ("ramp_steer", "step_steer"):
        if test in present:
            tables[test] = pd.concat([_history(r, steer, damper=d)
                                      for d, _, r in _cases(runs, test)], ignore_index=True)
    if curves:
        tables["frequency_response"] = pd.concat(
            [c.assign(damper=d)[["damper", *c.columns]] for d, c in curves.items()],
            ignore_index=True)
    if "sine_with_dwell" in present:
        swd = _cases(runs, "sine_with_dwell")
        top = max(case for _, case, _ in swd)
        tables["sine_with_dwell"] = pd.concat(
            [_history(r, ("delta_sw_deg", "r_deg_s", "a_y", "roll_deg"), damper=d, scale_A=case)
             for d, case, r in swd if case == top], ignore_index=True)
    if "fishhook" in present:
        hooks = _cases(runs, "fishhook")
        fastest = max(case for _, case, _ in hooks)
        tables["fishhook"] = pd.concat(
            [_history(r, ("delta_sw_deg", "roll_deg", "roll_rate_deg_s",
                          *(f"lift_{c}_m" for c in CORNERS), *(f"F_z{c}" for c in CORNERS)),
                      damper=d, speed_m_s=case)
             for d, case, r in hooks if case == fastest], ignore_index=True)
    if "lane_change" in present:
        tables["lane_change"] = pd.concat(
            [_history(r, ("X", "Y", "psi_deg", "delta_sw_deg"), damper=d, speed_m_s=case)
             for d, case, r in _cases(runs, "lane_change")], ignore_index=True)
    if "rollover" in present:
        tables["tilt_table"] = pd.concat(
            [_history(r, ("tilt_deg", *(f"F_z{c}" for c in CORNERS)), damper=d)
             for d, _, r in _cases(runs, "rollover")], ignore_index=True)
    if metrics is not None:
        tables.update(series_tables(metrics))
    return tables


def series_tables(metrics):
    """The per-run rows of the sine with dwell (per amplitude) and the fishhook (per speed)."""
    out = {}
    for figure, test in (("sine_with_dwell_series", "sine_with_dwell"),
                         ("fishhook_series", "fishhook")):
        if "runs" not in metrics[test]:
            continue
        rows = [{"damper": d, **row} for d, series in metrics[test]["runs"].items()
                for row in series]
        out[figure] = pd.DataFrame(rows)
    return out
