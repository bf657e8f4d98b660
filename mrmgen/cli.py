"""`mrmgen` command line: a thin layer over the Python API.

Exit status: 0 success; 1 a verification or test found a mismatch; 2 unusable input (bad
configuration, refused output folder), message naming file and key, no traceback; 3 a missing
toolchain or a failed build.
"""

from __future__ import annotations

import argparse
import sys
import time
from pathlib import Path

from mrmgen import __version__
from mrmgen.config import ConfigError, load
from mrmgen.errors import BuildError, NotGeneratedError, OutputDirError, PlantError, SimulationInputError
from mrmgen.hazards import DEFAULT_CLOCK_HZ

EXIT_OK, EXIT_MISMATCH, EXIT_INPUT, EXIT_BUILD = 0, 1, 2, 3
EXIT_PIPE, EXIT_INTERRUPT = 141, 130  # 128 + SIGPIPE, 128 + SIGINT


def _silence_stdout() -> None:
    """Point stdout at /dev/null so that the interpreter's final flush cannot fail again."""
    import os

    try:
        devnull = os.open(os.devnull, os.O_WRONLY)
        os.dup2(devnull, sys.stdout.fileno())
    except (OSError, ValueError):
        pass


def _bounded(kind: type, minimum: float, strict: bool, what: str):
    """An argparse type: a finite `kind` number >= minimum (> minimum when strict)."""

    def parse(text: str):
        try:
            value = kind(text)
        except ValueError:
            raise argparse.ArgumentTypeError(f"not {what}: {text!r}") from None
        if not (value > minimum if strict else value >= minimum) or value == float("inf"):
            bound = ("positive" if minimum == 0 else f"> {minimum:g}") if strict else f">= {minimum:g}"
            raise argparse.ArgumentTypeError(f"must be {bound}, got {text}")
        return value

    return parse


_duration = _bounded(float, 0.0, True, "a number of seconds")  # --duration
_count = _bounded(int, 1, False, "a whole number")  # --samples
_seed = _bounded(int, 0, False, "a whole number")  # --seed


def _cmd_derive(args) -> int:
    from mrmgen.derivation import derive_model, model_functions
    from mrmgen.derivation.summary import summary

    chain = load(args.config)
    t0 = time.perf_counter()
    model = derive_model(chain)
    mf = model_functions(model)
    print(summary(model, mf, latex=args.latex, seconds=time.perf_counter() - t0))
    return EXIT_OK


def _cmd_generate(args) -> int:
    from mrmgen.codegen.folder import generate_folder

    chain = load(args.config)
    folder = generate_folder(chain, Path(args.output), precision=args.precision)
    print(f"wrote {len(folder.files)} files to {folder.path} ({args.precision})")
    for f in folder.files:
        print(f"  {f}")
    _warn(f"{Path(args.config).name}: {w}" for w in folder.manifest.get("warnings", []))
    return EXIT_OK


def _cmd_build(args) -> int:
    from mrmgen.runtime.build import build_folder

    lib = build_folder(Path(args.folder), target=args.target, cc=args.cc)
    print(f"built {lib} for {args.target}")
    return EXIT_OK


def _cmd_verify(args) -> int:
    from mrmgen.runtime.validation.verify import verify_chain

    chain = load(args.config)
    report = verify_chain(
        chain,
        out_dir=Path(args.output) if args.output else None,
        samples=args.samples,
        seed=args.seed,
        cc=args.cc,
        precision=args.precision,
    )
    print(report.table())
    print(f"\n{chain.name}: {'all functions agree with the reference' if report.ok else 'MISMATCH'}")
    return EXIT_OK if report.ok else EXIT_MISMATCH


def _cmd_target_test(args) -> int:
    from mrmgen.runtime.validation.target import target_test

    chain = load(args.config)
    precisions = ("double", "float") if args.precision == "both" else (args.precision,)
    ok = True
    for p in precisions:
        work = Path(args.keep) / p if args.keep else None
        report = target_test(chain, precision=p, work_dir=work, timeout=args.timeout, clock_hz=args.clock_hz)
        print(report.table())
        _warn(f"{chain.name} ({p}): {w}" for w in report.warnings)
        for src, sz in report.footprint.items():
            print(f"  {src}: text {sz['text']} B, data {sz['data']} B, bss {sz['bss']} B (arm-none-eabi-gcc -O2)")
        print()
        ok = ok and report.ok
    print(f"{chain.name}: {'target outputs agree with the reference' if ok else 'MISMATCH on target'}")
    return EXIT_OK if ok else EXIT_MISMATCH


def _cmd_import_urdf(args) -> int:
    import tomllib

    from mrmgen.urdf import import_urdf, write_config

    given = {k: getattr(args, k) for k in ("rotor_inertia", "gear_ratio", "friction") if getattr(args, k) is not None}
    text = import_urdf(
        args.urdf,
        args.base,
        args.tip,
        tool_xyz=tuple(args.tool),
        urdf_dynamics=not args.no_urdf_dynamics,
        name=args.name,
        **given,
    )
    if args.output is None:
        print(text, end="")
        return EXIT_OK
    write_config(text, Path(args.output))
    data = tomllib.loads(text)  # import_urdf checked it as a configuration already
    names = [j["name"] for j in data["joints"]]
    print(
        f"wrote {args.output}: robot '{data['robot']['name']}', {len(names)} joints ({names[0]} .. {names[-1]}) "
        f"from {Path(args.urdf).name}, {args.base} -> {args.tip}; edit the values marked 'default'"
    )
    return EXIT_OK


def _cmd_assemble(args) -> int:
    from mrmgen.modules.expanded import expanded_toml
    from mrmgen.urdf import write_config

    text = expanded_toml(args.config)
    if args.output is None:
        print(text, end="")
        return EXIT_OK
    write_config(text, Path(args.output))
    print(f"wrote {args.output}: the per-joint configuration of {args.config}")
    return EXIT_OK


def _cmd_simulate(args) -> int:
    from mrmgen.overrides import as_overrides, parse_assignment
    from mrmgen.runtime.simulation.simulate import simulate

    chain = load(args.config)
    overrides = as_overrides(dict(parse_assignment(a, args.config) for a in args.set))
    try:
        m = simulate(
            chain,
            Path(args.out),
            controller=args.controller,
            duration=args.duration,
            seed=args.seed,
            progress=not args.quiet,
            overrides=overrides,
            plant=args.plant,
        )
    except PlantError as exc:
        return _diverged(exc)
    _print_metrics(m)
    print(f"wrote metrics.json and {len(m.get('figures', []))} figures to {args.out}")
    return _verdict(m)


def _warn(lines) -> None:
    for w in lines:
        print(f"mrmgen: warning: {w}", file=sys.stderr)


def _verdict(m: dict) -> int:
    """The simulation's warnings (stderr) and its one verdict line; exit 0 only when accepted."""
    _warn(m.get("warnings", []))
    print(m["acceptance"]["verdict"])
    return EXIT_OK if m["acceptance"]["passed"] else EXIT_MISMATCH


def _diverged(exc: PlantError) -> int:
    print(f"not accepted: the simulated plant diverged ({exc})")
    return EXIT_MISMATCH


def _print_metrics(m: dict) -> None:
    for key in (
        "rms_intention_error_m",
        "rms_force_start_n",
        "rms_force_end_n",
        "max_abs_torque_nm",
        "rms_joint_error_rad",
        "intention_error_ratio",
        "force_ratio_end",
        "torque_saturation_fraction",
        "status_errors",
    ):
        if key in m:
            print(f"  {key:<26} {m[key]:.4g}" if isinstance(m[key], float) else f"  {key:<26} {m[key]}")


def _cmd_run(args) -> int:
    """The main job on one configuration: derive, generate, build, verify, simulate."""
    from mrmgen.codegen.folder import generate_folder
    from mrmgen.derivation import arithmetic_operations, derive_model, model_functions
    from mrmgen.runtime.build import build_folder
    from mrmgen.runtime.ccontroller import build_c_controller, folder_controller
    from mrmgen.runtime.simulation.simulate import simulate
    from mrmgen.runtime.validation.verify import verify_chain

    chain = load(args.config)
    if args.duration is not None:  # refused before the minutes of steps 1-4, not at step 5
        from mrmgen.soundness import simulation_steps_problem

        too_long = simulation_steps_problem(args.duration, chain.controller.sample_period, chain.n)
        if too_long:
            raise SimulationInputError(f"--duration: {too_long}")
    out = Path(args.output)
    t0 = time.perf_counter()
    mf = model_functions(derive_model(chain))
    print(
        f"[1/5] derive    {chain.name}: {chain.n} joints, IDC {arithmetic_operations(mf['idc'])} operations "
        f"({time.perf_counter() - t0:.2f} s)"
    )
    folder = generate_folder(chain, out / "generated", precision=args.precision, mf=mf)
    print(f"[2/5] generate  {len(folder.files)} files in {folder.path} ({args.precision})")
    _warn(f"{Path(args.config).name}: {w}" for w in folder.manifest.get("warnings", []))
    lib = build_folder(folder.path, target="host", cc=args.cc)
    print(f"[3/5] build     {lib} (strict warnings as errors)")
    report = verify_chain(chain, out_dir=out / "verify", cc=args.cc, mf=mf)
    print("[4/5] verify    generated C against the NumPy reference:")
    print("      " + report.table().replace("\n", "\n      "))
    if not report.ok:
        return EXIT_MISMATCH
    duration = args.duration if args.duration is not None else chain.simulation.duration
    print(f"[5/5] simulate  {duration:g} s closed loop with the generated C controller")
    q0 = chain.simulation.initial_position
    if args.precision == "double":  # the controller of [2/5]: simulate would generate the same
        ctrl = folder_controller(folder.path, chain, q0, cc=args.cc)
    else:  # the simulation runs the double controller
        ctrl = build_c_controller(chain, q0, cc=args.cc)
    try:
        m = simulate(chain, out / "simulation", controller=ctrl, duration=duration, progress=not args.quiet)
    except PlantError as exc:
        return _diverged(exc)
    _print_metrics(m)
    print(f"done: figures and metrics.json in {out / 'simulation'}")
    return _verdict(m)


def _cmd_campaign(args) -> int:
    from mrmgen.runtime.campaign.runner import campaign

    campaign(
        load(args.config),
        Path(args.output),
        args.samples,
        seed=args.seed,
        duration=args.duration,
        vary=args.vary,
        scheduler=args.scheduler,
        workers=args.workers,
        progress=False if args.quiet else None,
        echo=True,
    )
    return EXIT_OK


def _cmd_keys(args) -> int:
    from mrmgen.options import key_reference

    print(key_reference())
    return EXIT_OK


def parser() -> argparse.ArgumentParser:
    p = argparse.ArgumentParser(prog="mrmgen", description=__doc__.split("\n")[0])
    p.add_argument("--version", action="version", version=f"mrmgen {__version__}")
    sub = p.add_subparsers(dest="command", required=True, metavar="COMMAND")

    d = sub.add_parser("derive", help="derive the symbolic model and print a readable summary")
    d.add_argument("config")
    d.add_argument("--latex", action="store_true", help="also print the expressions as LaTeX")
    d.set_defaults(run=_cmd_derive)

    g = sub.add_parser("generate", help="write model C, controller C, build files and manifest")
    g.add_argument("config")
    g.add_argument("-o", "--output", required=True, metavar="DIR")
    g.add_argument("--precision", choices=("double", "float"), default="double")
    g.set_defaults(run=_cmd_generate)

    b = sub.add_parser("build", help="compile a generated folder into a static library")
    b.add_argument("folder")
    b.add_argument("--target", choices=("host", "cortex-m4"), default="host")
    b.add_argument("--cc", help="host compiler (default: $CC, gcc, clang)")
    b.set_defaults(run=_cmd_build)

    v = sub.add_parser("verify", help="generate, compile and compare every function with the reference")
    v.add_argument("config")
    v.add_argument("-o", "--output", metavar="DIR", help="keep the generated folder here")
    v.add_argument("--samples", type=_count, default=200, help="random states per function (default 200)")
    v.add_argument("--seed", type=_seed, default=0)
    v.add_argument("--cc", help="host compiler (default: $CC, gcc, clang)")
    v.add_argument(
        "--precision", choices=("double", "float"), default="double", help="the build to check (float: on the host)"
    )
    v.set_defaults(run=_cmd_verify)

    t = sub.add_parser(
        "target-test",
        help="build the target test program for Cortex-M4, run it on QEMU mps2-an386 and compare with the reference",
    )
    t.add_argument("config")
    t.add_argument("--precision", choices=("double", "float", "both"), default="both")
    t.add_argument("--keep", metavar="DIR", help="keep the generated folders here (DIR/double, DIR/float)")
    t.add_argument("--timeout", type=_duration, default=300.0, help="seconds QEMU may run")
    t.add_argument(
        "--clock-hz",
        type=_duration,
        default=DEFAULT_CLOCK_HZ,
        help=f"target clock for the timing check of a step against T_s (default {DEFAULT_CLOCK_HZ:g}, a Cortex-M4)",
    )
    t.set_defaults(run=_cmd_target_test)

    u = sub.add_parser("import-urdf", help="turn the chain between two links of a URDF into a configuration")
    u.add_argument("urdf")
    u.add_argument("--base", required=True, metavar="LINK")
    u.add_argument("--tip", required=True, metavar="LINK")
    u.add_argument(
        "--tool",
        type=float,
        nargs=3,
        default=(0.0, 0.0, 0.0),
        metavar=("X", "Y", "Z"),
        help="interaction point in the tip link frame (m)",
    )
    u.add_argument("--rotor-inertia", type=float, help="I_m for every joint (kg m^2)")
    u.add_argument("--gear-ratio", type=float, help="beta for every joint")
    u.add_argument(
        "--friction",
        type=float,
        nargs=4,
        metavar=("FB", "FC", "FS", "FT"),
        help="nominal motor-side friction f_b f_c f_s f_t for every joint",
    )
    u.add_argument("--no-urdf-dynamics", action="store_true", help="ignore the URDF's <dynamics damping friction>")
    u.add_argument("--name", help="robot name (a C identifier); default from the URDF")
    u.add_argument("-o", "--output", metavar="CONFIG.toml", help="write here instead of printing")
    u.set_defaults(run=_cmd_import_urdf)

    a = sub.add_parser("assemble", help="print the per-joint configuration a module [assembly] expands to")
    a.add_argument("config")
    a.add_argument("-o", "--output", metavar="CONFIG.toml", help="write here instead of printing")
    a.set_defaults(run=_cmd_assemble)

    s = sub.add_parser("simulate", help="closed loop: plant, simulated human, controller; figures and metrics")
    s.add_argument("config")
    s.add_argument("--out", required=True, metavar="DIR")
    s.add_argument(
        "--controller",
        choices=("python", "c"),
        default="c",
        help="the compiled generated C controller (default) or the Python reference",
    )
    s.add_argument("--duration", type=_duration, help="seconds (default: [simulation] duration)")
    s.add_argument("--seed", type=_seed, help="plant perturbation draw (default: [simulation] seed)")
    s.add_argument("--quiet", action="store_true", help="no progress bar")
    s.add_argument(
        "--plant",
        choices=("compiled", "reference"),
        default="compiled",
        help="the compiled plant (default) or the reference plant (Pinocchio from Python)",
    )
    s.add_argument(
        "--set",
        action="append",
        default=[],
        metavar="KEY=VALUE",
        help="override a key of an optional section, e.g. plant.coulomb_error=0.5 (repeatable)",
    )
    s.set_defaults(run=_cmd_simulate)

    c = sub.add_parser("campaign", help="many seeded closed loops with keys drawn, on Dask; results.parquet")
    c.add_argument("config")
    c.add_argument("-o", "--output", required=True, metavar="DIR")
    c.add_argument("--samples", type=_count, required=True, help="number of samples")
    c.add_argument("--seed", type=_seed, default=0, help="the campaign's draw (default 0)")
    c.add_argument("--duration", type=_duration, help="simulated seconds per sample (default: [simulation] duration)")
    c.add_argument(
        "--vary",
        action="append",
        default=[],
        metavar="KEY=LO:HI|KEY=V1,V2,...",
        help="a key drawn per sample: uniform in a range, or one of a list (repeatable)",
    )
    c.add_argument("--scheduler", metavar="ADDRESS", help="a running Dask scheduler (default: a local cluster)")
    c.add_argument("--workers", type=_count, help="local worker processes (default: one per core)")
    c.add_argument("--quiet", action="store_true", help="no progress bar")
    c.set_defaults(run=_cmd_campaign)

    r = sub.add_parser("run", help="the main job: derive, generate, build, verify and simulate")
    r.add_argument("config")
    r.add_argument("-o", "--output", required=True, metavar="DIR")
    r.add_argument("--precision", choices=("double", "float"), default="double")
    r.add_argument("--duration", type=_duration, help="simulated seconds (default: [simulation] duration)")
    r.add_argument("--cc", help="host compiler (default: $CC, gcc, clang)")
    r.add_argument("--quiet", action="store_true", help="no progress bar")
    r.set_defaults(run=_cmd_run)

    k = sub.add_parser("keys", help="print every optional configuration key with its default")
    k.set_defaults(run=_cmd_keys)
    return p


def main(argv: list[str] | None = None) -> int:
    try:
        args = parser().parse_args(argv)
        return args.run(args)
    except (ConfigError, OutputDirError, NotGeneratedError, SimulationInputError) as exc:
        print(f"mrmgen: error: {exc}", file=sys.stderr)
        return EXIT_INPUT
    except BrokenPipeError:  # the reader went away (`mrmgen derive X | head`): stop quietly, as
        _silence_stdout()  # other commands do; the exit status of a process killed by SIGPIPE
        return EXIT_PIPE
    except OSError as exc:  # an output folder that cannot be written, a file gone meanwhile
        print(f"mrmgen: error: {exc}", file=sys.stderr)
        return EXIT_INPUT
    except BuildError as exc:
        print(f"mrmgen: error: {exc}", file=sys.stderr)
        return EXIT_BUILD
    except PlantError as exc:
        print(f"mrmgen: error: the simulated plant diverged: {exc}", file=sys.stderr)
        return EXIT_MISMATCH
    except KeyboardInterrupt:
        return EXIT_INTERRUPT


if __name__ == "__main__":
    sys.exit(main())
