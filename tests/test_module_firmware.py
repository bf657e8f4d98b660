"""The firmware of controller.layout = "modules" (docs/bus.md): each node builds on its own with the
strict flags, its messages are what bus.h documents (checked with Python's struct and binascii's
CRC-CCITT, not with the generator's code), and with every message of a period delivered before
it is used the modules and the head give the central controller's torques on the same inputs.
"""

from __future__ import annotations

import binascii
import struct
import subprocess
from pathlib import Path

import numpy as np
import pytest
from conftest import EXAMPLE, ROOT, require_sanitizers

from mrmgen.codegen.folder import generated_files
from mrmgen.config import ConfigError, from_dict, load, with_overrides
from mrmgen.runtime.build import host_compiler
from mrmgen.runtime.ccontroller import cached_c_controller
from mrmgen.runtime.modules import IdealBus, cached_node_library, module_sources
from mrmgen.runtime.reference import ReferenceModel
from mrmgen.runtime.testdata.chains import random_chain, random_config
from mrmgen.status import NODE_STATUS, OK
from mrmgen.toolchain import strict

EQUIVALENCE = 1e-12  # max |tau_modules - tau_central| / max |tau_central| per step, double
STEPS = 3000


def modular(chain):
    return with_overrides(chain, {"controller": {"layout": "modules"}})


def _chains() -> dict:
    out = {p.stem: load(p) for p in sorted((ROOT / "examples").glob("*.toml"))}
    out.update({f"random{n}": random_chain(n, 60 + n, name=f"rnd{n}") for n in range(1, 8)})
    return out


CHAINS = _chains()


# ----------------------------------------------------------------------------- the generated folder


def test_the_layout_adds_modules_and_leaves_the_central_controller_as_it_was():
    chain = load(EXAMPLE)
    central, modules = generated_files(chain), generated_files(modular(chain))
    extra = sorted(set(modules) - set(central))
    firmware = [f for f in extra if not f.startswith("modules/target/")]  # modules/target/: tests/test_node_target.py
    assert all(f.startswith("modules/") for f in extra) and len(firmware) == 14  # bus.h, Makefile, 2 x 2 per node
    for f in central:
        if f != "manifest.json":
            assert modules[f] == central[f], f
    assert not any(f.startswith("modules/") for f in central)


def _compile_each_node(folder: Path, precision: str, cc: str) -> None:
    """Every node's sources alone into a shared object that may leave no symbol undefined."""
    nodes = sorted(p.stem for p in folder.glob("*.c") if not p.stem.endswith("_model"))
    assert len(nodes) >= 2
    for node in nodes:
        cmd = [cc, *strict(precision), "-O2", "-shared", "-fPIC", f"{node}.c", f"{node}_model.c"]
        cmd += ["-Wl,--no-undefined", "-lm", "-o", f"lib{node}.so"]
        r = subprocess.run(cmd, cwd=folder, capture_output=True, text=True)
        assert r.returncode == 0, f"{node} ({precision}, {cc}):\n{r.stderr}"


@pytest.mark.slow
@pytest.mark.parametrize("precision", ["double", "float"])
@pytest.mark.parametrize("key", ["paper_2dof", "paper_2dof_motor", "random1", "random7"])
def test_every_node_builds_on_its_own_with_the_strict_flags(tmp_path, key, precision):
    files = module_sources(modular(CHAINS[key]), precision)
    for name, text in files.items():
        (tmp_path / name).write_text(text)
    for cc in ("gcc", "clang"):
        _compile_each_node(tmp_path, precision, cc)
    r = subprocess.run(["make", "-s", "CFLAGS=-O2 -Werror"], cwd=tmp_path, capture_output=True, text=True)
    assert r.returncode == 0, r.stderr
    assert (
        len(list(tmp_path.glob("lib*_module*.a"))) == CHAINS[key].n
        and (tmp_path / f"lib{CHAINS[key].name}_head.a").exists()
    )


def test_a_chain_with_more_modules_than_the_header_can_name_is_refused():
    data = random_config(32, 1)
    data["controller"] = {"layout": "modules"}
    with pytest.raises(ConfigError) as e:
        from_dict(data)
    assert e.value.key == "controller.layout" and "31" in e.value.problem
    data["controller"] = {"layout": "central"}
    assert from_dict(data).n == 32


# ----------------------------------------------------------------------------- the messages


@pytest.fixture(scope="module")
def paper_nodes():
    chain = modular(load(EXAMPLE))
    return chain, IdealBus(cached_node_library(chain), chain, [0.4, 1.2])


def _crc(data: bytes) -> int:
    return binascii.crc_hqx(data, 0xFFFF)  # CRC-16/CCITT-FALSE


def test_the_state_message_is_laid_out_as_documented(paper_nodes):
    _, nodes = paper_nodes
    mod = nodes.modules[1]
    nodes.reset([0.4, 1.2])
    for seq, (q, qd) in enumerate([(0.5, -0.25), (1.0 / 3.0, 2.0)]):
        status, msg = mod.sense(q, qd, 0.1)
        kind_node, st, sq, gq, gqd, crc = struct.unpack("<BBHddH", msg)
        assert (kind_node >> 5, kind_node & 31, st, sq) == (1, 2, status, seq) and status == OK
        assert (gq, gqd) == (q, qd)
        assert crc == _crc(msg[:-2])
    status, msg = mod.sense(float("nan"), 0.0, 0.0)
    assert status == NODE_STATUS["NONFINITE_INPUT"] and msg[1] == status


def test_the_head_sends_each_module_its_target(paper_nodes):
    chain, nodes = paper_nodes
    nodes.reset([0.4, 1.2])
    for mod, q in zip(nodes.modules, (0.4, 1.2)):
        nodes.head.receive(mod.sense(q, 0.0, 0.0)[1])
    assert nodes.head.ready()
    status, targets = nodes.head.step([1.0, -2.0, 0.5])
    J = ReferenceModel(chain).jacobian(np.array([0.4, 1.2]))
    for i, msg in enumerate(targets):
        kind_node, st, seq, q_d, qd_d, qdd_d, tau_jf, crc = struct.unpack("<BBHddddH", msg)
        assert (kind_node >> 5, kind_node & 31, st, seq, status) == (2, i + 1, OK, 0, OK)
        assert crc == _crc(msg[:-2])
        assert tau_jf == pytest.approx(J[:, i] @ [1.0, -2.0, 0.5], rel=1e-12)
        assert np.isfinite([q_d, qd_d, qdd_d]).all()


def test_a_receiver_drops_corrupted_short_stale_and_foreign_messages(paper_nodes):
    _, nodes = paper_nodes
    nodes.reset([0.4, 1.2])
    for mod, q in zip(nodes.modules, (0.4, 1.2)):
        nodes.head.receive(mod.sense(q, 0.0, 0.0)[1])
    _, targets = nodes.head.step([0.0, 0.0, 0.0])
    mod1, mod2 = nodes.modules
    rx = {"USED": 0, "IGNORED": 1, "BAD_LENGTH": 2, "BAD_CRC": 3, "STALE": 4}
    bad = bytearray(targets[0])
    bad[7] ^= 0x10
    assert mod1.receive(bytes(bad)) == rx["BAD_CRC"]
    assert mod1.receive(targets[0][:-1]) == rx["BAD_LENGTH"]
    assert mod1.receive(targets[1]) == rx["IGNORED"]  # module 2's: no input of module 1
    assert mod2.receive(targets[0]) == rx["USED"]  # module 1's qdd_d: an input of module 2's IDC
    assert mod1.receive(targets[0]) == rx["USED"]
    assert mod1.receive(targets[0]) == rx["STALE"]  # the same sequence number again
    assert mod1.counters()["rx_bad"] == 2


def test_the_checksum_is_crc16_ccitt_false(tmp_path):
    """The generated CRC on the standard check input, and on message-like bytes against binascii."""
    files = module_sources(modular(load(EXAMPLE)))
    (tmp_path / "paper_2dof_bus.h").write_text(files["paper_2dof_bus.h"])
    rng = np.random.default_rng(0)
    data = bytes(rng.integers(0, 256, 37, dtype=np.uint8))
    body = ", ".join(str(b) for b in data)
    (tmp_path / "crc.c").write_text(
        '#include <stdio.h>\n#include "paper_2dof_bus.h"\n'
        f"static const uint8_t DATA[37] = {{{body}}};\n"
        "int main(void)\n{\n"
        '    printf("%u %u\\n", (unsigned)paper_2dof_bus_crc16((const uint8_t *)"123456789", 9),\n'
        "           (unsigned)paper_2dof_bus_crc16(DATA, 37));\n    return 0;\n}\n"
    )
    cc = host_compiler()
    subprocess.run([cc, *strict("double"), "crc.c", "-o", "crc"], cwd=tmp_path, check=True)
    got = subprocess.run([str(tmp_path / "crc")], capture_output=True, text=True, check=True).stdout.split()
    assert [int(v) for v in got] == [0x29B1, _crc(data)]


# ----------------------------------------------------------------------------- equivalence


def recorded_run(chain, steps: int, seed: int = 0) -> dict:
    """The central C controller in a stand-in loop: q follows its q_d through a 100 rad/s lag plus a
    disturbance, the human is a spring-damper (200 N/m, 10 N s/m) pulling toward a target a few mm
    from the tool's start. Returns the inputs it read, every step, and its torques."""
    ref, n, ts = ReferenceModel(chain), chain.n, chain.controller.sample_period
    rng = np.random.default_rng(seed)
    q0 = np.array(chain.simulation.initial_position, float)  # away from a singularity
    ctrl = cached_c_controller(chain, q0)
    x0, W2_0 = ref.fk(q0), ctrl.W2
    amp = 0.004 * rng.uniform(0.5, 1.0, 3)
    freq, ph = rng.uniform(0.2, 0.6, 3), rng.uniform(0, 2 * np.pi, 3)
    q, qd, wn = q0.copy(), np.zeros(n), 100.0
    rec: dict = {k: [] for k in ("q", "qd", "tau_c", "force", "tau", "status", "z")}
    for k in range(steps):
        t = k * ts
        force = 200.0 * (x0 + amp * (np.sin(2 * np.pi * freq * t + ph) - np.sin(ph)) - ref.fk(q))
        force -= 10.0 * ref.jacobian(q) @ qd
        qdd = wn * wn * (ctrl.desired()[0] - q) - 2 * wn * qd + 0.5 * np.sin(2 * np.pi * 3 * t + np.arange(n))
        tau_c = 0.05 * qdd + 0.3 * np.sin(2 * np.pi * 0.5 * t + np.arange(n))
        tau, status = ctrl.step(q, qd, tau_c, force)
        for key, v in zip(rec, (q, qd, tau_c, force, tau, status, ctrl.z)):
            rec[key].append(np.array(v, float))
        qd = qd + ts * qdd
        q = q + ts * qd
    out = {k: np.array(v) for k, v in rec.items()}
    out.update(q0=q0, W1=ctrl.W1, W2=ctrl.W2, W1_0=np.repeat(x0[:, None], ctrl.rules1, axis=1), W2_0=W2_0)
    return out


@pytest.mark.slow
@pytest.mark.parametrize("key", sorted(CHAINS))
def test_the_modules_on_an_ideal_bus_give_the_central_torques(key):
    """Every module's and the head's step on the inputs the central controller read in a loop,
    every message of the period delivered before it is used: the same torques to 1e-12 (they are
    the same operations on the same numbers; measured: 0, `pytest -s` prints it), with intention
    and adaptation active."""
    # the stand-in loop's joint speeds are not an arm's: IMPROV's module limit of 1.26 rad/s
    # (velocity_limit, from its modules.json) would report them IMPLAUSIBLE_INPUT and stop the law
    chain = with_overrides(modular(CHAINS[key]), {"controller": {"velocity_limit": [0.0] * CHAINS[key].n}})
    rec = recorded_run(chain, STEPS)
    nodes = IdealBus(cached_node_library(chain), chain, rec["q0"])
    worst = {"tau": 0.0, "z": 0.0}
    for k in range(STEPS):
        tau, status = nodes.step(rec["q"][k], rec["qd"][k], rec["tau_c"][k], rec["force"][k])
        assert status == rec["status"][k] == OK
        for name, got in (("tau", tau), ("z", nodes.z)):  # z: the law before the limits clamp it
            want = rec[name][k]
            worst[name] = max(worst[name], float(np.max(np.abs(got - want))) / max(float(np.max(np.abs(want))), 1e-300))
    print(f"{key}: worst relative difference from the central controller: tau {worst['tau']:.3g}, z {worst['z']:.3g}")
    assert worst["tau"] <= EQUIVALENCE and worst["z"] <= EQUIVALENCE, worst
    assert np.max(np.abs(nodes.W1 - rec["W1"])) <= EQUIVALENCE * np.max(np.abs(rec["W1"]))
    assert np.max(np.abs(nodes.W2 - rec["W2"])) <= EQUIVALENCE * np.max(np.abs(rec["W2"]))
    # the parts that make it a test of the whole law were at work: the estimate and the weights
    # moved, and most of the time the torque was within its limits (z, compared at every step, is
    # the law before they clamp it)
    assert np.max(np.abs(rec["W1"] - rec["W1_0"])) > 1e-3 and np.max(np.abs(rec["W2"] - rec["W2_0"])) > 1e-5
    limit = np.array(chain.controller.torque_limit)
    assert np.mean(np.any(np.abs(rec["tau"]) >= limit * (1 - 1e-9), axis=1)) < 0.5


@pytest.mark.slow
def test_the_ideal_cycle_runs_clean_under_sanitizers(tmp_path):
    """A C program that runs the period of docs/bus.md with every node (states, the head, targets
    to every module after each sender), under ASan and UBSan."""
    require_sanitizers()
    chain = modular(random_chain(3, 5, name="rnd3"))
    files = module_sources(chain)
    for name, text in files.items():
        (tmp_path / name).write_text(text)
    mods = range(1, 4)
    lines = ['#include <stdio.h>\n#include <math.h>\n#include "rnd3_head.h"']
    lines += [f'#include "rnd3_module{m}.h"' for m in mods]
    lines += ["static rnd3_head_state head;"] + [f"static rnd3_module{m}_state m{m};" for m in mods]
    lines += [
        "int main(void)",
        "{",
        "    const double q0[3] = {0.4, -0.4, 0.4};",
        "    uint8_t states[3][RND3_BUS_STATE_BYTES], targets[3][RND3_BUS_TARGET_BYTES];",
        "    double tau[3], sum = 0.0;",
        "    int k, i, bad = 0;",
        "    rnd3_head_init(&head, q0);",
    ]
    lines += [f"    rnd3_module{m}_init(&m{m}, q0[{m - 1}]);" for m in mods]
    lines += ["    for (k = 0; k < 2000; ++k) {", "        const double t = 1e-3 * k;"]
    sample = "q0[{j}] + 0.02 * sin(t + {m}), 0.02 * cos(t + {m}), 0.1"  # q, qd, tau_c of module m
    lines += [
        f"        bad |= rnd3_module{m}_sense(&m{m}, {sample.format(j=m - 1, m=m)}, states[{m - 1}]);" for m in mods
    ]
    lines += ["        for (i = 0; i < 3; ++i) {", "            rnd3_head_receive(&head, states[i], sizeof states[i]);"]
    lines += [f"            if (i < {m - 1}) rnd3_module{m}_receive(&m{m}, states[i], sizeof states[i]);" for m in mods]
    lines += ["        }", "        {", "            const double f[3] = {2.0 * sin(3.0 * t), 1.0, -0.5};"]
    lines += ["            bad |= rnd3_head_step(&head, f, targets);", "        }", "        for (i = 0; i < 3; ++i) {"]
    lines += [
        f"            if (i <= {m - 1}) rnd3_module{m}_receive(&m{m}, targets[i], sizeof targets[i]);" for m in mods
    ]
    lines += ["        }"]
    lines += [f"        bad |= rnd3_module{m}_step(&m{m}, {sample.format(j=m - 1, m=m)}, &tau[{m - 1}]);" for m in mods]
    lines += ["        sum += fabs(tau[0]) + fabs(tau[1]) + fabs(tau[2]);", "    }"]
    lines += ['    printf("%d %.17g\\n", bad, sum);', "    return 0;", "}"]
    (tmp_path / "cycle.c").write_text("\n".join(lines) + "\n")
    sources = ["cycle.c", "rnd3_head.c", "rnd3_head_model.c"] + [
        f"rnd3_module{m}{s}.c" for m in mods for s in ("", "_model")
    ]
    cc = host_compiler()
    san = ["-fsanitize=address,undefined", "-fno-sanitize-recover=all", "-g", "-O1"]
    r = subprocess.run(
        [cc, *strict("double"), *san, *sources, "-lm", "-o", "cycle"], cwd=tmp_path, capture_output=True, text=True
    )
    assert r.returncode == 0, r.stderr
    r = subprocess.run([str(tmp_path / "cycle")], capture_output=True, text=True)
    assert r.returncode == 0 and r.stderr == "", r.stderr
    bad, total = r.stdout.split()
    assert int(bad) == 0 and float(total) > 0.0


def test_a_node_whose_messages_stop_for_longer_than_its_timeout_stays_stopped(paper_nodes):
    """A module stepping with the target it holds: fine while it is at most `timeout` periods old,
    BUS_TIMEOUT (zero torque) beyond, and still after fresh targets, until init; its STATE then
    says BUS_TIMEOUT. The head alike with a module's states (the nodes initialised together:
    init restarts a node's sequence numbers, which its receivers would drop as old)."""
    _, nodes = paper_nodes
    timeout = NODE_STATUS["BUS_TIMEOUT"]
    nodes.reset([0.4, 1.2])
    nodes.set_timeout(3)
    mod1 = nodes.modules[0]

    def period(deliver: bool) -> tuple[int, float]:
        """A period of module 1's, its target delivered or not: (its status, its torque)."""
        for mod, q in zip(nodes.modules, (0.4, 1.2)):
            nodes.head.receive(mod.sense(q, 0.0, 0.0)[1])
        _, targets = nodes.head.step([0.0, 0.0, 0.0])
        if deliver:
            mod1.receive(targets[0])
        tau, status = mod1.step(0.4, 0.0, 0.0)
        assert status == OK or tau == 0.0
        return status, tau

    assert period(True)[0] == OK
    assert [period(False)[0] for _ in range(4)] == [OK, OK, OK, timeout]
    assert period(True)[0] == timeout and mod1.sense(0.4, 0.0, 0.0)[0] == timeout
    nodes.reset([0.4, 1.2])  # together: init restarts a node's sequence numbers
    nodes.set_timeout(3)
    assert period(True)[0] == OK
    for _ in range(4):  # module 2's states stop reaching the head
        nodes.head.receive(mod1.sense(0.4, 0.0, 0.0)[1])
        status, _ = nodes.head.step([0.0, 0.0, 0.0])
    assert status == timeout
    for mod, q in zip(nodes.modules, (0.4, 1.2)):
        nodes.head.receive(mod.sense(q, 0.0, 0.0)[1])
    assert nodes.head.step([0.0, 0.0, 0.0])[0] == timeout
