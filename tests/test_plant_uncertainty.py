"""The plant's uncertainty beyond the constant errors (runtime/simulation/perturb.py): the
friction drift in every backend, and the payload at the tool against Pinocchio carrying it as a
body of its own."""

from __future__ import annotations

import shutil

import numpy as np
import pinocchio as pin
import pytest
from conftest import EXAMPLE

from mrmgen.config import load, with_overrides
from mrmgen.dynamics.pinocchio_model import build_pinocchio, mass_matrix, nonlinear_effects
from mrmgen.runtime.simulation.compiled_plant import CompiledPlant
from mrmgen.runtime.simulation.perturb import perturbed_chain
from mrmgen.runtime.simulation.plant import Plant
from mrmgen.runtime.simulation.plant_layout import sense_layout
from mrmgen.runtime.testdata.chains import random_chain

pytestmark = pytest.mark.skipif(shutil.which("gcc") is None, reason="needs gcc")

DRIFT, DRIFT_TIME = [1.5, -0.4], 10.0
ERRORS = {"viscous_error": 0.3, "coulomb_error": 0.3, "static_error": -0.3}


@pytest.fixture(scope="module")
def example():
    return load(EXAMPLE)


def _backends(chain, seed):
    """The three plants of `chain`: the reference kernel, its NumPy definition, the compiled plant."""
    return [
        Plant(chain, backend="c", seed=seed),
        Plant(chain, backend="numpy", seed=seed),
        CompiledPlant(chain, seed=seed),
    ]


def _qdd(plant, q, qd, tau, t):
    n = len(q)
    plant.reset(q, qd)
    plant.tau[:] = tau
    return plant.sense(t)[sense_layout(n)["qdd"]].copy()


@pytest.mark.parametrize("path", ["link", "motor"])
def test_friction_drift_is_the_friction_errors_it_reaches(example, path):
    """At time t every backend's plant with plant.friction_drift d is the plant without drift
    whose f_b, f_c, f_s errors are (1 + error)(1 + d S(t / T)) - 1: nothing at t = 0, half of it
    half-way (S(1/2) = 1/2), all of it at T and after (f_t, the Stribeck shape, does not drift)."""
    base = {"interaction_path": path, **ERRORS}
    drifting = with_overrides(example, {"plant": {**base, "friction_drift": DRIFT, "friction_drift_time": DRIFT_TIME}})
    rng = np.random.default_rng(4)
    for t, share in ((0.0, 0.0), (DRIFT_TIME / 2, 0.5), (DRIFT_TIME, 1.0), (3 * DRIFT_TIME, 1.0)):
        scale = 1.0 + np.asarray(DRIFT) * share
        errors = {k: list((1.0 + v) * scale - 1.0) for k, v in ERRORS.items()}
        fixed = with_overrides(example, {"plant": {**base, **errors}})
        for a, b in zip(_backends(drifting, 2), _backends(fixed, 2)):
            for _ in range(4):
                q, qd, tau = rng.uniform(-2, 2, 2), rng.normal(0, 0.5, 2), rng.normal(0, 0.05, 2)
                qa, qb = _qdd(a, q, qd, tau, t), _qdd(b, q, qd, tau, t)
                assert np.allclose(qa, qb, rtol=1e-11, atol=1e-11), (type(a).__name__, t)
    # and the drift is felt: at T the drifting plant is not the one without drift
    still = with_overrides(example, {"plant": base})
    for a, b in zip(_backends(drifting, 2), _backends(still, 2)):
        q, qd, tau = np.array([0.3, 1.2]), np.array([0.2, -0.1]), np.zeros(2)
        assert not np.allclose(_qdd(a, q, qd, tau, DRIFT_TIME), _qdd(b, q, qd, tau, DRIFT_TIME), rtol=1e-6)


def test_friction_drift_of_a_closed_period_matches_across_backends(example):
    """One RK4 period across the drift's ramp: the compiled plant and the reference kernel
    integrate the same time-varying friction (the stage times enter the scale)."""
    chain = with_overrides(example, {"plant": {"friction_drift": DRIFT, "friction_drift_time": 0.004}})
    a, c = Plant(chain, backend="c", seed=1), CompiledPlant(chain, seed=1)
    q, qd, tau = np.array([0.3, 1.2]), np.array([0.4, -0.3]), np.array([0.01, -0.02])
    for p in (a, c):
        p.reset(q, qd)
        p.sense(0.001)
        p.advance(tau)
    assert np.allclose(a.y, c.y, rtol=1e-10, atol=1e-12)


def _with_payload_body(chain, mass, at) -> pin.Model:
    """Pinocchio's model of `chain` with a point mass `mass` at `at` (last joint's frame) attached
    as a body of its own."""
    pc = build_pinocchio(chain)
    model = pc.model
    payload = pin.Inertia(mass, np.asarray(at, float), np.zeros((3, 3)))
    model.appendBodyToJoint(pc.joint_ids[-1], payload, pin.SE3.Identity())
    return model


@pytest.mark.parametrize("n, seed", [(2, 0), (5, 3)])
def test_payload_is_a_point_mass_at_the_tool(example, n, seed):
    """plant.payload_mass at plant.payload_com (from the tool point, last link's frame) folded into
    the true last link: M(q) and c + g of the true chain equal Pinocchio's with the payload a
    separate body, and the compiled plant's rigid-body terms (ADAM) carry it too."""
    chain = example if n == 2 else random_chain(n, seed)
    mass, com = 0.7, [0.02, -0.01, 0.03]
    loaded = with_overrides(chain, {"plant": {"payload_mass": mass, "payload_com": com}})
    true, _ = perturbed_chain(loaded, seed=seed)
    bare, _ = perturbed_chain(chain, seed=seed)
    assert true.joints[:-1] == bare.joints[:-1]
    assert true.joints[-1].link.mass == pytest.approx(bare.joints[-1].link.mass + mass)
    model = _with_payload_body(bare, mass, np.asarray(chain.tool_xyz) + com)
    model.gravity = pin.Motion(np.array(chain.gravity, float), np.zeros(3))
    data, folded = model.createData(), build_pinocchio(true)
    rigid = CompiledPlant(loaded, seed=seed).rigid
    rng = np.random.default_rng(seed)
    for _ in range(5):
        q, qd = rng.uniform(-3, 3, n), rng.normal(0, 1, n)
        M, nle = pin.crba(model, data, q), pin.nonLinearEffects(model, data, q, qd)
        M = np.triu(M) + np.triu(M, 1).T
        assert np.allclose(mass_matrix(folded, q), M, rtol=1e-12, atol=1e-12)
        assert np.allclose(nonlinear_effects(folded, q, qd), nle, rtol=1e-12, atol=1e-12)
        Mc, nlec = rigid(q, qd)
        assert np.allclose(Mc, M, rtol=1e-10, atol=1e-10) and np.allclose(nlec, nle, rtol=1e-10, atol=1e-10)
    # the payload weighs: without it the gravity terms differ
    q = rng.uniform(-3, 3, n)
    rest = np.zeros(n)
    assert not np.allclose(nonlinear_effects(build_pinocchio(bare), q, rest), nonlinear_effects(folded, q, rest))


def test_the_ripple_left_out_scales_with_each_drives_coulomb_friction():
    """A fifth of each joint's nominal f_c (the paper's 2 mN m for its 0.01 N m); a value written
    in the file or set as an override, 0 included, is kept. A fixed 2 mN m was 15 % of a finger
    motor's whole torque (TIAGo's hand, 13 mN m), which then failed on the ripple alone."""
    from dataclasses import replace

    paper = load(EXAMPLE)
    assert perturbed_chain(paper)[1][:, 0].tolist() == [0.002, 0.002]
    chain = random_chain(3, 4)
    want = [0.2 * j.friction.coulomb for j in chain.joints]
    assert perturbed_chain(chain)[1][:, 0].tolist() == want and len(set(want)) == 3
    small = replace(chain, joints=tuple(replace(j, friction=replace(j.friction, coulomb=1e-4)) for j in chain.joints))
    assert np.allclose(perturbed_chain(small)[1][:, 0], 2e-5)
    for written in (0.0, 0.002, [0.001, 0.0, 0.003]):
        kept = with_overrides(small, {"plant": {"ripple_amplitude": written}})
        assert perturbed_chain(kept)[1][:, 0].tolist() == np.broadcast_to(written, 3).tolist()
