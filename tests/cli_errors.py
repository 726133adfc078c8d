"""What a test of bad input checks of the CLI's answer: one line on stderr, no traceback."""
from __future__ import annotations


def one_error_line(capsys):
    """The single line ``rollplane`` printed on stderr (asserted single, without a traceback)."""
    captured = capsys.readouterr()
    lines = captured.err.strip().splitlines()
    assert len(lines) == 1, captured.err
    assert "Traceback" not in captured.err
    return lines[0]
