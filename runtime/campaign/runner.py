"""`mrmgen campaign`: check every sample, snapshot the inputs into the campaign folder, compile
each distinct controller once, run the missing samples on Dask distributed (a LocalCluster of one
process per core, or the scheduler named by `scheduler`: the same code path), compact the parts
and write the report.

Workers get the configuration's text with each task and the campaign folder as an absolute path:
they need it on a shared file system (they write the parts and load the compiled controllers
from DIR/build/).
"""

from __future__ import annotations

import logging
import os
import signal
import sys
import threading
import time
import tomllib
from collections.abc import Callable, Iterator
from contextlib import contextmanager
from pathlib import Path
from typing import Any

from mrmgen.config import Chain, ConfigError, as_chain, from_dict, with_overrides
from mrmgen.errors import SchedulerError, SimulationInputError, Terminated
from mrmgen.expanded import expanded_toml
from mrmgen.overrides import as_overrides
from mrmgen.runtime.campaign import report
from mrmgen.runtime.campaign.sample import run_sample
from mrmgen.runtime.campaign.spec import MAX_SAMPLES, Vary, draw, parse_varies
from mrmgen.runtime.campaign.store import (
    FORMAT,
    SNAPSHOT,
    campaign_id,
    check_folder,
    compact,
    full_hash,
    locked,
    new_unless_finished,
    open_folder,
    real_folder,
    remove_leftovers,
    scan,
)
from mrmgen.runtime.progress import progress_bar
from mrmgen.soundness import simulation_steps_problem
from mrmgen.version import __version__

CONNECT_TIMEOUT_S = 30.0  # --scheduler: connecting and its first answer
WORKERS_TIMEOUT_S = 120.0  # --scheduler: until one worker is there
STALL_S = 600.0  # no sample finished for this long (plus 20 x the simulated seconds): stopped


def _controller_libs(chains: dict[str, Chain], folder: Path) -> dict[str, str]:
    """One compiled controller per distinct controller configuration (Chain.config_hash), kept in
    DIR/build/<hash>/ (reused by a rerun)."""
    from mrmgen.runtime.build import intact_library
    from mrmgen.runtime.ccontroller import build_c_controller

    libs = {}
    for h, chain in chains.items():
        work = folder / "build" / h[:16]
        real_folder(work.parent)
        real_folder(work)  # never built, or removed, through a link
        lib = work / f"lib{chain.name}_ctrl.so"
        if not intact_library(lib):  # missing, or torn by an interrupted build: again
            build_c_controller(chain, chain.simulation.initial_position, work_dir=work)
        libs[h] = str(lib)
    return libs


# Dask's schemes that need what mrmgen does not take: security settings, another package. An
# inproc:// address reaches a scheduler of this very process only (a cluster an API caller made).
_UNREACHABLE = {
    "tls": "needs TLS settings (certificates and keys) that mrmgen does not take",
    "wss": "needs TLS settings (certificates and keys) that mrmgen does not take",
    "inproc": "reaches a scheduler started in this same process only",
    "ucx": "needs UCX (the ucx-py package) and its settings, which mrmgen does not take",
}


def _in_this_process(address: str) -> bool:
    """An inproc://HOST/PID/N address of this process's own scheduler."""
    parts = address.split("://", 1)[-1].split("/")
    return len(parts) == 3 and parts[1] == str(os.getpid())


def _scheduler_address(scheduler: str) -> str:
    """The address with its scheme (tcp:// when none), or SchedulerError for an unknown scheme or
    one mrmgen cannot connect through (_UNREACHABLE)."""
    from distributed.comm.addressing import parse_address
    from distributed.comm.registry import backends

    try:
        scheme, _ = parse_address(scheduler)
    except ValueError as exc:
        raise SchedulerError(f"--scheduler {scheduler!r}: {exc}") from None
    if scheme not in backends:
        known = ", ".join(sorted(set(backends) - set(_UNREACHABLE)))
        raise SchedulerError(f"--scheduler {scheduler!r}: unknown scheme {scheme!r} (known: {known})")
    if scheme in _UNREACHABLE and not (scheme == "inproc" and _in_this_process(scheduler)):
        raise SchedulerError(
            f"--scheduler {scheduler!r}: the {scheme}:// scheme {_UNREACHABLE[scheme]}; give the scheduler's "
            "tcp:// address"
        )
    return scheduler if "://" in scheduler else f"{scheme}://{scheduler}"


def _probe(address: str, timeout: float) -> None:
    """Connect and ask for the scheduler's identity, each step bounded by `timeout`: a port that
    accepts and never answers, or answers garbage, is named instead of hanging or tracing back."""
    import asyncio

    from distributed.comm import connect

    async def identity() -> Any:
        comm = await asyncio.wait_for(connect(address, timeout=timeout), timeout)
        try:
            await asyncio.wait_for(comm.write({"op": "identity", "reply": True}), timeout)
            return await asyncio.wait_for(comm.read(), timeout)
        finally:
            comm.abort()

    try:
        reply = asyncio.run(identity())
    except TimeoutError:
        raise SchedulerError(f"--scheduler {address}: no answer within {timeout:g} s") from None
    except Exception as exc:  # refused, reset, or bytes that are not Dask's protocol
        raise SchedulerError(f"--scheduler {address}: not a Dask scheduler ({type(exc).__name__}: {exc})") from None
    if not (isinstance(reply, dict) and reply.get("type") == "Scheduler"):
        raise SchedulerError(f"--scheduler {address}: not a Dask scheduler (it answered {str(reply)[:80]!r})")


@contextmanager
def _main_not_reimported() -> Iterator[None]:
    """Spawned worker processes re-run the script that started them (multiprocessing imports
    `__main__` by its path or module name), which runs a campaign again in every worker unless the
    script has an `if __name__ == "__main__":` guard. The workers need nothing from the script, so
    it is hidden from multiprocessing while the local cluster lives."""
    main = sys.modules.get("__main__")
    saved = {k: main.__dict__[k] for k in ("__file__", "__spec__") if main is not None and k in main.__dict__}
    try:
        if main is not None:
            main.__dict__.pop("__file__", None)
            main.__dict__["__spec__"] = None
        yield
    finally:
        if main is not None:
            main.__dict__.update(saved)
            if "__spec__" not in saved:
                main.__dict__.pop("__spec__", None)


@contextmanager
def dask_client(scheduler: str | None, workers: int | None, processes: bool) -> Iterator[Any]:
    """A client of `scheduler` (or of a new local cluster), the current one while it is yielded:
    `wait` and `as_completed` run on the current client's event loop, and a client the caller
    holds must not be it (dask/distributed#4357: a future awaited there fails to give its result)."""
    from dask.distributed import Client, LocalCluster

    if scheduler:
        address = _scheduler_address(scheduler)
        if address.startswith("tcp://"):  # the others need their security settings to connect
            _probe(address, CONNECT_TIMEOUT_S)
        try:
            client = Client(address, timeout=f"{CONNECT_TIMEOUT_S}s")
        except Exception as exc:  # refused, timed out, or Dask's own error for what it got
            raise SchedulerError(f"--scheduler {address}: {exc}") from None
        try:
            try:
                client.wait_for_workers(1, timeout=WORKERS_TIMEOUT_S)
            except TimeoutError:
                raise SchedulerError(f"--scheduler {address}: no worker within {WORKERS_TIMEOUT_S:g} s") from None
            with client.as_current():
                yield client
        finally:
            client.close()
        return
    n = workers or os.cpu_count() or 1
    # Ctrl-C reaches the whole process group: the worker processes, started while SIGINT is
    # ignored, inherit that and leave the interrupt to this process, which stops them quietly
    main = threading.current_thread() is threading.main_thread()  # signal handlers are the main thread's
    with _main_not_reimported():
        previous = signal.signal(signal.SIGINT, signal.SIG_IGN) if processes and main else None
        try:
            cluster = LocalCluster(
                n_workers=n,
                threads_per_worker=1,
                processes=processes,
                dashboard_address=":0",  # any free port: a busy 8787 (another cluster) is no warning
                silence_logs=logging.CRITICAL,  # a worker cut off by the shutdown would log its lost heartbeat
            )
        finally:
            if previous is not None:
                signal.signal(signal.SIGINT, previous)
        try:
            client = Client(cluster)
            try:
                with client.as_current():
                    yield client
            finally:
                client.close()
        finally:
            cluster.close()  # its workers end here: no part appears after the compaction


@contextmanager
def _terminations_interrupt() -> Iterator[None]:
    """SIGTERM and SIGHUP stop the campaign as Ctrl-C does (the rest cancelled, what finished
    compacted), raising Terminated in the main thread."""
    if threading.current_thread() is not threading.main_thread():
        yield
        return

    def stop(signum: int, _frame: Any) -> None:
        raise Terminated(signum)

    saved = {s: signal.signal(s, stop) for s in (signal.SIGTERM, signal.SIGHUP)}
    try:
        yield
    finally:
        for s, handler in saved.items():
            signal.signal(s, handler)


def _check_samples(samples: Any) -> int:
    if isinstance(samples, bool) or not isinstance(samples, int):
        raise TypeError(f"samples: must be a whole number, got {samples!r}")
    if not 1 <= samples <= MAX_SAMPLES:
        raise ValueError(f"samples: must be from 1 to {MAX_SAMPLES}, got {samples}")
    return samples


def _sample_hashes(
    chain: Chain, varies: list[Vary], seed: int, samples: int, duration: float
) -> tuple[list[str], dict[str, Chain], list[float]]:
    """Every sample's controller hash, one chain per distinct hash, and the motion ramps longer
    than `duration` (their samples cannot be judged); a sample whose drawn values are not a valid
    configuration is refused here, naming the --vary options and the values."""
    hashes: list[str] = []
    distinct: dict[str, Chain] = {}
    long_ramps: list[float] = []
    for i in range(samples):
        values = draw(varies, seed, i)[1]
        try:
            c = with_overrides(chain, as_overrides(values))
        except ConfigError as exc:
            given = " ".join(f"--vary {v.text()}" for v in varies)
            drawn = ", ".join(f"{k}={v!r}" for k, v in values.items())
            raise ConfigError("--vary", exc.key, f"sample {i} draws {drawn}: {exc.problem} ({given})") from None
        h = c.config_hash()
        hashes.append(h)
        distinct.setdefault(h, c)
        if not duration >= c.human.ramp_time:
            long_ramps.append(float(c.human.ramp_time))
    return hashes, distinct, long_ramps


def _check_judged(long_ramps: list[float], samples: int, duration: float, say: Callable[[str], None]) -> None:
    """A warning before the run when some samples cannot be judged (their motion ramp is longer
    than the run): the report counts them apart (`not_judged`), never as refused."""
    if not long_ramps:
        return
    ramp = f"{min(long_ramps):g} s" + (" or more" if max(long_ramps) > min(long_ramps) else "")
    which = "no sample is" if len(long_ramps) == samples else f"{len(long_ramps)} of {samples} samples are not"
    say(
        f"warning: --duration {duration:g} s is shorter than the motion ramp (human.ramp_time, {ramp}) the criteria "
        f"need: {which} judged"
    )


def campaign(
    config: Chain | str | os.PathLike,
    out_dir: str | os.PathLike,
    samples: int,
    *,
    seed: int = 0,
    duration: float | None = None,
    vary: list[str] | tuple[str, ...] = (),
    scheduler: str | None = None,
    workers: int | None = None,
    processes: bool = True,
    progress: bool | None = None,
    plant: str = "compiled",
    echo: bool = False,
    say: Callable[[str], None] | None = None,
) -> dict[str, Any]:
    """Run (or complete) a campaign of the chain `config` in `out_dir`; returns the summary (also
    DIR/summary.json). `say` receives one line per repaired fault (default: stderr)."""
    if say is None:
        say = _stderr
    config = as_chain(config if isinstance(config, Chain) else Path(config))
    samples = _check_samples(samples)
    varies: list[Vary] = parse_varies(vary)
    duration = float(config.simulation.duration if duration is None else duration)
    too_long = simulation_steps_problem(duration, config.controller.sample_period, config.n)
    if too_long:
        raise SimulationInputError(f"--duration: {too_long}")
    if scheduler is not None:
        scheduler = _scheduler_address(scheduler)
    folder = Path(os.path.abspath(out_dir))  # the same path for workers started elsewhere
    snapshot, chain = _snapshot(config, folder)
    hashes, distinct, long_ramps = _sample_hashes(chain, varies, seed, samples, duration)  # before anything is written
    _check_judged(long_ramps, samples, duration, say)
    identity: dict[str, Any] = {
        "format": FORMAT,
        "configuration": SNAPSHOT,
        "configuration_hash": full_hash(chain),
        "vary": [v.text() for v in varies],
        "seed": int(seed),
        "duration_s": duration,
        "plant": plant,
        "mrmgen": __version__,
    }
    ident = campaign_id(identity)
    with new_unless_finished(folder), locked_folder(folder, identity, snapshot, say), _terminations_interrupt():
        snapshot = (folder / SNAPSHOT).read_text(encoding="utf-8")  # the run reads only the snapshot
        rows = scan(folder, ident, lambda i: draw(varies, seed, i), say)
        todo = [i for i in range(samples) if i not in rows]
        try:
            needed = {hashes[i] for i in todo}
            libs = _controller_libs({h: c for h, c in distinct.items() if h in needed}, folder)
            common: dict[str, Any] = {"folder": str(folder), "campaign": ident, "config_text": snapshot}
            common.update(source=str(folder / SNAPSHOT), duration=duration, plant=plant)
            tasks = [_task(i, *draw(varies, seed, i), libs[hashes[i]], common) for i in todo]
            bar = progress_bar(len(tasks), "campaign", progress, unit="sample")
            t0 = time.perf_counter()
            if tasks:
                _run(tasks, scheduler, workers, processes, bar, ident, seed, duration)
            wall = time.perf_counter() - t0
        finally:  # also after Ctrl-C, SIGTERM or a failed sample: keep what finished
            rows.update(scan(folder, ident, lambda i: draw(varies, seed, i), say, only=todo))
            df = compact(folder, rows, samples)
            remove_leftovers(folder)
        shown = {**identity, "configuration": str(Path(out_dir) / SNAPSHOT)}  # reproduce commands
        summary = report.summarize(df, varies, shown, samples, computed=len(tasks), wall_s=wall)
        report.write(folder, df, varies, summary)
    if echo:
        print(report.table(summary))
    return summary


def _snapshot(config: Chain, folder: Path) -> tuple[str, Chain]:
    """The configuration as one text (every input in it: catalogues are read once, here) and the
    chain loaded from it, which must be `config`."""
    snapshot = expanded_toml(config)
    chain = from_dict(tomllib.loads(snapshot), source=str(folder / SNAPSHOT))
    if full_hash(chain) != full_hash(config):
        raise RuntimeError("the configuration's snapshot does not load as the same chain")
    return snapshot, chain


def _task(index: int, plant_seed: int, values: dict, lib: Any, common: dict[str, Any]) -> dict[str, Any]:
    """What a worker needs to run sample `index` (`_run`): its draw, its controller library and
    what all samples share."""
    return {"index": index, "seed": plant_seed, "values": values, **common, "lib": lib}


def _stderr(line: str) -> None:
    print(f"mrmgen: campaign: {line}", file=sys.stderr)


@contextmanager
def locked_folder(folder: Path, identity: dict[str, Any], snapshot: str, say: Callable[[str], None]) -> Iterator[None]:
    """The folder checked (nothing written if it is refused), locked for the run, opened, and the
    leftovers of a killed run removed (nothing else writes in it while the lock is held)."""
    check_folder(folder, identity)
    with locked(folder):
        open_folder(folder, identity, snapshot, say)
        remove_leftovers(folder)
        yield


def _run(
    tasks: list[dict[str, Any]],
    scheduler: str | None,
    workers: int | None,
    processes: bool,
    bar: Any,  # runtime.progress.progress_bar
    ident: str,
    seed: int,
    duration: float,
) -> None:
    from dask.distributed import wait

    stall = STALL_S + 20.0 * duration
    try:
        with dask_client(scheduler, workers, processes) as client:
            keys = [f"mrmgen-sample-{ident[:12]}-{seed}-{t['index']}" for t in tasks]
            pending = set(client.map(run_sample, tasks, key=keys, pure=False))
            try:
                while pending:  # each wait is bounded: a cluster that stops answering is named
                    try:
                        done, pending = wait(pending, timeout=stall, return_when="FIRST_COMPLETED")
                    except TimeoutError:
                        raise SchedulerError(
                            f"no sample finished within {stall:g} s: the cluster stopped answering"
                        ) from None
                    for fut in done:
                        fut.result()  # re-raises a sample's own error
                        bar.update()
            except BaseException:
                client.cancel(list(pending))
                raise
    finally:
        bar.close()
