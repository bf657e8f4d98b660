"""The design's stability prediction against the 30 s closed loop it predicts: at least 40
configurations (the bundled examples, random chains, real arms of example-robot-data; gains
pushed to both sides of the boundary; T_s from 0.25 to 4 ms), each through the prediction and
through the simulation (generated C controller, the default perturbed plant), and the confusion
matrix (docs/design.md keeps the table).

    python benchmarks/bench_prediction.py [--duration 30] [--quick] [--jsonl FILE] [--viscous-only]

--viscous-only runs the same configurations with the joints' Coulomb and static friction removed
(in the controller's model and the plant alike): the loop the linearised map describes, which
leaves the friction relay out; against it the prediction's conservative cases show their cause.

Predicted: the linearised loop (mrmgen.design.loop) at the postures the arm takes on the experiment's
path (design_check.arm_path: the controller's inverse kinematics along the intended tool path), with
the configured gains: stable with the margin the design asks of its own gains (the largest stable
T_s at least MIN_MARGIN x T_s), stable on a thin margin (what the design does not use: it searches
instead), or unstable. Two maps, each with its own matrix: the design's (the nominal chain, the
design human, at the start's point: W1 uniform, W2 at W2_0 or 0), which sets the exit status, and
the run's (the plant the simulation integrates, its perturbed chain, with the simulation's human,
and at each posture the point the run is at when it gets there: W2_0's share the sigma
modification leaves by then, the estimate's sets at the tool's offset and velocity;
Analysis.run_points). Simulated "diverged": the plant diverged, a status error, the command at
its rate limit in more than 5 % of the periods (the verdict's oscillation sign) or of the periods
of some 0.5 s window (a burst: the verdict's `oscillation_onset_s`), or an intention estimate off
by more than the motion itself (the estimator's loop unstable). Not the verdict's torque
criterion (each row shows it): a loop predicted stable everywhere along the arm's path (the b1-z1 leg with eight
times the intention rate, its largest radius 0.99957) bursts at the motion's turn to 7 times
what its task needs: there the real loop is unstable (radius 1.0034 at 7.0 s,
benchmarks/local_loop.py), the tool being where the estimate's sets weigh more than at rest
(docs/design.md, "Where the prediction and the loop part").
The prediction is of the free loop: configurations with contact (a [scene], MuJoCo's) are left
out.
"""

from __future__ import annotations

import argparse
import json
import math
import sys
import tempfile
import time
from pathlib import Path

import numpy as np

ROOT = Path(__file__).resolve().parents[1]
#: the oscillation sign of runtime/simulation/verdict.py
RATE_LIMITED = 0.05


def viscous_only(chain):
    """`chain` with no Coulomb or static friction: the relay the linearisation leaves out."""
    from dataclasses import replace

    joints = tuple(replace(j, friction=replace(j.friction, coulomb=0.0, static=0.0)) for j in chain.joints)
    return replace(chain, joints=joints)


def configurations(quick: bool, relay: bool = True) -> list[tuple[str, object]]:
    """(label, Chain) of every configuration: each arm's design, then its gains held while T_s
    changes, and gains pushed (the paper's impedance written; K_g1 and the intention rate raised)."""
    from mrmgen.config import load, with_overrides
    from mrmgen.design import design
    from mrmgen.runtime.testdata.chains import random_chain
    from mrmgen.runtime.testdata.robots import all_chains
    from mrmgen.urdf import import_urdf, write_config

    arms = [(p.stem, load(p)) for p in sorted((ROOT / "examples").glob("*.toml"))]
    arms = [(name, c) for name, c in arms if c.scene.contact == "none"]  # contact: not the free loop
    arms += [(f"random {n}", random_chain(n, n)) for n in (3, 5, 7)]
    wanted = ("ur5_gripper", "panda/", "kinova/", "z1/", "so100/", "go1/FL", "xarm7/")
    tmp = Path(tempfile.mkdtemp(prefix="mrmgen-pred-"))
    for c in all_chains():
        if any(w in c.robot for w in wanted):
            arms.append((c.robot, load(write_config(import_urdf(c.urdf, c.base, c.tip), tmp / f"{c.slug}.toml"))))
    if quick:
        arms = arms[:3]
    if not relay:
        arms = [(name, viscous_only(chain)) for name, chain in arms]
    out = []
    for name, chain in arms:
        d = design(chain)
        if not d.feasible:
            continue
        base = with_overrides(chain, d.as_written())  # its gains, written as given
        out.append((f"{name}: design", base))
        for ts in (0.25e-3, 2e-3, 4e-3):
            out.append((f"{name}: T_s {ts * 1e3:g} ms", with_overrides(base, {"controller": {"sample_period": ts}})))
        paper = {"impedance_inertia": 0.05, "impedance_damping": 2.0, "impedance_stiffness": 10.0}
        out.append((f"{name}: paper impedance", with_overrides(base, {"controller": paper})))
        k4 = [4 * x for x in d.designed.controller.k_g1]
        out.append((f"{name}: K_g1 x4", with_overrides(base, {"controller": {"k_g1": k4}})))
        rate = 8 * d.designed.intention.rate
        out.append((f"{name}: intention rate x8", with_overrides(base, {"intention": {"rate": rate}})))
    return out


def predicted(chain) -> dict[str, tuple[str, float, float]]:
    """Per map ("design", "run"; module docstring): "stable", "thin" or "unstable" at the postures
    of the arm's path (the gains as configured; "thin": stable, but below the design's
    MIN_MARGIN), the radius and the margin."""
    from mrmgen.design import ensure_designed
    from mrmgen.design.loop import Gains
    from mrmgen.design.search import MIN_MARGIN
    from mrmgen.design.stability import NEUTRAL, Analysis
    from mrmgen.runtime.simulation.perturb import perturbed_chain
    from mrmgen.runtime.validation.design_check import arm_path

    chain = ensure_designed(chain)
    t, path = arm_path(chain)  # where the arm goes, not the human's joint path (a redundant arm's differ)
    gains = Gains.of(chain)
    true, _ = perturbed_chain(chain, chain.plant, int(chain.simulation.seed))
    human = (float(chain.human.stiffness), float(chain.human.damping))
    of_run = Analysis(chain, path[::6], human=human, plant_chain=true)
    run = of_run.run_points(t[::6], np.gradient(path, t, axis=0)[::6], chain.simulation.initial_position)
    out = {}
    for name, a, at in (("design", Analysis(chain, path[::6]), None), ("run", of_run, run)):
        rho = max(r for r, _ in a.radii(gains, run=at))
        if rho > 1.0 + NEUTRAL:
            out[name] = ("unstable", rho, 0.0)
            continue
        margin = a.largest_stable_sample_period(gains, run=at) / gains.ts
        out[name] = ("stable" if margin >= MIN_MARGIN else "thin", rho, margin)
    return out


def simulated(chain, duration: float) -> tuple[bool, str, float]:
    """Whether the 30 s closed loop diverged, the sign of it, and the peak torque over what the
    task needs (the verdict's torque criterion, shown, not counted: the module docstring)."""
    from mrmgen.errors import PlantError
    from mrmgen.runtime.simulation.simulate import simulate

    try:
        m = simulate(chain, controller="c", duration=duration, progress=False, figures=False)
    except PlantError as exc:
        return True, f"plant diverged ({exc})", math.nan
    need = float(m["torque_need_ratio"])
    if m["status_errors"]:
        return True, f"{m['status_errors']} status errors", need
    if m["torque_rate_limited_fraction"] > RATE_LIMITED:
        return True, f"at the rate limit {100 * m['torque_rate_limited_fraction']:.0f} % of the periods", need
    if m["oscillation_onset_s"] is not None:
        return True, f"oscillating from t = {m['oscillation_onset_s']:.3g} s (a 0.5 s window at the rate limit)", need
    ratio = m["intention_error_ratio"]
    if ratio is not None and np.isfinite(ratio) and ratio > 1.0:
        return True, f"intention estimate {ratio:.3g} x the motion off", need
    return False, "held", need


CLASSES = ("stable", "thin", "unstable")


def matrix(rows: list[dict], key: str, title: str) -> tuple[int, int, int]:
    """Print the confusion matrix of the prediction `key`; (agreeing, judged, stable that diverged)."""
    counts = {(p, d): 0 for p in CLASSES for d in (False, True)}
    for r in rows:
        counts[r[key], r["diverged"]] += 1
    print(f"\n{title}\n\n| | simulated held | simulated diverged |")
    print("| --- | --- | --- |")
    for kind in CLASSES:
        print(f"| predicted {kind} | {counts[kind, False]} | {counts[kind, True]} |")
    judged = sum(counts[k, d] for k in ("stable", "unstable") for d in (False, True))
    agree = counts["stable", False] + counts["unstable", True]
    print(
        f"\n{len(rows)} configurations, {judged} predicted stable (margin >= the design's) or unstable: agreement "
        f"{100 * agree / max(judged, 1):.1f} %, {counts['stable', True]} predicted stable that diverged; "
        f"{counts['thin', False] + counts['thin', True]} on a thin margin ({counts['thin', True]} diverged)"
    )
    return agree, judged, counts["stable", True]


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(description=" ".join(__doc__.split("\n\n")[0].split()))
    ap.add_argument("--duration", type=float, default=30.0)
    ap.add_argument("--quick", action="store_true", help="three arms only")
    ap.add_argument("--jsonl", help="append each row as JSON to this file")
    ap.add_argument("--viscous-only", action="store_true", help="no Coulomb or static friction anywhere")
    args = ap.parse_args(argv)
    configs = configurations(args.quick, relay=not args.viscous_only)
    head = ["configuration", "design's map", "radius", "margin", "run's map", "radius", "simulated"]
    print("| " + " | ".join(head + ["peak torque / need", "s"]) + " |")
    print("| --- | --- | --- | --- | --- | --- | --- | --- | --- |")
    rows = []
    for label, chain in configs:
        t0 = time.perf_counter()
        maps = predicted(chain)
        (kind, rho, margin), (run_kind, run_rho, run_margin) = maps["design"], maps["run"]
        diverged, why, need = simulated(chain, args.duration)
        row = {"configuration": label, "predicted": kind, "rho": rho, "margin": margin}
        row.update(run_predicted=run_kind, run_rho=run_rho, run_margin=run_margin)
        row.update(diverged=diverged, why=why, torque_need_ratio=need)
        rows.append(row)
        if args.jsonl:
            with open(args.jsonl, "a") as f:
                f.write(json.dumps(row) + "\n")
        print(
            f"| {label} | {kind} | {rho:.6f} | {margin:.2f} | {run_kind} | {run_rho:.6f} | {why} | {need:.3g} "
            f"| {time.perf_counter() - t0:.1f} |",
            flush=True,
        )
    agree, judged, bad = matrix(rows, "predicted", "The design's map:")
    matrix(rows, "run_predicted", "The run's map:")
    return 0 if bad == 0 and agree >= 0.95 * judged else 1


if __name__ == "__main__":
    sys.exit(main())
