"""The controller's plausibility bounds on the torque-sensor reading, the joint angles and init's
q0: an absurd but finite value is reported and not used, in the C (double and float) and in the
Python reference alike."""

from __future__ import annotations

import numpy as np
import pytest
from conftest import EXAMPLE

from mrmgen.codegen.folder import generate_folder
from mrmgen.config import load, with_overrides
from mrmgen.design import ensure_designed
from mrmgen.runtime.ccontroller import CController, folder_controller
from mrmgen.runtime.controller import ReferenceController
from mrmgen.status import BAD_INIT, IMPLAUSIBLE_INPUT, OK

Q0 = np.array([0.4, 1.2], np.float32).astype(float)


@pytest.fixture(scope="module")
def chain():
    return ensure_designed(load(EXAMPLE))  # the bounds left at 0 are derived by the design


@pytest.fixture(scope="module")
def controllers(chain, tmp_path_factory):
    """Factories of the reference and of the C controller in both precisions."""
    base = tmp_path_factory.mktemp("bounds")
    out = {"python": lambda q0: ReferenceController(chain, q0)}
    for prec in ("double", "float"):
        generate_folder(chain, base / prec, precision=prec)
        lib = folder_controller(base / prec, chain, Q0, precision=prec).lib
        out[prec] = lambda q0, lib=lib, prec=prec: CController(lib, chain, q0, prec)
    return out


def test_the_torque_sensor_bound_defaults_to_ten_times_what_the_motor_holds(chain):
    c = chain.controller
    want = [10.0 * j.gear_ratio * t for j, t in zip(chain.joints, c.torque_limit)]
    assert list(c.torque_sensor_limit) == pytest.approx(want) and want == pytest.approx([2000.0, 2000.0])
    assert c.joint_angle_limit == 100.0
    set_ = with_overrides(chain, {"controller": {"torque_sensor_limit": [5.0, 7.0], "joint_angle_limit": 4.0}})
    assert list(set_.controller.torque_sensor_limit) == [5.0, 7.0] and set_.controller.joint_angle_limit == 4.0


def run(ctrl, steps: int, at: int, which: str, value: float):
    """`steps` periods at rest at Q0 with a steady push, `which` input's first entry set to
    `value` at period `at`: statuses, torques and estimates."""
    sts, taus, xs = [], [], []
    for k in range(steps):
        inputs = {"q": Q0.copy(), "qd": np.zeros(2), "tau_c": np.zeros(2), "force": np.array([0.5, 0.0, 0.0])}
        if k == at:
            inputs[which][0] = value
        tau, st = ctrl.step(inputs["q"], inputs["qd"], inputs["tau_c"], inputs["force"])
        sts.append(st)
        taus.append(np.array(tau, float))
        xs.append(np.array(ctrl.desired()[1], float))
    return np.array(sts), np.array(taus), np.array(xs)


@pytest.mark.parametrize("kind", ["python", "double", "float"])
@pytest.mark.parametrize(
    "which, value",
    [("tau_c", 1e300), ("tau_c", 1e30), ("tau_c", -2000.5), ("tau_c", 2001.0), ("q", 1e10), ("q", -100.5)],
)
def test_an_absurd_sample_is_implausible_and_not_used(controllers, kind, which, value):
    if kind == "float" and abs(value) > 3e38:
        pytest.skip("not a float: a non-finite input there")
    steps, at = 60, 20
    ctrl = controllers[kind](Q0)
    st0, tau0, x0 = run(ctrl, steps, None, which, value)
    ctrl.reset(Q0)
    st1, tau1, x1 = run(ctrl, steps, at, which, value)
    assert st1[at] == IMPLAUSIBLE_INPUT and np.all(tau1[at] == 0.0)
    assert np.all(np.delete(st1, at) == OK) and np.all(st0 == OK)
    assert np.array_equal(x1[at:], x0[at - 1 : -1])  # the estimate did not move


@pytest.mark.parametrize("kind", ["python", "double", "float"])
@pytest.mark.parametrize("which, value", [("tau_c", 1999.0), ("q", 99.0)])
def test_a_sample_within_the_bounds_is_used(controllers, kind, which, value):
    sts, _, _ = run(controllers[kind](Q0), 5, 2, which, value)
    assert sts[2] != IMPLAUSIBLE_INPUT


@pytest.mark.parametrize("kind", ["python", "double", "float"])
@pytest.mark.parametrize("q0", [[1e10, 0.0], [0.4, -100.5]])
def test_an_absurd_q0_is_a_bad_init(controllers, kind, q0):
    ctrl = controllers[kind](np.array(q0))
    for _ in range(3):
        tau, st = ctrl.step(Q0, np.zeros(2), np.zeros(2), np.zeros(3))
        assert st == BAD_INIT and np.all(np.asarray(tau) == 0.0)
    ctrl.reset(Q0)
    assert ctrl.step(Q0, np.zeros(2), np.zeros(2), np.zeros(3))[1] == OK


@pytest.mark.parametrize("kind", ["python", "double", "float"])
def test_a_q0_within_the_bound_is_accepted(controllers, kind):
    ctrl = controllers[kind](np.array([99.0, -99.0]))
    assert ctrl.step(np.array([99.0, -99.0]), np.zeros(2), np.zeros(2), np.zeros(3))[1] == OK
