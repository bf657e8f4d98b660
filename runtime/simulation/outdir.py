"""The simulation's output folder, owned the way `generate` owns its folder (docs/output.md): new,
empty, or one a simulation wrote before (a marker lists its files); anything else is refused.

A rerun is all or nothing: the metrics, the figures and the marker are rendered into a folder
beside and swapped in at once (mrmgen.codegen.output_dir.write_tree), so an interruption or a
full disk leaves the earlier run's files as they were; links in the folder are replaced, never
written through; the folder is locked while the simulation runs, and SIGTERM is handled like
Ctrl-C meanwhile.
"""

from __future__ import annotations

import contextlib
import json
from collections.abc import Iterator, Mapping
from pathlib import Path

from mrmgen.codegen.output_dir import locked, sigterm_as_interrupt, write_tree
from mrmgen.errors import OutputDirError

MARKER = "mrmgen_simulation.json"
OWNER = "mrmgen simulate"


def check(out: Path) -> list[str]:
    """The files an earlier simulation wrote in `out` (none for a new or empty folder); a
    foreign folder, or anything but a folder, raises OutputDirError."""
    out = Path(out)
    if out.is_symlink() or (out.exists() and not out.is_dir()):
        raise OutputDirError(f"{out}: exists and is not a folder")
    if not (out.is_dir() and any(out.iterdir())):
        return []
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
    old = [rel for rel in old if rel and "/" not in rel and rel not in (".", "..", MARKER)]
    for rel in old:
        if (out / rel).is_symlink() or ((out / rel).exists() and not (out / rel).is_file()):
            raise OutputDirError(f"{out / rel}: not a plain file mrmgen wrote; refusing to replace it")
    return old


@contextlib.contextmanager
def owned(out: Path | None) -> Iterator[list[str]]:
    """While the body runs, `out` is locked and checked to be ours, and SIGTERM ends the run as
    Ctrl-C does (the temporary files are removed); yields its earlier files (nothing happens for
    None)."""
    if out is None:
        yield []
        return
    check(out)  # before the lock, which creates a new folder
    with sigterm_as_interrupt(), locked(out):
        yield check(out)


def publish(out: Path, files: Mapping[str, str | bytes], old: list[str]) -> None:
    """Replace the earlier simulation's files in `out` by `files` and the marker, at once; the
    user's own files stay."""
    marker = json.dumps({"generator": OWNER, "files": sorted(files)}, indent=2) + "\n"
    write_tree(Path(out), {**files, MARKER: marker}, old, manifest=MARKER)


def strict_json(value: object) -> str:
    """`value` as strict JSON (RFC 8259 has no NaN or Infinity): a non-finite number, such as
    a ratio of 0/0, is written as null (verdict.json_safe)."""
    from mrmgen.runtime.simulation.verdict import json_safe

    return json.dumps(json_safe(value), indent=2, sort_keys=True, allow_nan=False) + "\n"
