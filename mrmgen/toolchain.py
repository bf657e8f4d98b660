"""Compiler flags shared by the generated build files (templates) and the build driver
(`mrmgen.runtime.build`): the C standard and the strict warnings every generated source compiles
clean with, and the default target's code generation options (every target's: mrmgen.targets)."""

from __future__ import annotations

from mrmgen.targets import DEFAULT_TARGET, TARGETS

STD = "-std=c99"
WARNINGS = ("-Wall", "-Wextra", "-Wpedantic", "-Wconversion", "-Wshadow")
FLOAT_WARNINGS = ("-Wdouble-promotion",)  # float builds: no silent promotion to double
# The host builds mrmgen compiles for itself to check the model (verify, the model benchmark):
# -O0. Verify calls each function a few hundred times, so the compile is what counts: gcc -O0
# compiles the 24-joint model file in about half the time of -O1 (0.7-0.9 s against 1.4-1.6 s,
# a quarter of -O2) and the example's verify gives the same table; on x86-64 (SSE2 arithmetic,
# no FMA instructions in the baseline ISA, no -ffast-math) every level computes the same IEEE
# results (bit for bit, checked on the 24-joint file).
# The calls are a few times slower than at -O2 (benchmarks/bench_model.py --compare), which
# verify does not feel. The generated Makefile's flags stay the user's (-O2).
MODEL_CHECK_OPT = "-O0"
M4_ARCH = TARGETS[DEFAULT_TARGET].arch


def warnings(precision: str) -> tuple[str, ...]:
    """The warning flags of a `precision` build."""
    return WARNINGS + (FLOAT_WARNINGS if precision == "float" else ())


def strict(precision: str) -> list[str]:
    """The standard, the warnings of a `precision` build, and warnings as errors."""
    return [STD, *warnings(precision), "-Werror"]
