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
import time
from collections.abc import Callable
from dataclasses import dataclass
from numbers import Integral, Real
from pathlib import Path
from typing import TYPE_CHECKING, Any, Literal

from mrmgen.config import Chain, ConfigError, as_chain
from mrmgen.limits import MAX_BUDGET, MAX_PLANTS, MAX_SEED, MAX_VERIFY_SAMPLES, MAX_WORKERS
from mrmgen.targets import DEFAULT_TARGET

if TYPE_CHECKING:
    from mrmgen.codegen.folder import GeneratedFolder
    from mrmgen.derivation.symbolic import SymbolicModel
    from mrmgen.design import ControllerDesign
    from mrmgen.runtime.identification.estimate import Identification
    from mrmgen.runtime.tuning.search import TuneResult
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


def _whole(value: Any, arg: str, minimum: int, optional: bool = False, maximum: int | None = None) -> int | None:
    """`value` as an int >= minimum and <= maximum (mrmgen.limits, docs/limits.md)."""
    if value is None and optional:
        return None
    if isinstance(value, bool) or not isinstance(value, Integral):
        raise TypeError(f"{arg}: must be a whole number, got {value!r}")
    if value < minimum:
        raise ValueError(f"{arg}: must be >= {minimum}, got {value}")
    if maximum is not None and value > maximum:
        raise ValueError(f"{arg}: must be at most {maximum} (docs/limits.md), got {value}")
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
        from mrmgen.errors import CompilerNotFoundError

        raise CompilerNotFoundError(f"cc: {cc} not found (not an executable on PATH nor a path to one)")
    return cc


def _parts(value: Any) -> tuple[str, ...]:
    """`without`: a list of the parts of the law (mrmgen.status.PARTS), each named once."""
    from mrmgen.status import PARTS

    if isinstance(value, str) or not isinstance(value, (list, tuple)) or not all(isinstance(p, str) for p in value):
        raise TypeError(f"without: must be a list of part names ({', '.join(PARTS)}), got {value!r}")
    for p in value:
        _choice(p, "without", tuple(PARTS))
    return tuple(sorted(set(value)))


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
        return _choice(value, "controller", ("c", "python", "target"))
    if not (hasattr(value, "step") and hasattr(value, "reset")):
        raise TypeError(
            f"controller: must be 'c', 'python', 'target' or a controller object (step, reset), got {value!r}"
        )
    return value


# ----------------------------------------------------------------------------- the stages


def design(config: Chain | str | Path, overrides: dict | None = None, *, search: bool = True) -> ControllerDesign:
    """The design stage (docs/design.md): every gain the configuration leaves out chosen (by the
    rule, then by the search with the predicted loop where the rule falls short), with its source
    and reason, the feasibility on the experiment's path and the predicted stability. `overrides`
    as simulate takes them ({"controller": {"k_g1": 2.0}}). Nothing is refused here: see
    `ControllerDesign.refusal()`."""
    from mrmgen.config import with_overrides
    from mrmgen.design import design as run
    from mrmgen.runtime.design_cache import cached_design

    chain = with_overrides(_config(config), _overrides(overrides))
    return cached_design(chain) if _flag(search, "search") else run(chain, search=False)


def _check_duration(chain: Chain, duration: float | None, label: str) -> None:
    """A `duration` too long to simulate at the chain's T_s, refused as bad input."""
    if duration is None:
        return
    from mrmgen.errors import SimulationInputError
    from mrmgen.soundness import simulation_steps_problem

    too_long = simulation_steps_problem(duration, chain.controller.sample_period, chain.n)
    if too_long:
        raise SimulationInputError(f"{label}: {too_long}")


def _designed(chain: Chain, allow_unstable: bool) -> Chain:
    """The designed chain of `chain`, or `DesignRefused` naming why: an arm that cannot hold
    itself, or gains predicted unstable unless `allow_unstable`."""
    from mrmgen.errors import DesignRefused
    from mrmgen.runtime.design_cache import cached_design

    if chain.designed:
        return chain
    d = cached_design(chain)  # a rerun reads the design back instead of making it again
    why = d.refusal(allow_unstable=_flag(allow_unstable, "allow_unstable"))
    if why is not None:
        raise DesignRefused(f"{chain.source}: {why}")
    return d.designed


def derive(config: Chain | str | Path) -> SymbolicModel:
    """Derive the SymPy model of a chain: one straight-line program per generated function
    (`model.programs["idc"]`, ...), plus A, B (eq. 2), C_i and T_i (eq. 10) for inspection."""
    from mrmgen.derivation.symbolic import derive_model

    return derive_model(_config(config))


def generate(
    config: Chain | str | Path,
    out_dir: str | Path,
    precision: Precision = "double",
    *,
    target: str | None = None,
    allow_unstable: bool = False,
) -> GeneratedFolder:
    """Write the generated folder (model C, controller C, build files, target program,
    manifest) into `out_dir`, which must be new or generated before; nothing is half-written.
    `target`: whose test programs target/ holds (mrmgen.targets.TARGETS; default cortex-m4).
    The design stage runs first: `mrmgen.errors.DesignRefused` for an arm that cannot hold
    itself, or gains predicted unstable unless `allow_unstable` (docs/design.md)."""
    from mrmgen.codegen.folder import generate_folder
    from mrmgen.targets import TARGETS

    chain, out = _config(config), _path(out_dir, "out_dir")
    chain = _designed(chain, allow_unstable)
    precision = _choice(precision, "precision", ("double", "float"))  # type: ignore[assignment]
    name = DEFAULT_TARGET if target is None else _choice(target, "target", tuple(TARGETS))
    return generate_folder(chain, out, precision=precision, target_name=name)


def build(out_dir: str | Path, target: str = "host", cc: str | None = None) -> Path:
    """Compile a generated folder with its Makefile (warnings as errors) for the host or one of
    mrmgen.targets.TARGETS; returns lib<name>.a. Raises `mrmgen.runtime.build.BuildError`
    naming the Debian package of a missing toolchain."""
    from mrmgen.runtime.build import build_folder
    from mrmgen.targets import TARGETS

    folder = _path(out_dir, "out_dir")
    target = _choice(target, "target", ("host", *TARGETS))
    return build_folder(folder, target=target, cc=_compiler(cc))


def verify(
    source: Chain | str | Path,
    out_dir: str | Path | None = None,
    samples: int = 200,
    seed: int = 0,
    precision: Precision = "double",
    cc: str | None = None,
    *,
    config: Chain | str | Path | None = None,
) -> VerifyReport:
    """Compile the generated model (`cc`, else $CC, else clang when installed, else the system
    compiler: `runtime.build.check_compiler`), load it with casadi.external, and
    compare every generated function with the NumPy reference; `report.ok`, `report.table()`.
    `source`: a configuration (generated first, into `out_dir` if given) or an existing generated
    folder, then with `config`, the configuration it was generated from (checked by its hash).
    `precision`: "float" checks the single-precision build on the host (docs/validation.md)."""
    from mrmgen.runtime.validation.verify import verify_chain, verify_folder

    samples = _whole(samples, "samples", 1, maximum=MAX_VERIFY_SAMPLES)  # type: ignore[assignment]
    seed = _whole(seed, "seed", 0, maximum=MAX_SEED)  # type: ignore[assignment]
    precision = _choice(precision, "precision", ("double", "float"))  # type: ignore[assignment]
    if not isinstance(source, Chain) and isinstance(source, (str, os.PathLike)) and Path(source).is_dir():
        if config is None:
            raise ConfigError(str(source), "config", "a generated folder is verified against its configuration")
        if precision != "double":
            raise ValueError("precision: a generated folder is verified in double; verify its configuration for float")
        return verify_folder(_config(config), Path(source), samples=samples, seed=seed, cc=_compiler(cc))
    chain, out = _config(source), _optional_path(out_dir, "out_dir")
    return verify_chain(chain, out_dir=out, samples=samples, seed=seed, cc=_compiler(cc), precision=precision)


def simulate(
    config: Chain | str | Path,
    out_dir: str | Path | None = None,
    controller: Literal["c", "python", "target"] = "c",
    duration: float | None = None,
    seed: int | None = None,
    progress: bool = False,
    **options: Any,
) -> dict:
    """Closed loop of docs/explanation/model.md, sections 7-8 (true plant, simulated human, the controller); returns the
    metrics, and with `out_dir` writes metrics.json and the figures. `options`: `adaptation`,
    `intention` (switches), `without` (the parts of the law to switch off: "fuzzy",
    "adaptation", "intention", "idc", "jtf"; docs/verdicts.md), `overrides` ({"plant": {...}}),
    `figures`, `precision`, `target` (with controller "target": the processor in the loop,
    docs/targets.md), `log` (also write `log.parquet`, what `identify` reads), and `on_metrics`, a
    function called with the metrics as soon as they are known, before the figures are drawn."""
    from mrmgen.runtime.simulation.simulate import simulate as run

    chain, out = _config(config), _optional_path(out_dir, "out_dir")
    controller, duration = _controller(controller), _seconds(duration, "duration")
    seed, progress = _whole(seed, "seed", 0, optional=True, maximum=MAX_SEED), _flag(progress, "progress")
    if "overrides" in options:
        from mrmgen.config import with_overrides

        chain = with_overrides(chain, _overrides(options.pop("overrides")))
    _check_duration(chain, duration, "duration")  # bad input first: before the design stage runs
    chain = _designed(chain, options.pop("allow_unstable", False))
    for switch in ("adaptation", "intention", "figures", "log"):
        if switch in options:
            _flag(options[switch], switch)
    if "without" in options:
        options["without"] = _parts(options["without"])
    if "precision" in options:
        _choice(options["precision"], "precision", ("double", "float"))
    if options.get("target") is not None:
        from mrmgen.targets import TARGETS

        _choice(options["target"], "target", tuple(TARGETS))
    if options.get("on_metrics") is not None and not callable(options["on_metrics"]):
        raise TypeError(f"on_metrics: must be a function of the metrics, got {options['on_metrics']!r}")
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
    campaign. A Chain is run as it is (with_overrides and from_dict chains too): its snapshot is
    DIR/configuration.toml. `options`: `workers`, `processes`, `progress`, `plant`."""
    from mrmgen.runtime.campaign.runner import campaign as run

    chain, out = _config(config), _path(out_dir, "out_dir")
    samples, seed = _whole(samples, "samples", 1), _whole(seed, "seed", 0, maximum=MAX_SEED)  # type: ignore[assignment]
    if isinstance(vary, str) or not isinstance(vary, (list, tuple)) or not all(isinstance(v, str) for v in vary):
        raise TypeError(f"vary: must be a list of 'KEY=LO:HI' or 'KEY=V1,V2' strings, got {vary!r}")
    if scheduler is not None and not isinstance(scheduler, str):
        raise TypeError(f"scheduler: must be an address such as 'tcp://host:8786', got {scheduler!r}")
    if "workers" in options:
        options["workers"] = _whole(options["workers"], "workers", 1, optional=True, maximum=MAX_WORKERS)
    duration = _seconds(duration, "duration")
    return run(chain, out, samples, seed=seed, duration=duration, vary=vary, scheduler=scheduler, **options)


def tune(
    config: Chain | str | Path,
    out_file: str | Path,
    budget: int = 27,
    *,
    plants: int = 9,
    duration: float | None = None,
    margin: float = 0.2,
    seed: int = 0,
    scheduler: str | None = None,
    force: bool = False,
    **options: Any,
) -> TuneResult:
    """Search `budget` controller gain sets in closed loop, each judged on up to `plants` plant
    perturbations of `duration` s (successive halving on Dask, docs/tuning.md), and write the
    configuration with the best [controller] table to `out_file` (never the input; an existing
    file only with `force`). Returns a `runtime.tuning.search.TuneResult`. `options`: `workers`,
    `processes`, `log` (the fields of `runtime.tuning.search.TuneOptions`)."""
    from mrmgen.runtime.tuning.search import TuneOptions
    from mrmgen.runtime.tuning.search import tune as run

    chain, out = _config(config), _path(out_file, "out_file")
    bounds = ((budget, "budget", 1, MAX_BUDGET), (plants, "plants", 1, MAX_PLANTS), (seed, "seed", 0, MAX_SEED))
    budget, plants, seed = (_whole(v, arg, m, maximum=top) or 0 for v, arg, m, top in bounds)
    if "workers" in options:
        options["workers"] = _whole(options["workers"], "workers", 1, optional=True, maximum=MAX_WORKERS)
    if isinstance(margin, bool) or not isinstance(margin, Real):
        raise TypeError(f"margin: must be a number, got {margin!r}")
    if not 0 <= margin < 1:
        raise ValueError(f"margin: must be in [0, 1), got {margin!r}")
    options |= {"duration": _seconds(duration, "duration"), "margin": float(margin), "force": _flag(force, "force")}
    return run(chain, out, budget, TuneOptions(plants=plants, seed=seed, scheduler=scheduler, **options))


def identify(
    log: str | Path,
    config: Chain | str | Path,
    out_file: str | Path | None = None,
    *,
    force: bool = False,
    excite: bool = False,
    **options: Any,
) -> Identification:
    """Estimate each joint's friction (f_b, f_c, f_s, f_t of eq. 4) and rotor inertia from the
    logged experiment `log` (CSV or Parquet, docs/how-to/identify-friction.md) by Gauss-Newton on
    the regressor Z of eq. (5)-(7); a parameter the log does not excite keeps its configured
    value. With `out_file`, write the configuration with the identified values there (never an
    input; an existing file only with `force`). `excite`: first run the identification experiment
    on the simulated plant and write its log to `log` (an existing one only with `force`).
    `options`: `cutoff`, `velocity_cutoff`, `dead_band`, `max_relative_error`, `min_excitation`
    (runtime.identification.estimate.Settings) and, with `excite`, `duration`, `seed`,
    `overrides`, `speed`, `amplitude`. Returns the report (`.table()`)."""
    from dataclasses import fields

    from mrmgen.runtime.identification.estimate import Settings
    from mrmgen.runtime.identification.job import EXCITE_OPTIONS, identify_job

    chain, path = _config(config), _path(log, "log")
    out = _optional_path(out_file, "out_file")
    _flag(force, "force"), _flag(excite, "excite")
    names = {f.name for f in fields(Settings)}
    unknown = sorted(set(options) - names - set(EXCITE_OPTIONS))
    if unknown:
        raise TypeError(f"{unknown[0]}: not an option of identify")
    settings: dict[str, Any] = {}
    for k in names & set(options):
        v = options.pop(k)
        if k == "dead_band" and v is None:
            continue
        if isinstance(v, bool) or not isinstance(v, Real):
            raise TypeError(f"{k}: must be a number, got {v!r}")
        if not (math.isfinite(v) and v > 0):
            raise ValueError(f"{k}: must be a finite number > 0, got {v!r}")
        settings[k] = float(v)
    if "duration" in options:
        options["duration"] = _seconds(options["duration"], "duration")
    if "seed" in options:
        options["seed"] = _whole(options["seed"], "seed", 0, optional=True)
    if "overrides" in options:
        options["overrides"] = _overrides(options["overrides"])
    return identify_job(path, chain, out, force=force, excite=excite, settings=Settings(**settings), **options)


def target_test(
    config: Chain | str | Path,
    precision: Precision = "double",
    work_dir: str | Path | None = None,
    clock_hz: float | None = None,
    target: str = DEFAULT_TARGET,
    *,
    timeout: float | None = None,
) -> TargetReport:
    """Build the generated target program for `target` (mrmgen.targets.TARGETS), run it on its
    emulator, compare with the reference; the report also holds footprint and cost per step, and
    in `warnings` whether a step exceeds T_s at `clock_hz` (default: the target's clock,
    docs/safety.md). `timeout`: the seconds the emulator may run (default 300)."""
    from mrmgen.runtime.validation.target import target_test as run
    from mrmgen.targets import TARGETS

    chain, work = _config(config), _optional_path(work_dir, "work_dir")
    seconds = _seconds(timeout, "timeout")
    return run(
        chain,
        precision=_choice(precision, "precision", ("double", "float")),
        work_dir=work,
        clock_hz=clock_hz,
        target_name=_choice(target, "target", tuple(TARGETS)),
        **({} if seconds is None else {"timeout": seconds}),
    )


def assemble(config: Chain | str | Path) -> str:
    """The per-joint configuration TOML of a configuration (typically a module `[assembly]`,
    docs/modules.md): what the assembly became, loadable, giving the same Chain."""
    from mrmgen.expanded import expanded_toml

    return expanded_toml(config)


def import_urdf(urdf: str | Path, base_link: str, tip_link: str, **options: Any) -> str:
    """TOML configuration text for the chain between two links of a URDF. `options`:
    `tool_xyz`, `rotor_inertia`, `gear_ratio`, `friction`, `urdf_dynamics`, `name`
    (see mrmgen.urdf.urdf_config_dict)."""
    from mrmgen.urdf import import_urdf as run

    path = _path(urdf, "urdf")
    return run(path, _link(base_link, "base_link"), _link(tip_link, "tip_link"), **options)


def export_mjcf(config: Chain | str | Path, seed: int | None = None) -> str:
    """MJCF text of the chain for MuJoCo (docs/mujoco.md): bodies, inertias, joint axes and ranges,
    the rotor's reflected inertia as armature, the friction MuJoCo models (link side), a motor
    per joint, the tool site and a `[scene]` plane. With `seed`: the true plant of that seed
    (the perturbations of `[plant]` drawn as simulate draws them; the ripple has no MJCF word).
    Checked by loading it in MuJoCo: a chain MuJoCo refuses raises ConfigError."""
    from mrmgen.mjcf import chain_mjcf, scene_plane

    chain = _config(config)
    seed = _whole(seed, "seed", 0, optional=True)
    note = f"mrmgen export-mjcf of {chain.name}"
    if seed is not None:
        from mrmgen.runtime.simulation.perturb import perturbed_chain

        chain = perturbed_chain(chain, None, seed)[0]
        note += f": the true plant of seed {seed} (misaligned axes, true friction and rotor inertia; no ripple)"
    text = chain_mjcf(chain, plane=scene_plane(chain), note=note)
    import mujoco

    try:
        mujoco.MjModel.from_xml_string(text)
    except ValueError as exc:
        raise ConfigError(chain.source, "", f"MuJoCo refuses the model: {str(exc).splitlines()[0]}") from None
    return text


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
    allow_unstable: bool = False,
    log: Callable[[str], None] = lambda line: None,
    warn: Callable[[str], None] = lambda line: None,
) -> RunResult:
    """The main job on one configuration: derive, generate (`out_dir/generated`), build, verify
    (`out_dir/verify`) and, if the verification passed, simulate (`out_dir/simulation`) with the
    generated C controller. `log` receives one line per stage, `warn` each warning of the
    generation (docs/safety.md); a diverged simulation raises `mrmgen.errors.PlantError`, a
    design refused `mrmgen.errors.DesignRefused` (`allow_unstable` as for generate). The output
    folders are checked before anything is derived, and `out_dir/generated` stays locked from its
    generation to the end of the simulation (no other mrmgen writes it meanwhile)."""
    from mrmgen.codegen.folder import generate_folder
    from mrmgen.codegen.output_dir import locked
    from mrmgen.derivation import arithmetic_operations, derive_model, model_functions
    from mrmgen.runtime.build import build_folder
    from mrmgen.runtime.ccontroller import build_c_controller, folder_controller
    from mrmgen.runtime.simulation.simulate import simulate as simulate_chain
    from mrmgen.runtime.validation.verify import verify_chain

    chain = as_chain(config)
    _check_duration(chain, duration, "--duration")  # refused before the minutes of steps 1-4, not at step 5
    chain = _designed(chain, allow_unstable)  # the design stage, refused before any work
    out = Path(out_dir)
    _check_run_output(out)
    t0 = time.perf_counter()
    mf = model_functions(derive_model(chain))
    log(
        f"[1/5] derive    {chain.name}: {chain.n} joints, IDC {arithmetic_operations(mf['idc'])} operations "
        f"({time.perf_counter() - t0:.2f} s)"
    )
    with locked(out / "generated"):
        folder = generate_folder(chain, out / "generated", precision=precision, mf=mf)
        log(f"[2/5] generate  {len(folder.files)} files in {folder.path} ({precision})")
        for w in [*folder.manifest.get("warnings", []), *folder.notes]:
            warn(w)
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
        ctrl: Any
        if chain.controller.layout == "modules":  # the nodes of modules/, compiled by the simulation
            ctrl = "c"
        elif precision == "double":  # the controller of [2/5]: simulate would generate the same
            ctrl = folder_controller(folder.path, chain, q0, cc=cc)
        else:  # the simulation runs the double controller
            ctrl = build_c_controller(chain, q0, cc=cc)
        m = simulate_chain(chain, out / "simulation", controller=ctrl, duration=duration, progress=progress)
    return RunResult(folder, lib, report, m)


def _check_run_output(out: Path) -> None:
    """run's folders, checked before anything is derived: `out` a folder (or new), and
    generated/, verify/ and simulation/ in it each new or written by mrmgen before."""
    from mrmgen.codegen.output_dir import check_output_dir
    from mrmgen.errors import OutputDirError
    from mrmgen.runtime.simulation.outdir import check

    if out.is_symlink() or (out.exists() and not out.is_dir()):
        raise OutputDirError(f"{out}: exists and is not a folder")
    check_output_dir(out / "generated")
    check_output_dir(out / "verify")
    check(out / "simulation")
