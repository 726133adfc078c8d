"""The top view of a steering test: the paths of dampers A and B on the ground and the vehicle's
plan outline at the animation's time (Bokeh, drawn from the result's ``X``, ``Y``, ``psi_deg``).

Axes (HANDLING.md 1): ``X`` forward along the start heading, ``Y`` to the RIGHT, yaw ``psi``
positive turning right. Seen from above with ``X`` across the page to the right, the vehicle's
right is down the page: the ``Y`` axis is drawn flipped (``Y`` grows downward), so the picture is
the view from above, not a mirror image. Equal metres per pixel in ``X`` and ``Y``
(``match_aspect``). The outline is the handling study's (:func:`rollplane.measures.handling.
vehicle_outline`: from the rear axle to the front axle, the vehicle's width), with a line from
the CG to the front axle's centre showing the heading.
"""
from __future__ import annotations

import numpy as np
from bokeh.models import ColumnDataSource, DataRange1d, Label
from bokeh.plotting import figure

from ..measures import handling as hm

PATH_POINTS = 600          # samples drawn of a path (every n-th: the path is smooth)
TOP_VIEW_SIZE = (470, 380)  # [px] frame width, height


def outline_of(vehicle):
    """The plan outline's dimensions of a full vehicle [m] (as the lane-change study's):
    ``length_front``, ``length_rear`` from the CG to the axles, ``half_width``."""
    return {"length_front": float(vehicle.front.x), "length_rear": float(-vehicle.rear.x),
            "half_width": 0.5 * float(vehicle.width)}


def outline_at(result, index, outline):
    """The four corners (front-left, front-right, rear-right, rear-left: a closed patch) and the
    heading line (CG to the front axle) of the vehicle at sample ``index`` [m]."""
    x = np.asarray(result["X"][index:index + 1], dtype=float)
    y = np.asarray(result["Y"][index:index + 1], dtype=float)
    psi = np.radians(np.asarray(result["psi_deg"][index:index + 1], dtype=float))
    xs, ys = hm.vehicle_outline(x, y, psi, **outline)
    order = [0, 1, 3, 2]            # FL, FR, RR, RL around the rectangle
    front = (x[0] + outline["length_front"] * np.cos(psi[0]),
             y[0] + outline["length_front"] * np.sin(psi[0]))
    return ({"x": xs[0, order].tolist(), "y": ys[0, order].tolist()},
            {"x": [float(x[0]), float(front[0])], "y": [float(y[0]), float(front[1])]})


class TopView:
    """The top-view figure and its data sources (one per damper)."""

    def __init__(self, outline, colours, dashes):
        self.outline = outline
        self.path_src = {k: ColumnDataSource({"x": [], "y": []}, name=f"top_path_{k}")
                         for k in "AB"}
        self.body_src = {k: ColumnDataSource({"x": [], "y": []}, name=f"top_body_{k}")
                         for k in "AB"}
        self.nose_src = {k: ColumnDataSource({"x": [], "y": []}) for k in "AB"}
        self.cg_src = {k: ColumnDataSource({"x": [], "y": []}) for k in "AB"}
        width, height = TOP_VIEW_SIZE
        fig = figure(frame_width=width, frame_height=height, match_aspect=True,
                     x_range=DataRange1d(range_padding=0.08),
                     y_range=DataRange1d(range_padding=0.15, flipped=True),
                     tools="pan,wheel_zoom,box_zoom,reset,save", toolbar_location="above",
                     x_axis_label="X [m] (start heading)",
                     y_axis_label="Y [m] (to the right, drawn down)", name="top_view")
        for k in "BA":      # A on top
            alpha = 1.0 if k == "A" else 0.55
            fig.line("x", "y", source=self.path_src[k], color=colours[k], line_width=2,
                     line_dash=dashes[k], alpha=alpha, legend_label=f"damper {k} (CG path)")
            fig.patch("x", "y", source=self.body_src[k], color=colours[k], alpha=0.25 * alpha,
                      line_color=colours[k], line_width=2, line_alpha=alpha)
            fig.line("x", "y", source=self.nose_src[k], color=colours[k], line_width=3,
                     alpha=alpha)
            # the CG at the animation's time: visible where the outline (to scale) is small
            fig.scatter("x", "y", source=self.cg_src[k], size=9, marker="circle_cross",
                        fill_color="white", line_color=colours[k], line_alpha=alpha)
        fig.legend.location = "bottom_right"
        fig.legend.label_text_font_size = "8pt"
        fig.legend.background_fill_alpha = 0.7
        self.label = Label(x=8, y=height - 24, x_units="screen", y_units="screen", text="",
                           text_font_size="10pt", background_fill_color="white",
                           background_fill_alpha=0.8)
        fig.add_layout(self.label)
        self.figure = fig

    def draw_paths(self, results):
        """The CG paths of the runs (label -> SimulationResult of the handling model)."""
        for k, result in results.items():
            step = max(1, len(result.time) // PATH_POINTS)
            x = np.asarray(result["X"], dtype=float)
            y = np.asarray(result["Y"], dtype=float)
            keep = np.r_[np.arange(0, len(x), step), len(x) - 1] if len(x) else []
            self.path_src[k].data = {"x": x[keep], "y": y[keep]}

    def clear(self):
        """No steering run shown."""
        for sources in (self.path_src, self.body_src, self.nose_src, self.cg_src):
            for src in sources.values():
                src.data = {"x": [], "y": []}

    def draw_frame(self, results, index, show_b=True):
        """The outlines at sample ``index`` (each run's last sample if it ended sooner) and the
        label with the time and the yaw angles."""
        parts = []
        for k, result in results.items():
            i = min(index, len(result.time) - 1)
            body, nose = outline_at(result, i, self.outline) if (k == "A" or show_b) else (
                {"x": [], "y": []}, {"x": [], "y": []})
            self.body_src[k].data, self.nose_src[k].data = body, nose
            self.cg_src[k].data = {"x": nose["x"][:1], "y": nose["y"][:1]}
            parts.append(f"{k} {float(result['psi_deg'][i]):+.1f}")
        clock = max(results.values(), key=lambda result: len(result.time))
        t = float(clock.time[min(index, len(clock.time) - 1)])
        self.label.text = f"t = {t:.3f} s, yaw psi [deg]: {', '.join(parts)}"
