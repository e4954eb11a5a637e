"""PNG figures of a cooperative run (matplotlib, Agg backend); failure instants marked.

``tracking_error.png`` (``|e|`` per task coordinate, log scale), ``torques.png`` (commanded and
applied, one panel per arm), ``estimates.png`` (``‖θ̂_j‖``, ``‖ρ̂_j‖``, ``‖K̂_j‖`` per actuator),
``lyapunov.png`` and ``comparison.png`` (adaptive against the fixed controller).
"""

from __future__ import annotations

import os

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

__all__ = ["plot_coop_all"]

_FLOOR = 1e-9


def _labels(res):
    return ["x (m)", "y (m)", "phi (rad)"] if res.task == "planar" else \
        ["x (m)", "y (m)", "z (m)", "roll (rad)", "pitch (rad)", "yaw (rad)"]


def _mark(ax, events, label=True):
    by_t: dict = {}
    for ev in events:
        what = f"{ev.value:+.3g}" if ev.mode == "stuck" else ev.mode
        by_t.setdefault(ev.time, []).append(f"{ev.label} {what}")
    for t, texts in sorted(by_t.items()):
        ax.axvline(t, color="crimson", lw=1.0, ls="--", alpha=0.8)
        if label:
            ax.annotate(", ".join(texts), xy=(t, 1.0), xycoords=("data", "axes fraction"),
                        xytext=(3, -3), textcoords="offset points", ha="left", va="top",
                        fontsize=7, color="crimson")


def _finish(fig, path):
    fig.tight_layout()
    fig.savefig(path, dpi=110)
    plt.close(fig)
    return path


def _errors(ax_col, runs, res, threshold):
    for i, ax in enumerate(ax_col):
        for run, color in runs:
            ax.semilogy(run.t, np.maximum(np.abs(run.e[:, i]), _FLOOR), lw=0.9, color=color,
                        label=run.label)
        if threshold:
            ax.axhline(threshold, color="gray", ls=":", lw=1)
        _mark(ax, res.events, label=(i == 0))
        ax.set_ylabel(f"|e| {_labels(res)[i]}")
        ax.grid(True, alpha=0.3)
        ax.legend(loc="lower right", fontsize=7)


def _torques(res, path: str) -> str:
    """Per arm, each joint's commanded (dashed) and applied (solid) torque."""
    n_c, nm = res.e.shape[1], res.u_cmd.shape[1]
    n_arms = nm // n_c
    fig, axes = plt.subplots(n_arms, 1, figsize=(10, 2.4 * n_arms + 0.8), sharex=True,
                             squeeze=False)
    colors = plt.rcParams["axes.prop_cycle"].by_key()["color"]
    for a in range(n_arms):
        ax = axes[a, 0]
        for jj in range(n_c):
            j, c = a * n_c + jj, colors[jj % len(colors)]
            ax.plot(res.t, res.u_cmd[:, j], ls="--", lw=0.8, color=c,
                    label=f"joint {jj + 1} commanded")
            ax.plot(res.t, res.u_act[:, j], lw=1.1, color=c, alpha=0.8,
                    label=f"joint {jj + 1} applied")
        _mark(ax, [ev for ev in res.events if ev.arm == a + 1])
        ax.set_ylabel(f"arm {a + 1} (N m)")
        ax.grid(True, alpha=0.3)
        ax.legend(loc="upper left", bbox_to_anchor=(1.01, 1.0), fontsize=7, frameon=False)
    axes[-1, 0].set_xlabel("time (s)")
    fig.suptitle("Joint torques: commanded vs applied")
    return _finish(fig, path)


def _estimates(res, path: str) -> str:
    """``||θ̂_j||``, ``||ρ̂_j||``, ``||K̂_j||`` per actuator."""
    n_c, nm = res.e.shape[1], res.u_cmd.shape[1]
    fig, axes = plt.subplots(3, 1, figsize=(9, 7), sharex=True)
    for ax, arr, name in zip(axes, (res.theta_norm, res.rho_norm, res.K_norm),
                             ("||theta_hat_j||", "||rho_hat_j||", "||K_hat_j||")):
        for j in range(nm):
            ax.plot(res.t, arr[:, j], lw=0.9, label=f"A{j // n_c + 1}J{j % n_c + 1}")
        _mark(ax, res.events, label=ax is axes[0])
        ax.set_ylabel(name)
        ax.grid(True, alpha=0.3)
    axes[0].legend(loc="best", fontsize=7, ncol=2)
    axes[-1].set_xlabel("time (s)")
    fig.suptitle("Estimates per actuator (norms over all pattern blocks)")
    return _finish(fig, path)


def _lyapunov(res, path: str) -> str:
    fig, ax = plt.subplots(figsize=(9, 3.5))
    ax.semilogy(res.t, res.V, lw=1.1, color="tab:purple", label="V(t)")
    _mark(ax, res.events)
    ax.set_xlabel("time (s)")
    ax.set_ylabel("V")
    ax.grid(True, which="both", alpha=0.3)
    ax.set_title("Lyapunov function (active pattern's ideal estimates)")
    return _finish(fig, path)


def _tracking(runs, res, path: str, threshold, title: str) -> str:
    n_c = res.e.shape[1]
    fig, axes = plt.subplots(n_c, 1, figsize=(9, 1.8 * n_c + 0.8), sharex=True, squeeze=False)
    _errors(axes[:, 0], runs, res, threshold)
    axes[-1, 0].set_xlabel("time (s)")
    fig.suptitle(title)
    return _finish(fig, path)


def plot_coop_all(res, out_dir: str, fixed=None, threshold=None) -> list:
    """Write the figures of the module docstring into ``out_dir``; the paths written.

    Parameters
    ----------
    res : CoopResult
        The adaptive run (``e`` (N, n_c), torques (N, nm)).
    out_dir : str
    fixed : CoopResult, optional
        The fixed comparison run (``comparison.png``).
    threshold : float, optional
        Re-convergence threshold drawn on the error axes (m, rad).
    """
    os.makedirs(out_dir, exist_ok=True)
    files = [_tracking([(res, "tab:blue")], res, os.path.join(out_dir, "tracking_error.png"),
                       threshold, "Object tracking error per task coordinate"),
             _torques(res, os.path.join(out_dir, "torques.png")),
             _estimates(res, os.path.join(out_dir, "estimates.png"))]
    if res.V is not None and np.any(np.isfinite(res.V)):
        files.append(_lyapunov(res, os.path.join(out_dir, "lyapunov.png")))
    if fixed is not None:
        files.append(_tracking([(fixed, "tab:orange"), (res, "tab:blue")], res,
                               os.path.join(out_dir, "comparison.png"), threshold,
                               "Object tracking error: adaptive compensation vs fixed "
                               "controller"))
    return files
