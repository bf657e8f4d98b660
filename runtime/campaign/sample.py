"""One campaign sample on a worker: the closed loop of `simulate` with the drawn keys, its row.

The row holds exactly what `mrmgen simulate` computes for the same configuration, seed,
duration and `--set` overrides (the same `run` and `metrics`, the controller compiled by the same
`build_c_controller` with the same flags), so that the printed command reproduces it.
"""

from __future__ import annotations

import math
import time
import tomllib
from pathlib import Path
from typing import Any

from mrmgen.config import from_dict, with_overrides
from mrmgen.errors import PlantError
from mrmgen.overrides import as_overrides
from mrmgen.runtime.campaign.store import BadPart, part_path, read_part, write_part

VERDICT = "verdict."  # column prefix of the per-criterion verdicts
STATUS_PREFIX = "status."  # column prefix of the status counts
MARGIN = "margin."  # column prefix of the criteria's relative margins (NaN for the status count)
WARNINGS = "warnings"  # the hazards a run shows (metrics()["warnings"]), one line each
#: False for a sample shorter than its motion ramp (human.ramp_time): its criteria were not
#: judged, and the report counts it apart instead of as refused with every criterion passed
JUDGED = "judged"


def _nan(x: Any) -> float:
    return math.nan if x is None else float(x)


def metric_columns(m: dict[str, Any]) -> dict[str, Any]:
    """simulate's metrics as flat columns: lists become key[i], None becomes NaN, the status counts
    status.<code>, the other tables key.<entry>, the warnings one text (a line each), the acceptance
    dict becomes verdict.<criterion>, margin.<criterion> (its relative margin) and `accepted`."""
    row: dict[str, Any] = {WARNINGS: "\n".join(m.get(WARNINGS, []))}
    for k, v in sorted(m.items()):
        if k in ("acceptance", "figures", WARNINGS):
            continue
        if k == "status_counts":
            row.update({STATUS_PREFIX + name: int(count) for name, count in v.items()})
        elif isinstance(v, dict):
            row.update({f"{k}.{sub}": math.nan if x is None else x for sub, x in sorted(v.items())})
        elif isinstance(v, list | tuple):
            row.update({f"{k}[{i}]": float(x) for i, x in enumerate(v)})
        elif v is None:
            row[k] = math.nan
        else:
            row[k] = v
    acc = m["acceptance"]
    row.update({VERDICT + k: bool(acc[k]) for k in sorted(acc["criteria"])})
    row.update({MARGIN + k: _nan(c["relative_margin"]) for k, c in sorted(acc["criteria"].items())})
    row["accepted"] = bool(acc["passed"])
    row[JUDGED] = bool(acc["judged"])
    return row


def run_sample(task: dict[str, Any]) -> dict[str, Any]:
    """Run sample task["index"] unless its part exists; write the part; return the row."""
    from mrmgen.runtime.ccontroller import CController
    from mrmgen.runtime.simulation.metrics import metrics
    from mrmgen.runtime.simulation.simulate import run

    folder = Path(task["folder"])
    part = part_path(folder, task["index"])
    if part.exists():  # a retried task: a sound part is kept as it is
        try:
            return read_part(part, task["campaign"], task["seed"], task["values"])
        except BadPart:
            pass
    chain = from_dict(tomllib.loads(task["config_text"]), source=task["source"])
    chain = with_overrides(chain, as_overrides(task["values"]))
    row: dict[str, Any] = {"index": int(task["index"]), "seed": int(task["seed"])}
    row.update(task["values"])
    t0, c0 = time.perf_counter(), time.process_time()
    try:
        # the module layout runs its own firmware (compiled once per configuration, bus_loop.py)
        central = chain.controller.layout == "central"
        ctrl = CController(task["lib"], chain, chain.simulation.initial_position) if central else "c"
        tr = run(chain, controller=ctrl, duration=task["duration"], seed=task["seed"], plant=task["plant"])
        row.update(metric_columns(metrics(tr)))
        row["diverged"] = False
    except PlantError as exc:  # a result, not a failure of the campaign: the row says so
        row.update({"accepted": False, JUDGED: True, "diverged": True, "error": str(exc), WARNINGS: ""})
    row["wall_s"] = time.perf_counter() - t0
    row["cpu_s"] = time.process_time() - c0  # this worker's CPU: the cost on an idle core
    write_part(folder, row, task["campaign"])
    return row
