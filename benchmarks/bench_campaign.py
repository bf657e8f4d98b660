"""Campaign throughput: samples per second with 1 and with 2 worker processes in the same run
(their ratio), and the wall time of a 1000-sample campaign extrapolated from the measured rate
(goal: 1000 samples of the 30 s two-joint experiment in under 10 minutes on 2 cores).

Each run is a fresh campaign folder on a fresh LocalCluster, so the wall time includes starting
the cluster and each worker's imports; the controller is compiled before (timed apart).

    python benchmarks/bench_campaign.py [--config examples/paper_2dof.toml] [--samples 6]
                                        [--duration 30] [--vary KEY=LO:HI ...] [--target 1000]
"""

from __future__ import annotations

import argparse
import tempfile
import time
from pathlib import Path

import pandas as pd

from mrmgen.runtime.campaign.runner import campaign

ROOT = Path(__file__).resolve().parents[1]
VARY = ["plant.coulomb_error=-0.5:1.0", "plant.rotor_inertia_error=-0.3:0.3", "human.stiffness=50:1000"]


def one(config: str, samples: int, duration: float, vary: list[str], workers: int, tmp: Path) -> dict:
    out = tmp / f"w{workers}"
    # the controller compiled first (once per campaign folder), so that the timing is the samples'
    t0 = time.perf_counter()
    campaign(config, out, 0 + 1, duration=duration, vary=vary, workers=1, processes=False, progress=False)
    build = time.perf_counter() - t0
    s = campaign(config, out, samples + 1, duration=duration, vary=vary, workers=workers, progress=False)
    df = pd.read_parquet(out / "results.parquet")
    wall = s["wall_s_this_run"]
    per = float(df["wall_s"].iloc[1:].mean())  # one sample's closed loop and metrics, on its worker
    cpu = float(df["cpu_s"].iloc[1:].mean())  # its CPU seconds: what it costs on an idle core
    steady = workers / per  # samples/s once the workers are up
    return {
        "workers": workers,
        "samples": samples,
        "wall": wall,
        "rate": samples / wall,
        "per_sample": per,
        "steady": steady,
        "overhead": max(wall - samples / steady, 0.0),
        "build": build,
        "cpu": cpu,
    }


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--config", default=str(ROOT / "examples" / "paper_2dof.toml"))
    ap.add_argument("--samples", type=int, default=6)
    ap.add_argument("--duration", type=float, default=30.0)
    ap.add_argument("--vary", action="append", help=f"default: {' '.join(VARY)}")
    ap.add_argument("--target", type=int, default=1000, help="samples of the extrapolated campaign")
    args = ap.parse_args()
    vary = args.vary or VARY
    with tempfile.TemporaryDirectory() as tmp:
        rows = [one(args.config, args.samples, args.duration, vary, w, Path(tmp)) for w in (1, 2)]
    print(f"{args.samples} samples of {args.duration:g} s each, --vary {' '.join(vary)}; machine load as it is\n")
    print(
        "| workers | wall (s) | samples/s | one sample on its worker (s) | steady samples/s | start-up (s) "
        "| controller build (s) |"
    )
    print("| --- | --- | --- | --- | --- | --- | --- |")
    for r in rows:
        print(
            f"| {r['workers']} | {r['wall']:.1f} | {r['rate']:.3f} | {r['per_sample']:.2f} | {r['steady']:.3f} | "
            f"{r['overhead']:.1f} | {r['build']:.1f} |"
        )
    one_w, two = rows
    print(
        f"\n2 workers / 1 worker: {two['rate'] / one_w['rate']:.2f}x samples/s "
        f"({two['steady'] / one_w['steady']:.2f}x steady)"
    )
    est = two["overhead"] + args.target / two["steady"]
    verdict = "meets" if est < 600 else "MISSES"
    print(
        f"{args.target} samples of {args.duration:g} s on 2 workers, EXTRAPOLATED from {args.samples}: "
        f"{est:.0f} s = {est / 60:.1f} min ({verdict} the 10 min goal)"
    )
    idle = two["overhead"] + args.target * two["cpu"] / 2
    print(
        f"the same from CPU seconds per sample ({two['cpu']:.2f} s; two idle cores): "
        f"{idle:.0f} s = {idle / 60:.1f} min "
        f"({'meets' if idle < 600 else 'MISSES'} the 10 min goal)"
    )


if __name__ == "__main__":
    main()
