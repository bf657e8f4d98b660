"""The plant's C kernel (plant_kernel.c beside this file): compiled once per source version with
the same strict flags as the generated code, cached in the temp folder, driven through ctypes."""

from __future__ import annotations

import ctypes
import hashlib
import os
import tempfile
from pathlib import Path

from mrmgen.toolchain import strict

KERNEL_SOURCE = Path(__file__).with_name("plant_kernel.c")

_D = ctypes.POINTER(ctypes.c_double)


class _PlantStruct(ctypes.Structure):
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
    """Compile the kernel once per source version into the temp folder (cached across runs)."""
    global _KERNEL_LIB
    if _KERNEL_LIB is not None:
        return _KERNEL_LIB
    from mrmgen.runtime.build import compile_shared, load_shared

    source = KERNEL_SOURCE.read_text()
    tag = hashlib.sha256(source.encode()).hexdigest()[:12]
    folder = Path(tempfile.gettempdir()) / f"mrmgen-plant-{tag}-{os.getuid() if hasattr(os, 'getuid') else 0}"
    lib = folder / "libmrmgen_plant.so"
    if not lib.exists():
        folder.mkdir(parents=True, exist_ok=True)
        src = folder / "plant_kernel.c"
        src.write_text(source)
        part = folder / f"libmrmgen_plant.{os.getpid()}.so"  # atomic: parallel runs race safely
        compile_shared(folder, part, cflags=["-O2", *strict("double")], sources=[src])  # $CC, gcc, clang
        os.replace(part, lib)
    _KERNEL_LIB = load_shared(lib)
    for name in ("plant_sense", "plant_stage"):
        fn = getattr(_KERNEL_LIB, name)
        fn.restype, fn.argtypes = ctypes.c_int, [ctypes.c_void_p]
    return _KERNEL_LIB
