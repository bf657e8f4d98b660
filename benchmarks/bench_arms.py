"""Every serial chain of example-robot-data (runtime.testdata.robots: arms, legs, fingers, necks
of 2 to 7 revolute joints) through `import-urdf` with its defaults, the design stage and the 30 s
closed loop with the generated C controller, as a new user would; prints one row per chain and a
summary (docs/design.md keeps the table).

    python benchmarks/bench_arms.py [--duration 30] [--only SUBSTRING ...] [--jsonl FILE] [--run-refused]
    python benchmarks/bench_arms.py --markdown FILE     # the docs' table from a --jsonl file

--run-refused also simulates the chains the design refuses (their designed gains, the loop as for
any other): the check of the feasibility prediction against the loop it predicts.

Columns: robot, joints, feasible, the predicted margin (largest stable T_s / T_s), verdict,
seconds (design + simulation).
"""

from __future__ import annotations

import argparse
import json
import re
import sys
import tempfile
import time
from pathlib import Path

from mrmgen.runtime.testdata.robots import RobotChain, all_chains


def _simulated(designed, duration: float) -> dict:
    """The 30 s closed loop of a designed chain: status, verdict and the metrics of the table."""
    from mrmgen.errors import PlantError
    from mrmgen.runtime.simulation.simulate import simulate

    try:
        m = simulate(designed, controller="c", duration=duration, progress=False, figures=False)
    except PlantError as exc:
        return {"status": "diverged", "verdict": str(exc)}
    acc = m["acceptance"]
    return {
        "status": "accepted" if acc["passed"] else "not accepted",
        "verdict": acc["verdict"],
        "intention": m["intention_error_ratio"],
        "force": m["force_ratio_end"],
        "saturation": m["torque_saturation_fraction"],
        "rate_limited": m["torque_rate_limited_fraction"],
        "status_errors": m["status_errors"],
    }


def run_chain(c: RobotChain, duration: float, work: Path, run_refused: bool = False) -> dict:
    """import-urdf, design, simulate one chain: a row of the table."""
    from mrmgen.config import ConfigError, load
    from mrmgen.urdf import import_urdf, write_config

    row: dict = {"robot": c.robot, "joints": c.joints, "base": c.base, "tip": c.tip}
    t0 = time.perf_counter()
    try:
        path = write_config(import_urdf(c.urdf, c.base, c.tip), work / f"{c.slug}.toml")
        chain = load(path)
    except ConfigError as exc:
        row.update(status="not imported", cause=str(exc))
        return row
    row.update(_design(chain))
    designed = row.pop("designed")
    if not row["feasible"]:
        row.update(status="refused")
        if run_refused:  # what the loop does with what the design refused
            row["if_run"] = _simulated(designed, duration)
        row["seconds"] = time.perf_counter() - t0
        return row
    if not row["stable"]:  # what simulate and run refuse without --allow-unstable
        row.update(status="predicted unstable", verdict="refused: gains predicted unstable")
        row["seconds"] = time.perf_counter() - t0
        return row
    row.update(_simulated(designed, duration))
    row["seconds"] = time.perf_counter() - t0
    return row


def _design(chain) -> dict:
    """The design stage's view of the chain: feasibility and the predicted margin."""
    from mrmgen.design import design

    d = design(chain)
    return {
        "feasible": d.feasible,
        "feasibility": d.feasibility.summary(),
        "margin": d.prediction.margin,
        "stable": d.stable,
        "searched": d.searched,
        "designed": d.designed,
    }


def _docs_verdict(row: dict) -> str:
    """A row's verdict as docs/design.md's table shows it: the refusal without its advice, the
    cause of a chain not imported without its file's path."""
    if row["status"] == "not imported":
        return "not imported: " + row["cause"].split(": ", 1)[-1]
    if row["status"] == "refused":
        m = re.match(r"(joint \S+ cannot hold the arm): .*? it needs (.*?), above the", row["feasibility"])
        why = f"{m.group(1)} (needs {m.group(2)})" if m else row["feasibility"]
        return f"refused: {why}" + (f"; run anyway: {row['if_run']['status']}" if "if_run" in row else "")
    return row["verdict"]


def markdown(jsonl: str) -> str:
    """docs/design.md's summary line and table of the rows of `jsonl`."""
    rows = [json.loads(line) for line in Path(jsonl).read_text().splitlines() if line.strip()]
    feasible = [r for r in rows if r["status"] in ("accepted", "not accepted", "diverged", "predicted unstable")]
    accepted = sum(r["status"] == "accepted" for r in feasible)
    refused = [r for r in rows if r["status"] == "refused"]
    held = sum(r.get("if_run", {}).get("status") == "accepted" for r in refused)
    lines = [
        f"{len(rows)} chains: {accepted} of {len(feasible)} feasible accepted "
        f"({100 * accepted / max(len(feasible), 1):.0f} %), {len(refused)} refused ({held} of them accepted when "
        f"run anyway), {sum(r['status'] == 'not imported' for r in rows)} not imported.",
        "",
        "| robot / tip | joints | feasible | margin | verdict | s |",
        "| --- | --- | --- | --- | --- | --- |",
    ]
    for r in rows:
        margin = f"{r['margin']:.2f}" if "margin" in r else ""
        lines.append(
            f"| {r['robot']} | {r['joints']} | {r.get('feasible', '')} | {margin} | {_docs_verdict(r)} | "
            f"{r.get('seconds', 0.0):.1f} |"
        )
    return "\n".join(lines)


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(description=" ".join(__doc__.split("\n\n")[0].split()))
    ap.add_argument("--duration", type=float, default=30.0)
    ap.add_argument("--only", nargs="*", default=[], help="chains whose name contains one of these")
    ap.add_argument("--jsonl", help="append each row as JSON to this file")
    ap.add_argument("--run-refused", action="store_true", help="simulate the refused chains too")
    ap.add_argument("--markdown", metavar="JSONL", help="print docs/design.md's table of a --jsonl file, run nothing")
    args = ap.parse_args(argv)
    if args.markdown:
        print(markdown(args.markdown))
        return 0
    chains = [c for c in all_chains() if not args.only or any(s in c.robot for s in args.only)]
    print("| robot | joints | feasible | margin | verdict | s |")
    print("| --- | --- | --- | --- | --- | --- |")
    rows = []
    with tempfile.TemporaryDirectory(prefix="mrmgen-arms-") as tmp:
        for c in chains:
            row = run_chain(c, args.duration, Path(tmp), args.run_refused)
            rows.append(row)
            if args.jsonl:
                with open(args.jsonl, "a") as f:
                    f.write(json.dumps(row, default=str) + "\n")
            margin = f"{row['margin']:.2f}" if "margin" in row else ""
            verdict = row.get("verdict", row.get("cause", row.get("feasibility", "")))
            if "if_run" in row:
                verdict += f" (run anyway: {row['if_run']['status']})"
            print(
                f"| {c.robot} | {c.joints} | {row.get('feasible', '')} | {margin} | {row['status']}: "
                f"{verdict} | {row.get('seconds', 0):.1f} |",
                flush=True,
            )
    feasible = [r for r in rows if r["status"] in ("accepted", "not accepted", "diverged", "predicted unstable")]
    accepted = [r for r in feasible if r["status"] == "accepted"]
    refused = [r for r in rows if r["status"] == "refused"]
    print(
        f"\n{len(rows)} chains: {len(accepted)} of {len(feasible)} feasible accepted "
        f"({100 * len(accepted) / max(len(feasible), 1):.0f} %), {len(refused)} refused as infeasible, "
        f"{sum(r['status'] == 'not imported' for r in rows)} not imported"
    )
    if args.run_refused and refused:
        held = [r for r in refused if r["if_run"]["status"] == "accepted"]
        names = ", ".join(r["robot"] for r in held)
        print(f"run anyway, {len(held)} of the {len(refused)} refused were accepted: {names}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
