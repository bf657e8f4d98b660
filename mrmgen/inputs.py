"""Input files (configurations, catalogues, URDFs) read whole, safely, or refused with a
`ConfigError` naming the file."""

from __future__ import annotations

import errno
import os
import stat
import tomllib
from pathlib import Path
from typing import Any

from mrmgen.checker import ConfigError

# Input files (configurations, catalogues, URDFs) are read whole: beyond this they are refused
# rather than read until memory runs out (/dev/zero); the largest real ones are a few hundred KB.
MAX_INPUT_BYTES = 64 * 1024 * 1024


def read_input(path: Path) -> bytes:
    """The bytes of the regular file `path`; OSError for what cannot be read, and for a FIFO, a
    device or a file over MAX_INPUT_BYTES (opened without blocking: a FIFO with no writer would
    hang the read)."""
    fd = os.open(path, os.O_RDONLY | os.O_NONBLOCK | getattr(os, "O_CLOEXEC", 0))
    with os.fdopen(fd, "rb") as f:
        st = os.fstat(fd)
        if not stat.S_ISREG(st.st_mode):
            raise OSError(errno.EINVAL, "not a regular file (a FIFO, a device or a folder)", str(path))
        data = f.read(MAX_INPUT_BYTES + 1)
    if len(data) > MAX_INPUT_BYTES:
        raise OSError(errno.EFBIG, f"larger than {MAX_INPUT_BYTES // (1024 * 1024)} MiB", str(path))
    return data


def read_text(path: Path, shown: str | Path | None = None) -> str:
    """The text of `path`, or a ConfigError naming `shown` (default: the path)."""
    shown = path if shown is None else shown
    try:
        return read_input(path).decode("utf-8")
    except FileNotFoundError:
        raise ConfigError(shown, "", "no such file") from None
    except OSError as exc:
        raise ConfigError(shown, "", f"cannot read: {exc.strerror or exc}") from None
    except UnicodeDecodeError as exc:
        raise ConfigError(shown, "", f"cannot read: {exc}") from None


def read_toml(path: Path) -> dict[str, Any]:
    """The TOML data of `path`, or a ConfigError naming it."""
    return parse_toml(read_text(path), path)


def parse_toml(text: str, shown: str | Path) -> dict[str, Any]:
    """The TOML data of `text`, or a ConfigError naming `shown`, the file it came from."""
    try:
        return tomllib.loads(text)
    except tomllib.TOMLDecodeError as exc:
        raise ConfigError(shown, "", f"TOML syntax error: {exc}") from None
    except RecursionError:  # tomllib parses nested arrays and inline tables recursively
        raise ConfigError(shown, "", "TOML syntax error: arrays or tables nested too deeply") from None
