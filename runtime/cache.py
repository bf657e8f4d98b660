"""The per-user cache of compiled helper libraries (the plants' kernels and rigid-body terms).

A library in it is loaded into this process, so only its user may be able to write it: the cache
lives in `$XDG_CACHE_HOME/mrmgen` (else `~/.cache/mrmgen`), created 0700, and a cache folder
that is a symlink, someone else's, or writable by the group or the world is refused. Each entry
is built in a private folder beside and published by renaming the whole folder, the library
together with its SHA-256; a library whose digest does not match (a torn write, a full disk) is
rebuilt rather than loaded.
"""

from __future__ import annotations

import hashlib
import os
import shutil
import stat
import tempfile
import time
from collections.abc import Callable
from pathlib import Path

from mrmgen.errors import CacheDirError

DIGEST_SUFFIX = ".sha256"
STALE_S = 3600.0  # a private build or removal folder this old was left by a killed process
_SCRATCH = (".build-", ".prune-")


def cache_root() -> Path:
    """`$XDG_CACHE_HOME/mrmgen` (an absolute XDG_CACHE_HOME only, as the XDG spec says), else
    `~/.cache/mrmgen`; created 0700 and checked."""
    xdg = os.environ.get("XDG_CACHE_HOME", "")
    base = Path(xdg) if xdg and os.path.isabs(xdg) else Path.home() / ".cache"
    root = base / "mrmgen"
    base.mkdir(parents=True, exist_ok=True, mode=0o700)
    try:
        root.mkdir(mode=0o700)
    except FileExistsError:
        pass
    check_private(root)
    return root


def check_private(folder: Path) -> None:
    """Raise CacheDirError unless `folder` is a real folder of this user that nobody else may
    write (the owner of a folder others can write into cannot trust what it holds)."""
    try:
        st = os.lstat(folder)
    except OSError as exc:
        raise CacheDirError(f"{folder}: cannot use as the mrmgen cache ({exc.strerror})") from None
    uid = os.getuid() if hasattr(os, "getuid") else st.st_uid
    why = (
        "is a symbolic link"
        if stat.S_ISLNK(st.st_mode)
        else "is not a folder"
        if not stat.S_ISDIR(st.st_mode)
        else f"is owned by uid {st.st_uid}, not by this user (uid {uid})"
        if st.st_uid != uid
        else f"is writable by its group or by everyone (mode {stat.S_IMODE(st.st_mode):04o})"
        if st.st_mode & (stat.S_IWGRP | stat.S_IWOTH)
        else None
    )
    if why:
        raise CacheDirError(
            f"{folder}: refused as the mrmgen cache: it {why}; remove it, or set XDG_CACHE_HOME "
            "to a folder only you can write"
        )


def file_digest(path: Path) -> str:
    with open(path, "rb") as f:
        return hashlib.file_digest(f, "sha256").hexdigest()


def intact(path: Path) -> bool:
    """`path`'s SHA-256 is the one recorded beside it (`<path>.sha256`)."""
    try:
        return path.with_name(path.name + DIGEST_SUFFIX).read_text().strip() == file_digest(path)
    except OSError:
        return False


def _intact(entry: Path, filename: str) -> bool:
    """The entry is private and holds `filename` whose SHA-256 is the one recorded beside it."""
    try:
        check_private(entry)
    except CacheDirError:
        return False
    return intact(entry / filename)


def cached_file(key: str, filename: str, build: Callable[[Path], None]) -> Path:
    """`<cache>/<key>/<filename>`, made by `build(path)` when absent or damaged. `key` must
    identify everything the file depends on. Parallel builders race safely: each builds in a
    private folder and the first rename wins."""
    root = cache_root()
    sweep(root)
    entry = root / key
    lib = entry / filename
    if _intact(entry, filename):
        _touch(lib)
        return lib
    with tempfile.TemporaryDirectory(dir=root, prefix=".build-") as tmp:  # 0700, this process's
        fresh = Path(tmp) / "entry"
        fresh.mkdir(mode=0o700)
        build(fresh / filename)
        with open(fresh / filename, "rb") as f:
            os.fsync(f.fileno())
        digest = fresh / (filename + DIGEST_SUFFIX)
        digest.write_text(file_digest(fresh / filename) + "\n")
        for _ in range(3):
            if _intact(entry, filename):
                return lib  # another process published a good one meanwhile
            if os.path.lexists(entry):  # damaged: move aside (atomically), then delete
                aside = Path(tmp) / f"old-{os.getpid()}"
                try:
                    os.rename(entry, aside)
                except OSError:
                    continue
                if os.path.isdir(aside) and not os.path.islink(aside):
                    shutil.rmtree(aside, ignore_errors=True)
                else:
                    os.unlink(aside)
            try:
                os.rename(fresh, entry)  # fails if another process published first
                return lib
            except OSError:
                continue
    if _intact(entry, filename):
        return lib
    raise CacheDirError(f"{entry}: cannot publish the compiled library in the mrmgen cache")


def _touch(path: Path) -> None:
    try:
        os.utime(path)  # the newest use, for `prune`
    except OSError:
        pass


def prune(filename: str, keep: int, keep_also: Path | None = None) -> None:
    """Remove all but the `keep` most recently used entries holding `filename` (and never
    `keep_also`): for entries that are cheap to remake and large to keep, such as figures."""
    root = cache_root()
    entries = []
    for entry in root.iterdir():
        try:
            entries.append((os.stat(entry / filename).st_mtime, entry))
        except OSError:
            continue
    entries.sort(reverse=True)
    for _, entry in entries[keep:]:
        if entry == keep_also:
            continue
        aside = root / f".prune-{entry.name}-{os.getpid()}"
        try:
            os.rename(entry, aside)  # atomically out of sight, then removed
        except OSError:
            continue
        shutil.rmtree(aside, ignore_errors=True)


_swept: set[Path] = set()


def sweep(root: Path) -> None:
    """Remove, once per process and root, the private build and removal folders that a killed
    process left (SIGKILL runs no clean-up) and that are older than `STALE_S`."""
    if root in _swept:
        return
    _swept.add(root)
    now = time.time()
    for entry in root.iterdir():
        try:
            if entry.name.startswith(_SCRATCH) and now - entry.lstat().st_mtime > STALE_S:
                shutil.rmtree(entry, ignore_errors=True)
        except OSError:
            continue
