"""The bounds of the numeric arguments of the command line and the Python API (docs/limits.md):
each grows a loop, a list or a cluster, so a mistyped value (`--budget 1000000000`) is refused
with exit status 2, naming the argument, instead of running until memory or time runs out.
Dependency-free: the CLI reads them before importing any stage."""

from __future__ import annotations

MAX_BUDGET = 10_000  # tune: gain sets (rung 0 runs each once)
MAX_PLANTS = 1_000  # tune: plant perturbations the last gain set is judged on
MAX_WORKERS = 256  # campaign, tune: local worker processes
MAX_VERIFY_SAMPLES = 100_000  # verify: random states per generated function
MAX_SEED = 2**63 - 1  # every --seed: kept in the 64-bit integer columns of the results
