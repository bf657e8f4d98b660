"""The ablation study (docs/explanation/ablation.md; `benchmarks/ablation.py` prints it): one
scenario with the full controller and with each part of the law switched off alone
(mrmgen.status.PARTS, `mrmgen simulate --without PART`), each over several seeds of the plant's
perturbations, as a markdown table of what each part does to the impedance error z, tracking,
force and torque."""

from __future__ import annotations

from mrmgen.config import as_chain, with_overrides
from mrmgen.runtime.protocol import Controller
from mrmgen.runtime.simulation.simulate import simulate
from mrmgen.status import PARTS

SEEDS = (0, 1, 2)

#: what each switch removes (docs/verdicts.md, runtime/switches.py)
PART_TEXT = {
    "fuzzy": "the term W2^T S1 of eq. (35)",
    "adaptation": "W2 frozen at Table I, eq. (36)",
    "intention": "x_Hd held at the start, eq. (15)-(22)",
    "idc": "the coupling feed-forward L_hat, eq. (2)-(3)",
    "jtf": "the joint torque feedback tau_c / beta in C_i, eq. (10)",
}

#: (metric, column label, format): the columns of the table (and of benchmarks/interaction_paths.py)
ABLATION_COLUMNS = [
    ("rms_impedance_error_z", "rms z (rad/s)", "{:.4f}"),
    ("rms_joint_error_rad", "joint err (rad)", "{:.4f}"),
    ("rms_tool_error_m", "tool err (m)", "{:.4f}"),
    ("intention_error_ratio", "intention err / motion", "{:.3f}"),
    ("force_ratio_end", "force end / frozen", "{:.4f}"),
    ("rms_force_end_n", "force end (N)", "{:.3f}"),
    ("max_abs_torque_nm", "peak tau (N m)", "{:.4f}"),
    ("rms_torque_nm", "rms tau (N m)", "{:.4f}"),
    ("torque_need_ratio", "peak tau / need", "{:.2f}"),
    ("torque_saturation_fraction", "time at torque limit", "{:.3f}"),
]


def ablation_variants() -> list[tuple[str, tuple[str, ...]]]:
    """(label, parts switched off): the full controller, then each part alone."""
    return [("full controller", ())] + [(f"without {p} ({PART_TEXT[p]})", (p,)) for p in PARTS]


def ablation(
    config,
    *,
    seeds=SEEDS,
    controller: str = "c",
    duration: float | None = None,
    overrides: dict | None = None,
    progress: bool = False,
) -> list[tuple[str, list[dict]]]:
    """Every variant of `ablation_variants` on `config` (with `overrides`) for each seed: a list
    of (label, the metrics of each seed)."""
    chain = with_overrides(as_chain(config), overrides)
    ctrl: str | Controller = controller
    if controller == "c":  # one build: the variants differ only in the switches
        from mrmgen.runtime.ccontroller import build_c_controller

        ctrl = build_c_controller(chain, chain.simulation.initial_position)
    rows = []
    for label, without in ablation_variants():
        runs = [
            simulate(
                chain,
                None,
                controller=ctrl,
                duration=duration,
                seed=seed,
                progress=progress,
                figures=False,
                without=without,
            )
            for seed in seeds
        ]
        rows.append((label, runs))
    return rows


def _mean(values) -> float:
    values = [float(v) for v in values]
    return sum(values) / len(values)


def ablation_table(rows: list[tuple[str, list[dict]]]) -> str:
    """Markdown: per variant the mean over the seeds of each column, rms z against the full
    controller's (mean, and the range over the seeds) and how many seeds were accepted."""
    full = rows[0][1]
    head = ["variant", ABLATION_COLUMNS[0][1], "z / full (seeds)"] + [c[1] for c in ABLATION_COLUMNS[1:]]
    lines = ["| " + " | ".join(head) + " | accepted |", "| --- |" + " ---: |" * (len(head) - 1) + " --- |"]
    z = ABLATION_COLUMNS[0][0]
    for label, runs in rows:
        ratios = [m[z] / f[z] for m, f in zip(runs, full)]
        cells = [ABLATION_COLUMNS[0][2].format(_mean(m[z] for m in runs))]
        cells.append(f"{_mean(ratios):.2f} ({min(ratios):.2f}-{max(ratios):.2f})")
        cells += [fmt.format(_mean(m[key] for m in runs)) for key, _, fmt in ABLATION_COLUMNS[1:]]
        accepted = sum(bool(m["acceptance"]["passed"]) for m in runs)
        lines.append(f"| {label} | " + " | ".join(cells) + f" | {accepted}/{len(runs)} |")
    return "\n".join(lines)
