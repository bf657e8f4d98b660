"""The per-user cache of compiled helper libraries (the plants' kernels and rigid-body terms).

A library in it is loaded into this process, so only its user may be able to write it or swap
any folder on its way: the cache lives in `$XDG_CACHE_HOME/mrmgen` (else `~/.cache/mrmgen`),
created 0700, and it is used only when every folder from `/` down to it is owned by this user or
by root and writable by nobody else (a shared folder with the sticky bit, such as /tmp, may be on
the way: nobody can rename what another user put there), as OpenSSH's StrictModes checks a
user's files. Otherwise one line says why and the run uses a private temporary folder instead,
removed at exit (nothing is cached). Each entry is built in a private folder beside and published
by renaming the whole folder, the library together with its SHA-256; a library whose digest does
not match (a torn write, a full disk) is rebuilt rather than loaded. `load_library` loads the
bytes of one descriptor, checked, never a path checked earlier.
"""

from __future__ import annotations

import atexit
import ctypes
import errno
import hashlib
import os
import re
import shutil
import stat
import sys
import tempfile
import time
from collections.abc import Callable
from pathlib import Path

from mrmgen.errors import CacheDirError, FileSystemError, LibraryError

DIGEST_SUFFIX = ".sha256"
STALE_S = 3600.0  # a private build or removal folder this old was left by a killed process
_SCRATCH = re.compile(r"\.(build|prune)-.+")  # the private folders beside the entries
_ENTRY = re.compile(r"[0-9a-f]{32}")  # an entry's name: its key
_WRITABLE = stat.S_IWGRP | stat.S_IWOTH


def _why_unsafe(path: Path, uid: int, leaf: bool) -> str | None:
    """Why `path` (a folder, no link) cannot be trusted by `uid`, or None: owned by this user (or
    root, on the way to it) and writable by nobody else (on the way: unless sticky)."""
    st = os.lstat(path)
    if stat.S_ISLNK(st.st_mode):
        return "is a symbolic link"
    if not stat.S_ISDIR(st.st_mode):
        return "is not a folder"
    owners = (uid,) if leaf else (uid, 0)
    if st.st_uid not in owners:
        return f"is owned by uid {st.st_uid}, not by this user (uid {uid})" + ("" if leaf else " or root")
    if st.st_mode & _WRITABLE and (leaf or not st.st_mode & stat.S_ISVTX):
        return f"is writable by its group or by everyone (mode {stat.S_IMODE(st.st_mode):04o})"
    return None


def unsafe_ancestry(path: Path) -> str | None:
    """Why the folder `path` may be changed by someone else, naming the folder at fault, or None.
    Checked on the resolved path, from `/` down; `path` itself must be this user's (no root)."""
    uid = os.geteuid()
    real = Path(os.path.realpath(path))
    chain = [*reversed(real.parents), real]
    for k, p in enumerate(chain):
        try:
            why = _why_unsafe(p, uid, leaf=k == len(chain) - 1)
        except FileNotFoundError:
            return None  # the rest is made by this user, 0700, and checked then
        except OSError as exc:
            return f"{p} cannot be checked ({exc.strerror})"
        if why:
            return f"{p} {why}"
    return None


def check_private(folder: Path) -> None:
    """Raise CacheDirError unless `folder` is a real folder of this user that nobody else may
    write (the owner of a folder others can write into cannot trust what it holds)."""
    try:
        why = _why_unsafe(folder, os.geteuid(), leaf=True)
    except OSError as exc:
        raise CacheDirError(f"{folder}: cannot use as the mrmgen cache ({exc.strerror})") from None
    if why:
        raise CacheDirError(
            f"{folder}: refused as the mrmgen cache: it {why}; remove it, or set XDG_CACHE_HOME "
            "to a folder only you can write"
        )


_fallback: Path | None = None
_warned: set[str] = set()


def _warn(line: str) -> None:
    """One line on stderr, once per process and text."""
    if line not in _warned:
        _warned.add(line)
        print(f"mrmgen: warning: {line}", file=sys.stderr, flush=True)


def _private_fallback(problem: str) -> Path:
    """This process's private temporary cache (0700, removed at exit), saying once why."""
    global _fallback
    _warn(
        f"refused as the mrmgen cache: {problem}; this run uses a private temporary folder instead "
        "(nothing is cached): set XDG_CACHE_HOME to a folder only you can write"
    )
    if _fallback is None or not _fallback.is_dir():
        tmp = Path(tempfile.mkdtemp(prefix="mrmgen-cache-"))
        atexit.register(shutil.rmtree, tmp, ignore_errors=True)
        _fallback = tmp
    why = unsafe_ancestry(_fallback)
    if why:
        raise CacheDirError(f"{_fallback}: refused as the mrmgen cache: {why}; set TMPDIR to a private folder")
    return _fallback


def cache_root() -> Path:
    """`$XDG_CACHE_HOME/mrmgen` (an absolute XDG_CACHE_HOME only, as the XDG spec says), else
    `~/.cache/mrmgen`; created 0700. A root that fails its checks (`unsafe_ancestry`, or a link,
    another user's, writable by others) gives this process's private temporary cache instead."""
    xdg = os.environ.get("XDG_CACHE_HOME", "")
    base = Path(xdg) if xdg and os.path.isabs(xdg) else Path.home() / ".cache"
    root = base / "mrmgen"
    problem = unsafe_ancestry(base)  # before anything is made below it
    if problem is None:
        try:
            base.mkdir(parents=True, exist_ok=True, mode=0o700)
            root.mkdir(mode=0o700)
        except FileExistsError:
            pass
        except OSError as exc:
            problem = f"{exc.filename or base} cannot be made ({exc.strerror})"
    if problem is None:
        try:
            why = _why_unsafe(root, os.geteuid(), leaf=True)  # a link there is refused, not resolved
        except OSError as exc:
            why = f"cannot be checked ({exc.strerror})"
        problem = f"{root} {why}" if why else unsafe_ancestry(root)
    return root if problem is None else _private_fallback(problem)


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


def _own_folder(root: Path, name: str) -> bool:
    """`root/name` is a folder (not a link) of this user."""
    try:
        st = os.lstat(root / name)
    except OSError:
        return False
    return stat.S_ISDIR(st.st_mode) and st.st_uid == os.geteuid()


def prune(filename: str, keep: int, keep_also: Path | None = None) -> None:
    """Remove all but the `keep` most recently used entries holding `filename` (and never
    `keep_also`): for entries that are cheap to remake and large to keep, such as figures. Only an
    entry is removed: a folder named by a key, holding `filename` and its recorded SHA-256."""
    root = cache_root()
    entries = []
    for name in os.listdir(root):
        if not (_ENTRY.fullmatch(name) and _own_folder(root, name)):
            continue
        entry = root / name
        try:
            os.lstat(entry / (filename + DIGEST_SUFFIX))
            entries.append((os.lstat(entry / filename).st_mtime, entry))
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
    for name in os.listdir(root):
        try:
            if _SCRATCH.fullmatch(name) and _own_folder(root, name) and now - os.lstat(root / name).st_mtime > STALE_S:
                shutil.rmtree(root / name, ignore_errors=True)
        except OSError:
            continue


# ----------------------------------------------------------------------------- loading

_MFD_CLOEXEC = 1
_loaded: dict[str, tuple[ctypes.CDLL, int]] = {}  # SHA-256 -> the library and its memfd, kept open


def _read_checked(path: Path, what: str) -> bytes:
    """The bytes of `path` read through one descriptor (never through a link), refused unless it
    is a regular file of this user that nobody else may write."""
    try:
        fd = os.open(path, os.O_RDONLY | os.O_NOFOLLOW | os.O_CLOEXEC)
    except OSError as exc:
        if exc.errno == errno.ELOOP:
            raise LibraryError(f"{path}: {what} is a symbolic link; refusing to load it") from None
        raise LibraryError(f"{path}: cannot read {what} ({exc.strerror})") from None
    with os.fdopen(fd, "rb") as f:
        st = os.fstat(fd)
        uid = os.geteuid()
        if not stat.S_ISREG(st.st_mode):
            raise LibraryError(f"{path}: {what} is not a regular file; refusing to load it")
        if st.st_uid != uid:
            raise LibraryError(
                f"{path}: {what} is owned by uid {st.st_uid}, not by this user (uid {uid}); refusing to load it"
            )
        if st.st_mode & _WRITABLE:
            raise LibraryError(
                f"{path}: {what} is writable by its group or by everyone (mode {stat.S_IMODE(st.st_mode):04o}); "
                "refusing to load it"
            )
        return f.read()


def load_library(path: Path) -> ctypes.CDLL:
    """The shared library `path` loaded from the bytes of one checked descriptor (`_read_checked`)
    whose SHA-256 is the one recorded beside it at build time (`<path>.sha256`, checked alike):
    the bytes are copied into an anonymous memory file (memfd) that nobody else can reach, and that
    is what is loaded, so nothing can be swapped between the check and the load. A library of the
    same bytes is loaded once per process."""
    path = Path(path)
    data = _read_checked(path, "the library")
    recorded = _read_checked(path.with_name(path.name + DIGEST_SUFFIX), "its recorded SHA-256").decode(errors="replace")
    digest = hashlib.sha256(data).hexdigest()
    if recorded.strip() != digest:
        raise LibraryError(f"{path}: its SHA-256 is not the one recorded when it was built (damaged); build it again")
    if digest not in _loaded:
        _loaded[digest] = _load_bytes(data, path)
    return _loaded[digest][0]


def _load_bytes(data: bytes, path: Path) -> tuple[ctypes.CDLL, int]:
    """`data` loaded from a memfd (kept open: its /proc/self/fd name is then never reused for
    other bytes, which the dynamic loader would take for this library); where the system has no
    memfd or cannot map code from it, from a private temporary file created with O_EXCL."""
    try:
        fd = os.memfd_create(path.name, _MFD_CLOEXEC)
    except (AttributeError, OSError):
        fd = -1
    if fd >= 0:
        try:
            _write_all(fd, data)
            return ctypes.CDLL(f"/proc/self/fd/{fd}"), fd
        except OSError:
            os.close(fd)
    with tempfile.TemporaryDirectory(prefix="mrmgen-load-") as tmp:  # 0700, this process's
        where = Path(tmp) / path.name
        _write_new(where, data)
        try:
            return ctypes.CDLL(str(where)), -1
        except OSError as exc:
            noexec = os.statvfs(tmp).f_flag & os.ST_NOEXEC
            if noexec:
                raise FileSystemError(
                    errno.EACCES, "the file system does not allow running code from it (mounted noexec)", tmp
                ) from None
            raise LibraryError(f"{path}: cannot be loaded ({exc})") from None


def _write_all(fd: int, data: bytes) -> None:
    view = memoryview(data)
    while view:
        view = view[os.write(fd, view) :]


def _write_new(path: Path, data: bytes) -> None:
    fd = os.open(path, os.O_WRONLY | os.O_CREAT | os.O_EXCL | os.O_NOFOLLOW | os.O_CLOEXEC, 0o700)
    try:
        _write_all(fd, data)
    finally:
        os.close(fd)
