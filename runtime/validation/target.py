"""Run the generated target test program on QEMU's mps2-an386 and check it against the reference.

The program (generated into `target/` by `generate`) replays `recorded_inputs(chain)`; this
module builds it with arm-none-eabi-gcc, runs it under `qemu-system-arm -icount shift=0`,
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
from mrmgen.runtime.build import TARGETS, BuildError, compile_objects, require_tool, run_command
from mrmgen.runtime.build import object_sizes as text_data_bss
from mrmgen.runtime.controller import ReferenceController
from mrmgen.runtime.reference import ReferenceModel
from mrmgen.runtime.validation.verify import CHECKS, Row, relative_error, rows_table
from mrmgen.stimuli import recorded_inputs
from mrmgen.toolchain import QEMU_MPS2, STD

# Tolerances against the double reference (relative to the size of each output over the run).
# Float: single-precision rounding of the model's few dozen operations, and the float bound of
# the controller over a recorded sequence.
DOUBLE_TOLERANCE = 1e-9
MODEL_FLOAT_TOLERANCE = 1e-5
CONTROLLER_FLOAT_TOLERANCE = 1e-4

NS_PER_INSTRUCTION = 1.0  # -icount shift=0
SYSTICK_HZ = 25e6  # mps2-an386 system clock, SysTick's processor clock source
INSTRUCTIONS_PER_TICK = 1e9 / SYSTICK_HZ / NS_PER_INSTRUCTION


# the functions the target program evaluates: verify's checks but for kinematics (fk and jacobian
# cover it); matrices print column-major
MODEL_FUNCTIONS = {k: fn for k, fn in CHECKS.items() if k != "kinematics"}


@dataclass
class TargetReport:
    robot: str
    precision: str
    rows: list[Row] = field(default_factory=list)
    statuses_ok: bool = True
    instructions_per_step: float = float("nan")
    step_stack_bytes: int = 0
    state_bytes: int = 0
    footprint: dict[str, dict[str, int]] = field(default_factory=dict)

    @property
    def ok(self) -> bool:
        return self.statuses_ok and all(r.ok for r in self.rows)

    def table(self) -> str:
        lines = [f"{self.robot} on Cortex-M4 (QEMU mps2-an386), {self.precision}", rows_table(self.rows, "output")]
        lines.append(f"controller status codes as the reference: {'yes' if self.statuses_ok else 'NO'}")
        lines.append(
            f"instructions per controller step: {self.instructions_per_step:.0f}; "
            f"deepest stack of one step: {self.step_stack_bytes} B; state struct: {self.state_bytes} B"
        )
        return "\n".join(lines)


def _as_precision(x, precision: str) -> np.ndarray:
    x = np.asarray(x, dtype=float)
    return x.astype(np.float32).astype(float) if precision == "float" else x


def build_target_program(folder: Path) -> Path:
    """`make` in the generated target/ folder; returns the ELF."""
    cc = TARGETS["cortex-m4"].cc
    assert cc is not None  # the cross target always names its compiler
    require_tool(cc)
    run_command([require_tool("make"), "-s", "-C", str(Path(folder) / "target")])
    return Path(folder) / "target" / "target_test.elf"


def run_on_qemu(elf: Path, timeout: float = 300.0) -> str:
    require_tool("qemu-system-arm")
    try:
        proc = subprocess.run([*QEMU_MPS2, "-kernel", str(elf)], capture_output=True, text=True, timeout=timeout)
    except subprocess.TimeoutExpired:
        raise BuildError(f"{elf.name} did not finish on QEMU within {timeout:.0f} s") from None
    if proc.returncode != 0 or "done" not in proc.stdout:
        raise BuildError(f"{elf.name} failed on QEMU (exit {proc.returncode}):\n{proc.stdout[-2000:]}{proc.stderr}")
    return proc.stdout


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
        elif tag in ("systick_ticks",):
            out["ticks"], out["steps"] = int(parts[1]), int(parts[2])
        elif tag in ("step_stack_bytes", "state_size"):
            out[tag] = int(parts[1])
        elif tag == "precision":
            out["precision"] = parts[1]
        elif "_" in tag and len(parts) >= 3 and tag != "done":
            out["model"].setdefault(tag, []).append((int(parts[2]), [float(v) for v in parts[3:]]))
    return out


def compare(chain: Chain, precision: str, printed: dict) -> TargetReport:
    rec = recorded_inputs(chain)
    report = TargetReport(chain.name, precision)
    model_tol = DOUBLE_TOLERANCE if precision == "double" else MODEL_FLOAT_TOLERANCE
    ref = ReferenceModel(chain)
    samples = [{k: _as_precision(v, precision) for k, v in s.items()} for s in rec["model"]]
    for short, fn in MODEL_FUNCTIONS.items():
        rows = printed["model"].get(f"{chain.name}_{short}", [])
        worst = 0.0 if len(rows) == len(samples) else float("inf")
        for a, (rc, got) in zip(samples, rows):
            want = np.asarray(fn(ref, a), dtype=float).ravel(order="F")
            worst = max(worst, float("inf") if rc != 0 else relative_error(np.array(got), want))
        report.rows.append(Row(f"{chain.name}_{short}", len(rows), worst, model_tol))

    ctrl = {k: _as_precision(v, precision) for k, v in rec["ctrl"].items()}
    rc = ReferenceController(chain, _as_precision(rec["q0"], precision))
    want_tau, want_qd, want_xhd, want_status = [], [], [], []
    for k in range(len(ctrl["q"])):
        tau, status = rc.step(ctrl["q"][k], ctrl["qd"][k], ctrl["tau_c"][k], ctrl["force"][k])
        q_d, x_hd = rc.desired()
        want_tau.append(tau)
        want_qd.append(q_d)
        want_xhd.append(x_hd)
        want_status.append(status)
    outputs = np.array(printed["ctrl"])
    n = chain.n
    ctrl_tol = DOUBLE_TOLERANCE if precision == "double" else CONTROLLER_FLOAT_TOLERANCE
    steps = len(want_tau)
    if outputs.shape != (steps, 2 * n + 3):
        report.rows.append(Row("controller outputs", len(outputs), float("inf"), ctrl_tol))
    else:
        for label, cols, wanted in (
            ("controller tau", slice(0, n), want_tau),
            ("controller q_d", slice(n, 2 * n), want_qd),
            ("controller x_hd", slice(2 * n, 2 * n + 3), want_xhd),
        ):
            report.rows.append(Row(label, steps, relative_error(outputs[:, cols], np.array(wanted)), ctrl_tol))
    report.statuses_ok = printed["status"] == [int(s) for s in want_status]
    report.instructions_per_step = printed.get("ticks", 0) * INSTRUCTIONS_PER_TICK / max(printed.get("steps", 1), 1)
    report.step_stack_bytes = printed.get("step_stack_bytes", 0)
    report.state_bytes = printed.get("state_size", 0)
    return report


def object_sizes(folder: Path, sources: list[str]) -> dict[str, dict[str, int]]:
    """text/data/bss of each generated object compiled for Cortex-M4 as a user's firmware would."""
    m4 = TARGETS["cortex-m4"]
    with tempfile.TemporaryDirectory() as tmp:
        objs = compile_objects(folder, Path(tmp), cc=m4.cc, cflags=[*m4.cflags, STD], sources=sources)
        sizes = text_data_bss(objs, "arm-none-eabi-size")
    return {src: dict(zip(("text", "data", "bss"), row)) for src, row in zip(sources, sizes)}


def target_test(
    chain: Chain, precision: str = "double", work_dir: Path | None = None, timeout: float = 300.0
) -> TargetReport:
    """Generate, build for Cortex-M4, run under QEMU, compare with the Python reference."""
    from mrmgen.codegen.folder import generate_folder

    with tempfile.TemporaryDirectory() as tmp:
        folder = Path(work_dir) if work_dir is not None else Path(tmp) / chain.name
        generate_folder(chain, folder, precision=precision)
        elf = build_target_program(folder)
        report = compare(chain, precision, parse_output(run_on_qemu(elf, timeout)))
        report.footprint = object_sizes(folder, [f"{chain.name}_model.c", f"{chain.name}_controller.c"])
        return report
