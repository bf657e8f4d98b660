"""The figures of a closed-loop run, numbered like the paper's Section IV (Fig. 1-6), plus the
intention estimate against the human's real intention and the interaction force.

Uses matplotlib's object API with the Agg canvas (no pyplot, no display, no global state).
"""

from __future__ import annotations

from pathlib import Path

import numpy as np
from matplotlib.backends.backend_agg import FigureCanvasAgg
from matplotlib.figure import Figure

_LABELS = ("N", "Nm", "Z", "Pm", "P")


def _figure(rows: int = 1, cols: int = 1, height: float = 3.2):
    fig = Figure(figsize=(7.5, height * rows), layout="constrained")
    FigureCanvasAgg(fig)
    axes = fig.subplots(rows, cols, squeeze=False)
    return fig, axes


def _save(fig, out: Path, name: str, written: list[str]) -> None:
    fig.savefig(out / name, dpi=110)
    written.append(name)


class _Decimated:
    """Every k-th sample of the logged signals of a Trajectory (weights are already sparse)."""

    def __init__(self, tr, k: int):
        self.chain, self.x0, self.w_t, self.w2 = tr.chain, tr.x0, tr.w_t, tr.w2
        for name in ("t", "q", "q_d", "q_h", "tau", "force", "x", "x_hd", "x_hat"):
            setattr(self, name, getattr(tr, name)[::k])


def position_figure(joint: int) -> str:
    """The file of joint `joint`'s position figure (1-based): the paper's Fig. 1 and 2 for the
    first two joints, named for the joint alone past them."""
    return f"fig{joint}_joint{joint}_position.png" if joint <= 2 else f"joint{joint}_position.png"


def _gauss(u, c, w):
    return np.exp(-0.5 * ((u - c) / w) ** 2)


def write_figures(tr, out_dir) -> list[str]:
    """Write the PNGs of Trajectory `tr` into `out_dir`; returns the file names."""
    out = Path(out_dir)
    out.mkdir(parents=True, exist_ok=True)
    chain, n = tr.chain, tr.chain.n
    # at most ~5000 points per line: the figures stay legible and take a second, not several
    k = max(1, len(tr.t) // 5000)
    t = tr.t[::k]
    tr = _Decimated(tr, k)
    names = [j.name for j in chain.joints]
    written: list[str] = []

    # Fig. 1-2: joint positions vs desired, one figure per joint; a joint past 2 (no figure of
    # the paper) is named for itself alone
    for i in range(n):
        fig, ax = _figure()
        a = ax[0, 0]
        a.plot(t, tr.q_d[:, i], label="desired $q_d$ (from the estimate)", lw=1.2)
        a.plot(t, tr.q[:, i], "--", label="actual $q$", lw=1.2)
        a.plot(t, tr.q_h[:, i], ":", color="gray", label="human's intended $q_H$ (unseen)", lw=1.0)
        fig_no = f"Fig. {i + 1}: " if i < 2 else ""
        a.set(xlabel="t (s)", ylabel="rad", title=f"{fig_no}joint {i + 1} ({names[i]}) position")
        a.legend(loc="best", fontsize=8)
        a.grid(alpha=0.3)
        _save(fig, out, position_figure(i + 1), written)

    # Fig. 3: tracking errors
    fig, ax = _figure()
    for i in range(n):
        ax[0, 0].plot(t, tr.q_d[:, i] - tr.q[:, i], label=f"joint {i + 1}", lw=1.0)
    ax[0, 0].set(xlabel="t (s)", ylabel="$e = q_d - q$ (rad)", title="Fig. 3: tracking errors")
    ax[0, 0].legend(fontsize=8)
    ax[0, 0].grid(alpha=0.3)
    _save(fig, out, "fig3_tracking_errors.png", written)

    # Fig. 4: control torques with the configured limits
    fig, ax = _figure()
    lim = np.array(chain.controller.torque_limit, float)
    for i in range(n):
        ax[0, 0].plot(t, tr.tau[:, i], label=f"joint {i + 1}", lw=1.0)
    top = float(np.max(np.abs(tr.tau))) if tr.tau.size else 1.0
    ax[0, 0].set_ylim(-1.2 * max(top, 1e-6), 1.2 * max(top, 1e-6))
    ax[0, 0].set(
        xlabel="t (s)",
        ylabel=r"$\tau$ (N m)",
        title=f"Fig. 4: control torques (configured limit $\\pm${lim.min():g} N m, dashed when in view)",
    )
    for v in np.unique(lim):
        if v <= 1.2 * top:
            ax[0, 0].axhline(v, color="k", ls="--", lw=0.7)
            ax[0, 0].axhline(-v, color="k", ls="--", lw=0.7)
    ax[0, 0].legend(fontsize=8)
    ax[0, 0].grid(alpha=0.3)
    _save(fig, out, "fig4_control_torques.png", written)

    # Fig. 5: fuzzy weights W2 (25 per joint)
    if len(tr.w2):
        fig, ax = _figure(n, 1, 2.6)
        for i in range(n):
            ax[i, 0].plot(tr.w_t, tr.w2[:, i, :], lw=0.8)
            ax[i, 0].set(ylabel=f"$W_2$ joint {i + 1}", xlabel="t (s)" if i == n - 1 else None)
            ax[i, 0].grid(alpha=0.3)
        ax[0, 0].set_title("Fig. 5: fuzzy weights $W_2$ (25 rules per joint)")
        _save(fig, out, "fig5_fuzzy_weights.png", written)

    # Fig. 6: membership functions of the controller's inputs (e, ed) and of the intention inputs
    c, it = chain.controller, chain.intention
    fig, ax = _figure(2, 3, 2.6)
    specs = [
        (ax[0, 0], c.error_centres, c.error_width, "e (rad)", _LABELS),
        (ax[0, 1], c.rate_centres, c.rate_width, r"$\dot e$ (rad/s)", _LABELS),
        (ax[1, 0], it.force_centres, it.force_width, "f (N), intention", None),
        (ax[1, 1], it.position_offsets, it.position_width, "$x - x_0$ (m), intention", None),
        (ax[1, 2], it.velocity_centres, it.velocity_width, r"$\dot x$ (m/s), intention", None),
    ]
    for a, centres, width, label, labels in specs:
        centres = np.asarray(centres, float)
        u = np.linspace(centres[0] - 3 * width, centres[-1] + 3 * width, 400)
        for k, cc in enumerate(centres):
            a.plot(u, _gauss(u, cc, width), label=labels[k] if labels else None)
        a.set(xlabel=label, ylabel=r"$\mu$", ylim=(0, 1.05))
        a.grid(alpha=0.3)
    ax[0, 2].axis("off")
    ax[0, 2].legend(
        *ax[0, 0].get_legend_handles_labels(), title="labels of e, $\\dot e$ (Table I)", loc="center", fontsize=8
    )
    fig.suptitle(
        "Fig. 6: membership functions (top: impedance fuzzy system $S_1$; bottom: intention estimator $\\zeta_1$)",
        fontsize=10,
    )
    _save(fig, out, "fig6_membership_functions.png", written)

    # intention estimate against the human's real intention
    fig, ax = _figure(3, 1, 2.2)
    for d, lab in enumerate("xyz"):
        ax[d, 0].plot(t, tr.x_hd[:, d], label=r"human's intention $x_{Hd}$", lw=1.2)
        ax[d, 0].plot(t, tr.x_hat[:, d], "--", label=r"estimate $\hat x_{Hd}$", lw=1.2)
        ax[d, 0].plot(t, tr.x[:, d], ":", label="tool point $x$", lw=1.0)
        ax[d, 0].set(ylabel=f"{lab} (m)")
        ax[d, 0].grid(alpha=0.3)
    ax[2, 0].set(xlabel="t (s)")
    ax[0, 0].legend(fontsize=8, ncol=3)
    ax[0, 0].set_title("Intention estimate vs the human's intended point")
    _save(fig, out, "fig7_intention_estimate.png", written)

    # interaction force, and against what a robot frozen at its start would give (log scale)
    fig, ax = _figure(2, 1, 2.6)
    for d, lab in enumerate("xyz"):
        ax[0, 0].plot(t, tr.force[:, d], lw=0.9, label=f"$f_{lab}$")
    ax[0, 0].set(ylabel="N", title="Interaction force the human applies at the handle")
    ax[0, 0].legend(fontsize=8, ncol=3)
    frozen = chain.human.stiffness * np.linalg.norm(tr.x_hd - tr.x0, axis=1)
    ax[1, 0].semilogy(
        t, np.maximum(frozen, 1e-4), color="gray", lw=0.9, label=r"robot frozen at its start: $|G_H (x_{Hd} - x(0))|$"
    )
    ax[1, 0].semilogy(t, np.maximum(np.linalg.norm(tr.force, axis=1), 1e-4), lw=0.9, label="$|f|$")
    ax[1, 0].set(xlabel="t (s)", ylabel="N")
    ax[1, 0].legend(fontsize=8)
    for a in ax[:, 0]:
        a.grid(alpha=0.3)
    _save(fig, out, "fig8_interaction_force.png", written)
    return written
