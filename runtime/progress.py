"""The one progress bar of the long commands (simulate, campaign): tqdm on stderr, imported only
when a bar is drawn (a quiet run or one without a terminal never imports it)."""

from __future__ import annotations

import sys
from typing import Any


class _NoBar:
    """What the loops call on a bar, doing nothing: the bar of a quiet run."""

    disable = True

    def __init__(self, total: int):
        self.total, self.n = total, 0

    def update(self, k: int = 1) -> None:
        self.n += k

    def close(self) -> None:
        pass


def progress_bar(total: int, label: str, enabled: bool | None, unit: str = "it") -> Any:
    """`enabled`: False never, True always, None on a terminal only (as tqdm's `disable=None`: a
    pipe or a log file would collect every redraw)."""
    if enabled is False or (enabled is None and not _is_terminal(sys.stderr)):
        return _NoBar(total)
    from tqdm import tqdm

    return tqdm(
        total=total, desc=label, unit=unit, file=sys.stderr, disable=False, mininterval=0.25, dynamic_ncols=True
    )


def _is_terminal(stream) -> bool:
    try:
        return bool(stream.isatty())
    except (AttributeError, ValueError):  # a closed or replaced stream
        return False
