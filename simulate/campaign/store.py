"""The results store: one SQLite file, one row per finished run, written as each run finishes.

Why SQLite and not Parquet: a Parquet file is written whole (its footer comes last), so
appending one row per finished run means a file per run or rewriting the file, and a process
killed mid-write leaves a file without a footer. SQLite commits each row as its own
transaction in a write-ahead log: a client killed at any instant leaves every committed row
intact and no partial row (the uncommitted tail is discarded on the next open). The run key is
the primary key, so a run delivered twice (a worker that died after finishing) is stored once.
:meth:`ResultStore.to_parquet` exports a finished campaign for analysis tools.

Tables
------
``meta(key, value)``
    ``kind``, ``definition`` (canonical JSON), ``digest``, ``coordinates`` (JSON list).
``runs``
    ``run_key`` (primary key, ``"<pattern label>#<sample>"``), ``idx``, ``pattern_id``,
    ``pattern`` (label), ``n_failed``, ``sample``, ``seed``, ``status`` (``"ok"`` or
    ``"error"``), ``error`` (exception type and message), ``feasible`` (0/1: the kind's sampler found
    the drawn failures within what the remaining actuators can carry; error rows count as
    feasible), ``reconverged`` (0/1),
    ``reconverge_s``, ``final_window_max``, ``failures`` (JSON list: joint, actuator, time (s),
    mode, value (N m)), ``failed_coordinates``, ``error_max`` (JSON lists), ``metrics`` (JSON,
    every figure of the run), ``wall_s`` (s, the run on its worker), ``worker`` (address),
    ``finished_at`` (Unix time, s).
"""

from __future__ import annotations

import json
import math
import os
import sqlite3
import time
from typing import Optional

from ..errors import ScenarioError
from .spec import RunSpec, definition_digest

__all__ = ["ResultStore", "COLUMNS"]

COLUMNS = ("run_key", "idx", "pattern_id", "pattern", "n_failed", "sample", "seed", "status",
           "error", "feasible", "reconverged", "reconverge_s", "final_window_max", "failures",
           "failed_coordinates", "error_max", "metrics", "wall_s", "worker", "finished_at")
_JSON = ("failures", "failed_coordinates", "error_max", "metrics")
#: Rows of runs lost with their workers (rerun by --resume).
_LOST = "status = 'error' AND error LIKE 'KilledWorker%'"

_SCHEMA = """
CREATE TABLE IF NOT EXISTS meta (key TEXT PRIMARY KEY, value TEXT NOT NULL);
CREATE TABLE IF NOT EXISTS runs (
    run_key TEXT PRIMARY KEY, idx INTEGER NOT NULL, pattern_id INTEGER NOT NULL,
    pattern TEXT NOT NULL, n_failed INTEGER NOT NULL, sample INTEGER NOT NULL,
    seed INTEGER NOT NULL, status TEXT NOT NULL CHECK (status IN ('ok', 'error')),
    error TEXT, feasible INTEGER NOT NULL DEFAULT 1, reconverged INTEGER NOT NULL, reconverge_s REAL, final_window_max REAL,
    failures TEXT NOT NULL, failed_coordinates TEXT NOT NULL, error_max TEXT NOT NULL,
    metrics TEXT NOT NULL, wall_s REAL NOT NULL, worker TEXT NOT NULL,
    finished_at REAL NOT NULL);
"""


def _clean(x):
    """JSON-able copy with non-finite floats as None (strict JSON)."""
    if isinstance(x, dict):
        return {str(k): _clean(v) for k, v in x.items()}
    if isinstance(x, (list, tuple)):
        return [_clean(v) for v in x]
    if hasattr(x, "tolist"):
        return _clean(x.tolist())
    if isinstance(x, float) and not math.isfinite(x):
        return None
    return x


def _num(x) -> Optional[float]:
    return None if x is None or not math.isfinite(float(x)) else float(x)


class ResultStore:
    """An open results store.

    Parameters
    ----------
    path : str
        SQLite file.
    kind : str
        Controller kind of the campaign.
    definition : dict
        The campaign definition (see :class:`~simulate.campaign.spec.Campaign`).
    coordinates : sequence of str
    resume : bool
        Continue the campaign already in ``path``. Without it an existing store with runs is an
        error (never overwritten); with it the stored definition must equal ``definition``.

    Raises
    ------
    ScenarioError
        ``path`` holds another campaign, or holds runs and ``resume`` is false.
    """

    def __init__(self, path: str, kind: str, definition: dict, coordinates=(),
                 resume: bool = False):
        self.path = path
        d = os.path.dirname(os.path.abspath(path))
        os.makedirs(d, exist_ok=True)
        try:
            self._db = sqlite3.connect(path, timeout=30.0, isolation_level=None)
            self._db.execute("PRAGMA journal_mode=WAL")
            self._db.execute("PRAGMA synchronous=NORMAL")
            self._db.executescript(_SCHEMA)
            cols = {r[1] for r in self._db.execute("PRAGMA table_info(runs)")}
            if "feasible" not in cols:  # a store written before the column existed
                self._db.execute("ALTER TABLE runs ADD COLUMN feasible INTEGER NOT NULL "
                                 "DEFAULT 1")
        except sqlite3.DatabaseError as exc:
            raise ScenarioError(path, "results store", f"is not a results store ({exc})") \
                from exc
        meta = dict(self._db.execute("SELECT key, value FROM meta").fetchall())
        digest = definition_digest({"kind": kind, **definition})
        canon = json.dumps(_clean(definition), sort_keys=True)
        if meta and self.count():
            if not resume:
                self.close()
                raise ScenarioError(path, "--out", "already holds a campaign; pass --resume to "
                                                   "continue it, or choose another --out")
            if meta.get("digest") != digest:
                old = json.loads(meta.get("definition", "{}"))
                new = _clean(definition)
                diff = sorted(k for k in set(old) | set(new) if old.get(k) != new.get(k))
                self.close()
                raise ScenarioError(path, f"definition.{diff[0] if diff else 'kind'}",
                                    "differs from the campaign in this store (differing "
                                    f"fields: {', '.join(diff) or 'kind'}); --resume continues "
                                    "the same campaign only")
        else:  # new store, or one that never got a run: (re)write its definition
            self._db.execute("BEGIN")
            for k, v in (("kind", kind), ("definition", canon), ("digest", digest),
                         ("coordinates", json.dumps(list(coordinates)))):
                self._db.execute("INSERT OR REPLACE INTO meta VALUES (?, ?)", (k, v))
            self._db.execute("COMMIT")
        self.kind, self.definition = kind, json.loads(canon)
        self.coordinates = tuple(json.loads(self._meta("coordinates") or "[]"))

    def _meta(self, key: str) -> Optional[str]:
        row = self._db.execute("SELECT value FROM meta WHERE key = ?", (key,)).fetchone()
        return row[0] if row else None

    def count(self) -> int:
        """Number of stored runs."""
        return int(self._db.execute("SELECT COUNT(*) FROM runs").fetchone()[0])

    def reconverged(self) -> int:
        """Number of stored runs that re-converged."""
        return int(self._db.execute("SELECT COUNT(*) FROM runs WHERE reconverged = 1")
                   .fetchone()[0])

    def keys(self) -> set:
        """Keys of the runs that are done: every stored run but those lost with their worker.

        A row whose error is ``KilledWorker`` (the run's workers died, see
        ``docs/campaigns.md``) is not a property of the run alone (a run queued on a dying
        worker is charged too), so ``--resume`` runs it again and :meth:`add` replaces it.
        """
        return {r[0] for r in self._db.execute(
            f"SELECT run_key FROM runs WHERE NOT ({_LOST})")}

    def add(self, spec: RunSpec, row: dict) -> bool:
        """Store one finished run (its own transaction); ``False`` if the key was done already.

        Parameters
        ----------
        spec : RunSpec
        row : dict
            ``status``, ``error``, ``failures``, ``wall_s``, ``worker`` and the result fields of
            :data:`~simulate.campaign.spec.RESULT_FIELDS`.
        """
        failures = _clean(row.get("failures") or [])
        values = (spec.key, spec.index, spec.pattern_id, spec.label, len(failures), spec.sample,
                  spec.seed, row["status"], row.get("error"), int(bool(row.get("feasible", True))),
                  int(bool(row.get("reconverged"))),
                  _num(row.get("reconverge_s")), _num(row.get("final_window_max")),
                  json.dumps(failures), json.dumps(_clean(row.get("failed_coordinates") or [])),
                  json.dumps(_clean(row.get("error_max") or [])),
                  json.dumps(_clean(row.get("metrics") or {}), sort_keys=True),
                  float(row.get("wall_s", 0.0)), str(row.get("worker", "")), time.time())
        update = ", ".join(f"{c} = excluded.{c}" for c in COLUMNS[1:])
        cur = self._db.execute(f"INSERT INTO runs ({', '.join(COLUMNS)}) VALUES "
                               f"({', '.join('?' * len(COLUMNS))}) ON CONFLICT(run_key) DO "
                               f"UPDATE SET {update} WHERE runs.status = 'error' AND "
                               f"runs.error LIKE 'KilledWorker%'", values)
        return cur.rowcount == 1

    def rows(self) -> list:
        """Every stored run as a dict (JSON columns decoded), in campaign order."""
        cur = self._db.execute(f"SELECT {', '.join(COLUMNS)} FROM runs ORDER BY idx")
        out = []
        for rec in cur.fetchall():
            r = dict(zip(COLUMNS, rec))
            for k in _JSON:
                r[k] = json.loads(r[k])
            r["reconverged"] = bool(r["reconverged"])
            r["feasible"] = bool(r["feasible"])
            out.append(r)
        return out

    def to_parquet(self, path: str) -> str:
        """Write every run to a Parquet file (JSON columns kept as text); returns ``path``."""
        import pyarrow as pa
        import pyarrow.parquet as pq

        cur = self._db.execute(f"SELECT {', '.join(COLUMNS)} FROM runs ORDER BY idx")
        recs = cur.fetchall()
        table = pa.table({c: [r[i] for r in recs] for i, c in enumerate(COLUMNS)})
        tmp = path + ".tmp"
        pq.write_table(table, tmp)
        os.replace(tmp, path)
        return path

    def close(self) -> None:
        """Close the connection (idempotent)."""
        if self._db is not None:
            self._db.close()
            self._db = None

    def __enter__(self):
        return self

    def __exit__(self, *exc):
        self.close()
