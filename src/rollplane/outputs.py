"""Output folders written as a whole: built in a hidden folder next to them, then swapped in.

Every command that writes a folder (``rollplane reproduce`` on either model, ``validate``,
``compare``, ``calibrate``) goes through :func:`write_folder`: the files are written into a
hidden temporary folder next to ``out``, then put in place atomically (Linux
``renameat2(RENAME_EXCHANGE)``; elsewhere two renames, undone if the second fails), so ``out``
holds either the complete earlier result or the complete new one. A folder is replaced only if it
is missing, empty or holds the command's marker file (:func:`check_output_folder`).
:func:`write_table_and_figure` writes one figure with its data table.
"""
from __future__ import annotations

import ctypes
import os
import secrets
import shutil
import sys
from pathlib import Path

from .results import write_atomic


def check_output_folder(out, marker, command):
    """Refuse an output folder that would lose someone's files when replaced.

    ``out`` may be missing, empty, or an earlier result of ``rollplane command`` (it holds the
    file ``marker``); anything else raises ValueError naming it.
    """
    out = Path(out)
    if out.exists() or out.is_symlink():
        if not out.is_dir():
            raise ValueError(f"out: {out} exists and is not a folder")
        if any(out.iterdir()) and not (out / marker).is_file():
            raise ValueError(f"out: {out} is not empty and was not written by rollplane "
                             f"{command} (no {marker} file); choose a new or empty folder")


def write_folder(out, write_files, marker, command, *, exchange=None):
    """Build a command's output folder with ``write_files(folder)`` and swap it into ``out``.

    The files are written into a hidden temporary folder next to ``out``, then put in place
    atomically (an earlier result of ``rollplane command`` is replaced, other content refused,
    see :func:`check_output_folder`); a failure or interruption removes the temporary folder and
    leaves ``out`` as it was. ``write_files`` must also write the file ``marker``. Every command
    that writes a folder (reproduce, validate, compare, calibrate) goes through here.

    Parameters
    ----------
    out : str or Path
        The output folder.
    write_files : callable
        ``write_files(folder)`` writes every file into ``folder`` (a Path).
    marker : str
        Name of the file that marks the command's results.
    command : str
        The command's name (for the error message).
    exchange : callable, optional
        ``exchange(a, b) -> bool`` swaps two paths atomically (default :func:`_exchange`).

    Returns
    -------
    Path
        ``out`` (absolute).
    """
    out = Path(out).absolute()
    check_output_folder(out, marker, command)
    out.parent.mkdir(parents=True, exist_ok=True)
    staging = out.parent / f".{out.name}.partial-{secrets.token_hex(4)}"
    staging.mkdir()
    try:
        write_files(staging)
        _swap_into_place(staging, out, exchange)
    except BaseException:
        shutil.rmtree(staging, ignore_errors=True)
        raise
    return out


def write_table_and_figure(table, build, stem, save_figure):
    """``stem.csv`` from the DataFrame ``table``, then ``stem.png``/``.svg`` of ``build()``."""
    write_atomic(stem.with_suffix(".csv"),
                 lambda handle: table.to_csv(handle, index=False, float_format="%.10g"))
    save_figure(build(), stem)


def _swap_into_place(staging, out, exchange=None):
    """Put the finished folder ``staging`` at ``out``, replacing an earlier one atomically
    (``exchange`` as of :func:`write_folder`)."""
    exchange = _exchange if exchange is None else exchange
    if not (out.exists() or out.is_symlink()):
        os.rename(staging, out)
        return
    if exchange(staging, out):
        shutil.rmtree(staging, ignore_errors=True)   # now holds the earlier result
        return
    # no atomic exchange on this system: two renames, undone if the second fails
    old = out.parent / f".{out.name}.old-{secrets.token_hex(4)}"
    os.rename(out, old)
    try:
        os.rename(staging, out)
    except BaseException:
        os.rename(old, out)
        raise
    shutil.rmtree(old, ignore_errors=True)


def _exchange(a, b):
    """Swap two paths atomically (Linux ``renameat2(RENAME_EXCHANGE)``); False if unsupported."""
    if not sys.platform.startswith("linux"):
        return False
    try:
        renameat2 = ctypes.CDLL(None, use_errno=True).renameat2
    except (OSError, AttributeError):
        return False
    renameat2.argtypes = (ctypes.c_int, ctypes.c_char_p, ctypes.c_int, ctypes.c_char_p,
                          ctypes.c_uint)
    renameat2.restype = ctypes.c_int
    at_fdcwd, rename_exchange = -100, 2
    return renameat2(at_fdcwd, os.fsencode(a), at_fdcwd, os.fsencode(b), rename_exchange) == 0
