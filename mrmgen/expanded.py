"""An assembly configuration written out as the per-joint TOML a `[[joints]]` user would write
(`mrmgen assemble`): loading the text gives the same Chain."""

from __future__ import annotations

import json
import tomllib
from pathlib import Path
from typing import Any

from mrmgen.checker import Checker
from mrmgen.config import Chain, ConfigError, from_dict, read_toml
from mrmgen.modules import expand


def expanded_toml(config: Chain | str | Path) -> str:
    """The configuration file `config` (or a loaded Chain) as per-joint TOML."""
    if isinstance(config, Chain):
        return _toml(_chain_data(config), [f"the chain {config.name!r} from {config.source}"], [])
    path = Path(config)
    data = read_toml(path)
    ck = Checker(str(path))
    ck.table(data, "")
    assembled = expand(data, ck)
    from_dict(data, source=str(path))  # everything else checked as `load` does
    head = [f"per-joint configuration expanded from {path.name}"]
    if "assembly" in data:
        cat = [f"catalogue {name} (SHA-256 {digest})" for name, digest in assembled.catalogues]
        head.append("assembly: " + ", ".join(_entry_name(e) for e in data["assembly"].get("modules", [])))
        head += cat
        head.append("friction is motor side (N m); a modules.json's joint-side values are divided by gearRatio")
        if assembled.limit_keys:
            head.append(
                f"[controller] {', '.join(assembled.limit_keys)}: the catalogue's joint limits "
                "(torque_limit = peakTorque / gearRatio, motor side)"
            )
    text = _toml(assembled.data, head, assembled.notes)
    # no module ID or file name in a comment can change what the file says (as import-urdf checks)
    if tomllib.loads(text) != json.loads(json.dumps(assembled.data)):
        raise ConfigError(path, "", "the expanded configuration text does not read back as the assembly")
    return text


def input_files(config: str | Path) -> list[Path]:
    """The files `expanded_toml(config)` reads: the configuration and its catalogue file, if any."""
    path = Path(config)
    robot = read_toml(path).get("robot")
    name = robot.get("catalogue") if isinstance(robot, dict) else None
    return [path] + ([path.parent / name] if isinstance(name, str) and name else [])


def _comment(text: str) -> str:
    """`text` for a comment line: a control character (a newline above all) written as its escape."""
    return "".join(c if c.isprintable() else repr(c)[1:-1] for c in text)


def _entry_name(e: Any) -> str:
    return str(e["module"]) if isinstance(e, dict) else str(e)


def _chain_data(chain: Chain) -> dict[str, Any]:
    data: dict[str, Any] = {"robot": {"name": chain.name, "gravity": list(chain.gravity)}}
    data["joints"] = [j.as_dict() for j in chain.joints]
    data["tool"] = {"origin_xyz": list(chain.tool_xyz)}
    for name, sec in sorted(chain.sections.items()):
        data[name] = sec.as_dict()
    return data


def _value(x: Any) -> str:
    if isinstance(x, bool):
        return "true" if x else "false"
    if isinstance(x, int):
        return str(x)
    if isinstance(x, float):
        return repr(x)  # shortest text that reads back as the same double
    if isinstance(x, str):
        return '"' + x.replace("\\", "\\\\").replace('"', '\\"').replace("\n", "\\n") + '"'
    if isinstance(x, (list, tuple)):
        return "[" + ", ".join(_value(e) for e in x) + "]"
    if isinstance(x, dict):
        return "{" + ", ".join(f"{_key(k)} = {_value(v)}" for k, v in x.items()) + "}"
    raise TypeError(f"cannot write {type(x).__name__} as TOML")


def _key(k: str) -> str:
    return k if k.replace("_", "").replace("-", "").isalnum() and k.isascii() else _value(k)


def _table(name: str, table: dict, out: list[str], array: bool = False, note: str = "") -> None:
    out.append("")
    out.append(f"[[{name}]]" if array else f"[{name}]")
    if note:
        out[-1] = f"{out[-1]:<40} # {_comment(note)}"
    subs = []
    for k, v in table.items():
        if isinstance(v, dict):
            subs.append((k, v))
        else:
            out.append(f"{_key(k)} = {_value(v)}")
    for k, v in subs:
        out.append(f"[{name}.{_key(k)}]")
        for k2, v2 in v.items():
            out.append(f"{_key(k2)} = {_value(v2)}")


def _toml(data: dict, head: list[str], notes: list[str]) -> str:
    out = [f"# {_comment(line)}" for line in head]
    for name, value in data.items():
        if name == "joints":
            for k, j in enumerate(value):
                _table("joints", j, out, array=True, note=notes[k] if k < len(notes) else "")
        elif isinstance(value, dict):
            _table(_key(name), value, out)
        else:
            raise TypeError(f"top-level key {name!r} is not a table")
    return "\n".join(out).lstrip("\n") + "\n"
