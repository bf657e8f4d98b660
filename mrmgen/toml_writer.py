"""Configuration files as commented TOML, built with tomlkit and read back before they are handed
out: `mrmgen assemble` (mrmgen.expanded) and `mrmgen import-urdf` (mrmgen.urdf.writer) write
through it, `write_config` puts the text in place atomically."""

from __future__ import annotations

import json
import os
import tempfile
import tomllib
from collections.abc import Iterable, Mapping
from pathlib import Path
from typing import Any

import tomlkit
from tomlkit.items import AoT, Item, Table
from tomlkit.toml_document import TOMLDocument

from mrmgen.config import ConfigError, from_dict
from mrmgen.errors import naming

NOTE_COLUMN = 40  # a note starts past this column, so that the notes of a table line up


def comment_text(text: object) -> str:
    """`text` for a comment: a control character (which TOML refuses in a comment, and a newline
    would end it) written as its escape, so that any name can be quoted in a note."""
    return "".join(c if c.isprintable() else repr(c)[1:-1] for c in str(text))


def document(head: Iterable[str]) -> TOMLDocument:
    """A new file that starts with the comment lines `head` (and a blank line after them)."""
    doc = tomlkit.document()
    lines = list(head)
    for line in lines:
        doc.add(tomlkit.comment(comment_text(line)))
    if lines:
        doc.add(tomlkit.nl())
    return doc


def value(x: Any) -> Item:
    """`x` as a TOML value written on one line: a list as an array, a mapping as an inline table."""
    if isinstance(x, Mapping):
        table = tomlkit.inline_table()
        for k, v in x.items():
            table.append(k, value(v))
        return table
    if isinstance(x, (list, tuple)):
        array = tomlkit.array()
        array.extend(value(e) for e in x)
        return array
    return tomlkit.item(x)


def _pad(text: str) -> str:
    return " " * (max(NOTE_COLUMN - len(text), 0) + 1)


def put(table: Table, key: str, x: Any, note: str = "") -> None:
    """`key = x` in `table`, with `note` as its comment at the note column."""
    item = value(x)
    table.append(key, item)
    if note:
        item.comment(comment_text(note))
        item.trivia.comment_ws = _pad(f"{tomlkit.key(key).as_string()} = {item.as_string()}")


def remark(table: Table | TOMLDocument, text: str) -> None:
    """A comment line of its own in `table`, after what it holds so far."""
    table.add(tomlkit.comment(comment_text(text)))


def table(values: Mapping[str, Any] = {}, note: str = "", header: str = "") -> Table:
    """A table of `values` (a mapping among them as a sub-table, after the plain keys); `note`
    is the comment on its header line `header` (`[name]` or `[[name]]`, for the alignment)."""
    t = tomlkit.table()
    if note:
        t.comment(comment_text(note))
        t.trivia.comment_ws = _pad(header)
    subs = []
    for k, v in values.items():
        if isinstance(v, Mapping):
            subs.append((k, v))
        else:
            put(t, k, v)
    for k, v in subs:
        nest(t, k, table(v))
    return t


def nest(parent: Table, key: str, sub: Table) -> None:
    """`sub` as `[parent.key]`, its header right after the lines above (no blank line)."""
    parent.append(key, sub)
    sub.trivia.indent = ""


def array_of_tables(tables: Iterable[Table]) -> AoT:
    """`[[name]]` tables, a blank line before each."""
    return AoT(list(tables))


def plain(data: Any) -> Any:
    """`data` as TOML reads it back: tuples as lists, keys as strings."""
    return json.loads(json.dumps(data))


def checked(doc: TOMLDocument, data: Mapping[str, Any], file: str | Path, meant: str) -> str:
    """The text of `doc`, once it reads back as `data` (no name in a comment or a string changed
    what the file says) and loads as a configuration (`mrmgen.config.from_dict`); else a
    ConfigError naming `file`, the source of `data`, and what the text was `meant` to be."""
    text = doc.as_string()
    try:
        parsed = tomllib.loads(text)
    except tomllib.TOMLDecodeError:
        parsed = None
    if parsed != plain(data):
        raise ConfigError(file, "", f"the configuration text does not read back as {meant}")
    from_dict(parsed, source=str(file))
    return text


def write_config(text: str | bytes, path: str | os.PathLike) -> Path:
    """Write configuration text (or any file's bytes: a log of `mrmgen identify --excite`) to
    `path` (replacing a file there) through a temporary file in the same folder, so that a reader
    never sees half a file."""
    path = Path(path)
    path.parent.mkdir(parents=True, exist_ok=True)
    fd, tmp = tempfile.mkstemp(prefix=f".{path.name}.", suffix=".tmp", dir=path.parent)
    try:
        with os.fdopen(fd, "wb") as f:
            f.write(text if isinstance(text, bytes) else text.encode("utf-8"))
        umask = os.umask(0)
        os.umask(umask)
        os.chmod(tmp, 0o666 & ~umask)  # mkstemp's 0600 would become the file's mode
        os.replace(tmp, path)
    except OSError as exc:  # a full disk: name the file the user asked for (write() names none)
        Path(tmp).unlink(missing_ok=True)
        raise naming(exc, path) from None
    except BaseException:
        Path(tmp).unlink(missing_ok=True)
        raise
    return path
