"""Figures of random roads and ride comfort (ROADS.md): road tracks and spectra, ride spectra,
ride time histories and ride maps over speed and road class.

Every function takes data already computed by :mod:`rollplane.ride` (no physics here) and
returns a matplotlib Figure; save it with :func:`rollplane.plots.save_figure`. A damper has the
same colour in every figure (:func:`rollplane.plots.damper_colour`); time-domain results are solid
lines, frequency-domain (linear model) results dashed.
"""
from __future__ import annotations

import numpy as np
import matplotlib.pyplot as plt

from . import damper_colour
from . import damper_label

METHOD_STYLES = {"time": "-", "frequency": "--"}
METHOD_TEXT = {"time": "time domain (nonlinear)",
               "frequency": "frequency domain (linear, energy-equiv. damper)"}
TRACK_COLOURS = {"L": "#1f77b4", "R": "#ff7f0e"}
# smallest y range of a ride-map panel, per measure: a fraction of time of 1e-90 (the Gaussian
# estimate on a smooth road) is shown as the zero it is in practice
MIN_Y_RANGE = {"liftoff_fraction_L": 0.01, "liftoff_fraction_R": 0.01}
AXIS_TEXT = {
    "vertical": ("vertical acceleration, Wk", "m/s^2"),
    "lateral": ("lateral specific force, Wd", "m/s^2"),
    "roll": ("roll acceleration, We", "rad/s^2"),
    # full vehicle (FULLCAR.md 6)
    "longitudinal": ("longitudinal specific force, Wd", "m/s^2"),
    "pitch": ("pitch acceleration, We", "rad/s^2"),
}


def _grid(ax):
    ax.grid(True, which="both", alpha=0.25)


def road_figure(table, spectra, title):
    """Both tracks of a road, their estimated PSDs against the class line, their coherence.

    Parameters
    ----------
    table : pandas.DataFrame
        ``x_m, z_L_m, z_R_m`` [m] (:meth:`rollplane.ride.RoadInput.table`).
    spectra : dict
        :func:`rollplane.ride.road_spectra` (``n``, ``psd_L``, ``psd_R``, ``coherence`` and,
        for a random road, ``psd_model``, ``coherence_model``).
    title : str
        Figure title.
    """
    fig = plt.figure(figsize=(11, 9), constrained_layout=True)
    grid = fig.add_gridspec(2, 2, height_ratios=(1.0, 1.3))
    ax_z = fig.add_subplot(grid[0, :])
    ax_psd = fig.add_subplot(grid[1, 0])
    ax_coh = fig.add_subplot(grid[1, 1])
    x = table["x_m"].to_numpy()
    for side, name in (("L", "left"), ("R", "right")):
        ax_z.plot(x, 1e3 * table[f"z_{side}_m"].to_numpy(), lw=0.7, color=TRACK_COLOURS[side],
                  label=f"{name} track")
    ax_z.set_xlabel("distance x [m]")
    ax_z.set_ylabel("elevation z [mm]")
    ax_z.set_title("road profile (both tracks)", fontsize=10.5)
    ax_z.legend(loc="upper right", fontsize=9)
    _grid(ax_z)

    n = spectra["n"]
    band = spectra.get("band_cycles_per_m")
    sel = n > 0
    for side, name in (("L", "left"), ("R", "right")):
        ax_psd.loglog(n[sel], spectra[f"psd_{side}"][sel], lw=0.9, color=TRACK_COLOURS[side],
                      label=f"{name} track (Welch estimate)")
    if "psd_model" in spectra:
        model = spectra["psd_model"]
        inside = sel & (model > 0)
        ax_psd.loglog(n[inside], model[inside], "k--", lw=1.4, label="ISO 8608 class line")
        ax_psd.set_ylim(0.1 * model[inside].min(), 10.0 * model[inside].max())
    ax_psd.set_xlabel("spatial frequency n [cycles/m]")
    ax_psd.set_ylabel("displacement PSD G_d [m^3]")
    ax_psd.set_title(f"track PSDs (one-sided; Welch segments of {spectra['segment_m']:.0f} m)",
                     fontsize=10.5)
    ax_psd.legend(fontsize=8.5, loc="lower left")
    _grid(ax_psd)

    n_coh = spectra["n_coherence"]
    sel = n_coh > 0
    if band is not None:
        sel &= (n_coh >= band[0]) & (n_coh <= band[1])  # no road content outside the band
    ax_coh.semilogx(n_coh[sel], spectra["coherence"][sel], lw=0.9, color="0.3",
                    label=f"estimate (Welch, {spectra['coherence_segments']} segments)")
    if "coherence_model" in spectra:
        ax_coh.semilogx(n_coh[sel], spectra["coherence_model"][sel], "k--", lw=1.4,
                        label="model (ROADS.md 2)")
    ax_coh.set_ylim(-0.02, 1.05)
    ax_coh.set_xlabel("spatial frequency n [cycles/m]")
    ax_coh.set_ylabel("magnitude-squared coherence gamma^2 [-]")
    ax_coh.set_title("left/right coherence (estimate biased up by ~1/segments)", fontsize=10.5)
    ax_coh.legend(fontsize=8.5, loc="lower left")
    _grid(ax_coh)
    if band is not None:
        for ax in (ax_psd, ax_coh):
            ax.set_xlim(0.7 * band[0], 1.5 * band[1])
    fig.suptitle(title)
    return fig


def ride_spectra_figure(spectra, damper, title, measures=None):
    """PSDs of the frequency-weighted seat signals: time domain (Welch) and linear model.

    Parameters
    ----------
    spectra : dict
        ``RideAnalysis.spectra``: ``"time"`` and/or ``"frequency"``, each with ``f`` [Hz] and
        per axis ``vertical``, ``lateral``, ``roll`` (full vehicle: also ``longitudinal``,
        ``pitch``, a panel each) the weighted one-sided PSD.
    damper : str
        Damper name (colour and legend).
    title : str
        Figure title.
    measures : dict, optional
        ``RideAnalysis.measures`` (method -> measures): the weighted RMS values go in the legend.
    """
    names = [axis for axis in AXIS_TEXT if all(axis in spectra[m] for m in spectra)]
    fig, axes = plt.subplots(1, len(names), figsize=(4.7 * len(names), 4.6),
                             constrained_layout=True)
    colour = damper_colour(damper)
    for ax, axis in zip(np.atleast_1d(axes), names):
        text, unit = AXIS_TEXT[axis]
        for method in ("time", "frequency"):
            if method not in spectra:
                continue
            f = spectra[method]["f"]
            psd = spectra[method][axis]
            sel = (f > 0) & (f <= 80.0)
            label = f"{method} domain"
            key = f"a_w_{axis}_{'rad' if axis in ('roll', 'pitch') else 'm'}_s2"
            if measures and key in measures.get(method, {}):
                label += f": a_w {measures[method][key]:.3f} {unit}"
            ax.loglog(f[sel], psd[sel], METHOD_STYLES[method], lw=1.0 if method == "time" else 1.5,
                      color=colour if method == "time" else "k", label=label)
        top = max(np.max(spectra[m][axis]) for m in spectra)
        if top > 0:
            ax.set_ylim(top * 1e-5, top * 3)
        ax.set_xlim(0.2, 80.0)
        ax.set_xlabel("frequency f [Hz]")
        ax.set_ylabel(f"weighted PSD [({unit})^2/Hz]")
        ax.set_title(text, fontsize=10.5)
        ax.legend(fontsize=8.5, loc="lower left")
        _grid(ax)
    notes = {"time": "time domain: nonlinear model, Welch estimate",
             "frequency": "frequency domain: linear model with the energy-equivalent damper"}
    note = "\n" + "; ".join(notes[m] for m in ("time", "frequency") if m in spectra)
    fig.suptitle(f"{title} — damper {damper_label(damper)}{note}", fontsize=11)
    return fig


def ride_timeseries_figure(frame, lead_in_s, damper, title):
    """Time histories of one ride run: road, seat signals (raw and weighted), roll, tires,
    travel, camber.

    Parameters
    ----------
    frame : pandas.DataFrame
        :func:`rollplane.ride.ride_timeseries`.
    lead_in_s : float
        End of the lead-in [s] (shaded: excluded from the measures).
    damper : str
        Damper name (colour).
    title : str
        Figure title.
    """
    panels = (
        (("z_0L", "z_0R"), 1e3, "road elevation [mm]", ("left", "right")),
        (("seat_z_ddot", "a_w_vertical"), 1.0, "seat vertical acc. [m/s^2]",
         ("unweighted", "Wk weighted")),
        (("seat_f_y", "a_w_lateral"), 1.0, "seat lateral specific force [m/s^2]",
         ("unweighted", "Wd weighted")),
        (("roll_deg",), 1.0, "roll angle [deg]", ("roll",)),
        (("F_tL", "F_tR"), 1e-3, "tire vertical force [kN]", ("left", "right")),
        (("travel_L", "travel_R"), 1e3, "strut travel from static [mm]\n(compression +)",
         ("left", "right")),
        (("camber_L_deg", "camber_R_deg"), 1.0, "camber variation [deg]", ("left", "right")),
        (("a_w_roll",), 1.0, "We-weighted roll acc. [rad/s^2]", ("We weighted",)),
    )
    if "z_0FL" in frame:   # the full vehicle (FULLCAR.md 6): four wheels, pitch
        wheels = ("FL", "FR", "RL", "RR")
        panels = (
            (("z_0FL", "z_0FR"), 1e3, "road elevation [mm]", ("left", "right")),
            panels[1], panels[2],
            (("seat_f_x", "a_w_longitudinal"), 1.0, "seat longitudinal specific force [m/s^2]",
             ("unweighted", "Wd weighted")),
            (("roll_deg", "pitch_deg"), 1.0, "roll and pitch angles [deg]", ("roll", "pitch")),
            (tuple(f"F_t{c}" for c in wheels), 1e-3, "tire vertical force [kN]", wheels),
            (tuple(f"travel_{c}" for c in wheels), 1e3,
             "strut travel from static [mm]\n(compression +)", wheels),
            (("a_w_roll", "a_w_pitch"), 1.0, "We-weighted roll, pitch acc. [rad/s^2]",
             ("roll", "pitch")),
        )
    fig, axes = plt.subplots(4, 2, figsize=(13, 11), sharex=True, constrained_layout=True)
    t = frame["t"].to_numpy()
    colour = damper_colour(damper)
    for ax, (names, scale, ylabel, labels) in zip(axes.T.flat, panels):
        for i, (name, label) in enumerate(zip(names, labels)):
            if len(names) == 1:
                c = colour
            elif name in ("z_0L", "F_tL", "travel_L", "camber_L_deg", "z_0FL"):
                c = TRACK_COLOURS["L"]
            elif name in ("z_0R", "F_tR", "travel_R", "camber_R_deg", "z_0FR"):
                c = TRACK_COLOURS["R"]
            elif len(names) > 2 or name == "pitch_deg" or name == "a_w_pitch":
                c = f"C{i}"
            else:
                c = "0.6" if i == 0 else colour
            # rasterized: a long run has ~1e5 points per line (the SVG stays small)
            ax.plot(t, scale * frame[name].to_numpy(), lw=0.6, color=c, label=label,
                    rasterized=True)
        ax.axvspan(t[0], lead_in_s, color="0.85", zorder=0)
        ax.set_ylabel(ylabel, fontsize=9)
        ax.legend(fontsize=8, loc="upper right", ncol=2)
        _grid(ax)
    for ax in axes[-1]:
        ax.set_xlabel("time [s] (shaded: lead-in, not measured)")
    fig.suptitle(f"{title} — damper {damper_label(damper)}")
    return fig


def ride_map_figure(frame, measure, label, unit, dampers):
    """One measure of a ride map against speed: a panel per road class, a line per damper
    (solid: time domain, dashed: frequency domain).

    Parameters
    ----------
    frame : pandas.DataFrame
        :func:`rollplane.ride.ride_map` (columns ``road_class``, ``speed_m_s``, ``damper``,
        ``method`` and ``measure``).
    measure : str
        The column to plot.
    label, unit : str
        Its description and unit.
    dampers : sequence of str
        Damper names, in legend order.
    """
    dampers = list(dampers)
    # lengths are shown in mm (SI inside, mm at the edges)
    scale, unit = (1e3, "mm") if unit == "m" else (1.0, unit)
    classes = list(dict.fromkeys(frame["road_class"]))
    ncols = min(3, len(classes))
    nrows = -(-len(classes) // ncols)
    fig, axes = plt.subplots(nrows, ncols, figsize=(4.6 * ncols, 3.6 * nrows + 0.6),
                             squeeze=False, constrained_layout=True)
    methods = [m for m in ("time", "frequency") if m in set(frame["method"])]
    for ax, road_class in zip(axes.flat, classes):
        sub = frame[frame["road_class"] == road_class]
        for method in methods:
            drawn = []  # (values, names): dampers with identical curves share one line
            for name in dampers:
                rows = sub[(sub["damper"] == name) & (sub["method"] == method)]
                rows = rows.sort_values("speed_m_s")
                if rows.empty or measure not in rows:
                    continue
                speeds = rows["speed_m_s"].to_numpy(dtype=float)
                values = scale * rows[measure].to_numpy(dtype=float)
                for curve in drawn:
                    if (curve[0].shape == speeds.shape and np.array_equal(curve[0], speeds)
                            and np.allclose(curve[1], values, rtol=1e-9, atol=0.0,
                                            equal_nan=True)):
                        curve[2].append(name)
                        break
                else:
                    drawn.append((speeds, values, [name]))
            for speeds, values, names in drawn:
                shared = len(names) > 1
                colour = "k" if shared else damper_colour(names[0], dampers.index(names[0]))
                text = (" = ".join(damper_label(n) for n in names) if shared
                        else damper_label(names[0]))
                ax.plot(speeds, values, METHOD_STYLES[method],
                        marker="o" if method == "time" else None, ms=3.5, color=colour, lw=1.4,
                        label=f"{text}, {method}")
        ax.set_title(f"ISO 8608 class {road_class}", fontsize=10.5)
        ax.set_xlabel("speed V [m/s]")
        ax.set_ylabel(f"[{unit}]")
        ax.set_ylim(bottom=0.0)
        if measure in MIN_Y_RANGE:
            ax.set_ylim(top=max(ax.get_ylim()[1], MIN_Y_RANGE[measure]))
        _grid(ax)
    for ax in list(axes.flat)[len(classes):]:
        ax.set_visible(False)
    handles, labels = {}, []
    for ax in axes.flat:
        for handle, text in zip(*ax.get_legend_handles_labels()):
            if text not in handles:
                handles[text] = handle
                labels.append(text)
    handles = [handles[text] for text in labels]
    fig.legend(handles, labels, loc="outside lower center", ncol=min(6, len(labels)),
               fontsize=8.5)
    fig.suptitle(f"{label} [{unit}] over speed and road class")
    return fig
