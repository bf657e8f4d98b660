"""Run the generated target test program on a target's emulator and check it against the reference.

The program (generated into `target/` by `generate`, for the target it names) replays
`recorded_inputs(chain)`; this module builds it with the target's compiler, runs it under the
target's emulator (mrmgen.targets: QEMU with -icount shift=0 where it counts instructions),
parses what it printed, and compares with `ReferenceModel` and `ReferenceController` fed the
same inputs (rounded to float first for a float build).
"""

from __future__ import annotations

import subprocess
import tempfile
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np

from mrmgen.config import Chain
from mrmgen.hazards import timing_warning
from mrmgen.runtime.build import BuildError, compile_objects, require_tool, run_command
from mrmgen.runtime.build import object_sizes as text_data_bss
from mrmgen.runtime.controller import ReferenceController
from mrmgen.runtime.reference import ReferenceModel
from mrmgen.runtime.validation.floor import EPS, floor, term_magnitudes
from mrmgen.runtime.validation.verify import (
    CHECKS,
    Row,
    Worst,
    as_precision,
    output_labels,
    relative_error,
    rows_table,
)
from mrmgen.stimuli import recorded_inputs
from mrmgen.targets import DEFAULT_TARGET, TARGETS, Target, target
from mrmgen.toolchain import STD, strict

# Tolerances against the double reference (docs/validation.md): relative to the size of each output
# over the run, plus an absolute floor. The model: single-precision rounding of its few dozen
# operations. The controller: its inverse kinematics solves (J J^T + lambda I) y = r every step, and
# a linear solve loses up to eps * cond(J J^T + lambda I) of relative accuracy; the recorded
# path's worst condition number, times CONDITIONING_FACTOR, bounds the relative error of every
# controller output (q_d, and tau through the impedance gains), with no step below TOLERANCE_MIN.
DOUBLE_TOLERANCE = 1e-9
MODEL_FLOAT_TOLERANCE = 1e-5
# measured in float, worst relative error / (eps * cond): 0.72 (anymal LF leg, cond 2150), 0.79 (RH
# leg, cond 61), 3.5 (a random 7-joint chain, cond 32, where other rounding dominates); 16 > 4 x 3.5
CONDITIONING_FACTOR = 16.0
TOLERANCE_MIN = {"double": DOUBLE_TOLERANCE, "float": 1e-4}


# the functions the target program evaluates: verify's checks but for kinematics (fk and jacobian
# cover it); matrices print column-major
MODEL_FUNCTIONS = {k: fn for k, fn in CHECKS.items() if k != "kinematics"}


@dataclass
class TargetReport:
    robot: str
    precision: str
    rows: list[Row] = field(default_factory=list)
    statuses_ok: bool = True
    step_stack_bytes: int = 0
    state_bytes: int = 0
    footprint: dict[str, dict[str, int]] = field(default_factory=dict)
    clock_hz: float = TARGETS[DEFAULT_TARGET].clock_hz
    sample_period: float = float("nan")
    target: str = DEFAULT_TARGET
    cost_per_step: float = float("nan")  # in the target's unit

    @property
    def instructions_per_step(self) -> float:
        """The cost per step where the target counts instructions, else NaN."""
        return self.cost_per_step if TARGETS[self.target].counts_cycles else float("nan")

    @property
    def fits(self) -> bool:
        """Whether a step fits in T_s: its instructions at clock_hz, or its emulated time."""
        t = TARGETS[self.target]
        seconds = self.cost_per_step / self.clock_hz if t.counts_cycles else self.cost_per_step * 1e-9
        return not seconds > self.sample_period

    @property
    def warnings(self) -> list[str]:
        """A step longer than T_s at clock_hz (docs/safety.md): the instructions QEMU counts are a
        lower bound of the cycles (no instruction takes less than one); where the target counts
        time (qemu-user), the emulated time against T_s."""
        t = TARGETS[self.target]
        if t.counts_cycles:
            w = timing_warning(self.cost_per_step, self.clock_hz, self.sample_period)
            return [w] if w else []
        if self.fits:
            return []
        return [
            f"one controller step takes {self.cost_per_step / 1e3:.4g} us of emulated time on {t.board}, "
            f"more than the sample period T_s = {self.sample_period * 1e3:g} ms"
        ]

    @property
    def ok(self) -> bool:
        return self.statuses_ok and all(r.ok for r in self.rows)

    def table(self) -> str:
        t = TARGETS[self.target]
        lines = [f"{self.robot} on {t.cpu} ({t.board}), {self.precision}", rows_table(self.rows, "output")]
        lines.append(f"controller status codes as the reference: {'yes' if self.statuses_ok else 'NO'}")
        lines.append(
            f"{t.unit} per controller step: {self.cost_per_step:.0f}; "
            f"deepest stack of one step: {self.step_stack_bytes} B; state struct: {self.state_bytes} B"
        )
        if t.counts_cycles:
            lines.append(
                f"at {self.clock_hz / 1e6:g} MHz: at least {self.cost_per_step / self.clock_hz * 1e6:.1f} us "
                f"per step, T_s = {self.sample_period * 1e6:g} us"
            )
        else:
            per_step = f"{self.cost_per_step / 1e3:.1f} us"
            lines.append(f"{per_step} per step on {t.board}, T_s = {self.sample_period * 1e6:g} us")
        return "\n".join(lines)


def precision_advice(reports: list[TargetReport]) -> list[str]:
    """For a double step that does not fit in T_s: the float build (its measured cost when it
    was run too) and the targets whose FPU computes double, where the paper's precision is
    hardware arithmetic."""
    advice = []
    for r in reports:
        if r.precision != "double" or r.fits:
            continue
        t = TARGETS[r.target]
        floats = [f for f in reports if f.precision == "float" and f.target == r.target]
        if floats and floats[0].fits:
            how = f"the float build fits: {floats[0].cost_per_step:.0f} {t.unit} per step"
        else:
            how = "try --precision float"
        if t.fpu != "double":
            doubles = [n for n, o in TARGETS.items() if o.fpu == "double" and o.counts_cycles and o.family == t.family]
            doubles = doubles or [n for n, o in TARGETS.items() if o.fpu == "double" and o.counts_cycles]
            how += f", or a target with a double-precision FPU ({', '.join(f'--target {n}' for n in doubles)})"
        advice.append(f"{r.robot}: the double step does not fit T_s on {r.target} ({t.fpu}-precision FPU); {how}")
    return advice


def build_target_program(
    folder: Path,
    precision: str = "double",
    target_name: str | Target = DEFAULT_TARGET,
    program: str = "target_test.elf",
) -> Path:
    """`make program` in the generated target/ folder with the library's strict flags (warnings as
    errors, whatever the folder's Makefile says); returns the ELF."""
    require_tool(target(target_name).cc)
    warn = " ".join(strict(precision))
    where = Path(folder) / "target"
    run_command([require_tool("make"), "-s", "-B", "-C", str(where), f"WARN={warn}", program], writes=where)
    return Path(folder) / "target" / program


def run_on_qemu(elf: Path, timeout: float = 300.0, target_name: str = DEFAULT_TARGET) -> str:
    """What the program printed, run under the target's emulator."""
    t = target(target_name)
    require_tool(t.run[0])
    try:
        proc = subprocess.run([*t.run, str(elf)], capture_output=True, text=True, timeout=timeout)
    except subprocess.TimeoutExpired:
        raise BuildError(f"{elf.name} did not finish on {t.run[0]} within {timeout:.0f} s") from None
    out = proc.stdout if t.output == "stdout" else proc.stderr
    if proc.returncode != 0 or "done" not in out.split():
        raise BuildError(f"{elf.name} failed on {t.run[0]} (exit {proc.returncode}):\n{out[-2000:]}{proc.stderr}")
    return out


def parse_output(text: str) -> dict:
    out: dict = {"model": {}, "ctrl": [], "status": []}
    for line in text.splitlines():
        parts = line.split()
        if not parts:
            continue
        tag = parts[0]
        if tag == "ctrl":
            out["status"].append(int(parts[2]))
            out["ctrl"].append([float(v) for v in parts[3:]])
        elif tag == "counter_ticks":
            out["ticks"], out["steps"] = int(parts[1]), int(parts[2])
        elif tag in ("step_stack_bytes", "state_size"):
            out[tag] = int(parts[1])
        elif tag == "precision":
            out["precision"] = parts[1]
        elif "_" in tag and len(parts) >= 3 and tag != "done":
            out["model"].setdefault(tag, []).append((int(parts[2]), [float(v) for v in parts[3:]]))
    return out


def ik_condition(chain: Chain, qs) -> float:
    """The worst condition number over `qs` of the matrix the IK step solves, J J^T + lambda I
    (lambda: the configured ik_damping, the smallest damping the step uses)."""
    ref = ReferenceModel(chain)
    lam = float(chain.controller.ik_damping)
    worst = 1.0
    for q in qs:
        # a chain of fewer than 3 joints moves in an n-dimensional range; J J^T is singular
        # across it by construction, and the residual never points there: its n values count
        sig = np.linalg.svd(np.asarray(ref.jacobian(q)), compute_uv=False)[: min(3, chain.n)]
        worst = max(worst, float((sig[0] ** 2 + lam) / (sig[-1] ** 2 + lam)))
    return worst


def controller_tolerance(chain: Chain, precision: str, qs) -> float:
    """The relative tolerance of the controller outputs on the path `qs` (see the constants)."""
    return max(TOLERANCE_MIN[precision], CONDITIONING_FACTOR * EPS[precision] * ik_condition(chain, qs))


def compare(chain: Chain, precision: str, printed: dict, target_name: str = DEFAULT_TARGET) -> TargetReport:
    rec = recorded_inputs(chain)
    t = target(target_name)
    report = TargetReport(chain.name, precision, target=t.name, clock_hz=t.clock_hz)
    model_tol = DOUBLE_TOLERANCE if precision == "double" else MODEL_FLOAT_TOLERANCE
    ref = ReferenceModel(chain)
    samples = [{k: as_precision(v, precision) for k, v in s.items()} for s in rec["model"]]
    for short, fn in MODEL_FUNCTIONS.items():
        rows = printed["model"].get(f"{chain.name}_{short}", [])
        worst = Worst(model_tol)
        floors = floor(term_magnitudes(chain, fn, samples), precision)
        for k, (a, (rc, got)) in enumerate(zip(samples, rows)):
            want_m = np.asarray(fn(ref, a), dtype=float)
            if rc != 0:
                worst.fail(f"sample {k}: status {rc}")
                break
            labels = output_labels(chain, want_m.shape)
            worst.add(np.array(got), want_m.ravel(order="F"), floors[k], f"sample {k}", labels)
        if len(rows) != len(samples):
            worst.fail(f"{len(rows)} of {len(samples)} samples printed")
        report.rows.append(worst.row(f"{chain.name}_{short}", len(rows)))

    ctrl = {k: as_precision(v, precision) for k, v in rec["ctrl"].items()}
    rc = ReferenceController(chain, as_precision(rec["q0"], precision))
    want_tau, want_qd, want_xhd, want_status = [], [], [], []
    for k in range(len(ctrl["q"])):
        tau, status = rc.step(ctrl["q"][k], ctrl["qd"][k], ctrl["tau_c"][k], ctrl["force"][k])
        q_d, x_hd = rc.desired()
        want_tau.append(tau)
        want_qd.append(q_d)
        want_xhd.append(x_hd)
        want_status.append(status)
    got = np.array(printed["ctrl"])
    n = chain.n
    ctrl_tol = controller_tolerance(chain, precision, ctrl["q"])
    steps = len(want_tau)
    names = [j.name for j in chain.joints]
    # absolute floors from each output's natural size: the torque limit, a half turn, the reach
    reach = sum(float(np.linalg.norm(j.origin_xyz)) for j in chain.joints) + float(np.linalg.norm(chain.tool_xyz))
    scales = {"tau": float(np.max(chain.controller.torque_limit)), "q_d": np.pi, "x_hd": reach}
    if got.shape != (steps, 2 * n + 3):
        report.rows.append(Row("controller outputs", len(got), float("inf"), ctrl_tol, ratio=float("inf")))
    else:
        for label, cols, want, comp in (
            ("tau", slice(0, n), np.array(want_tau), names),
            ("q_d", slice(n, 2 * n), np.array(want_qd), names),
            ("x_hd", slice(2 * n, 2 * n + 3), np.array(want_xhd), ["x", "y", "z"]),
        ):
            # the tolerance is relative to the output's size over the whole run, as before
            worst = Worst(0.0)
            bound_rel = ctrl_tol * float(np.max(np.abs(want), initial=0.0))
            fl = float(floor(scales[label], precision))
            for k in range(steps):
                worst.add(got[k, cols], want[k], bound_rel + fl, f"step {k}", [f"{label}[{c}]" for c in comp])
            row = worst.row(f"controller {label}", steps)
            row.tolerance, row.floor = ctrl_tol, fl
            row.max_rel_error = relative_error(got[:, cols], want)
            report.rows.append(row)
    report.statuses_ok = printed["status"] == [int(s) for s in want_status]
    report.cost_per_step = printed.get("ticks", 0) * t.unit_per_tick / max(printed.get("steps", 1), 1)
    report.step_stack_bytes = printed.get("step_stack_bytes", 0)
    report.state_bytes = printed.get("state_size", 0)
    return report


def object_sizes(folder: Path, sources: list[str], target_name: str = DEFAULT_TARGET) -> dict[str, dict[str, int]]:
    """text/data/bss of each generated object compiled for the target as a user's firmware would."""
    t = target(target_name)
    with tempfile.TemporaryDirectory() as tmp:
        objs = compile_objects(folder, Path(tmp), cc=t.cc, cflags=[*t.cflags, STD], sources=sources)
        sizes = text_data_bss(objs, t.size)
    return {src: dict(zip(("text", "data", "bss"), row)) for src, row in zip(sources, sizes)}


def target_test(
    chain: Chain,
    precision: str = "double",
    work_dir: Path | None = None,
    timeout: float = 300.0,
    clock_hz: float | None = None,
    target_name: str = DEFAULT_TARGET,
) -> TargetReport:
    """Generate, build for the target, run under its emulator, compare with the Python reference;
    the report's `warnings` say whether a step fits in T_s at `clock_hz` (default: the target's)."""
    from mrmgen.codegen.output_dir import locked

    if chain.controller.layout == "modules":  # every node's firmware on its own (node_target.py)
        from mrmgen.runtime.validation.node_target import node_target_test

        return node_target_test(chain, precision, work_dir, timeout, clock_hz, target_name)
    t: Target = target(target_name)
    with tempfile.TemporaryDirectory() as tmp:
        folder = Path(work_dir) if work_dir is not None else Path(tmp) / chain.name
        with locked(folder):  # from the generation to the last object measured
            return _test_folder(chain, folder, precision, t, timeout, clock_hz)


def _test_folder(chain: Chain, folder: Path, precision: str, t: Target, timeout: float, clock_hz) -> TargetReport:
    """target_test on the folder `folder` (locked by the caller)."""
    from mrmgen.codegen.folder import generate_folder

    generate_folder(chain, folder, precision=precision, target_name=t.name)
    elf = build_target_program(folder, precision, t.name)
    report = compare(chain, precision, parse_output(run_on_qemu(elf, timeout, t.name)), t.name)
    sources = [f"{chain.name}_model.c", f"{chain.name}_controller.c"]
    report.footprint = object_sizes(folder, sources, t.name)
    report.clock_hz = float(t.clock_hz if clock_hz is None else clock_hz)
    report.sample_period = float(chain.controller.sample_period)
    return report
