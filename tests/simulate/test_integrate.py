"""RK4 order and the sampled closed loop's bookkeeping."""

import numpy as np
import pytest

from simulate.loop import integrate_fixed, rk4_step


def oscillator(t, x):
    """Forced oscillator ``x'' = -x + cos(2 t)``: exact solution known."""
    return np.array([x[1], -x[0] + np.cos(2 * t)])


def exact(t):
    # x(0) = 1, x'(0) = 0: x = (4/3) cos t - (1/3) cos 2t
    return np.array([4 / 3 * np.cos(t) - np.cos(2 * t) / 3,
                     -4 / 3 * np.sin(t) + 2 * np.sin(2 * t) / 3])


def test_rk4_is_fourth_order():
    errs = [np.abs(integrate_fixed(oscillator, [1.0, 0.0], 0.0, 3.0, s) - exact(3.0)).max()
            for s in (30, 60, 120, 240)]
    orders = np.log2(np.array(errs[:-1]) / np.array(errs[1:]))
    assert np.all(orders > 3.8) and np.all(orders < 4.3), orders


def test_rk4_step_exact_on_cubic():
    # x' = 3 t^2 integrates exactly (RK4 is exact for polynomials up to degree 3 in t)
    x = rk4_step(lambda t, x: np.array([3 * t * t]), 0.5, np.array([0.0]), 0.7)
    assert x[0] == pytest.approx(1.2 ** 3 - 0.5 ** 3, abs=1e-14)
