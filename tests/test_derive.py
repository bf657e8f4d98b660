"""The symbolic model: the O(n) recursion against the paper's sums, eq. (10), scaling."""

from __future__ import annotations

import numpy as np
import pytest
import sympy as sp
from conftest import EXAMPLE, run_cli, under_hash_seeds

from mrmgen.config import load
from mrmgen.derivation import arithmetic_operations, derive_model, model_functions
from mrmgen.runtime.testdata.chains import random_chain


def _numeric(model, exprs, values):
    subs = {}
    for name, vals in values.items():
        subs.update(dict(zip(getattr(model, name), vals)))
    return np.array([float(sp.sympify(e).xreplace(subs)) for e in exprs])


@pytest.mark.parametrize("n,seed", [(1, 0), (2, 1), (3, 2), (4, 3)])
def test_recursion_equals_double_sum_of_eq2(n, seed):
    """The generated recursion and the A/B double sum of eq. (2) are the same function."""
    model = derive_model(random_chain(n, seed))
    rng = np.random.default_rng(seed)
    rec, sums = model.programs["idc"].expanded("L"), model.idc_sum_form()
    for _ in range(3):
        vals = {"q": rng.uniform(-3, 3, n), "qd": rng.uniform(-2, 2, n), "qdd": rng.uniform(-5, 5, n)}
        a, b = _numeric(model, rec, vals), _numeric(model, sums, vals)
        assert np.allclose(a, b, rtol=1e-12, atol=1e-15 * max(1.0, np.abs(b).max()))
    assert rec[0] == 0


def test_A_and_B_depend_only_on_joints_between_the_axes():
    """A^i_k = h_m,i . h_q,k: h_q,k is fixed in link k, h_m,i in link i-1, so only the joints
    k+1 .. i-1 between them move A (docs/explanation/model.md, section 1); likewise B^i_sk moves
    with s+1 .. i-1 only."""
    n = 4
    model = derive_model(random_chain(n, 7))
    A, B = model.idc_A(), model.idc_B()
    rng = np.random.default_rng(7)
    q0 = rng.uniform(-3, 3, n)
    ev = lambda e, q: float(sp.sympify(e).xreplace(dict(zip(model.q, q))))  # noqa: E731
    for j in range(n):
        q1 = q0.copy()
        q1[j] += 0.7
        for i in range(n):
            for k in range(i):
                if not (k < j < i):
                    assert abs(ev(A[i, k], q1) - ev(A[i, k], q0)) < 1e-12, (i, k, j)
        for (i, s, k), e in B.items():
            if not (s < j < i):
                assert abs(ev(e, q1) - ev(e, q0)) < 1e-12, (i, s, k, j)
    assert all(A[i, k] == 0 for i in range(n) for k in range(i, n))


def test_subsystem_is_eq9_with_C_and_T():
    """qdd_i = C_i + N_i tau_i + N_i tau_jf,i + T_i, eq. (9), with F_tilde = 0 and f_pos = 0."""
    chain = random_chain(3, 5)
    model = derive_model(chain)
    rng = np.random.default_rng(5)
    n = chain.n
    vals = {k: rng.uniform(-1, 1, n) for k in ("q", "qd", "tau", "tau_c", "tau_jf")}
    qdd = _numeric(model, model.programs["subsystem"].expanded("qdd"), vals)
    C = _numeric(model, model.known_part(), vals)
    T, L, f_pos, F = model.uncertain_part()
    L_val = _numeric(model, model.programs["idc"].expanded("L"), {**vals, "qdd": qdd})
    subs = {
        **{L[i]: L_val[i] for i in range(n)},
        **{f_pos[i]: 0 for i in range(n)},
        **{F[i][k]: 0 for i in range(n) for k in range(4)},
    }
    T_val = np.array([float(t.xreplace(subs)) for t in T])
    N = np.array([1.0 / (j.rotor_inertia * j.gear_ratio) for j in chain.joints])
    assert np.allclose(qdd, C + N * vals["tau"] + N * vals["tau_jf"] + T_val, rtol=1e-12, atol=1e-9)


def _idc_ops(n: int) -> int:
    return arithmetic_operations(model_functions(derive_model(random_chain(n, 11)))["idc"])


@pytest.mark.slow
def test_idc_cost_is_linear_and_at_most_60_per_joint():
    """The generated IDC costs what the recursion costs (about 53 a joint), not the O(n^3) sum."""
    sizes = [6, 12, 24, 48]
    ops = [_idc_ops(n) for n in sizes]
    per_joint = np.diff(ops) / np.diff(sizes)
    assert per_joint.max() <= 60, (sizes, ops)
    assert per_joint.max() - per_joint.min() <= 1.0, (sizes, ops)  # linear: constant increment


def test_axis_aligned_chain_costs_less():
    """Snapped constants: a planar chain's IDC has no dead multiplications by 1e-17."""
    f = model_functions(derive_model(load(EXAMPLE)))["idc"]
    assert arithmetic_operations(f) <= 2


@pytest.mark.slow
def test_derivation_is_deterministic():
    a = derive_model(random_chain(5, 2)).programs["jacobian"]
    b = derive_model(random_chain(5, 2)).programs["jacobian"]
    assert [str(x) for x in a.assignments] == [str(x) for x in b.assignments]
    assert str(a.outputs) == str(b.outputs)
    code = (
        "import hashlib\n"
        "from mrmgen.derivation import derive_model\n"
        "from mrmgen.runtime.testdata.chains import random_chain\n"
        "p = derive_model(random_chain(5, 2)).programs\n"
        "for name in sorted(p):\n"
        "    text = repr([str(x) for x in p[name].assignments]) + str(p[name].outputs)\n"
        "    print(name, hashlib.sha256(text.encode()).hexdigest())\n"
    )
    first, second = under_hash_seeds(code)
    assert first == second and "jacobian " in first


def test_derive_cli_prints_summary():
    r = run_cli("derive", EXAMPLE, "--latex")
    assert r.returncode == 0, r.stderr
    for needle in ("paper_2dof_idc", "paper_2dof_friction_regressor", "L_2 = ", "C_1 = ", "LaTeX", "L_{2} = ", "tanh"):
        assert needle in r.stdout


def test_jacobian_and_fk_call_kinematics_instead_of_their_own_copies():
    """<name>_jacobian and <name>_fk are <name>_kinematics' J and p: the same numbers, and in the
    C each one short wrapper calling the kinematics code (which exists once in the model file)."""
    import re

    from mrmgen.codegen.model_c import model_sources

    chain = random_chain(6, 5, name="r6")
    mf = model_functions(derive_model(chain))
    q = np.random.default_rng(1).uniform(-3, 3, 6)
    p, J = (np.array(x) for x in mf["kinematics"](q))
    for short, value in (("jacobian", J), ("fk", p)):
        assert not mf[short].is_a("SXFunction")
        np.testing.assert_array_equal(np.array(mf[short](q)), value)
        assert arithmetic_operations(mf[short]) > 0
    text = model_sources(mf)["r6_model.c"]
    for short in ("jacobian", "fk"):
        body = text.split(f"/* r6_{short}:", 1)[1].split(f"int r6_{short}(", 1)[0]
        assert body.count("\n") < 20 and re.search(r"if \(casadi_f\d+\(", body), short
    # the copies they replaced: the same model translated on its own is longer by about the
    # Jacobian and fk; its fk gives the same tool point as the kinematics
    before = model_functions(derive_model(chain), jacobian_from_kinematics=False)
    assert before["fk"].is_a("SXFunction") and before["jacobian"].is_a("SXFunction")
    np.testing.assert_array_equal(np.array(before["fk"](q)), p)
    alone = model_sources(before)["r6_model.c"]
    assert len(alone) > len(text) * 1.2
