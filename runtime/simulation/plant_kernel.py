"""The plant's C kernel (plant_kernel.c beside this file): compiled once per source version with
the same strict flags as the generated code, cached in the temp folder, driven through ctypes."""

from __future__ import annotations

import ctypes
from pathlib import Path

KERNEL_SOURCE = Path(__file__).with_name("plant_kernel.c")

_D = ctypes.POINTER(ctypes.c_double)


class _PlantStruct(ctypes.Structure):
    """plant_t of plant_layout.h"""

    _fields_ = [
        ("n", ctypes.c_int),
        ("nsub", ctypes.c_int),
        ("stage", ctypes.c_int),
        ("h", ctypes.c_double),
        ("t", ctypes.c_double),
        ("origin", _D),
        ("rot", _D),
        ("axis", _D),
        ("motor", _D),
        ("im", _D),
        ("beta", _D),
        ("fric", _D),
        ("ripple", _D),
        ("tool", _D),
        ("eps", ctypes.c_double),
        ("gh", ctypes.c_double),
        ("ch", ctypes.c_double),
        ("ramp", ctypes.c_double),
        ("human", _D),
        ("y", _D),
        ("ys", _D),
        ("M", _D),
        ("nle", _D),
        ("tau", _D),
        ("out", _D),
        ("work", _D),
        ("link", ctypes.c_int),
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
