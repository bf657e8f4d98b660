"""An assembly configuration written out as the per-joint TOML a `[[joints]]` user would write
(`mrmgen assemble`): loading the text gives the same Chain."""

from __future__ import annotations

from pathlib import Path
from typing import Any

from tomlkit.toml_document import TOMLDocument

from mrmgen import toml_writer
from mrmgen.checker import Checker
from mrmgen.config import Chain, from_dict, read_toml
from mrmgen.modules import expand


def expanded_toml(config: Chain | str | Path) -> str:
    """The configuration file `config` (or a loaded Chain) as per-joint TOML."""
    if isinstance(config, Chain):
        # what was written, not what the design chose: it chooses again
        chain: Chain = config.design.chain if config.designed else config
        data = _chain_data(chain)
        doc = _toml(data, [f"the chain {chain.name!r} from {chain.source}"], [])
        return toml_writer.checked(doc, data, chain.source, "the chain")
    path = Path(config)
    data = read_toml(path)
    ck = Checker(str(path))
    ck.table(data, "")
    assembled = expand(data, ck)
    from_dict(assembled.data, source=str(path))  # everything else checked as `load` does, the assembly once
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
    # no module ID or file name in a comment can change what the file says
    return toml_writer.checked(_toml(assembled.data, head, assembled.notes), assembled.data, path, "the assembly")


def input_files(config: str | Path) -> list[Path]:
    """The files `expanded_toml(config)` reads: the configuration and its catalogue file, if any."""
    path = Path(config)
    robot = read_toml(path).get("robot")
    name = robot.get("catalogue") if isinstance(robot, dict) else None
    return [path] + ([path.parent / name] if isinstance(name, str) and name else [])


def _entry_name(e: Any) -> str:
    return str(e["module"]) if isinstance(e, dict) else str(e)


def _chain_data(chain: Chain) -> dict[str, Any]:
    data: dict[str, Any] = {"robot": {"name": chain.name, "gravity": list(chain.gravity)}}
    data["joints"] = [j.as_dict() for j in chain.joints]
    data["tool"] = {"origin_xyz": list(chain.tool_xyz)}
    for name, sec in sorted(chain.sections.items()):
        written = {k: v for k, v in sec.as_dict().items() if k in sec.written}
        if written:
            data[name] = written
    return data


def _toml(data: dict, head: list[str], notes: list[str]) -> TOMLDocument:
    """`data` as a file: `head` as its opening comment lines, `notes[k]` on the header of joint k."""
    doc = toml_writer.document(head)
    for name, value in data.items():
        if name == "joints":
            notes = notes + [""] * (len(value) - len(notes))
            joints = [toml_writer.table(j, note, "[[joints]]") for j, note in zip(value, notes)]
            doc.append(name, toml_writer.array_of_tables(joints))
        elif isinstance(value, dict):
            doc.append(name, toml_writer.table(value))
        else:
            raise TypeError(f"top-level key {name!r} is not a table")
    return doc
