"""What a `[scene]` plane did in a run (the MuJoCo engine, docs/mujoco.md): its metrics and its
figure. The plane's force on the tool tip is logged per period (`Trajectory.contact`); the
tool tip is a sphere of scene.tool_radius at the tool point."""

from __future__ import annotations

import io

import numpy as np


def _plane(chain):
    from mrmgen.mjcf import scene_plane

    return scene_plane(chain)


def gap(tr, points) -> np.ndarray:
    """The distance of the tool tip's sphere from the plane at each of `points` (m; < 0: pressed in)."""
    p = _plane(tr.chain)
    return (np.asarray(points) - np.asarray(p.point)) @ np.asarray(p.normal) - p.radius


def contact_metrics(tr) -> dict:
    """The plane's normal force on the tool (max, rms over the contact), the time in contact, its
    start, and how far the human meant to go past the plane."""
    p = _plane(tr.chain)
    normal = tr.contact @ np.asarray(p.normal)
    on = np.linalg.norm(tr.contact, axis=1) > 0
    hit = np.flatnonzero(on)
    return {
        "contact_time_fraction": float(np.mean(on)) if len(on) else 0.0,
        "first_contact_s": float(tr.t[hit[0]]) if len(hit) else None,
        "max_contact_force_n": float(np.max(normal)) if len(normal) else 0.0,
        "rms_contact_force_in_contact_n": float(np.sqrt(np.mean(normal[on] ** 2))) if len(hit) else 0.0,
        "max_intended_depth_m": float(max(0.0, -np.min(gap(tr, tr.x_hd)))) if len(tr.t) else 0.0,
        "max_penetration_m": float(max(0.0, -np.min(gap(tr, tr.x)))) if len(tr.t) else 0.0,
    }


def contact_png(tr) -> bytes:
    """A figure of the run's contact: the tool tip's gap to the plane (actual, intended, estimate),
    the plane's and the human's forces, the motor torques against their limits, the joint torque
    sensors; the first contact marked."""
    from matplotlib.backends.backend_agg import FigureCanvasAgg
    from matplotlib.figure import Figure

    chain, t = tr.chain, tr.t
    k = max(1, len(t) // 1500)  # at most 1,500 points per line
    fig = Figure(figsize=(7.5, 8.2), dpi=100)
    FigureCanvasAgg(fig)
    ax = fig.subplots(4, 1, sharex=True)
    fig.subplots_adjust(left=0.12, right=0.98, top=0.93, bottom=0.06, hspace=0.28)
    fig.suptitle(f"Contact: the tool meets the plane while the human guides it ({chain.name}, MuJoCo)",
                 x=0.01, y=0.99, ha="left", va="top", fontsize=10, fontweight="bold")  # fmt: skip
    m = contact_metrics(tr)
    ts = t[::k]
    a = ax[0]
    a.plot(ts, gap(tr, tr.x_hd[::k]) * 1e3, color="0.55", lw=2.2, alpha=0.6, label="human's intended point")
    a.plot(ts, gap(tr, tr.x_hat[::k]) * 1e3, color="#2ca02c", lw=1.0, label="controller's estimate of it")
    a.plot(ts, gap(tr, tr.x[::k]) * 1e3, color="#1f77b4", lw=1.2, label="tool tip")
    a.axhline(0.0, color="k", lw=1.5)
    seen = np.concatenate([gap(tr, tr.x_hd[::k]), gap(tr, tr.x[::k])]) * 1e3  # the estimate may leave the panel
    lo, hi = float(np.min(seen)), float(np.max(seen))
    a.set_ylim(lo - 0.15 * (hi - lo), hi + 0.15 * (hi - lo))
    a.set_ylabel("gap to the plane (mm)", fontsize=8)
    a.legend(fontsize=7, loc="lower left", ncol=3, frameon=False)
    normal = tr.contact[::k] @ np.asarray(_plane(chain).normal)
    a = ax[1]
    a.plot(ts, np.maximum(normal, 1e-2), color="#d62728", lw=1.0, label="plane on the tool (normal)")
    a.plot(ts, np.maximum(np.linalg.norm(tr.force[::k], axis=1), 1e-2), color="0.3", lw=1.0, label="human |f|")
    a.set_yscale("log")
    a.set_ylabel("force (N)", fontsize=8)
    a.legend(fontsize=7, loc="upper left", frameon=False)
    a = ax[2]
    for i, j in enumerate(chain.joints):
        a.plot(ts, tr.tau[::k, i], lw=1.0, label=j.name)
    for lim in {float(v) for v in chain.controller.torque_limit}:
        a.axhline(lim, color="#d62728", ls="--", lw=0.8)
        a.axhline(-lim, color="#d62728", ls="--", lw=0.8)
    a.set_ylabel("motor torque $\\tau$ (N m)", fontsize=8)
    a.legend(fontsize=7, loc="upper left", ncol=4, frameon=False)
    a = ax[3]
    for i, j in enumerate(chain.joints):
        a.plot(ts, tr.tau_c[::k, i], lw=1.0, label=j.name)
    a.set_ylabel("torque sensor $\\tau_s$ (N m)", fontsize=8)
    a.set_xlabel("t (s)", fontsize=8)
    for a in ax:
        a.grid(alpha=0.3, lw=0.5)
        a.tick_params(labelsize=7)
        if m["first_contact_s"] is not None:
            a.axvline(m["first_contact_s"], color="k", ls=":", lw=1.0)
    if m["first_contact_s"] is not None:
        ax[0].set_title(
            f"first contact at {m['first_contact_s']:.2f} s; in contact {100 * m['contact_time_fraction']:.0f} % of "
            f"the time; plane force up to {m['max_contact_force_n']:.3g} N",
            loc="right", fontsize=7, pad=2,
        )  # fmt: skip
    buf = io.BytesIO()
    fig.savefig(buf, format="png", dpi=100)
    return buf.getvalue()
