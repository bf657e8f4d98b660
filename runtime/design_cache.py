"""The design stage's results kept on disk (docs/design.md, "Cost"): a rerun of `simulate` reads
the design instead of making it again (0.4-0.6 s of Pinocchio and eigenproblems for the paper's
arm), keyed by everything that decides it: the chain as written (`mrmgen.design.design_key`),
the package's sources (`runtime.build.generator_digest`) and the versions of Pinocchio and NumPy.

An entry is JSON (never code): the designed [controller] and [intention] sections, the gains with
their sources and reasons, the feasibility, the predictions and the plant's fastest mode
(runtime/simulation/stiffness.py). One that does not read back is made again.
"""

from __future__ import annotations

import dataclasses
import hashlib
import json
import os
import tempfile
from pathlib import Path
from typing import Any

from mrmgen.config import Chain
from mrmgen.design import ControllerDesign, Gain, design_key, designed_once, remember
from mrmgen.options import Section

#: the sections a design fills in
DESIGNED_SECTIONS = ("controller", "intention")
#: bumped when an entry's layout changes
LAYOUT = 2


def _key(chain: Chain) -> str:
    from mrmgen.runtime.build import generator_digest, installed_version

    text = f"{LAYOUT} {design_key(chain)} {generator_digest()} {installed_version('pin')} {installed_version('numpy')}"
    return hashlib.sha256(text.encode()).hexdigest()


def _path(chain: Chain) -> Path | None:
    from mrmgen.runtime.cache import cache_root

    try:
        return cache_root() / "designs" / f"{_key(chain)}.json"
    except OSError:
        return None


def cached_design(chain: Chain) -> ControllerDesign:
    """The design of `chain` (not yet designed): read from the cache, else made and kept."""
    path = _path(chain)
    if path is not None:
        try:
            d = _read(chain, json.loads(path.read_text(encoding="utf-8")))
        except (OSError, ValueError, KeyError, TypeError):
            d = None
        if d is not None:
            remember(chain, d)
            return d
    d = designed_once(chain)
    if path is not None:
        _write(path, d)
    return d


def designed(chain: Chain) -> Chain:
    """`chain` itself when designed, else its design's designed chain (`ensure_designed` with the
    cache)."""
    return chain if chain.designed else cached_design(chain).designed


# ----------------------------------------------------------------------------- the entry


def _plain(x: Any) -> Any:
    if isinstance(x, tuple | list):
        return [_plain(v) for v in x]
    if isinstance(x, dict):
        return {k: _plain(v) for k, v in x.items()}
    return x


def _tuples(x: Any) -> Any:
    """JSON's lists back as the tuples the sections and dataclasses hold."""
    if isinstance(x, list):
        return tuple(_tuples(v) for v in x)
    if isinstance(x, dict):
        return {k: _tuples(v) for k, v in x.items()}
    return x


def _entry(d: ControllerDesign) -> dict:
    from mrmgen.runtime.simulation.stiffness import fastest_mode

    sections = {
        name: {
            "values": _plain(d.designed.sections[name].as_dict()),
            "derived": [[k, v] for k, v in d.designed.sections[name].derived.items()],  # in its order
            "written": sorted(d.designed.sections[name].written),
        }
        for name in DESIGNED_SECTIONS
    }
    return {
        "layout": LAYOUT,
        "sections": sections,
        "gains": {k: _plain(dataclasses.asdict(g)) for k, g in d.gains.items()},
        "feasibility": _plain(dataclasses.asdict(d.feasibility)),
        "prediction": _plain(dataclasses.asdict(d.prediction)),
        "rule_prediction": _plain(dataclasses.asdict(d.rule_prediction)),
        "searched": d.searched,
        "warnings": list(d.warnings),
        "fastest_mode_per_s": fastest_mode(d.designed),
    }


def _read(chain: Chain, data: dict) -> ControllerDesign | None:
    from mrmgen.design import PENDING
    from mrmgen.design.feasibility import Feasibility, JointLoad
    from mrmgen.design.stability import Prediction
    from mrmgen.runtime.simulation import stiffness

    if data.get("layout") != LAYOUT:
        return None
    sections = dict(chain.sections)
    for name in DESIGNED_SECTIONS:
        e = data["sections"][name]
        sections[name] = Section(name, _tuples(e["values"]), dict(e["derived"]), frozenset(e["written"]))
    designed = dataclasses.replace(chain, sections=sections, design=PENDING)
    f = _tuples(data["feasibility"])
    feasibility = Feasibility(
        **{**f, "path": tuple(JointLoad(**j) for j in f["path"]), "ranges": tuple(JointLoad(**j) for j in f["ranges"])}
    )
    out = ControllerDesign(
        chain,
        designed,
        {k: Gain(**_tuples(g)) for k, g in data["gains"].items()},
        feasibility,
        Prediction(**_tuples(data["prediction"])),
        Prediction(**_tuples(data["rule_prediction"])),
        bool(data["searched"]),
        tuple(data["warnings"]),
    )
    object.__setattr__(designed, "design", out)
    stiffness.remember_fastest_mode(designed, float(data["fastest_mode_per_s"]))
    return out


def _write(path: Path, d: ControllerDesign) -> None:
    """The entry, whole or not at all (a temporary file renamed over it); a cache that cannot be
    written is no cache."""
    try:
        text = json.dumps(_entry(d))  # in the design's order: the header lists the gains so
        path.parent.mkdir(mode=0o700, exist_ok=True)
        fd, tmp = tempfile.mkstemp(dir=path.parent, prefix=".design-", suffix=".json")
        try:
            with os.fdopen(fd, "w", encoding="utf-8") as fh:
                fh.write(text)
            os.replace(tmp, path)
        except BaseException:
            os.unlink(tmp)
            raise
    except (OSError, TypeError, ValueError):
        pass
