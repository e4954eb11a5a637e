"""The figures show the run's data: for every failure mode, each figure's axes (one per joint
where per joint), its lines' data, labels and failure marks are read back from the matplotlib
figure before it is saved; the PNGs are images whose pixels follow the data."""

from dataclasses import replace

import matplotlib.image as mpimg
import numpy as np
import pytest

from simulate.arm import plots
from simulate.arm.plots import plot_all
from simulate.failures import FailureEvent

from .test_metrics import synthetic

FLOOR = 1e-9


@pytest.fixture
def figures(monkeypatch):
    """Every figure ``_finish`` saves, by file name, kept open for inspection."""
    seen = {}
    finish = plots._finish

    def keep(fig, path):
        seen[path.rsplit("/", 1)[-1]] = {
            "axes": [(ax.get_ylabel(), [(ln.get_xdata(), ln.get_ydata(), ln.get_label(),
                                         ln.get_linestyle()) for ln in ax.get_lines()])
                     for ax in fig.axes],
            "title": fig._suptitle.get_text() if fig._suptitle else fig.axes[0].get_title()}
        return finish(fig, path)

    monkeypatch.setattr(plots, "_finish", keep)
    return seen


def _run():
    res = synthetic()
    res = replace(res, events=[FailureEvent(1, 1, 2.0, "stuck", 1.5),
                               FailureEvent(2, 1, 4.0, "lock"),
                               FailureEvent(2, 1, 4.0, "float")],
                  V=np.linspace(3.0, 1.0, res.t.size))
    res.failed[200:, 0] = True
    return res


def _data_lines(lines):
    """Lines drawn over time (not the threshold/failure marks, which have 2 points)."""
    return [ln for ln in lines if len(ln[0]) > 2]


def _vlines(lines):
    return sorted({float(x[0]) for x, y, _, _ in lines if len(x) == 2 and x[0] == x[1]})


def test_all_figures_show_the_run(tmp_path, figures):
    res = _run()
    fixed = replace(res, e=res.e * 10.0)
    files = plot_all(res, str(tmp_path), fixed=fixed, threshold=1e-3)
    names = ["tracking_error.png", "torques.png", "estimates.png", "lyapunov.png",
             "comparison.png"]
    assert [f.rsplit("/", 1)[-1] for f in files] == names
    n = res.e.shape[1]

    track = figures["tracking_error.png"]["axes"]
    assert [a[0] for a in track] == [f"|e_{i + 1}| (rad)" for i in range(n)]
    for i, (_, lines) in enumerate(track):
        (x, y, label, _), = _data_lines(lines)
        assert label == f"|e_{i + 1}|"
        np.testing.assert_array_equal(x, res.t)
        np.testing.assert_array_equal(y, np.maximum(np.abs(res.e[:, i]), FLOOR))
        assert [float(y[0]) for x, y, _, _ in lines if len(x) == 2 and y[0] == y[1]] == [1e-3]
        assert _vlines(lines) == [2.0, 4.0]                 # failure instants marked

    torq = figures["torques.png"]["axes"]
    assert len(torq) == len(res.actuators)
    k = 0
    for i, m in enumerate(res.actuators):
        lines = _data_lines(torq[i][1])
        assert len(lines) == 2 * m                           # commanded and applied each
        for j in range(m):
            np.testing.assert_array_equal(lines[2 * j][1], res.u_cmd[:, k])
            np.testing.assert_array_equal(lines[2 * j + 1][1], res.u_act[:, k])
            assert lines[2 * j][3] == "--" and lines[2 * j + 1][3] == "-"
            k += 1
        assert _vlines(torq[i][1]) == sorted({ev.time for ev in res.events
                                              if ev.joint == i + 1})

    est = figures["estimates.png"]["axes"]
    assert [a[0] for a in est] == ["||theta_hat_ij|| (model units)", "p_hat_ij (N m)"]
    for (_, lines), data in zip(est, (res.theta_norm, res.p_hat)):
        lines = _data_lines(lines)
        assert len(lines) == sum(res.actuators)
        for k, ln in enumerate(lines):
            np.testing.assert_array_equal(ln[1], data[:, k])

    lyap = figures["lyapunov.png"]["axes"]
    np.testing.assert_array_equal(_data_lines(lyap[0][1])[0][1], res.V)
    drop = _data_lines(lyap[1][1])[0][1]
    assert np.all(np.isnan(drop) | (drop > 0))

    comp = figures["comparison.png"]["axes"]
    assert len(comp) == n
    for i, (_, lines) in enumerate(comp):
        f_line, a_line = _data_lines(lines)
        assert (f_line[2], a_line[2]) == ("fixed (non-adaptive)", "adaptive")
        np.testing.assert_array_equal(f_line[1], np.maximum(np.abs(fixed.e[:, i]), FLOOR))
        np.testing.assert_array_equal(a_line[1], np.maximum(np.abs(res.e[:, i]), FLOOR))


def test_saved_images_follow_the_data(tmp_path):
    """The PNG pixels change with the plotted data, and an image is not blank."""
    res = _run()
    a = plots.plot_tracking(res, str(tmp_path / "a.png"), 1e-3)
    b = plots.plot_tracking(replace(res, e=res.e[::-1].copy()), str(tmp_path / "b.png"), 1e-3)
    ia, ib = mpimg.imread(a), mpimg.imread(b)
    assert ia.shape == ib.shape and ia.ndim == 3
    assert np.ptp(ia[..., :3]) > 0.5                        # drawn, not one colour
    assert np.mean(np.any(ia != ib, axis=-1)) > 1e-3        # other data, other pixels
