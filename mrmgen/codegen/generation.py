"""What a generated folder holds besides its generated files, and the check that it holds a
given configuration's generation. Imports nothing of the derivation (verification uses it).

`mrmgen build` records what it built in DIR/build.json: the products of the Makefile with their
SHA-256 and the configuration's hash. A new generation drops those recorded products that are
unchanged (`recorded_products`: mrmgen's, of the earlier generation); a product it cannot prove
mrmgen's (built by the user's make, changed since) stays, and `verify` fails on it
(`foreign_products`). A stage that reads the folder holds its lock shared and checks that the
folder holds its own configuration (`reading`).
"""

from __future__ import annotations

import contextlib
import hashlib
import json
import os
import re
import stat
from collections.abc import Iterator
from pathlib import Path
from typing import Any

from mrmgen.codegen.output_dir import MANIFEST, locked
from mrmgen.errors import NotGeneratedError

BUILD_RECORD = "build.json"  # what `mrmgen build` built, written by runtime/build.py
BUILDER = "mrmgen build"
# what the generated Makefile builds in the folder: lib<name>.a, one object per source, example
_PRODUCT = re.compile(r"lib.+\.a|[^/]+\.o|example")


def build_products(manifest: dict) -> list[str]:
    """The names the folder's Makefile builds: lib<name>.a, the objects of its sources, example."""
    sources = [f for f in manifest.get("files", []) if isinstance(f, str) and "/" not in f and f.endswith(".c")]
    objects = sorted(f[:-2] + ".o" for f in sources if f != "example_main.c")
    return [f"lib{manifest.get('robot')}.a", *objects, "example"]


def _sha256(path: Path) -> str | None:
    """The SHA-256 of the regular file `path` (never through a link), None for anything else."""
    try:
        fd = os.open(path, os.O_RDONLY | os.O_NOFOLLOW | os.O_CLOEXEC)
    except OSError:
        return None
    with os.fdopen(fd, "rb") as f:
        if not stat.S_ISREG(os.fstat(fd).st_mode):
            return None
        return hashlib.file_digest(f, "sha256").hexdigest()


def build_record(folder: Path) -> dict:
    """The folder's build.json when mrmgen build wrote it ({} otherwise): config_sha256, files."""
    path = Path(folder) / BUILD_RECORD
    if path.is_symlink() or not path.is_file():
        return {}
    try:
        record = json.loads(path.read_text(encoding="utf-8"))
    except (OSError, ValueError):
        return {}
    ok = isinstance(record, dict) and record.get("generator") == BUILDER and isinstance(record.get("files"), dict)
    return record if ok else {}


def recorded_products(folder: Path) -> list[str]:
    """The build products mrmgen build recorded that are still as it wrote them (and its record):
    mrmgen's own files, which a new generation does not keep."""
    record = build_record(folder)
    if not record:
        return []
    names = [
        rel
        for rel, digest in sorted(record["files"].items())
        if isinstance(rel, str) and _PRODUCT.fullmatch(rel) and _sha256(Path(folder) / rel) == digest
    ]
    return [*names, BUILD_RECORD]


def foreign_products(folder: Path, manifest: dict, ours: set[str], generated_at: float | None = None) -> list[str]:
    """Regular files in `folder` named like a Makefile product that this generation (`manifest`,
    written at `generated_at`, default: its manifest's time) did not build as mrmgen build
    recorded it, nor the user's make built after it: a library or object of an earlier
    generation, or one changed since it was built."""
    record = build_record(folder)
    recorded = record.get("files", {}) if record.get("config_sha256") == manifest.get("config_sha256") else {}
    current = set(build_products(manifest))
    if generated_at is None:
        try:
            generated_at = os.lstat(Path(folder) / MANIFEST).st_mtime
        except OSError:
            generated_at = float("inf")
    out = []
    for name in sorted(os.listdir(folder)):
        path = Path(folder) / name
        if name in ours or not _PRODUCT.fullmatch(name) or path.is_symlink() or not path.is_file():
            continue
        if name in recorded and _sha256(path) == recorded[name]:
            continue  # built by mrmgen build from this generation
        if name in current and name not in recorded and path.stat().st_mtime >= generated_at:
            continue  # this generation's product, made (by make) after it
        out.append(name)
    return out


def expect_generation(folder: Path, chain: Any, precision: str | None = None) -> dict:
    """The manifest of `folder`, which must hold the generation of `chain` (a config.Chain: its
    name and config_sha256, and `precision` when given); else NotGeneratedError naming both."""
    try:
        manifest = json.loads((Path(folder) / MANIFEST).read_text(encoding="utf-8"))
        robot, digest, made = manifest["robot"], manifest["config_sha256"], manifest["precision"]
    except (OSError, ValueError, KeyError, TypeError):
        raise NotGeneratedError(f"{folder}: not a generated folder (no readable {MANIFEST})") from None
    if robot != chain.name or digest != chain.description_hash():
        raise NotGeneratedError(
            f"{folder}: generated from another configuration (robot {robot!r}, config_sha256 {str(digest)[:12]}...) "
            f"than {chain.source} (robot {chain.name!r}, {chain.description_hash()[:12]}...); generate it again or "
            "name its configuration"
        )
    if precision is not None and made != precision:
        raise NotGeneratedError(f"{folder}: generated in {made}, not {precision}; generate it again")
    return manifest


@contextlib.contextmanager
def reading(folder: Path, chain: Any, precision: str | None = None) -> Iterator[dict]:
    """While the body runs, `folder` is locked shared (no generate nor build meanwhile) and holds
    the generation of `chain` (`expect_generation`); yields its manifest."""
    with locked(Path(folder), exclusive=False):
        yield expect_generation(folder, chain, precision)
