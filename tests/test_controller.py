"""The generated embedded controller against the Python reference, step by step.

The reference (mrmgen.runtime.controller) is written from docs/explanation/model.md, not from the templates. Both
are driven with the same input sequences: a closed-loop-like run (a plant that follows the
controller's q_d, a spring-like human pulling toward a moving target) and independent random
inputs. Inputs are float32 values, so the double and the float C see exactly what the reference
sees. Agreement: 1e-9 of the signal's peak in double; FLOAT_BOUND in float (measured, see there).
"""

from __future__ import annotations

import math
import multiprocessing
import re
import shutil
import subprocess
from concurrent.futures import ProcessPoolExecutor
from dataclasses import replace

import numpy as np
import pytest
from conftest import EXAMPLE, require_sanitizers, under_hash_seeds

from mrmgen.codegen.controller_c import controller_sources, table_i
from mrmgen.codegen.folder import generate_folder
from mrmgen.config import ConfigError, from_dict, load, with_overrides
from mrmgen.dynamics import pinocchio_model as pm
from mrmgen.options import Section
from mrmgen.runtime.build import compile_objects, compile_program, compile_shared
from mrmgen.runtime.ccontroller import CController
from mrmgen.runtime.controller import (
    BAD_INIT,
    IMPLAUSIBLE_INPUT,
    NONFINITE_INPUT,
    NONFINITE_INTERNAL,
    OK,
    ReferenceController,
    table_i_levels,
)
from mrmgen.runtime.testdata.chains import random_chain, random_config
from mrmgen.status import ALL_FLAGS, FLAGS, PARTS
from mrmgen.toolchain import strict

DOUBLE_BOUND = 1e-9
# float C vs the double reference, max |difference| / peak |reference| per signal, worst over
# both chains. Measured on these sequences (gcc -O2, x86-64): tau 1.1e-4 (closed loop) and
# 2.0e-4 (random), q_d 2.4e-5, x_hd 1.0e-6, W1 3.7e-5, W2 1.1e-3 (W2 integrates z S1 over
# 10,000 steps, and z = ed + g e carries the float rounding of e = q_d - q times g = 34). The
# bound leaves a factor of 4.5 on W2 and 25 on tau for other compilers and float libraries.
FLOAT_BOUND = 5e-3

STEPS_CLOSED = 10_000
STEPS_RANDOM = 2_000
HAVE_CLANG = shutil.which("clang") is not None

# nearly every test here reads the `work` fixture: it builds and replays every controller (minutes)
pytestmark = pytest.mark.slow


def _chain(key: str):
    return load(EXAMPLE) if key == "paper" else random_chain(7, 0)


def _q0(key: str) -> np.ndarray:
    q0 = np.array([0.4, 1.2]) if key == "paper" else np.linspace(0.3, -0.5, 7)
    return q0.astype(np.float32).astype(float)


def _f32(v) -> np.ndarray:
    return np.asarray(v, float).astype(np.float32).astype(float)


# ----------------------------------------------------------------------------- input sequences


def closed_loop_run(key: str, steps: int, seed: int = 0, **switches) -> dict:
    """The reference in a loop with a stand-in plant: q follows the controller's q_d through a
    100 rad/s critically damped lag plus a small disturbance; the human is a spring-damper
    (G_H = 200 N/m, C_H = 10 N s/m) pulling toward a target moving a few cm around x0."""
    chain, q0 = _chain(key), _q0(key)
    pc = pm.build_pinocchio(chain)
    rng = np.random.default_rng(seed)
    ref = ReferenceController(chain, q0, **switches)
    n, ts = chain.n, chain.controller.sample_period
    x0 = pm.fk(pc, q0)
    planar = np.allclose(pm.jacobian(pc, q0)[2], 0.0)
    amp = 0.04 * rng.uniform(0.5, 1.0, 3) * np.array([1.0, 1.0, 0.0 if planar else 1.0])
    freq, ph = rng.uniform(0.1, 0.4, 3), rng.uniform(0, 2 * np.pi, 3)
    q, qd, wn = q0.copy(), np.zeros(n), 100.0
    rec = {k: [] for k in ("q", "qd", "tau_c", "force", "tau", "status", "q_d", "x_hd")}
    for k in range(steps):
        t = k * ts
        x_h = x0 + amp * (np.sin(2 * np.pi * freq * t + ph) - np.sin(ph))
        force = 200.0 * (x_h - pm.fk(pc, q)) - 10.0 * pm.jacobian(pc, q) @ qd
        q_d = ref.desired()[0]
        qdd = wn * wn * (q_d - q) - 2 * wn * qd + 0.5 * np.sin(2 * np.pi * 3 * t + np.arange(n))
        tau_c = 0.05 * qdd + 0.3 * np.sin(2 * np.pi * 0.5 * t + np.arange(n))
        _record(rec, ref, [_f32(v) for v in (q, qd, tau_c, force)])
        qd = qd + ts * qdd
        q = q + ts * qd
    out = {k: np.array(v) for k, v in rec.items()}
    out.update(W1=ref.W1.copy(), W2=ref.W2.copy(), x0=ref.x0.copy())
    return out


def _record(rec: dict, ref, inputs) -> None:
    """One reference step on `inputs` (q, qd, tau_c, force), appended to the recording."""
    tau, status = ref.step(*inputs)
    for name, v in zip(("q", "qd", "tau_c", "force"), inputs):
        rec[name].append(v)
    rec["tau"].append(tau)
    rec["status"].append(status)
    q_d, x_hd = ref.desired()
    rec["q_d"].append(q_d)
    rec["x_hd"].append(x_hd)


def random_run(key: str, steps: int, seed: int = 1) -> dict:
    """Independent uniform inputs every step: the limits and projections are active."""
    chain, q0 = _chain(key), _q0(key)
    n = chain.n
    rng = np.random.default_rng(seed)
    ref = ReferenceController(chain, q0)
    rec = {k: [] for k in ("q", "qd", "tau_c", "force", "tau", "status", "q_d", "x_hd")}
    for _ in range(steps):
        _record(
            rec,
            ref,
            [
                _f32(rng.uniform(-np.pi, np.pi, n)),
                _f32(rng.uniform(-2, 2, n)),
                _f32(rng.uniform(-3, 3, n)),
                _f32(rng.uniform(-25, 25, 3)),
            ],
        )
    out = {k: np.array(v) for k, v in rec.items()}
    out.update(W1=ref.W1.copy(), W2=ref.W2.copy(), x0=ref.x0.copy())
    return out


def _job(args):
    kind, key, steps = args[:3]
    kw = args[3] if len(args) > 3 else {}
    return (closed_loop_run if kind == "closed" else random_run)(key, steps, **kw)


JOBS = {
    ("closed", "paper"): ("closed", "paper", STEPS_CLOSED),
    ("random", "paper"): ("random", "paper", STEPS_RANDOM),
    ("closed", "rnd7"): ("closed", "rnd7", STEPS_CLOSED),
    ("random", "rnd7"): ("random", "rnd7", STEPS_RANDOM),
    ("frozen", "paper"): ("closed", "paper", 1500, {"adaptation": False, "intention": False}),
}


# ----------------------------------------------------------------------------- the C side


def snapshot(c: CController) -> bytes:
    """The state's bytes but for the weight copies not in use: a step writes the adapted weights
    there as it goes, and they become current only if the step succeeds. Layout of the header:
    w1[2][3][rules1], w2[2][n][25], then unsigned int w1_cur, w2_cur."""
    raw, sz = bytearray(bytes(c._state)), np.dtype(c.dtype).itemsize
    w1, w2 = 3 * c.rules1 * sz, 25 * c.n * sz
    cur1, cur2 = np.frombuffer(bytes(raw[2 * (w1 + w2) : 2 * (w1 + w2) + 8]), np.uintc)
    assert {int(cur1), int(cur2)} <= {0, 1}
    spare1, spare2 = (1 - int(cur1)) * w1, 2 * w1 + (1 - int(cur2)) * w2
    raw[spare1 : spare1 + w1] = bytes(w1)
    raw[spare2 : spare2 + w2] = bytes(w2)
    return bytes(raw)


def replay(c: CController, run: dict, q0) -> dict:
    c.reset(q0)
    tau, status, q_d, x_hd = [], [], [], []
    for q, qd, tc, f in zip(run["q"], run["qd"], run["tau_c"], run["force"]):
        t, s = c.step(q, qd, tc, f)
        tau.append(t)
        status.append(s)
        a, b = c.desired()
        q_d.append(a)
        x_hd.append(b)
    w1, w2 = c.weights()
    return {
        "tau": np.array(tau),
        "status": np.array(status),
        "q_d": np.array(q_d),
        "x_hd": np.array(x_hd),
        "W1": w1,
        "W2": w2,
    }


def rel_err(a, ref) -> float:
    """max |a - ref| / peak |ref|, per column (signal), worst column."""
    a, ref = np.atleast_2d(a), np.atleast_2d(ref)
    peak = np.max(np.abs(ref), axis=0)
    peak = np.where(peak > 0, peak, 1.0)
    return float(np.max(np.max(np.abs(a - ref), axis=0) / peak))


# ----------------------------------------------------------------------------- fixtures


@pytest.fixture(scope="module")
def work(tmp_path_factory):
    """Reference runs in two worker processes while this process generates and compiles the C."""
    ctx = multiprocessing.get_context("fork" if "fork" in multiprocessing.get_all_start_methods() else "spawn")
    pool = ProcessPoolExecutor(max_workers=2, mp_context=ctx)
    order = [("closed", "rnd7"), ("closed", "paper"), ("random", "rnd7"), ("random", "paper"), ("frozen", "paper")]
    futures = {k: pool.submit(_job, JOBS[k]) for k in order}
    base = tmp_path_factory.mktemp("ctrl")
    libs = {}
    for key in ("paper", "rnd7"):
        chain = _chain(key)
        for prec in ("double", "float"):
            folder = base / f"{key}_{prec}"
            generate_folder(chain, folder, precision=prec)
            libs[key, prec] = (folder, compile_shared(folder, folder / "libctrl.so", cflags=["-O2"]))
    runs = {k: f.result() for k, f in futures.items()}
    pool.shutdown()
    return {"base": base, "libs": libs, "runs": runs}


def _controller(work, key, prec) -> CController:
    return CController(work["libs"][key, prec][1], _chain(key), _q0(key), prec)


# ----------------------------------------------------------------------------- agreement


@pytest.mark.parametrize("kind", ["closed", "random"])
@pytest.mark.parametrize("key", ["paper", "rnd7"])
@pytest.mark.parametrize("prec", ["double", "float"])
def test_c_matches_reference(work, key, kind, prec):
    run = work["runs"][kind, key]
    out = replay(_controller(work, key, prec), run, _q0(key))
    assert np.array_equal(out["status"], run["status"])
    assert np.all(run["status"] == OK)
    bound = DOUBLE_BOUND if prec == "double" else FLOAT_BOUND
    errs = {name: rel_err(out[name], run[name]) for name in ("tau", "q_d", "x_hd")}
    errs["W1"] = rel_err((out["W1"] - run["x0"][:, None]).T, (run["W1"] - run["x0"][:, None]).T)
    errs["W2"] = rel_err(out["W2"].T, run["W2"].T)
    print(f"{key} {kind} {prec}: " + ", ".join(f"{k} {v:.2e}" for k, v in errs.items()))
    assert max(errs.values()) <= bound, errs
    if kind == "closed":
        # a closed-loop-like run: the torque stays mostly inside the limits and the estimate moves
        limit = np.array(_chain(key).controller.torque_limit)
        assert np.mean(np.abs(run["tau"]) < limit) > 0.9
        assert np.ptp(run["x_hd"], axis=0).max() > 0.01


def test_switches_match_reference(work):
    """adaptation off: W2 frozen at Table I; intention off: x_hd held at x0 (C flags = 0)."""
    run = work["runs"]["frozen", "paper"]
    c = _controller(work, "paper", "double")
    c.adaptation = c.intention = False
    tau = np.array([c.step(q, qd, tc, f)[0] for q, qd, tc, f in zip(run["q"], run["qd"], run["tau_c"], run["force"])])
    assert rel_err(tau, run["tau"]) <= DOUBLE_BOUND
    w1, w2 = c.weights()
    chain = _chain("paper")
    scale = np.array(chain.controller.output_scale)[:, None]
    table_i = scale * table_i_levels().ravel()[None, :]
    assert np.array_equal(w2, table_i)
    assert np.array_equal(run["W2"], table_i)
    x0_c = c.desired()[1]
    # held at the tool point of q0 (an independent forward kinematics), while the same inputs
    # with the switches on move both: the switches, not an idle update, hold them
    x0 = pm.fk(pm.build_pinocchio(chain), _q0("paper"))
    np.testing.assert_allclose(run["x0"], x0, rtol=0, atol=1e-12)
    assert np.all(run["x_hd"] == run["x0"])
    np.testing.assert_allclose(x0_c, run["x0"], rtol=0, atol=1e-15)
    on = _controller(work, "paper", "double")
    on.adaptation = on.intention = True
    for q, qd, tc, f in zip(run["q"], run["qd"], run["tau_c"], run["force"]):
        on.step(q, qd, tc, f)
    assert np.max(np.abs(on.weights()[1] - table_i)) > 1e-6
    assert np.max(np.abs(on.desired()[1] - x0)) > 1e-6
    assert np.all(w1 == x0_c[:, None])


@pytest.mark.parametrize("part", ["fuzzy", "idc", "jtf"])
def test_a_part_switched_off_matches_the_reference_and_changes_the_torque(work, part):
    """--without PART: the C step with the part's flag cleared follows the Python reference with
    the same switch off, on the recorded inputs of the 7-joint closed run (skewed axes: a coupling
    L_hat to feed forward), and the torque differs from the full law's: the switch removes a part
    that acts."""
    run = work["runs"]["closed", "rnd7"]
    chain, q0 = _chain("rnd7"), _q0("rnd7")
    c = _controller(work, "rnd7", "double")
    c.set_switches(**{part: False})
    ref = ReferenceController(chain, q0, **{part: False})
    rec: dict = {k: [] for k in ("q", "qd", "tau_c", "force", "tau", "status", "q_d", "x_hd")}
    for inputs in zip(run["q"], run["qd"], run["tau_c"], run["force"]):
        _record(rec, ref, inputs)
    expected = {k: np.array(v) for k, v in rec.items()}
    got = replay(c, run, q0)
    assert np.all(got["status"] == OK) and np.array_equal(got["status"], expected["status"])
    assert rel_err(got["tau"], expected["tau"]) <= DOUBLE_BOUND
    assert rel_err(got["x_hd"], expected["x_hd"]) <= DOUBLE_BOUND
    assert c.flags_word() == ALL_FLAGS & ~FLAGS[PARTS[part]]
    # the full law on the same inputs: the part moves the torque by a visible share of its range
    change = np.max(np.abs(expected["tau"] - run["tau"])) / np.max(np.abs(run["tau"]))
    assert change > 1e-4, (part, change)


# ----------------------------------------------------------------------------- safety


@pytest.mark.parametrize("key", ["paper", "rnd7"])
def test_limits_and_weight_bounds(work, key):
    """Over the random run (limits active): |tau| <= limit, |dtau| <= rate T_s, weights projected."""
    chain = _chain(key)
    c = chain.controller
    run = work["runs"]["random", key]
    for prec in ("double", "float"):
        ctl = _controller(work, key, prec)
        out = replay(ctl, run, _q0(key))
        eps = 1e-12 if prec == "double" else 1e-6
        lim, step = np.array(c.torque_limit), np.array(c.torque_rate_limit) * c.sample_period
        assert np.all(np.abs(out["tau"]) <= lim * (1 + eps))
        dtau = np.diff(np.vstack([np.zeros(chain.n), out["tau"]]), axis=0)
        assert np.all(np.abs(dtau) <= step * (1 + eps) + eps)
        assert np.mean(np.isclose(np.abs(dtau), step, rtol=1e-5)) > 0.05  # the rate limit was active
        assert np.all(np.abs(out["W2"]) <= np.array(c.weight_bound)[:, None] * (1 + eps))
        off = np.abs(out["W1"] - run["x0"][:, None])
        assert np.all(off <= chain.intention.max_offset * (1 + eps) + eps)


BAD = [math.nan, math.inf, -math.inf]


@pytest.mark.parametrize("prec", ["double", "float"])
def test_nonfinite_inputs_give_safe_torque(work, prec):
    """Every input entry, NaN/+Inf/-Inf: status NONFINITE_INPUT, tau = 0, state untouched except the
    rate limiter's memory; the reference does the same, and afterwards both agree again."""
    key = "paper"
    chain, q0 = _chain(key), _q0(key)
    run = work["runs"]["closed", key]
    c = _controller(work, key, prec)
    c.reset(q0)
    ref = ReferenceController(chain, q0)
    k = 0
    tol = DOUBLE_BOUND if prec == "double" else FLOAT_BOUND
    for which, size in enumerate((chain.n, chain.n, chain.n, 3)):
        for pos in range(size):
            for bad in BAD:
                for _ in range(20):  # some normal steps in between
                    args = [run[name][k] for name in ("q", "qd", "tau_c", "force")]
                    t_c, s_c = c.step(*args)
                    t_r, s_r = ref.step(*args)
                    assert s_c == s_r == OK
                    k += 1
                args = [run[name][k].copy() for name in ("q", "qd", "tau_c", "force")]
                args[which][pos] = bad
                before_w, before_i, before_d = c.weights(), c.internals(), c.desired()
                t_c, s_c = c.step(*args)
                t_r, s_r = ref.step(*args)
                assert s_c == s_r == NONFINITE_INPUT
                assert np.all(t_c == 0.0) and np.all(t_r == 0.0)
                after_w, after_i, after_d = c.weights(), c.internals(), c.desired()
                for a, b in zip(before_w + before_d, after_w + after_d):
                    assert np.array_equal(a, b) and np.all(np.isfinite(b))
                for name in before_i:
                    assert np.array_equal(before_i[name], after_i[name])
    # after all faults the two still agree step by step
    for j in range(k, k + 300):
        args = [run[name][j] for name in ("q", "qd", "tau_c", "force")]
        t_c, _ = c.step(*args)
        t_r, _ = ref.step(*args)
        assert np.all(np.abs(t_c - t_r) <= tol * np.maximum(np.abs(run["tau"]).max(axis=0), 1e-3))


def test_overflowing_input_and_bad_init(work):
    key = "paper"
    chain, q0 = _chain(key), _q0(key)
    c = _controller(work, key, "double")
    c.reset(q0)
    ref = ReferenceController(chain, q0)
    # a sensor reading that would overflow I_m beta C through tau_c / beta is refused before any
    # arithmetic: every input is bounded (torque_sensor_limit, joint_angle_limit, ...), so the
    # NONFINITE_INTERNAL guard is a second line that no finite, plausible input reaches
    huge = [q0, np.zeros(chain.n), np.full(chain.n, 1e308), np.zeros(3)]
    before = snapshot(c)
    t_c, s_c = c.step(*huge)
    t_r, s_r = ref.step(*huge)
    assert s_c == s_r == IMPLAUSIBLE_INPUT != NONFINITE_INTERNAL
    assert np.all(t_c == 0.0) and np.all(t_r == 0.0)
    assert snapshot(c) == before  # tau_prev was 0 already: nothing changed
    # init with a non-finite q0: every step is BAD_INIT with zero torque until a good init
    bad_q0 = q0.copy()
    bad_q0[1] = math.nan
    c.reset(bad_q0)
    ref = ReferenceController(chain, bad_q0)
    for _ in range(3):
        t_c, s_c = c.step(q0, np.zeros(chain.n), np.zeros(chain.n), np.zeros(3))
        t_r, s_r = ref.step(q0, np.zeros(chain.n), np.zeros(chain.n), np.zeros(3))
        assert s_c == s_r == BAD_INIT and np.all(t_c == 0.0) and np.all(t_r == 0.0)
    assert all(np.all(np.isfinite(v)) for v in c.weights() + c.desired())
    c.reset(q0)
    assert c.step(q0, np.zeros(chain.n), np.zeros(chain.n), np.zeros(3))[1] == OK


# ----------------------------------------------------------------------------- behaviour


def test_initial_state(work):
    chain, q0 = _chain("paper"), _q0("paper")
    c = _controller(work, "paper", "double")
    c.reset(q0)
    q_d, x_hd = c.desired()
    pc = pm.build_pinocchio(chain)
    assert np.array_equal(q_d, q0)
    np.testing.assert_allclose(x_hd, pm.fk(pc, q0), rtol=0, atol=1e-14)
    w1, w2 = c.weights()
    assert np.all(w1 == x_hd[:, None])
    scale = chain.controller.output_scale[0]
    # Table I: rule e*5 + ed, labels N, Nm, Z, Pm, P; (e=P, ed=P) -> P, (e=P, ed=N) -> Z,
    # (e=Z, ed=Z) -> Z, (e=N, ed=N) -> N, (e=Nm, ed=Pm) -> Z, (e=Pm, ed=Z) -> Pm
    for e, ed, level in [(4, 4, 1.0), (4, 0, 0.0), (2, 2, 0.0), (0, 0, -1.0), (1, 3, 0.0), (3, 2, 0.5)]:
        assert w2[0, e * 5 + ed] == scale * level
    assert np.array_equal(np.array(table_i()), table_i_levels())


def _follow(step, desired, chain, q0, x_target, steps):
    """The robot follows the controller's q_d exactly; a spring human pulls toward x_target."""
    pc = pm.build_pinocchio(chain)
    q, x_hd = q0.copy(), None
    ts = chain.controller.sample_period
    for _ in range(steps):
        q_prev = q
        q = desired()[0]
        qd = (q - q_prev) / ts
        f = 200.0 * (x_target - pm.fk(pc, q)) - 10.0 * pm.jacobian(pc, q) @ qd
        step(q, qd, np.zeros(chain.n), f)
        x_hd = desired()[1]
    return x_hd


def test_intention_sign_convention(work):
    """W1dot = +a f zeta1 with f the force the human applies (docs/explanation/model.md, section 3): the estimate
    converges to the human's target; with the paper's sign (eq. 21-22) it runs away from it."""
    chain, q0 = _chain("paper"), _q0("paper")
    pc = pm.build_pinocchio(chain)
    offset = np.array([0.04, -0.03, 0.0])
    x_target = pm.fk(pc, q0) + offset
    c = _controller(work, "paper", "double")
    c.reset(q0)
    x_hd = _follow(c.step, c.desired, chain, q0, x_target, 4000)
    assert np.linalg.norm(x_hd - x_target) < 0.05 * np.linalg.norm(offset)
    ref = ReferenceController(chain, q0)
    ref.a = -ref.a  # the paper's sign
    x_hd = _follow(ref.step, ref.desired, chain, q0, x_target, 600)
    assert np.linalg.norm(x_hd - x_target) > 1.5 * np.linalg.norm(offset)


def test_complex_roots_refused(tmp_path):
    data = random_config(2, 3)
    data["controller"] = {"impedance_inertia": 1.0, "impedance_damping": 1.0, "impedance_stiffness": 10.0}
    with pytest.raises(ConfigError) as exc:
        from_dict(data, source="robot.toml")  # at load
    msg = str(exc.value)
    assert msg.startswith("robot.toml: controller.impedance_stiffness:")
    assert "under-damped" in msg and "impedance_damping" in msg
    # the generator and the reference refuse it too (a chain made without the load's checks)
    chain = from_dict(random_config(2, 3), source="robot.toml")
    values = dict(chain.controller.as_dict(), impedance_inertia=(1.0,) * 2, impedance_damping=(1.0,) * 2)
    values["impedance_stiffness"] = (10.0,) * 2
    values = {k: tuple(v) if isinstance(v, list) else v for k, v in values.items()}
    written = {"impedance_inertia", "impedance_damping", "impedance_stiffness"}  # the design keeps them
    chain = replace(chain, sections={**chain.sections, "controller": Section("controller", values, written=written)})
    with pytest.raises(ConfigError) as exc:
        controller_sources(chain, "float")
    assert str(exc.value).startswith("robot.toml: controller.impedance_stiffness:")
    with pytest.raises(ConfigError, match="controller.impedance_stiffness"):
        generate_folder(chain, tmp_path / "out")
    assert not (tmp_path / "out").exists()
    with pytest.raises(ConfigError, match="impedance_stiffness"):
        ReferenceController(chain, np.zeros(2))
    # one joint only: the key names it
    data["controller"] = {"impedance_stiffness": [10.0, 30.0]}
    with pytest.raises(ConfigError, match=r"controller\.impedance_stiffness\[1\]"):
        from_dict(data, source="robot.toml")
    # critically damped (C_d^2 = 4 M_d G_d) is accepted: g = h
    data["controller"] = {"impedance_inertia": 0.05, "impedance_damping": 2.0, "impedance_stiffness": 20.0}
    ref = ReferenceController(from_dict(data), np.zeros(2))
    np.testing.assert_allclose(ref.g, ref.h, rtol=1e-6)


# ----------------------------------------------------------------------------- builds


@pytest.mark.parametrize(
    "cc", ["gcc", pytest.param("clang", marks=pytest.mark.skipif(not HAVE_CLANG, reason="clang not installed"))]
)
def test_strict_builds(work, cc):
    for key in ("paper", "rnd7"):
        for prec in ("double", "float"):
            folder = work["libs"][key, prec][0]
            srcs = [folder / f"{_chain(key).name}_controller.c", folder / "example_main.c"]
            if key == "paper":
                srcs.append(folder / f"{_chain(key).name}_model.c")
            compile_objects(
                folder, work["base"] / f"strict_{cc}_{key}_{prec}", cc=cc, cflags=strict(prec) + ["-O2"], sources=srcs
            )


def test_float_is_single_precision(work):
    folder = work["libs"]["paper", "float"][0]
    text = (folder / "paper_2dof_controller.c").read_text()
    code = re.sub(r"/\*.*?\*/", "", text, flags=re.S)
    assert "double" not in code
    assert not re.search(r"\b(exp|sqrt|fabs|sin|cos|pow)\(", code)
    assert not re.search(r"(?<![\w.])\d+\.\d*(?:e[+-]?\d+)?(?![\w.f])", code)  # every literal is f
    assert "typedef float paper_2dof_real;" in (folder / "paper_2dof_controller.h").read_text()


SAN_DRIVER = r"""
#include <math.h>
#include <stdio.h>
#include "NAME_controller.h"
/* Drives the controller with smooth, pseudo-random, non-finite and huge inputs; fails on any
 * non-finite or out-of-limit output. Run under -fsanitize=address,undefined. */
static unsigned long seed = 12345u;
static double uni(void) { seed = seed * 6364136223846793005u + 1442695040888963407u;
                          return (double)(seed >> 11) / 9007199254740992.0 * 2.0 - 1.0; }
int main(void) {
    static NAME_ctrl_state s;
    NAME_real q0[N], q[N], qd[N], tc[N], f[3], tau[N], qdes[N], x[3];
    int k, j, st, bad = 0;
    for (j = 0; j < N; ++j) q0[j] = (NAME_real)(0.3 + 0.1 * j);
    NAME_ctrl_init(&s, q0);
    for (k = 0; k < 3000; ++k) {
        double t = 1e-3 * k;
        for (j = 0; j < N; ++j) {
            q[j] = (NAME_real)(k < 1500 ? q0[j] + 0.2 * sin(t + j) : 3.0 * uni());
            qd[j] = (NAME_real)(k < 1500 ? 0.2 * cos(t + j) : 2.0 * uni());
            tc[j] = (NAME_real)(2.0 * uni());
        }
        for (j = 0; j < 3; ++j) f[j] = (NAME_real)(k < 1500 ? 3.0 * sin(2 * t + j) : 25.0 * uni());
        if (k % 97 == 0) q[k % N] = (NAME_real)NAN;
        if (k % 89 == 0) f[k % 3] = (NAME_real)INFINITY;
        if (k % 83 == 0) qd[k % N] = (NAME_real)1e30;
        st = NAME_ctrl_step(&s, q, qd, tc, f, tau);
        for (j = 0; j < N; ++j)
            if (!isfinite(tau[j]) || fabs((double)tau[j]) > LIMIT || (st != 0 && tau[j] != 0)) bad = 1;
        NAME_ctrl_desired(&s, qdes, x);
        for (j = 0; j < N; ++j) if (!isfinite(qdes[j])) bad = 1;
        for (j = 0; j < 3; ++j) if (!isfinite(x[j])) bad = 1;
    }
    printf("%s\n", bad ? "FAIL" : "ok");
    return bad;
}
"""


@pytest.mark.parametrize("key,prec", [("paper", "double"), ("paper", "float"), ("rnd7", "float")])
def test_sanitizers(work, key, prec):
    """The driver above and example_main.c under AddressSanitizer and UndefinedBehaviorSanitizer."""
    require_sanitizers()
    chain = _chain(key)
    folder = work["libs"][key, prec][0]
    base = work["base"] / f"san_{key}_{prec}"
    main = base / "driver.c"
    base.mkdir()
    main.write_text(
        SAN_DRIVER.replace("NAME", chain.name)
        .replace("LIMIT", repr(max(chain.controller.torque_limit)))
        .replace('\n#include "', f'\n#define N {chain.n}\n#include "', 1)
    )
    flags = [
        "-std=c99",
        "-g",
        "-O0",
        "-fsanitize=address,undefined",
        "-fno-sanitize-recover=all",
        "-fno-omit-frame-pointer",
    ]
    objs = compile_objects(folder, base, cflags=flags)
    for prog, src, expect in (("driver", main, "ok"), ("example", folder / "example_main.c", "status 0")):
        exe = compile_program(folder, base / prog, src, cflags=flags, sources=objs)
        proc = subprocess.run([str(exe)], capture_output=True, text=True, timeout=120)
        assert proc.returncode == 0, proc.stdout + proc.stderr
        assert expect in proc.stdout and "runtime error" not in proc.stderr, proc.stdout + proc.stderr


def test_example_builds_with_make(work):
    folder = work["libs"]["paper", "float"][0]
    proc = subprocess.run(["make", "-s", "example", "CFLAGS=-O2 -Werror"], cwd=folder, capture_output=True, text=True)
    assert proc.returncode == 0, proc.stdout + proc.stderr
    out = subprocess.run(["./example"], cwd=folder, capture_output=True, text=True).stdout
    assert out.count("status 0") == 5 and "x_hd" in out


def test_generation_is_deterministic():
    chain = _chain("paper")
    assert controller_sources(chain, "float") == controller_sources(chain, "float")
    code = (
        "import hashlib, json\n"
        "from mrmgen.codegen.controller_c import controller_sources\n"
        "from mrmgen.runtime.testdata.chains import random_chain\n"
        "for prec in ('double', 'float'):\n"
        "    text = json.dumps(controller_sources(random_chain(4, 3), prec), sort_keys=True)\n"
        "    print(prec, len(text), hashlib.sha256(text.encode()).hexdigest())\n"
    )
    first, second = under_hash_seeds(code)
    assert first == second and first.count("\n") == 2
    text = "".join(controller_sources(chain, "double").values())
    assert "/" + "work" not in text and "tmp/" not in text  # no machine paths


def _paper_with(sections: dict):
    return with_overrides(load(EXAMPLE), sections)


VARIANTS = {
    # unequally spaced labels (the general membership code) and a single-label input
    "labels": lambda: _paper_with(
        {
            "intention": {"force_centres": [-5.0, 0.0, 8.0], "velocity_centres": [0.0]},
            "controller": {"error_centres": [-0.3, -0.1, 0.0, 0.1, 0.25]},
        }
    ),
    # equally spaced sets of 2, 4 and 5 labels (their one-exp tables), and error labels 4 widths
    # apart: that table in double, the general code in float (its scaled memberships would leave
    # the normal floats)
    "label_counts": lambda: _paper_with(
        {
            "intention": {
                "force_centres": [-4.0, 4.0],
                "position_offsets": [-0.15, -0.05, 0.05, 0.15],
                "velocity_centres": [-0.4, -0.2, 0.0, 0.2, 0.4],
            },
            "controller": {"error_centres": [-0.8, -0.4, 0.0, 0.4, 0.8]},
        }
    ),
    "one_joint": lambda: random_chain(1, 2),  # 1 x 1 damped least squares
    "three_joints": lambda: random_chain(3, 4),  # 3 x 3, no null space
    "no_ik": lambda: _paper_with({"controller": {"ik_iterations": 0}}),
    # the paper's eq. (35) with its - tau_jf (docs/explanation/model.md, section 9); the default runs
    # above are the link path
    "motor_path": lambda: _paper_with({"controller": {"interaction_path": "motor"}}),
    "motor_path_7": lambda: with_overrides(random_chain(7, 0), {"controller": {"interaction_path": "motor"}}),
}


@pytest.mark.parametrize("variant", sorted(VARIANTS))
def test_variants_match_reference(tmp_path, variant):
    """The other code paths of the templates: strict float build, double agreement on random inputs."""
    chain = VARIANTS[variant]()
    generate_folder(chain, tmp_path / "f", precision="float")
    compile_objects(
        tmp_path / "f",
        tmp_path / "fo",
        cflags=strict("float") + ["-O2"],
        sources=[tmp_path / "f" / f"{chain.name}_controller.c"],
    )
    generate_folder(chain, tmp_path / "d")
    q0 = _f32(np.linspace(0.5, -0.4, chain.n))
    c = CController(compile_shared(tmp_path / "d", tmp_path / "d.so"), chain, q0, "double")
    ref = ReferenceController(chain, q0)
    rng = np.random.default_rng(5)
    taus, taus_ref = [], []
    for k in range(400):
        scale = 0.05 if k < 200 else 1.0  # small moves about q0, then anything
        args = [
            _f32(q0 + scale * rng.uniform(-2, 2, chain.n)),
            _f32(scale * rng.uniform(-2, 2, chain.n)),
            _f32(rng.uniform(-1, 1, chain.n)),
            _f32(scale * rng.uniform(-20, 20, 3)),
        ]
        taus.append(c.step(*args)[0])
        taus_ref.append(ref.step(*args)[0])
    assert rel_err(np.array(taus), np.array(taus_ref)) <= DOUBLE_BOUND
    assert rel_err(c.desired()[0], ref.q_d) <= DOUBLE_BOUND
    assert rel_err(c.weights()[1].T, ref.W2.T) <= DOUBLE_BOUND
    assert rel_err((c.weights()[0] - ref.x0[:, None]).T, (ref.W1 - ref.x0[:, None]).T) <= DOUBLE_BOUND


def test_interaction_paths_differ_by_the_humans_torque(tmp_path):
    """docs/explanation/model.md, section 9: the "motor" law is the "link" law minus tau_jf = J^T f, nothing else; the
    impedance target (z, tau_jfl) uses tau_jf on both paths. In C and in the reference."""
    wide = {"torque_limit": 1e6, "torque_rate_limit": 1e9}  # the difference is the law's, not the limits'
    chains = {p: _paper_with({"controller": {"interaction_path": p, **wide}}) for p in ("link", "motor")}
    q0 = _q0("paper")
    ctrls = {}
    for p, chain in chains.items():
        generate_folder(chain, tmp_path / p)
        lib = compile_shared(tmp_path / p, tmp_path / f"{p}.so")
        ctrls[p] = (ReferenceController(chain, q0), CController(lib, chain, q0, "double"))
    rng = np.random.default_rng(3)
    pc = pm.build_pinocchio(chains["link"])
    for _ in range(50):
        args = [_f32(q0 + rng.uniform(-0.1, 0.1, 2)), _f32(rng.uniform(-1, 1, 2)), _f32(rng.uniform(-1, 1, 2))]
        force = _f32(rng.uniform(-20, 20, 3))
        out = {p: [c.step(*args, force)[0] for c in pair] for p, pair in ctrls.items()}
        tau_jf = pm.jacobian(pc, args[0]).T @ force
        assert np.linalg.norm(tau_jf) > 0.1
        for i in range(2):  # reference, C
            np.testing.assert_allclose(out["motor"][i] - out["link"][i], -tau_jf, rtol=0, atol=1e-9)
        np.testing.assert_allclose(ctrls["link"][0].z, ctrls["motor"][0].z, rtol=0, atol=0)
        np.testing.assert_allclose(ctrls["link"][0].tau_jfl, ctrls["motor"][0].tau_jfl, rtol=0, atol=0)
