"""The plant's C kernel (plant_kernel.c beside this file): compiled once per source version with
the same strict flags as the generated code, cached in the temp folder, driven through ctypes."""

from __future__ import annotations

import ctypes
from pathlib import Path

KERNEL_SOURCE = Path(__file__).with_name("plant_kernel.c")

DoubleArray = ctypes.POINTER(ctypes.c_double)


class PlantStruct(ctypes.Structure):
    """plant_t of plant_layout.h"""

    _fields_ = [
        ("n", ctypes.c_int),
        ("nsub", ctypes.c_int),
        ("stage", ctypes.c_int),
        ("h", ctypes.c_double),
        ("t", ctypes.c_double),
        ("origin", DoubleArray),
        ("rot", DoubleArray),
        ("axis", DoubleArray),
        ("motor", DoubleArray),
        ("im", DoubleArray),
        ("beta", DoubleArray),
        ("fric", DoubleArray),
        ("ripple", DoubleArray),
        ("tool", DoubleArray),
        ("eps", ctypes.c_double),
        ("gh", ctypes.c_double),
        ("ch", ctypes.c_double),
        ("ramp", ctypes.c_double),
        ("human", DoubleArray),
        ("y", DoubleArray),
        ("ys", DoubleArray),
        ("M", DoubleArray),
        ("nle", DoubleArray),
        ("tau", DoubleArray),
        ("out", DoubleArray),
        ("work", DoubleArray),
        ("link", ctypes.c_int),
        ("drift", DoubleArray),
        ("drift_time", ctypes.c_double),
    ]


_KERNEL_LIB: ctypes.CDLL | None = None


def kernel_library() -> ctypes.CDLL:
    """The kernel, compiled once per source version (cached across runs, runtime.build)."""
    global _KERNEL_LIB
    if _KERNEL_LIB is not None:
        return _KERNEL_LIB
    from mrmgen.runtime.build import cached_shared_library, load_shared
    from mrmgen.runtime.simulation.plant_layout import with_layout

    lib = cached_shared_library("mrmgen_plant", with_layout(KERNEL_SOURCE.read_text()))
    _KERNEL_LIB = load_shared(lib)
    for name in ("plant_sense", "plant_stage"):
        fn = getattr(_KERNEL_LIB, name)
        fn.restype, fn.argtypes = ctypes.c_int, [ctypes.c_void_p]
    return _KERNEL_LIB
