"""Files of the concurrent-actuation failure-compensation controller (docs/conventions.md).

The C controller is two thin templates (``c/concurrent.h.j2``, ``c/concurrent.c.j2``) rendered
with the sizes computed here; it calls the generated ``<robot>_regressor`` and
``<robot>_base_regressor``. The Python class lives in ``concurrent_runtime.py`` and is copied
verbatim into the package as ``_concurrent.py``.
"""

from __future__ import annotations

from pathlib import Path

__all__ = ["concurrent_context", "CONCURRENT_TEMPLATES", "RUNTIME_SOURCE"]

#: ``(template, output file pattern)`` pairs rendered per robot.
CONCURRENT_TEMPLATES = (("c/concurrent.h.j2", "{robot}_concurrent.h"),
                        ("c/concurrent.c.j2", "{robot}_concurrent.c"))

#: Python runtime copied into the package as ``_concurrent.py``.
RUNTIME_SOURCE = Path(__file__).with_name("concurrent_runtime.py")


def concurrent_context(meta: dict) -> dict:
    """Template context from a model's metadata (see ``derive.specs.build_metadata``).

    Returns
    -------
    dict
        ``robot``, ``n``, ``n_act`` (sum of m_i), ``p``, ``pb``, ``p_max``, ``actuators``,
        ``joint_of`` and ``m_of`` (per actuator, joint-major), ``guard``.
    """
    acts = [int(m) for m in meta["actuators"]]
    if any(m < 1 for m in acts):
        raise ValueError(f"{meta['robot']}: every joint needs at least one actuator, got {acts}")
    p, pb = len(meta["param_names"]), len(meta["base_param_names"])
    return {
        "robot": meta["robot"],
        "n": int(meta["n"]),
        "n_act": sum(acts),
        "p": p,
        "pb": pb,
        "p_max": max(p, pb),
        "actuators": acts,
        "joint_of": [i for i, m in enumerate(acts) for _ in range(m)],
        "m_of": [m for m in acts for _ in range(m)],
        "guard": f"{meta['robot'].upper()}_CONCURRENT_H",
    }
