"""Result files: the excitation's CSV, JSON and plot; ``identified.json``, ``report.md`` and
its figures (matplotlib, Agg)."""

from __future__ import annotations

import json
from pathlib import Path


from .data import write_csv

__all__ = ["write_excitation", "write_identification"]


def _pyplot():
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    return plt


def _json(path: Path, record: dict) -> None:
    path.write_text(json.dumps(record, indent=2, allow_nan=False) + "\n", encoding="utf-8")


def write_excitation(out: Path, exc) -> list:
    """Write ``excitation.csv``, ``excitation.json`` and ``excitation.png`` of an
    :class:`identify.excitation.Excitation` into ``out``; returns the file names."""
    out = Path(out)
    write_csv(out / "excitation.csv", exc.t, {"q": exc.q, "qd": exc.qd, "qdd": exc.qdd})
    tr = exc.trajectory
    _json(out / "excitation.json", {
        "robot": exc.robot, "form": "q_i(t) = q0_i + sum_l a_il/(w l) sin(w l t) - "
                                   "b_il/(w l) cos(w l t), w = 2 pi base_frequency",
        "q0": tr.q0.tolist(), "a": tr.a.tolist(), "b": tr.b.tolist(),
        "base_frequency": tr.frequency, "harmonics": tr.harmonics,
        "condition_number": exc.condition_number,
        "random_condition_number": exc.random_condition_number,
        "condition_number_kind": "stacked base regressor over the samples, columns scaled "
                                 "to unit norm",
        "limits": exc.limits.as_dict(), "options": exc.options, "nlp": exc.nlp})
    plt = _pyplot()
    fig, axes = plt.subplots(3, 1, figsize=(8, 7), sharex=True)
    for ax, y, label in zip(axes, (exc.q, exc.qd, exc.qdd),
                            ("q (rad)", "qd (rad/s)", "qdd (rad/s²)")):
        ax.plot(exc.t, y, lw=1)
        ax.set_ylabel(label)
        ax.grid(alpha=0.3)
    axes[0].legend([f"q{i + 1}" for i in range(exc.q.shape[1])], ncol=min(7, exc.q.shape[1]),
                   fontsize=8)
    axes[0].set_title(f"{exc.robot}: excitation, condition number {exc.condition_number:.3g} "
                      f"(random {exc.random_condition_number:.3g})")
    axes[-1].set_xlabel("t (s)")
    fig.tight_layout()
    fig.savefig(out / "excitation.png", dpi=110)
    plt.close(fig)
    return ["excitation.csv", "excitation.json", "excitation.png"]


def _torque_figures(out: Path, ident, tau_pred) -> None:
    plt = _pyplot()
    pr = ident.prepared
    n = pr.tau.shape[1]
    for name, ys, title in (("torques.png", (pr.tau, tau_pred), "measured and predicted"),
                            ("residuals.png", (pr.tau - tau_pred,), "residual")):
        fig, axes = plt.subplots(n, 1, figsize=(8, 1.6 * n + 1), sharex=True, squeeze=False)
        for i, ax in enumerate(axes[:, 0]):
            for y, style in zip(ys, ("-", "--")):
                ax.plot(pr.t, y[:, i], style, lw=1)
            ax.set_ylabel(f"τ{i + 1} (N m)")
            ax.grid(alpha=0.3)
        if len(ys) == 2:
            axes[0, 0].legend(["measured (filtered)", "predicted (WLS)"], fontsize=8)
        axes[0, 0].set_title(f"{ident.robot}: torque, {title}")
        axes[-1, 0].set_xlabel("t (s)")
        fig.tight_layout()
        fig.savefig(out / name, dpi=110)
        plt.close(fig)


def _markdown(ident) -> str:
    pr = ident.prepared
    filt = ("none (velocities and accelerations from the file)" if pr.cutoff is None else
            f"4th-order Butterworth forward and backward at {pr.cutoff:g} Hz "
            f"(sample rate {pr.rate:g} Hz), decimation {pr.decimation}; computed: "
            f"{', '.join(pr.derived) or 'nothing'}")
    lines = [f"# Identification of {ident.robot}", "",
             f"Data: `{ident.source}`, {ident.samples} samples used. Filter: {filt}.", "",
             f"Condition number of the stacked base regressor (columns scaled to unit norm): "
             f"{ident.condition_number:.4g}.", "",
             "| joint | residual RMS, OLS | residual RMS, WLS | WLS weight 1/σ |",
             "|---|---|---|---|"]
    for i in range(pr.tau.shape[1]):
        lines.append(f"| {i + 1} | {ident.ols.residual_rms[i]:.4g} | "
                     f"{ident.wls.residual_rms[i]:.4g} | {ident.wls.joint_weights[i]:.4g} |")
    lines += ["", "| base parameter | OLS | WLS | σ (WLS) | σ/\\|θ\\| % | consistent |",
              "|---|---|---|---|---|---|"]
    for k, nm in enumerate(ident.base_param_names):
        rel = ident.theta_base_rel_std[k]
        lines.append(f"| `{nm}` | {ident.ols.theta[k]:.6g} | {ident.theta_base[k]:.6g} | "
                     f"{ident.theta_base_std[k]:.3g} | "
                     f"{rel:.3g} | {ident.consistent.theta_base[k]:.6g} |")
    c = ident.consistent
    lines += ["", f"Physically consistent fit: misfit {c.misfit:.3g} (0 when the WLS estimate "
              f"is realisable), smallest pseudo-inertia eigenvalue per link "
              f"{', '.join(f'{v:.3g}' for v in c.min_eigenvalues)}; IPOPT {c.nlp['status']}, "
              f"{c.nlp['iterations']} iterations.", "",
              "![measured and predicted torques](torques.png)", "",
              "![residuals](residuals.png)", ""]
    return "\n".join(lines)


def write_identification(out: Path, ident, tau_pred) -> list:
    """Write ``identified.json``, ``report.md``, ``torques.png`` and ``residuals.png``."""
    out = Path(out)
    _json(out / "identified.json", ident.as_dict())
    (out / "report.md").write_text(_markdown(ident), encoding="utf-8")
    _torque_figures(out, ident, tau_pred)
    return ["identified.json", "report.md", "torques.png", "residuals.png"]
