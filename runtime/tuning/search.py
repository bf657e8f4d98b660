"""`mrmgen tune`: successive halving (Jamieson and Talwalkar, 2016) of gain sets in closed loop.

Rung 0 simulates every candidate gain set (space.candidates) on the configured plant; each rung
keeps the best third and judges it on three times as many plants (plants.perturbations), until
one gain set is left that has been judged on every plant. A gain set's score on a set of plants
is its worst relative margin, 1 - value / threshold, over the criteria (verdict.CRITERIA) and the
plants; a status error, an undefined ratio or a diverged run scores below any margin. The loops
run on Dask distributed as `campaign`'s do (a local cluster unless `scheduler` names one; the
workers need the output's folder on a shared file system: the compiled controllers are kept
there while the search runs).
"""

from __future__ import annotations

import math
import shutil
import tempfile
import time
from collections.abc import Callable
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

from mrmgen.config import Chain, as_chain
from mrmgen.design import ensure_designed
from mrmgen.errors import OutputDirError, SimulationInputError
from mrmgen.runtime.campaign.sample import MARGIN
from mrmgen.runtime.simulation.verdict import CRITERIA
from mrmgen.runtime.tuning.evaluate import evaluate
from mrmgen.runtime.tuning.plants import perturbations
from mrmgen.runtime.tuning.space import candidates
from mrmgen.runtime.tuning.write import tuned_config
from mrmgen.soundness import simulation_steps_problem
from mrmgen.urdf import write_config

ETA = 3  # each rung keeps 1/ETA of the gain sets and judges them on ETA times the plants
RATIO_CRITERIA = tuple(c.name for c in CRITERIA if c.name != "status")


def score(row: dict[str, Any]) -> float:
    """The worst relative margin of one closed loop; below -1 for a status error or divergence."""
    if row.get("diverged"):
        return -math.inf
    margins = [float(row[MARGIN + name]) for name in RATIO_CRITERIA]
    if any(not math.isfinite(m) for m in margins):
        return -math.inf
    errors = int(row["status_errors"])
    return min(margins) if errors == 0 else min(-1.0 - errors, *margins)


@dataclass
class Rung:
    gain_sets: int
    plants: int
    best_score: float
    seconds: float


@dataclass
class TuneResult:
    """What `tune` found: the [controller] `gains`, per criterion the worst `margins` over the
    plants (relative; status: the largest error count), whether every plant `accepted` the gains,
    their `score` (worst margin) and the configured gains' score on the configured plant."""

    path: Path
    gains: dict[str, Any]
    margins: dict[str, float]
    accepted: bool
    target_margin: float
    score: float
    configured_score: float
    plants: int
    rungs: list[Rung] = field(default_factory=list)
    predicted_unstable: int = 0  # gain sets the design's prediction refused before any loop
    loop_cpu_s: float = 0.0  # the workers' CPU seconds in the closed loops
    build_cpu_s: float = 0.0  # and in generating and compiling the controllers

    @property
    def met(self) -> bool:
        return self.accepted and self.score >= self.target_margin

    def table(self) -> str:
        rows = ["rung  gain sets  plants  best worst-margin  seconds"]
        for i, r in enumerate(self.rungs):
            rows.append(f"{i:>4}  {r.gain_sets:>9}  {r.plants:>6}  {r.best_score:>17.3g}  {r.seconds:>7.1f}")
        return "\n".join(rows)


def _source_text(chain: Chain) -> str:
    source = Path(chain.source)
    if source.is_file():
        return source.read_text(encoding="utf-8")
    from mrmgen.expanded import expanded_toml

    return expanded_toml(chain)


def check_output(chain: Chain, out: Path, force: bool) -> None:
    """-o: never the input, and an existing file only with `force` (exit status 2 otherwise)."""
    source = Path(chain.source)
    if source.exists() and out.exists() and out.resolve() == source.resolve():
        raise OutputDirError(f"{out}: is the configuration being tuned; write the result elsewhere")
    if out.exists() and not force:
        raise OutputDirError(f"{out}: exists; refusing to overwrite it without --force")
    if out.exists() and not out.is_file():
        raise OutputDirError(f"{out}: not a file")
    if not out.parent.is_dir():
        raise OutputDirError(f"{out.parent}: no such folder")


def _silent(line: str) -> None:
    pass


@dataclass(frozen=True)
class TuneOptions:
    """How `tune` searches; mrmgen.api.tune takes each as a keyword and checks it."""

    plants: int = 9  # the last gain set is judged on: the configured plant and perturbations
    duration: float | None = None  # s per closed loop; None: [simulation] duration
    margin: float = 0.2  # the worst relative margin the result is to reach
    seed: int = 0  # of the gain sets and the plant perturbations
    scheduler: str | None = None  # a Dask scheduler's address; None: a local cluster
    workers: int | None = None  # of the local cluster; None: one a core
    processes: bool = True  # the local cluster's workers in processes, not threads
    force: bool = False  # overwrite an existing `out_file`
    log: Callable[[str], None] = _silent  # one line a rung


def tune(config, out_file, budget: int = 27, options: TuneOptions | None = None) -> TuneResult:
    """Search `budget` gain sets over `options.plants` plants of `options.duration` s each; write
    the best to `out_file`."""
    o = options if options is not None else TuneOptions()
    chain = as_chain(config)
    out = Path(out_file)
    check_output(chain, out, o.force)
    duration = float(chain.simulation.duration if o.duration is None else o.duration)
    ramp = float(chain.human.ramp_time)
    if not duration >= ramp:
        raise SimulationInputError(f"duration: the criteria need at least the {ramp:g} s motion ramp, got {duration:g}")
    too_long = simulation_steps_problem(duration, chain.controller.sample_period, chain.n)
    if too_long:
        raise SimulationInputError(f"duration: {too_long}")
    text = _source_text(chain)
    # from the design's gains (mrmgen.design), the sets the prediction calls unstable dropped
    drawn = candidates(ensure_designed(chain), budget, o.seed)
    sets = [drawn[0], *(g for g in drawn[1:] if _predicted_stable(chain, g))]
    if len(sets) < len(drawn):
        o.log(f"{len(drawn) - len(sets)} of {len(drawn)} gain sets predicted unstable: not simulated")
    tuned_config(chain, text, out, sets[0], [])  # a file that cannot be rewritten: refused now
    draws = perturbations(chain, o.plants, o.seed)
    work = Path(tempfile.mkdtemp(prefix=f".{out.name}.tune-", dir=out.parent))
    try:
        result = _search(chain, text, out, sets, draws, duration, work, o)
        result.predicted_unstable = len(drawn) - len(sets)
        return result
    finally:
        shutil.rmtree(work, ignore_errors=True)


def _predicted_stable(chain: Chain, gains: dict[str, Any]) -> bool:
    """The design's prediction of `chain` with the [controller] `gains` written (its other keys
    designed from them, as the loop that judges them will)."""
    from mrmgen.config import with_overrides
    from mrmgen.design import design

    return design(with_overrides(chain, {"controller": gains}), search=False).stable


def _task(chain: Chain, text: str, work: Path, sets, draws, duration: float, c: int, p: int) -> dict[str, Any]:
    plant_seed, plant_values = draws[p]
    values = {f"controller.{k}": v for k, v in sets[c].items()} | plant_values
    return {
        "index": c * len(draws) + p,
        "seed": plant_seed,
        "values": values,
        "folder": str(work.resolve()),
        "campaign": "tune",  # the parts' identity (campaign.store); the work folder is this search's own
        "config_text": text,
        "source": chain.source,
        "duration": duration,
        "plant": "compiled",
        "lib": str((work / "build" / f"set-{c:04d}" / f"lib{chain.name}_ctrl.so").resolve()),
    }


def _search(chain, text, out, sets, draws, duration: float, work: Path, o: TuneOptions) -> TuneResult:
    from dask.distributed import as_completed

    from mrmgen.runtime.campaign.runner import dask_client

    rows: dict[tuple[int, int], dict[str, Any]] = {}
    alive, want, rungs = list(range(len(sets))), 1, []
    with dask_client(o.scheduler, o.workers, o.processes) as client:
        while True:
            t0 = time.perf_counter()
            n_plants = min(want, len(draws))
            todo = [(c, p) for c in alive for p in range(n_plants) if (c, p) not in rows]
            tasks = [_task(chain, text, work, sets, draws, duration, c, p) for c, p in todo]
            futures = client.map(evaluate, tasks, pure=False)
            where = {f.key: cp for f, cp in zip(futures, todo)}
            for fut in as_completed(futures):
                rows[where[fut.key]] = fut.result()
            scores = {c: min(score(rows[c, p]) for p in range(n_plants)) for c in alive}
            alive.sort(key=lambda c: (-scores[c], c))
            rungs.append(Rung(len(alive), n_plants, scores[alive[0]], time.perf_counter() - t0))
            r = rungs[-1]
            on = f"{r.plants} plant" + ("s" if r.plants > 1 else "")
            o.log(f"rung {len(rungs) - 1}: {r.gain_sets} gain sets on {on}, best worst margin {r.best_score:.3g}")
            if n_plants == len(draws):
                break
            alive = alive[: max(1, math.ceil(len(alive) / ETA))]
            want *= ETA
    best = alive[0]
    mine = [rows[best, p] for p in range(len(draws))]
    margins = {name: min(float(r.get(MARGIN + name, -math.inf)) for r in mine) for name in RATIO_CRITERIA}
    margins["status"] = float(max(int(r.get("status_errors", 0)) for r in mine))
    accepted = all(bool(r["accepted"]) for r in mine)
    best_score = min(score(r) for r in mine)
    configured = score(rows[0, 0])  # every gain set is judged on the configured plant
    result = TuneResult(out, sets[best], margins, accepted, o.margin, best_score, configured, len(draws), rungs)
    result.loop_cpu_s = sum(float(r.get("cpu_s", 0.0)) for r in rows.values())
    result.build_cpu_s = sum(float(r.get("build_cpu_s", 0.0)) for r in rows.values())
    write_config(tuned_config(chain, text, out, sets[best], _notes(result, len(sets), duration, best == 0)), out)
    return result


def _notes(r: TuneResult, budget: int, duration: float, is_configured: bool) -> list[str]:
    found = "the configured gains kept" if is_configured else "the gains found"
    verdict = "accepted on every plant" if r.accepted else "NOT accepted on every plant"
    if r.accepted and not r.met:
        verdict += f", below the target margin {r.target_margin:g}"
    m = r.margins
    return [
        f"---- [controller] written by `mrmgen tune` (docs/tuning.md): {found} among {budget} gain sets,",
        f"judged on {r.plants} plants of {duration:g} s each: {verdict}. Worst relative margin per criterion",
        "(1 - value / threshold) over the plants: "
        + ", ".join(f"{k} {m[k]:.3g}" for k in RATIO_CRITERIA)
        + f"; status errors {int(m['status'])}.",
    ]
