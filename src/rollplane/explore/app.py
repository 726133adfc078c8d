"""The explorer's page: one :class:`Explorer` per browser tab (a Bokeh server session).

Built with Panel on Bokeh (docs/explore.md says why): widgets and figures are Python objects; a
widget change runs the model on the server and updates the figures' ``ColumnDataSource`` data,
which Bokeh sends to the browser as binary arrays. Nothing is plotted by hand-written JavaScript.

Flow of a change: the value a page sends is checked by :func:`.case.parse_field` (refused with a
message if out of bounds); the case is run with damper A and damper B (:func:`.case.run_case`,
about 2 ms each); the time histories, the peaks table, the rear view and the export texts are
updated in one document patch; then the peak curve over speed is computed in a worker thread
(:func:`rollplane.simulate_many` in small chunks, a newer change makes an older sweep stop) and
drawn when it is done. A failed run shows its message and leaves the last good figures.

The page follows the vehicle's model: a full vehicle (FULLCAR.md) offers its four wheels and the
braking step, its measures, dampers A and B on both axles, and the rear view of either axle; and
the steering tests (HANDLING.md: the ISO 7401 step steer, the FMVSS 126 sine with dwell), run by
the handling model through the same :func:`rollplane.simulate`, with their metrics and the top
view of the path (:mod:`.topview`) beside the rear view, animated in step with it.
"""
from __future__ import annotations

import contextlib
import dataclasses
import html
import io
import math
import threading
import time
from concurrent.futures import ThreadPoolExecutor
from functools import partial

import numpy as np
import panel as pn
from bokeh.models import ColumnDataSource, Label, Range1d, Span
from bokeh.plotting import figure

from . import case as cs
from . import export, poses, tables, topview
from .widgets import CSS, NumberField, envelope, text_div, widget

COLOURS = {"A": "#1f5fa8", "B": "#d0451b"}
DASHES = {"A": "solid", "B": "dashed"}
REAR_VIEW_Y = (-1.05, 1.05)     # [m] drawn range of the rear view
REAR_VIEW_Z = (-0.12, 0.90)     # [m]
REAR_VIEW_WIDTH = 600           # [px] of the drawing frame
ANIMATION_INTERVAL_MS = 50    # player frame interval [ms]
PLAYBACK = {"1/10 (slow motion)": 0.1, "1/4": 0.25, "1/2": 0.5, "real time": 1.0}
EXAGGERATION = {"off (to scale)": 1.0, "x2": 2.0, "x5": 5.0, "x10": 10.0}
SWEEP_DELAY_MS = 150          # pause after a run before its sweep starts [ms]
SWEEP_CHUNK = 2               # cases per simulate_many call of a sweep: a stale sweep stops
                              # between chunks, and the compiled batch holds the GIL for one
                              # chunk only (a few ms), so the page's own runs do not wait
# one batch at a time over the process: Numba's workqueue threading layer runs one parallel
# region at a time, and two tabs may sweep together
SWEEP_LOCK = threading.Lock()
AXLE_VIEWS = {"front axle": "front", "rear axle": "rear"}
SWEEP_LABELS = {"a_max": "lateral acceleration A_max [m/s^2]",
                "a_x": "longitudinal acceleration A_x [m/s^2]", "speed": "speed [m/s]",
                "test_speed": "test speed [km/h]"}

class AppContext:
    """What every session shares: the vehicle and its source text, the warm-up state, a worker."""

    def __init__(self, vehicle, source_text):
        self.vehicle = vehicle
        self.source_text = source_text
        # model -> context of the built-in vehicles the page may switch between (only when no
        # vehicle file was given; see make_server)
        self.alternatives = {vehicle.model: self}
        # the rear view's geometry per drawn axle (a half-car has one: None)
        self.axle_geos = ({axle: poses.geometries(vehicle, axle) for axle in ("front", "rear")}
                          if vehicle.model == "full" else {None: poses.geometries(vehicle)})
        self.geos = next(iter(self.axle_geos.values()))
        self.outline = topview.outline_of(vehicle) if vehicle.model == "full" else None
        self.warm = threading.Event()
        self.warm_error = None

    def warm_up(self):
        """Compile (or load from the cache) the kernels: one run and one batch."""
        try:
            case = cs.default_case(self.vehicle)
            damper_a, _ = cs.default_dampers(self.vehicle)
            damper = cs.build_damper(damper_a, self.vehicle, "warm_up")
            vehicle = cs.damped_vehicle(damper_a, self.vehicle, "warm_up")
            result = cs.run_case(case, None, vehicle)
            # the page's other compiled calls: the linkage pose and the damper curve
            poses.drawing(poses.result_pose(result, 0, self.geos))
            damper.force_at(np.linspace(-1.0, 1.0, 3))
            sweep = cs.sweep(case, None, self.vehicle)
            with SWEEP_LOCK:
                cs.run_sweep_chunk(sweep.cases[:2], vehicle)
            if cs.can_steer(self.vehicle):
                # the handling model's kernel (steering inputs), and its metrics
                steer = cs.Case(input="step-steer", wheel=case.wheel, duration=1.0)
                cs.steering_metrics(steer, cs.run_case(steer, None, vehicle))
        except Exception as exc:  # reported on the page
            self.warm_error = f"{type(exc).__name__}: {exc}"
        finally:
            self.warm.set()


class Explorer:
    """The page of one session."""

    def __init__(self, context):
        self.ctx = context
        self.vehicle = context.vehicle
        self.full = self.vehicle.model == "full"
        self.doc = pn.state.curdoc
        self.case = cs.default_case(self.vehicle)
        self.measure_table = cs.measures_of(self.vehicle, self.case)
        dampers = cs.default_dampers(self.vehicle)
        self.damper_values = {"A": dict(dampers[0]), "B": dict(dampers[1])}
        self.results = {}
        self.errors = {}
        self.run_count = 0
        self.last_run_ms = None
        self.sweep_frames = None
        self._forces_of = {}
        self._peaks_table = ""
        self.sweep_variable = "speed"
        self._sweep_generation = 0
        self._executor = ThreadPoolExecutor(max_workers=1, thread_name_prefix="rp-sweep")
        self._building = True
        self._switching = False
        self._build_widgets()
        self._build_figures()
        self.layout = self._layout()
        self._building = False
        self.run()

    # --- widgets --------------------------------------------------------------------------
    def _build_widgets(self):
        v = self.vehicle
        select = pn.widgets.Select
        self.preset = widget(select, "preset", options=list(cs.PRESETS),
                              value=self.case.preset, css_classes=["rp-preset"])
        inputs = cs.input_choices(v)
        self.input = widget(select, "input", options={b: a for a, b in inputs.items()},
                             value=self.case.input, css_classes=["rp-input"])
        wheels = cs.wheel_choices(v)
        self.wheel = widget(select, "wheel", options={b: a for a, b in wheels.items()},
                             value=self.case.wheel)
        self.road_class = widget(select, "road class (ISO 8608)",
                                  options=list(cs.ROAD_CLASSES), value=self.case.road_class)
        for choice in (self.preset, self.input, self.wheel, self.road_class):
            choice.param.watch(self._case_select, "value")
        self.fields = {name: NumberField(spec, getattr(self.case, name), self._changed,
                                         self._field_error, name)
                       for name, spec in cs.CASE_FIELDS.items()}
        self.damper_kind, self.damper_fields, self.damper_boxes = {}, {}, {}
        for label in ("A", "B"):
            values = self.damper_values[label]
            kind = widget(select, f"damper {label}", options=list(cs.DAMPER_KINDS),
                           value=values["kind"], css_classes=[f"rp-kind-{label}"])
            kind.param.watch(partial(self._kind_changed, label), "value")
            self.damper_kind[label] = kind
            self.damper_fields[label] = {}
            self.damper_boxes[label] = pn.Column(margin=0, sizing_mode="stretch_width")
            self._make_damper_fields(label)
        self.measures = widget(
            pn.widgets.MultiChoice, "time histories",
            value=list(cs.default_measures(v, self.case)),
            options={cs.measure_title(m): m for m in self.measure_table}, max_items=6,
            sizing_mode="stretch_width")
        self.measures.param.watch(self._measures_changed, "value")
        self.sweep_measure = widget(
            select, "peak curve of", value="z_s_ddot", width=300,
            options={cs.measure_title(m): m for m in cs.sweep_measures_of(v)})
        self.sweep_measure.param.watch(
            lambda e: None if self._switching else self._draw_sweep(), "value")
        # a full vehicle's rear view shows one axle at a time
        self.axle_view = widget(select, "rear view of", options=AXLE_VIEWS, value="front",
                                width=140, css_classes=["rp-axle"], visible=self.full)
        self.axle_view.param.watch(lambda e: self._draw_frame(), "value")
        # the built-in half-car or full vehicle (a vehicle file's page has no choice)
        models = {"half-car (MODEL.md)": "half", "full vehicle (FULLCAR.md)": "full"}
        self.model_choice = widget(
            select, "model (built-in vehicle)", value=v.model, css_classes=["rp-model"],
            options={k: m for k, m in models.items() if m in self.ctx.alternatives},
            visible=len(self.ctx.alternatives) > 1, sizing_mode="stretch_width")
        self.on_switch = None   # set by the page holder: switch(model)
        self.model_choice.param.watch(
            lambda e: self.on_switch(e.new) if self.on_switch else None, "value")
        self.player = widget(pn.widgets.Player, "time", start=0, end=1, value=0,
                              interval=ANIMATION_INTERVAL_MS, loop_policy="loop",
                              show_value=False, sizing_mode="stretch_width",
                              css_classes=["rp-player"])
        self.player.param.watch(lambda e: self._draw_frame(), "value")
        self.playback = widget(select, "playback", options=PLAYBACK, value=0.1, width=140)
        self.playback.param.watch(self._playback_changed, "value")
        self.exaggeration = widget(select, "motion exaggeration", options=EXAGGERATION,
                                    value=1.0, width=140, css_classes=["rp-exaggeration"])
        self.exaggeration.param.watch(lambda e: self._draw_frame(), "value")
        self.show_b = widget(pn.widgets.Checkbox, "overlay damper B", value=True)
        self.show_b.param.watch(lambda e: self._draw_frame(), "value")
        self.message = text_div("rp-message", width=350)
        self.message.visible = False
        # texts that change with every run are Bokeh Divs (a property change, no pane update)
        self.readout = text_div("rp-readout", width=REAR_VIEW_WIDTH + 60, height=64)
        # the table of every measure (18 of the half-car, more of a full vehicle), the run
        # status below it
        self.peaks = text_div("rp-peaks", width=480, height=self._peaks_height())
        self.sweep_status = text_div("rp-sweep-status", width=360, height=24)
        self.command = text_div("rp-command-box", width=340, height=330)
        self.download_script = widget(
            pn.widgets.FileDownload, "Export command line (.sh)", button="primary",
            callback=self._script_file, filename=export.SCRIPT_FILE, sizing_mode="stretch_width")
        self.download_vehicle = widget(
            pn.widgets.FileDownload, "Export vehicle (.toml)", button="primary",
            callback=self._vehicle_file, filename=export.VEHICLE_FILE,
            sizing_mode="stretch_width")

    def _peaks_height(self, metrics=0):
        """[px] of the peaks table of the current measures (and ``metrics`` rows above it)."""
        rows = len(self.measure_table)
        if metrics:   # a steering test: about 20 px a row, both headers, the notes below
            return 20 * (rows + metrics + 2) + 70
        return 575 + 22 * max(0, rows - 18)

    def _make_damper_fields(self, label):
        values = self.damper_values[label]
        specs = cs.DAMPER_FIELDS[values["kind"]]
        self.damper_fields[label] = {
            name: NumberField(spec, values[name], partial(self._damper_changed, label),
                              self._field_error, f"{label}-{name}")
            for name, spec in specs.items()}
        self.damper_boxes[label].objects = [f.panel for f in self.damper_fields[label].values()]

    # --- figures --------------------------------------------------------------------------
    def _build_figures(self):
        self.history_src = {k: ColumnDataSource({"t": []}, name=f"history_{k}") for k in "AB"}
        self.cursor_spans = []
        self.history_box = pn.GridBox(ncols=2, sizing_mode="stretch_width")
        self._make_history_figures()

        self.sweep_src = {k: ColumnDataSource({"x": [], "y": []}, name=f"sweep_{k}")
                          for k in "AB"}
        fig = figure(height=280, sizing_mode="stretch_width", toolbar_location="above",
                     tools="pan,wheel_zoom,box_zoom,reset,save,hover",
                     tooltips=[("x", "@x{0.00}"), ("|peak|", "@y{0.0000}")])
        for k in "AB":
            fig.line("x", "y", source=self.sweep_src[k], color=COLOURS[k], line_width=2,
                     line_dash=DASHES[k], legend_label=f"damper {k}")
            fig.scatter("x", "y", source=self.sweep_src[k], color=COLOURS[k], size=5)
        self.sweep_span = Span(location=self.case.speed, dimension="height",
                               line_color="#888888", line_dash="dotted")
        fig.add_layout(self.sweep_span)
        fig.legend.location = "top_left"
        self.sweep_fig = fig

        self.pose_src = {k: {name: ColumnDataSource() for name in (
            "chassis", "tires", "spindles", "arms", "struts", "arb", "joints", "wheel_planes",
            "cg", "roll_centre")}
            for k in "AB"}
        self.road_src = ColumnDataSource({"y": [], "z": []}, name="road")
        # to scale: the frame's pixels per metre are equal in y and z
        y_span, z_span = REAR_VIEW_Y, REAR_VIEW_Z
        fig = figure(frame_width=REAR_VIEW_WIDTH,
                     frame_height=int(round(REAR_VIEW_WIDTH * (z_span[1] - z_span[0])
                                            / (y_span[1] - y_span[0]))),
                     x_range=Range1d(*y_span), y_range=Range1d(*z_span),
                     tools="pan,wheel_zoom,reset,save", toolbar_location="above",
                     x_axis_label="y [m] (toward the right wheel)", y_axis_label="z [m]")
        fig.patch("y", "z", source=self.road_src, color="#8d6e4f", alpha=0.55,
                  line_color="#5b4632")
        for k in "BA":   # A on top
            src, colour = self.pose_src[k], COLOURS[k]
            alpha = 1.0 if k == "A" else 0.45
            renderers = [
                fig.patch("y", "z", source=src["chassis"], color="#9aa5b1", alpha=0.35 * alpha,
                          line_color="#59636e", line_alpha=alpha),
                fig.patches("ys", "zs", source=src["tires"], color="#333333", alpha=0.18 * alpha,
                            line_color="#222222", line_alpha=alpha, line_width=1.5),
                fig.multi_line("ys", "zs", source=src["wheel_planes"], color="#222222",
                               alpha=0.5 * alpha, line_dash="dotted"),
                fig.patches("ys", "zs", source=src["spindles"], color=colour,
                            alpha=0.35 * alpha, line_color=colour, line_alpha=alpha,
                            line_width=2),
                fig.multi_line("ys", "zs", source=src["arms"], color=colour, alpha=alpha,
                               line_width=4),
                fig.multi_line("ys", "zs", source=src["struts"], color="#777777",
                               alpha=0.7 * alpha, line_width=9),
                fig.multi_line("ys", "zs", source=src["arb"], color=colour, alpha=alpha,
                               line_width=1.5, line_dash="dashdot"),
                fig.scatter("y", "z", source=src["joints"], size=6, fill_color="white",
                            line_color=colour, alpha=alpha),
                fig.scatter("y", "z", source=src["cg"], size=11, marker="circle_cross",
                            fill_color="white", line_color="#222222", alpha=alpha,
                            **({"legend_label": "CG"} if k == "A" else {})),
                fig.scatter("y", "z", source=src["roll_centre"], size=13, marker="star",
                            color="#2e8b3a", alpha=alpha,
                            **({"legend_label": "kinematic roll centre"} if k == "A" else {})),
            ]
            if k == "B":
                self.b_renderers = renderers
        fig.legend.location = "bottom_left"     # over the road band, clear of the linkage
        fig.legend.orientation = "horizontal"
        fig.legend.label_text_font_size = "8pt"
        fig.legend.background_fill_alpha = 0.7
        fig.legend.padding = 2
        fig.legend.spacing = 0
        self.pose_label = Label(x=8, y=fig.frame_height - 24, x_units="screen",
                                y_units="screen", text="",
                                text_font_size="11pt", background_fill_color="white",
                                background_fill_alpha=0.8)
        fig.add_layout(self.pose_label)
        self.pose_fig = fig

        self.force_src = {k: ColumnDataSource({"v": [], "f": []}) for k in "AB"}
        fig = figure(height=210, sizing_mode="stretch_width", toolbar_location=None,
                     x_axis_label="strut rate [m/s] (compression +)",
                     y_axis_label="damper force [kN]", tools="")
        for k in "AB":
            fig.line("v", "f", source=self.force_src[k], color=COLOURS[k], line_width=2,
                     line_dash=DASHES[k], legend_label=k)
        fig.legend.location = "top_left"
        self.force_fig = fig
        self.top_view = (topview.TopView(self.ctx.outline, COLOURS, DASHES) if self.full
                         else None)

    def _make_history_figures(self):
        figures, self.cursor_spans = [], []
        x_range = None
        for name in self.measures.value:
            fig = figure(height=210, sizing_mode="stretch_width", title=cs.measure_title(name),
                         tools="pan,xwheel_zoom,box_zoom,reset,save", toolbar_location="right",
                         x_axis_label="t [s]")
            if x_range is None:
                x_range = fig.x_range
            else:
                fig.x_range = x_range
            for k in "AB":
                fig.line("t", name, source=self.history_src[k], color=COLOURS[k],
                         line_width=1.6, line_dash=DASHES[k], legend_label=f"damper {k}")
            fig.legend.location = "top_right"
            fig.legend.label_text_font_size = "9pt"
            span = Span(location=0.0, dimension="height", line_color="#888888",
                        line_dash="dotted")
            fig.add_layout(span)
            self.cursor_spans.append(span)
            figures.append(fig)
        self.history_box.objects = figures

    def _layout(self):
        v = self.vehicle
        if self.full:
            about = (f"full vehicle (FULLCAR.md), wheelbase {v.wheelbase:g} m, C_crit front "
                     f"{v.front.critical_damping:g} / rear {v.rear.critical_damping:g} N s/m; "
                     f"dampers A and B on both axles")
        else:
            about = f"half-car, C_crit {v.critical_damping:g} N s/m"
        head = pn.pane.HTML(
            f"<b>rollplane explore</b> &mdash; {html.escape(v.name)}"
            f"<br><span class='rp-note rp-vehicle' data-model='{v.model}'>vehicle: "
            f"{html.escape(str(v.source))}, {about}</span>", stylesheets=[CSS],
            sizing_mode="stretch_width")
        case_box = pn.Column(self.preset, self.input, self.wheel, self.road_class,
                             *[f.panel for f in self.fields.values()],
                             sizing_mode="stretch_width")
        self.case_box = case_box
        dampers = pn.Column(
            *[item for label in "AB" for item in (self.damper_kind[label],
                                                  self.damper_boxes[label])],
            self.force_fig, sizing_mode="stretch_width")
        # the command text is drawn only while its card is open (one text less to lay out)
        self.command_card = pn.Card(self.command, title="command line", collapsed=True,
                                    sizing_mode="stretch_width")
        self.command_card.param.watch(lambda e: self._draw_export(), "collapsed")
        exports = pn.Column(self.download_script, self.download_vehicle, self.command_card,
                            sizing_mode="stretch_width")
        sidebar = pn.Column(
            head, self.model_choice, self.message,
            pn.Card(case_box, title="Case", sizing_mode="stretch_width"),
            pn.Card(dampers, title="Dampers A and B", sizing_mode="stretch_width"),
            pn.Card(exports, title="Export", sizing_mode="stretch_width", collapsed=False),
            width=380, margin=(5, 10))
        rear = pn.Column(
            pn.pane.HTML("<b>Rear view</b> <span class='rp-note'>drawn to scale from the "
                         "simulated poses; A solid, B faint; tire width schematic</span>",
                         stylesheets=[CSS]),
            self.pose_fig, self.player,
            pn.Row(self.axle_view, self.playback, self.exaggeration, self.show_b), self.readout,
            sizing_mode="stretch_width")
        self.top_box = pn.Column(
            pn.pane.HTML("<b>Top view</b> <span class='rp-note'>CG paths; the outline (axle to "
                         "axle, vehicle width) at the animation's time</span>",
                         stylesheets=[CSS]),
            *([self.top_view.figure] if self.full else []), css_classes=["rp-top-view"],
            visible=self.full and cs.is_steering(self.case))
        peaks = pn.Column(pn.pane.HTML("<b>Peaks</b> <span class='rp-note'>signed peak of each "
                                       "measure; B vs A: change of |peak|</span>",
                                       stylesheets=[CSS]),
                          self.peaks, sizing_mode="stretch_width")
        # a steering test's top view goes beside the rear view, its peaks and metrics below them
        # (three wide panels do not fit one row); the other inputs keep the peaks beside it
        self.peaks_box = peaks
        self.view_row = pn.Row(rear, sizing_mode="stretch_width")
        self.below_row = pn.Row(sizing_mode="stretch_width")
        self._place_views(self.full and cs.is_steering(self.case))
        main = pn.Column(
            self.view_row, self.below_row,
            self.measures, self.history_box,
            pn.Row(pn.pane.HTML("<b>Peak sweep</b> <span class='rp-note'>the measure's peak "
                                "against the speed, A_max, A_x or test speed (x axis)</span>",
                                stylesheets=[CSS]),
                   self.sweep_measure, self.sweep_status),
            self.sweep_fig, sizing_mode="stretch_width")
        self._show_case_fields()
        return pn.Row(sidebar, main, sizing_mode="stretch_width")

    # --- events ---------------------------------------------------------------------------
    def _field_error(self, key, message):
        if message is None:
            self.errors.pop(key, None)
        else:
            self.errors[key] = message
        with pn.io.hold(self.doc):
            self._show_messages()

    def _show_messages(self, run_message=None):
        lines = list(self.errors.values())
        if run_message:
            lines.append(run_message)
        text = "".join(f"<p>{html.escape(line)}</p>" for line in lines)
        text = f"<div class='rp-alert' role='alert'>{text}</div>" if lines else ""
        if text != self.message.text:
            self.message.text = text
        if self.message.visible != bool(lines):
            self.message.visible = bool(lines)

    def _case_select(self, event):
        if self._building:
            return
        self._show_case_fields()
        steering = self.input.value in cs.STEERING_INPUTS
        if self.full and steering != cs.is_steering(self.case):
            self._switch_family(steering)
        self.run()
        if self.full and self.results:
            # the default time histories follow the excited wheel unless the user chose others
            old = cs.default_measures(self.vehicle, self._shown_case)
            new = cs.default_measures(self.vehicle, self.case)
            if tuple(self.measures.value) == tuple(old) and new != old:
                self.measures.value = list(new)
        self._shown_case = self.case

    def _switch_family(self, steering):
        """A steering test after a ride input or back: the measures are the other model's
        (the handling model's columns), the time histories its defaults; a steering test runs
        at least 5 s (the sine with dwell's yaw-rate ratio at COS + 1.75 s is at 4.2 s)."""
        if steering and self.fields["duration"].value < 5.0:
            self.fields["duration"].set(5.0)
        probe = dataclasses.replace(self.case, input=self.input.value)
        self.measure_table = cs.measures_of(self.vehicle, probe)
        self._switching = True   # the figures are redrawn by the run that follows
        try:
            self.measures.param.update(
                options={cs.measure_title(m): m for m in self.measure_table},
                value=list(cs.default_measures(self.vehicle, probe)))
            self.sweep_frames = None   # the old curve's measures are the other model's
            self.sweep_measure.param.update(
                options={cs.measure_title(m): m for m in cs.sweep_measures_of(self.vehicle,
                                                                               probe)},
                value="r_deg_s" if steering else "z_s_ddot")
        finally:
            self._switching = False
        self._make_history_figures()
        self._place_views(steering)

    def _place_views(self, steering):
        """Rear view with the top view beside it and the peaks below (a steering test), or the
        rear view with the peaks beside it."""
        rear = self.view_row.objects[0]
        self.top_box.visible = steering
        # the readout's lines carry the yaw angle too: one line more each
        self.readout.height = 100 if steering else 64
        if steering:
            self.view_row.objects = [rear, self.top_box]
            self.below_row.objects = [self.peaks_box]
        else:
            self.view_row.objects = [rear, self.peaks_box]
            self.below_row.objects = []

    def _changed(self, key):
        if not self._building:
            self.run()

    def _damper_changed(self, label, key):
        self._changed(key)

    def _kind_changed(self, label, event):
        for name in list(self.errors):
            if name.startswith(f"{label}-"):
                self.errors.pop(name)
        self.damper_values[label] = cs.default_damper_values(event.new, self.vehicle)
        self._make_damper_fields(label)
        self.run()

    def _measures_changed(self, event):
        if not event.new:
            self.measures.value = list(event.old)   # at least one plot
            return
        if self._switching:
            return
        with pn.io.hold(self.doc):
            self._make_history_figures()
            self._draw_histories()
            self._draw_frame()

    def _playback_changed(self, event):
        t = self._frame_time(event.old)
        self._set_player_range(time_s=t)

    def _show_case_fields(self):
        road = self.input.value == "road"
        pulse = self.input.value in ("bump", "pothole")
        lateral = self.input.value == "lateral"
        braking = self.input.value == "braking"
        steering = self.input.value in cs.STEERING_INPUTS
        visible = {"amplitude": pulse, "x_d": pulse, "a_max": lateral,
                   "sigma": lateral or braking, "a_x": braking, "duration": not road,
                   "road_length": road, "road_seed": road, "speed": not steering,
                   "steer": steering, "steer_rate": self.input.value == "step-steer",
                   "test_speed": steering}
        for name, f in self.fields.items():
            f.panel.visible = visible[name]
        self.wheel.visible = pulse
        self.road_class.visible = road

    # --- runs -----------------------------------------------------------------------------
    def current_case(self):
        """The case of the widgets (every value already checked)."""
        values = {name: f.value for name, f in self.fields.items()}
        values["road_seed"] = int(values["road_seed"])
        return cs.check_case(cs.Case(preset=self.preset.value, input=self.input.value,
                                     wheel=self.wheel.value, road_class=self.road_class.value,
                                     **values), self.vehicle)

    def current_dampers(self):
        """Damper dictionaries of A and B from the widgets (SI)."""
        out = {}
        for label in "AB":
            values = {"kind": self.damper_kind[label].value}
            values.update({name: f.value for name, f in self.damper_fields[label].items()})
            out[label] = cs.check_damper(values)
        return out

    def run(self):
        """Run the case with both dampers and redraw (keeps the last good figures on failure)."""
        # every change of a Bokeh model goes through Panel's hold: it takes the document lock
        # and sends the changes as one patch
        with pn.io.hold(self.doc):
            self._run()

    def _run(self):
        try:
            case = self.current_case()
            values = self.current_dampers()
            dampers = {k: cs.build_damper(values[k], self.vehicle, f"explore_{k}") for k in "AB"}
            # every strut (both axles of a full vehicle, each on its own C_crit)
            damped = {k: cs.damped_vehicle(values[k], self.vehicle, f"explore_{k}")
                      for k in "AB"}
        except (cs.FieldError, ValueError) as exc:
            self._show_messages(f"{exc}")
            return
        start = time.perf_counter()
        results = {k: cs.run_case(case, None, damped[k]) for k in "AB"}
        elapsed = (time.perf_counter() - start) * 1e3
        # a steering run that spun out or rolled over is shown up to its end, with its status
        failed = [k for k in "AB" if not results[k].ok
                  and results[k].status not in cs.ENDED_STATUSES]
        if failed:
            k = failed[0]
            self._show_messages(f"damper {k}: {results[k].message}. The figures show the last "
                                f"good run.")
            self.peaks.text = self._peaks_table + (
                f"<p class='rp-note' data-run-count='{self.run_count}' "
                f"data-run-status='failed'>the last run failed ({elapsed:.1f} ms); showing run "
                f"{self.run_count}</p>")
            return
        if not hasattr(self, "_shown_case"):
            self._shown_case = case
        self.case, self.damper_values, self.results = case, values, results
        self.dampers, self.damped = dampers, damped
        self.run_count += 1
        self.last_run_ms = elapsed
        ended = [f"damper {k}: {results[k].message}" for k in "AB" if not results[k].ok]
        self._show_messages("; ".join(ended) if ended else None)
        self._draw_histories()
        if self.top_view is not None:
            if cs.is_steering(case):
                self.top_view.draw_paths(results)
            else:
                self.top_view.clear()
        n = len(results["A"].time)
        self._draw_peaks(
            f"<p class='rp-note' data-run-count='{self.run_count}'>run {self.run_count}: "
            f"A and B {elapsed:.1f} ms ({n} samples each, {case.preset} preset)</p>")
        self._draw_forces()
        self._set_player_range(time_s=self._frame_time(self.player.value))
        self._draw_frame()
        self._draw_export()
        self.sweep_span.location = {"lateral": case.a_max, "braking": case.a_x,
                                    **{i: case.test_speed * 3.6 for i in cs.STEERING_INPUTS}
                                    }.get(case.input, case.speed)
        self._start_sweep(case, damped)

    def _draw_histories(self):
        if not self.results:
            return
        for k in "AB":
            result = self.results[k]
            data = {}
            for name in self.measures.value:
                t, values = envelope(result.time, cs.measure_values(result, name))
                data["t"], data[name] = t, values
            self.history_src[k].data = data

    def _draw_peaks(self, status):
        """The peaks table of A and B (a steering test's metrics above it), and ``status``
        (HTML) below it."""
        steering = cs.is_steering(self.case)
        height = self._peaks_height(len(cs.STEERING_METRICS.get(self.case.input, ())))
        if self.peaks.height != height:
            self.peaks.height = height
        metrics = (tables.metrics_table(self.case, self.results, self.run_count) if steering
                   else "")
        peaks = tables.peaks_table(self.results, self.damper_values, set(self.measures.value),
                                   self.run_count)
        self._peaks_table = f"<div class='rp-peaks'>{metrics}{peaks}</div>"
        self.peaks.text = self._peaks_table + status

    def _draw_forces(self):
        velocity = np.linspace(-1.0, 1.0, 201)
        for k in "AB":
            if self._forces_of.get(k) == self.damper_values[k]:
                continue
            self._forces_of[k] = dict(self.damper_values[k])
            self.force_src[k].data = {"v": velocity,
                                      "f": self.dampers[k].force_at(velocity) / 1e3}

    # --- animation ------------------------------------------------------------------------
    def _clock(self):
        """The run whose samples the player steps through: the longer of A and B (a steering
        run that spun out ends sooner; the other is animated to its end, the shorter one holds
        its last sample)."""
        return max(self.results.values(), key=lambda result: len(result.time))

    def _stride(self):
        """Samples per animation frame."""
        result = self._clock()
        dt = float(result.time[1] - result.time[0]) if len(result.time) > 1 else 1e-3
        return max(1, int(round(self.playback.value * ANIMATION_INTERVAL_MS * 1e-3 / dt)))

    def _frame_time(self, frame):
        if not self.results:
            return 0.0
        clock = self._clock()
        index = min(int(frame) * self._stride(), len(clock.time) - 1)
        return float(clock.time[index])

    def _set_player_range(self, time_s=0.0):
        clock = self._clock()
        n = len(clock.time)
        stride = self._stride()
        end = max(1, (n - 1) // stride)
        dt = float(clock.time[1] - clock.time[0])
        frame = min(end, int(round(time_s / dt / stride)))
        changes = {name: value for name, value in (("end", end), ("value", frame))
                   if getattr(self.player, name) != value}
        if changes:   # an unchanged widget is not sent again
            self.player.param.update(**changes)

    def _draw_frame(self):
        if not self.results:
            return
        result_a, clock = self.results["A"], self._clock()
        index = min(int(self.player.value) * self._stride(), len(clock.time) - 1)
        t = float(clock.time[index])
        exact = self.case.preset == "exact"
        k_motion = float(self.exaggeration.value)
        axle = self.axle_view.value if self.full else None
        geos = self.ctx.axle_geos[axle]
        try:
            frames = {k: poses.drawing(poses.result_pose(self.results[k],
                                                         min(index, len(self.results[k].time) - 1),
                                                         geos, exact, k_motion))
                      for k in "AB"}
        except poses.AssemblyError as exc:
            self.readout.text = (f"<span class='rp-readout' data-time='{t!r}'>t = {t:.3f} s: "
                                 f"the exaggerated "
                                   f"pose cannot be drawn ({html.escape(str(exc))}); reduce the "
                                   f"exaggeration</span>")
            return
        with pn.io.hold(self.doc):
            for k in "AB":
                for name, src in self.pose_src[k].items():
                    src.data = frames[k][name]
            self.road_src.data = frames["A"]["road"]
            for renderer in self.b_renderers:
                renderer.visible = bool(self.show_b.value)
            for span in self.cursor_spans:
                span.location = t
            if self.top_view is not None and cs.is_steering(self.case):
                self.top_view.draw_frame(self.results, index, bool(self.show_b.value))
            # a Label, not the title: a new title text would lay the figure out again
            where = ""
            if self.full:
                i = min(index, len(result_a.time) - 1)
                where = (f"{axle} axle, pitch A {result_a['pitch_deg'][i]:+.2f} deg "
                         f"(nose down +), ")
            if k_motion == 1.0:
                self.pose_label.text = f"t = {t:.3f} s, {where}motion to scale"
                self.pose_label.text_color = "#222222"
            else:
                self.pose_label.text = (f"t = {t:.3f} s, {where}MOTION EXAGGERATED "
                                        f"x{k_motion:g} (not to scale)")
                self.pose_label.text_color = "#b3261e"
            parts = []
            c = poses.AXLE_PREFIX[axle] if self.full else ""
            for k in "AB":
                r = self.results[k]
                i = min(index, len(r.time) - 1)
                pitch = ""
                if self.full:
                    value = float(r["pitch_deg"][i])
                    pitch = (f"pitch <span data-pitch='{k}' data-value='{value!r}'>"
                             f"{value:+.2f}</span> deg, ")
                if "psi_deg" in r.columns:
                    value = float(r["psi_deg"][i])
                    pitch = (f"yaw <span data-yaw='{k}' data-value='{value!r}'>{value:+.1f}"
                             f"</span> deg, {pitch}")
                parts.append(f"{k}: {pitch}roll {r['roll_deg'][i]:+.2f} deg, camber L "
                             f"{r[f'camber_{c}L_deg'][i]:+.2f} / R "
                             f"{r[f'camber_{c}R_deg'][i]:+.2f} deg, tire load L "
                             f"{r[f'F_t{c}L'][i]:.0f} / R {r[f'F_t{c}R'][i]:.0f} N")
            self.readout.text = (f"<div class='rp-readout' data-time='{t!r}' "
                                 f"data-frame='{self.player.value}'>"
                                   f"t = {t:.3f} s<br>{'<br>'.join(parts)}</div>")

    # --- background sweep -----------------------------------------------------------------
    def _start_sweep(self, case, damped):
        """Start the peak curve after a short pause (a drag of several changes sweeps once);
        ``damped``: label -> the vehicle with that damper on every strut."""
        self._sweep_generation += 1
        generation = self._sweep_generation
        def submit():
            if generation == self._sweep_generation:
                self._executor.submit(self._sweep_job, generation, case, damped)

        if self.doc is None:   # no server (a script or test drives the page object)
            submit()
        else:
            self.doc.add_timeout_callback(submit, SWEEP_DELAY_MS)

    def _sweep_job(self, generation, case, damped):
        frames, variable, values, error = {}, "speed", (), None
        if generation != self._sweep_generation:
            return
        try:
            import numba
            import pandas as pd

            # one core for the sweep, the other stays free for the page's own runs
            numba.set_num_threads(1)

            for k in "AB":
                sweep = cs.sweep(case, None, self.vehicle)
                vehicle = damped[k]
                cases = sweep.cases
                parts = []
                for start in range(0, len(cases), SWEEP_CHUNK):
                    if generation != self._sweep_generation:
                        return   # a newer change started another sweep
                    with SWEEP_LOCK:
                        parts.append(cs.run_sweep_chunk(cases[start:start + SWEEP_CHUNK],
                                                        vehicle))
                frames[k] = pd.concat(parts, ignore_index=True)
                variable, values = sweep.variable, sweep.values
        except Exception as exc:   # shown on the page
            error = f"{type(exc).__name__}: {exc}"
        done = partial(self._sweep_done, generation, variable, values, frames, error)
        if self.doc is None:
            done()
        else:
            self.doc.add_next_tick_callback(done)

    def _sweep_done(self, generation, variable, values, frames, error):
        if generation != self._sweep_generation:
            return
        if error:
            self.sweep_status.text = f"<span class='rp-higher'>{html.escape(error)}</span>"
            return
        self.sweep_frames, self.sweep_variable, self.sweep_values = frames, variable, values
        # a next-tick callback holds the document lock and sends its changes as one patch;
        # Panel's hold here could merge them into a hold of an event being processed
        self._draw_sweep(hold=False)

    def _draw_sweep(self, hold=True):
        if not self.sweep_frames:
            return
        measure = self.sweep_measure.value
        # the steering tests' speeds are drawn in km/h, as the field shows them
        xs = [v * 3.6 if self.sweep_variable == "test_speed" else v for v in self.sweep_values]
        failed = 0
        with pn.io.hold(self.doc) if hold else contextlib.nullcontext():
            for k in "AB":
                ys = cs.sweep_peaks(self.sweep_frames[k], measure)
                failed += sum(y is None for y in ys)
                self.sweep_src[k].data = {"x": xs, "y": [math.nan if y is None else y
                                                         for y in ys]}
            self.sweep_fig.xaxis.axis_label = SWEEP_LABELS[self.sweep_variable]
            self.sweep_fig.yaxis.axis_label = f"|peak| {cs.measure_title(measure)}"
            ended = "failed or spun out / rolled over" if self.sweep_variable == "test_speed" \
                else "failed"
            note = f", {failed} run(s) {ended} (gaps)" if failed else ""
            variable = self.sweep_variable.replace("_", " ")
            self.sweep_status.text = (f"<span class='rp-note' data-sweep='{self.run_count}'>"
                                        f"{len(xs)} {variable} values x 2 dampers"
                                        f"{note}</span>")

    # --- export ---------------------------------------------------------------------------
    def _draw_export(self):
        if self.command_card.collapsed or not self.results:
            return
        text = export.script(self.case, self.damper_values, self.ctx.source_text,
                             self.vehicle.name)
        self.command.text = f"<pre class='rp-command'>{html.escape(text)}</pre>"

    def _script_file(self):
        return io.StringIO(export.script(self.case, self.damper_values, self.ctx.source_text,
                                         self.vehicle.name))

    def _vehicle_file(self):
        return io.StringIO(export.vehicle_file(self.vehicle, self.ctx.source_text,
                                               self.damper_values))

    def close(self):
        """Stop the worker (session destroyed)."""
        self._sweep_generation += 1
        self._executor.shutdown(wait=False, cancel_futures=True)


def create_app(context):
    """The page of a new session: the explorer, or a loading screen while the kernel compiles."""
    pn.extension(raw_css=[CSS], notifications=False)
    if context.warm.is_set():
        return _explorer_page(context)
    holder = pn.Column(pn.pane.HTML(
        "<h3>rollplane explore</h3><p class='rp-loading'>Compiling the model kernel (the first "
        "start after installing or upgrading takes about 20 s, a full vehicle's with its "
        "handling model about a minute; later starts load it from the cache in seconds). The page opens by itself when it is ready.</p>"),
        sizing_mode="stretch_width")
    def check():
        if context.warm.is_set():
            callback.stop()
            holder.objects = [_explorer_page(context)]

    callback = pn.state.add_periodic_callback(check, period=300)
    return holder


def _explorer_page(context):
    if context.warm_error:
        return pn.pane.Alert(f"The model could not start: {context.warm_error}",
                             alert_type="danger")
    explorer = Explorer(context)
    explorer.layout.explorer = explorer   # reachable for tests of a session
    if len(context.alternatives) == 1:
        pn.state.on_session_destroyed(lambda session_context: explorer.close())
        return explorer.layout
    # a choice of built-in vehicles: a new page of the other model replaces this one
    holder = pn.Column(explorer.layout, sizing_mode="stretch_width")
    holder.explorer = explorer

    def switch(model):
        other = context.alternatives[model]
        # warmed after the first model's kernel at start; warm_up always sets the event (an
        # error included), so no wall-clock limit that a slow cold compile could outlast
        other.warm.wait()
        if other.warm_error:
            holder.explorer._show_messages(f"the {model} model could not start: "
                                           f"{other.warm_error}")
            return
        old, new = holder.explorer, Explorer(other)
        new.on_switch = switch
        new.layout.explorer = new
        holder.explorer = new
        holder.objects = [new.layout]
        old.close()

    explorer.on_switch = switch
    pn.state.on_session_destroyed(lambda session_context: holder.explorer.close())
    return holder
