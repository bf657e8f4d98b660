"""Every part of the law (eq. 35 as docs/explanation/model.md restates it) does what it is there
for, checked against something it does not compute itself: removing a part, or flipping its
sign, fails one of these (docs/explanation/ablation.md lists which).

- closed loops on the uncertain example (vertical plane, payload, friction drifting far from its
  nominal, biased torque sensors): the fuzzy term W2^T S1, its adaptation and the joint torque
  feedback each cut the impedance error z of eq. (30) several times;
- closed loops on both examples: the intention estimate of eq. (21) converges and the torque
  stays within what the task needs (the verdict's torque criterion);
- step by step, the C controller and the Python reference: the IDC term is the coupling
  Pinocchio's forward kinematics gives, I_m h_m . omegadot (eq. 2), and the joint torque feedback
  adds exactly tau_c / beta (eq. 10).

Short runs (6 s): the quick loop runs them in a few seconds.
"""

from __future__ import annotations

import shutil

import numpy as np
import pytest
from conftest import EXAMPLE

from mrmgen.config import load, with_overrides
from mrmgen.dynamics import pinocchio_model as pm
from mrmgen.runtime.ccontroller import cached_c_controller
from mrmgen.runtime.controller import ReferenceController
from mrmgen.runtime.simulation.simulate import simulate
from mrmgen.runtime.simulation.verdict import ACCEPT_INTENTION_RATIO, ACCEPT_TORQUE_NEED_RATIO
from mrmgen.runtime.testdata.chains import random_chain
from mrmgen.status import OK

pytestmark = pytest.mark.skipif(shutil.which("gcc") is None, reason="needs gcc")

UNCERTAIN = EXAMPLE.with_name("paper_2dof_uncertain.toml")
SHORT = 6.0  # s: past the 2 s motion ramp, so that the verdict judges the run
# measured over 6 s, seed 0: z without each part / z of the full controller 5.2 (fuzzy), 6.1
# (adaptation), 8.0 (jtf); the requirement leaves a margin of about 2 below each
Z_FACTOR = 3.0


def _run(config, *without: str) -> dict:
    return simulate(
        config, None, controller="c", duration=SHORT, seed=0, progress=False, figures=False, without=without
    )


@pytest.fixture(scope="module")
def uncertain():
    chain = load(UNCERTAIN)
    return {w: _run(chain, *w) for w in [(), ("fuzzy",), ("adaptation",), ("jtf",)]}


@pytest.fixture(scope="module")
def paper():
    chain = load(EXAMPLE)
    return {w: _run(chain, *w) for w in [(), ("intention",)]}


def _z(m: dict) -> float:
    return float(m["rms_impedance_error_z"])


@pytest.mark.parametrize("part", ["fuzzy", "adaptation", "jtf"])
def test_each_part_cuts_the_impedance_error_on_the_uncertain_example(uncertain, part):
    """W2^T S1 takes up the motor-side uncertainty T_i of eq. (10) (friction far from its nominal,
    the sensors' bias), the adaptation of eq. (36) is what makes it, and the joint torque feedback
    of eq. (10) carries the weight of the arm and its payload: without any of them z is at least
    Z_FACTOR times the full controller's."""
    full, without = _z(uncertain[()]), _z(uncertain[(part,)])
    assert full * Z_FACTOR < without, (part, full, without)


@pytest.mark.parametrize("example", ["paper", "uncertain"])
def test_the_full_controller_is_accepted_with_the_torque_the_task_needs(paper, uncertain, example):
    """Both examples pass every criterion over the short run, the torque criterion among them:
    the peak command stays within twice what gravity, the human and friction need (measured 1.18
    and 1.41; a z with the paper's sign of tau_jfl lurches at the start to 7 to 10 times it)."""
    m = (paper if example == "paper" else uncertain)[()]
    assert m["acceptance"]["passed"], m["acceptance"]["verdict"]
    assert m["torque_need_ratio"] < 2.0 < ACCEPT_TORQUE_NEED_RATIO
    assert _z(m) < 0.01  # a few mrad/s: the impedance target holds


def test_the_intention_estimate_follows_the_human(paper):
    """Eq. (21) with the sign of docs/explanation/model.md: the estimate comes within the
    criterion of the human's intention; held at the start it is the whole motion off."""
    assert paper[()]["intention_error_ratio"] < ACCEPT_INTENTION_RATIO
    assert paper[("intention",)]["intention_error_ratio"] > 0.9


# ----------------------------------------------------------------------------- one step at a time


@pytest.fixture(scope="module")
def skewed():
    """A 3-joint chain with skewed joint axes and tilted motors (both terms of the IDC act) whose
    limits never clip the command: the difference of two commands is the law's own."""
    chain = random_chain(3, 5, name="skewed")
    return with_overrides(chain, {"controller": {"torque_limit": 1e3, "torque_rate_limit": 1e9}})


def _inputs(chain, steps: int = 400):
    """Smooth inputs (q, qd, tau_c, f) around the rest posture q0."""
    n, ts = chain.n, chain.controller.sample_period
    q0 = np.linspace(0.3, -0.4, n)
    phase = np.arange(n, dtype=float)
    for k in range(steps):
        t = k * ts
        w = 2 * np.pi * np.array([0.7, 1.1, 1.6])[:n]
        yield (
            q0 + 0.2 * np.sin(w * t + phase) - 0.2 * np.sin(phase),
            0.2 * w * np.cos(w * t + phase),
            0.8 * np.sin(2 * np.pi * 0.9 * t + phase),
            np.array([2.0, -1.5, 1.0]) * np.sin(2 * np.pi * 0.4 * t),
        )


def _pair(chain, kind: str, part: str):
    q0 = np.linspace(0.3, -0.4, chain.n)
    if kind == "c":
        return cached_c_controller(chain, q0), cached_c_controller(chain, q0, **{part: False})
    return ReferenceController(chain, q0), ReferenceController(chain, q0, **{part: False})


def _qdd_d(ctrl) -> np.ndarray:
    return ctrl.internals()["qdd_d"] if hasattr(ctrl, "internals") else ctrl.qdd_d


@pytest.mark.parametrize("kind", ["c", "python"])
def test_the_idc_term_is_the_rotors_coupling(skewed, kind):
    """The command with the IDC term less the command without it is L_hat of eq. (2) at the
    reference's accelerations: I_m,i h_m,i . omegadot_(i-1) with omegadot from Pinocchio's
    second-order forward kinematics of the nominal chain at (q, qd, qdd_d)."""
    on, off = _pair(skewed, kind, "idc")
    pc = pm.build_pinocchio(skewed)
    diff, want = [], []
    for q, qd, tau_c, f in _inputs(skewed):
        (a, sa), (b, sb) = on.step(q, qd, tau_c, f), off.step(q, qd, tau_c, f)
        assert sa == sb == OK
        diff.append(a - b)
        want.append(pm.idc_pinocchio(pc, skewed, q, qd, _qdd_d(on)))
    diff, want = np.array(diff), np.array(want)
    assert np.max(np.abs(want[:, 1:])) > 1e-6  # the coupling acts (L_1 = 0: nothing below joint 1)
    assert np.max(np.abs(diff - want)) <= 1e-9 * np.max(np.abs(want))


@pytest.mark.parametrize("kind", ["c", "python"])
def test_the_joint_torque_feedback_adds_the_sensed_torque_through_the_gear(skewed, kind):
    """-I_m beta C_i of eq. (10) with the torque sensor's tau_c, less the same without it (JTF
    off), is tau_c / beta: the load the sensor measures, fed forward with its sign."""
    on, off = _pair(skewed, kind, "jtf")
    beta = np.array([j.gear_ratio for j in skewed.joints])
    for q, qd, tau_c, f in _inputs(skewed, 200):
        (a, _), (b, _) = on.step(q, qd, tau_c, f), off.step(q, qd, tau_c, f)
        assert np.allclose(a - b, tau_c / beta, rtol=1e-9, atol=1e-12)
