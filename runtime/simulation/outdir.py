"""The simulation's output folder, owned the way `generate` owns its folder (INTERFACE.md): new,
empty, or one a simulation wrote before (a marker lists its files); anything else is refused."""

from __future__ import annotations

import json
from pathlib import Path

from mrmgen.errors import OutputDirError

MARKER = "mrmgen_simulation.json"
OWNER = "mrmgen simulate"


def claim(out: Path) -> None:
    """Make `out` ours: create it, or take it back from an earlier simulation and remove the
    files that one wrote (a 7-joint run's figures must not outlive it). Refuses a foreign folder."""
    out = Path(out)
    if out.exists() and not out.is_dir():
        raise OutputDirError(f"{out}: exists and is not a folder")
    if out.is_dir() and any(out.iterdir()):
        try:
            marker = json.loads((out / MARKER).read_text())
            old = [str(f) for f in marker["files"]] if marker.get("generator") == OWNER else None
        except (OSError, ValueError, KeyError, TypeError, AttributeError):
            old = None
        if old is None:
            raise OutputDirError(
                f"{out}: folder is not empty and was not written by mrmgen simulate "
                f"(no {MARKER} of ours); refusing to overwrite it"
            )
        for rel in old:
            if "/" not in rel and rel != MARKER:  # only plain file names we wrote
                (out / rel).unlink(missing_ok=True)
    out.mkdir(parents=True, exist_ok=True)
    record(out, [])  # ours from now on, also if this run is interrupted


def record(out: Path, files: list[str]) -> None:
    """The marker: who owns `out` and which of its files a rerun replaces."""
    text = json.dumps({"generator": OWNER, "files": sorted(files)}, indent=2) + "\n"
    (Path(out) / MARKER).write_text(text)
