"""Reading and checking measurement files: ``t, q1..qn, tau1..taun`` (optional ``qd1..qdn``,
``qdd1..qddn``), one sample per row, comma-separated with a header line.

Every problem is an :class:`identify.errors.IdentifyError` naming the file and the column (and
the row, counted from 1 after the header): a missing column, a joint count other than the
robot's, an empty or non-numeric or NaN entry, time that does not increase, too few samples,
a position outside the joint's stated range.
"""

from __future__ import annotations

import csv
import re
from dataclasses import dataclass
from pathlib import Path
from typing import Optional

import numpy as np

from .errors import IdentifyError

__all__ = ["Measurements", "read_csv", "write_csv", "check_positions", "MIN_SAMPLES"]

#: Fewest samples a fit accepts, per base parameter and joint: ``N n >= MIN_SAMPLES r``.
MIN_SAMPLES = 3


@dataclass
class Measurements:
    """One measurement file's samples.

    Attributes
    ----------
    source : str
        The file.
    t : (N,) ndarray
        Time (s), strictly increasing.
    q, tau : (N, n) ndarray
        Positions (rad | m) and joint torques (N m | N).
    qd, qdd : (N, n) ndarray or None
        Velocities and accelerations when the file has them.
    """

    source: str
    t: np.ndarray
    q: np.ndarray
    tau: np.ndarray
    qd: Optional[np.ndarray] = None
    qdd: Optional[np.ndarray] = None


def _columns(header, prefix):
    """Joint indices (1-based) of the columns named ``<prefix><k>``."""
    pat = re.compile(rf"^{prefix}(\d+)$")
    return sorted(int(m.group(1)) for h in header for m in [pat.match(h)] if m)


def _table(path: Path):
    try:
        with open(path, newline="", encoding="utf-8") as fh:
            rows = list(csv.reader(fh))
    except OSError as exc:
        raise IdentifyError(path, "", f"cannot be read ({exc.strerror or exc})") from exc
    rows = [r for r in rows if r and any(c.strip() for c in r)]
    if not rows:
        raise IdentifyError(path, "", "is empty (expected a header line t, q1.., tau1..)")
    return [h.strip() for h in rows[0]], rows[1:]


def _numbers(path, header, rows):
    data = np.full((len(rows), len(header)), np.nan)
    for k, row in enumerate(rows):
        if len(row) != len(header):
            raise IdentifyError(path, "", f"row {k + 1} has {len(row)} fields, the header "
                                          f"{len(header)}")
        for j, cell in enumerate(row):
            try:
                data[k, j] = float(cell)
            except ValueError:
                raise IdentifyError(path, header[j], f"row {k + 1}: {cell.strip()!r} is not a "
                                                     "number") from None
    bad = np.argwhere(~np.isfinite(data))
    if bad.size:
        k, j = bad[0]
        raise IdentifyError(path, header[j], f"row {k + 1} is NaN, infinite or empty "
                            f"({len(np.unique(bad[:, 0]))} such rows); remove or fill them")
    return data


def _check_joints(path, header, n, robot):
    for prefix, required in (("q", True), ("tau", True), ("qd", False), ("qdd", False)):
        have = _columns(header, prefix)
        if not have and not required:
            continue
        if have != list(range(1, len(have) + 1)) or len(have) != n:
            cols = ", ".join(f"{prefix}{k}" for k in have) or "none"
            raise IdentifyError(path, f"{prefix}{n if len(have) < n else len(have)}",
                                f"{robot} has {n} joints, so the file needs columns "
                                f"{prefix}1..{prefix}{n}; it has {cols}")


def read_csv(path, n: int, robot: str = "the robot", min_rows: int = 2) -> Measurements:
    """Read and check a measurement file.

    Parameters
    ----------
    path : path-like
    n : int
        The robot's joint count.
    robot : str
        Its name, for messages.
    min_rows : int
        Fewest samples accepted.

    Returns
    -------
    Measurements

    Raises
    ------
    IdentifyError
        See the module docstring.
    """
    path = Path(path)
    header, rows = _table(path)
    if "t" not in header:
        raise IdentifyError(path, "t", f"missing (the header is {', '.join(header)})")
    _check_joints(path, header, n, robot)
    data = _numbers(path, header, rows)
    if data.shape[0] < min_rows:
        raise IdentifyError(path, "", f"has {data.shape[0]} samples, too few: at least "
                                      f"{min_rows} are needed for {robot}")
    col = {h: data[:, j] for j, h in enumerate(header)}
    t = col["t"]
    back = np.flatnonzero(np.diff(t) <= 0)
    if back.size:
        k = int(back[0]) + 1
        raise IdentifyError(path, "t", f"time does not increase at row {k + 1} "
                                       f"({t[k - 1]:g} then {t[k]:g} s)")

    def block(prefix):
        return np.column_stack([col[f"{prefix}{i}"] for i in range(1, n + 1)]) \
            if f"{prefix}1" in col else None
    return Measurements(str(path), t, block("q"), block("tau"), block("qd"), block("qdd"))


def check_positions(meas: Measurements, lower, upper, names, tol: float = 1e-9) -> None:
    """Raise :class:`IdentifyError` where a position leaves its joint's stated range
    (``lower``, ``upper`` (n,) with ``±inf`` where none), naming the column and the row."""
    lo, hi = np.asarray(lower, dtype=float), np.asarray(upper, dtype=float)
    out = (meas.q < lo - tol) | (meas.q > hi + tol)
    if out.any():
        k, i = np.argwhere(out)[0]
        raise IdentifyError(meas.source, f"q{i + 1}", f"row {k + 1}: {meas.q[k, i]:g} is outside "
                            f"joint {names[i]}'s range [{lo[i]:g}, {hi[i]:g}] "
                            f"({int(out[:, i].sum())} samples outside)")


def write_csv(path, t, blocks: dict) -> None:
    """Write ``t`` and ``{prefix: (N, n) array}`` as columns ``t, <prefix>1..<prefix>n, ...``
    (in the order of ``blocks``), full double precision."""
    cols, names = [np.asarray(t, dtype=float).reshape(-1, 1)], ["t"]
    for prefix, arr in blocks.items():
        arr = np.asarray(arr, dtype=float)
        cols.append(arr)
        names += [f"{prefix}{i + 1}" for i in range(arr.shape[1])]
    np.savetxt(path, np.hstack(cols), delimiter=",", header=",".join(names), comments="",
               fmt="%.17g")
