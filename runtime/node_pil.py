"""Processor in the loop across emulated processors: every node of controller.layout = "modules"
(the head, each joint module) on its own emulator process, joined through the bus model of
runtime/simulation/bus_loop.py (`simulate --controller target`, docs/targets.md).

Each node's program (modules/target/<node>_pil.c of a folder generated for the target) serves the
node's calls over two named pipes, <node>.in and <node>.out, as the central controller's pil.c
does (runtime/pil.py): one request per call (init, sense, receive, step, flags, timeout), one
reply, which carries the node as it is after the call (the call's result and counter ticks, the
age of its target or whether the head is ready, its counters, its outputs). `TargetNodes` stands
where runtime.modules.Nodes stands in the bus loop, so the loop and its bus are the host's, and
what it reads between calls (internals, desired, ready, counters) needs no round trip.

Every emulator is stopped when the nodes are closed, and by a finalizer otherwise (at garbage
collection or exit): on success, on failure, on Ctrl-C and on SIGTERM (which `simulate` turns
into an exception, runtime/simulation/outdir.py). A node that dies or gives no reply within
REPLY_TIMEOUT_S raises a BuildError naming the node and its log, which is then kept.
"""

from __future__ import annotations

import os
import select
import shutil
import subprocess
import tempfile
import time
import weakref
from pathlib import Path

import numpy as np

from mrmgen.config import Chain
from mrmgen.errors import BuildError
from mrmgen.messages import STATE, TARGET
from mrmgen.runtime.build import require_tool
from mrmgen.runtime.modules import Nodes
from mrmgen.runtime.pil import REPLY_TIMEOUT_S as _CENTRAL_TIMEOUT
from mrmgen.runtime.pil import _stop
from mrmgen.targets import DEFAULT_TARGET, Target, target

STEP, INIT, QUIT, SENSE, RECEIVE, FLAGS, TIMEOUT = range(7)  # the commands of node_pil.c.j2
REPLY_TIMEOUT_S = _CENTRAL_TIMEOUT
_META = 6  # uint32s leading a reply: result, ticks, age or ready, counters[3]


class EmulatedNode:
    """One node's PIL program under the target's emulator: `call` sends a request, returns the reply."""

    def __init__(self, label: str, stem: str, elf: Path, t: Target, precision: str, nx: int, nv: int, out_bytes: int):
        self.label, self.stem, self.target = label, stem, t
        self.real = np.dtype({"double": "<f8", "float": "<f4"}[precision])
        self.nx, self.nv, self.out_bytes = nx, nv, out_bytes
        self.max_bytes = max(STATE.size(precision), TARGET.size(precision))
        self.reply_bytes = 4 * _META + nv * self.real.itemsize + out_bytes
        self.dir = elf.parent
        self.log_path = self.dir / f"{stem}_pil.log"
        for suffix in (".in", ".out"):
            path = self.dir / f"{stem}{suffix}"
            path.unlink(missing_ok=True)
            os.mkfifo(path)
        if t.run:
            require_tool(t.run[0])
        # read-write: neither open waits for the program, and a dead program cannot make them EOF
        self._fd_in = os.open(self.dir / f"{stem}.in", os.O_RDWR)
        self._fd_out = os.open(self.dir / f"{stem}.out", os.O_RDWR)
        self._log = open(self.log_path, "wb")  # the program's own output (errors only)
        self.proc = subprocess.Popen(
            [*t.run, str(elf)], cwd=self.dir, stdin=subprocess.DEVNULL, stdout=self._log, stderr=self._log
        )
        quit_msg = self.request(QUIT)
        self._finalizer = weakref.finalize(self, _stop, self.proc, self._fd_in, self._fd_out, self._log, None, quit_msg)
        self.failed = False

    def request(self, cmd: int, arg: int = 0, x=(), msg: bytes = b"") -> bytes:
        """The bytes of one request: command, argument, nx reals, the message padded."""
        reals = np.zeros(self.nx, self.real)
        reals[: len(x)] = x
        return np.array([cmd, arg], "<u4").tobytes() + reals.tobytes() + msg.ljust(self.max_bytes, b"\0")

    def call(self, cmd: int, arg: int = 0, x=(), msg: bytes = b"") -> tuple[np.ndarray, np.ndarray, bytes]:
        """One call: (the reply's 6 uint32s, its reals, its message bytes)."""
        os.write(self._fd_in, self.request(cmd, arg, x, msg))
        data = b""
        deadline = time.monotonic() + REPLY_TIMEOUT_S
        while len(data) < self.reply_bytes:
            ready, _, _ = select.select([self._fd_out], [], [], 0.5)
            if ready:
                data += os.read(self._fd_out, self.reply_bytes - len(data))
            elif self.proc.poll() is not None or time.monotonic() > deadline:
                self._fail()
        meta = np.frombuffer(data[: 4 * _META], "<u4")
        split = 4 * _META + self.nv * self.real.itemsize
        return meta, np.frombuffer(data[4 * _META : split], self.real).astype(float), data[split:]

    def _fail(self) -> None:
        code = self.proc.poll()
        why = f"exited with status {code}" if code is not None else f"gave no reply within {REPLY_TIMEOUT_S:g} s"
        self.failed = True
        self.close()
        log = self.log_path.read_text(errors="replace")[-2000:].strip()
        raise BuildError(
            f"{self.label} ({self.stem}_pil.elf on {self.target.board}) stopped answering: it {why}; "
            f"its log: {self.log_path}" + (f"\n{log}" if log else " (empty)")
        )

    def close(self) -> None:
        """Stop the emulator: the QUIT request, a kill if it does not end within 2 s."""
        self._finalizer()


class TargetModule:
    """Module m on its emulator, with the calls of runtime.modules.Module."""

    def __init__(self, node: EmulatedNode, m: int):
        self.node, self.m = node, m
        self.costs: list[float] = []  # each step's ticks
        self.periods: list[float] = []  # the ticks of its calls since its last step, this one included
        self._pending = 0.0
        self._meta = np.zeros(_META, np.uint32)
        self._v = np.zeros(28)

    def _call(self, cmd: int, arg: int = 0, x=(), msg: bytes = b"") -> tuple[int, bytes]:
        self._meta, self._v, out = self.node.call(cmd, arg, x, msg)
        self._pending += float(self._meta[1])
        return int(self._meta[0].astype(np.int32)), out

    def reset(self, q0: float) -> None:
        self._call(INIT, x=[q0])
        self._restart()

    def _restart(self) -> None:
        """After init: no cost counted yet."""
        self.costs, self.periods, self._pending = [], [], 0.0

    def sense(self, q: float, qd: float, tau_c: float) -> tuple[int, bytes]:
        return self._call(SENSE, x=[q, qd, tau_c])

    def receive(self, msg: bytes) -> int:
        return self._call(RECEIVE, len(msg), msg=msg)[0]

    def step(self, q: float, qd: float, tau_c: float) -> tuple[float, int]:
        status, _ = self._call(STEP, x=[q, qd, tau_c])
        self.costs.append(float(self._meta[1]))
        self.periods.append(self._pending)
        self._pending = 0.0
        return float(self._v[0]), status

    def set_flags(self, flags: int) -> None:
        self._call(FLAGS, flags)

    def set_timeout(self, periods: int) -> None:
        self._call(TIMEOUT, periods)

    def internals(self) -> dict:
        """W2 (25), z and the age of the held target in periods, after the last call."""
        return {"w2": self._v[3:28].copy(), "z": float(self._v[1]), "age": int(self._meta[2])}

    def counters(self) -> dict[str, int]:
        return dict(zip(("rx_bad", "rx_lost", "timed_out"), (int(c) for c in self._meta[3:6])))


class TargetHead(TargetModule):
    """The head on its emulator, with the calls of runtime.modules.Head."""

    def __init__(self, node: EmulatedNode, n: int, target_bytes: int):
        super().__init__(node, 0)
        self.n, self.target_bytes = n, target_bytes
        self._v = np.zeros(n + 3)

    def reset(self, q0) -> None:
        self._call(INIT, x=[float(v) for v in q0])
        self._restart()

    def ready(self) -> bool:
        return bool(self._meta[2])

    def step(self, force) -> tuple[int, list[bytes]]:  # type: ignore[override]
        status, out = self._call(STEP, x=[float(v) for v in force])
        self.costs.append(float(self._meta[1]))
        self.periods.append(self._pending)
        self._pending = 0.0
        b = self.target_bytes
        return status, [out[i * b : (i + 1) * b] for i in range(self.n)]

    def desired(self) -> tuple[np.ndarray, np.ndarray]:
        return self._v[: self.n].copy(), self._v[self.n : self.n + 3].copy()


def build_pil_nodes(chain: Chain, folder: Path, precision: str, t: Target) -> Path:
    """Generate `chain`'s folder for the target and `make pil` in modules/target (strict flags)."""
    from mrmgen.codegen.folder import generate_folder
    from mrmgen.runtime.validation.node_target import build_node_programs

    generate_folder(chain, folder, precision=precision, target_name=t)
    return build_node_programs(folder, precision, t.cc, "pil")


class TargetNodes(Nodes):
    """The head and the modules, each on its own emulator of `target_name`; closed by `close`."""

    kind = "target"
    # the emulated nodes stand where the host library's do: the same calls
    head: TargetHead  # type: ignore[assignment]
    modules: list[TargetModule]  # type: ignore[assignment]

    def __init__(self, chain: Chain, q0, target_name: str | Target = DEFAULT_TARGET, precision="double", work_dir=None):
        from mrmgen.codegen.node_target_c import node_contexts

        self.chain, self.n, self.precision, self.target = chain, chain.n, precision, target(target_name)
        self.dtype = {"double": np.float64, "float": np.float32}[precision]
        self._tmp = None if work_dir is not None else tempfile.mkdtemp(prefix="mrmgen-nodes-pil-")
        folder = Path(work_dir if work_dir is not None else str(self._tmp)) / chain.name
        self._emulated: list[EmulatedNode] = []
        self._cleanup = weakref.finalize(self, _remove, self._emulated, self._tmp)
        where = build_pil_nodes(chain, folder, precision, self.target)
        n, t = chain.n, self.target
        self.modules = []
        for ctx in node_contexts(chain):
            elf = where / f"{ctx['stem']}_pil.elf"
            if ctx["head"]:
                out = n * TARGET.size(precision)
                node = EmulatedNode(ctx["label"], ctx["stem"], elf, t, precision, max(n, 3), n + 3, out)
                self.head = TargetHead(node, n, TARGET.size(precision))
            else:
                node = EmulatedNode(ctx["label"], ctx["stem"], elf, t, precision, 3, 28, STATE.size(precision))
                self.modules.append(TargetModule(node, ctx["m"]))
            self._emulated.append(node)
        self.reset(q0)

    def close(self) -> None:
        """Stop every emulator; remove the temporary folder unless a node failed (its log is there)."""
        self._cleanup()

    def cost_summary(self) -> dict:
        """Per node the measured cost of a step and of its calls of a period (sense, receive, step)
        against T_s at the target's clock; at the top, the node whose period comes closest to T_s."""
        t, ts = self.target, float(self.chain.controller.sample_period)
        per_node = {}
        nodes: list[TargetModule] = [self.head, *self.modules]
        for node in nodes:
            steps = np.array(node.costs or [np.nan]) * t.unit_per_tick
            periods = np.array(node.periods or [np.nan]) * t.unit_per_tick
            judged = float(periods.max()) if t.counts_cycles else float(np.median(periods))
            per_node[node.node.label] = {
                "steps": len(node.costs),
                "mean_per_step": float(steps.mean()),
                "median_per_step": float(np.median(steps)),
                "max_per_step": float(steps.max()),
                "mean_per_period": float(periods.mean()),
                "max_per_period": float(periods.max()),
                "fraction_of_period": (judged / t.clock_hz if t.counts_cycles else judged * 1e-9) / ts,
            }
        worst = max(per_node, key=lambda k: per_node[k]["fraction_of_period"])
        return {
            "target": t.name,
            "precision": self.precision,
            "unit": t.unit,
            "clock_hz": t.clock_hz,
            "sample_period_s": ts,
            "node": worst,
            **{k: v for k, v in per_node[worst].items()},
            "fraction_of": "a node's worst period of calls at the clock"
            if t.counts_cycles
            else "a node's median period of calls, emulated time",
            "nodes": per_node,
        }


def _remove(emulated: list[EmulatedNode], tmp) -> None:
    """Stop every node's emulator; remove `tmp` unless a node failed."""
    for node in emulated:
        node.close()
    if tmp is not None and not any(node.failed for node in emulated):
        shutil.rmtree(tmp, ignore_errors=True)
