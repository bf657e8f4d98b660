"""The Python API: each function is one stage of the data flow; the CLI is a thin layer over it.

Every function takes a configuration either as a loaded `Chain` or as the path of a TOML file
(then loaded and validated; a bad file raises `mrmgen.ConfigError` naming the file and key).
Arguments are checked before any work: a wrong type raises `TypeError`, a wrong value
`ValueError`, each naming the argument.
"""

from __future__ import annotations

import math
import os
import shutil
from numbers import Integral, Real
from pathlib import Path
from typing import TYPE_CHECKING, Any, Literal

from mrmgen.config import Chain, as_chain

if TYPE_CHECKING:
    from mrmgen.codegen.folder import GeneratedFolder
    from mrmgen.derivation.symbolic import SymbolicModel
    from mrmgen.runtime.validation.target import TargetReport
    from mrmgen.runtime.validation.verify import VerifyReport

Precision = Literal["double", "float"]


# ----------------------------------------------------------------------------- argument checks


def _config(config: Any) -> Chain:
    if not isinstance(config, (Chain, str, os.PathLike)):
        raise TypeError(f"config: must be a Chain or the path of a configuration file, got {config!r}")
    return as_chain(config if isinstance(config, Chain) else Path(config))


def _path(value: Any, arg: str) -> Path:
    if not isinstance(value, (str, os.PathLike)) or str(value) == "":
        raise TypeError(f"{arg}: must be a path (str or os.PathLike), got {value!r}")
    return Path(value)


def _optional_path(value: Any, arg: str) -> Path | None:
    return None if value is None else _path(value, arg)


def _choice(value: Any, arg: str, choices: tuple[str, ...]) -> str:
    if not isinstance(value, str) or value not in choices:
        raise ValueError(f"{arg}: must be one of {', '.join(map(repr, choices))}, got {value!r}")
    return value


def _whole(value: Any, arg: str, minimum: int, optional: bool = False) -> int | None:
    if value is None and optional:
        return None
    if isinstance(value, bool) or not isinstance(value, Integral):
        raise TypeError(f"{arg}: must be a whole number, got {value!r}")
    if value < minimum:
        raise ValueError(f"{arg}: must be >= {minimum}, got {value}")
    return int(value)


def _seconds(value: Any, arg: str) -> float | None:
    if value is None:
        return None
    if isinstance(value, bool) or not isinstance(value, Real):
        raise TypeError(f"{arg}: must be a number of seconds, got {value!r}")
    if not (math.isfinite(value) and value > 0):
        raise ValueError(f"{arg}: must be a finite number of seconds > 0, got {value!r}")
    return float(value)


def _flag(value: Any, arg: str) -> bool:
    if not isinstance(value, bool):
        raise TypeError(f"{arg}: must be True or False, got {value!r}")
    return value


def _compiler(cc: Any) -> str | None:
    """None (the default host compiler) or a compiler that exists: a missing one is named as such,
    not as a Debian package to install."""
    if cc is None:
        return None
    if not isinstance(cc, str) or not cc.strip():
        raise TypeError(f"cc: must be the name or path of a C compiler, got {cc!r}")
    if shutil.which(cc) is None:
        raise ValueError(f"cc: compiler {cc!r} not found (not an executable on PATH nor a path to one)")
    return cc


def _link(value: Any, arg: str) -> str:
    if not isinstance(value, str) or not value:
        raise TypeError(f"{arg}: must be the name of a URDF link (a non-empty str), got {value!r}")
    return value


def _overrides(value: Any) -> dict | None:
    if value is None:
        return None
    if not isinstance(value, dict):
        raise TypeError(f"overrides: must be a dict of sections, e.g. {{'plant': {{...}}}}, got {value!r}")
    for section, keys in value.items():
        if not isinstance(section, str):
            raise TypeError(f"overrides: section names must be str, got {section!r}")
        if not isinstance(keys, dict) or not all(isinstance(k, str) for k in keys):
            raise TypeError(f"overrides[{section!r}]: must be a dict of key: value, got {keys!r}")
    return value


def _controller(value: Any) -> Any:
    if isinstance(value, str):
        return _choice(value, "controller", ("c", "python"))
    if not (hasattr(value, "step") and hasattr(value, "reset")):
        raise TypeError(f"controller: must be 'c', 'python' or a controller object (step, reset), got {value!r}")
    return value


# ----------------------------------------------------------------------------- the stages


def derive(config: Chain | str | Path) -> SymbolicModel:
    """Derive the SymPy model of a chain: one straight-line program per generated function
    (`model.programs["idc"]`, ...), plus A, B (eq. 2), C_i and T_i (eq. 10) for inspection."""
    from mrmgen.derivation.symbolic import derive_model

    return derive_model(_config(config))


def generate(config: Chain | str | Path, out_dir: str | Path, precision: Precision = "double") -> GeneratedFolder:
    """Write the generated folder (model C, controller C, build files, target program,
    manifest) into `out_dir`, which must be new or generated before; nothing is half-written."""
    from mrmgen.codegen.folder import generate_folder

    chain, out = _config(config), _path(out_dir, "out_dir")
    return generate_folder(chain, out, precision=_choice(precision, "precision", ("double", "float")))


def build(out_dir: str | Path, target: Literal["host", "cortex-m4"] = "host", cc: str | None = None) -> Path:
    """Compile a generated folder with its Makefile (warnings as errors); returns lib<name>.a.
    Raises `mrmgen.runtime.build.BuildError` naming the Debian package of a missing toolchain."""
    from mrmgen.runtime.build import build_folder

    folder = _path(out_dir, "out_dir")
    target = _choice(target, "target", ("host", "cortex-m4"))  # type: ignore[assignment]
    return build_folder(folder, target=target, cc=_compiler(cc))


def verify(
    config: Chain | str | Path,
    out_dir: str | Path | None = None,
    samples: int = 200,
    seed: int = 0,
    precision: Precision = "double",
    cc: str | None = None,
) -> VerifyReport:
    """Generate, compile with the system compiler, load with casadi.external, and compare every
    generated function with the NumPy reference; `report.ok`, `report.table()`. `precision`:
    "float" checks the single-precision build on the host (docs/validation.md)."""
    from mrmgen.runtime.validation.verify import verify_chain

    chain, out = _config(config), _optional_path(out_dir, "out_dir")
    samples, seed = _whole(samples, "samples", 1), _whole(seed, "seed", 0)  # type: ignore[assignment]
    precision = _choice(precision, "precision", ("double", "float"))  # type: ignore[assignment]
    return verify_chain(chain, out_dir=out, samples=samples, seed=seed, cc=_compiler(cc), precision=precision)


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

    chain, out = _config(config), _optional_path(out_dir, "out_dir")
    controller, duration = _controller(controller), _seconds(duration, "duration")
    seed, progress = _whole(seed, "seed", 0, optional=True), _flag(progress, "progress")
    if "overrides" in options:
        options["overrides"] = _overrides(options["overrides"])
    for switch in ("adaptation", "intention", "figures"):
        if switch in options:
            _flag(options[switch], switch)
    if "precision" in options:
        _choice(options["precision"], "precision", ("double", "float"))
    return run(chain, out, controller=controller, duration=duration, seed=seed, progress=progress, **options)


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
    config: Chain | str | Path,
    precision: Precision = "double",
    work_dir: str | Path | None = None,
    clock_hz: float | None = None,
) -> TargetReport:
    """Build the generated target program for Cortex-M4, run it on QEMU mps2-an386, compare
    with the reference; the report also holds footprint and instructions per step, and in
    `warnings` whether a step exceeds T_s at `clock_hz` (default 168 MHz, docs/safety.md)."""
    from mrmgen.hazards import DEFAULT_CLOCK_HZ
    from mrmgen.runtime.validation.target import target_test as run

    chain, work = _config(config), _optional_path(work_dir, "work_dir")
    return run(
        chain,
        precision=_choice(precision, "precision", ("double", "float")),
        work_dir=work,
        clock_hz=DEFAULT_CLOCK_HZ if clock_hz is None else clock_hz,
    )


def assemble(config: Chain | str | Path) -> str:
    """The per-joint configuration TOML of a configuration (typically a module `[assembly]`,
    docs/modules.md): what the assembly became, loadable, giving the same Chain."""
    from mrmgen.modules.expanded import expanded_toml

    return expanded_toml(config)


def import_urdf(urdf: str | Path, base_link: str, tip_link: str, **options: Any) -> str:
    """TOML configuration text for the chain between two links of a URDF. `options`:
    `tool_xyz`, `rotor_inertia`, `gear_ratio`, `friction`, `urdf_dynamics`, `name`
    (see mrmgen.urdf.urdf_config_dict)."""
    from mrmgen.urdf import import_urdf as run

    path = _path(urdf, "urdf")
    return run(path, _link(base_link, "base_link"), _link(tip_link, "tip_link"), **options)
