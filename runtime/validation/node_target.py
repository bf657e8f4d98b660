"""`target-test` of controller.layout = "modules": every node's test program on a target's emulator
against the host build of the same program (docs/targets.md).

The programs (`modules/target/` of a folder generated for the target) each link one node's
firmware alone and replay `recorded_node_inputs` as the bus brings them. This module builds them
with the target's compiler and, as the reference, with the host's; runs each on the emulator and
on the host; and compares what they print: the statuses, receive codes, message headers, STATE
bytes and counters exactly, the reals (torques, z, the TARGETs, the weights) to the central
controller's bound of the precision (target.py). The host build is the reference because the
modules on the ideal bus compute the central controller's numbers bit for bit on the host
(tests/test_module_firmware.py), and the central controller agrees with the Python reference.
"""

from __future__ import annotations

import shutil
import subprocess
import tempfile
from dataclasses import dataclass, field, replace
from pathlib import Path

import numpy as np

from mrmgen.config import Chain
from mrmgen.hazards import timing_warning
from mrmgen.runtime.build import BuildError, host_compiler, require_tool, run_command
from mrmgen.runtime.validation.floor import floor
from mrmgen.runtime.validation.target import (
    TargetReport,
    controller_tolerance,
    object_sizes,
    run_on_qemu,
)
from mrmgen.runtime.validation.verify import Row, Worst, relative_error, rows_table
from mrmgen.targets import DEFAULT_TARGET, TARGETS, Target, target
from mrmgen.toolchain import strict

# the reals of a module's step line and of each module's part of the head's
MODULE_REALS = ("tau", "z", "tau_jfl")
TARGET_REALS = ("q_d", "qd_d", "qdd_d", "tau_jf")


def host_target() -> Target:
    """This machine as a target of the Linux family: the reference build of the node programs."""
    return replace(
        TARGETS["aarch64-linux"], name="host", cc=host_compiler(), arch=(), libc=(), link=(), run=(), unit_per_tick=1.0
    )


@dataclass
class NodeReport:
    """One node's program on the target against its host build."""

    stem: str
    label: str  # "the head", "module 3"
    rows: list[Row] = field(default_factory=list)
    exact_ok: bool = True  # statuses, receive codes, headers, STATE bytes, counters as on the host
    exact_diff: str = ""  # the first that differs
    step_cost: float = float("nan")  # per step, in the target's unit
    period_cost: float = float("nan")  # the node's calls of a period: sense, receive, step
    stack_bytes: int = 0  # the deepest stack of a period
    state_bytes: int = 0
    footprint: dict[str, dict[str, int]] = field(default_factory=dict)  # per source: text, data, bss

    @property
    def ok(self) -> bool:
        return self.exact_ok and all(r.ok for r in self.rows)

    @property
    def flash(self) -> int:
        return sum(s["text"] + s["data"] for s in self.footprint.values())

    @property
    def static_ram(self) -> int:
        return sum(s["data"] + s["bss"] for s in self.footprint.values())


@dataclass
class NodesReport(TargetReport):
    """Every node of the module layout on one target: `rows` holds every node's rows (prefixed by
    the node), `cost_per_step` the costliest node's step, `step_stack_bytes` and `state_bytes`
    the largest node's; `fits` and the warnings judge each node's calls of a period."""

    nodes: list[NodeReport] = field(default_factory=list)

    @property
    def fits(self) -> bool:
        t = TARGETS[self.target]
        scale = 1.0 / self.clock_hz if t.counts_cycles else 1e-9
        return all(not node.period_cost * scale > self.sample_period for node in self.nodes)

    @property
    def warnings(self) -> list[str]:
        t = TARGETS[self.target]
        out = []
        for node in self.nodes:
            if t.counts_cycles:
                w = timing_warning(node.period_cost, self.clock_hz, self.sample_period)
                if w:
                    out.append(f"{node.label}: {w.replace('one controller step takes', 'its calls of a period take')}")
            elif node.period_cost * 1e-9 > self.sample_period:
                out.append(
                    f"{node.label}: its calls of a period take {node.period_cost / 1e3:.4g} us of emulated time on "
                    f"{t.board}, more than the sample period T_s = {self.sample_period * 1e3:g} ms"
                )
        return out

    def footprint_table(self) -> str:
        """Per node: flash (text + data), RAM (data + bss of its objects; its state struct and the
        deepest stack of a period on top), the cost of a step and of its calls of a period."""
        t = TARGETS[self.target]
        unit = "instr." if t.unit == "instructions" else t.unit
        lines = [
            f"{'node':<12} {'flash B':>8} {'RAM B':>6} {'state B':>8} {'stack B':>8} "
            f"{f'{unit}/step':>12} {f'{unit}/period':>14}  fits T_s",
        ]
        for node in self.nodes:
            scale = 1.0 / self.clock_hz if t.counts_cycles else 1e-9
            fits = "yes" if not node.period_cost * scale > self.sample_period else "NO"
            lines.append(
                f"{node.label:<12} {node.flash:>8} {node.static_ram:>6} {node.state_bytes:>8} {node.stack_bytes:>8} "
                f"{node.step_cost:>12.0f} {node.period_cost:>14.0f}  {fits} "
                f"({100 * node.period_cost * scale / self.sample_period:.3g} % at "
                + (f"{self.clock_hz / 1e6:g} MHz)" if t.counts_cycles else "emulated time)")
            )
        return "\n".join(lines)

    def table(self) -> str:
        t = TARGETS[self.target]
        lines = [f"{self.robot}'s {len(self.nodes)} nodes on {t.cpu} ({t.board}), {self.precision}"]
        for node in self.nodes:
            lines.append(f"\n{node.label} ({node.stem}): against its host build")
            lines.append(rows_table(node.rows, "output"))
            exact = "yes" if node.exact_ok else f"NO ({node.exact_diff})"
            lines.append(f"statuses, receive codes, message headers and bytes, counters as on the host: {exact}")
        lines.append(
            f"\nfootprint ({t.cc} -O2; RAM: data + bss, the state struct and the stack come on top) and cost "
            f"({t.unit}; a period: the node's sense, receive and step calls)"
        )
        lines.append(self.footprint_table())
        return "\n".join(lines)


def parse_node_output(text: str) -> dict:
    """What a node program printed: per-period lines by tag ("sense", "rx", "step": lists of
    token lists), "final" (the weights), and the summary numbers."""
    out: dict = {"sense": [], "rx": [], "step": [], "final": [], "counters": []}
    for line in text.splitlines():
        parts = line.split()
        if not parts:
            continue
        tag = parts[0]
        if tag in ("sense", "rx", "step"):
            out[tag].append(parts[1:])
        elif tag == "final":
            out["final"] = [float(v) for v in parts[1:]]
        elif tag == "counters":
            out["counters"] = [int(v) for v in parts[1:]]
        elif tag == "counter_ticks":
            out["step_ticks"], out["call_ticks"], out["steps"] = (int(v) for v in parts[1:4])
        elif tag in ("step_stack_bytes", "state_size"):
            out[tag] = int(parts[1])
        elif tag == "precision":
            out["precision"] = parts[1]
    return out


def split_step(parts: list[str], head: bool, n: int) -> tuple[list[str], list[float]]:
    """A step line's integer fields and reals: a module's (k, status, age | tau, z, tau_jfl); the
    head's (k, status, per module: code, node, status, seq | per module q_d, qd_d, qdd_d, tau_jf,
    then x_hd)."""
    if not head:
        return parts[:3], [float(v) for v in parts[3:]]
    ints, reals = parts[:2], []
    for j in range(n):
        chunk = parts[2 + 8 * j : 10 + 8 * j]
        ints += chunk[:4]
        reals += [float(v) for v in chunk[4:]]
    return ints, reals + [float(v) for v in parts[2 + 8 * n :]]


def _first_difference(got: dict, want: dict, head: bool, n: int) -> str:
    """'' when the exact parts agree; else the first that differs."""
    for tag in ("sense", "rx"):
        if len(got[tag]) != len(want[tag]):
            return f"{len(got[tag])} {tag} lines, the host {len(want[tag])}"
        for a, b in zip(got[tag], want[tag]):
            if a != b:
                return f"{tag} of period {b[0]}: {' '.join(a[1:])}, the host {' '.join(b[1:])}"
    if len(got["step"]) != len(want["step"]):
        return f"{len(got['step'])} steps, the host {len(want['step'])}"
    for a, b in zip(got["step"], want["step"]):
        ia, ib = split_step(a, head, n)[0], split_step(b, head, n)[0]
        if ia != ib:
            return f"step {b[0]}: status and headers {' '.join(ia[1:])}, the host {' '.join(ib[1:])}"
    if got["counters"] != want["counters"]:
        return f"counters {got['counters']}, the host {want['counters']}"
    return ""


def _groups(head: bool, n: int) -> list[tuple[str, list[int], list[str]]]:
    """The reals of a step line compared as one row each: (name, columns, a label per column)."""
    if not head:
        return [(k, [i], [k]) for i, k in enumerate(MODULE_REALS)]
    rows = [
        (f"TARGET {k}", list(range(i, 4 * n, 4)), [f"{k}[{j + 1}]" for j in range(n)])
        for i, k in enumerate(TARGET_REALS)
    ]
    return rows + [("x_hd", [4 * n, 4 * n + 1, 4 * n + 2], ["x_hd[x]", "x_hd[y]", "x_hd[z]"])]


def compare_node(
    stem: str, label: str, head: bool, n: int, got: dict, want: dict, precision: str, tolerance: float, wn: float = 0.0
) -> NodeReport:
    """One node's outputs on the target (`got`) against the host build's (`want`). The head's qd_d
    and qdd_d come from q_t through the reference filter (critically damped at `wn`): an error of
    q_t within q_d's bound reaches them times the filter's gains, wn and wn^2, so theirs is q_d's
    times those (the bound of qdd_d = wn^2 (q_t - q_d) - 2 wn qd_d is not its own size's: the
    difference cancels)."""
    report = NodeReport(stem, label)
    report.exact_diff = _first_difference(got, want, head, n)
    report.exact_ok = not report.exact_diff
    steps = len(want["step"])
    if len(got["step"]) == steps > 0:
        g = np.array([split_step(p, head, n)[1] for p in got["step"]])
        w = np.array([split_step(p, head, n)[1] for p in want["step"]])
        q_d = float(np.max(np.abs(w[:, 0 : 4 * n : 4]), initial=0.0)) if head else 0.0
        gain = {"TARGET qd_d": wn, "TARGET qdd_d": wn * wn}
        for name, cols, labels in _groups(head, n):
            size = max(float(np.max(np.abs(w[:, cols]), initial=0.0)), gain.get(name, 0.0) * q_d)
            report.rows.append(_row(name, g[:, cols], w[:, cols], labels, precision, tolerance, size))
    else:
        report.rows.append(Row("steps", len(got["step"]), float("inf"), tolerance, ratio=float("inf")))
    final = "W1" if head else "W2"
    if got["final"] and len(got["final"]) == len(want["final"]):
        a, b = np.array([got["final"]]), np.array([want["final"]])
        report.rows.append(_row(f"{final} after the run", a, b, None, precision, tolerance))
    else:
        report.rows.append(Row(f"{final} after the run", 0, float("inf"), tolerance, ratio=float("inf")))
    return report


def _row(name: str, got, want, labels, precision: str, tolerance: float, size: float | None = None) -> Row:
    """The worst step (row) of `got` against `want`: relative to the output's size over the run
    (or `size`), plus the precision's absolute floor at that size."""
    worst = Worst(0.0)
    size = float(np.max(np.abs(want), initial=0.0)) if size is None else size
    fl = float(floor(size, precision))
    for k in range(len(want)):
        worst.add(got[k], want[k], tolerance * size + fl, f"step {k}", labels)
    row = worst.row(name, len(want))
    diff = float(np.max(np.abs(np.asarray(got) - np.asarray(want)), initial=0.0))
    row.tolerance, row.floor = tolerance, fl
    row.max_rel_error = diff / size if size > 0 else relative_error(got, want)
    return row


def build_node_programs(folder: Path, precision: str, cc: str, goal: str = "all") -> Path:
    """`make goal` in `folder/modules/target` (all: every node's test program; pil: its
    processor-in-the-loop program) with the strict flags, warnings as errors whatever the folder's
    Makefile says; returns that folder."""
    require_tool(cc)
    warn = " ".join(strict(precision))
    where = Path(folder) / "modules" / "target"
    run_command([require_tool("make"), "-s", "-B", "-C", str(where), f"WARN={warn}", goal])
    return where


def node_target_test(
    chain: Chain,
    precision: str = "double",
    work_dir: Path | None = None,
    timeout: float = 300.0,
    clock_hz: float | None = None,
    target_name: str | Target = DEFAULT_TARGET,
) -> NodesReport:
    """Generate for the target, build every node's test program for it and for the host, run each
    on the emulator and on the host, compare; footprint and cost per node."""
    from mrmgen.codegen.folder import generate_folder
    from mrmgen.codegen.modules_c import node_names
    from mrmgen.codegen.node_target_c import SUBFOLDER, node_label, node_target_sources
    from mrmgen.stimuli import recorded_node_inputs

    t = target(target_name)
    with tempfile.TemporaryDirectory(prefix="mrmgen-nodes-") as tmp:
        folder = Path(work_dir) if work_dir is not None else Path(tmp) / chain.name
        generate_folder(chain, folder, precision=precision, target_name=t)
        build_node_programs(folder, precision, t.cc)
        host = Path(tmp) / "host"
        shutil.copytree(folder / "modules", host / "modules", ignore=shutil.ignore_patterns("*.elf", "*.o", "*.a"))
        for rel, text in node_target_sources(chain, precision, host_target()).items():
            (host / rel).write_text(text)
        build_node_programs(host, precision, host_compiler())
        q = recorded_node_inputs(chain)["ctrl"]["q"]
        tolerance = controller_tolerance(chain, precision, q)
        report = NodesReport(chain.name, precision, target=t.name, clock_hz=t.clock_hz)
        for stem in node_names(chain):
            got = parse_node_output(run_on_qemu(folder / SUBFOLDER / f"{stem}_test.elf", timeout, t.name))
            want = parse_node_output(_run_host(host / SUBFOLDER / f"{stem}_test.elf", timeout))
            head = stem == f"{chain.name}_head"
            wn = chain.controller.reference_bandwidth
            node = compare_node(stem, node_label(chain, stem), head, chain.n, got, want, precision, tolerance, wn)
            steps = max(got.get("steps", 1), 1)
            node.step_cost = got.get("step_ticks", 0) * t.unit_per_tick / steps
            node.period_cost = got.get("call_ticks", 0) * t.unit_per_tick / steps
            node.stack_bytes, node.state_bytes = got.get("step_stack_bytes", 0), got.get("state_size", 0)
            node.footprint = object_sizes(folder, [f"modules/{stem}.c", f"modules/{stem}_model.c"], t.name)
            report.nodes.append(node)
        report.rows = [replace(r, function=f"{node.label}: {r.function}") for node in report.nodes for r in node.rows]
        report.statuses_ok = all(node.exact_ok for node in report.nodes)
        report.footprint = {src: sz for node in report.nodes for src, sz in node.footprint.items()}
        report.cost_per_step = max(node.step_cost for node in report.nodes)
        report.step_stack_bytes = max(node.stack_bytes for node in report.nodes)
        report.state_bytes = max(node.state_bytes for node in report.nodes)
        report.clock_hz = float(t.clock_hz if clock_hz is None else clock_hz)
        report.sample_period = float(chain.controller.sample_period)
        return report


def _run_host(elf: Path, timeout: float) -> str:
    """What a host build of a node program printed."""
    try:
        proc = subprocess.run([str(elf)], capture_output=True, text=True, timeout=timeout)
    except subprocess.TimeoutExpired:
        raise BuildError(f"{elf.name} (host build) did not finish within {timeout:.0f} s") from None
    if proc.returncode != 0 or "done" not in proc.stdout.split():
        tail = proc.stdout[-2000:] + proc.stderr
        raise BuildError(f"{elf.name} (host build) failed (exit {proc.returncode}):\n{tail}")
    return proc.stdout
