"""Processor in the loop across emulated processors (docs/targets.md): every node of the module
layout on its own emulator, joined through the bus model, gives the host loop's metrics; every
emulator stops however the run ends; a node that stops answering is named, with its log."""

from __future__ import annotations

import math
import os
import shlex
import shutil
import signal
import subprocess
import sys
import time
from dataclasses import replace
from pathlib import Path

import numpy as np
import pytest
from conftest import EXAMPLE, ROOT, needs_target, require_sanitizers

import mrmgen.runtime.node_pil as node_pil
from mrmgen.config import load, with_overrides
from mrmgen.errors import BuildError
from mrmgen.runtime.node_pil import TargetNodes
from mrmgen.runtime.pil import metric_numbers
from mrmgen.runtime.simulation.metrics import metrics
from mrmgen.runtime.simulation.simulate import run
from mrmgen.runtime.validation.node_target import host_target
from mrmgen.targets import TARGETS

DURATION = 0.5  # s: 500 periods
BUS = {"kind": "can-fd", "latency_s": 0.001, "jitter_s": 0.0002, "loss": 0.02, "drift_ppm": 100.0}
LABELS = ["the head", "module 1", "module 2"]


def modular(chain, **bus):
    return with_overrides(chain, {"controller": {"layout": "modules"}, "bus": {**BUS, **bus}})


@pytest.fixture(scope="module")
def chain():
    return modular(load(EXAMPLE))


@pytest.fixture(scope="module")
def host_runs(chain):
    done = {}

    def get(precision):
        if precision not in done:
            done[precision] = run(chain, controller="c", precision=precision, duration=DURATION)
        return done[precision]

    return get


def _alive(pid: int) -> bool:
    try:
        with open(f"/proc/{pid}/stat") as f:
            return f.read().split()[2] != "Z"
    except OSError:
        return False


def _processes_under(path: Path) -> list[int]:
    """The processes whose command line names something under `path`."""
    out = []
    for entry in Path("/proc").iterdir():
        if entry.name.isdigit():
            try:
                cmd = (entry / "cmdline").read_bytes().replace(b"\0", b" ").decode(errors="replace")
            except OSError:
                continue
            if str(path) in cmd and _alive(int(entry.name)):
                out.append(int(entry.name))
    return out


@pytest.mark.target
@pytest.mark.slow
@pytest.mark.parametrize(
    "name,precision",
    [
        pytest.param("cortex-m4", "float", marks=needs_target("cortex-m4")),
        pytest.param("cortex-m4", "double", marks=needs_target("cortex-m4")),
        pytest.param("cortex-m7", "double", marks=needs_target("cortex-m7")),
    ],
)
def test_every_node_on_its_own_emulator_gives_the_host_loop(chain, host_runs, name, precision):
    """The same bus (latency, jitter, losses, drift: drawn on the host from the seed), the same
    verdict, every metric within 1 % of the host-compiled nodes'. What differs is the C library's
    exp, sin, cos, tanh in the last bit on some arguments (docs/targets.md)."""
    host = host_runs(precision)
    pil = run(chain, controller="target", target=name, precision=precision, duration=DURATION)
    assert pil.controller == "target" and host.controller == "c" and len(pil.t) == len(host.t)
    mh, mp = metrics(host), metrics(pil)
    assert mp["acceptance"]["verdict"] == mh["acceptance"]["verdict"]
    a, b = metric_numbers(mh), metric_numbers(mp)
    assert a.keys() == b.keys() and mp["bus"]["messages_lost"] > 0
    for k in a:
        assert math.isclose(b[k], a[k], rel_tol=0.01, abs_tol=1e-9), (k, a[k], b[k])
    assert np.array_equal(pil.status, host.status)
    cost = pil.timing["target"]
    assert cost["target"] == name and list(cost["nodes"]) == LABELS
    for label, node in cost["nodes"].items():  # every node stepped about once a period
        assert abs(node["steps"] - len(pil.t)) <= 5 and 100 < node["mean_per_step"] < node["mean_per_period"], label
    worst = max(cost["nodes"], key=lambda k: cost["nodes"][k]["fraction_of_period"])  # the node reported on top
    assert cost["node"] == worst and cost["fraction_of_period"] == cost["nodes"][worst]["fraction_of_period"] < 1


@pytest.mark.target
@needs_target("cortex-m4")
def test_one_emulator_per_node_stopped_on_close(chain):
    nodes = TargetNodes(chain, [0.3, 1.2], "cortex-m4", "float")
    tmp = Path(str(nodes._tmp))
    procs = [node.node.proc for node in (nodes.head, *nodes.modules)]
    try:
        assert len({p.pid for p in procs}) == 3 and all(p.poll() is None for p in procs)
        for node, proc in zip(("head", "module1", "module2"), procs):
            assert proc.args[0] == "qemu-system-arm" and proc.args[-1].endswith(f"paper_2dof_{node}_pil.elf")
        status, msg = nodes.modules[0].sense(0.3, 0.0, 0.0)
        assert status == 0 and msg[0] == (1 << 5 | 1) and nodes.head.receive(msg) == 0
    finally:
        nodes.close()
    assert all(p.poll() == 0 for p in procs)  # each ended on its QUIT, none was killed
    assert not tmp.exists()


@pytest.mark.target
@needs_target("cortex-m4")
def test_a_node_that_dies_is_named_with_its_log(chain):
    nodes = TargetNodes(chain, [0.3, 1.2], "cortex-m4", "float")
    tmp = Path(str(nodes._tmp))
    try:
        nodes.modules[1].node.proc.kill()
        with pytest.raises(BuildError, match=r"module 2 \(paper_2dof_module2_pil.elf on QEMU mps2-an386\)") as e:
            nodes.modules[1].sense(1.2, 0.0, 0.0)
        assert "exited with status -9" in str(e.value) and "its log: " in str(e.value)
        log = Path(str(e.value).split("its log: ")[1].split()[0])
        assert log.is_file() and log.name == "paper_2dof_module2_pil.log"
    finally:
        nodes.close()
    assert all(node.node.proc.poll() is not None for node in (nodes.head, *nodes.modules))
    assert log.is_file()  # kept for the user: the folder of a failed run stays
    shutil.rmtree(tmp)


@pytest.mark.target
@needs_target("cortex-m4")
def test_a_node_that_hangs_is_named_not_waited_for(chain, monkeypatch):
    monkeypatch.setattr(node_pil, "REPLY_TIMEOUT_S", 1.0)
    nodes = TargetNodes(chain, [0.3, 1.2], "cortex-m4", "float")
    tmp = Path(str(nodes._tmp))
    try:
        os.kill(nodes.head.node.proc.pid, signal.SIGSTOP)
        t0 = time.monotonic()
        with pytest.raises(BuildError, match="the head .* gave no reply within 1 s"):
            nodes.head.receive(bytes(14))
        assert time.monotonic() - t0 < 10
    finally:
        nodes.close()
    assert all(node.node.proc.poll() is not None for node in (nodes.head, *nodes.modules))
    shutil.rmtree(tmp)


@pytest.mark.target
@pytest.mark.slow
@needs_target("cortex-m4")
def test_a_failing_run_stops_every_emulator(tmp_path, chain):
    """Module 2's emulator ends after 3 s (a `timeout` around it): the loop's error names it, and
    the others, which would go on, are stopped: no process of the run is left."""
    t = TARGETS["cortex-m4"]
    qemu = shlex.join(t.run)
    script = f'case "$0" in *module2_pil.elf) exec timeout 3 {qemu} "$0";; *) exec {qemu} "$0";; esac'
    dying = replace(t, run=("sh", "-c", script))
    with pytest.raises(BuildError, match=r"module 2 \(paper_2dof_module2_pil.elf .*exited with status") as e:
        run(chain, controller="target", target=dying, precision="float", duration=30.0, work_dir=tmp_path)
    # while the error (and the loop's frames in its traceback) lives: stopped by the loop, not a finalizer
    assert e.tb is not None and _processes_under(tmp_path) == []


@pytest.mark.target
@pytest.mark.slow
@needs_target("cortex-m4")
@pytest.mark.parametrize("how", ["SIGTERM", "Ctrl-C"])
def test_sigterm_and_ctrl_c_stop_every_emulator(tmp_path, how):
    cfg = tmp_path / "robot.toml"
    cfg.write_text(EXAMPLE.read_text() + '\n[controller]\nlayout = "modules"\n\n[bus]\nkind = "can-fd"\n')
    env = {**os.environ, "PYTHONPATH": str(ROOT)}
    cmd = [sys.executable, "-m", "mrmgen.console", "simulate", str(cfg), "-o", str(tmp_path / "s")]
    cmd += ["--controller", "target", "--precision", "float", "--duration", "60", "--quiet"]
    proc = subprocess.Popen(cmd, env=env, stdout=subprocess.PIPE, stderr=subprocess.PIPE, start_new_session=True)
    try:
        deadline, emulators = time.monotonic() + 240, []
        while time.monotonic() < deadline and len(emulators) < 3:
            time.sleep(0.5)
            emulators = [p for p in _children(proc.pid) if "_pil.elf" in _cmdline(p)]
            assert proc.poll() is None, proc.communicate()
        assert len(emulators) == 3
        time.sleep(1.0)  # in the loop
        if how == "SIGTERM":
            proc.send_signal(signal.SIGTERM)
        else:  # the terminal's Ctrl-C reaches the whole process group, the emulators too
            os.killpg(proc.pid, signal.SIGINT)
        proc.communicate(timeout=60)
    finally:
        if proc.poll() is None:
            os.killpg(proc.pid, signal.SIGKILL)
            proc.wait()
    # 128 + the signal's number, handled as Ctrl-C is (docs/reference/exit-codes.md)
    assert proc.returncode == (143 if how == "SIGTERM" else 130), proc.returncode
    assert not any(_alive(p) for p in emulators)
    assert not (tmp_path / "s").exists()  # nothing half-written


def _children(pid: int) -> list[int]:
    out = []
    for entry in Path("/proc").iterdir():
        if entry.name.isdigit():
            try:
                stat = (entry / "stat").read_text()
            except OSError:
                continue
            if int(stat.rsplit(")", 1)[1].split()[1]) == pid:
                out.append(int(entry.name))
    return out


def _cmdline(pid: int) -> str:
    try:
        return Path(f"/proc/{pid}/cmdline").read_bytes().replace(b"\0", b" ").decode(errors="replace")
    except OSError:
        return ""


@pytest.mark.parametrize("cc", ["gcc", "clang"])
def test_the_node_programs_run_clean_under_sanitizers_on_the_host(tmp_path, chain, host_runs, cc):
    """Every node's pil.c and firmware built for the host with ASan and UBSan, each its own process,
    in the loop over the same bus: no finding, and the host library's loop to the bit (the
    requests and replies lose nothing)."""
    from mrmgen.runtime.build import SANITIZE

    if not shutil.which(cc):
        pytest.skip(f"{cc} not installed")
    require_sanitizers(cc)
    t = replace(host_target(), name=f"host-{cc}", cc=cc, link=(*SANITIZE, "-g"))
    nodes = TargetNodes(chain, chain.simulation.initial_position, t, "double", work_dir=tmp_path)
    try:
        pil = run(chain, controller=nodes, duration=DURATION)
    finally:
        nodes.close()
    for node in (nodes.head, *nodes.modules):
        assert node.node.proc.returncode == 0, node.node.log_path.read_text()
        assert node.node.log_path.read_text() == ""
    host = host_runs("double")
    for k in ("tau", "q", "qd", "q_d", "x_hat", "z", "w2", "status"):
        assert np.array_equal(getattr(pil, k), getattr(host, k)), k
    assert pil.settings["bus"] == host.settings["bus"]
