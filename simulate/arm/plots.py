"""PNG figures of a run (matplotlib, Agg backend).

Every figure marks the failure instants with labelled vertical lines. Errors are drawn as
``|e_i|`` on a log scale, which shows both the transients and the convergence to the
millirad level in one picture.
"""

from __future__ import annotations

import os

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

from ..metrics import actuator_labels  # noqa: E402

__all__ = ["plot_tracking", "plot_torques", "plot_estimates", "plot_lyapunov",
           "plot_comparison", "plot_all"]

_FLOOR = 1e-9  # lower clip for log-scale error plots


def _event_text(ev) -> str:
    what = f"stuck {ev.value:+.3g}" if ev.mode == "stuck" else \
        {"lock": "locked", "float": "floating"}[ev.mode]
    return f"J{ev.joint}A{ev.actuator} {what}"


def _mark_failures(ax, events, label: bool = True) -> None:
    by_time: dict = {}
    for ev in events:
        by_time.setdefault(ev.time, []).append(_event_text(ev))
    for t, texts in sorted(by_time.items()):
        ax.axvline(t, color="crimson", lw=1.0, ls="--", alpha=0.8)
        if label:
            ax.annotate(", ".join(texts), xy=(t, 1.0), xycoords=("data", "axes fraction"),
                        xytext=(3, -3), textcoords="offset points", ha="left", va="top",
                        fontsize=7, color="crimson", rotation=0)


def _finish(fig, path: str) -> str:
    fig.tight_layout()
    os.makedirs(os.path.dirname(os.path.abspath(path)), exist_ok=True)
    fig.savefig(path, dpi=110)
    plt.close(fig)
    return path


def plot_tracking(res, path: str, threshold: float = None, title: str = "") -> str:
    """``|e_i(t)|`` per joint, log scale, threshold and failure instants marked."""
    n = res.e.shape[1]
    fig, axes = plt.subplots(n, 1, figsize=(9, 1.9 * n + 0.8), sharex=True, squeeze=False)
    for i, ax in enumerate(axes[:, 0]):
        ax.semilogy(res.t, np.maximum(np.abs(res.e[:, i]), _FLOOR), lw=0.9, color="tab:blue",
                    label=f"|e_{i + 1}|")
        if threshold:
            ax.axhline(threshold, color="gray", ls=":", lw=1, label=f"{threshold:g} rad")
        _mark_failures(ax, res.events, label=(i == 0))
        ax.set_ylabel(f"|e_{i + 1}| (rad)")
        ax.grid(True, which="major", alpha=0.3)
        ax.legend(loc="lower right", fontsize=7)
    axes[-1, 0].set_xlabel("time (s)")
    fig.suptitle(title or f"Tracking error per joint{' - ' + res.label if res.label else ''}")
    return _finish(fig, path)


def plot_torques(res, path: str, title: str = "") -> str:
    """Per joint, each actuator's commanded (dashed) and applied (solid) torque.

    The time during which an actuator is failed is shaded in its colour.
    """
    labels = actuator_labels(res.actuators)
    n = len(res.actuators)
    fig, axes = plt.subplots(n, 1, figsize=(11, 2.0 * n + 0.8), sharex=True, squeeze=False)
    colors = plt.rcParams["axes.prop_cycle"].by_key()["color"]
    k = 0
    for i, m in enumerate(res.actuators):
        ax = axes[i, 0]
        for j in range(m):
            c = colors[j % len(colors)]
            ax.plot(res.t, res.u_cmd[:, k], ls="--", lw=0.8, color=c,
                    label=f"{labels[k]} commanded")
            ax.plot(res.t, res.u_act[:, k], ls="-", lw=1.2, color=c, alpha=0.8,
                    label=f"{labels[k]} applied")
            failed = np.flatnonzero(res.failed[:, k])
            if failed.size:
                ax.axvspan(res.t[failed[0]], res.t[-1] + res.dt, color=c, alpha=0.12,
                           label=f"{labels[k]} failed")
            k += 1
        _mark_failures(ax, [ev for ev in res.events if ev.joint == i + 1])
        ax.set_ylabel(f"joint {i + 1} (N m)")
        ax.grid(True, alpha=0.3)
        ax.legend(loc="upper left", bbox_to_anchor=(1.01, 1.0), fontsize=7, frameon=False)
    axes[-1, 0].set_xlabel("time (s)")
    fig.suptitle(title or "Actuator torques: commanded vs applied")
    return _finish(fig, path)


def plot_estimates(res, path: str, title: str = "") -> str:
    """``||theta_hat_ij||`` and ``p_hat_ij`` per actuator over time."""
    labels = actuator_labels(res.actuators)
    fig, (a1, a2) = plt.subplots(2, 1, figsize=(9, 6), sharex=True)
    for k, lab in enumerate(labels):
        a1.plot(res.t, res.theta_norm[:, k], lw=1, label=lab)
        a2.plot(res.t, res.p_hat[:, k], lw=1, label=lab)
    for ax in (a1, a2):
        _mark_failures(ax, res.events, label=ax is a1)
        ax.grid(True, alpha=0.3)
        ax.legend(loc="best", fontsize=7, ncol=max(1, len(labels) // 6 + 1))
    a1.set_ylabel("||theta_hat_ij|| (model units)")
    a2.set_ylabel("p_hat_ij (N m)")
    a2.set_xlabel("time (s)")
    fig.suptitle(title or "Parameter and failure estimates per actuator")
    return _finish(fig, path)


def plot_lyapunov(res, path: str, title: str = "") -> str:
    """``V(t)`` of (4.7), and its decrease since the last failure instant.

    ``V`` jumps at failures (the ideal estimates change) and decreases in between; the lower
    panel shows ``V(t_k^+) - V(t)`` on a log scale, which grows monotonically within a segment
    exactly when ``V`` decreases.
    """
    fig, (a1, a2) = plt.subplots(2, 1, figsize=(9, 5.5), sharex=True)
    a1.plot(res.t, res.V, lw=1.2, color="tab:purple", label="V(t)")
    a1.set_ylabel("V (J)")
    a1.set_title(title or "Lyapunov function V(t) (4.7)")
    starts = sorted({0.0} | {ev.time for ev in res.events})
    drop = np.full_like(res.V, np.nan)
    for a, b in zip(starts, starts[1:] + [np.inf]):
        idx = np.flatnonzero((res.t >= a - 1e-12) & (res.t < b - 1e-12))
        if idx.size:
            drop[idx] = res.V[idx[0]] - res.V[idx]
    a2.semilogy(res.t, np.where(drop > 0, drop, np.nan), lw=1.2, color="tab:green",
                label="V(t_k+) - V(t), t_k the last failure instant")
    a2.set_ylabel("decrease (J)")
    a2.set_xlabel("time (s)")
    for ax in (a1, a2):
        _mark_failures(ax, res.events, label=ax is a1)
        ax.grid(True, which="both", alpha=0.3)
        ax.legend(loc="lower right", fontsize=8)
    return _finish(fig, path)


def plot_comparison(adaptive, fixed, path: str, threshold: float = None,
                    title: str = "") -> str:
    """``|e_i(t)|`` per joint for the adaptive and the fixed (non-adaptive) controller."""
    n = adaptive.e.shape[1]
    fig, axes = plt.subplots(n, 1, figsize=(9, 1.9 * n + 0.8), sharex=True, squeeze=False)
    for i, ax in enumerate(axes[:, 0]):
        ax.semilogy(fixed.t, np.maximum(np.abs(fixed.e[:, i]), _FLOOR), lw=0.9,
                    color="tab:orange", label="fixed (non-adaptive)")
        ax.semilogy(adaptive.t, np.maximum(np.abs(adaptive.e[:, i]), _FLOOR), lw=0.9,
                    color="tab:blue", label="adaptive")
        if threshold:
            ax.axhline(threshold, color="gray", ls=":", lw=1, label=f"{threshold:g} rad")
        _mark_failures(ax, adaptive.events, label=(i == 0))
        ax.set_ylabel(f"|e_{i + 1}| (rad)")
        ax.grid(True, alpha=0.3)
        ax.legend(loc="lower right", fontsize=7)
    axes[-1, 0].set_xlabel("time (s)")
    fig.suptitle(title or "Tracking error: adaptive compensation vs fixed controller")
    return _finish(fig, path)


def plot_all(res, out_dir: str, fixed=None, threshold: float = None) -> list:
    """Write every figure of a run into ``out_dir``; returns the file paths."""
    files = [plot_tracking(res, os.path.join(out_dir, "tracking_error.png"), threshold),
             plot_torques(res, os.path.join(out_dir, "torques.png")),
             plot_estimates(res, os.path.join(out_dir, "estimates.png"))]
    if res.V is not None:
        files.append(plot_lyapunov(res, os.path.join(out_dir, "lyapunov.png")))
    if fixed is not None:
        files.append(plot_comparison(res, fixed, os.path.join(out_dir, "comparison.png"),
                                     threshold))
    return files
