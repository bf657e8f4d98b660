"""The one place Jinja templates are rendered (`templates/` holds only templates)."""

from __future__ import annotations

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
        m4_sections=list(toolchain.M4_SECTIONS),
        qemu=list(toolchain.QEMU_MPS2),
        warnings=lambda precision: list(toolchain.warnings(precision)),
        strict=lambda precision: list(toolchain.strict(precision)),
    )
    return env


def render(template: str, **context: Any) -> str:
    return environment().get_template(template).render(**context)


def c_real(x: float, precision: str = "double") -> str:
    """A C literal that round-trips the double `x` (and is a float literal in float builds)."""
    x = float(x)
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
