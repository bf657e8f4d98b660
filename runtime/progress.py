"""The one progress bar of the long commands (simulate, campaign): tqdm on stderr."""

from __future__ import annotations

import sys

from tqdm import tqdm


def progress_bar(total: int, label: str, enabled: bool | None, unit: str = "it") -> tqdm:
    """`enabled`: False never, True always, None on a terminal only (tqdm's `disable=None`: a pipe
    or a log file would collect every redraw)."""
    return tqdm(
        total=total,
        desc=label,
        unit=unit,
        file=sys.stderr,
        disable=None if enabled is None else not enabled,
        mininterval=0.25,
        dynamic_ncols=True,
    )
