"""The derived model as LaTeX in the paper's notation, for `mrmgen derive CONFIG --latex`.

Every program of the model, one equation per joint: the IDC `L_i` as the double sum of eq. (2)
in its coefficients `A`, `B` (readable at any number of joints) and, for small chains, written out,
friction `f_i` (4), the regressor `Z_i` (7), the known and the uncertain part `C_i`, `T_i` (10),
the subsystem (1) solved for `\\ddot q_i`, and for small chains the tool point.
"""

from __future__ import annotations

import re

import sympy as sp

from mrmgen.derivation.symbolic import SymbolicModel

# joints: past that the written-out IDC and the tool point's product of rotations are pages long
_EXPANDED_UP_TO = _FK_UP_TO = 3

# generated symbol name -> its LaTeX in the paper's notation (the groups fill {0}, {1})
_NOTATION = (
    (re.compile(r"qdd_(\d+)"), "\\ddot q_{{{0}}}"),
    (re.compile(r"qd_(\d+)"), "\\dot q_{{{0}}}"),
    (re.compile(r"q_(\d+)"), "q_{{{0}}}"),
    (re.compile(r"tau_c_(\d+)"), "\\tau_{{c,{0}}}"),
    (re.compile(r"tau_jf_(\d+)"), "\\tau_{{jf,{0}}}"),
    (re.compile(r"tau_(\d+)"), "\\tau_{{{0}}}"),
    (re.compile(r"f_pos_(\d+)"), "f_{{pos,{0}}}"),
    (re.compile(r"F_tilde_(\d+)_(\d+)"), "\\tilde F_{{{0},{1}}}"),
    (re.compile(r"L_(\d+)"), "L_{{{0}}}"),
    (re.compile(r"f_(\d+)"), "f_{{{0}}}"),
)


def _name(symbol: sp.Symbol) -> str:
    for pattern, latex in _NOTATION:
        match = pattern.fullmatch(symbol.name)
        if match:
            return latex.format(*match.groups())
    return sp.latex(symbol)


def _tex(expr) -> str:
    expr = sp.sympify(expr).evalf(4)  # four significant digits: the model's constants, readable
    names = {s: _name(s) for s in expr.free_symbols}
    return sp.latex(expr, symbol_names=names, full_prec=False)


def _idc_sum(model: SymbolicModel, i: int) -> str:
    """L_i = I_{m,i} (sum_{n<i} A^i_n qdd_n + sum_{s<n<i} B^i_{sn} qd_s qd_n), its coefficients
    named: their values depend on the posture for axes that are not parallel."""
    if i == 0:
        return "0"
    k = i + 1
    terms = [f"A^{{{k}}}_{{{m + 1}}} \\ddot q_{{{m + 1}}}" for m in range(i)]
    terms += [
        f"B^{{{k}}}_{{{s + 1}{m + 1}}} \\dot q_{{{s + 1}}} \\dot q_{{{m + 1}}}" for m in range(i) for s in range(m)
    ]
    return f"{_tex(sp.Float(model.chain.joints[i].rotor_inertia))} \\left(" + " + ".join(terms) + " \\right)"


def latex_lines(model: SymbolicModel) -> list[str]:
    """One LaTeX equation per line, grouped by program, each group headed by a comment line."""
    ch, n = model.chain, model.n
    f = dict(model.programs["friction"].outputs)["f"]
    Z = dict(model.programs["friction_regressor"].outputs)["Z"]
    T, L, _, _ = model.uncertain_part()
    out = ["% IDC, eq. (2), with A^i_n = h_{m,i} . h_{q,n} and B^i_{sn} = h_{m,i} . (h_{q,s} x h_{q,n})"]
    out += [f"L_{{{i + 1}}} = {_idc_sum(model, i)}" for i in range(n)]
    if n <= _EXPANDED_UP_TO:
        out.append("% IDC written out in q, qd, qdd")
        out += [f"L_{{{i + 1}}} = {_tex(e)}" for i, e in enumerate(model.programs["idc"].expanded("L"))]
    out.append("% friction, eq. (4)")
    out += [f"f_{{{i + 1}}} = {_tex(f[i])}" for i in range(n)]
    out.append("% friction regressor, eq. (7): f(F + dF) - f(F) = Z_i dF, dF = (f_b, f_c, f_s, f_t)")
    out += [f"Z_{{{i + 1}}} = {_tex(sp.Matrix(Z.row(i)))}" for i in range(n)]
    out.append("% known part, eq. (10)")
    out += [f"C_{{{i + 1}}} = {_tex(c)}" for i, c in enumerate(model.known_part())]
    out.append("% uncertain part, eq. (10)")
    out += [f"T_{{{i + 1}}} = {_tex(t)}" for i, t in enumerate(T)]
    out.append("% joint subsystem with joint torque feedback, eq. (1), solved base to tip")
    fsym = sp.symbols(f"f_1:{n + 1}", real=True)
    for i, j in enumerate(ch.joints):
        tau, tau_c, tau_jf = (sp.Symbol(f"{s}_{i + 1}", real=True) for s in ("tau", "tau_c", "tau_jf"))
        rhs = (tau + tau_jf - tau_c / sp.Float(j.gear_ratio) - fsym[i] - L[i]) / sp.Float(
            j.rotor_inertia * j.gear_ratio
        )
        out.append(f"\\ddot q_{{{i + 1}}} = {_tex(rhs)}")
    if n <= _FK_UP_TO:
        out.append("% tool point")
        out.append(f"p = {_tex(model.programs['fk'].expanded('p'))}")
    else:
        out.append(f"% tool point: printed for chains of up to {_FK_UP_TO} joints")
    return out
