"""The plant's struct layout (plant_layout.h beside this file), one header for both C kernels and
the harness: `with_layout` puts it in place of its #include, so the text a cache key hashes (and
the folder a harness is built in) holds the whole program."""

from __future__ import annotations

from pathlib import Path

import numpy as np

HEADER = Path(__file__).with_name("plant_layout.h")
INCLUDE = '#include "plant_layout.h"\n'


def with_layout(source: str) -> str:
    """`source` with its one `#include "plant_layout.h"` replaced by the header's text."""
    if source.count(INCLUDE) != 1:
        raise ValueError("the plant source must include plant_layout.h exactly once")
    return source.replace(INCLUDE, HEADER.read_text())


def sense_layout(n: int) -> dict[str, slice]:
    """Where Plant.sense() puts each reading in its vector: tau_c (n), qdd (n), f, x, xd, x_hd (3 each)."""
    sizes = (("tau_c", n), ("qdd", n), ("f", 3), ("x", 3), ("xd", 3), ("x_hd", 3))
    starts = np.cumsum([0] + [m for _, m in sizes])
    return {k: slice(int(a), int(a) + m) for (k, m), a in zip(sizes, starts)}
