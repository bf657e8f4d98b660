"""ModelFunctions -> `<name>_model.c/.h` with CasADi's code generator, made embedded-clean.

CasADi writes portable C; two things keep it from the strict builds this project promises, and
this module fixes them in the text, deterministically:
- its evaluation functions take `iw`, `w`, `mem` whether they use them or not (-Wunused-parameter);
- with `casadi_real` = float it still calls double math (`sin`) on double literals, a silent
  promotion (-Wdouble-promotion, -Wfloat-conversion): float output gets `sinf` and `1.0f`.
"""

from __future__ import annotations

import re
import tempfile
from pathlib import Path
from typing import Any

import casadi as ca

from mrmgen.derivation import ModelFunctions

CODEGEN_OPTIONS: dict[str, Any] = {
    "with_header": True,  # declarations plus the <fn>_SZ_ARG/_RES/_IW/_W work-size macros
    "with_export": False,  # no CASADI_SYMBOL_EXPORT decorations
    "casadi_int": "long long int",  # CasADi's own: casadi.external reads the sparsity patterns as it
    "verbose": False,
}

_MATH = (
    "sin",
    "cos",
    "tan",
    "asin",
    "acos",
    "atan",
    "atan2",
    "sinh",
    "cosh",
    "tanh",
    "exp",
    "log",
    "sqrt",
    "fabs",
    "floor",
    "ceil",
    "pow",
    "fmin",
    "fmax",
    "fmod",
    "erf",
    "copysign",
)
_MATH_CALL = re.compile(r"(?<![\w.])(" + "|".join(_MATH) + r")\(")
_DOUBLE_LITERAL = re.compile(r"(?<![\w.])(\d+\.\d+(?:[eE][+-]?\d+)?)(?![\w.])")
_EVAL_DEF = re.compile(
    r"^(static int casadi_f\d+\(const casadi_real\*\* arg, casadi_real\*\* res, "
    r"casadi_int\* iw, casadi_real\* w, int mem\) \{)$",
    re.M,
)
# CasADi's runtime helpers (casadi_sq, ...), named through its prefix macro: internal to the file
_HELPER_DEF = re.compile(r"^((?:casadi_real|casadi_int|void|int) casadi_\w+\()", re.M)
_MEM_ONLY_DEF = re.compile(r"^(void \w+_(?:release|incref|decref)\((?:int mem|void)\) \{)$", re.M)


def model_sources(mf: ModelFunctions, precision: str = "double") -> dict[str, str]:
    """The text of `<name>_model.c` and `<name>_model.h` for the given precision."""
    if precision not in ("double", "float"):
        raise ValueError(f"precision must be double or float, got {precision!r}")
    stem = f"{mf.name}_model"
    opts = dict(CODEGEN_OPTIONS, casadi_real=precision)
    with tempfile.TemporaryDirectory() as tmp:
        cg = ca.CodeGenerator(f"{stem}.c", opts)
        for f in mf:
            cg.add(f)
        cg.generate(str(Path(tmp)) + "/")
        c_text = (Path(tmp) / f"{stem}.c").read_text()
        h_text = (Path(tmp) / f"{stem}.h").read_text()
    c_text = _silence_unused(c_text)
    if precision == "float":
        c_text = _single_precision(c_text)
    c_text, h_text = _prototyped(c_text, h_text, stem)
    h_text = _guard(h_text, stem)
    return {f"{stem}.c": c_text, f"{stem}.h": h_text}


def _silence_unused(text: str) -> str:
    text = _EVAL_DEF.sub(r"\1\n  (void)arg; (void)iw; (void)w; (void)mem;", text)
    return _MEM_ONLY_DEF.sub(lambda m: m.group(1) + ("\n  (void)mem;" if "int mem" in m.group(1) else ""), text)


def _single_precision(text: str) -> str:
    text = _MATH_CALL.sub(lambda m: m.group(1) + "f(", text)
    return _DOUBLE_LITERAL.sub(lambda m: m.group(1) + "f", text)


def _prototyped(c_text: str, h_text: str, stem: str) -> tuple[str, str]:
    """Every external symbol of the model file with a prototype (-Wmissing-prototypes clean,
    MISRA C:2012 rule 8.4): the file includes its own header, which declares its functions and
    CasADi's build facts; CasADi's runtime helpers (casadi_sq, ...) become static."""
    c_text = _HELPER_DEF.sub(r"static \1", c_text)
    include = "#include <math.h>\n"
    if include not in c_text:
        raise RuntimeError(f"CasADi's {stem}.c does not include <math.h> where its header can follow")
    return c_text.replace(include, f'{include}#include "{stem}.h"\n', 1), h_text


def _guard(header: str, stem: str) -> str:
    """CasADi's header has no include guard; the controller and the user both include it."""
    macro = f"{stem.upper()}_H"
    return f"#ifndef {macro}\n#define {macro}\n\n{header.rstrip()}\n\n#endif /* {macro} */\n"
