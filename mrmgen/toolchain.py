"""Compiler flags shared by the generated build files (templates) and the build driver
(`mrmgen.runtime.build`): the C standard and the strict warnings every generated source compiles
clean with, the Cortex-M4F code generation options, and the QEMU machine the target test runs on."""

from __future__ import annotations

STD = "-std=c99"
WARNINGS = ("-Wall", "-Wextra", "-Wpedantic", "-Wconversion", "-Wshadow")
FLOAT_WARNINGS = ("-Wdouble-promotion",)  # float builds: no silent promotion to double
# The host builds mrmgen compiles for itself to check the model (verify, the model benchmark):
# -O1 compiles the model file in about half the time of -O2 at per-call times within a few per
# cent (benchmarks/bench_model.py --compare). The generated Makefile's flags stay the user's.
MODEL_CHECK_OPT = "-O1"
M4_ARCH = ("-mcpu=cortex-m4", "-mthumb", "-mfloat-abi=hard", "-mfpu=fpv4-sp-d16")
M4_SECTIONS = ("-ffunction-sections", "-fdata-sections")  # lets the linker drop unused functions


# mps2-an386 (Cortex-M4F) with semihosting for output; -icount shift=0: one instruction per virtual ns
QEMU_MPS2 = (
    "qemu-system-arm",
    "-M",
    "mps2-an386",
    "-nographic",
    "-monitor",
    "none",
    "-serial",
    "none",
    "-semihosting-config",
    "enable=on,target=native",
    "-icount",
    "shift=0",
)


def warnings(precision: str) -> tuple[str, ...]:
    """The warning flags of a `precision` build."""
    return WARNINGS + (FLOAT_WARNINGS if precision == "float" else ())


def strict(precision: str) -> list[str]:
    """The standard, the warnings of a `precision` build, and warnings as errors."""
    return [STD, *warnings(precision), "-Werror"]
