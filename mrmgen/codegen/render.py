"""The one place Jinja templates are rendered (`templates/` holds only templates)."""

from __future__ import annotations

import math
from functools import lru_cache
from pathlib import Path
from typing import Any

import jinja2

from mrmgen import templates, toolchain


@lru_cache(maxsize=1)
def environment() -> jinja2.Environment:
    env = jinja2.Environment(
        loader=jinja2.FileSystemLoader(str(Path(templates.__file__).parent)),
        undefined=jinja2.StrictUndefined,  # a missing value is a bug, not an empty string
        keep_trailing_newline=True,
        trim_blocks=True,
        lstrip_blocks=True,
        autoescape=False,
    )
    env.filters["c_array"] = c_array
    # the compiler flags of the generated build files, from the module the build driver uses too
    env.globals.update(
        std=toolchain.STD,
        m4_arch=list(toolchain.M4_ARCH),
        warnings=lambda precision: list(toolchain.warnings(precision)),
        strict=lambda precision: list(toolchain.strict(precision)),
    )
    return env


def render(template: str, **context: Any) -> str:
    return environment().get_template(template).render(**context)


# float's largest finite and smallest normal value (FLT_MAX, FLT_MIN of <float.h>)
FLT_MAX = 3.4028234663852886e38
FLT_MIN = 1.1754943508222875e-38


def in_range(x: float, precision: str) -> bool:
    """Whether `x` has a finite literal of `precision` (controller_c checks every constant first)."""
    return math.isfinite(x) and (precision != "float" or abs(x) <= FLT_MAX)


def c_real(x: float, precision: str = "double") -> str:
    """A C literal that round-trips the double `x` (and is a float literal in float builds).

    A float constant below float's smallest normal value is written as 0: compilers refuse
    literals that round to 0 (-Woverflow, -Wliteral-range), and such a constant has no digits left."""
    x = float(x)
    if not in_range(x, precision):
        raise ValueError(f"{x!r} has no finite {precision} literal")
    if precision == "float" and abs(x) < FLT_MIN:
        x = 0.0
    text = repr(x)
    if "e" not in text and "." not in text and "inf" not in text and "nan" not in text:
        text += ".0"
    if "e" in text and "." not in text.split("e")[0]:
        mant, ex = text.split("e")
        text = f"{mant}.0e{ex}"
    return text + ("f" if precision == "float" else "")


def c_array(xs, precision: str = "double") -> str:
    """A C initialiser {a, b, ...} of c_real literals."""
    return "{" + ", ".join(c_real(x, precision) for x in xs) + "}"
