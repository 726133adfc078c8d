"""Figures of the linear analysis: Bode plots of the road-to-output frequency responses."""
from __future__ import annotations

from . import plt  # pyplot with the Agg backend, set up by the package

# one style per road excitation (the same in every Bode figure)
EXCITATION_STYLES = {
    "inphase": {"color": "#1f77b4", "linestyle": "-", "label": "in phase (heave)"},
    "antiphase": {"color": "#d62728", "linestyle": "-", "label": "anti phase (roll)"},
    "left": {"color": "#2ca02c", "linestyle": "--", "label": "left wheel only", "zorder": 3},
    # drawn wide and light under the left one: on a symmetric vehicle their magnitudes coincide
    "right": {"color": "#ff7f0e", "linestyle": "-", "label": "right wheel only", "lw": 3.0,
              "alpha": 0.55, "zorder": 2},
    # full vehicle: one axle only (no wheelbase delay)
    "front": {"color": "#9467bd", "linestyle": ":", "label": "front axle only", "lw": 1.8},
    "rear": {"color": "#8c564b", "linestyle": ":", "label": "rear axle only", "lw": 1.8},
}
_FALLBACK = {"color": "#7f7f7f", "linestyle": "-."}


def _per_metre(unit):
    if unit == "-":
        return "1/m"
    return f"({unit})/m" if "/" in unit or " " in unit else f"{unit}/m"


def bode_figure(response, modes=None, title=None):
    """Magnitude and phase of every output against frequency, one row per output.

    Parameters
    ----------
    response : rollplane.linear.FrequencyResponse
    modes : list of rollplane.linear.Mode, optional
        Natural frequencies drawn as dotted vertical lines, named on the top row.
    title : str, optional

    Returns
    -------
    matplotlib.figure.Figure
    """
    n = len(response.output_names)
    fig, axes = plt.subplots(n, 2, figsize=(12, 2.9 * n + 0.8), sharex=True, squeeze=False,
                             constrained_layout=True)
    f = response.frequency
    for row, (name, unit) in enumerate(zip(response.output_names, response.output_units)):
        ax_mag, ax_phase = axes[row]
        zero = []
        for excitation in response.excitations:
            style = dict(EXCITATION_STYLES.get(excitation, {**_FALLBACK, "label": excitation}))
            label = style.pop("label")
            style.setdefault("lw", 1.4)
            if response.is_zero(name, excitation):
                zero.append(label)
                continue
            ax_mag.loglog(f, response.magnitude(name, excitation), label=label, **style)
            ax_phase.semilogx(f, response.phase_deg(name, excitation), label=label, **style)
        ax_mag.set_ylabel(f"|{name}| / z0 [{_per_metre(unit)}]")
        ax_phase.set_ylabel(f"phase of {name} [deg]")
        if zero:
            ax_mag.set_title("zero at every frequency: " + ", ".join(zero), loc="left",
                             fontsize=8, color="0.35")
        for ax in (ax_mag, ax_phase):
            ax.grid(True, which="both", alpha=0.3)
            for mode in modes or ():
                if f[0] <= mode.natural_frequency <= f[-1]:
                    ax.axvline(mode.natural_frequency, color="0.5", lw=0.8, ls=":")
        low, high = ax_phase.get_ylim()
        span = high - low
        ax_phase.yaxis.set_major_locator(
            plt.MultipleLocator(90 if span <= 540 else 180 if span <= 1080 else 360))
    for ax in axes[-1]:
        ax.set_xlabel("frequency [Hz]")
        ax.set_xlim(f[0], f[-1])
    handles, labels = axes[0, 0].get_legend_handles_labels()
    for ax_row in axes:
        more = ax_row[0].get_legend_handles_labels()
        if len(more[1]) > len(labels):
            handles, labels = more
    fig.legend(handles, labels, loc="outside lower center", ncol=len(labels), frameon=False)
    title = title or "Frequency response from the road (per metre of road amplitude)"
    if modes:
        texts = [f"{mode.name} {mode.natural_frequency:.2f} Hz (zeta {mode.damping_ratio:.2f})"
                 for mode in modes]
        # four modes per line (a full vehicle has seven)
        lines = [", ".join(texts[i:i + 4]) for i in range(0, len(texts), 4)]
        title += "\nmodes (dotted lines): " + ",\n".join(lines)
    fig.suptitle(title, fontsize=11)
    return fig
