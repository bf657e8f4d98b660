"""The ctypes mirrors of the plant's structs against the layout the C compiler gives
plant_layout.h (one header for both kernels and the harness)."""

from __future__ import annotations

import ctypes

import pytest

from mrmgen.runtime.simulation import compiled_plant, plant_kernel
from mrmgen.runtime.simulation.plant_layout import with_layout


def _layout(lib: ctypes.CDLL, name: str, count: int) -> list[int]:
    out = (ctypes.c_size_t * count)()
    fn = getattr(lib, name)
    fn.restype, fn.argtypes = None, [ctypes.c_void_p]
    fn(out)
    return list(out)


def test_reference_kernel_struct_matches_ctypes():
    S = plant_kernel.PlantStruct
    want = [ctypes.sizeof(S), S.h.offset, S.eps.offset, S.y.offset, S.link.offset, S.drift_time.offset]
    assert _layout(plant_kernel.kernel_library(), "plant_layout", 6) == want


@pytest.mark.parametrize("n", [2, 3])
def test_compiled_plant_structs_match_ctypes(n):
    P, C, L = compiled_plant._CPlant, compiled_plant._CCtrl, compiled_plant._CLog
    want = [ctypes.sizeof(P), P.h.offset, P.eps.offset, P.body.offset, P.xhd_last.offset, P.xhd_valid.offset]
    want += [ctypes.sizeof(C), C.w1.offset, ctypes.sizeof(L), L.status.offset, P.drift_time.offset]
    assert _layout(compiled_plant.kernel_library(n), "cplant_layout", 11) == want


def test_layout_header_is_inlined_once():
    text = with_layout(compiled_plant.SOURCE.read_text())
    assert '#include "plant_layout.h"' not in text and text.count("} cplant_t;") == 1
    with pytest.raises(ValueError, match="exactly once"):
        with_layout("int x;\n")
