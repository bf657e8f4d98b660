"""The Python API: each function is one stage of the data flow; the CLI is a thin layer over it.

Every function takes a configuration either as a loaded `Chain` or as the path of a TOML file
(then loaded and validated; a bad file raises `mrmgen.ConfigError` naming the file and key).
"""

from __future__ import annotations

import time
from collections.abc import Callable
from dataclasses import dataclass
from pathlib import Path
from typing import TYPE_CHECKING, Any, Literal

from mrmgen.config import Chain, ConfigError, as_chain

if TYPE_CHECKING:
    from mrmgen.codegen.folder import GeneratedFolder
    from mrmgen.derivation.symbolic import SymbolicModel
    from mrmgen.runtime.validation.target import TargetReport
    from mrmgen.runtime.validation.verify import VerifyReport

Precision = Literal["double", "float"]


def derive(config: Chain | str | Path) -> SymbolicModel:
    """Derive the SymPy model of a chain: one straight-line program per generated function
    (`model.programs["idc"]`, ...), plus A, B (eq. 2), C_i and T_i (eq. 10) for inspection."""
    from mrmgen.derivation.symbolic import derive_model

    return derive_model(as_chain(config))


def generate(config: Chain | str | Path, out_dir: str | Path, precision: Precision = "double") -> GeneratedFolder:
    """Write the generated folder (model C, controller C, build files, target program,
    manifest) into `out_dir`, which must be new or generated before; nothing is half-written."""
    from mrmgen.codegen.folder import generate_folder

    return generate_folder(as_chain(config), Path(out_dir), precision=precision)


def build(out_dir: str | Path, target: Literal["host", "cortex-m4"] = "host", cc: str | None = None) -> Path:
    """Compile a generated folder with its Makefile (warnings as errors); returns lib<name>.a.
    Raises `mrmgen.runtime.build.BuildError` naming the Debian package of a missing toolchain."""
    from mrmgen.runtime.build import build_folder

    return build_folder(Path(out_dir), target=target, cc=cc)


def verify(
    source: Chain | str | Path,
    out_dir: str | Path | None = None,
    samples: int = 200,
    seed: int = 0,
    *,
    config: Chain | str | Path | None = None,
    cc: str | None = None,
) -> VerifyReport:
    """Compile the generated model with the system compiler, load it with casadi.external, and
    compare every generated function with the NumPy reference; `report.ok`, `report.table()`.
    `source`: a configuration (generated first, into `out_dir` if given) or an existing generated
    folder, then with `config`, the configuration it was generated from (checked by its hash)."""
    from mrmgen.runtime.validation.verify import verify_chain, verify_folder

    if not isinstance(source, Chain) and Path(source).is_dir():
        if config is None:
            raise ConfigError(str(source), "config", "a generated folder is verified against its configuration")
        return verify_folder(as_chain(config), Path(source), samples=samples, seed=seed, cc=cc)
    return verify_chain(as_chain(source), out_dir=Path(out_dir) if out_dir else None, samples=samples, seed=seed, cc=cc)


def simulate(
    config: Chain | str | Path,
    out_dir: str | Path | None = None,
    controller: Literal["c", "python"] = "c",
    duration: float | None = None,
    seed: int | None = None,
    progress: bool = False,
    **options: Any,
) -> dict:
    """Closed loop of MODEL.md 7-8 (true plant, simulated human, the controller); returns the
    metrics, and with `out_dir` writes metrics.json and the figures. `options`: `adaptation`,
    `intention` (switches), `overrides` ({"plant": {...}}), `figures`, `precision`."""
    from mrmgen.runtime.simulation.simulate import simulate as run

    return run(
        as_chain(config), out_dir, controller=controller, duration=duration, seed=seed, progress=progress, **options
    )


def target_test(
    config: Chain | str | Path, precision: Precision = "double", work_dir: str | Path | None = None
) -> TargetReport:
    """Build the generated target program for Cortex-M4, run it on QEMU mps2-an386, compare
    with the reference; the report also holds footprint and instructions per step."""
    from mrmgen.runtime.validation.target import target_test as run

    return run(as_chain(config), precision=precision, work_dir=Path(work_dir) if work_dir else None)


def import_urdf(urdf: str | Path, base_link: str, tip_link: str, **options: Any) -> str:
    """TOML configuration text for the chain between two links of a URDF. `options`:
    `tool_xyz`, `rotor_inertia`, `gear_ratio`, `friction`, `urdf_dynamics`, `name`
    (see mrmgen.urdf.urdf_config_dict)."""
    from mrmgen.urdf import import_urdf as run

    return run(urdf, base_link, tip_link, **options)


@dataclass
class RunResult:
    """What `run` made: the generated folder, its library, the verification, the metrics (None
    when the verification found a mismatch: the simulation is not run then)."""

    folder: GeneratedFolder
    library: Path
    report: VerifyReport
    metrics: dict | None

    @property
    def ok(self) -> bool:
        return self.report.ok


def run(
    config: Chain | str | Path,
    out_dir: str | Path,
    precision: Precision = "double",
    duration: float | None = None,
    cc: str | None = None,
    progress: bool = False,
    log: Callable[[str], None] = lambda line: None,
) -> RunResult:
    """The main job on one configuration: derive, generate (`out_dir/generated`), build, verify
    (`out_dir/verify`) and, if the verification passed, simulate (`out_dir/simulation`) with the
    generated C controller. `log` receives one line per stage."""
    from mrmgen.codegen.folder import generate_folder
    from mrmgen.derivation import arithmetic_operations, derive_model, model_functions
    from mrmgen.runtime.build import build_folder
    from mrmgen.runtime.ccontroller import build_c_controller, folder_controller
    from mrmgen.runtime.simulation.simulate import simulate as simulate_chain
    from mrmgen.runtime.validation.verify import verify_chain

    chain = as_chain(config)
    out = Path(out_dir)
    t0 = time.perf_counter()
    mf = model_functions(derive_model(chain))
    log(
        f"[1/5] derive    {chain.name}: {chain.n} joints, IDC {arithmetic_operations(mf['idc'])} operations "
        f"({time.perf_counter() - t0:.2f} s)"
    )
    folder = generate_folder(chain, out / "generated", precision=precision, mf=mf)
    log(f"[2/5] generate  {len(folder.files)} files in {folder.path} ({precision})")
    lib = build_folder(folder.path, target="host", cc=cc)
    log(f"[3/5] build     {lib} (strict warnings as errors)")
    report = verify_chain(chain, out_dir=out / "verify", cc=cc, mf=mf)
    log("[4/5] verify    generated C against the NumPy reference:")
    log("      " + report.table().replace("\n", "\n      "))
    if not report.ok:
        return RunResult(folder, lib, report, None)
    duration = duration if duration is not None else chain.simulation.duration
    log(f"[5/5] simulate  {duration:g} s closed loop with the generated C controller")
    q0 = chain.simulation.initial_position
    if precision == "double":  # the controller of [2/5]: simulate would generate the same
        ctrl = folder_controller(folder.path, chain, q0, cc=cc)
    else:  # the simulation runs the double controller
        ctrl = build_c_controller(chain, q0, cc=cc)
    m = simulate_chain(chain, out / "simulation", controller=ctrl, duration=duration, progress=progress)
    return RunResult(folder, lib, report, m)
