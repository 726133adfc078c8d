"""The folder of ``rollplane reproduce`` (half-car): figures, their tables, summaries, report.

The face of :mod:`rollplane.studies.reproduce`: :func:`write_reproduction` turns a
:class:`~rollplane.studies.reproduce.Reproduction` into ``fig3.png|svg|csv`` ... ``fig9`` (with two
presets also ``presets_sweep`` and ``presets_lateral``), ``summary.json``, ``summary.md`` and a
self-contained ``report.html``, replacing an earlier result atomically
(:func:`rollplane.outputs.write_folder`). The figures are drawn by :mod:`rollplane.plots.reproduce`,
the texts and pages by :mod:`rollplane.writers.reproduce_report`; nothing here computes physics.

The study's own names a user of the folder needs (``reproduce``, ``Reproduction``,
``liftoff_speed``, ``FIGURES``, ...) are importable from here too, so that the command's face is
one import.
"""
from __future__ import annotations

from .. import outputs
from ..plots import reproduce as figures
from ..plots import save_figure
from ..results import write_atomic, write_json
from ..studies.reproduce import (COMPARISON_FIGURES, DEFAULT_DAMPERS, FIGURES,  # noqa: F401
                                 Reproduction, liftoff_speed, reproduce)
# looked up in this module when called (write_folder, _write_figure; the full vehicle's writer
# calls write_table_and_figure of this module), so that replacing them here takes effect
from ..outputs import _exchange, write_table_and_figure  # noqa: F401
from .reproduce_report import (_by_damper, _fmt, _input_titles, _inner_wheel,  # noqa: F401
                               _lateral_a_max, _write_html, _write_markdown, figure_descriptions,
                               figure_section, findings, headline_tables,
                               presets_comparison_table)

MARKER_FILE = ".rollplane-reproduce"   # marks a folder this command may replace


def write_reproduction(reproduction, out, *, progress=False):
    """Write the figures, tables, summaries and report of ``reproduction`` into folder ``out``.

    Files: ``fig3.png|svg|csv`` ... ``fig9``, (two presets) ``presets_sweep`` and
    ``presets_lateral``, ``summary.json``, ``summary.md``, ``report.html``. Everything is built
    in a hidden temporary folder next to ``out`` and then swapped into place, so ``out`` always
    holds either the complete earlier result or the complete new one; a failure or interruption
    removes the temporary folder and leaves ``out`` as it was.

    Parameters
    ----------
    reproduction : Reproduction
        :func:`rollplane.studies.reproduce.reproduce`.
    out : str or Path
        Output folder (created; an earlier result there is replaced, other content refused, see
        :func:`check_output_folder`).
    progress : bool
        Show a progress bar over the files.

    Returns
    -------
    Path
        ``out``.
    """
    return write_folder(out, lambda folder: _write_files(reproduction, folder, progress))


def check_output_folder(out, marker=MARKER_FILE, command="reproduce"):
    """Refuse an output folder that would lose someone's files when replaced.

    ``out`` may be missing, empty, or an earlier result of ``rollplane command`` (it holds the
    file ``marker``, default :data:`MARKER_FILE`); anything else raises ValueError naming it
    (:func:`rollplane.outputs.check_output_folder`).
    """
    outputs.check_output_folder(out, marker, command)


def write_folder(out, write_files, marker=MARKER_FILE, command="reproduce"):
    """Build a command's output folder with ``write_files(folder)`` and swap it into ``out``.

    :func:`rollplane.outputs.write_folder` with this module's defaults (the marker
    :data:`MARKER_FILE` of ``rollplane reproduce``); the atomic swap is this module's
    :func:`_exchange`, looked up when the folder is swapped in (so that replacing it here, e.g.
    by a test of the two-rename fallback, takes effect).

    Returns
    -------
    Path
        ``out`` (absolute).
    """
    return outputs.write_folder(out, write_files, marker, command,
                                exchange=lambda a, b: _exchange(a, b))


def write_marker(reproduction, folder):
    """The marker file that lets a later run replace ``folder`` (:data:`MARKER_FILE`)."""
    write_atomic(folder / MARKER_FILE,
                 lambda h: h.write(f"{reproduction.summary['generator']}\n"))


def figure_names(reproduction):
    """The figures of this result, in report order (the comparison figures with two presets)."""
    return list(FIGURES) + [n for n in COMPARISON_FIGURES if n in reproduction.tables]


def _write_files(reproduction, folder, progress):
    from tqdm.auto import tqdm

    names = figure_names(reproduction)
    steps = [(name, lambda name=name: _write_figure(reproduction, name, folder, figures,
                                                    save_figure)) for name in names]
    steps += [("summary.json", lambda: write_json(folder / "summary.json", reproduction.summary)),
              ("summary.md", lambda: _write_markdown(reproduction, folder)),
              ("report.html", lambda: _write_html(reproduction, folder, names)),
              (MARKER_FILE, lambda: write_marker(reproduction, folder))]
    with tqdm(steps, desc="writing", unit="file", disable=not progress, leave=False) as bar:
        for name, step in bar:
            bar.set_postfix_str(name)
            step()


def build_figure(reproduction, name):
    """The matplotlib Figure ``name`` (``fig3`` ... ``fig9``, ``presets_sweep``, ...)."""
    return _figure(reproduction, name, figures)


def _figure(reproduction, name, figures):
    table = reproduction.tables[name]
    dampers = dict(reproduction.dampers)
    inputs = _input_titles(reproduction)
    speed = reproduction.settings["history_speed_m_s"]
    a_max = _lateral_a_max(reproduction)
    liftoff = reproduction.summary["liftoff_speed"]
    builders = {
        "fig3": lambda: figures.figure_3(table, dampers, inputs, speed),
        "fig4": lambda: figures.figure_4(table, dampers, inputs, speed),
        "fig5": lambda: figures.figure_5(table, dampers, inputs),
        "fig6": lambda: figures.figure_6(table, dampers, inputs),
        "fig7": lambda: figures.figure_7(table, dampers, inputs, liftoff),
        "fig8": lambda: figures.figure_8(table, dampers, a_max),
        "fig9": lambda: figures.figure_9(table, dampers, a_max, _inner_wheel(reproduction)),
        "presets_sweep": lambda: figures.presets_sweep_figure(table, dampers, inputs),
        "presets_lateral": lambda: figures.presets_lateral_figure(table, dampers, a_max),
    }
    return builders[name]()


def _write_figure(reproduction, name, folder, figures, save_figure):
    write_table_and_figure(reproduction.tables[name], lambda: _figure(reproduction, name, figures),
                           folder / name, save_figure)
