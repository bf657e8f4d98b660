"""Value checks of configuration data that raise `ConfigError` naming the file and key path.

The loader (`mrmgen.config`), the module catalogues (`mrmgen.modules`) and the option table
(`mrmgen.options`) check values through one `Checker`.
"""

from __future__ import annotations

import difflib
import math
import re
from collections.abc import Set
from pathlib import Path
from typing import Any, NoReturn

from mrmgen.options import MAX_MAGNITUDE, MIN_MAGNITUDE

C_IDENT = re.compile(r"[A-Za-z_][A-Za-z0-9_]*")  # used with fullmatch: `$` would accept a trailing newline
# The robot name prefixes every CasADi function (`<name>_idc`) and file (`<name>_controller.c`):
# CasADi 3.8's Function::check_name wants a letter first, then letters, digits and single
# underscores, and refuses the keywords null, jac, hess; a trailing '_' would make '<name>__idc'.
CASADI_NAME = re.compile(r"[A-Za-z][A-Za-z0-9]*(?:_[A-Za-z0-9]+)*")
CASADI_KEYWORDS = {"null", "jac", "hess"}
# Robot and joint names: at most this many characters (file names stay far below the 255 bytes
# of a file name: CasADi fails with "Error opening stream" from a 248-character robot name on)
MAX_NAME_LENGTH = 64
# C keywords and names the generated code uses itself: a robot named like one would not compile.
C_RESERVED = {
    "auto",
    "break",
    "case",
    "char",
    "const",
    "continue",
    "default",
    "do",
    "double",
    "else",
    "enum",
    "extern",
    "float",
    "for",
    "goto",
    "if",
    "inline",
    "int",
    "long",
    "register",
    "restrict",
    "return",
    "short",
    "signed",
    "sizeof",
    "static",
    "struct",
    "switch",
    "typedef",
    "union",
    "unsigned",
    "void",
    "volatile",
    "while",
    "casadi",
}

# Robot names N for which a generated name N_<suffix> is one the templates or CasADi emit on their
# own (ctl_real, model_fk, casadi_real): the build would fail on a redefinition.
# tests/test_faults_config.py recomputes this set from the generated sources.
C_COLLIDING = {"casadi", "ctl", "l", "model"}  # l: the step's array l_idc beside the model's <name>_idc


class ConfigError(ValueError):
    """An unusable configuration: `str()` is the one-line message shown to the user."""

    def __init__(self, file: str | Path, key: str, problem: str):
        self.file, self.key, self.problem = str(file), key, problem
        super().__init__(f"{self.file}: {key}: {problem}" if key else f"{self.file}: {problem}")


class Checker:
    """Value checks that raise ConfigError naming the file and key path."""

    def __init__(self, file: str | Path):
        self.file = str(file)

    def fail(self, key: str, problem: str) -> NoReturn:
        raise ConfigError(self.file, key, problem)

    def table(self, value: Any, key: str) -> dict:
        if not isinstance(value, dict):
            self.fail(key, f"must be a table, got {_kind(value)}")
        return value

    def unknown(self, table: dict, allowed: Set[str], key: str) -> None:
        extra = sorted(set(table) - allowed)
        if extra:
            where = f"{key}." if key else ""
            hint = did_you_mean(extra[0], sorted(allowed), where)
            self.fail(f"{where}{extra[0]}", f"unknown key ({hint}allowed: " + ", ".join(sorted(allowed)) + ")")

    def number(
        self, value: Any, key: str, *, positive: bool = False, nonneg: bool = False, bounded: bool = True
    ) -> float:
        if isinstance(value, bool) or not isinstance(value, (int, float)):
            self.fail(key, f"must be a number, got {_kind(value)}")
        try:
            x = float(value)
        except OverflowError:  # an integer beyond the range of double
            x = math.inf
        if not math.isfinite(x):
            self.fail(key, f"must be finite, got {_short(value)}")
        if positive and not x > 0:
            self.fail(key, f"must be > 0, got {value}")
        if nonneg and x < 0:
            self.fail(key, f"must be >= 0, got {value}")
        if bounded and abs(x) > MAX_MAGNITUDE:
            self.fail(key, f"must be within +-{MAX_MAGNITUDE:g} (docs/limits.md), got {x:g}")
        if bounded and (positive or nonneg) and 0 < x < MIN_MAGNITUDE:
            self.fail(key, f"must be 0 or at least {MIN_MAGNITUDE:g} (docs/limits.md), got {x:g}")
        return x

    def vector(self, value: Any, key: str, length: int, *, bounded: bool = True) -> tuple[float, ...]:
        if not isinstance(value, list):
            self.fail(key, f"must be a list of {length} numbers, got {_kind(value)}")
        if len(value) != length:
            self.fail(key, f"must have {length} entries, got {len(value)}")
        return tuple(self.number(x, f"{key}[{k}]", bounded=bounded) for k, x in enumerate(value))

    def vec3(self, value: Any, key: str) -> tuple[float, float, float]:
        x, y, z = self.vector(value, key, 3)
        return x, y, z

    def unit(self, value: Any, key: str) -> tuple[float, float, float]:
        """A direction of any finite length, normalised; scaled by its largest component first,
        so that neither the squares of [0, 0, 1e200] overflow nor those of [0, 0, 1e-200] vanish."""
        v = self.vector(value, key, 3, bounded=False)
        big = max(abs(x) for x in v)
        if big == 0.0:
            self.fail(key, "must not be the zero vector")
        s = tuple(x / big for x in v)
        norm = math.sqrt(sum(x * x for x in s))
        return tuple(x / norm for x in s)  # type: ignore[return-value]

    def identifier(self, value: Any, key: str, casadi: bool = False) -> str:
        """A C identifier of at most MAX_NAME_LENGTH characters; `casadi`: also a valid CasADi
        function name prefix (see CASADI_NAME)."""
        if not isinstance(value, str) or not C_IDENT.fullmatch(value):
            self.fail(key, f"must be a C identifier (letters, digits, _; not starting with a digit), got {value!r}")
        if len(value) > MAX_NAME_LENGTH:
            self.fail(key, f"must be at most {MAX_NAME_LENGTH} characters, got {len(value)}")
        if value in C_RESERVED:
            self.fail(key, f"{value!r} is a reserved word in C")
        if casadi and (not CASADI_NAME.fullmatch(value) or value in CASADI_KEYWORDS):
            self.fail(
                key,
                "must start with a letter and use single underscores between letters and digits "
                f"(no leading, trailing or double '_'; not null, jac, hess: CasADi's function names), got {value!r}",
            )
        return value

    def robot_name(self, value: Any, key: str) -> str:
        name = self.identifier(value, key, casadi=True)
        if name in C_COLLIDING:
            self.fail(key, f"{name!r} would collide with the generated code's own names ({name}_...)")
        return name


def did_you_mean(word: str, choices: list[str], prefix: str = "") -> str:
    """The hint `did you mean <prefix><closest choice>? ` for a misspelt `word`; "" if none is close."""
    close = difflib.get_close_matches(word, choices, n=1, cutoff=0.6)
    return f"did you mean {prefix}{close[0]}? " if close else ""


def _short(value: Any) -> str:
    """A value for a message: an integer of 309 digits as its length, not its digits."""
    text = str(value)
    return text if len(text) <= 40 else f"{text[:12]}... ({len(text)} digits)"


def _kind(value: Any) -> str:
    return {
        bool: "a boolean",
        str: "a string",
        list: "a list",
        dict: "a table",
        int: "a number",
        float: "a number",
    }.get(type(value), type(value).__name__)
