"""One closed loop of the search on a Dask worker: compile the candidate's controller once
(shared by its plants), then the campaign's sample run (`campaign.sample.run_sample`)."""

from __future__ import annotations

import os
import shutil
import tempfile
import tomllib
from pathlib import Path
from typing import Any

from mrmgen.config import from_dict, with_overrides
from mrmgen.overrides import as_overrides
from mrmgen.runtime.build import intact_library
from mrmgen.runtime.campaign.sample import run_sample


def ensure_controller(task: dict[str, Any]) -> None:
    """Compile the controller of the task's gains into task["lib"] unless it is there: built in a
    private folder beside and published by renaming the whole folder, the library together with
    its recorded SHA-256 (which load_shared checks), so that a reader never loads half a library
    and two workers building the same gain set never mix their files."""
    lib = Path(task["lib"])
    if intact_library(lib):
        return
    from mrmgen.runtime.ccontroller import build_c_controller

    chain = from_dict(tomllib.loads(task["config_text"]), source=task["source"])
    chain = with_overrides(chain, as_overrides(task["values"]))
    lib.parent.parent.mkdir(parents=True, exist_ok=True)
    tmp = Path(tempfile.mkdtemp(prefix=".build-", dir=lib.parent.parent))
    try:
        build_c_controller(chain, chain.simulation.initial_position, work_dir=tmp)
        try:
            os.rename(tmp, lib.parent)
        except OSError:
            if not intact_library(lib):  # not another worker's finished build: a real failure
                raise
    finally:
        shutil.rmtree(tmp, ignore_errors=True)


def _cpu() -> float:
    t = os.times()  # this worker's CPU and that of the compilers it waited for
    return t.user + t.system + t.children_user + t.children_system


def evaluate(task: dict[str, Any]) -> dict[str, Any]:
    """The row of one (gain set, plant): simulate's metrics, margins and verdicts, and
    `build_cpu_s`, the CPU seconds spent compiling its controller here (0 when it was there)."""
    c0 = _cpu()
    ensure_controller(task)
    build = _cpu() - c0
    return {**run_sample(task), "build_cpu_s": build}
