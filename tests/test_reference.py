"""The NumPy reference against Pinocchio, finite differences and its own equations."""

import numpy as np
import pytest

from mrmgen.config import Chain
from mrmgen.dynamics import pinocchio_model as pm
from mrmgen.runtime.reference import ReferenceModel, rot_axis, rot_rpy, sgn
from mrmgen.runtime.testdata.chains import random_chain, random_config

CASES = [(n, seed) for n in range(1, 8) for seed in (0, 1, 2)]


def _state(n, seed):
    rng = np.random.default_rng(1000 + seed)
    return tuple(rng.uniform(-2, 2, n) for _ in range(3))


def _scale(chain):
    """Upper bound of the tool distance from the base: the absolute tolerance scale (m)."""
    return sum(np.linalg.norm(j.origin_xyz) for j in chain.joints) + np.linalg.norm(chain.tool_xyz)


@pytest.mark.parametrize("n,seed", CASES)
def test_kinematics_match_pinocchio(n, seed):
    chain = random_chain(n, seed)
    ref, pc = ReferenceModel(chain), pm.build_pinocchio(chain)
    tol = 1e-12 * _scale(chain)
    for q in _state(n, seed):
        np.testing.assert_allclose(ref.fk(q), pm.fk(pc, q), rtol=0, atol=tol)
        np.testing.assert_allclose(ref.jacobian(q), pm.jacobian(pc, q), rtol=0, atol=tol)


@pytest.mark.parametrize("n,seed", CASES)
def test_batched_kinematics_row_by_row(n, seed):
    """fk_many and jacobian_many (the metrics' batched kinematics) against Pinocchio, row by row."""
    chain = random_chain(n, seed)
    ref, pc = ReferenceModel(chain), pm.build_pinocchio(chain)
    qs = np.random.default_rng(seed).uniform(-np.pi, np.pi, (7, n))
    want = np.array([pm.fk(pc, q) for q in qs])
    np.testing.assert_allclose(ref.fk_many(qs), want, rtol=0, atol=1e-12 * _scale(chain))
    want = np.array([pm.jacobian(pc, q) for q in qs])
    np.testing.assert_allclose(ref.jacobian_many(qs), want, rtol=0, atol=1e-12 * _scale(chain))


@pytest.mark.parametrize("n,seed", CASES)
def test_jacobian_is_derivative_of_fk(n, seed):
    ref = ReferenceModel(random_chain(n, seed))
    q, h = _state(n, seed)[0], 1e-6
    fd = np.column_stack([(ref.fk(q + h * e) - ref.fk(q - h * e)) / (2 * h) for e in np.eye(n)])
    np.testing.assert_allclose(ref.jacobian(q), fd, rtol=0, atol=1e-8)


@pytest.mark.parametrize("n,seed", CASES)
def test_idc_matches_pinocchio_angular_acceleration(n, seed):
    chain = random_chain(n, seed)
    ref, pc = ReferenceModel(chain), pm.build_pinocchio(chain)
    q, qd, qdd = _state(n, seed)
    L = ref.idc(q, qd, qdd)
    Lp = pm.idc_pinocchio(pc, chain, q, qd, qdd)
    scale = np.max(ref.im) * (np.abs(qdd).sum() + np.abs(qd).sum() ** 2)
    np.testing.assert_allclose(L, Lp, rtol=0, atol=1e-10 * scale)
    assert L[0] == 0.0 and Lp[0] == 0.0  # L_1 = 0: nothing below joint 1
    np.testing.assert_allclose(
        ref.motor_axes(q),
        np.column_stack(
            [
                pc.data.oMi[pc.model.parents[j]].rotation
                @ pc.model.jointPlacements[j].rotation
                @ np.array(chain.joints[k].motor_axis)
                for k, j in enumerate(pc.joint_ids)
            ]
        ),
        atol=1e-12,
    )


def test_idc_with_overridden_axes_matches_pinocchio():
    chain = random_chain(5, 7)
    rng = np.random.default_rng(3)
    axes = np.array([j.axis for j in chain.joints]).T + 0.05 * rng.normal(size=(3, 5))
    motors = np.array([j.motor_axis for j in chain.joints]).T + 0.05 * rng.normal(size=(3, 5))
    ref, pc = ReferenceModel(chain, axes=axes, motor_axes=motors), pm.build_pinocchio(chain, axes=axes)
    q, qd, qdd = _state(5, 7)
    np.testing.assert_allclose(ref.fk(q), pm.fk(pc, q), atol=1e-12)
    np.testing.assert_allclose(ref.idc(q, qd, qdd), pm.idc_pinocchio(pc, chain, q, qd, qdd, motors), atol=1e-12)
    assert not np.allclose(ref.fk(q), ReferenceModel(chain).fk(q))


def test_idc_coefficients_structure():
    ref = ReferenceModel(random_chain(4, 5))
    q = _state(4, 5)[0]
    A, B = ref.idc_coefficients(q)
    assert np.all(np.triu(A) == 0)  # only k < i
    for i in range(4):
        for s in range(4):
            for k in range(4):
                if not s < k < i:
                    assert B[i, s, k] == 0
    # A depends only on the joints between the two axes: q of the last joint changes nothing
    q2 = q.copy()
    q2[-1] += 0.7
    np.testing.assert_array_equal(ref.idc_coefficients(q2)[0], A)


def test_rotations():
    rng = np.random.default_rng(0)
    for _ in range(5):
        rpy, axis = rng.uniform(-3, 3, 3), rng.normal(size=3)
        axis /= np.linalg.norm(axis)
        import pinocchio as pin

        np.testing.assert_allclose(rot_rpy(rpy), pin.rpy.rpyToMatrix(*rpy), atol=1e-14)
        R = rot_axis(axis, 0.9)
        np.testing.assert_allclose(R @ R.T, np.eye(3), atol=1e-14)
        np.testing.assert_allclose(R @ axis, axis, atol=1e-14)
        np.testing.assert_allclose(R, pin.exp3(0.9 * axis), atol=1e-14)


@pytest.mark.parametrize("seed", range(4))
def test_friction_regressor_is_first_order(seed):
    chain = random_chain(4, seed)
    nominal = ReferenceModel(chain)
    rng = np.random.default_rng(seed)
    qd = rng.uniform(-0.3, 0.3, 4)
    direction = rng.uniform(-1, 1, (4, 4)) * nominal.fr * 0.5
    Z = nominal.friction_regressor(qd)

    def error(t):
        true = ReferenceModel(chain, friction=nominal.fr + t * direction)
        return np.abs(
            true.friction(None, qd) - nominal.friction(None, qd) - np.einsum("ij,ij->i", Z, t * direction)
        ).max()

    e1, e2, e3 = error(0.2), error(0.1), error(0.05)
    assert e1 > 0
    assert 3.5 < e1 / e2 < 4.5 and 3.5 < e2 / e3 < 4.5  # O(|dF|^2)
    # exact in f_b and f_c
    d = np.zeros((4, 4))
    d[:, :2] = direction[:, :2]
    true = ReferenceModel(chain, friction=nominal.fr + d)
    np.testing.assert_allclose(
        true.friction(None, qd) - nominal.friction(None, qd), np.einsum("ij,ij->i", Z, d), atol=1e-15
    )


@pytest.mark.parametrize("n,seed", [(1, 0), (3, 1), (7, 2)])
def test_subsystem_satisfies_eq1(n, seed):
    chain = random_chain(n, seed)
    ref = ReferenceModel(chain)
    q, qd, _ = _state(n, seed)
    rng = np.random.default_rng(seed)
    tau, tau_c, tau_jf = rng.normal(size=n), rng.normal(size=n), rng.normal(size=n)
    qdd = ref.subsystem(q, qd, tau, tau_c, tau_jf)
    lhs = ref.im * ref.beta * qdd + ref.friction(q, qd) + ref.idc(q, qd, qdd) + tau_c / ref.beta
    np.testing.assert_allclose(lhs, tau + tau_jf, rtol=1e-12, atol=1e-12)
    # eq. (8)-(10): qdd = C + N tau + N tau_jf + T with T = -N L (no f_pos, no F_tilde)
    N = 1 / (ref.im * ref.beta)
    T = -N * ref.idc(q, qd, qdd)
    np.testing.assert_allclose(qdd, ref.known_dynamics(qd, tau_c) + N * (tau + tau_jf) + T, rtol=1e-10, atol=1e-10)


def test_sign_and_smooth_sign():
    x = np.array([-2.0, -1e-9, 0.0, 1e-9, 2.0])
    np.testing.assert_array_equal(sgn(x), [-1, -1, 0, 1, 1])
    np.testing.assert_allclose(sgn(x, 0.01), np.tanh(x / 0.01))
    sharp = ReferenceModel(random_chain(2, 0))
    smooth = ReferenceModel(random_chain(2, 0, sections={"model": {"sign_epsilon": 0.01}}))
    assert sharp.eps == 0.0 and smooth.eps == 0.01
    np.testing.assert_array_equal(sharp.friction(None, np.zeros(2)), 0.0)  # sgn(0) = 0
    np.testing.assert_array_equal(smooth.friction(None, np.zeros(2)), 0.0)
    small = np.array([0.002, -0.003])
    assert np.all(np.abs(smooth.friction(None, small)) < np.abs(sharp.friction(None, small)))
    big = np.array([0.5, -0.8])  # tanh(50) == 1 to rounding
    np.testing.assert_allclose(smooth.friction(None, big), sharp.friction(None, big), rtol=1e-14)
    np.testing.assert_allclose(smooth.friction_regressor(small)[:, 1], np.tanh(small / 0.01))
    # the keyword gives the configured key's friction (not just its stored value)
    keyword = ReferenceModel(random_chain(2, 0), sign_epsilon=0.01)
    for qd in (small, big, np.array([-0.01, 0.004])):
        np.testing.assert_array_equal(keyword.friction(None, qd), smooth.friction(None, qd))
        np.testing.assert_array_equal(keyword.friction_regressor(qd), smooth.friction_regressor(qd))


def test_pinocchio_dynamics_consistent():
    chain = random_chain(5, 3)
    pc = pm.build_pinocchio(chain)
    q, qd, qdd = _state(5, 3)
    M = pm.mass_matrix(pc, q)
    np.testing.assert_allclose(M, M.T)
    assert np.all(np.linalg.eigvalsh(M) > 0)
    np.testing.assert_allclose(
        pm.rnea(pc, q, qd, qdd), M @ qdd + pm.nonlinear_effects(pc, q, qd), rtol=1e-10, atol=1e-12
    )
    wd = pm.link_angular_accelerations(pc, q, qd, qdd)
    assert wd.shape == (3, 6) and np.all(wd[:, 0] == 0)
    # gravity torque of a static chain: -J_com^T m g summed over links (virtual work)
    g = pm.rnea(pc, q, np.zeros(5), np.zeros(5))
    import pinocchio as pin

    pin.jacobianCenterOfMass(pc.model, pc.data, q)
    total = sum(j.link.mass for j in chain.joints)
    np.testing.assert_allclose(g, -total * pc.data.Jcom.T @ np.array(chain.gravity), atol=1e-10)


def test_random_chain_deterministic_and_valid():
    a, b, c = random_chain(6, 42), random_chain(6, 42), random_chain(6, 43)
    assert isinstance(a, Chain) and a.n == 6
    assert a.canonical() == b.canonical() and a.config_hash() == b.config_hash()
    assert a.config_hash() != c.config_hash()
    assert random_config(6, 42) == random_config(6, 42)
    for j in a.joints:
        axis, motor = np.array(j.axis), np.array(j.motor_axis)
        assert abs(np.linalg.norm(axis) - 1) < 1e-12 and abs(np.linalg.norm(motor) - 1) < 1e-12
        assert np.max(np.abs(axis)) < 0.99  # not along a coordinate axis
        tilt = np.degrees(np.arccos(np.clip(axis @ motor, -1, 1)))
        assert 2.9 < tilt < 30.1
        assert 1e-5 <= j.rotor_inertia <= 1e-4 and 50 <= j.gear_ratio <= 160
        assert min(j.friction.as_tuple()) >= 0 and 5 <= j.friction.stribeck <= 50
        assert np.all(np.abs(j.origin_xyz) <= 0.3)
        ixx, iyy, izz, ixy, ixz, iyz = j.link.inertia
        I = np.array([[ixx, ixy, ixz], [ixy, iyy, iyz], [ixz, iyz, izz]])
        d = np.linalg.eigvalsh(I)
        assert d[0] > 0 and d[0] + d[1] >= d[2] and j.link.mass > 0
    plain = random_chain(3, 1, skewed=False, misaligned_motors=False)
    for j in plain.joints:
        assert sorted(np.abs(j.axis)) == [0, 0, 1] and j.motor_axis == j.axis


def test_references_are_independent_of_what_they_check():
    """The NumPy model and the Python controller load neither the SymPy derivation nor the
    controller generator (nor Jinja): they are written from the equations."""
    import subprocess
    import sys

    code = (
        "import sys, mrmgen.runtime.reference, mrmgen.runtime.controller; "
        "bad = [m for m in sys.modules if m.startswith(('mrmgen.derivation', 'mrmgen.codegen.controller_c', "
        "'mrmgen.codegen.render', 'jinja2', 'sympy', 'casadi'))]; print(bad); sys.exit(1 if bad else 0)"
    )
    r = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True)
    assert r.returncode == 0, r.stdout + r.stderr


_GENERATORS = ("mrmgen.derivation", "mrmgen.codegen", "jinja2", "sympy")


def _loaded_after(code: str, prefixes: tuple[str, ...]) -> list[str]:
    """The modules starting with `prefixes` that a fresh interpreter has loaded after `code`."""
    import subprocess
    import sys

    probe = f"import sys\n{code}\nprint('LOADED', sorted(m for m in sys.modules if m.startswith({prefixes!r})))"
    r = subprocess.run([sys.executable, "-c", probe], capture_output=True, text=True)
    assert r.returncode == 0, r.stdout + r.stderr
    line = [ln for ln in r.stdout.splitlines() if ln.startswith("LOADED ")][-1]
    return eval(line.removeprefix("LOADED "))


@pytest.mark.parametrize("module", ["mrmgen.runtime.validation.verify", "mrmgen.runtime.validation.target"])
def test_verifier_loads_no_generator(module):
    """What checks the generated code does not load what generated it (SymPy, Jinja, the
    generators): its inputs come from mrmgen.stimuli, its truth from the NumPy reference."""
    assert _loaded_after(f"import {module}", _GENERATORS) == []


@pytest.mark.parametrize("argv", [["keys"], ["--help"], ["verify", "--help"], ["import-urdf", "--help"]])
def test_light_cli_commands_load_no_heavy_dependency(argv):
    """`mrmgen keys` and the help texts answer without SymPy, CasADi or Pinocchio (each takes
    tenths of a second to import)."""
    code = (
        "import contextlib, io\n"
        "from mrmgen.cli import main\n"
        "with contextlib.redirect_stdout(io.StringIO()):\n"
        "    try:\n"
        f"        status = main({argv!r})\n"
        "    except SystemExit as exc:\n"
        "        status = exc.code\n"
        "assert status == 0, status"
    )
    assert _loaded_after(code, ("sympy", "casadi", "pinocchio", "jinja2", "mrmgen.codegen")) == []
