"""The configuration `mrmgen identify` writes: the input file with each identified value in place
of the configured one (its [[joints]] table's rotor_inertia, its [joints.friction] keys), the
input's comments kept and the estimate noted on its line; everything else is the input's text.
The result is checked before it replaces anything: it must load, and give the input's chain with
the identified values."""

from __future__ import annotations

import tomllib
from pathlib import Path

import tomlkit

from mrmgen.config import Chain, ConfigError, from_dict
from mrmgen.errors import OutputDirError
from mrmgen.runtime.identification.estimate import Identification
from mrmgen.toml_writer import comment_text

SIGNIFICANT = 5  # digits written of an estimate (its standard error is far above the last)


def rounded(x: float) -> float:
    return float(f"{x:.{SIGNIFICANT}g}")


def check_output(out: Path, force: bool, inputs: dict[str, Path]) -> None:
    """-o: never one of the inputs, an existing file only with `force`, into an existing folder."""
    for what, path in inputs.items():  # compared by name too: --excite writes the log first
        if out.resolve() == path.resolve() or (path.exists() and out.exists() and out.samefile(path)):
            raise OutputDirError(f"{out}: is the {what}; write the result elsewhere")
    if out.exists() and not force:
        raise OutputDirError(f"{out}: exists; refusing to overwrite it without --force")
    if out.exists() and not out.is_file():
        raise OutputDirError(f"{out}: not a file")
    if not out.parent.is_dir():
        raise OutputDirError(f"{out.parent}: no such folder")


def source_text(chain: Chain) -> str:
    """The configuration file's text; refused for what has no [[joints]] tables to edit."""
    source = Path(chain.source)
    if not source.is_file():
        raise ConfigError(chain.source, "", "identify edits a configuration file; this chain has none")
    text = source.read_text(encoding="utf-8")
    data = tomllib.loads(text)
    if "assembly" in data or not isinstance(data.get("joints"), list):
        raise ConfigError(
            chain.source,
            "joints",
            "identify edits [[joints]] tables; expand a module [assembly] first "
            f"(mrmgen assemble {source.name} -o FLAT.toml)",
        )
    return text


def _set(table, key: str, value: float, note: str) -> None:
    """`key = value` in `table` (a tomlkit table), the old line's comment kept and `note` added,
    the comment at the column it had."""
    old = table.get(key)
    item = tomlkit.item(value)
    if old is not None and getattr(old, "trivia", None) is not None and old.trivia.comment:
        width = len(f"{key} = {old.as_string()}") + len(old.trivia.comment_ws)
        text = old.trivia.comment.lstrip("#").strip()
        item.comment(comment_text(f"{text}; {note}"))
        item.trivia.comment_ws = " " * max(1, width - len(f"{key} = {item.as_string()}"))
    else:
        item.comment(comment_text(note))
        item.trivia.comment_ws = "  "
    table[key] = item


def identified_text(chain: Chain, result: Identification, log_name: str) -> str:
    """The configuration text with the identified values (module docstring), checked."""
    text = source_text(chain)
    doc = tomlkit.parse(text)
    data = tomllib.loads(text)
    for i, jr in enumerate(result.joints):
        raw, plain = doc["joints"][i], data["joints"][i]
        for e in jr.estimates:
            if not e.identified:
                continue
            value = rounded(e.value)
            note = f"identified from {log_name}: +- {e.se:.2g} (configured {e.configured:.5g})"
            if e.key == "rotor_inertia":
                _set(raw, "rotor_inertia", value, note)
                plain["rotor_inertia"] = value
                continue
            key = e.key.split(".")[1]
            if "friction" not in raw:
                raw["friction"] = tomlkit.table()
                plain["friction"] = {}
            _set(raw["friction"], key, value, note)
            plain["friction"][key] = value
    new = doc.as_string()
    refused = ConfigError(chain.source, "joints", "the identified values cannot be written into this file's text")
    try:
        parsed = tomllib.loads(new)
    except tomllib.TOMLDecodeError:
        raise refused from None
    if parsed != data:
        raise refused
    got = from_dict(parsed, source=chain.source)
    for i, jr in enumerate(result.joints):
        want = {e.key: rounded(e.value) for e in jr.estimates if e.identified}
        j = got.joints[i]
        have = {
            "rotor_inertia": j.rotor_inertia,
            **{f"friction.{k}": getattr(j.friction, k) for k in j.friction.__dataclass_fields__},
        }
        if any(have[k] != v for k, v in want.items()):
            raise refused
    return new
