"""The plant's struct layout (plant_layout.h beside this file), one header for both C kernels and
the harness: `with_layout` puts it in place of its #include, so the text a cache key hashes (and
the folder a harness is built in) holds the whole program."""

from __future__ import annotations

from pathlib import Path

HEADER = Path(__file__).with_name("plant_layout.h")
INCLUDE = '#include "plant_layout.h"\n'


def with_layout(source: str) -> str:
    """`source` with its one `#include "plant_layout.h"` replaced by the header's text."""
    if source.count(INCLUDE) != 1:
        raise ValueError("the plant source must include plant_layout.h exactly once")
    return source.replace(INCLUDE, HEADER.read_text())
