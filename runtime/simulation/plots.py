"""The figures of a closed-loop run: each answers one question at a glance (docs/output.md).

Fig. 1-6 follow the paper's Section IV (joint positions, tracking errors, control torques, fuzzy
weights, membership functions), with one panel per joint where lines would overlap; Fig. 2 and
7-9 show what the acceptance is judged on (the intention error with the controller's
kinematic-model floor, the estimate and its error per axis, the interaction force, the impedance
error z of eq. 30), with the metric windows shaded and in the legend, and the thresholds drawn;
Fig. 10 sums the verdict up; Fig. 11, the status codes over time, is drawn only when some step
was not OK.

Uses matplotlib's object API with the Agg canvas (no pyplot, no display, no global state), a
fixed layout (no constrained-layout solver) and at most `MAX_POINTS` samples per line, so that
the whole set takes a fraction of a second.
"""

from __future__ import annotations

from pathlib import Path

import numpy as np
from matplotlib.backends.backend_agg import FigureCanvasAgg
from matplotlib.figure import Figure
from matplotlib.ticker import LogLocator, MaxNLocator, NullLocator

from mrmgen.status import NODE_STATUS, STATUS

_LABELS = ("N", "Nm", "Z", "Pm", "P")
_LABEL_COLOURS = dict(zip(_LABELS, ("#1f77b4", "#ff7f0e", "#2ca02c", "#d62728", "#9467bd")))
MAX_POINTS = 1500  # per line: a 7.5 in wide figure at 100 dpi has 750 pixel columns
_DPI = 100
_WIDTH = 7.5  # in
_ROW = 1.3  # in per small-multiple row: 7 joints stay under 1,000 px
_C_Q, _C_D, _C_H, _C_E = "#1f77b4", "#ff7f0e", "0.55", "#2ca02c"  # actual, target, human, estimate
_WINDOW = {"color": "#fff3c4", "zorder": 0}  # the shading of a metric's time window
_THRESHOLD = {"color": "#d62728", "ls": "--", "lw": 1.0}


def _figure(rows: int, title: str, row_height: float = _ROW, cols: int = 1, legend=True, span=None, extra=0.0):
    """A figure of `rows` x `cols` panels with room for a title and (`legend`) a legend on top, and
    `extra` inches more above the panels (for a note under a two-row legend). `span`: the time
    axis (t0, t1) of every panel, with ticks on the bottom row only (not matplotlib's sharex,
    whose shared locator would tick every row)."""
    top_in, bottom_in = (0.75 if legend else 0.45) + extra, 0.45
    height = rows * row_height + top_in + bottom_in
    fig = Figure(figsize=(_WIDTH, height), dpi=_DPI)
    FigureCanvasAgg(fig)
    axes = fig.subplots(rows, cols, squeeze=False)
    fig.subplots_adjust(
        left=0.11, right=0.98, top=1 - top_in / height, bottom=bottom_in / height, hspace=0.5 if span is None else 0.25
    )
    fig.suptitle(title, x=0.01, y=1 - 0.08 / height, ha="left", va="top", fontsize=10, fontweight="bold")
    for a in axes.flat:
        _style(a)
    if span is not None:
        for a in axes.flat:
            a.set_xlim(*span)
        for a in axes[:-1].flat:
            a.xaxis.set_major_locator(NullLocator())
    return fig, axes


def _style(a) -> None:
    """Few ticks: each one is five artists, and ticks are most of the drawing time."""
    a.xaxis.set_major_locator(MaxNLocator(6))
    a.yaxis.set_major_locator(MaxNLocator(3))
    a.grid(alpha=0.3, lw=0.5)
    a.tick_params(labelsize=7)


def _log_y(a) -> None:
    """A log y axis with decades only, labelled as plain numbers: the default minor ticks (eight
    per decade) and mathtext labels were most of a log panel's drawing time."""
    a.set_yscale("log")
    a.yaxis.set_major_locator(LogLocator(numticks=4))
    a.yaxis.set_minor_locator(NullLocator())
    a.yaxis.set_major_formatter(lambda v, _: f"{v:g}")


def _legend(fig, axes, ncol: int = 4) -> None:
    """One legend for the figure, above the panels, never over the data."""
    handles, labels = axes.flat[0].get_legend_handles_labels()
    if handles:
        height = fig.get_figheight()
        fig.legend(
            handles, labels, loc="upper left", bbox_to_anchor=(0.1, 1 - 0.32 / height), ncol=ncol, fontsize=7.5,
            frameon=False,
        )  # fmt: skip


def _note(a, text: str) -> None:
    """A panel's numbers, above it on the right, never over the data."""
    a.set_title(text, loc="right", fontsize=7, pad=2)


def _save(fig, out: Path, name: str, written: list[str]) -> None:
    fig.savefig(out / name, dpi=_DPI, pil_kwargs={"compress_level": 1})  # zlib's fastest: 1/4 of the time
    written.append(name)


def _joint_rows(axes, names, ylabel: str) -> None:
    for i, a in enumerate(axes[:, 0]):
        a.set_ylabel(f"{i + 1} {names[i]}\n{ylabel}", fontsize=7)
    axes[-1, 0].set_xlabel("t (s)", fontsize=8)


def _windows(tr) -> dict[str, tuple[float, float]]:
    """The metrics' time windows (metrics.py): the intention error after the first third, the
    force in the first and in the last fifth."""
    T = float(tr.settings.get("duration_s", tr.t[-1] if len(tr.t) else 0.0))
    return {"intention": (T / 3, T), "start": (0.0, T / 5), "end": (4 * T / 5, T)}


class _Decimated:
    """Every k-th sample of the logged signals of a Trajectory (the weights are already sparse)."""

    def __init__(self, tr, k: int):
        self.chain, self.x0, self.w_t, self.w2, self.settings = tr.chain, tr.x0, tr.w_t, tr.w2, tr.settings
        for name in ("t", "q", "q_d", "q_h", "tau", "force", "x", "x_hd", "x_hat"):  # status: drawn from every sample
            setattr(self, name, getattr(tr, name)[::k])
        self.z = tr.z[::k] if tr.z is not None else None


def _span(tr) -> tuple[float, float]:
    return (float(tr.t[0]), float(tr.t[-1])) if len(tr.t) > 1 else (0.0, 1.0)


def _gauss(u, c, w):
    return np.exp(-0.5 * ((u - c) / w) ** 2)


def _fmt(v, digits: int = 3) -> str:
    return f"{v:.{digits}g}" if isinstance(v, float) else str(v)


def write_figures(tr, out_dir, m: dict | None = None) -> list[str]:
    """Write the PNGs of Trajectory `tr` into `out_dir`; returns the file names. `m`: its metrics
    (computed when not given), for the thresholds and the verdict."""
    if m is None:
        from mrmgen.runtime.simulation.metrics import metrics

        m = metrics(tr)
    out = Path(out_dir)
    out.mkdir(parents=True, exist_ok=True)
    # status codes are drawn from every sample: a single fault must not be decimated away
    status_t, status = tr.t, tr.status
    tr = _Decimated(tr, max(1, len(tr.t) // MAX_POINTS))
    written: list[str] = []
    for draw in (
        _joint_positions,
        _intention_error,
        _tracking_errors,
        _control_torques,
        _fuzzy_weights,
        _membership_functions,
        _intention_estimate,
        _interaction_force,
        _impedance_error,
    ):
        draw(tr, m, out, written)
    _verdict(m, out, written)
    if np.any(status):
        _status_codes(status_t, status, tr, out, written)
    return written


def _joint_positions(tr, m, out, written) -> None:
    n, names = tr.chain.n, [j.name for j in tr.chain.joints]
    fig, ax = _figure(n, "Fig. 1: joint positions: does the robot follow the human's intended motion?", span=_span(tr))
    for i, a in enumerate(ax[:, 0]):
        a.plot(tr.t, tr.q_h[:, i], color=_C_H, lw=2.4, alpha=0.6, label="human's intended $q_H$ (unseen)")
        a.plot(tr.t, tr.q_d[:, i], color=_C_D, lw=1.0, label="target $q_d$ (from the estimate)")
        a.plot(tr.t, tr.q[:, i], color=_C_Q, lw=1.0, ls="--", label="actual $q$")
    if n > 3:  # the human's intention is a point: the inverse kinematics picks one of many postures
        _note(ax[0, 0], f"{n} joints for a 3-D point: the joints may part from $q_H$ while the tool follows "
                        "$x_{Hd}$ (Fig. 7)")  # fmt: skip
    _joint_rows(ax, names, "rad")
    _legend(fig, ax)
    _save(fig, out, "fig1_joint_positions.png", written)


def _intention_error(tr, m, out, written) -> None:
    """The estimate's error beside the floor no estimate can beat: the controller's nominal
    kinematics against the true tool point, |fk_nominal(q) - x| (docs/verdicts.md)."""
    from mrmgen.runtime.reference import ReferenceModel

    t0, t1 = _windows(tr)["intention"]
    fig, ax = _figure(1, "Fig. 2: intention error: is the estimate close to the human's intended point?", 2.4,
                      span=_span(tr), extra=0.15)  # fmt: skip
    a = ax[0, 0]
    a.axvspan(t0, t1, label="metric window (after the first third)", **_WINDOW)
    motion = np.linalg.norm(tr.x_hd - tr.x0, axis=1) * 1e3
    a.plot(tr.t, np.maximum(motion, 1e-3), color=_C_H, lw=1.0, label="motion $|x_{Hd} - x_0|$")
    error = np.linalg.norm(tr.x_hat - tr.x_hd, axis=1) * 1e3
    a.plot(tr.t, np.maximum(error, 1e-3), color=_C_E, lw=1.0, label=r"error $|\hat x_{Hd} - x_{Hd}|$")
    floor = np.linalg.norm(ReferenceModel(tr.chain).fk_many(tr.q) - tr.x, axis=1) * 1e3
    a.plot(tr.t, np.maximum(floor, 1e-3), color="k", lw=0.8, ls=":", label="kinematic floor $|fk_{nominal}(q) - x|$")
    c = m["acceptance"]["criteria"].get("intention")
    if c:
        rms_motion = m["rms_intention_motion_m"] * 1e3
        beyond = c.get("measured_against") == "kinematic_floor"
        limit = c["threshold"] * rms_motion + (m["rms_kinematic_model_error_m"] * 1e3 if beyond else 0.0)
        what = "floor + " if beyond else ""
        a.hlines(limit, t0, t1, label=f"threshold: {what}{c['threshold']:g} x rms motion", **_THRESHOLD)
        a.hlines(m["rms_intention_error_m"] * 1e3, t0, t1, color=_C_E, lw=2.0, alpha=0.5, label="rms error")
        if "raw_value" in c:
            said = (
                f"error / motion {_fmt(c['raw_value'], 4)}, floor {_fmt(c['floor'], 4)}, judged {_fmt(c['value'], 4)}"
            )
            _note(a, said + ("" if c["can_fail"] else " (cannot fail: the floor is the whole error)"))
    a.set(xlabel="t (s)", ylabel="mm")
    _log_y(a)
    low = float(np.min(np.concatenate([error[len(error) // 3 :], floor[len(floor) // 3 :]]))) if len(error) else 0.0
    a.set_ylim(bottom=max(1e-3, 0.3 * low))
    _legend(fig, ax, 3)
    _save(fig, out, "fig2_intention_error.png", written)


def _tracking_errors(tr, m, out, written) -> None:
    n, names = tr.chain.n, [j.name for j in tr.chain.joints]
    fig, ax = _figure(n, "Fig. 3: tracking errors $e = q_d - q$: how closely does each joint follow its target?",
                      legend=False, span=_span(tr))  # fmt: skip
    rms = m.get("rms_joint_error_per_joint_rad", [None] * n)
    for i, a in enumerate(ax[:, 0]):
        a.plot(tr.t, (tr.q_d[:, i] - tr.q[:, i]) * 1e3, color=_C_Q, lw=0.8, label="$e$")
        if rms[i] is not None:
            _note(a, f"rms {rms[i] * 1e3:.3g} mrad")
    _joint_rows(ax, names, "mrad")
    _save(fig, out, "fig3_tracking_errors.png", written)


def _control_torques(tr, m, out, written) -> None:
    n, names = tr.chain.n, [j.name for j in tr.chain.joints]
    limits = np.broadcast_to(np.asarray(tr.chain.controller.torque_limit, float), (n,))
    fig, ax = _figure(n, r"Fig. 4: motor-side control torques $\tau$: how far from the torque limit?", legend=False,
                      span=_span(tr))  # fmt: skip
    share = m.get("torque_saturation_fraction_per_joint", [0.0] * n)
    for i, a in enumerate(ax[:, 0]):
        a.plot(tr.t, tr.tau[:, i], color=_C_Q, lw=0.8, label=r"$\tau$ (motor side)")
        top = float(np.max(np.abs(tr.tau[:, i]))) if len(tr.t) else 0.0
        if limits[i] <= 1.5 * top:
            a.axhline(limits[i], **_THRESHOLD)
            a.axhline(-limits[i], **_THRESHOLD)
        note = f"limit $\\pm${limits[i]:g} N m" + ("" if limits[i] <= 1.5 * top else " (off scale)")
        _note(a, f"{note}; at the limit {100 * share[i]:.2g} % of the time")
    _joint_rows(ax, names, "N m")
    _save(fig, out, "fig4_control_torques.png", written)


def _fuzzy_weights(tr, m, out, written) -> None:
    if not len(tr.w2):
        return
    n, names = tr.chain.n, [j.name for j in tr.chain.joints]
    fig, ax = _figure(n, "Fig. 5: fuzzy weights $W_2$ (eq. 36): how much has each joint's adaptation moved?",
                      span=_span(tr))  # fmt: skip
    for i, a in enumerate(ax[:, 0]):
        drift = tr.w2[:, i, :] - tr.w2[:1, i, :]
        a.fill_between(tr.w_t, drift.min(axis=1), drift.max(axis=1), color=_C_Q, alpha=0.25, lw=0,
                       label="range of the 25 rules")  # fmt: skip
        a.plot(tr.w_t, np.linalg.norm(drift, axis=1), color=_C_Q, lw=1.0, label=r"$|W_2 - W_2(0)|$")
    _joint_rows(ax, names, "N m")
    _legend(fig, ax)
    _save(fig, out, "fig5_fuzzy_weights.png", written)


def _membership_functions(tr, m, out, written) -> None:
    """Each label keeps its colour in every panel: the intention estimator's three labels are N, Z
    and P of Table I."""
    c, it = tr.chain.controller, tr.chain.intention
    fig, ax = _figure(2, r"Fig. 6: membership functions: top, the fuzzy system $S_1$; bottom, the intention estimator",
                      1.7, cols=3, legend=False)  # fmt: skip
    specs = [
        (ax[0, 0], c.error_centres, c.error_width, "e (rad)"),
        (ax[0, 1], c.rate_centres, c.rate_width, r"$\dot e$ (rad/s)"),
        (ax[1, 0], it.force_centres, it.force_width, "f (N)"),
        (ax[1, 1], it.position_offsets, it.position_width, "$x - x_0$ (m)"),
        (ax[1, 2], it.velocity_centres, it.velocity_width, r"$\dot x$ (m/s)"),
    ]
    for a, centres, width, label in specs:
        centres = np.asarray(centres, float)
        u = np.linspace(centres[0] - 3 * width, centres[-1] + 3 * width, 200)
        labels = _LABELS if len(centres) == len(_LABELS) else _LABELS[:: (len(_LABELS) - 1) // max(1, len(centres) - 1)]
        for k, cc in enumerate(centres):
            name = labels[k] if len(labels) == len(centres) else None
            a.plot(u, _gauss(u, cc, width), lw=1.0, color=_LABEL_COLOURS.get(name or "", f"C{k}"), label=name)
        a.set_ylim(0, 1.05)
        a.set_xlabel(label, fontsize=8)
    ax[0, 0].set_ylabel(r"$\mu$", fontsize=8)
    ax[1, 0].set_ylabel(r"$\mu$", fontsize=8)
    ax[0, 2].axis("off")
    ax[0, 2].legend(*ax[0, 0].get_legend_handles_labels(), title="labels (Table I)", loc="center", fontsize=7)
    _save(fig, out, "fig6_membership_functions.png", written)


def _intention_estimate(tr, m, out, written) -> None:
    """Left: each base axis of the intended point, its estimate and the tool; right: the estimate's
    and the tool's error on that axis, where the millimetres the paths on the left hide show."""
    fig, ax = _figure(3, "Fig. 7: intention estimate per base axis, and its error", cols=2, span=_span(tr))
    fig.subplots_adjust(wspace=0.28)
    t0, t1 = _windows(tr)["intention"]
    for d in range(3):
        a, e = ax[d, 0], ax[d, 1]
        for panel in (a, e):
            panel.axvspan(t0, t1, label="metric window (after the first third)", **_WINDOW)
        a.plot(tr.t, tr.x_hd[:, d], color=_C_H, lw=2.4, alpha=0.6, label=r"human's intention $x_{Hd}$")
        a.plot(tr.t, tr.x_hat[:, d], color=_C_E, lw=1.0, label=r"estimate $\hat x_{Hd}$")
        a.plot(tr.t, tr.x[:, d], color=_C_Q, lw=0.8, ls="--", label="tool point $x$")
        e.plot(tr.t, (tr.x_hat[:, d] - tr.x_hd[:, d]) * 1e3, color=_C_E, lw=1.0)
        e.plot(tr.t, (tr.x[:, d] - tr.x_hd[:, d]) * 1e3, color=_C_Q, lw=0.8, ls="--")
        a.set_ylabel(f"{'xyz'[d]} (m)", fontsize=8)
        e.set_ylabel(f"{'xyz'[d]} error (mm)", fontsize=8)
    _note(ax[0, 1], "minus $x_{Hd}$")
    for panel in ax[-1]:
        panel.set_xlabel("t (s)", fontsize=8)
    _legend(fig, ax, 4)
    _save(fig, out, "fig7_intention_estimate.png", written)


def _interaction_force(tr, m, out, written) -> None:
    fig, ax = _figure(1, "Fig. 8: interaction force: how hard must the human push, against a frozen robot?", 2.6,
                      span=_span(tr))  # fmt: skip
    a = ax[0, 0]
    w = _windows(tr)
    a.axvspan(*w["end"], label="metric window (last fifth)", **_WINDOW)
    frozen = tr.chain.human.stiffness * np.linalg.norm(tr.x_hd - tr.x0, axis=1)
    a.plot(tr.t, np.maximum(frozen, 1e-4), color=_C_H, lw=1.0, label=r"frozen robot $|G_H (x_{Hd} - x_0)|$")
    a.plot(tr.t, np.maximum(np.linalg.norm(tr.force, axis=1), 1e-4), color=_C_Q, lw=0.8, label="$|f|$")
    c = m["acceptance"]["criteria"].get("force")
    if c:
        a.hlines(c["threshold"] * m["rms_frozen_force_end_n"], *w["end"],
                 label=f"threshold: {c['threshold']:g} x frozen rms", **_THRESHOLD)  # fmt: skip
        # what the threshold is compared with: the rms of |f| over the window, as Fig. 2 draws it
        a.hlines(m["rms_force_end_n"], *w["end"], color=_C_Q, lw=2.0, alpha=0.5, label="rms $|f|$")
    a.set(xlabel="t (s)", ylabel="N")
    _log_y(a)
    _legend(fig, ax, 3)
    _save(fig, out, "fig8_interaction_force.png", written)


def _impedance_error(tr, m, out, written) -> None:
    if tr.z is None:
        return
    n, names = tr.chain.n, [j.name for j in tr.chain.joints]
    fig, ax = _figure(n, r"Fig. 9: impedance error $z = \dot e + g e + \tau_{jfl}$ (eq. 30): is the target "
                      "impedance met?", legend=False, span=_span(tr))  # fmt: skip
    for i, a in enumerate(ax[:, 0]):
        a.plot(tr.t, tr.z[:, i], color=_C_Q, lw=0.8, label="$z$")
    _joint_rows(ax, names, "rad/s")
    _save(fig, out, "fig9_impedance_error.png", written)


def _status_codes(t, status, tr, out, written) -> None:
    fig, ax = _figure(1, "Fig. 11: controller status codes: which steps faulted?", 1.6, legend=False,
                      span=_span(tr))  # fmt: skip
    a = ax[0, 0]
    a.step(t, status, where="post", color="#d62728" if np.any(status) else _C_Q, lw=1.0)
    names = NODE_STATUS if tr.chain.controller.layout == "modules" else STATUS
    codes = sorted(names.items(), key=lambda kv: kv[1])
    a.set_yticks([v for _, v in codes], [k for k, _ in codes], fontsize=6)
    a.set_ylim(-0.4, max(v for _, v in codes) + 0.4)
    _note(a, f"{int(np.count_nonzero(status))} of {len(status)} steps not OK")
    a.set_xlabel("t (s)", fontsize=8)
    fig.subplots_adjust(left=0.22)
    _save(fig, out, "fig11_status_codes.png", written)


def _verdict(m, out, written) -> None:
    _save(verdict_figure(m), out, "fig10_verdict.png", written)


def verdict_figure(m) -> Figure:
    """Fig. 10: each criterion's value as a fraction of its threshold: the bar must end left of 1.
    The verdict line is wrapped under the title, never cut; the intention row shows the floor
    (grey) and, when it is judged beyond the floor, the raw ratio (outline) beside the judged
    value, with their legend in a row of its own above the bars, never over them."""
    import textwrap

    crit = m["acceptance"]["criteria"]
    lines = textwrap.wrap(m["acceptance"]["verdict"], 115)
    c = crit.get("intention")
    keyed = bool(c and "raw_value" in c and c["floor"] is not None and np.isfinite(c["floor"]))
    row = 0.22 if keyed else 0.0  # the legend's row
    fig, ax = _figure(1, "Fig. 10: verdict", 0.45 * len(crit) + 0.4 + 0.16 * len(lines) + row, legend=False)
    height = fig.get_figheight()
    fig.text(0.01, 1 - 0.34 / height, "\n".join(lines), ha="left", va="top", fontsize=7.5)
    fig.subplots_adjust(left=0.33, right=0.76, top=1 - (0.5 + 0.16 * len(lines) + row) / height)
    a = ax[0, 0]
    names = list(crit)

    def share(v, th) -> float:
        v = float(v) if v is not None else float("nan")
        if not np.isfinite(v):
            return 2.0
        return v / th if th > 0 else (0.0 if v <= th else 2.0)

    shares = [share(c["value"], float(c["threshold"])) for c in crit.values()]
    a.barh(range(len(names)), np.minimum(shares, 2.0), color=["#2ca02c" if c["passed"] else "#d62728"
           for c in crit.values()], height=0.6, zorder=2)  # fmt: skip
    if keyed:
        assert c is not None
        y = names.index("intention")
        a.barh(y, min(share(c["floor"], c["threshold"]), 2.0), height=0.25, color="0.55", zorder=3,
               label="kinematic floor")  # fmt: skip
        if c.get("measured_against") == "kinematic_floor":  # judged: the excess beyond the floor
            a.barh(y, min(share(c["raw_value"], c["threshold"]), 2.0), height=0.6, fill=False, edgecolor="k",
                   lw=0.8, zorder=3, label="raw error (judged: the excess, solid)")  # fmt: skip
        a.legend(loc="lower right", bbox_to_anchor=(1.0, 1.0), ncol=2, fontsize=7, frameon=False, borderaxespad=0.2)
    a.axvline(1.0, **_THRESHOLD)
    a.set_yticks(range(len(names)), [f"{k} ({c['metric']})" for k, c in crit.items()], fontsize=7)
    a.invert_yaxis()
    a.set_xlim(0, 2.05)
    a.set_xlabel("value / threshold (passes left of the dashed line; cut at 2)", fontsize=8)
    for y, (k, c) in enumerate(crit.items()):
        text = f"{_fmt(c['value'])} {c['relation']} {_fmt(c['threshold'])}"
        if k == "intention" and "raw_value" in c:
            text = f"judged {text}\nraw {_fmt(c['raw_value'], 4)}, floor {_fmt(c['floor'], 4)}"
            text += "" if c["can_fail"] else "\ncannot fail in this run"
        a.text(1.02, y, text, va="center", ha="left", fontsize=7, transform=a.get_yaxis_transform())
    return fig
