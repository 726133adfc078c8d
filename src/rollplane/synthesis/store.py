"""The results store of a synthesis: every evaluated design, keyed by design and load cases.

SQLite (Python's standard library), one row per evaluated design (SYNTHESIS.md 3)::

    key          TEXT PRIMARY KEY   design_hash:cases_hash
    design_hash  TEXT               hash of the base vehicle file, the design space's fixed
                                    values and the design's variable values
    cases_hash   TEXT               hash of the load cases, preset, solver settings and the
                                    compiled model's source version
    design       TEXT (JSON)        {variable: value}
    measures     TEXT (JSON)        {case name: {measure: value}} (objectives are computed
                                    from these), null for a failed design
    status       TEXT               "ok" or "failed"
    message      TEXT               "ok", or the cause of the failure
    seconds      REAL               wall time of the chunk it was evaluated in, per design [s]

Rows are written one chunk at a time in a single transaction, so a run killed at any moment
leaves only whole chunks behind, and a resumed run evaluates only the designs not stored yet.
JSON holds every float exactly (``repr`` round trip), so objectives computed from a stored
design equal those of a fresh evaluation bit for bit.
"""
from __future__ import annotations

import json
import sqlite3
from pathlib import Path

SCHEMA_VERSION = 1
STORE_NAME = "store.sqlite"

_SCHEMA = """
CREATE TABLE IF NOT EXISTS meta (name TEXT PRIMARY KEY, value TEXT NOT NULL);
CREATE TABLE IF NOT EXISTS evaluations (
    key TEXT PRIMARY KEY,
    design_hash TEXT NOT NULL,
    cases_hash TEXT NOT NULL,
    design TEXT NOT NULL,
    measures TEXT,
    status TEXT NOT NULL,
    message TEXT NOT NULL,
    seconds REAL NOT NULL
);
"""


class StoreError(ValueError):
    """The store file is not a synthesis store of this version."""


class ResultStore:
    """An SQLite results store (``path`` None: in memory, nothing kept).

    Parameters
    ----------
    path : str or Path or None
        The database file (created if missing).
    """

    def __init__(self, path=None):
        self.path = None if path is None else Path(path)
        if self.path is not None:
            self.path.parent.mkdir(parents=True, exist_ok=True)
        try:
            self._db = sqlite3.connect(":memory:" if self.path is None else str(self.path),
                                       timeout=30.0)
            self._db.executescript(_SCHEMA)
            row = self._db.execute("SELECT value FROM meta WHERE name = 'schema'").fetchone()
        except sqlite3.DatabaseError as exc:
            raise StoreError(f"results store {self.path}: not a readable SQLite file ({exc})") \
                from None
        if row is None:
            with self._db:
                self._db.execute("INSERT INTO meta VALUES ('schema', ?)", (str(SCHEMA_VERSION),))
        elif row[0] != str(SCHEMA_VERSION):
            raise StoreError(f"results store {self.path}: schema version {row[0]}, this version "
                             f"of rollplane writes {SCHEMA_VERSION}; use another --out")

    def __len__(self):
        return self._db.execute("SELECT COUNT(*) FROM evaluations").fetchone()[0]

    def __contains__(self, key):
        return self._db.execute("SELECT 1 FROM evaluations WHERE key = ?",
                                (key,)).fetchone() is not None

    def keys(self):
        """Every stored key."""
        return [r[0] for r in self._db.execute("SELECT key FROM evaluations")]

    def get_many(self, keys):
        """``{key: record}`` of the stored ones among ``keys`` (records as in :meth:`put_many`)."""
        out = {}
        keys = list(dict.fromkeys(keys))
        for start in range(0, len(keys), 500):
            block = keys[start:start + 500]
            marks = ",".join("?" * len(block))
            rows = self._db.execute(
                "SELECT key, design_hash, cases_hash, design, measures, status, message, seconds "
                f"FROM evaluations WHERE key IN ({marks})", block)
            for key, dh, ch, design, meas, status, message, seconds in rows:
                out[key] = {"key": key, "design_hash": dh, "cases_hash": ch,
                            "design": json.loads(design),
                            "measures": None if meas is None else json.loads(meas),
                            "status": status, "message": message, "seconds": seconds}
        return out

    def put_many(self, records):
        """Store records in one transaction (a key already stored is left as it is).

        Each record is a dict with ``key``, ``design_hash``, ``cases_hash``, ``design`` (dict),
        ``measures`` (dict or None), ``status``, ``message``, ``seconds``.
        """
        rows = [(r["key"], r["design_hash"], r["cases_hash"],
                 json.dumps(r["design"], sort_keys=True, allow_nan=False),
                 None if r["measures"] is None else json.dumps(r["measures"], sort_keys=True,
                                                               allow_nan=False),
                 r["status"], r["message"], float(r["seconds"])) for r in records]
        with self._db:
            self._db.executemany(
                "INSERT OR IGNORE INTO evaluations VALUES (?, ?, ?, ?, ?, ?, ?, ?)", rows)

    def close(self):
        self._db.close()

    def __enter__(self):
        return self

    def __exit__(self, *exc):
        self.close()
