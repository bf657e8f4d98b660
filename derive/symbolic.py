"""Chain -> SymbolicModel: the SymPy derivation of docs/explanation/model.md, section 1 for an arbitrary chain.

Every generated function is a straight-line `Program`: each joint's intermediate results are
bound to fresh symbols, so the expressions stay O(1) per joint (SymPy would otherwise distribute
float coefficients into sums and make the recursion quadratic, docs/explanation/model.md, section 1a). Angular velocity
and acceleration are propagated in each joint's own "z-frame" (the joint frame turned by a fixed
rotation so that its axis is z), so a joint costs one symbolic rotation about z.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from functools import cached_property

import numpy as np
import sympy as sp

from mrmgen.config import Chain
from mrmgen.derivation import frames

ZERO = sp.Integer(0)
ONE = sp.Integer(1)
MINUS_ONE = sp.Integer(-1)


@dataclass
class Program:
    """Straight-line program: ordered inputs, assignments `symbol = expr`, ordered outputs."""

    name: str
    inputs: list[tuple[str, list[sp.Symbol]]]
    assignments: list[tuple[sp.Symbol, sp.Expr]]
    outputs: list[tuple[str, sp.Matrix]]

    def expanded(self, output: str | None = None) -> sp.Matrix:
        """An output written in the inputs only (the assignments substituted; for small chains)."""
        name = output or self.outputs[0][0]
        mat = dict(self.outputs)[name]
        env: dict[sp.Symbol, sp.Expr] = {}
        for sym, expr in self.assignments:
            env[sym] = expr.xreplace(env)
        return mat.xreplace(env)


class _Builder:
    """Collects assignments; `bind` gives an expression a fresh, deterministic name."""

    def __init__(self):
        self.assignments: list[tuple[sp.Symbol, sp.Expr]] = []

    def bind(self, name: str, expr: sp.Expr) -> sp.Expr:
        expr = sp.sympify(expr)
        if expr.is_Atom:  # a number or an existing symbol: nothing to share
            return expr
        sym = sp.Symbol(name)
        self.assignments.append((sym, expr))
        return sym

    def bind_vec(self, name: str, exprs) -> list[sp.Expr]:
        return [self.bind(f"{name}_{'xyz'[k]}", e) for k, e in enumerate(exprs)]


def _num(x: float) -> sp.Expr:
    """A numeric constant, with exact 0 and +-1 so that SymPy drops or folds them."""
    x = float(x)  # a numpy scalar would go through SymPy's numpy conversion, at many times the cost
    if x == 0.0:
        return ZERO
    if x == 1.0:
        return ONE
    if x == -1.0:
        return MINUS_ONE
    return sp.Float(x)  # 53-bit: exactly the configured double


# The expressions are built unevaluated, straight from their arguments (what evaluate=False does,
# without its cache look-up and argument conversion): SymPy's evaluated arithmetic (flattening,
# and the assumption queries on every new Float) would cost several times the rest of the
# derivation and change nothing but the order of the terms. All arguments are commutative.
def _is_zero(x) -> bool:
    return x is ZERO  # _num makes every exact 0 (and 1) SymPy's singleton; nothing folds Floats


def _is_one(x) -> bool:
    return x is ONE


def _lin(row, vec) -> sp.Expr:
    """Dot product of a constant row with a symbolic vector, skipping zero coefficients."""
    terms = []
    for c, v in zip(row, vec):
        if c == 0.0 or _is_zero(v):
            continue
        terms.append(v if c == 1.0 else _neg(v) if c == -1.0 else _mul(_num(c), v))
    return _add(*terms)


def _mat_vec(m: np.ndarray, vec) -> list[sp.Expr]:
    return [_lin(m[r], vec) for r in range(3)]


def _mul(*factors) -> sp.Expr:
    """The product; exact 0 absorbs, exact 1 drops out."""
    if any(_is_zero(f) for f in factors):
        return ZERO
    rest = [f for f in factors if not _is_one(f)]
    if not rest:
        return ONE
    return rest[0] if len(rest) == 1 else sp.Mul._from_args(rest, True)


def _add(*terms) -> sp.Expr:
    nonzero = [t for t in terms if not _is_zero(t)]
    if not nonzero:
        return ZERO
    return nonzero[0] if len(nonzero) == 1 else sp.Add._from_args(nonzero, True)


def _neg(x) -> sp.Expr:
    return -x if x.is_Number else _mul(MINUS_ONE, x)


def _rz_t(c, s, u) -> list[sp.Expr]:
    """Rz(q)^T u: the one symbolic rotation a joint costs."""
    return [_add(_mul(c, u[0]), _mul(s, u[1])), _add(_mul(c, u[1]), _neg(_mul(s, u[0]))), u[2]]


def _rz(c, s, u) -> list[sp.Expr]:
    """Rz(q) u."""
    return [_add(_mul(c, u[0]), _neg(_mul(s, u[1]))), _add(_mul(s, u[0]), _mul(c, u[1])), u[2]]


def _sq(x: sp.Expr) -> sp.Expr:
    return sp.Pow(x, 2, evaluate=False)


def _sgn(x: sp.Expr, eps: float) -> sp.Expr:
    """sgn of eq. (4) (sgn(0) = 0), or the configured smooth tanh(x/eps), x/eps as x times the
    double nearest 1/eps (what SymPy made of the division)."""
    if eps == 0.0:
        return sp.sign(x, evaluate=False)
    return sp.tanh(_mul(_num(1.0 / eps), x), evaluate=False)


def _stribeck(qd: sp.Expr, f_t: float) -> sp.Expr:
    """exp(-f_t qd^2) of eq. (4) and (7)."""
    return ONE if f_t == 0.0 else sp.exp(_mul(_num(-f_t), _sq(qd)), evaluate=False)


def _trig(q: list[sp.Symbol]) -> list[tuple[sp.Expr, sp.Expr]]:
    """(cos q_i, sin q_i) per joint, built once (unevaluated: SymPy's evaluation of cos of a real
    symbol finds nothing to simplify, after a round of assumption queries)."""
    return [(sp.cos(x, evaluate=False), sp.sin(x, evaluate=False)) for x in q]


@dataclass
class SymbolicModel:
    """The derived model of one chain: symbols, one Program per generated function, and the
    paper's quantities (A, B of eq. 2, C_i and T_i of eq. 10) for inspection."""

    chain: Chain
    q: list[sp.Symbol]
    qd: list[sp.Symbol]
    qdd: list[sp.Symbol]
    tau: list[sp.Symbol]
    tau_c: list[sp.Symbol]
    tau_jf: list[sp.Symbol]
    programs: dict[str, Program] = field(default_factory=dict)

    @property
    def n(self) -> int:
        return self.chain.n

    # -- world-frame quantities, expanded in q (meant for inspection of small chains) --------
    @cached_property
    def joint_axes(self) -> sp.Matrix:
        """h_q,k in the base frame, one column per joint."""
        return self.programs["joint_axes"].expanded("h_q")

    @cached_property
    def motor_axes(self) -> sp.Matrix:
        """h_m,k in the base frame, one column per joint."""
        return self.programs["motor_axes"].expanded("h_m")

    def idc_A(self) -> sp.Matrix:
        """A^i_n = h_m,i . h_q,n for n < i, eq. (2); zero elsewhere."""
        hq, hm = self.joint_axes, self.motor_axes
        return sp.Matrix(self.n, self.n, lambda i, k: hm[:, i].dot(hq[:, k]) if k < i else 0)

    def idc_B(self) -> dict[tuple[int, int, int], sp.Expr]:
        """B^i_sn = h_m,i . (h_q,s x h_q,n) for s < n < i, eq. (2), keyed (i, s, n), 0-based."""
        hq, hm = self.joint_axes, self.motor_axes
        return {
            (i, s, k): hm[:, i].dot(hq[:, s].cross(hq[:, k])) for i in range(self.n) for k in range(i) for s in range(k)
        }

    def idc_sum_form(self) -> list[sp.Expr]:
        """L_i written as the double sum of eq. (2) with A and B (O(n^3) terms)."""
        A, B = self.idc_A(), self.idc_B()
        out = []
        for i, j in enumerate(self.chain.joints):
            acc = sum((A[i, k] * self.qdd[k] for k in range(i)), ZERO)
            acc += sum((B[(i, s, k)] * self.qd[s] * self.qd[k] for k in range(i) for s in range(k)), ZERO)
            out.append(_num(j.rotor_inertia) * acc)
        return out

    def known_part(self) -> list[sp.Expr]:
        """C_i(x_i) of eq. (10), in qd_i and tau_c,i."""
        return list(dict(self.programs["known_dynamics"].outputs)["C"])

    def uncertain_part(self):
        """T_i(x) of eq. (10) with symbols L_i, f_pos,i and F_tilde_i (4 per joint):
        T_i = -N_i (L_i + f_pos,i + Z_i . F_tilde_i). Returns (T, L, f_pos, F_tilde)."""
        n = self.n
        L = sp.symbols(f"L_1:{n + 1}", real=True)
        f_pos = sp.symbols(f"f_pos_1:{n + 1}", real=True)
        F = [sp.symbols(f"F_tilde_{i + 1}_1:5", real=True) for i in range(n)]
        Z = dict(self.programs["friction_regressor"].outputs)["Z"]
        T = [
            -_num(1.0 / (j.rotor_inertia * j.gear_ratio))
            * (L[i] + f_pos[i] + sum((Z[i, k] * F[i][k] for k in range(4)), ZERO))
            for i, j in enumerate(self.chain.joints)
        ]
        return T, L, f_pos, F


def derive_model(chain: Chain) -> SymbolicModel:
    """Derive every function of docs/reference/generated-folder.md (plus the documented extensions) for `chain`."""
    n = chain.n
    sym = lambda base: list(sp.symbols(f"{base}_1:{n + 1}", real=True))  # noqa: E731
    m = SymbolicModel(chain, sym("q"), sym("qd"), sym("qdd"), sym("tau"), sym("tau_c"), sym("tau_jf"))
    geo = frames.chain_geometry(chain)
    eps = chain.model.sign_epsilon
    trig = _trig(m.q)

    m.programs["idc"] = _idc_program(m, geo, eps, trig, qdd=m.qdd)
    m.programs["subsystem"] = _idc_program(m, geo, eps, trig, qdd=None)
    m.programs.update(_friction_programs(m, eps))
    m.programs.update(_kinematics_programs(m, geo, trig))
    return m


def _friction_law(j, qd, eps) -> sp.Expr:
    """f_i of eq. (4) with the nominal parameters (f_pos is unknown to the model: 0)."""
    fr = j.friction
    s = _sgn(qd, eps)
    stiction = _add(_num(fr.coulomb), _mul(_num(fr.static), _stribeck(qd, fr.stribeck)))
    return _add(_mul(_num(fr.viscous), qd), _mul(stiction, s))


def _idc_program(m: SymbolicModel, geo, eps: float, trig, qdd) -> Program:
    """IDC (eq. 2) by the O(n) recursion of docs/explanation/model.md, section 1a; with qdd=None, the subsystem (eq. 1)
    instead: qdd_i solved joint by joint, base to tip, from the already known qdd_k, k < i."""
    chain, b = m.chain, _Builder()
    w = [ZERO] * 3  # angular velocity of the parent link, in its z-frame (fixed base: 0)
    wd = [ZERO] * 3  # its angular acceleration
    L_out, qdd_out = [], []
    for i, j in enumerate(chain.joints):
        g = geo[i]
        # L_i = I_m,i h_m,i . omegadot_{i-1}  (eq. 2 via the recursion)
        L_i = b.bind(f"L_{i + 1}", _lin(j.rotor_inertia * g.motor_in_parent, wd))
        L_out.append(L_i)
        if qdd is None:  # eq. (1): I_m beta qdd + f + L + tau_c/beta = tau + tau_jf
            # divisions as products with the double nearest the reciprocal, as SymPy made them
            tau_c = _mul(_num(1.0 / j.gear_ratio), m.tau_c[i])
            rhs = _add(m.tau[i], m.tau_jf[i], _neg(_friction_law(j, m.qd[i], eps)), _neg(L_i), _neg(tau_c))
            qdd_i = b.bind(f"qdd_{i + 1}", _mul(_num(1.0 / (j.rotor_inertia * j.gear_ratio)), rhs))
            qdd_out.append(qdd_i)
        else:
            qdd_i = qdd[i]
        if i == chain.n - 1:
            break  # the tip link's motion feeds no motor
        c = b.bind(f"c_{i + 1}", trig[i][0])
        s = b.bind(f"s_{i + 1}", trig[i][1])
        u = b.bind_vec(f"u_{i + 1}", _mat_vec(g.K.T, w))  # parent rates in frame i, before q_i
        v = b.bind_vec(f"v_{i + 1}", _rz_t(c, s, u))
        a = b.bind_vec(f"a_{i + 1}", _mat_vec(g.K.T, wd))
        ra = _rz_t(c, s, a)
        qd_i = m.qd[i]
        w = b.bind_vec(f"w_{i + 1}", [v[0], v[1], _add(v[2], qd_i)])
        # omegadot_i = omegadot_{i-1} + h_q,i qdd_i + omega_{i-1} x h_q,i qd_i, h_q,i = z here
        wd = b.bind_vec(
            f"wd_{i + 1}", [_add(ra[0], _mul(v[1], qd_i)), _add(ra[1], _neg(_mul(v[0], qd_i))), _add(ra[2], qdd_i)]
        )
    if qdd is None:
        return Program(
            "subsystem",
            [("q", m.q), ("qd", m.qd), ("tau", m.tau), ("tau_c", m.tau_c), ("tau_jf", m.tau_jf)],
            b.assignments,
            [("qdd", sp.Matrix(qdd_out))],
        )
    return Program("idc", [("q", m.q), ("qd", m.qd), ("qdd", m.qdd)], b.assignments, [("L", sp.Matrix(L_out))])


def friction_programs(chain: Chain) -> dict[str, Program]:
    """The programs `friction` (eq. 4) and `friction_regressor` (eq. 7) of `chain` alone, as
    derive_model makes them, without the cost of the kinematics: identification (runtime/
    identification) re-linearises eq. (5) about each new estimate by deriving them again."""
    n = chain.n
    sym = lambda base: list(sp.symbols(f"{base}_1:{n + 1}", real=True))  # noqa: E731
    m = SymbolicModel(chain, sym("q"), sym("qd"), sym("qdd"), sym("tau"), sym("tau_c"), sym("tau_jf"))
    progs = _friction_programs(m, chain.model.sign_epsilon)
    return {k: progs[k] for k in ("friction", "friction_regressor")}


def _friction_programs(m: SymbolicModel, eps: float) -> dict[str, Program]:
    chain = m.chain
    f = sp.Matrix([_friction_law(j, m.qd[i], eps) for i, j in enumerate(chain.joints)])
    rows = []
    for i, j in enumerate(chain.joints):  # eq. (7) at the nominal f_s, f_t
        qd, s = m.qd[i], _sgn(m.qd[i], eps)
        e = _stribeck(qd, j.friction.stribeck)
        rows.append([qd, s, _mul(e, s), _mul(_num(-j.friction.static), _sq(qd), e, s)])
    # eq. (10): C_i = -N_i (f_i + tau_c,i / beta_i), N_i = 1 / (I_m,i beta_i)
    C = [
        _mul(_num(-1.0 / (j.rotor_inertia * j.gear_ratio)), _add(f[i], _mul(_num(1.0 / j.gear_ratio), m.tau_c[i])))
        for i, j in enumerate(chain.joints)
    ]
    return {
        "friction": Program("friction", [("q", m.q), ("qd", m.qd)], [], [("f", f)]),
        "friction_regressor": Program("friction_regressor", [("qd", m.qd)], [], [("Z", sp.Matrix(rows))]),
        "known_dynamics": Program("known_dynamics", [("qd", m.qd), ("tau_c", m.tau_c)], [], [("C", sp.Matrix(C))]),
    }


def _world_rotations(m: SymbolicModel, geo, trig, b: _Builder):
    """Forward pass: rows of R_i = R_{i-1} K_i Rz(q_i) (z-frame i in the base) and, with R_{i-1},
    the world motor axes; R_0 = I, so joint 1 costs no matrix product."""
    R = [[_num(float(x)) for x in row] for row in np.eye(3)]
    rotations, motors = [], []
    for i in range(m.n):
        g = geo[i]
        motors.append([_lin(g.motor_in_parent, R[r]) for r in range(3)])
        M = [[b.bind(f"M_{i + 1}_{r}{k}", _lin(g.K[:, k], R[r])) for k in range(3)] for r in range(3)]
        c = b.bind(f"kc_{i + 1}", trig[i][0])
        s = b.bind(f"ks_{i + 1}", trig[i][1])
        R = [b.bind_vec(f"R_{i + 1}_{r}", _rz_t(c, s, M[r])) for r in range(3)]  # row r of M Rz
        rotations.append(R)
    return rotations, motors


def _tool_offsets(m: SymbolicModel, geo, trig, b: _Builder) -> list[list[sp.Expr]]:
    """Backward pass: u_i = tool point relative to joint i, in z-frame i; u_0 is the tool point
    in the base. u_{i-1} = r_i + K_i Rz(q_i) u_i (24 operations a joint)."""
    u = [[_num(x) for x in geo.tool]]
    for i in reversed(range(m.n)):
        g = geo[i]
        c = b.bind(f"kc_{i + 1}", trig[i][0])
        s = b.bind(f"ks_{i + 1}", trig[i][1])
        rz = b.bind_vec(f"rz{i + 1}", _rz(c, s, u[0]))  # Rz(q_i) u_i
        u.insert(0, b.bind_vec(f"u{i}", [_add(_num(g.r[r]), _lin(g.K[r], rz)) for r in range(3)]))
    return u


def _kinematics_programs(m: SymbolicModel, geo, trig) -> dict[str, Program]:
    """Tool point (eq. 24's chi), its Jacobian, and the world-frame joint and motor axes."""
    ins = [("q", m.q)]
    b = _Builder()
    u = _tool_offsets(m, geo, trig, b)
    # fk is the backward pass alone; the forward pass below extends the same assignments
    fk = Program("fk", ins, list(b.assignments), [("p", sp.Matrix(u[0]))])
    R, motors = _world_rotations(m, geo, trig, b)
    J = sp.zeros(3, m.n)
    for k in range(m.n):  # J_k = h_q,k x (p - o_k) = R_k (e_z x u_k)
        uk = u[k + 1]
        J[:, k] = sp.Matrix([_add(_mul(R[k][r][1], uk[0]), _neg(_mul(R[k][r][0], uk[1]))) for r in range(3)])
    jac = Program("jacobian", ins, b.assignments, [("J", J)])
    # both from one pass (the Jacobian's backward pass ends at the tool point): what an inverse
    # kinematics iteration needs, at the cost of the Jacobian alone
    kin = Program("kinematics", ins, b.assignments, [("p", sp.Matrix(u[0])), ("J", J)])
    # the world axes come out of the same forward pass
    hq = sp.Matrix(3, m.n, lambda r, k: R[k][r][2])
    hm = sp.Matrix(3, m.n, lambda r, k: motors[k][r])
    return {
        "fk": fk,
        "jacobian": jac,
        "kinematics": kin,
        "joint_axes": Program("joint_axes", ins, b.assignments, [("h_q", hq)]),
        "motor_axes": Program("motor_axes", ins, b.assignments, [("h_m", hm)]),
    }
