"""Every figure renders for every failure mode (smoke test on a synthetic run)."""

from dataclasses import replace

import numpy as np

from simulate.failures import FailureEvent
from simulate.arm.plots import plot_all

from .test_metrics import synthetic


def test_all_figures_for_all_modes(tmp_path):
    res = synthetic()
    res = replace(res, events=[FailureEvent(1, 1, 2.0, "stuck", 1.5),
                               FailureEvent(2, 1, 4.0, "lock"),
                               FailureEvent(2, 1, 4.0, "float")],
                  V=np.linspace(3.0, 1.0, res.t.size))
    res.failed[200:, 0] = True
    files = plot_all(res, str(tmp_path), fixed=res, threshold=1e-3)
    assert len(files) == 5
    assert all((tmp_path / f).stat().st_size > 5_000 for f in
               ("tracking_error.png", "torques.png", "estimates.png", "lyapunov.png",
                "comparison.png"))
