"""Robots from modules: a catalogue of module types (`[modules.<type>]` tables, a TOML catalogue
file, or a CoBRA/Timor modules.json) and an `[assembly]` of them, expanded into the plain
`joints`/`tool` data of a per-joint configuration before it is validated (docs/modules.md)."""

from __future__ import annotations

import hashlib
from dataclasses import dataclass, field
from pathlib import Path
from typing import TYPE_CHECKING, Any

from mrmgen.checker import Checker, ConfigError
from mrmgen.inputs import parse_toml, read_input

if TYPE_CHECKING:  # imported where an assembly is expanded: a per-joint file needs none of NumPy
    from mrmgen.modules.assembly import Expanded
    from mrmgen.modules.catalogue import ModuleType

__all__ = ["Assembled", "expand"]

_ASSEMBLY_KEYS = {"modules"}


@dataclass
class Assembled:
    """The plain per-joint data, and where it came from."""

    data: dict[str, Any]
    catalogues: tuple[tuple[str, str], ...] = ()  # (file as the configuration names it, SHA-256)
    notes: list[str] = field(default_factory=list)  # per joint: its module instance
    limit_keys: tuple[str, ...] = ()  # [controller] keys taken from the catalogue's joint limits


class _Catalogue:
    """Module types by name: the configuration's own `[modules]` tables and a catalogue file."""

    def __init__(self):
        self.sources: list[Any] = []

    def __contains__(self, mid: str) -> bool:
        return any(mid in s for s in self.sources)

    def __getitem__(self, mid: str) -> ModuleType:
        return next(s[mid] for s in self.sources if mid in s)


def expand(data: dict, ck: Checker) -> Assembled:
    """`data` with `[modules]`, `[assembly]` and `robot.catalogue` replaced by `joints` (and
    `tool`, unless given); `data` unchanged when it has no assembly."""
    robot: dict = data["robot"] if isinstance(data.get("robot"), dict) else {}
    if "assembly" not in data:
        for k in ("modules", "catalogue"):
            if k in data or (k == "catalogue" and k in robot):
                ck.fail("assembly" if k == "modules" else "robot.catalogue", "a module catalogue needs an [assembly]")
        return Assembled(data)
    if "joints" in data:
        ck.fail("joints", "give either [[joints]] or an [assembly], not both")
    assembly = ck.table(data["assembly"], "assembly")
    ck.unknown(assembly, _ASSEMBLY_KEYS, "assembly")
    if "modules" not in assembly:
        ck.fail("assembly.modules", "missing key")
    cat = _Catalogue()
    hashes = []
    if "modules" in data:
        from mrmgen.modules.catalogue import native_catalogue

        cat.sources.append(native_catalogue(ck, data["modules"]))
    if "catalogue" in robot:
        source, digest = _catalogue_file(ck, robot["catalogue"])
        hashes.append(digest)
        for mid in source:
            if "modules" in data and mid in data["modules"]:
                ck.fail(f"modules.{mid}", f"also defined in the catalogue {robot['catalogue']}")
        cat.sources.append(source)
    from mrmgen.modules.assembly import compose

    ex: Expanded = compose(ck, assembly["modules"], cat)
    plain = {k: v for k, v in data.items() if k not in ("modules", "assembly")}
    if "robot" in data:
        plain["robot"] = {k: v for k, v in robot.items() if k != "catalogue"} if robot else data["robot"]
    plain["joints"] = ex.joints
    limit_keys: tuple[str, ...] = ()
    if ex.limits:
        # the database's joint limits, where the configuration's [controller] gives no value
        controller = data.get("controller", {})
        if isinstance(controller, dict):  # anything else is reported when the section is read
            taken = {k: v for k, v in ex.limits.items() if k not in controller}
            plain["controller"] = {**taken, **controller}
            limit_keys = tuple(taken)
    if "tool" not in data:
        if ex.tool is None:
            ck.fail("tool", "the last module has no distal connector: give [tool] origin_xyz")
        plain["tool"] = {"origin_xyz": ex.tool}
    return Assembled(plain, tuple(hashes), ex.notes, limit_keys)


def _catalogue_file(ck: Checker, name: Any) -> tuple[Any, tuple[str, str]]:
    if not isinstance(name, str) or not name:
        ck.fail("robot.catalogue", f"must be a file name, got {name!r}")
    here = Path(ck.file).parent if ck.file != "<memory>" else Path.cwd()
    path = here / name  # an absolute name stays absolute
    shown = str(Path(ck.file).parent / name) if ck.file != "<memory>" else name
    try:
        raw = read_input(path)
    except FileNotFoundError:
        ck.fail("robot.catalogue", f"no such file {shown}")
    except OSError as exc:
        ck.fail("robot.catalogue", f"cannot read {shown}: {exc.strerror or exc}")
    digest = (name, hashlib.sha256(raw).hexdigest())
    if path.suffix.lower() == ".json":
        from mrmgen.modules.timor import TimorCatalogue

        return TimorCatalogue(path, shown), digest
    fck = Checker(shown)
    try:
        text = raw.decode("utf-8")
    except UnicodeDecodeError as exc:
        raise ConfigError(shown, "", f"TOML syntax error: {exc}") from None
    tables = parse_toml(text, shown)
    fck.unknown(tables, {"modules"}, "")
    from mrmgen.modules.catalogue import native_catalogue

    return native_catalogue(fck, tables.get("modules", {})), digest
