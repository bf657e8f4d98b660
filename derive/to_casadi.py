"""SymbolicModel -> ModelFunctions: each Program becomes a casadi.Function with the names and
argument order of docs/reference/generated-folder.md.

The translation walks the SymPy graph with a memo (no lambdify), so a subtree shared in SymPy
stays one node in CasADi, and every assignment of the program is converted exactly once.
"""

from __future__ import annotations

from dataclasses import dataclass

import casadi as ca
import sympy as sp

from mrmgen.derivation.symbolic import Program, SymbolicModel

# the functions of docs/reference/generated-folder.md first, in its order, then the documented extensions.
FUNCTIONS = ("idc", "friction", "friction_regressor", "subsystem", "fk", "jacobian", "known_dynamics", "kinematics")

# CasADi's own operation codes: SX.binary/SX.unary build the node that x * y, sin(x), ... build,
# without the operators' overload resolution, which costs several times the node (the translation
# of a 24-joint model calls them some 6000 times).
_UNARY = {
    sp.sin: ca.OP_SIN,
    sp.cos: ca.OP_COS,
    sp.exp: ca.OP_EXP,
    sp.tanh: ca.OP_TANH,
    sp.sign: ca.OP_SIGN,
    sp.Abs: ca.OP_FABS,
}
_BINARY, _UNARY_OP = ca.SX.binary, ca.SX.unary
_ADD, _SUB, _MUL, _NEG = ca.OP_ADD, ca.OP_SUB, ca.OP_MUL, ca.OP_NEG
_MINUS_ONE = sp.S.NegativeOne  # a singleton: every -1 of SymPy is this object


@dataclass
class ModelFunctions:
    name: str
    functions: dict[str, ca.Function]  # keyed by short name ("idc"), named "<robot>_idc"

    def __getitem__(self, short: str) -> ca.Function:
        return self.functions[short]

    def __iter__(self):
        return iter(self.functions.values())


class _Translator:
    def __init__(self, env: dict[sp.Symbol, ca.SX]):
        self.memo: dict[sp.Basic, ca.SX] = dict(env)
        self.numbers: dict[object, ca.SX] = {}  # one node per value, keyed without hashing a Float

    def __call__(self, e: sp.Basic) -> ca.SX:
        if e.is_Number:
            key = e._mpf_ if e.is_Float else e
            hit = self.numbers.get(key)
            if hit is None:
                hit = self.numbers[key] = ca.SX(float(e))
            return hit
        hit = self.memo.get(e)
        if hit is not None:
            return hit
        out = self._convert(e)
        self.memo[e] = out
        return out

    def _convert(self, e: sp.Basic) -> ca.SX:
        if e.is_Symbol:
            raise KeyError(f"free symbol {e} is neither an input nor assigned")
        if e.is_Add:
            args = e.args
            acc = self(args[0])
            for a in args[1:]:
                # a - b reads better and costs the same as a + (-1*b)
                if a.is_Mul and a.args[0] is _MINUS_ONE:
                    acc = _BINARY(_SUB, acc, self(_rest(a)))
                else:
                    acc = _BINARY(_ADD, acc, self(a))
            return acc
        if e.is_Mul:
            args = e.args
            if args[0] is _MINUS_ONE:
                return _UNARY_OP(_NEG, self(_rest(e)))
            acc = self(args[0])
            for a in args[1:]:
                acc = _BINARY(_MUL, acc, self(a))
            return acc
        if e.is_Pow:
            base, ex = e.args
            b = self(base)
            if ex == 2:
                return b**2  # CasADi emits OP_SQ
            if ex == -1:
                return 1 / b
            if ex == sp.Rational(1, 2):
                return ca.sqrt(b)
            if ex.is_Integer and ex > 0:
                return ca.power(b, float(ex))
            return ca.power(b, self(ex))
        op = _UNARY.get(e.func)
        if op is not None:
            return _UNARY_OP(op, self(e.args[0]))
        raise NotImplementedError(f"no CasADi translation for {e.func.__name__}")


def _rest(m: sp.Mul) -> sp.Expr:
    """-1 * rest: the rest."""
    return m.args[1] if len(m.args) == 2 else sp.Mul(*m.args[1:])


def program_function(robot: str, prog: Program) -> ca.Function:
    """One Program as a casadi.Function named `<robot>_<program>` with dense outputs."""
    sx_in = [ca.SX.sym(name, len(syms)) for name, syms in prog.inputs]
    env = {s: sx[k] for (_, syms), sx in zip(prog.inputs, sx_in) for k, s in enumerate(syms)}
    tr = _Translator(env)
    for sym, expr in prog.assignments:
        tr.memo[sym] = tr(expr)
    sx_out = []
    for _, mat in prog.outputs:
        out = ca.SX(mat.rows, mat.cols)
        for r in range(mat.rows):
            for c in range(mat.cols):
                out[r, c] = tr(mat[r, c])
        sx_out.append(ca.densify(out))
    return ca.Function(
        f"{robot}_{prog.name}", sx_in, sx_out, [name for name, _ in prog.inputs], [name for name, _ in prog.outputs]
    )


def model_functions(model: SymbolicModel, jacobian_from_kinematics: bool = True) -> ModelFunctions:
    """The functions of FUNCTIONS. `<robot>_jacobian` and `<robot>_fk` are `<robot>_kinematics`
    with its J or p output alone: calls of the same function, so the C code of the chain's
    kinematics exists once (the Jacobian's copy was half the model file's compile time, fk's
    another tenth); False translates their own copies (the pipeline before, for benchmarks)."""
    robot = model.chain.name
    shared = {"jacobian": "J", "fk": "p"} if jacobian_from_kinematics else {}
    out = {k: program_function(robot, model.programs[k]) for k in FUNCTIONS if k not in shared}
    for short, output in shared.items():
        out[short] = _output_of(out["kinematics"], f"{robot}_{short}", output)
    return ModelFunctions(robot, {k: out[k] for k in FUNCTIONS})


def _output_of(f: ca.Function, name: str, output: str) -> ca.Function:
    """A function of `f`'s inputs returning one of its outputs by calling `f`."""
    args = [ca.MX.sym(f.name_in(i), f.sparsity_in(i)) for i in range(f.n_in())]
    res = f.call(dict(zip(f.name_in(), args)))
    return ca.Function(name, args, [res[output]], f.name_in(), [output])


_ARITH = None


def arithmetic_operations(f: ca.Function) -> int:
    """Arithmetic operations of an SX function (inputs, outputs, constants and copies excluded)."""
    global _ARITH
    if _ARITH is None:
        _ARITH = {getattr(ca, o) for o in dir(ca) if o.startswith("OP_")} - {
            ca.OP_CONST,
            ca.OP_INPUT,
            ca.OP_OUTPUT,
            ca.OP_ASSIGN,
            ca.OP_PARAMETER,
        }
    if not f.is_a("SXFunction"):  # a function calling another (fk, the Jacobian): count what it computes
        f = f.expand()
    return sum(1 for k in range(f.n_instructions()) if f.instruction_id(k) in _ARITH)
