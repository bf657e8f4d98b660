"""Input files (configurations, catalogues, URDFs) read whole, safely, or refused with a
`ConfigError` naming the file."""

from __future__ import annotations

import errno
import os
import re
import stat
import tomllib
from pathlib import Path
from typing import Any

from mrmgen.checker import ConfigError

# Input files (configurations, catalogues, URDFs) are read whole: beyond this they are refused
# rather than read until memory runs out (/dev/zero); the largest real ones are a few hundred KB.
MAX_INPUT_BYTES = 64 * 1024 * 1024
# A TOML text is bounded before Python's parser sees it, which is quadratic in the parts of a
# dotted key (8000 parts: 7.8 s, 50,000 parts: over 120 s) and recursive in nesting. The
# configurations' keys have at most 3 parts and nest at most 3 deep; an expanded 48-joint
# configuration is about 60 KB.
MAX_TOML_BYTES = 1024 * 1024
MAX_KEY_PARTS = 32
MAX_TOML_DEPTH = 32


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
    """The TOML data of `text`, or a ConfigError naming `shown`, the file it came from; a text
    beyond the bounds above is refused before it is parsed (`toml_shape_problem`)."""
    problem = toml_shape_problem(text)
    if problem:
        raise ConfigError(shown, "", f"refused before parsing: {problem}")
    try:
        return tomllib.loads(text)
    except tomllib.TOMLDecodeError as exc:
        raise ConfigError(shown, "", f"TOML syntax error: {exc}") from None
    except RecursionError:  # tomllib parses nested arrays and inline tables recursively
        raise ConfigError(shown, "", "TOML syntax error: arrays or tables nested too deeply") from None


# The tokens of a TOML text that matter to its shape: strings and comments (whose dots and
# brackets count for nothing), bare words (keys, numbers, dates), dots, brackets, line ends. A
# string that does not end (a syntax error the parser reports) runs as far as it can: every
# token matches where it starts, and repeats are possessive, so the text is scanned once.
_TOKENS = re.compile(
    r'(?P<string>"""(?:[^"\\]|\\.|"(?!""))*+(?:""")?'
    r"|'''(?:[^']|'(?!''))*+(?:''')?"
    r'|"(?:[^"\\\n]|\\.)*+"?'
    r"|'[^'\n]*+'?)"
    r"|(?P<comment>#[^\n]*+)"
    r"|(?P<word>[A-Za-z0-9_+\-:]++)"
    r"|(?P<dot>\.)"
    r"|(?P<open>[\[{])"
    r"|(?P<close>[\]}])"
    r"|(?P<newline>\n)"
    r"|(?P<blank>[ \t\r]++)"
    r"|(?P<other>.)",
    re.S,
)


def toml_shape_problem(text: str) -> str | None:
    """Why `text` is not given to the TOML parser (larger than MAX_TOML_BYTES, a dotted key of
    more than MAX_KEY_PARTS parts, nesting deeper than MAX_TOML_DEPTH), naming the line of the
    first such key or nesting; None for a text within the bounds. One linear pass."""
    if len(text) > MAX_TOML_BYTES or len(text.encode("utf-8", "surrogatepass")) > MAX_TOML_BYTES:
        return f"larger than {MAX_TOML_BYTES // (1024 * 1024)} MiB"
    line, parts, after_dot, depth = 1, 0, False, 0
    worst_parts, parts_line, worst_depth, depth_line = 0, 0, 0, 0
    for m in _TOKENS.finditer(text):
        kind = m.lastgroup
        if kind == "blank":
            continue
        if kind == "dot":
            after_dot = True
            continue
        if kind in ("word", "string"):  # a part of a key (or a value, which has one or two)
            parts = parts + 1 if after_dot else 1
            if parts > worst_parts:
                worst_parts, parts_line = parts, line
            after_dot = False
        else:
            parts, after_dot = 0, False
        if kind == "open":
            depth += 1
            if depth > worst_depth:
                worst_depth, depth_line = depth, line
        elif kind == "close":
            depth = max(depth - 1, 0)
        line += m.group().count("\n")
    if worst_parts > MAX_KEY_PARTS and (worst_depth <= MAX_TOML_DEPTH or parts_line <= depth_line):
        return f"a dotted key of {worst_parts} parts on line {parts_line} (at most {MAX_KEY_PARTS})"
    if worst_depth > MAX_TOML_DEPTH:
        return f"arrays or tables nested {worst_depth} deep on line {depth_line} (at most {MAX_TOML_DEPTH})"
    return None
