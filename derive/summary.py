"""A readable account of a derived model, for `mrmgen derive CONFIG`."""

from __future__ import annotations

import sympy as sp

from mrmgen.derivation.symbolic import SymbolicModel
from mrmgen.derivation.to_casadi import ModelFunctions, arithmetic_operations

_EXPAND_UP_TO = 3  # joints; beyond that the expanded expressions stop being readable


def _vec(v) -> str:
    return "[" + ", ".join(f"{x:+.4f}" for x in v) + "]"


def _short(e: sp.Expr) -> sp.Expr:
    return sp.nsimplify(e, tolerance=1e-12, rational=False) if e.free_symbols else e


def summary(model: SymbolicModel, mf: ModelFunctions, latex: bool = False, seconds: float | None = None) -> str:
    ch = model.chain
    out = [
        f"robot {ch.name}: {ch.n} joints, tool at {_vec(ch.tool_xyz)} in the last link frame"
        + (f", derived in {seconds:.2f} s" if seconds is not None else "")
    ]
    out.append("")
    out.append(
        f"{'joint':<12} {'axis h_q':<26} {'motor axis h_m':<26} {'I_m':>9} {'beta':>7}  friction f_b f_c f_s f_t"
    )
    for j in ch.joints:
        out.append(
            f"{j.name:<12} {_vec(j.axis):<26} {_vec(j.motor_axis):<26} {j.rotor_inertia:>9.2e} "
            f"{j.gear_ratio:>7.1f}  " + " ".join(f"{x:g}" for x in j.friction.as_tuple())
        )
    out.append("")
    out.append(f"{'function':<34} {'inputs':<34} {'outputs':<14} {'steps':>6} {'ops':>6}")
    for short, f in mf.functions.items():
        ins = ", ".join(f"{f.name_in(i)}[{f.size1_in(i)}]" for i in range(f.n_in()))
        outs = ", ".join(f"{f.name_out(i)}[{f.size1_out(i)}x{f.size2_out(i)}]" for i in range(f.n_out()))
        steps = len(model.programs[short].assignments)
        out.append(f"{f.name():<34} {ins:<34} {outs:<14} {steps:>6} {arithmetic_operations(f):>6}")
    out.append("  (steps: intermediate results bound to fresh symbols; ops: arithmetic in the generated C)")
    out.append("")
    out.append(
        "IDC, eq. (2), by the O(n) recursion (docs/explanation/model.md, section 1a), each joint in its own z-frame:"
    )
    out.append("  w_i  = Rz(q_i)^T K_i^T w_{i-1} + e_z qd_i")
    out.append("  wd_i = Rz(q_i)^T K_i^T wd_{i-1} + (Rz^T K^T w_{i-1}) x e_z qd_i + e_z qdd_i")
    out.append("  L_i  = I_m,i h_m,i . wd_{i-1},  L_1 = 0")
    out.append(
        "friction, eq. (4):  f_i = f_b qd + (f_c + f_s exp(-f_t qd^2)) sgn(qd)"
        + ("" if ch.model.sign_epsilon == 0 else f"   [sgn = tanh(qd/{ch.model.sign_epsilon:g})]")
    )
    out.append("")
    if ch.n <= _EXPAND_UP_TO:
        idc = model.programs["idc"].expanded()
        f = dict(model.programs["friction"].outputs)["f"]
        Z = dict(model.programs["friction_regressor"].outputs)["Z"]
        C = model.known_part()
        for i in range(ch.n):
            out.append(f"L_{i + 1} = {_short(idc[i])}")
        for i in range(ch.n):
            out.append(f"f_{i + 1} = {f[i]}")
        for i in range(ch.n):
            out.append(f"Z_{i + 1} = {list(Z.row(i))}")
        for i in range(ch.n):
            out.append(f"C_{i + 1} = {C[i]}")
    else:
        out.append(
            f"(expanded expressions are printed for chains of up to {_EXPAND_UP_TO} joints; "
            "--latex prints every program at any size, mrmgen.derive(CONFIG).programs[...] holds them)"
        )
    if latex:
        from mrmgen.derivation.latex import latex_lines

        out += ["", "LaTeX, in the paper's notation:", *latex_lines(model)]
    return "\n".join(out)
