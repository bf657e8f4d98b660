"""Generated C against the NumPy reference: compile, load with casadi.external, compare.

This module imports nothing of `mrmgen.derivation`: what it checks arrives as compiled C, what it
checks against is `reference.ReferenceModel`.
"""

from __future__ import annotations

import json
import tempfile
from dataclasses import dataclass, field
from pathlib import Path

import casadi as ca
import numpy as np

from mrmgen.config import Chain
from mrmgen.errors import NotGeneratedError
from mrmgen.runtime.build import compile_shared
from mrmgen.runtime.reference import ReferenceModel
from mrmgen.stimuli import random_inputs
from mrmgen.toolchain import strict

TOLERANCE = 1e-10  # relative, per sample, against the size of the reference output

# Generated function -> how the reference computes the same thing from the same inputs.
CHECKS = {
    "idc": lambda ref, a: ref.idc(a["q"], a["qd"], a["qdd"]),
    "friction": lambda ref, a: ref.friction(a["q"], a["qd"]),
    "friction_regressor": lambda ref, a: ref.friction_regressor(a["qd"]),
    "subsystem": lambda ref, a: ref.subsystem(a["q"], a["qd"], a["tau"], a["tau_c"], a["tau_jf"]),
    "fk": lambda ref, a: ref.fk(a["q"]),
    "jacobian": lambda ref, a: ref.jacobian(a["q"]),
    "known_dynamics": lambda ref, a: ref.known_dynamics(a["qd"], a["tau_c"]),
    "kinematics": lambda ref, a: (ref.fk(a["q"]), ref.jacobian(a["q"])),
}


@dataclass
class Row:
    function: str
    samples: int
    max_rel_error: float
    tolerance: float

    @property
    def ok(self) -> bool:
        return bool(self.max_rel_error <= self.tolerance)


@dataclass
class VerifyReport:
    robot: str
    library: Path
    rows: list[Row] = field(default_factory=list)

    @property
    def ok(self) -> bool:
        return all(r.ok for r in self.rows)

    def table(self) -> str:
        return rows_table(self.rows, "function", prefix=self.robot + "_")


def rows_table(rows: list[Row], heading: str, prefix: str = "") -> str:
    """The comparison table that verify and target-test print."""
    lines = [f"{heading:<34} {'samples':>7} {'max rel. error':>15} {'tolerance':>10}  result", "-" * 78]
    for r in rows:
        lines.append(
            f"{prefix + r.function:<34} {r.samples:>7} {r.max_rel_error:>15.3e} "
            f"{r.tolerance:>10.0e}  {'ok' if r.ok else 'MISMATCH'}"
        )
    return "\n".join(lines)


def relative_error(got: np.ndarray, want: np.ndarray) -> float:
    scale = float(np.max(np.abs(want)))
    diff = float(np.max(np.abs(got - want)))
    if scale == 0.0:
        return 0.0 if diff == 0.0 else float("inf")
    return diff / scale


def compare_library(
    chain: Chain, library: Path, samples: int = 200, seed: int = 0, tolerance: float = TOLERANCE
) -> VerifyReport:
    """Load every generated function from `library` and compare it with the reference."""
    ref = ReferenceModel(chain)
    rng = np.random.default_rng(seed)
    inputs = [random_inputs(chain.n, rng) for _ in range(samples)]
    report = VerifyReport(chain.name, Path(library))
    for short, want_fn in CHECKS.items():
        f = ca.external(f"{chain.name}_{short}", str(library))
        worst = 0.0
        for a in inputs:
            got = f(*[a[f.name_in(i)] for i in range(f.n_in())])
            got = [got] if f.n_out() == 1 else list(got)
            want = want_fn(ref, a)
            want = [want] if f.n_out() == 1 else list(want)
            for g, w in zip(got, want):
                w = np.asarray(w, dtype=float)
                worst = max(worst, relative_error(np.array(g, dtype=float).reshape(w.shape), w))
        report.rows.append(Row(short, samples, worst, tolerance))
    return report


def verify_chain(
    chain: Chain, out_dir: Path | None = None, samples: int = 200, seed: int = 0, cc: str | None = None, mf=None
) -> VerifyReport:
    """Generate (double), compile the model with the system compiler, compare with the reference.
    `mf`: the chain's model functions if the caller has them already."""
    with tempfile.TemporaryDirectory() as tmp:
        folder = Path(out_dir) if out_dir is not None else Path(tmp) / chain.name
        lib = model_library(
            chain, folder, Path(tmp) / f"lib{chain.name}_model.so", cc=cc, cflags=strict("double"), mf=mf
        )
        return compare_library(chain, lib, samples=samples, seed=seed)


def verify_folder(chain: Chain, folder: Path, samples: int = 200, seed: int = 0, cc: str | None = None) -> VerifyReport:
    """Compile the model of an existing generated folder (generated from `chain`, double) and
    compare it with the reference; a folder of another configuration is refused."""
    folder = Path(folder)
    check_generated_from(chain, folder)
    with tempfile.TemporaryDirectory() as tmp:
        lib = compile_shared(
            folder,
            Path(tmp) / f"lib{chain.name}_model.so",
            cc=cc,
            cflags=[*strict("double"), "-O2"],
            sources=[f"{chain.name}_model.c"],
        )
        return compare_library(chain, lib, samples=samples, seed=seed)


def check_generated_from(chain: Chain, folder: Path) -> None:
    """`folder` holds the double-precision generation of `chain` (its manifest says so)."""
    try:
        manifest = json.loads((folder / "manifest.json").read_text())
        robot, digest, precision = manifest["robot"], manifest["config_sha256"], manifest["precision"]
    except (OSError, ValueError, KeyError, TypeError):
        raise NotGeneratedError(f"{folder}: not a generated folder (no readable manifest.json)") from None
    if robot != chain.name or digest != chain.config_hash():
        raise NotGeneratedError(
            f"{folder}: generated from another configuration (robot {robot!r}) than {chain.source} "
            f"(robot {chain.name!r}); generate it again or name its configuration"
        )
    if precision != "double":
        raise NotGeneratedError(f"{folder}: generated in {precision}; verify compares the double generation")


def model_library(chain: Chain, folder: Path, lib: Path, cc: str | None = None, cflags=(), mf=None) -> Path:
    """Generate `chain` (double) into `folder` and compile its `<name>_model.c` into the shared
    library `lib`, which casadi.external loads."""
    from mrmgen.codegen.folder import generate_folder  # generation is a stage before this one

    generate_folder(chain, folder, precision="double", mf=mf)
    return compile_shared(folder, lib, cc=cc, cflags=[*cflags, "-O2"], sources=[f"{chain.name}_model.c"])
