"""The campaign folder: nothing finished is lost, nothing is mixed.

    DIR/campaign.json      what the campaign is (configuration hash, --vary, seed, duration, plant)
    DIR/parts/sample-000042.parquet   one row per finished sample, written atomically by its worker
    DIR/results.parquet    the parts compacted, sorted by index (rewritten after every run)
    DIR/build/<hash>/      the compiled controller per distinct controller configuration

A part is written to a temporary name and renamed, so a killed worker leaves no half row; a
sample whose part exists is not run again (a retried task, a rerun of the campaign). A folder
whose campaign.json describes another campaign is refused.
"""

from __future__ import annotations

import hashlib
import json
import os
import secrets
from pathlib import Path
from typing import Any

import pandas as pd

from mrmgen.config import Chain
from mrmgen.errors import CampaignDirError, naming

MANIFEST = "campaign.json"
RESULTS = "results.parquet"
FORMAT = 1


def full_hash(chain: Chain) -> str:
    """Everything a closed loop depends on, the simulation-only sections included (config_hash
    leaves them out: it names the generated controller)."""
    data = chain.canonical()
    data["sections"] = {k: v.as_dict() for k, v in sorted(chain.sections.items())}
    return hashlib.sha256(json.dumps(data, sort_keys=True, separators=(",", ":")).encode()).hexdigest()


def part_path(folder: Path, index: int) -> Path:
    return folder / "parts" / f"sample-{index:06d}.parquet"


def write_atomic(path: Path, write) -> None:
    """`write(tmp_path)`, then rename onto `path`: readers see the whole file or none."""
    path.parent.mkdir(parents=True, exist_ok=True)
    tmp = path.parent / f".{path.name}.{secrets.token_hex(8)}.tmp"
    open(tmp, "xb").close()  # created as open() creates files (0666 less the umask), not 0600
    try:
        write(tmp)
        os.replace(tmp, path)
    except OSError as exc:  # a full disk: name the file being written (write() names none)
        Path(tmp).unlink(missing_ok=True)
        raise naming(exc, path) from None
    except BaseException:
        Path(tmp).unlink(missing_ok=True)
        raise


def write_part(folder: Path, row: dict[str, Any]) -> Path:
    path = part_path(folder, int(row["index"]))
    write_atomic(path, lambda tmp: pd.DataFrame([row]).to_parquet(tmp, index=False))
    return path


def open_folder(folder: Path, identity: dict[str, Any]) -> None:
    """Create the campaign folder, or accept it when it holds this same campaign."""
    man = folder / MANIFEST
    if man.exists():
        try:
            stored = json.loads(man.read_text())
        except ValueError:
            raise CampaignDirError(f"{man}: not a campaign manifest") from None
        diff = [k for k in sorted(set(identity) | set(stored)) if stored.get(k) != identity.get(k)]
        if diff:
            what = ", ".join(f"{k} ({stored.get(k)!r} there, {identity.get(k)!r} now)" for k in diff)
            raise CampaignDirError(f"{folder}: made by another campaign: {what}; use another -o DIR")
        return
    if folder.exists() and (not folder.is_dir() or any(folder.iterdir())):
        raise CampaignDirError(f"{folder}: exists and is not a campaign folder (no {MANIFEST}); use another -o DIR")
    folder.mkdir(parents=True, exist_ok=True)
    text = json.dumps(identity, indent=2, sort_keys=True) + "\n"
    write_atomic(man, lambda tmp: Path(tmp).write_text(text))


def finished(folder: Path) -> set[int]:
    return {int(p.stem.split("-")[1]) for p in (folder / "parts").glob("sample-*.parquet")}


def compact(folder: Path, samples: int) -> pd.DataFrame:
    """results.parquet from the parts of indices < samples, sorted by index; returns it."""
    parts = sorted(i for i in finished(folder) if i < samples)
    frames = [pd.read_parquet(part_path(folder, i)) for i in parts]
    df = pd.concat(frames, ignore_index=True) if frames else pd.DataFrame({"index": pd.Series([], dtype="int64")})
    df = df.sort_values("index", kind="stable").reset_index(drop=True)
    write_atomic(folder / RESULTS, lambda tmp: df.to_parquet(tmp, index=False))
    return df
