"""An identification as a controller's start: ``identify.controller_start``.

The rule is the package runtime's (runtime/identified.py), so that
``ConcurrentController(theta0="identified.json")`` and this helper agree.
"""

from __future__ import annotations

import numpy as np

from runtime.identified import identified_start, union_box

from .identification import load_identified
from .robot import load_package

__all__ = ["controller_start"]


def controller_start(path, use_base: bool = False, dt: float = 1e-3, package=None) -> dict:
    """Initial estimate and projection box of ``ConcurrentController`` from an
    ``identified.json``.

    Parameters
    ----------
    path : path-like
        ``identified.json`` of :func:`identify.fit`.
    use_base : bool
        For a controller estimating base parameters.
    dt : float
        Control period (s) of the model rule whose box is joined for standard parameters.
    package : module, optional
        The generated package; default the one of the record's robot.

    Returns
    -------
    dict
        ``theta0`` ((p,) or (r,) ndarray) and ``theta_bounds`` (``(lo, hi)``), keywords of
        ``ConcurrentController``.
    """
    rec = load_identified(path)
    pkg = package if package is not None else load_package(rec["robot"])
    theta0, box = identified_start(rec, pkg.BASE_MAP, use_base)
    if not use_base:
        rule = pkg.ConcurrentController.default_gains(dt)["theta_bounds"]
        box = union_box(rule, box)
    return {"theta0": np.asarray(theta0), "theta_bounds": (np.asarray(box[0]),
                                                           np.asarray(box[1]))}
