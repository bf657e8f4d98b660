"""The generated controller executing on an emulated target, behind the Controller interface
(processor in the loop): `simulate --controller target`.

The target program (target/pil.c of a folder generated for the target) runs under the target's
emulator; each period `step` writes the sensor values to the named pipe pil.in and reads tau,
q_d, x_hd, z, W2, the status and the counter ticks of the step from pil.out (templates/target/
pil.c.j2 has the message layout). The host holds both pipes open read-write, so neither open
blocks and a target that dies is noticed by the reply's timeout rather than a hang.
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
from mrmgen.runtime.build import require_tool
from mrmgen.runtime.switches import FlagSwitches
from mrmgen.targets import DEFAULT_TARGET, Target, target

_CMD_STEP, _CMD_INIT, _CMD_QUIT = 0, 1, 2
REPLY_TIMEOUT_S = 60.0  # one step of the slowest target (software double) takes milliseconds


def build_pil_program(chain: Chain, folder: Path, precision: str, target_name: str | Target) -> Path:
    """Generate `chain`'s folder for the target and `make pil.elf` with the strict flags."""
    from mrmgen.codegen.folder import generate_folder
    from mrmgen.codegen.output_dir import locked
    from mrmgen.runtime.validation.target import build_target_program

    t = target(target_name)
    with locked(folder):  # from the generation to the program built
        generate_folder(chain, folder, precision=precision, target_name=t)
        return build_target_program(folder, precision, t, "pil.elf")


class TargetController(FlagSwitches):
    """The controller on `target_name`'s emulator; `costs` holds each step's counter value in the
    target's unit (instructions, or emulated ns where it counts time)."""

    kind = "target"  # as make_controller and Trajectory name it

    def __init__(
        self,
        chain: Chain,
        q0,
        target_name: str | Target = DEFAULT_TARGET,
        precision: str = "double",
        work_dir=None,
        **switches: bool,
    ):
        self.chain, self.n, self.target, self.precision = chain, chain.n, target(target_name), precision
        self._real = np.dtype({"double": "<f8", "float": "<f4"}[precision])
        self._tmp = None if work_dir is not None else tempfile.mkdtemp(prefix="mrmgen-pil-")
        folder = Path(work_dir) / chain.name if work_dir is not None else Path(str(self._tmp)) / chain.name
        elf = build_pil_program(chain, folder, precision, self.target)
        self._dir = elf.parent
        n = self.n
        self._out_reals = 3 * n + 3 + 25 * n
        self._reply_bytes = self._out_reals * self._real.itemsize + 8
        self.set_switches(**switches)  # every message carries them (_head)
        self.costs: list[float] = []
        self._last = np.zeros(self._out_reals)
        self._start(elf)
        self.reset(q0)

    def _start(self, elf: Path) -> None:
        for name in ("pil.in", "pil.out"):
            path = self._dir / name
            path.unlink(missing_ok=True)
            os.mkfifo(path)
        if self.target.run:  # an emulator (none for a program the host runs itself)
            require_tool(self.target.run[0])
        # read-write: neither open waits for the target, and a dead target cannot make them EOF
        self._fd_in = os.open(self._dir / "pil.in", os.O_RDWR)
        self._fd_out = os.open(self._dir / "pil.out", os.O_RDWR)
        self._log = open(self._dir / "pil.log", "wb")  # the program's own stdout (errors only)
        self._proc = subprocess.Popen(
            [*self.target.run, str(elf)], cwd=self._dir, stdin=subprocess.DEVNULL, stdout=self._log, stderr=self._log
        )
        quit_msg = np.zeros(3 * self.n + 3, self._real).tobytes() + self._head(_CMD_QUIT)
        self._finalizer = weakref.finalize(
            self, _stop, self._proc, self._fd_in, self._fd_out, self._log, self._tmp, quit_msg
        )

    def _head(self, cmd: int) -> bytes:
        return np.array([self._flags(), cmd], dtype="<u4").tobytes()

    def _send(self, values, cmd: int) -> None:
        os.write(self._fd_in, np.asarray(values, dtype=self._real).tobytes() + self._head(cmd))

    def _receive(self) -> bytes:
        data = b""
        deadline = time.monotonic() + REPLY_TIMEOUT_S
        while len(data) < self._reply_bytes:
            ready, _, _ = select.select([self._fd_out], [], [], 0.5)
            if ready:
                data += os.read(self._fd_out, self._reply_bytes - len(data))
            elif self._proc.poll() is not None or time.monotonic() > deadline:
                ended = self._proc.poll()  # before close() kills a program that still runs
                log = (self._dir / "pil.log").read_text(errors="replace")[-2000:]
                self.close()
                if ended is None:
                    why = f"did not answer within {REPLY_TIMEOUT_S:g} s"
                elif ended < 0:
                    why = f"was killed by signal {-ended}"
                else:
                    why = f"exited with status {ended}"
                raise BuildError(
                    f"the processor-in-the-loop program stopped answering on {self.target.board}: it {why}"
                    f"{': ' + log if log else ''}"
                )
        return data

    def close(self) -> None:
        """Stop the emulator and remove the temporary folder."""
        self._finalizer()

    # ------------------------------------------------------------------ the Controller interface
    def reset(self, q0) -> None:
        n = self.n
        self._send(np.concatenate([np.asarray(q0, float), np.zeros(2 * n + 3)]), _CMD_INIT)
        self._last = np.zeros(self._out_reals)

    def step(self, q, qd, tau_c, force):
        self._send(np.concatenate([q, qd, tau_c, force]), _CMD_STEP)
        data = self._receive()
        split = self._out_reals * self._real.itemsize
        self._last = np.frombuffer(data[:split], dtype=self._real).astype(float)
        status, ticks = int(np.frombuffer(data[split:], "<i4")[0]), int(np.frombuffer(data[split:], "<u4")[1])
        self.costs.append(ticks * self.target.unit_per_tick)
        return self._last[: self.n].copy(), status

    def desired(self):
        n = self.n
        return self._last[n : 2 * n].copy(), self._last[2 * n : 2 * n + 3].copy()

    @property
    def z(self):
        """z = ed + g e + tau_jfl of the last step (eq. 30)."""
        n = self.n
        return self._last[2 * n + 3 : 3 * n + 3].copy()

    @property
    def W2(self):
        n = self.n
        return self._last[3 * n + 3 :].reshape(n, 25).copy()

    def cost_summary(self) -> dict:
        """The measured cost per step against T_s at the target's clock (docs/targets.md): the
        worst step where the target counts instructions (repeatable), the median where it counts
        emulated time (whose worst is the host's scheduling, not the step)."""
        t, ts = self.target, float(self.chain.controller.sample_period)
        costs = np.asarray(self.costs, float)
        if not len(costs):
            costs = np.full(1, np.nan)
        judged = float(costs.max()) if t.counts_cycles else float(np.median(costs))
        seconds = judged / t.clock_hz if t.counts_cycles else judged * 1e-9
        return {
            "target": t.name,
            "precision": self.precision,
            "unit": t.unit,
            "steps": len(self.costs),
            "mean_per_step": float(costs.mean()),
            "median_per_step": float(np.median(costs)),
            "max_per_step": float(costs.max()),
            "clock_hz": t.clock_hz,
            "sample_period_s": ts,
            "fraction_of_period": seconds / ts,  # > 1: a step does not fit T_s
            "fraction_of": "worst step at the clock" if t.counts_cycles else "median step, emulated time",
        }


RUN_NAMES = {"figures", "controller", "target", "warnings"}  # metrics that name the run, not measure it


def metric_numbers(m: dict, prefix: str = "") -> dict[str, float]:
    """Every numeric value of a metrics dict by its dotted key, without RUN_NAMES: what a run on
    the target is compared on against the host-compiled controller's."""
    out: dict[str, float] = {}
    for k, v in m.items():
        if k in RUN_NAMES:
            continue
        if isinstance(v, dict):
            out.update(metric_numbers(v, f"{prefix}{k}."))
        elif isinstance(v, (int, float)) and not isinstance(v, bool):
            out[prefix + k] = float(v)
        elif isinstance(v, list) and all(isinstance(x, (int, float)) for x in v):
            out.update({f"{prefix}{k}[{i}]": float(x) for i, x in enumerate(v)})
    return out


def _stop(proc, fd_in, fd_out, log, tmp, quit_msg: bytes) -> None:
    try:
        if proc.poll() is None:
            try:
                os.write(fd_in, quit_msg)  # the program then reads a short message and ends
                proc.wait(timeout=2)
            except (OSError, subprocess.TimeoutExpired):
                proc.kill()
                proc.wait()
    finally:
        for fd in (fd_in, fd_out):
            try:
                os.close(fd)
            except OSError:
                pass
        log.close()
        if tmp is not None:
            shutil.rmtree(tmp, ignore_errors=True)
