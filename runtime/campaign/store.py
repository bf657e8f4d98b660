"""The campaign folder: nothing finished is lost, nothing is mixed.

    DIR/campaign.json      what the campaign is (configuration hash, --vary, seed, duration, plant)
    DIR/configuration.toml the configuration as run: every input (catalogues too) in one text
    DIR/parts/sample-000042.parquet   one row per finished sample, written atomically by its worker
    DIR/results.parquet    the parts compacted, sorted by index (rewritten after every run)
    DIR/build/<hash>/      the compiled controller per distinct controller configuration

A part is written to a temporary name, flushed to the disk and renamed, so a killed worker or a
lost power leaves no half row. Each part carries the campaign's identity and a SHA-256 of its row
in its Parquet metadata; a part that is unreadable, from another campaign, damaged or holding
another sample than its name says is removed on the next run and its sample computed again. A
folder whose campaign.json describes another campaign is refused.

Nothing is removed or written through a symbolic link: a campaign folder, parts/, build/ or
.lock that is a link is refused; parts/ is read and cleaned through a descriptor of the folder
itself (opened with O_NOFOLLOW, every removal relative to it), and only a regular file with a
part's name (sample-NNNNNN.parquet) or a temporary file of write_atomic's is removed there:
anything else in parts/ is named and left as it is.
"""

from __future__ import annotations

import errno
import fcntl
import hashlib
import json
import math
import os
import re
import secrets
import stat
from collections.abc import Callable, Iterator
from contextlib import contextmanager, suppress
from pathlib import Path
from typing import Any

import numpy as np
import pandas as pd

from mrmgen.config import Chain
from mrmgen.errors import CampaignDirError, file_system_error, naming

MANIFEST = "campaign.json"
SNAPSHOT = "configuration.toml"
RESULTS = "results.parquet"
LOCK = ".lock"
FORMAT = 2
#: what a campaign folder may hold besides its manifest: a folder holding only these and a
#: damaged manifest is a damaged campaign (repaired), anything else is someone else's
ENTRIES = {MANIFEST, SNAPSHOT, RESULTS, LOCK, "summary.json", "parts", "build", "figures"}
PART_NAME = re.compile(r"sample-(\d{6,})\.parquet")
TMP_NAME = re.compile(r"\..+\.[0-9a-f]{16}\.tmp")  # write_atomic's temporary files
#: the folders a campaign writes and removes files in: never through a link
OWN_FOLDERS = {"parts": "keeps its finished samples", "build": "keeps its compiled controllers"}
_O_DIR = os.O_RDONLY | os.O_DIRECTORY | os.O_NOFOLLOW | os.O_CLOEXEC
META_CAMPAIGN, META_ROW = b"mrmgen.campaign", b"mrmgen.row_sha256"
REQUIRED = ("index", "seed", "accepted", "diverged", "wall_s", "cpu_s")  # every row has these


class BadPart(ValueError):
    """A part that cannot be trusted; the message says why."""


def full_hash(chain: Chain) -> str:
    """Everything a closed loop depends on, the simulation-only sections included (config_hash
    leaves them out: it names the generated controller)."""
    data = chain.canonical()
    data["sections"] = {k: v.as_dict() for k, v in sorted(chain.sections.items())}
    return hashlib.sha256(json.dumps(data, sort_keys=True, separators=(",", ":")).encode()).hexdigest()


def campaign_id(identity: dict[str, Any]) -> str:
    """The SHA-256 of the manifest's content: what each part is checked against."""
    return hashlib.sha256(json.dumps(identity, sort_keys=True, separators=(",", ":")).encode()).hexdigest()


def part_path(folder: Path, index: int) -> Path:
    return folder / "parts" / f"sample-{index:06d}.parquet"


def _fsync(path: Path) -> None:
    """Flush a file, or a folder's entries, to the disk."""
    fd = os.open(path, os.O_RDONLY)
    try:
        os.fsync(fd)
    finally:
        os.close(fd)


def write_atomic(path: Path, write: Callable[[str], Any]) -> None:
    """`write(tmp_path)`, flushed to the disk, then renamed onto `path` and the folder flushed:
    readers see the whole file or none, before and after a crash. A link at `path` is replaced,
    never written through; a link in place of its folder is refused (CampaignDirError)."""
    real_folder(path.parent)
    tmp = path.parent / f".{path.name}.{secrets.token_hex(8)}.tmp"
    open(tmp, "xb").close()  # created as open() creates files (0666 less the umask), not 0600
    try:
        write(str(tmp))
        _fsync(tmp)
        os.replace(tmp, path)
    except OSError as exc:  # a full disk: name the file being written (write() names none)
        Path(tmp).unlink(missing_ok=True)
        raise naming(exc, path) from None
    except BaseException:
        Path(tmp).unlink(missing_ok=True)
        raise
    _fsync(path.parent)


def real_folder(path: Path) -> None:
    """`path` made a folder if absent; a symbolic link or anything else there is refused."""
    if not os.path.lexists(path):
        path.mkdir(parents=True, exist_ok=True)
    st = os.lstat(path)
    if stat.S_ISLNK(st.st_mode):
        raise CampaignDirError(
            f"{path}: is a symbolic link; a campaign writes and removes files only in folders of its own, never "
            "through a link: replace it by the folder it points to, or use another -o DIR"
        )
    if not stat.S_ISDIR(st.st_mode):
        raise CampaignDirError(f"{path}: is not a folder; remove it, or use another -o DIR")


def _plain(value: Any) -> Any:
    return value.item() if isinstance(value, np.generic) else value


def row_digest(row: dict[str, Any]) -> str:
    """SHA-256 of a row's names and values (floats by repr, which is exact)."""
    text = json.dumps({k: _plain(v) for k, v in row.items()}, sort_keys=True, allow_nan=True, default=repr)
    return hashlib.sha256(text.encode()).hexdigest()


def write_part(folder: Path, row: dict[str, Any], campaign: str) -> Path:
    import pyarrow as pa
    import pyarrow.parquet as pq

    path = part_path(folder, int(row["index"]))
    table = pa.Table.from_pylist([{k: _plain(v) for k, v in row.items()}])
    table = table.replace_schema_metadata({META_CAMPAIGN: campaign.encode(), META_ROW: row_digest(row).encode()})
    write_atomic(path, lambda tmp: pq.write_table(table, tmp))
    return path


def read_part(
    path: Path, campaign: str, seed: int, values: dict[str, Any], dir_fd: int | None = None
) -> dict[str, Any]:
    """The row of a part, checked: readable, this campaign's, undamaged, and the sample its name
    says (index, plant seed and drawn values); else BadPart saying why. `dir_fd`: a descriptor
    of its folder, which the part's name is then opened relative to (never through a link)."""
    import pyarrow.parquet as pq

    m = PART_NAME.fullmatch(path.name)
    if m is None or path.name != part_path(path.parent.parent, int(m.group(1))).name:
        raise BadPart("not a part's name (sample-NNNNNN.parquet)")
    try:
        fd = os.open(path.name if dir_fd is not None else path, os.O_RDONLY | os.O_NOFOLLOW, dir_fd=dir_fd)
    except OSError as exc:
        raise BadPart(f"unreadable ({exc.strerror})") from None
    try:
        with os.fdopen(fd, "rb") as f:
            table = pq.ParquetFile(f).read(use_threads=False)  # one row: threads cost more
    except Exception as exc:  # pyarrow's errors for a truncated or foreign file vary
        raise BadPart(f"unreadable ({type(exc).__name__}: {str(exc)[:120]})") from None
    meta = table.schema.metadata or {}
    if meta.get(META_CAMPAIGN) != campaign.encode():
        raise BadPart("not written by this campaign")
    if table.num_rows != 1:
        raise BadPart(f"{table.num_rows} rows instead of 1")
    row = table.to_pylist()[0]
    if meta.get(META_ROW) != row_digest(row).encode():
        raise BadPart("damaged (its SHA-256 differs from the one written with it)")
    missing = [k for k in (*REQUIRED, *values) if k not in row]
    if missing:
        raise BadPart(f"no column {missing[0]!r}")
    index = int(m.group(1))
    if row["index"] != index:
        raise BadPart(f"holds sample {row['index']!r}, not {index}")
    if row["seed"] != seed or any(not _same(row[k], v) for k, v in values.items()):
        raise BadPart(f"holds another draw than sample {index}'s")
    return row


def _same(a: Any, b: Any) -> bool:
    if isinstance(a, float) and isinstance(b, float) and math.isnan(a) and math.isnan(b):
        return True
    return bool(a == b) and type(a) is type(b)


def _is_campaign_folder(folder: Path) -> bool:
    return all(p.name in ENTRIES for p in folder.iterdir())


def _read_manifest(man: Path) -> dict[str, Any] | None:
    """The manifest's content, or None when it is damaged (not a JSON object)."""
    try:
        stored = json.loads(man.read_bytes())
    except (ValueError, UnicodeDecodeError):
        return None
    return stored if isinstance(stored, dict) else None


def check_folder(folder: Path, identity: dict[str, Any], say: Callable[[str], None] | None = None) -> None:
    """Refuse a folder that is not this campaign's, writing nothing: another campaign's manifest,
    or files that are not a campaign's. A damaged manifest (not a JSON object) in a folder holding
    only a campaign's entries is accepted (`say` is told): every part is checked against the
    identity anyway. The folder, its parts/ and build/ and its lock file must not be links."""
    if folder.is_symlink():
        raise CampaignDirError(
            f"{folder}: is a symbolic link; give the campaign folder itself ({os.path.realpath(folder)})"
        )
    for name, why in OWN_FOLDERS.items():
        p = folder / name
        if p.is_symlink() or (os.path.lexists(p) and not p.is_dir()):
            kind = "is a symbolic link" if p.is_symlink() else "is not a folder"
            raise CampaignDirError(
                f"{p}: {kind}; the campaign {why} there and removes its damaged files, never through a "
                "link: move it back to a folder there (or remove it), or use another -o DIR"
            )
    if (folder / LOCK).is_symlink():
        raise CampaignDirError(f"{folder / LOCK}: is a symbolic link; remove it (the campaign's lock file)")
    man = folder / MANIFEST
    if man.exists():
        stored = _read_manifest(man)
        if stored is None:
            if not _is_campaign_folder(folder):
                raise CampaignDirError(f"{man}: not a campaign manifest, and the folder holds other files")
            if say is not None:
                say(f"{man}: damaged (not a JSON object); rewritten, and every part checked against this campaign")
            return
        diff = [k for k in sorted(set(identity) | set(stored)) if stored.get(k) != identity.get(k)]
        if diff:
            what = ", ".join(f"{k} ({stored.get(k)!r} there, {identity.get(k)!r} now)" for k in diff)
            raise CampaignDirError(f"{folder}: made by another campaign: {what}; use another -o DIR")
    elif folder.exists() and (not folder.is_dir() or any(p.name != LOCK for p in folder.iterdir())):
        raise CampaignDirError(f"{folder}: exists and is not a campaign folder (no {MANIFEST}); use another -o DIR")


def snapshot_hash(path: Path) -> str | None:
    """full_hash of the configuration a snapshot holds, or None when it is damaged."""
    from mrmgen.config import from_dict
    from mrmgen.inputs import parse_toml, read_text

    try:  # read and parsed as a configuration is, within the same bounds
        return full_hash(from_dict(parse_toml(read_text(path), path), source=str(path)))
    except (OSError, ValueError, RecursionError):  # unreadable, not TOML, not a configuration
        return None


def open_folder(folder: Path, identity: dict[str, Any], snapshot: str, say: Callable[[str], None]) -> None:
    """Create the campaign folder, or accept it when it holds this same campaign (check_folder).
    The snapshot of the inputs is written before the manifest, which makes the folder a
    campaign; a snapshot of the same configuration is kept as it is, a damaged one rewritten."""
    check_folder(folder, identity, say)
    folder.mkdir(parents=True, exist_ok=True)
    snap = folder / SNAPSHOT
    if snap.is_symlink() or not snap.is_file() or snapshot_hash(snap) != identity["configuration_hash"]:
        if snap.exists() or snap.is_symlink():
            say(f"{snap}: not the campaign's configuration; written again")
        write_atomic(snap, lambda tmp: Path(tmp).write_text(snapshot, encoding="utf-8"))
    man = folder / MANIFEST
    text = json.dumps(identity, indent=2, sort_keys=True) + "\n"
    if not man.is_file() or man.read_bytes() != text.encode():
        write_atomic(man, lambda tmp: Path(tmp).write_text(text, encoding="utf-8"))


@contextmanager
def locked(folder: Path) -> Iterator[None]:
    """An advisory lock on the campaign folder for one run: a second campaign on the same folder
    is refused instead of mixing with the first (and removing its temporary files)."""
    folder.mkdir(parents=True, exist_ok=True)
    try:
        fd = os.open(folder / LOCK, os.O_RDWR | os.O_CREAT | os.O_NOFOLLOW | os.O_CLOEXEC, 0o644)
    except OSError as exc:
        if exc.errno != errno.ELOOP:
            raise
        raise CampaignDirError(f"{folder / LOCK}: is a symbolic link; remove it (the campaign's lock file)") from None
    try:
        try:
            fcntl.flock(fd, fcntl.LOCK_EX | fcntl.LOCK_NB)
        except BlockingIOError:
            raise CampaignDirError(f"{folder}: another campaign is running on this folder") from None
        yield
    finally:
        os.close(fd)


@contextmanager
def _opened(path: Path) -> Iterator[int | None]:
    """A descriptor of the folder `path` (None when there is none), opened without following a
    link: what is read or removed through it stays inside that folder."""
    try:
        fd = os.open(path, _O_DIR)
    except FileNotFoundError:
        yield None
        return
    except OSError as exc:
        if exc.errno not in (errno.ELOOP, errno.ENOTDIR):
            raise
        real_folder(path)  # raises, naming the link or the file
        raise
    try:
        yield fd
    finally:
        os.close(fd)


def _regular(name: str, fd: int) -> bool | None:
    """Whether the entry `name` of the folder `fd` is a regular file (None: there is none)."""
    try:
        return stat.S_ISREG(os.lstat(name, dir_fd=fd).st_mode)
    except FileNotFoundError:
        return None


def remove_leftovers(folder: Path) -> None:
    """The temporary files of writes that a killed process left (write_atomic's
    `.NAME.<16 hex>.tmp`, regular files only) in the folder and in parts/."""
    for where in (folder, folder / "parts"):
        with _opened(where) as fd:
            if fd is None:
                continue
            for name in os.listdir(fd):
                if TMP_NAME.fullmatch(name) and _regular(name, fd):
                    with suppress(FileNotFoundError):
                        os.unlink(name, dir_fd=fd)


def scan(
    folder: Path,
    campaign: str,
    draw: Callable[[int], tuple[int, dict[str, Any]]],
    say: Callable[[str], None],
    only: list[int] | None = None,
) -> dict[int, dict[str, Any]]:
    """{index: row} of the parts that pass read_part (of the indices `only`, else all). A part
    that fails is removed, with one line saying which and why; anything else in DIR/parts is named
    and left as it is (a folder or link at a part's name is refused: the part cannot be written)."""
    rows: dict[int, dict[str, Any]] = {}
    parts = folder / "parts"
    with _opened(parts) as fd:
        if fd is None:
            return rows
        names = sorted(os.listdir(fd)) if only is None else [part_path(folder, i).name for i in only]
        for name in names:
            regular = _regular(name, fd)
            m = PART_NAME.fullmatch(name)
            if regular is None or (TMP_NAME.fullmatch(name) and regular):
                continue  # gone, or a temporary file (remove_leftovers)
            if m is None or name != part_path(folder, int(m.group(1))).name:
                say(f"{parts / name}: not a part of this campaign (sample-NNNNNN.parquet); left as it is")
                continue
            if not regular:
                raise CampaignDirError(
                    f"{parts / name}: a folder or link where the campaign writes a part; remove it, "
                    "or use another -o DIR"
                )
            try:
                seed, values = draw(int(m.group(1)))
                rows[int(m.group(1))] = read_part(parts / name, campaign, seed, values, dir_fd=fd)
            except BadPart as exc:
                say(f"{parts / name}: {exc}; removed, its sample is computed again")
                os.unlink(name, dir_fd=fd)
    return rows


@contextmanager
def new_unless_finished(folder: Path) -> Iterator[None]:
    """A folder the body makes and leaves because the file system refused a write (full,
    read-only) before any sample finished is removed again (`_discard`): no half-made campaign
    folder is left. One with a finished sample stays, for the rerun to complete, and so does one
    left by Ctrl-C or a failed sample (a campaign of no sample yet, which a rerun completes)."""
    made = not os.path.lexists(folder)
    try:
        yield
    except OSError as exc:
        if made and file_system_error(exc) is not None and not _finished(folder):
            _discard(folder)
        raise


def _finished(folder: Path) -> bool:
    """Whether DIR/parts holds a part (a regular file of a part's name)."""
    with _opened(folder / "parts") as fd:
        return fd is not None and any(PART_NAME.fullmatch(n) and _regular(n, fd) for n in os.listdir(fd))


def _discard(folder: Path) -> None:
    """Remove a campaign folder this run made: its own entries only, then the folder if that
    leaves it empty."""
    import shutil

    with _opened(folder) as fd:
        if fd is None:
            return
        for name in os.listdir(fd):
            try:
                st = os.lstat(name, dir_fd=fd)
            except FileNotFoundError:
                continue
            if stat.S_ISDIR(st.st_mode) and name in (*OWN_FOLDERS, "figures"):
                shutil.rmtree(name, dir_fd=fd, ignore_errors=True)  # made by this run: no link followed
            elif stat.S_ISREG(st.st_mode) and (name in ENTRIES or TMP_NAME.fullmatch(name)):
                os.unlink(name, dir_fd=fd)
    with suppress(OSError):
        os.rmdir(folder)  # fails if anything else is there


def compact(folder: Path, rows: dict[int, dict[str, Any]], samples: int) -> pd.DataFrame:
    """results.parquet from the rows of indices < samples, sorted by index; returns it."""
    kept = [rows[i] for i in sorted(rows) if i < samples]
    df = pd.DataFrame(kept) if kept else pd.DataFrame({"index": pd.Series([], dtype="int64")})
    df = df.reset_index(drop=True)
    write_atomic(folder / RESULTS, lambda tmp: df.to_parquet(tmp, index=False))
    return df
