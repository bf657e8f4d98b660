"""`mrmgen campaign`: draw the samples, compile each distinct controller once, run the missing
samples on Dask distributed (a LocalCluster of one process per core, or the scheduler named by
`scheduler`: the same code path), compact the parts and write the report.

Workers need the campaign folder on a shared file system (they write the parts and load the
compiled controllers from DIR/build/).
"""

from __future__ import annotations

import logging
import os
import time
from pathlib import Path
from typing import Any

from mrmgen.config import Chain, as_chain, with_overrides
from mrmgen.overrides import as_overrides
from mrmgen.runtime.campaign import report
from mrmgen.runtime.campaign.sample import run_sample
from mrmgen.runtime.campaign.spec import Vary, draw, parse_vary
from mrmgen.runtime.campaign.store import FORMAT, compact, finished, full_hash, open_folder
from mrmgen.runtime.progress import progress_bar
from mrmgen.version import __version__


def _controller_libs(chains: dict[str, Chain], folder: Path) -> dict[str, str]:
    """One compiled controller per distinct controller configuration (Chain.config_hash), kept in
    DIR/build/<hash>/ (reused by a rerun)."""
    from mrmgen.runtime.ccontroller import build_c_controller

    libs = {}
    for h, chain in chains.items():
        work = folder / "build" / h[:16]
        lib = work / f"lib{chain.name}_ctrl.so"
        if not lib.exists():
            build_c_controller(chain, chain.simulation.initial_position, work_dir=work)
        libs[h] = str(lib)
    return libs


def _client(scheduler: str | None, workers: int | None, processes: bool):
    from dask.distributed import Client, LocalCluster

    if scheduler:
        return Client(scheduler, timeout="30s"), None
    import signal
    import threading

    n = workers or os.cpu_count() or 1
    # Ctrl-C reaches the whole process group: the worker processes, started while SIGINT is
    # ignored, inherit that and leave the interrupt to this process, which stops them quietly
    main = threading.current_thread() is threading.main_thread()  # signal handlers are the main thread's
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
    return Client(cluster), cluster


def campaign(
    config,
    out_dir,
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
) -> dict[str, Any]:
    """Run (or complete) a campaign in `out_dir`; returns the summary (also DIR/summary.json)."""
    chain = as_chain(config)
    source = Path(chain.source)
    config_text = source.read_text(encoding="utf-8")
    varies: list[Vary] = [parse_vary(v) for v in vary]
    duration = float(chain.simulation.duration if duration is None else duration)
    for v in varies:  # every bound and value is a valid configuration before anything is written
        for value in (v.low, v.high) if v.is_range else v.values:
            with_overrides(chain, as_overrides({v.key: value}))
    folder = Path(out_dir)
    identity: dict[str, Any] = {
        "format": FORMAT,
        "configuration": chain.source,
        "configuration_hash": full_hash(chain),
        "vary": [v.text() for v in varies],
        "seed": int(seed),
        "duration_s": duration,
        "plant": plant,
        "mrmgen": __version__,
    }
    open_folder(folder, identity)

    done = finished(folder)
    draws = {i: draw(varies, seed, i) for i in range(samples)}
    todo = [i for i in range(samples) if i not in done]
    chains = {i: with_overrides(chain, as_overrides(draws[i][1])) for i in todo}
    distinct = {c.config_hash(): c for c in chains.values()}
    libs = _controller_libs(distinct, folder)
    tasks = [
        {
            "index": i,
            "seed": draws[i][0],
            "values": draws[i][1],
            "folder": str(folder.resolve()),
            "config_text": config_text,
            "source": chain.source,
            "duration": duration,
            "plant": plant,
            "lib": libs[chains[i].config_hash()],
        }
        for i in todo
    ]
    bar = progress_bar(len(tasks), "campaign", progress, unit="sample")
    t0 = time.perf_counter()
    if tasks:
        from dask.distributed import as_completed

        client, cluster = _client(scheduler, workers, processes)
        stopped = False
        try:
            keys = [f"mrmgen-sample-{identity['configuration_hash'][:12]}-{seed}-{t['index']}" for t in tasks]
            futures = client.map(run_sample, tasks, key=keys, pure=False)
            try:
                for fut in as_completed(futures):
                    fut.result()  # re-raises a sample's own error
                    bar.update()
            except BaseException:  # Ctrl-C or a failed sample: stop the rest, keep what finished
                client.cancel(futures)
                stopped = True
                raise
        finally:
            bar.close()
            client.close()
            if cluster is not None:
                cluster.close()  # its workers end here: no part appears after the compaction
            if stopped:
                compact(folder, samples)
    wall = time.perf_counter() - t0
    df = compact(folder, samples)
    summary = report.summarize(df, varies, identity, samples, computed=len(tasks), wall_s=wall)
    report.write(folder, df, varies, summary)
    if echo:
        print(report.table(summary))
    return summary
