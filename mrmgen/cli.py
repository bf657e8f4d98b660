"""`mrmgen` command line: a thin layer over the Python API.

Exit status (docs/reference/exit-codes.md): 0 success; 1 a verification or test found a
mismatch, or a simulation was not accepted; 2 unusable input (bad configuration or option, an
option beyond its bound, refused output folder, a folder another mrmgen is using), message naming
file and key, no traceback; 3 a missing toolchain, a failed build, or a compiled library that
cannot be loaded safely; 4 the file system refused a write or a load (full, read-only, noexec),
naming the path; 130 Ctrl-C; 129 and 143 SIGHUP and SIGTERM, handled as Ctrl-C is (128 + the
signal); 141 the reader of the output went away.
"""

from __future__ import annotations

import argparse
import errno
import os
import signal
import stat
import sys
import threading
import time
from collections.abc import Iterator
from contextlib import contextmanager
from pathlib import Path

from mrmgen import __version__
from mrmgen.config import ConfigError, load
from mrmgen.errors import (
    BuildError,
    DesignRefused,
    FileSystemError,
    NotGeneratedError,
    OutputDirError,
    PlantError,
    SchedulerError,
    SimulationInputError,
    Terminated,
    file_system_error,
)
from mrmgen.limits import MAX_BUDGET, MAX_PLANTS, MAX_SEED, MAX_VERIFY_SAMPLES, MAX_WORKERS
from mrmgen.status import PARTS
from mrmgen.targets import DEFAULT_TARGET, TARGETS

EXIT_OK, EXIT_MISMATCH, EXIT_INPUT, EXIT_BUILD, EXIT_FILE_SYSTEM = 0, 1, 2, 3, 4
EXIT_PIPE, EXIT_INTERRUPT = 141, 130  # 128 + SIGPIPE, 128 + SIGINT
# why a file system refused a write, by errno (FileSystemError: exit status 4)
_REFUSED = {
    errno.ENOSPC: "the file system is full",
    errno.EDQUOT: "over the disk quota",
    errno.EROFS: "the file system is mounted read-only",
    errno.EFBIG: "larger than the file system or the process may write",
}


def _silence_stdout() -> None:
    """Point stdout at /dev/null so that the interpreter's final flush cannot fail again."""
    try:
        devnull = os.open(os.devnull, os.O_WRONLY)
        os.dup2(devnull, sys.stdout.fileno())
    except (OSError, ValueError):
        pass


class UsageError(ValueError):
    """A combination of arguments argparse cannot check alone (exit status 2)."""


class _Formatter(argparse.ArgumentDefaultsHelpFormatter):
    """Shows each option's default, except where there is none or the help names it already."""

    def _get_help_string(self, action: argparse.Action) -> str | None:
        text = action.help or ""
        if (
            action.default is None
            or action.default is False
            or action.default == []  # a repeatable option given no times
            or action.default == argparse.SUPPRESS
            or "default" in text
        ):
            return text
        return super()._get_help_string(action)


class _Parser(argparse.ArgumentParser):
    """Every verb's parser: the same help layout."""

    def __init__(self, *args, **kwargs):
        kwargs.setdefault("formatter_class", _Formatter)
        super().__init__(*args, **kwargs)


def _out(p: argparse.ArgumentParser, required: bool, metavar: str, help: str) -> None:
    """-o/--out/--output: the one spelling of "write here" in every verb."""
    p.add_argument("-o", "--out", "--output", dest="output", required=required, metavar=metavar, help=help)


def _bounded(kind: type, minimum: float, strict: bool, what: str, maximum: float | None = None):
    """An argparse type: a finite `kind` number >= minimum (> minimum when strict), at most
    `maximum` (mrmgen.limits, docs/limits.md) when given."""

    def parse(text: str):
        try:
            value = kind(text)
        except ValueError:
            raise argparse.ArgumentTypeError(f"not {what}: {text!r}") from None
        if not (value > minimum if strict else value >= minimum) or value == float("inf"):
            bound = ("positive" if minimum == 0 else f"> {minimum:g}") if strict else f">= {minimum:g}"
            raise argparse.ArgumentTypeError(f"must be {bound}, got {text}")
        if maximum is not None and value > maximum:
            raise argparse.ArgumentTypeError(f"must be at most {maximum} (docs/limits.md), got {text}")
        return value

    return parse


_duration = _bounded(float, 0.0, True, "a number of seconds")  # --duration
_count = _bounded(int, 1, False, "a whole number")  # --samples
_workers = _bounded(int, 1, False, "a whole number", MAX_WORKERS)  # --workers
_budget = _bounded(int, 1, False, "a whole number", MAX_BUDGET)  # tune --budget
_plants = _bounded(int, 1, False, "a whole number", MAX_PLANTS)  # tune --plants
_verify_samples = _bounded(int, 1, False, "a whole number", MAX_VERIFY_SAMPLES)  # verify --samples
_seed = _bounded(int, 0, False, "a whole number", MAX_SEED)  # --seed
_positive = _bounded(float, 0.0, True, "a number")  # --gear-ratio, --rotor-inertia
_nonneg = _bounded(float, 0.0, False, "a number")  # --friction, --margin


def _samples(text: str) -> int:
    """campaign --samples: a whole number from 1 to the campaign's maximum (spec.MAX_SAMPLES)."""
    from mrmgen.runtime.campaign.spec import MAX_SAMPLES

    n = _count(text)
    if n > MAX_SAMPLES:
        raise argparse.ArgumentTypeError(f"at most {MAX_SAMPLES} (docs/limits.md), got {text}")
    return n


def _load(path):
    """The configuration at `path`; a URDF is pointed to import-urdf instead of failing as TOML."""
    head = ""
    try:
        if stat.S_ISREG(os.stat(path).st_mode):  # a FIFO or a device is load's to refuse, unread
            with open(path, "rb") as f:
                head = f.read(512).decode("utf-8", "replace").lstrip()
    except OSError:
        pass  # load reports the file itself
    if str(path).lower().endswith(".urdf") or head.startswith(("<?xml", "<robot")):
        raise UsageError(
            f"{path}: a URDF, not a configuration; make one with `mrmgen import-urdf {path} --base LINK --tip LINK "
            "-o CONFIG.toml` (`--list` shows the links)"
        )
    return load(path)


def _cmd_derive(args) -> int:
    from mrmgen import api
    from mrmgen.derivation import model_functions
    from mrmgen.derivation.summary import summary

    chain = _load(args.config)
    t0 = time.perf_counter()
    model = api.derive(chain)
    mf = model_functions(model)
    print(summary(model, mf, latex=args.latex, seconds=time.perf_counter() - t0))
    return EXIT_OK


def _cmd_generate(args) -> int:
    from mrmgen import api

    chain = _load(args.config)
    folder = api.generate(
        chain, Path(args.output), precision=args.precision, target=args.target, allow_unstable=args.allow_unstable
    )
    print(f"wrote {len(folder.files)} files to {folder.path} ({args.precision})")
    for f in folder.files:
        print(f"  {f}")
    _warn(f"{Path(args.config).name}: {w}" for w in folder.manifest.get("warnings", []))
    _warn(folder.notes)
    return EXIT_OK


def _cmd_build(args) -> int:
    from mrmgen import api

    lib = api.build(Path(args.folder), target=args.target, cc=args.cc)
    print(f"built {lib} for {args.target}")
    return EXIT_OK


def _cmd_verify(args) -> int:
    from mrmgen.api import verify

    source = Path(args.source)
    if source.is_dir():
        if args.config is None:
            raise UsageError(f"verify {source}: a generated folder needs --config CONFIG (what it was generated from)")
        if args.output is not None:
            raise UsageError("verify: -o/--output keeps a generated folder; the folder given is used as it is")
        chain = _load(args.config)
    else:
        if args.config is not None:
            raise UsageError("verify: --config goes with a generated folder; give either CONFIG or FOLDER --config")
        chain = _load(source)
    if source.is_dir():
        report = verify(
            source, samples=args.samples, seed=args.seed, precision=args.precision, config=chain, cc=args.cc
        )
    else:
        report = verify(chain, args.output, samples=args.samples, seed=args.seed, precision=args.precision, cc=args.cc)
    print(report.table())
    print(f"\n{chain.name}: {'all functions agree with the reference' if report.ok else 'MISMATCH'}")
    return EXIT_OK if report.ok else EXIT_MISMATCH


def _cmd_target_test(args) -> int:
    from mrmgen import api
    from mrmgen.runtime.validation.target import precision_advice

    chain = _load(args.config)
    precisions: tuple[api.Precision, ...] = ("double", "float") if args.precision == "both" else (args.precision,)
    t = TARGETS[args.target]
    ok, reports = True, []
    for p in precisions:
        work = Path(args.keep) / p if args.keep else None
        print(f"target-test {chain.name} ({p}, {t.name}): generating, building, running on QEMU ...", file=sys.stderr)
        t0 = time.perf_counter()
        report = api.target_test(
            chain, precision=p, work_dir=work, clock_hz=args.clock_hz, target=t.name, timeout=args.timeout
        )
        print(f"target-test {chain.name} ({p}, {t.name}): done in {time.perf_counter() - t0:.1f} s", file=sys.stderr)
        print(report.table())
        _warn(f"{chain.name} ({p}): {w}" for w in report.warnings)
        for src, sz in report.footprint.items():
            print(f"  {src}: text {sz['text']} B, data {sz['data']} B, bss {sz['bss']} B ({t.cc} -O2)")
        print(flush=True)  # each precision's result as soon as it is known, also into a pipe
        ok = ok and report.ok
        reports.append(report)
    _warn(precision_advice(reports))
    print(f"{chain.name}: {'target outputs agree with the reference' if ok else 'MISMATCH on target'} ({t.name})")
    return EXIT_OK if ok else EXIT_MISMATCH


def _cmd_targets(args) -> int:
    print(f"{'target':<14} {'CPU':<38} {'FPU':<7} {'board':<30} {'clock':>10}  counts")
    for name, t in TARGETS.items():
        default = " (default)" if name == DEFAULT_TARGET else ""
        print(f"{name:<14} {t.cpu:<38} {t.fpu:<7} {t.board:<30} {t.clock_hz / 1e6:>6g} MHz  {t.counter}{default}")
    return EXIT_OK


def _cmd_buses(args) -> int:
    from mrmgen.buses import BUSES, cycle_budget, frame_time

    if args.config is None:
        head = f"{'bus':<9} {'data':>11} {'arbitration':>11} {'payload':>8} {'frame time':>18}"
        print(head + "  (empty to full, worst case)")
        for b in BUSES.values():
            if b.bitrate == float("inf"):
                print(f"{b.name:<9} {'-':>11} {'-':>11} {'-':>8} {'0':>18}  {b.description}")
                continue
            nominal = f"{b.nominal_bitrate / 1e6:g} Mbit/s" if b.nominal_bitrate else "-"
            times = f"{1e6 * frame_time(b, 0):.2f}-{1e6 * frame_time(b, b.max_payload):.2f} us"
            data = f"{b.bitrate / 1e6:g} Mbit/s"
            print(f"{b.name:<9} {data:>11} {nominal:>11} {b.max_payload:>6} B {times:>18}  {b.description}")
        return EXIT_OK
    chain = _load(args.config)
    for name in BUSES:
        rate = chain.bus.bitrate if name == chain.bus.kind else 0.0
        print(cycle_budget(chain.n, chain.controller.sample_period, args.precision, name, rate).table())
    return EXIT_OK


# import-urdf's per-joint flags and the keyword arguments (and error keys) they fill
_URDF_FLAGS = {"rotor_inertia": "--rotor-inertia", "gear_ratio": "--gear-ratio", "friction": "--friction"}


def _cmd_import_urdf(args) -> int:
    import tomllib

    from mrmgen import api
    from mrmgen.urdf import link_tree, write_config

    if args.list:
        print(link_tree(args.urdf), end="")
        return EXIT_OK
    missing = [flag for flag in ("--base", "--tip") if getattr(args, flag[2:]) is None]
    if missing:
        raise UsageError(f"import-urdf: {' and '.join(missing)} required (or --list to see the links)")
    if args.output is not None and Path(args.output).exists() and not args.force:
        raise UsageError(f"{args.output}: exists; refusing to overwrite it without --force")
    given = {k: getattr(args, k) for k in _URDF_FLAGS if getattr(args, k) is not None}
    for k, values in given.items():  # one value for every joint, or one per joint
        given[k] = values[0] if len(values) == 1 else values
    if "friction" in given:
        f = args.friction
        if len(f) % 4:
            raise UsageError(f"--friction: give 4 values (FB FC FS FT) or 4 per joint, got {len(f)}")
        given["friction"] = f if len(f) == 4 else [f[i : i + 4] for i in range(0, len(f), 4)]
    try:
        text = api.import_urdf(
            args.urdf,
            args.base,
            args.tip,
            tool_xyz=None if args.tool is None else tuple(args.tool),
            urdf_dynamics=not args.no_urdf_dynamics,
            name=args.name,
            **given,
        )
    except ConfigError as exc:
        if exc.key in _URDF_FLAGS:  # what the flag filled: report it under the flag's name
            raise UsageError(f"{_URDF_FLAGS[exc.key]}: {exc.problem}") from None
        raise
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
    if "estimated from the URDF" in text:
        print(
            "motor data estimated from the URDF's effort and velocity limits (gear ratio, rotor inertia, "
            "torque limit; marked 'estimated', docs/design.md): --gear-ratio and --rotor-inertia set them"
        )
    return EXIT_OK


def _cmd_assemble(args) -> int:
    from mrmgen import api
    from mrmgen.expanded import input_files
    from mrmgen.urdf import write_config

    out = Path(args.output) if args.output is not None else None
    if out is not None and out.exists():
        for f in input_files(args.config):
            if f.exists() and out.samefile(f):
                raise UsageError(f"{args.output}: is an input of {args.config}; refusing to overwrite it")
        if not args.force:
            raise UsageError(f"{args.output}: exists; refusing to overwrite it without --force")
    text = api.assemble(args.config)
    if out is None:
        print(text, end="")
        return EXIT_OK
    write_config(text, out)
    print(f"wrote {args.output}: the per-joint configuration of {args.config}")
    return EXIT_OK


def _cmd_export_mjcf(args) -> int:
    from mrmgen import api
    from mrmgen.urdf import write_config

    out = Path(args.output)
    if out.exists() or out.is_symlink():
        if out.is_dir() and not out.is_symlink():
            raise UsageError(f"{args.output}: is a folder; give the file to write")
        if Path(args.config).exists() and out.resolve() == Path(args.config).resolve():
            raise UsageError(f"{args.output}: is the configuration itself; refusing to overwrite it")
        if not args.force:
            raise UsageError(f"{args.output}: exists; refusing to overwrite it without --force")
    text = api.export_mjcf(_load(args.config), seed=args.seed)
    write_config(text, out)  # through a temporary file: never half an XML
    what = f"the true plant of seed {args.seed}" if args.seed is not None else "the nominal chain"
    print(f"wrote {args.output}: {what} of {args.config} as MJCF (load it with mujoco.MjModel.from_xml_path)")
    return EXIT_OK


def _set_overrides(chain, assignments: list[str], extra: dict | None = None) -> dict:
    """The overrides of the --set KEY=VALUE options (and `extra` keys: {"simulation.seed": 3}),
    checked against `chain`: a value the key refuses is the option's fault, not the file's."""
    from mrmgen.config import with_overrides
    from mrmgen.overrides import as_overrides, parse_assignment

    overrides = as_overrides(dict(parse_assignment(a, "--set") for a in assignments) | (extra or {}))
    try:
        with_overrides(chain, overrides)
    except ConfigError as exc:
        raise UsageError(f"--set {exc.key}: {exc.problem}") from None
    return overrides


def _cmd_simulate(args) -> int:
    from mrmgen import api

    if args.target is not None and args.controller != "target":
        raise UsageError(f"simulate: --target goes with --controller target, not --controller {args.controller}")
    if args.precision == "float" and args.controller == "python":
        raise UsageError(
            "simulate: the Python reference controller computes in double; --precision float is for c or target"
        )
    chain = _load(args.config)
    overrides = _set_overrides(chain, args.set)
    said: list[int] = []

    def report(m: dict) -> None:  # as soon as the metrics are known, before the figures are drawn
        if args.quiet:  # the verdict only (and the warnings), as run --quiet prints it
            said.append(_verdict(m))
            sys.stdout.flush()
            return
        _print_metrics(m)
        if "target" in m:  # processor in the loop: the measured cost per step against T_s
            c = m["target"]
            print(
                f"  on {c['target']} ({c['precision']}){', ' + c['node'] if 'node' in c else ''}: "
                f"{c['mean_per_step']:.0f} {c['unit']} per step on average, "
                f"{c['max_per_step']:.0f} at most; {c['fraction_of']}: {100 * c['fraction_of_period']:.3g} % of T_s"
                + (f" at {c['clock_hz'] / 1e6:g} MHz" if c["unit"] == "instructions" else "")
            )
            for label, node in c.get("nodes", {}).items():  # the module layout: a processor per node
                print(
                    f"    {label}: {node['mean_per_step']:.0f} per step, {node['mean_per_period']:.0f} per period of "
                    f"its calls on average, {node['max_per_period']:.0f} at most: "
                    f"{100 * node['fraction_of_period']:.3g} % of T_s"
                )
            if c["fraction_of_period"] > 1:
                what = f"{c['node']}'s calls of a period do" if "node" in c else "a controller step does"
                _warn([f"{chain.name} on {c['target']} ({c['precision']}): {what} not fit T_s"])
        figures = len(m.get("figures", []))
        print(f"wrote metrics.json to {args.output}" + (f"; its {figures} figures follow" if figures else ""))
        said.append(_verdict(m))
        sys.stdout.flush()

    try:
        api.simulate(
            chain,
            Path(args.output),
            controller=args.controller,
            duration=args.duration,
            seed=args.seed,
            progress=not args.quiet,
            overrides=overrides,
            plant=args.plant,
            precision=args.precision,
            target=args.target,
            without=args.without,
            on_metrics=report,
            **({"log": True} if args.log else {}),
            allow_unstable=args.allow_unstable,
        )
    except PlantError as exc:
        return _diverged(exc)
    return said[0]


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
        "torque_need_ratio",
        "status_errors",
    ):
        if key in m:
            print(f"  {key:<26} {m[key]:.4g}" if isinstance(m[key], float) else f"  {key:<26} {m[key]}")
        if key == "intention_error_ratio" and "intention" in m.get("acceptance", {}).get("criteria", {}):
            from mrmgen.runtime.simulation.verdict import intention_summary

            print(f"  {'':<26} {intention_summary(m['acceptance']['criteria']['intention'])}")


def _cmd_run(args) -> int:
    """The main job on one configuration: derive, generate, build, verify, simulate; --set and
    --seed change the configuration before the first stage, as simulate's change it."""
    from mrmgen.api import run
    from mrmgen.config import with_overrides

    chain = _load(args.config)
    seed = {} if args.seed is None else {"simulation.seed": args.seed}  # simulate --seed: the same draw
    chain = with_overrides(chain, _set_overrides(chain, args.set, seed))
    try:
        result = run(
            chain,
            args.output,
            precision=args.precision,
            duration=args.duration,
            cc=args.cc,
            progress=not args.quiet,
            allow_unstable=args.allow_unstable,
            log=(lambda line: None) if args.quiet else print,
            warn=lambda w: _warn([f"{Path(args.config).name}: {w}"]),
        )
    except PlantError as exc:
        return _diverged(exc)
    if result.metrics is None:
        if args.quiet:  # the table that shows the mismatch was not printed
            print(result.report.table())
        print("not accepted: the generated C does not agree with the reference")
        return EXIT_MISMATCH
    if not args.quiet:
        _print_metrics(result.metrics)
        print(f"done: figures and metrics.json in {Path(args.output) / 'simulation'}")
    return _verdict(result.metrics)


def _cmd_campaign(args) -> int:
    from mrmgen import api

    api.campaign(
        _load(args.config),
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


def _cmd_tune(args) -> int:
    from mrmgen.api import tune

    result = tune(
        load(args.config),
        Path(args.output),
        args.budget,
        plants=args.plants,
        duration=args.duration,
        margin=args.margin,
        seed=args.seed,
        scheduler=args.scheduler,
        workers=args.workers,
        force=args.force,
        log=(lambda line: None) if args.quiet else (lambda line: print(line, file=sys.stderr)),
    )
    print(result.table())
    m = result.margins
    worst = ", ".join(f"{k} {v:.3g}" for k, v in m.items() if k != "status")
    print(f"wrote {result.path}: worst relative margins over {result.plants} plants: {worst}")
    print(f"status errors: {int(m['status'])}")
    if not result.accepted:
        print(
            "not accepted on every plant: see docs/tuning.md (longer --duration, larger --budget, the verdict's keys)"
        )
        return EXIT_MISMATCH
    if not result.met:
        print(f"accepted on every plant, below the target margin {result.target_margin:g}")
    else:
        print("accepted on every plant")
    return EXIT_OK


def _cmd_identify(args) -> int:
    from mrmgen import api
    from mrmgen.errors import LogError

    experiment = {"duration": args.duration, "seed": args.seed, "speed": args.speed, "amplitude": args.amplitude}
    given = [f"--{k}" for k, v in experiment.items() if v is not None] + (["--set"] if args.set else [])
    if given and not args.excite:
        raise UsageError(f"identify: {', '.join(given)} go with --excite (they describe the experiment)")
    options: dict = {k: v for k, v in experiment.items() if v is not None}
    chain = _load(args.config)
    if args.set:
        options["overrides"] = _set_overrides(chain, args.set)
    if args.dead_band is not None:
        options["dead_band"] = args.dead_band
    try:
        result = api.identify(args.log, chain, args.output, force=args.force, excite=args.excite, **options)
    except LogError as exc:
        raise UsageError(str(exc)) from None
    except PlantError as exc:
        return _diverged(exc)
    if args.excite:
        print(f"wrote {args.log}: the identification experiment on the simulated plant")
    print(result.table())
    _warn(result.warnings)
    changed = sum(len(j.identified()) for j in result.joints)
    if args.output is not None:
        print(f"wrote {args.output}: {changed} values identified, the others as configured")
    return EXIT_OK


def _margin(text: str) -> float:
    """--margin: a relative margin in [0, 1)."""
    value = _nonneg(text)
    if not value < 1:
        raise argparse.ArgumentTypeError(f"must be in [0, 1), got {text}")
    return value


def _cmd_keys(args) -> int:
    from mrmgen.options import key_reference

    if args.config is None:
        print(key_reference())
        return EXIT_OK
    from mrmgen.codegen.controller_c import design_lines
    from mrmgen.design import designed_once

    lines = design_lines(designed_once(load(args.config)).designed)
    print(
        f"{Path(args.config).name}: the gains the design chose (mrmgen design CONFIG shows the design, docs/design.md)"
    )
    print("\n".join(lines) if lines else "none: the file writes every one of them")
    return EXIT_OK


def _cmd_design(args) -> int:
    import json

    from mrmgen import api
    from mrmgen.overrides import as_overrides, parse_assignment

    chain = _load(args.config)
    overrides = as_overrides(dict(parse_assignment(a, "--set") for a in args.set))
    try:
        d = api.design(chain, overrides, search=not args.no_search)
    except ConfigError as exc:
        if overrides and exc.key.split("[")[0] in {f"{s}.{k}" for s, v in overrides.items() for k in v}:
            raise UsageError(f"--set {exc.key}: {exc.problem}") from None
        raise
    if args.json:
        print(json.dumps(d.as_json(), indent=2, sort_keys=True))
    else:
        print(d.table())
    why = d.refusal()
    if why is not None:
        print(f"mrmgen: {'refused' if not d.feasible else 'predicted unstable'}: {why}", file=sys.stderr)
        return EXIT_MISMATCH
    return EXIT_OK


def _design_parser(sub) -> None:
    """Adds `mrmgen design` and its arguments to `sub`."""
    p = sub.add_parser(
        "design",
        help="the controller's design: every gain with its source and reason, feasibility, predicted stability",
    )
    p.add_argument("config", help="configuration file (TOML)")
    p.add_argument("--json", action="store_true", help="write the design as one JSON object to stdout")
    _set_argument(p, "override a key of an optional section, as simulate takes it (repeatable)")
    p.add_argument("--no-search", action="store_true", help="the rule's gains only, without the search")
    p.set_defaults(run=_cmd_design)


def _set_argument(p, help: str) -> None:
    p.add_argument("--set", action="append", default=[], metavar="KEY=VALUE", help=help)


def _allow_unstable(p) -> None:
    p.add_argument(
        "--allow-unstable",
        action="store_true",
        help="use gains the design predicts unstable (refused otherwise, exit 1)",
    )


def _derive_parser(sub) -> None:
    """Adds `mrmgen derive` and its arguments to `sub`."""
    p = sub.add_parser("derive", help="derive the symbolic model and print a readable summary")
    p.add_argument("config", help="configuration file (TOML)")
    p.add_argument("--latex", action="store_true", help="also print the expressions as LaTeX")
    p.set_defaults(run=_cmd_derive)


def _generate_parser(sub) -> None:
    """Adds `mrmgen generate` and its arguments to `sub`."""
    p = sub.add_parser("generate", help="write model C, controller C, build files and manifest")
    p.add_argument("config", help="configuration file (TOML)")
    _out(p, True, "DIR", "the generated folder (new, empty, or generated before)")
    p.add_argument("--precision", choices=("double", "float"), default="double", help="C floating-point type")
    p.add_argument("--target", choices=tuple(TARGETS), default=DEFAULT_TARGET, help="whose test programs target/ holds")
    _allow_unstable(p)
    p.set_defaults(run=_cmd_generate)


def _build_parser(sub) -> None:
    """Adds `mrmgen build` and its arguments to `sub`."""
    p = sub.add_parser("build", help="compile a generated folder into a static library")
    p.add_argument("folder", help="a generated folder (mrmgen generate)")
    p.add_argument("--target", choices=("host", *TARGETS), default="host", help="what to compile for (mrmgen targets)")
    p.add_argument("--cc", help="host compiler (default: $CC, gcc, clang)")
    p.set_defaults(run=_cmd_build)


def _verify_parser(sub) -> None:
    """Adds `mrmgen verify` and its arguments to `sub`."""
    p = sub.add_parser("verify", help="generate, compile and compare every function with the reference")
    p.add_argument(
        "source",
        metavar="CONFIG|FOLDER",
        help="a configuration file (generated first) or an existing generated folder (then with --config)",
    )
    p.add_argument("--config", metavar="CONFIG", help="the configuration a FOLDER was generated from")
    _out(p, False, "DIR", "keep the generated folder here (with CONFIG)")
    p.add_argument("--samples", type=_verify_samples, default=200, help="random states per function")
    p.add_argument("--seed", type=_seed, default=0, help="random state draw")
    p.add_argument("--cc", help="host compiler (default: $CC, gcc, clang)")
    p.add_argument(
        "--precision", choices=("double", "float"), default="double", help="the build to check (float: on the host)"
    )
    p.set_defaults(run=_cmd_verify)


def _target_test_parser(sub) -> None:
    """Adds `mrmgen target-test` and its arguments to `sub`."""
    p = sub.add_parser(
        "target-test",
        help="build the target test program for a target, run it on its emulator and compare with the reference",
    )
    p.add_argument("config", help="configuration file (TOML)")
    p.add_argument("--target", choices=tuple(TARGETS), default=DEFAULT_TARGET, help="where to run (mrmgen targets)")
    p.add_argument("--precision", choices=("double", "float", "both"), default="both", help="C floating-point type")
    p.add_argument("--keep", metavar="DIR", help="keep the generated folders here (DIR/double, DIR/float)")
    p.add_argument("--timeout", type=_duration, default=300.0, help="seconds QEMU may run")
    p.add_argument(
        "--clock-hz",
        type=_duration,
        help="target clock for the timing check of a step against T_s (default: the target's, mrmgen targets)",
    )
    p.set_defaults(run=_cmd_target_test)


def _targets_parser(sub) -> None:
    """Adds `mrmgen targets` and its arguments to `sub`."""
    p = sub.add_parser("targets", help="list the targets: CPU, FPU, board, clock, what the test program counts")
    p.set_defaults(run=_cmd_targets)


def _buses_parser(sub) -> None:
    """Adds `mrmgen buses` and its arguments to `sub`."""
    p = sub.add_parser("buses", help="list the buses of the module layout; with CONFIG, its messages' bus time on each")
    p.add_argument(
        "config", nargs="?", help="a configuration: the bytes, frames and bus time of its messages per period"
    )
    p.add_argument("--precision", choices=("double", "float"), default="double", help="C floating-point type")
    p.set_defaults(run=_cmd_buses)


def _import_urdf_parser(sub) -> None:
    """Adds `mrmgen import-urdf` and its arguments to `sub`."""
    p = sub.add_parser("import-urdf", help="turn the chain between two links of a URDF into a configuration")
    p.add_argument("urdf", help="the URDF file")
    p.add_argument("--list", action="store_true", help="print the URDF's links and joints as a tree, and stop")
    p.add_argument("--base", metavar="LINK", help="the link the chain starts from (required unless --list)")
    p.add_argument("--tip", metavar="LINK", help="the link the chain ends at (required unless --list)")
    p.add_argument(
        "--tool",
        type=float,
        nargs=3,
        metavar=("X", "Y", "Z"),
        help="interaction point in the tip link frame (m) (default: the tip link's origin, or its centre of mass "
        "where the origin lies on the last joint's axis)",
    )
    p.add_argument(
        "--rotor-inertia", type=_positive, nargs="+", metavar="I_M", help="I_m (kg m^2): one for all or one each"
    )
    p.add_argument("--gear-ratio", type=_positive, nargs="+", metavar="BETA", help="beta: one for all or one each")
    p.add_argument(
        "--friction",
        type=_nonneg,
        nargs="+",
        metavar="F",
        help="nominal motor-side friction FB FC FS FT (f_b f_c f_s f_t): 4 values for all joints or 4 per joint",
    )
    p.add_argument("--no-urdf-dynamics", action="store_true", help="ignore the URDF's <dynamics damping friction>")
    p.add_argument("--name", help="robot name (a C identifier); default from the URDF")
    _out(p, False, "CONFIG.toml", "write here instead of printing")
    p.add_argument("--force", action="store_true", help="let -o replace an existing file")
    p.set_defaults(run=_cmd_import_urdf)


def _assemble_parser(sub) -> None:
    """Adds `mrmgen assemble` and its arguments to `sub`."""
    p = sub.add_parser("assemble", help="print the per-joint configuration a module [assembly] expands to")
    p.add_argument("config", help="configuration file (TOML) with an [assembly] of modules")
    _out(p, False, "CONFIG.toml", "write here instead of printing")
    p.add_argument("--force", action="store_true", help="let -o replace an existing file (never an input)")
    p.set_defaults(run=_cmd_assemble)


def _export_mjcf_parser(sub) -> None:
    """Adds `mrmgen export-mjcf` and its arguments to `sub`."""
    p = sub.add_parser("export-mjcf", help="write the chain as a MuJoCo model (MJCF)")
    p.add_argument("config", help="configuration file (TOML)")
    _out(p, True, "ROBOT.xml", "the MJCF file to write")
    p.add_argument(
        "--seed",
        type=_seed,
        help="the true plant of this seed (misaligned axes, true friction and rotor inertia, as simulate "
        "draws them) instead of the nominal chain",
    )
    p.add_argument("--force", action="store_true", help="let -o replace an existing file (never the input)")
    p.set_defaults(run=_cmd_export_mjcf)


def _simulate_parser(sub) -> None:
    """Adds `mrmgen simulate` and its arguments to `sub`."""
    p = sub.add_parser("simulate", help="closed loop: plant, simulated human, controller; figures and metrics")
    p.add_argument("config", help="configuration file (TOML)")
    _out(p, True, "DIR", "metrics.json and the figures (new, empty, or written by simulate before)")
    p.add_argument(
        "--controller",
        choices=("python", "c", "target"),
        default="c",
        help="the compiled generated C controller (default), the Python reference, or the generated C on an "
        "emulated target (processor in the loop, --target)",
    )
    p.add_argument(
        "--target",
        choices=tuple(TARGETS),
        help=f"with --controller target: where the controller runs (default {DEFAULT_TARGET}; mrmgen targets)",
    )
    p.add_argument(
        "--precision", choices=("double", "float"), default="double", help="C floating-point type (c, target)"
    )
    p.add_argument("--duration", type=_duration, help="seconds (default: [simulation] duration)")
    p.add_argument("--seed", type=_seed, help="plant perturbation draw (default: [simulation] seed)")
    p.add_argument(
        "--quiet", action="store_true", help="print the verdict only (and warnings, errors); no progress bar"
    )
    p.add_argument(
        "--plant",
        choices=("compiled", "reference"),
        default="compiled",
        help="the compiled plant (default) or the reference plant (Pinocchio from Python)",
    )
    _set_argument(p, "override a key of an optional section, e.g. plant.coulomb_error=0.5 (repeatable)")
    p.add_argument(
        "--log",
        action="store_true",
        help="also write DIR/log.parquet: the sensor readings and commands, as mrmgen identify reads them",
    )
    p.add_argument(
        "--without",
        action="append",
        default=[],
        choices=tuple(PARTS),
        metavar="PART",
        help="switch a part of the controller off (repeatable): fuzzy (the term W2^T S1), adaptation (W2 frozen), "
        "intention (x_Hd held), idc (the coupling feed-forward), jtf (the joint torque feedback tau_c / beta)",
    )
    _allow_unstable(p)
    p.set_defaults(run=_cmd_simulate)


def _campaign_parser(sub) -> None:
    """Adds `mrmgen campaign` and its arguments to `sub`."""
    p = sub.add_parser("campaign", help="many seeded closed loops with keys drawn, on Dask; results.parquet")
    p.add_argument("config", help="configuration file (TOML): the nominal robot and scenario")
    _out(p, True, "DIR", "the campaign folder (new, empty, or a campaign to complete)")
    p.add_argument("--samples", type=_samples, required=True, help="number of samples (at most 100,000)")
    p.add_argument("--seed", type=_seed, default=0, help="the campaign's draw (default 0)")
    p.add_argument("--duration", type=_duration, help="simulated seconds per sample (default: [simulation] duration)")
    p.add_argument(
        "--vary",
        action="append",
        default=[],
        metavar="KEY=LO:HI|KEY=V1,V2,...",
        help="a key drawn per sample: uniform in a range, or one of a list (repeatable)",
    )
    p.add_argument("--scheduler", metavar="ADDRESS", help="a running Dask scheduler (default: a local cluster)")
    p.add_argument("--workers", type=_workers, help="local worker processes (default: one per core)")
    p.add_argument("--quiet", action="store_true", help="no progress bar")
    p.set_defaults(run=_cmd_campaign)


def _run_parser(sub) -> None:
    """Adds `mrmgen run` and its arguments to `sub`."""
    p = sub.add_parser("run", help="the main job: derive, generate, build, verify and simulate")
    p.add_argument("config", help="configuration file (TOML)")
    _out(p, True, "DIR", "DIR/generated, DIR/verify, DIR/simulation")
    p.add_argument("--precision", choices=("double", "float"), default="double", help="C floating-point type")
    p.add_argument("--duration", type=_duration, help="simulated seconds (default: [simulation] duration)")
    p.add_argument("--seed", type=_seed, help="plant perturbation draw (default: [simulation] seed), as simulate's")
    _set_argument(
        p,
        "override a key of an optional section before the first stage, as simulate takes it, e.g. "
        "human.stiffness=400 (repeatable; a [controller] or [intention] key changes the generated C)",
    )
    p.add_argument("--cc", help="host compiler (default: $CC, gcc, clang)")
    p.add_argument("--quiet", action="store_true", help="print the verdict only (and warnings, errors)")
    _allow_unstable(p)
    p.set_defaults(run=_cmd_run)


def _tune_parser(sub) -> None:
    """Adds `mrmgen tune` and its arguments to `sub`."""
    p = sub.add_parser("tune", help="search the controller gains in closed loop across plant perturbations, on Dask")
    p.add_argument("config", help="configuration file (TOML)")
    _out(p, True, "FILE", "the configuration with the [controller] table found (never the input)")
    p.add_argument("--budget", type=_budget, default=27, help="gain sets to try (successive halving)")
    p.add_argument("--plants", type=_plants, default=9, help="plant perturbations the final gain set is judged on")
    p.add_argument("--duration", type=_duration, help="simulated seconds per loop (default: [simulation] duration)")
    p.add_argument("--margin", type=_margin, default=0.2, help="relative margin to reach on every criterion")
    p.add_argument("--seed", type=_seed, default=0, help="the draw of the gain sets and plants")
    p.add_argument("--scheduler", metavar="ADDRESS", help="a running Dask scheduler (default: a local cluster)")
    p.add_argument("--workers", type=_workers, help="local worker processes (default: one per core)")
    p.add_argument("--force", action="store_true", help="let -o replace an existing file (never the input)")
    p.add_argument("--quiet", action="store_true", help="no line per rung")
    p.set_defaults(run=_cmd_tune)


def _identify_parser(sub) -> None:
    """Adds `mrmgen identify` and its arguments to `sub`."""
    p = sub.add_parser(
        "identify", help="estimate the joints' friction and rotor inertia from a logged experiment, write them back"
    )
    p.add_argument("log", metavar="LOG", help="the log: t, q_i, qd_i, tau_i, tau_c_i per joint (written with --excite)")
    p.add_argument("config", help="configuration file (TOML)")
    _out(p, False, "FILE", "the configuration with the identified values (never an input)")
    p.add_argument("--force", action="store_true", help="let -o (and --excite's LOG) replace an existing file")
    p.add_argument(
        "--excite",
        action="store_true",
        help="first run the identification experiment on the simulated plant and write its log to LOG",
    )
    p.add_argument("--duration", type=_duration, help="with --excite: seconds (default 60)")
    p.add_argument("--seed", type=_seed, help="with --excite: plant perturbation draw (default: [simulation] seed)")
    p.add_argument(
        "--speed", type=_positive, help="with --excite: peak joint speed, rad/s (default: 5 Stribeck velocities)"
    )
    p.add_argument("--amplitude", type=_positive, help="with --excite: joint motion amplitude, rad (default 0.5)")
    _set_argument(
        p, "with --excite: override a key of an optional section, e.g. plant.velocity_noise=0.01 (repeatable)"
    )
    p.add_argument(
        "--dead-band",
        type=_positive,
        metavar="RAD_S",
        help="leave out the samples slower than this (default: 0.03 rad/s or 3 x the speed noise, the larger)",
    )
    p.set_defaults(run=_cmd_identify)


def _keys_parser(sub) -> None:
    """Adds `mrmgen keys` and its arguments to `sub`."""
    p = sub.add_parser("keys", help="print every optional configuration key with its default")
    p.add_argument("config", nargs="?", help="a configuration: print the gains chosen for it from the arm, and why")
    p.set_defaults(run=_cmd_keys)


# the verbs in the order `mrmgen --help` lists them
_VERBS = (
    _design_parser,
    _derive_parser,
    _generate_parser,
    _build_parser,
    _verify_parser,
    _target_test_parser,
    _targets_parser,
    _buses_parser,
    _import_urdf_parser,
    _assemble_parser,
    _export_mjcf_parser,
    _simulate_parser,
    _campaign_parser,
    _run_parser,
    _tune_parser,
    _identify_parser,
    _keys_parser,
)


def parser() -> argparse.ArgumentParser:
    p = argparse.ArgumentParser(prog="mrmgen", description=__doc__.split("\n")[0], formatter_class=_Formatter)
    p.add_argument("--version", action="version", version=f"mrmgen {__version__}")
    sub = p.add_subparsers(dest="command", required=True, metavar="COMMAND", parser_class=_Parser)
    for add in _VERBS:
        add(sub)
    return p


def _file_system_message(exc: FileSystemError) -> str:
    """The path, what the system said, and why that is the file system's refusal."""
    why = _REFUSED.get(exc.errno or 0)
    text = f"{exc.strerror or exc}" + (f" ({why})" if why else "")
    return f"{exc.filename}: {text}" if exc.filename else text


@contextmanager
def _signals_stop() -> Iterator[None]:
    """SIGTERM and SIGHUP raise Terminated while the command runs, so that it cleans up as on
    Ctrl-C and exits 128 + the signal (the main thread only: where Python runs handlers)."""
    if threading.current_thread() is not threading.main_thread():
        yield
        return

    def stop(signum: int, _frame) -> None:
        raise Terminated(signum)

    saved = {s: signal.signal(s, stop) for s in (signal.SIGTERM, signal.SIGHUP)}
    try:
        yield
    finally:
        for s, handler in saved.items():
            signal.signal(s, handler)


def main(argv: list[str] | None = None) -> int:
    try:
        with _signals_stop():
            args = parser().parse_args(argv)
            return args.run(args)
    except (ConfigError, OutputDirError, NotGeneratedError, SimulationInputError, SchedulerError, UsageError) as exc:
        print(f"mrmgen: error: {exc}", file=sys.stderr)
        return EXIT_INPUT
    except BrokenPipeError:  # the reader went away (`mrmgen derive X | head`): stop quietly, as
        _silence_stdout()  # other commands do; the exit status of a process killed by SIGPIPE
        return EXIT_PIPE
    except OSError as exc:  # an output folder that cannot be written, a file gone meanwhile
        refused = file_system_error(exc)
        if refused is not None:  # full, read-only, noexec: the environment's, not the input's
            print(f"mrmgen: error: {_file_system_message(refused)}", file=sys.stderr)
            return EXIT_FILE_SYSTEM
        print(f"mrmgen: error: {exc}", file=sys.stderr)
        return EXIT_INPUT
    except BuildError as exc:
        print(f"mrmgen: error: {exc}", file=sys.stderr)
        return EXIT_BUILD
    except DesignRefused as exc:  # the arm cannot hold itself, or gains predicted unstable
        print(f"mrmgen: refused: {exc}", file=sys.stderr)
        return EXIT_MISMATCH
    except PlantError as exc:
        print(f"mrmgen: error: the simulated plant diverged: {exc}", file=sys.stderr)
        return EXIT_MISMATCH
    except Terminated as exc:  # SIGTERM, SIGHUP: stopped as by Ctrl-C
        return 128 + exc.signum
    except KeyboardInterrupt:
        return EXIT_INTERRUPT


if __name__ == "__main__":
    sys.exit(main())
