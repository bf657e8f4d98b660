"""The module layout's loop over a bus with latency and loss (docs/bus.md): the predicted largest
latency (mrmgen.design.latency), then the closed loop simulated across latencies (the timeout out of the
way) and across losses (the default timeout: what stops the arm), the verdict's metrics printed
as markdown tables; with --figure, the metrics against latency and loss as a PNG.

    python benchmarks/bench_bus.py [--config examples/paper_2dof.toml] [--kind can-fd] [--duration 15]
        [--latencies-ms 0,2,5,...] [--losses 0,0.01,...] [--workers 1] [--figure docs/figures/bus_latency_loss.png]
    python benchmarks/bench_bus.py --budget     # the bus time per period of the examples on every bus
"""

from __future__ import annotations

import argparse
from concurrent.futures import ProcessPoolExecutor
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
LATENCIES_MS = (0, 2, 5, 8, 10, 12, 13, 14, 15, 20, 30)
LOSSES = (0, 0.01, 0.02, 0.05, 0.1, 0.2, 0.3, 0.4)
LATENCY_TIMEOUT_S = 1.0  # the latency sweep's bus.timeout_s: above every round trip swept
COLUMNS = (  # metric, heading, format
    ("intention_error_ratio", "intention error / motion", "{:.3g}"),
    ("force_ratio_end", "force / frozen robot's", "{:.3g}"),
    ("torque_saturation_fraction", "time at torque limit", "{:.3g}"),
    ("torque_rate_limited_fraction", "periods at rate limit", "{:.3g}"),
    ("status_errors", "status errors", "{}"),
)
BUS_COLUMNS = (("messages_lost", "messages lost"), ("timeouts", "nodes timed out"))


def _run(job: tuple) -> dict:
    from mrmgen.config import load, with_overrides
    from mrmgen.runtime.simulation.simulate import simulate

    config, bus, duration = job
    chain = with_overrides(load(config), {"controller": {"layout": "modules"}, "bus": bus})
    return simulate(chain, None, controller="c", duration=duration, progress=False, figures=False)


def _table(title: str, key: str, values, results: list[dict]) -> None:
    print(f"\n{title}\n")
    heads = [c[1] for c in COLUMNS] + [c[1] for c in BUS_COLUMNS]
    print(f"| {key} | " + " | ".join(heads) + " | verdict |")
    print("|" + " --- |" * (len(heads) + 2))
    for v, m in zip(values, results):
        cells = [fmt.format(m[k]) for k, _, fmt in COLUMNS] + [str(m["bus"][k]) for k, _ in BUS_COLUMNS]
        verdict = "accepted" if m["acceptance"]["passed"] else "not accepted"
        print(f"| {v:g} | " + " | ".join(cells) + f" | {verdict} |", flush=True)


def _figure(path: Path, lat_ms, lat_results, losses, loss_results, predicted_ms: float, kind: str) -> None:
    from matplotlib.backends.backend_agg import FigureCanvasAgg
    from matplotlib.figure import Figure

    from mrmgen.runtime.simulation.verdict import CRITERIA

    fig = Figure(figsize=(10.0, 4.2), dpi=110)
    FigureCanvasAgg(fig)
    axes = fig.subplots(1, 2, sharey=True)
    shown = [c for c in COLUMNS if c[0] != "status_errors"]
    thresholds = {c.metric: c.threshold for c in CRITERIA}
    colours = ("#1f77b4", "#d62728", "#2ca02c", "#9467bd")
    for ax, xs, results, label in (
        (axes[0], lat_ms, lat_results, "bus.latency_s (ms)"),
        (axes[1], [100 * v for v in losses], loss_results, "bus.loss (%)"),
    ):
        for (key, head, _), colour in zip(shown, colours):
            ys = [max(m[key], 1e-5) for m in results]
            ax.plot(xs, ys, "o-", color=colour, lw=1.2, ms=4, label=head)
            if key in thresholds:
                ax.axhline(thresholds[key], color=colour, lw=0.8, ls=":")
        for x, m in zip(xs, results):
            if not m["acceptance"]["passed"]:
                ax.axvspan(x - 0.3 if label.endswith("(ms)") else x - 0.6, x + 0.3, color="#f2c0c0", lw=0)
        ax.set_yscale("log")
        ax.set_xlabel(label)
        ax.grid(True, lw=0.3, alpha=0.5)
    axes[0].axvline(predicted_ms, color="k", lw=1.0, ls="--", label=f"predicted limit {predicted_ms:.3g} ms")
    axes[0].set_ylabel("verdict metric (dotted: its threshold; 0 at 1e-5)")
    axes[0].set_title(f"latency (timeout {LATENCY_TIMEOUT_S:g} s, no loss)", fontsize=9)
    axes[1].set_title("loss (no latency, the default timeout)", fontsize=9)
    axes[0].legend(fontsize=7, loc="upper left")
    fig.suptitle(f"the module layout's loop over {kind}: red = not accepted", fontsize=10)
    fig.subplots_adjust(left=0.08, right=0.98, bottom=0.13, top=0.86, wspace=0.06)
    path.parent.mkdir(parents=True, exist_ok=True)
    fig.savefig(path)


def budget_table() -> None:
    """The bus time per period of the bundled examples and a random 7-joint chain on each bus."""
    from mrmgen.buses import BUSES, bus_budget
    from mrmgen.config import load
    from mrmgen.runtime.testdata.chains import random_chain

    kinds = [k for k in BUSES if k != "ideal"]
    chains = [(p.name, load(p)) for p in sorted((ROOT / "examples").glob("*.toml"))]
    chains.append(("random 7-joint", random_chain(7, 0)))
    print(
        "| chain | joints | T_s (ms) | precision | " + " | ".join(f"{k}: bus time (us) / frames" for k in kinds) + " |"
    )
    print("|" + " --- |" * (4 + len(kinds)))
    for name, c in chains:
        for prec in ("double", "float"):
            cells = []
            for k in kinds:
                b = bus_budget(c, prec, kind=k)
                fits = "" if b.fits else f" (does not fit: lowest T_s {1e3 * b.lowest_sample_period_s:.3g} ms)"
                cells.append(f"{1e6 * b.bus_time_s:.1f} / {b.frames}{fits}")
            print(f"| {name} | {c.n} | {1e3 * c.controller.sample_period:g} | {prec} | " + " | ".join(cells) + " |")


def main() -> None:
    from mrmgen.config import load, with_overrides
    from mrmgen.design.latency import latency_tolerance

    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--config", default=str(ROOT / "examples" / "paper_2dof.toml"))
    ap.add_argument("--kind", default="can-fd", help="bus.kind")
    ap.add_argument("--duration", type=float, default=15.0)
    ap.add_argument("--latencies-ms", default=",".join(map(str, LATENCIES_MS)))
    ap.add_argument("--losses", default=",".join(map(str, LOSSES)))
    ap.add_argument("--workers", type=int, default=1)
    ap.add_argument("--figure", type=Path, help="write the figure here (PNG)")
    ap.add_argument("--budget", action="store_true", help="print the examples' bus budgets on every bus, and stop")
    args = ap.parse_args()
    if args.budget:
        budget_table()
        return
    lat_ms = [float(v) for v in args.latencies_ms.split(",")]
    losses = [float(v) for v in args.losses.split(",")]
    chain = with_overrides(
        load(args.config),
        {"controller": {"layout": "modules"}, "bus": {"kind": args.kind, "timeout_s": LATENCY_TIMEOUT_S}},
    )
    tol = latency_tolerance(chain)
    limit = "" if tol.bounded else "at least "
    print(
        f"{chain.name} over {args.kind}: predicted largest latency {limit}{1e3 * tol.max_latency_s:.3g} ms "
        f"({1e3 * tol.max_latency_frozen_intention_s:.3g} ms with the intention frozen; the targets' frames add "
        f"{1e6 * tol.target_bus_time_s:.1f} us; spectral radius without delay {tol.radius_without_delay:.6f}, "
        f"posture {list(tol.posture)})"
    )
    jobs = [
        (args.config, {"kind": args.kind, "latency_s": v / 1e3, "timeout_s": LATENCY_TIMEOUT_S}, args.duration)
        for v in lat_ms
    ]
    jobs += [(args.config, {"kind": args.kind, "loss": v}, args.duration) for v in losses]
    with ProcessPoolExecutor(args.workers) as pool:
        results = list(pool.map(_run, jobs))
    lat_results, loss_results = results[: len(lat_ms)], results[len(lat_ms) :]
    _table(f"latency ({args.duration:g} s each, timeout {LATENCY_TIMEOUT_S:g} s)", "latency (ms)", lat_ms, lat_results)
    _table(f"loss ({args.duration:g} s each, the default timeout)", "loss", losses, loss_results)
    if args.figure:
        _figure(args.figure, lat_ms, lat_results, losses, loss_results, 1e3 * tol.max_latency_s, args.kind)
        print(f"\nwrote {args.figure}")


if __name__ == "__main__":
    main()
