"""Self-contained reports: a title, sections of text, embedded figures and tables.

A report is plain data -- a :class:`Report` made of :class:`Section` objects, each a sequence of
blocks (:class:`Text`, :class:`Bullets`, :class:`Figure`, :class:`Table`) -- rendered by
:func:`render_html` into ONE HTML page without external resources (figures embedded as base64
PNG, the style sheet inline), so that the file can be mailed or archived on its own, or by
:func:`render_markdown` into a Markdown document (figures become links to their files). Nothing in
this module knows about the model: the studies (``rollplane.studies``) build the content, this
module only lays it out. Files are written atomically (:func:`rollplane.results.write_atomic`).

Example::

    from rollplane import report
    page = report.Report("Bump study", sections=[
        report.Section("Peaks", [report.Text("Peak roll at 3 m/s."),
                                 report.Table(frame, caption="Peaks at 3 m/s")]),
        report.Section("Figure", [report.Figure.from_file("fig3.png", caption="Fig. 3")])])
    report.write_html("report.html", page)
"""
from __future__ import annotations

import base64
import html
import io
import math
import numbers
from dataclasses import dataclass, field
from pathlib import Path

from .results import write_atomic

PNG_SIGNATURE = b"\x89PNG\r\n\x1a\n"

# unit suffixes of data keys (``roll_centre_height_m``), longest first so that ``_N_s_m`` wins
# over ``_m``; used by :func:`key_value_table` to show the unit in its own column
UNIT_SUFFIXES = (
    ("_N_m_rad", "N m/rad"), ("_N_s_m", "N s/m"), ("_kg_m2", "kg m^2"), ("_m_s2", "m/s^2"),
    ("_deg_s", "deg/s"), ("_m_s", "m/s"), ("_N_m", "N/m"), ("_1_s", "1/s"), ("_deg", "deg"),
    ("_rad", "rad"), ("_mm", "mm"), ("_kg", "kg"), ("_Hz", "Hz"), ("_N", "N"), ("_m", "m"),
    ("_s", "s"),
)


@dataclass(frozen=True)
class Text:
    """Plain text; paragraphs separated by blank lines (HTML special characters are escaped)."""

    text: str


@dataclass(frozen=True)
class Bullets:
    """A bulleted list of plain-text items."""

    items: tuple


@dataclass(frozen=True)
class Figure:
    """A figure as PNG bytes, with a caption and optional links (e.g. to its data file).

    Attributes
    ----------
    png : bytes
        The PNG image (embedded in HTML as base64).
    caption : str
        Caption shown under the image.
    alt : str
        Alternative text (default: the caption).
    links : tuple of (str, str)
        ``(text, href)`` pairs shown after the caption, e.g. ``(("data (CSV)", "fig3.csv"),)``;
        relative links work while the report stays next to those files.
    file : str
        File name of the image, used by the Markdown rendering (``![caption](file)``).
    """

    png: bytes
    caption: str = ""
    alt: str = ""
    links: tuple = ()
    file: str = ""

    def __post_init__(self):
        if not isinstance(self.png, bytes) or not self.png.startswith(PNG_SIGNATURE):
            raise ValueError("Figure.png must be the bytes of a PNG image")

    @classmethod
    def from_file(cls, path, caption="", alt="", links=()):
        """A figure from a PNG file ``path`` (its name becomes :attr:`file`)."""
        path = Path(path)
        return cls(path.read_bytes(), caption, alt, tuple(links), path.name)

    @classmethod
    def from_matplotlib(cls, figure, caption="", alt="", links=(), dpi=120):
        """A figure from a matplotlib ``Figure`` (rendered to PNG at ``dpi`` [1/inch])."""
        buffer = io.BytesIO()
        figure.savefig(buffer, format="png", dpi=dpi)
        return cls(buffer.getvalue(), caption, alt, tuple(links))


@dataclass(frozen=True)
class Table:
    """A table from a pandas DataFrame.

    Attributes
    ----------
    frame : pandas.DataFrame
        The data; column names are shown as headers (put units in them, e.g. ``roll [deg]``).
    caption : str
        Caption above the table.
    digits : int
        Significant digits of floating-point cells.
    index : bool
        Show the DataFrame index as the first column(s).
    zero_below : float
        Show numbers smaller in magnitude than this as 0 (e.g. 1e-12 for round-off).
    """

    frame: object
    caption: str = ""
    digits: int = 4
    index: bool = False
    zero_below: float = 0.0


@dataclass(frozen=True)
class Section:
    """A titled section: a sequence of blocks (Text, Bullets, Figure, Table)."""

    title: str
    blocks: tuple = ()
    anchor: str = ""

    def __post_init__(self):
        for block in self.blocks:
            if not isinstance(block, (Text, Bullets, Figure, Table)):
                raise TypeError(f"section {self.title!r}: blocks must be Text, Bullets, Figure "
                                f"or Table, got {type(block).__name__}")


@dataclass(frozen=True)
class Report:
    """A report: title, optional subtitle and key/value facts shown under it, and sections."""

    title: str
    sections: tuple = ()
    subtitle: str = ""
    facts: tuple = field(default=())   # ((label, value), ...), e.g. (("vehicle", "default"),)


# --- formatting ------------------------------------------------------------------------------

def format_value(value, digits=4):
    """A cell as text: floats to ``digits`` significant digits, None as an em dash."""
    if value is None:
        return "\u2014"
    if isinstance(value, bool):
        return "yes" if value else "no"
    if isinstance(value, numbers.Integral):
        return str(int(value))
    if isinstance(value, numbers.Real):
        value = float(value)
        if math.isnan(value):
            return "\u2014"
        if value == 0.0:
            return "0"
        if math.isinf(value):
            return "inf" if value > 0 else "-inf"
        exponent = math.floor(math.log10(abs(value)))
        if -4 <= exponent < digits + 2:
            decimals = max(digits - 1 - exponent, 0)
            return f"{value:.{decimals}f}"
        return f"{value:.{digits - 1}e}"
    return str(value)


def split_unit(key):
    """``("roll_centre_height", "m")`` from ``"roll_centre_height_m"`` (unit ``"-"`` if none)."""
    for suffix, unit in UNIT_SUFFIXES:
        if key.endswith(suffix) and len(key) > len(suffix):
            return key[: -len(suffix)], unit
    return key, "-"


def flatten_mapping(mapping, prefix=""):
    """Nested mappings as ``[(dotted.key, value), ...]`` (leaves only)."""
    rows = []
    for key, value in mapping.items():
        name = f"{prefix}{key}"
        if isinstance(value, dict):
            rows.extend(flatten_mapping(value, f"{name}."))
        else:
            rows.append((name, value))
    return rows


def key_value_table(mapping, exclude=()):
    """A DataFrame ``quantity | value | unit`` from a (nested) mapping whose keys name the unit.

    Keys follow the package's convention of a unit suffix (``spring_preload_N``,
    ``critical_damping_N_s_m``); nested keys are joined by dots (``left.motion_ratio``).
    Top-level keys in ``exclude`` are left out.
    """
    import pandas as pd

    rows = []
    for name, value in flatten_mapping({k: v for k, v in mapping.items() if k not in exclude}):
        head, _, last = name.rpartition(".")
        quantity, unit = split_unit(last)
        rows.append({"quantity": f"{head}.{quantity}" if head else quantity,
                     "value": value, "unit": unit})
    return pd.DataFrame(rows, columns=["quantity", "value", "unit"])


def _table_rows(table):
    frame = table.frame
    if table.index:
        frame = frame.reset_index()
    headers = [str(c) for c in frame.columns]
    def cell(value):
        if (_is_number(value) and value is not None and not isinstance(value, numbers.Integral)
                and abs(value) < table.zero_below):
            value = 0.0
        return format_value(value, table.digits)

    body = [[cell(v) for v in row] for row in frame.itertuples(index=False, name=None)]
    numeric = [all(_is_number(v) for v in frame.iloc[:, j]) and len(frame) > 0
               for j in range(frame.shape[1])]
    return headers, body, numeric


def _is_number(value):
    return value is None or (isinstance(value, numbers.Real) and not isinstance(value, bool))


def markdown_table(frame, digits=4, index=False):
    """A GitHub-flavoured Markdown table of a DataFrame (numbers right-aligned)."""
    headers, body, numeric = _table_rows(Table(frame, digits=digits, index=index))

    def cell(text):
        return str(text).replace("|", "\\|")

    lines = ["| " + " | ".join(cell(h) for h in headers) + " |",
             "|" + "|".join("---:" if n else "---" for n in numeric) + "|"]
    lines += ["| " + " | ".join(cell(c) for c in row) + " |" for row in body]
    return "\n".join(lines)


# --- HTML ------------------------------------------------------------------------------------

STYLE = """
body { font-family: -apple-system, "Segoe UI", Helvetica, Arial, sans-serif; color: #222;
       max-width: 1100px; margin: 2em auto; padding: 0 1.5em; line-height: 1.45; }
h1 { font-size: 1.7em; margin-bottom: 0.1em; }
h2 { font-size: 1.3em; border-bottom: 1px solid #ccc; padding-bottom: 0.2em; margin-top: 2em; }
.subtitle { color: #555; margin-top: 0; }
.facts { border-collapse: collapse; margin: 0.8em 0 1.5em 0; font-size: 0.92em; }
.facts td { padding: 0.1em 1em 0.1em 0; vertical-align: top; }
.facts td:first-child { color: #666; }
table.data { border-collapse: collapse; margin: 0.5em 0 1.2em 0; font-size: 0.9em; }
table.data caption { text-align: left; font-weight: 600; padding-bottom: 0.3em; }
table.data th, table.data td { border: 1px solid #d0d0d0; padding: 0.25em 0.6em; }
table.data th { background: #f2f2f2; }
table.data td.num { text-align: right; font-variant-numeric: tabular-nums; }
figure { margin: 1em 0 1.8em 0; }
figure img { max-width: 100%; height: auto; border: 1px solid #eee; }
figcaption { font-size: 0.92em; color: #333; margin-top: 0.3em; }
figcaption .links { color: #666; }
nav ol { columns: 2; font-size: 0.92em; }
@media print { body { max-width: none; } figure, table { page-break-inside: avoid; } }
"""


def _anchor(section, number):
    return section.anchor or f"section-{number}"


def _html_text(text):
    paragraphs = [p.strip() for p in str(text).split("\n\n") if p.strip()]
    return "\n".join(f"<p>{html.escape(p)}</p>" for p in paragraphs)


def _html_block(block):
    if isinstance(block, Text):
        return _html_text(block.text)
    if isinstance(block, Bullets):
        items = "".join(f"<li>{html.escape(str(item))}</li>" for item in block.items)
        return f"<ul>{items}</ul>"
    if isinstance(block, Figure):
        data = base64.b64encode(block.png).decode("ascii")
        alt = html.escape(block.alt or block.caption, quote=True)
        links = " \u00b7 ".join(f'<a href="{html.escape(href, quote=True)}">{html.escape(text)}</a>'
                                for text, href in block.links)
        caption = html.escape(block.caption)
        if links:
            caption += f' <span class="links">({links})</span>'
        return (f'<figure><img src="data:image/png;base64,{data}" alt="{alt}">'
                f"<figcaption>{caption}</figcaption></figure>")
    headers, body, numeric = _table_rows(block)
    head = "".join(f"<th>{html.escape(h)}</th>" for h in headers)
    rows = "".join(
        "<tr>" + "".join(f'<td class="num">{html.escape(c)}</td>' if n else
                         f"<td>{html.escape(c)}</td>" for c, n in zip(row, numeric)) + "</tr>"
        for row in body)
    caption = f"<caption>{html.escape(block.caption)}</caption>" if block.caption else ""
    return (f'<table class="data">{caption}<thead><tr>{head}</tr></thead>'
            f"<tbody>{rows}</tbody></table>")


def render_html(report, contents=True):
    """The report as one self-contained HTML page (str).

    Parameters
    ----------
    report : Report
    contents : bool
        Add a table of contents linking to the sections.
    """
    parts = ["<!DOCTYPE html>", '<html lang="en"><head><meta charset="utf-8">',
             '<meta name="viewport" content="width=device-width, initial-scale=1">',
             f"<title>{html.escape(report.title)}</title>", f"<style>{STYLE}</style>",
             "</head><body>", f"<h1>{html.escape(report.title)}</h1>"]
    if report.subtitle:
        parts.append(f'<p class="subtitle">{html.escape(report.subtitle)}</p>')
    if report.facts:
        rows = "".join(f"<tr><td>{html.escape(str(k))}</td><td>{html.escape(str(v))}</td></tr>"
                       for k, v in report.facts)
        parts.append(f'<table class="facts">{rows}</table>')
    if contents and report.sections:
        items = "".join(f'<li><a href="#{_anchor(s, i)}">{html.escape(s.title)}</a></li>'
                        for i, s in enumerate(report.sections, 1))
        parts.append(f"<nav><ol>{items}</ol></nav>")
    for i, section in enumerate(report.sections, 1):
        parts.append(f'<section id="{_anchor(section, i)}"><h2>{html.escape(section.title)}</h2>')
        parts.extend(_html_block(block) for block in section.blocks)
        parts.append("</section>")
    parts.append("</body></html>")
    return "\n".join(parts) + "\n"


def write_html(path, report, contents=True):
    """Write :func:`render_html` of ``report`` to ``path`` atomically; returns the path."""
    text = render_html(report, contents=contents)
    write_atomic(path, lambda handle: handle.write(text))
    return Path(path)


# --- Markdown --------------------------------------------------------------------------------

def render_markdown(report):
    """The report as Markdown (figures as image links to :attr:`Figure.file`)."""
    lines = [f"# {report.title}", ""]
    if report.subtitle:
        lines += [report.subtitle, ""]
    for key, value in report.facts:
        lines.append(f"- **{key}**: {value}")
    if report.facts:
        lines.append("")
    for section in report.sections:
        lines += [f"## {section.title}", ""]
        for block in section.blocks:
            if isinstance(block, Text):
                lines += [p.strip() + "\n" for p in block.text.split("\n\n") if p.strip()]
            elif isinstance(block, Bullets):
                lines += [f"- {item}" for item in block.items] + [""]
            elif isinstance(block, Figure):
                target = block.file or ""
                lines += [f"![{block.caption}]({target})" if target else f"*{block.caption}*",
                          ""]
            else:
                if block.caption:
                    lines += [f"**{block.caption}**", ""]
                lines += [markdown_table(block.frame, block.digits, block.index), ""]
    return "\n".join(lines).rstrip() + "\n"


def write_markdown(path, report):
    """Write :func:`render_markdown` of ``report`` to ``path`` atomically; returns the path."""
    text = render_markdown(report)
    write_atomic(path, lambda handle: handle.write(text))
    return Path(path)
