"""`SECTION.KEY=VALUE` assignments (simulate --set, campaign --vary) as configuration overrides.

A value is read as JSON where it parses (numbers, lists, true/false), else as a string (e.g.
`plant.interaction_path=motor`). Floats are printed with repr(), which round-trips exactly, so
that a printed command reproduces a run bit for bit.
"""

from __future__ import annotations

import json
from typing import Any

from mrmgen.checker import did_you_mean
from mrmgen.config import ConfigError
from mrmgen.options import SECTIONS


def check_key(key: str, source: str = "<command line>") -> tuple[str, str]:
    """("section", "key") of a dotted key of the optional sections (options.SECTIONS)."""
    section, dot, name = key.partition(".")
    if not dot or section not in SECTIONS or name not in SECTIONS[section]:
        known = ", ".join(sorted(SECTIONS))
        keys = [f"{s}.{k}" for s, schema in SECTIONS.items() for k in schema]
        hint = did_you_mean(key, keys)
        raise ConfigError(source, key, f"{hint}not a key of the optional sections ({known}); see `mrmgen keys`")
    return section, name


def parse_value(text: str) -> Any:
    try:
        return json.loads(text)
    except ValueError:
        return text


def format_value(value: Any) -> str:
    """The text parse_value reads back as `value`."""
    if isinstance(value, str):
        return value
    if isinstance(value, float):
        return repr(value)
    return json.dumps(value)


def parse_assignment(text: str, source: str = "<command line>") -> tuple[str, Any]:
    key, eq, value = text.partition("=")
    if not eq:
        raise ConfigError(source, text, "expected KEY=VALUE")
    check_key(key.strip(), source)
    return key.strip(), parse_value(value.strip())


def as_overrides(assignments: dict[str, Any]) -> dict[str, dict[str, Any]]:
    """{"plant.coulomb_error": 0.1} -> {"plant": {"coulomb_error": 0.1}} (config.with_overrides)."""
    out: dict[str, dict[str, Any]] = {}
    for key, value in assignments.items():
        section, name = check_key(key)
        out.setdefault(section, {})[name] = value
    return out
