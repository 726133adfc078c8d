"""Figure checks for tests: read a written figure back instead of trusting its file size."""
from __future__ import annotations

import xml.etree.ElementTree as ET
from pathlib import Path

import numpy as np
from matplotlib import image


def assert_figure(png, n_axes, min_pixels=(300, 300)):
    """Check a PNG (and the SVG of the same name, if written) is a real figure.

    The PNG must decode, be at least ``min_pixels`` (width, height) and not be a blank canvas;
    the SVG must parse and hold at least ``n_axes`` axes (matplotlib's ``axes_<i>`` groups).
    """
    png = Path(png)
    pixels = image.imread(png)
    height, width = pixels.shape[:2]
    assert width >= min_pixels[0] and height >= min_pixels[1], (png.name, width, height)
    assert np.ptp(pixels[..., :3]) > 0.1, f"{png.name} is blank"
    svg = png.with_suffix(".svg")
    if svg.exists():
        root = ET.parse(svg).getroot()
        axes = [g for g in root.iter("{http://www.w3.org/2000/svg}g")
                if g.get("id", "").startswith("axes_")]
        assert len(axes) >= n_axes, (svg.name, len(axes), n_axes)
        return width, height, len(axes)
    return width, height, None
