"""The configuration `mrmgen tune` writes: the input file with its [controller] table replaced by
the gains found (the user's other [controller] keys kept), the margins achieved as comments.

Everything outside the [controller] table is the input's text, comments included. The result is
checked before it replaces anything: it must load, and give the input's chain with the gains found.
"""

from __future__ import annotations

import os
import re
import tempfile
import tomllib
from pathlib import Path
from typing import Any

from mrmgen.config import Chain, ConfigError, load, with_overrides
from mrmgen.errors import naming
from mrmgen.toml_writer import value

_HEADER = re.compile(r'^\s*\[\[?\s*[A-Za-z0-9_."\-]+(\s*\.\s*[A-Za-z0-9_."\-]+)*\s*\]\]?\s*(#.*)?$')
_CONTROLLER = re.compile(r"^\s*\[\s*controller\s*\]\s*(#.*)?$")


def without_controller(text: str) -> str:
    """`text` without its [controller] table (header to the next table header)."""
    lines = text.splitlines(keepends=True)
    out, skipping = [], False
    for line in lines:
        if _CONTROLLER.match(line):
            skipping = True
            continue
        if skipping and _HEADER.match(line):
            skipping = False
        if not skipping:
            out.append(line)
    return "".join(out)


def tuned_text(text: str, controller: dict[str, Any], notes: list[str]) -> str:
    """The configuration text with [controller] = `controller`, `notes` as comments above it."""
    head = without_controller(text).rstrip("\n") + "\n\n"
    block = "".join(f"# {n}\n" if n else "#\n" for n in notes) + "[controller]\n"
    block += "".join(f"{k} = {value(v).as_string()}\n" for k, v in controller.items())
    return head + block


def tuned_config(chain: Chain, text: str, out: Path, gains: dict[str, Any], notes: list[str]) -> str:
    """The tuned configuration text, checked: it loads (from beside `out`) as `chain` with `gains`
    in [controller]. A file this cannot rewrite is refused (ConfigError); `tune` asks before the
    search, with the configured gains, so that the refusal costs nothing."""
    data = tomllib.loads(text)
    controller = {**data.get("controller", {}), **gains}
    new = tuned_text(text, controller, notes)
    refused = ConfigError(chain.source, "controller", "this file's [controller] table cannot be rewritten in place")
    try:
        rest = {k: v for k, v in tomllib.loads(new).items() if k != "controller"}
    except tomllib.TOMLDecodeError:  # e.g. controller keys written as dotted keys elsewhere
        raise refused from None
    if rest != {k: v for k, v in data.items() if k != "controller"}:
        raise refused
    want = with_overrides(chain, {"controller": gains})
    # beside `out` (relative catalogue paths resolve alike), under a name of its own (O_EXCL): a
    # user's file beside is never replaced or removed
    fd, name = tempfile.mkstemp(prefix=f".{out.name}.check-", suffix=".toml", dir=out.parent)
    check = Path(name)
    try:
        with os.fdopen(fd, "w", encoding="utf-8", newline="\n") as f:
            f.write(new)
        got = load(check)
    except OSError as exc:  # a full disk: name the file the user asked for
        raise naming(exc, out) from None
    finally:
        check.unlink(missing_ok=True)
    if got.config_hash() != want.config_hash():
        raise refused
    return new
