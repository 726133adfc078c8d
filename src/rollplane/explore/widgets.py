"""Building blocks of the explorer's page: the style sheet, a number field (slider and text box
with validation), fixed-size HTML texts, and the min/max envelope of long signals for drawing."""
from __future__ import annotations

import numpy as np
import panel as pn
from bokeh.models import Div

from . import case as cs

MAX_PLOT_POINTS = 1500        # history samples drawn per line (min/max envelope beyond)

CSS = """
.rp-peaks table {border-collapse: collapse; font-size: 12px; width: 100%;}
.rp-peaks th, .rp-peaks td {padding: 1px 4px; border-bottom: 1px solid #e3e3e3;
  text-align: right; white-space: nowrap;}
.rp-peaks td:first-child, .rp-peaks th:first-child {text-align: left;}
.rp-peaks tr.rp-selected td {background: #f3f7fc; font-weight: 600;}
.rp-peaks .rp-lower {color: #1b7f3b;} .rp-peaks .rp-higher {color: #b3261e;}
.rp-readout {font-family: monospace; font-size: 12.5px; line-height: 1.45;}
.rp-note {color: #555; font-size: 12px;}
.rp-alert {background: #fdecea; color: #7a1c14; border: 1px solid #f1b0a8;
  border-radius: 4px; padding: 2px 10px; font-size: 13px;}
pre.rp-command {white-space: pre-wrap; word-break: break-all; font-size: 11.5px;
  background: #f6f6f6; padding: 6px; margin: 0;}
"""
INVALID_CSS = ":host(.rp-invalid) input {border: 2px solid #b3261e; background: #fdecea;}"


def widget(cls, title, button=None, **options):
    """A Panel widget with its title (``label`` in Panel >= 1.9, ``name`` before) and button
    colour (``color``, formerly ``button_type``)."""
    params = cls.param
    options["label" if "label" in params else "name"] = title
    if button is not None:
        options["color" if "color" in params else "button_type"] = button
    return cls(**options)


class NumberField:
    """A slider with a text box for one :class:`.case.Field`.

    The slider reports on release (``value_throttled``); a typed value is parsed and checked by
    :func:`.case.parse_field`. A refused value is reported through ``on_error`` and marked on the
    box; the field keeps its last good value (which the runs go on using).
    """

    def __init__(self, spec, value, on_change, on_error, key):
        self.spec, self.key, self.value = spec, key, float(value)
        self._on_change, self._on_error = on_change, on_error
        self.slider = widget(
            pn.widgets.FloatSlider, spec.title, start=spec.low, end=spec.high, step=spec.step,
            value=spec.to_display(self.value), show_value=False, sizing_mode="stretch_width",
            css_classes=[f"rp-slider-{key}"], margin=(2, 5))
        self.text = pn.widgets.TextInput(value=spec.format(self.value), width=80,
                                         css_classes=[f"rp-input-{key}"], margin=(16, 5, 2, 0),
                                         stylesheets=[INVALID_CSS])
        self.slider.param.watch(self._slid, "value_throttled")
        self.text.param.watch(self._typed, "value")
        self.panel = pn.Row(self.slider, self.text, sizing_mode="stretch_width", margin=0)

    def _slid(self, event):
        value = self.spec.from_display(event.new)
        self.value = value
        self.text.value = self.spec.format(value)   # the same value: _typed finds no change
        self._clear()
        self._on_change(self.key)

    def _typed(self, event):
        try:
            value = cs.parse_field(self.spec, event.new)
        except cs.FieldError as exc:
            self.text.css_classes = [f"rp-input-{self.key}", "rp-invalid"]
            self._on_error(self.key, f"{exc} - refused; the runs keep "
                                     f"{self.spec.format(self.value)}")
            return
        self._clear()
        if value == self.value:
            return
        self.value = value
        self.slider.value = self.spec.to_display(value)
        self._on_change(self.key)

    def _clear(self):
        if "rp-invalid" in self.text.css_classes:
            self.text.css_classes = [f"rp-input-{self.key}"]
        self._on_error(self.key, None)

    def set(self, value):
        """Set the field (SI) without running."""
        self.value = float(value)
        self.slider.value = self.spec.to_display(self.value)
        self.text.value = self.spec.format(self.value)


def text_div(css_class, width, height=None):
    """A Bokeh Div (HTML) with the page's style sheet; with a fixed height a new text does not
    make the browser lay out the page again."""
    return Div(text="", css_classes=[css_class], stylesheets=[CSS], width=width, height=height)


def envelope(t, values, limit=MAX_PLOT_POINTS):
    """Min/max envelope of a long signal for drawing (every peak stays visible)."""
    n = len(t)
    if n <= limit:
        return t, values
    buckets = limit // 2
    size = n // buckets
    m = buckets * size
    tb = t[:m].reshape(buckets, size)
    vb = values[:m].reshape(buckets, size)
    lo, hi = vb.argmin(axis=1), vb.argmax(axis=1)
    rows = np.arange(buckets)
    first = np.minimum(lo, hi)
    second = np.maximum(lo, hi)
    t_out = np.column_stack([tb[rows, first], tb[rows, second]]).ravel()
    v_out = np.column_stack([vb[rows, first], vb[rows, second]]).ravel()
    return t_out, v_out
