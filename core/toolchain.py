"""Compiler flags shared by the generated build files (templates) and the build driver
(`mrmgen.runtime.build`): the strict warnings every generated source compiles clean with, and
the Cortex-M4F code generation options."""
from __future__ import annotations

WARNINGS = ("-Wall", "-Wextra", "-Wpedantic", "-Wconversion", "-Wshadow")
FLOAT_WARNINGS = ("-Wdouble-promotion",)       # float builds: no silent promotion to double
M4_ARCH = ("-mcpu=cortex-m4", "-mthumb", "-mfloat-abi=hard", "-mfpu=fpv4-sp-d16")
M4_SECTIONS = ("-ffunction-sections", "-fdata-sections")   # lets the linker drop unused functions


def warnings(precision: str) -> tuple[str, ...]:
    """The warning flags of a `precision` build."""
    return WARNINGS + (FLOAT_WARNINGS if precision == "float" else ())
