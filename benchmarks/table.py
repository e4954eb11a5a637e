"""The plain-text table every benchmark prints."""

from __future__ import annotations

__all__ = ["print_table"]


def print_table(rows, header) -> None:
    """Print ``rows`` (lists of cells) under ``header``, columns left-aligned to their widest
    cell, a dashed rule under the header and an empty line after."""
    widths = [max(len(str(r[i])) for r in rows + [header]) for i in range(len(header))]
    line = "  ".join(h.ljust(w) for h, w in zip(header, widths))
    print(line)
    print("-" * len(line))
    for r in rows:
        print("  ".join(str(c).ljust(w) for c, w in zip(r, widths)))
    print()
