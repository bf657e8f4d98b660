"""The Python API: each function is one stage of the data flow; the CLI is a thin layer over it.

Every function takes a configuration either as a loaded `Chain` or as the path of a TOML file
(then loaded and validated; a bad file raises `mrmgen.ConfigError` naming the file and key).
"""

from __future__ import annotations

from pathlib import Path
from typing import TYPE_CHECKING, Any, Literal

from mrmgen.config import Chain, as_chain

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
    config: Chain | str | Path, out_dir: str | Path | None = None, samples: int = 200, seed: int = 0
) -> VerifyReport:
    """Generate, compile with the system compiler, load with casadi.external, and compare every
    generated function with the NumPy reference; `report.ok`, `report.table()`."""
    from mrmgen.runtime.validation.verify import verify_chain

    return verify_chain(as_chain(config), out_dir=Path(out_dir) if out_dir else None, samples=samples, seed=seed)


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


def campaign(
    config: Chain | str | Path,
    out_dir: str | Path,
    samples: int,
    *,
    seed: int = 0,
    duration: float | None = None,
    vary: list[str] | tuple[str, ...] = (),
    scheduler: str | None = None,
    **options: Any,
) -> dict:
    """Run `samples` seeded closed loops with the `vary` keys drawn ("plant.coulomb_error=-0.5:0.5",
    "plant.interaction_path=link,motor") on Dask (a local cluster, or `scheduler`); writes
    DIR/results.parquet and DIR/summary.json and returns the summary. A rerun completes a
    campaign. `options`: `workers`, `processes`, `progress`, `plant`."""
    from mrmgen.runtime.campaign.runner import campaign as run

    return run(
        as_chain(config), out_dir, samples, seed=seed, duration=duration, vary=vary, scheduler=scheduler, **options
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
