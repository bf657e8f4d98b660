"""The friction law of eq. (4) and its regressor Z of eq. (7) against an implementation written
outside this project: SymPy's `sympy.physics.mechanics.CoulombKineticFriction` (Coulomb friction
with the Stribeck effect and viscous friction, written and tested by the SymPy developers from
the literature), F = -(mu_k f_n + (mu_s - mu_k) f_n exp(-(v / v_s)^2)) sgn(v) - sigma v.

With f_n = 1, mu_k = f_c, mu_s = f_c + f_s, v_s = 1 / sqrt(f_t), sigma = f_b its force is minus
eq. (4). The derivation and the NumPy reference were written from the same reading of eq. (4);
a misreading shared by both (exp(-f_t |qd|) for exp(-f_t qd^2), say) passes every comparison
of the two and fails here. Z is checked as the derivative of that outside expression in
(f_b, f_c, f_s, f_t), which is what eq. (5)-(7) make of it."""

from __future__ import annotations

import numpy as np
import pytest
import sympy as sp
from sympy.physics.mechanics import CoulombKineticFriction, LinearPathway, Point, ReferenceFrame, dynamicsymbols

from mrmgen.derivation import derive_model, model_functions
from mrmgen.runtime.reference import ReferenceModel
from mrmgen.runtime.testdata.chains import random_chain

V = sp.Symbol("v", real=True)
F_B, F_C, F_S, F_T = sp.symbols("f_b f_c f_s f_t", positive=True)


def oracle_friction() -> sp.Expr:
    """Eq. (4)'s friction torque in (v; f_b, f_c, f_s, f_t), from SymPy's actuator: minus the
    force it applies along a pathway extending at the rate v."""
    q = dynamicsymbols("q")
    frame = ReferenceFrame("N")
    origin, point = Point("O"), Point("P")
    origin.set_vel(frame, 0)
    point.set_pos(origin, q * frame.x)
    actuator = CoulombKineticFriction(
        F_C, 1, LinearPathway(origin, point), v_s=1 / sp.sqrt(F_T), sigma=F_B, mu_s=F_C + F_S
    )
    return -actuator.force.subs(q.diff(), V).subs(q, 1)  # q > 0: the extension rate is q'


@pytest.fixture(scope="module")
def oracle():
    f = oracle_friction()
    params = (F_B, F_C, F_S, F_T)
    law = sp.lambdify((V, *params), f, "numpy")
    grads = [sp.lambdify((V, *params), sp.diff(f, p), "numpy") for p in params]
    return law, grads


def _chains():
    """Random chains with the exact sgn of eq. (4), as the outside law has it."""
    return [random_chain(n, seed, sections={"model": {"sign_epsilon": 0.0}}) for n, seed in ((2, 3), (3, 8), (5, 21))]


@pytest.mark.parametrize("chain", _chains(), ids=lambda c: f"n{c.n}")
def test_derived_and_reference_friction_equal_the_outside_law(chain, oracle):
    law, _ = oracle
    rng = np.random.default_rng(chain.n)
    # speeds on both sides of the Stribeck velocities (0.14 .. 0.45 rad/s here) and of 1 rad/s,
    # where exp(-f_t qd^2) and exp(-f_t |qd|) would agree
    qd = rng.choice([-1, 1], size=(200, chain.n)) * 10 ** rng.uniform(-2, 1, size=(200, chain.n))
    friction = model_functions(derive_model(chain))["friction"]
    ref = ReferenceModel(chain)
    for k in range(len(qd)):
        want = np.array([law(qd[k, i], *j.friction.as_tuple()) for i, j in enumerate(chain.joints)])
        derived = np.asarray(friction(np.zeros(chain.n), qd[k])).ravel()
        np.testing.assert_allclose(derived, want, rtol=1e-12, atol=1e-15)
        np.testing.assert_allclose(ref.friction(None, qd[k]), want, rtol=1e-12, atol=1e-15)


@pytest.mark.parametrize("chain", _chains(), ids=lambda c: f"n{c.n}")
def test_regressor_is_the_derivative_of_the_outside_law(chain, oracle):
    """Z of eq. (7): f(true) - f(nominal) = Z . F_tilde to first order, i.e. Z = df/dF."""
    _, grads = oracle
    rng = np.random.default_rng(10 + chain.n)
    qd = rng.choice([-1, 1], size=(100, chain.n)) * 10 ** rng.uniform(-2, 1, size=(100, chain.n))
    regressor = model_functions(derive_model(chain))["friction_regressor"]
    ref = ReferenceModel(chain)
    for k in range(len(qd)):
        want = np.array(
            [[g(qd[k, i], *j.friction.as_tuple()) for g in grads] for i, j in enumerate(chain.joints)], dtype=float
        )
        np.testing.assert_allclose(np.asarray(regressor(qd[k])), want, rtol=1e-12, atol=1e-15)
        np.testing.assert_allclose(ref.friction_regressor(qd[k]), want, rtol=1e-12, atol=1e-15)
