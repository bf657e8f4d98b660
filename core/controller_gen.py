"""Chain -> `<name>_controller.c/.h` and `example_main.c` (rendered from templates/)."""
from __future__ import annotations

from .config import Chain


def controller_sources(chain: Chain, precision: str) -> dict[str, str]:
    return {}
