"""Chain -> GeneratedFolder: model C (CasADi), controller C and build files (Jinja), manifest.

Everything is rendered in memory first and written only when all of it succeeded, then swapped
in at once (output_dir.py), so a failure or an interruption leaves `DIR` as it was. The same
configuration gives byte-identical files.

A new generation drops the build products of the earlier one that `mrmgen build` recorded and
that are unchanged (generation.py); one it cannot prove mrmgen's stays, named in a warning.
"""

from __future__ import annotations

import hashlib
import json
from dataclasses import dataclass, field
from pathlib import Path

import casadi
import sympy

from mrmgen.codegen.generation import foreign_products, recorded_products
from mrmgen.codegen.model_c import CODEGEN_OPTIONS, model_sources
from mrmgen.codegen.output_dir import MANIFEST, check_output_dir, locked, write_tree
from mrmgen.codegen.render import render
from mrmgen.codegen.target_c import target_sources, toolchain_files
from mrmgen.config import Chain
from mrmgen.derivation import ModelFunctions, derive_model, model_functions
from mrmgen.targets import DEFAULT_TARGET, Target, target
from mrmgen.version import __version__

GENERATOR = "mrmgen"
__all__ = ["GeneratedFolder", "check_output_dir", "generate_folder", "generated_files"]


@dataclass
class GeneratedFolder:
    path: Path
    files: list[str]
    manifest: dict
    notes: list[str] = field(default_factory=list)  # build products of an earlier generation kept


def generated_files(
    chain: Chain,
    precision: str = "double",
    mf: ModelFunctions | None = None,
    target_name: str | Target = DEFAULT_TARGET,
) -> dict[str, str]:
    """Every file of the generated folder as {relative name: text}, nothing written; `target/`
    holds the test program of `target_name`."""
    if precision not in ("double", "float"):
        raise ValueError(f"precision must be double or float, got {precision!r}")
    from mrmgen.design import ensure_designed

    chain = ensure_designed(chain)  # the generators take the design's chain (mrmgen.design)
    t = target(target_name)
    mf = mf or model_functions(derive_model(chain))
    files = dict(model_sources(mf, precision))
    from mrmgen.codegen.controller_c import controller_sources  # the controller needs the model's names only

    files.update(controller_sources(chain, precision))
    sources = sorted(f for f in files if f.endswith(".c") and f != "example_main.c")
    if chain.controller.layout == "modules":  # a firmware per joint module and the head (docs/bus.md)
        from mrmgen.buses import check_fit
        from mrmgen.codegen.modules_c import modules_sources
        from mrmgen.codegen.node_target_c import node_target_sources

        check_fit(chain, precision)
        files.update(modules_sources(chain, precision, mf))
        files.update(node_target_sources(chain, precision, t))  # modules/target/: the nodes' programs
    files.update(target_sources(chain, precision, sources, mf, t))
    ctx = {"name": chain.name, "precision": precision, "sources": sources}
    files["Makefile"] = render("Makefile.j2", **ctx)
    files["CMakeLists.txt"] = render("CMakeLists.txt.j2", **ctx)
    files.update(toolchain_files())
    files[MANIFEST] = json.dumps(_manifest(chain, precision, mf, files, t.name), indent=2, sort_keys=True) + "\n"
    return dict(sorted(files.items()))


def _manifest(chain: Chain, precision: str, mf: ModelFunctions, files: dict[str, str], target_name: str) -> dict:
    functions = []
    for f in mf.functions.values():
        functions.append(
            {
                "name": f.name(),
                "inputs": [{"name": f.name_in(i), "shape": list(f.size_in(i))} for i in range(f.n_in())],
                "outputs": [{"name": f.name_out(i), "shape": list(f.size_out(i))} for i in range(f.n_out())],
                "layout": "dense, column-major",
            }
        )
    extra: dict = {"catalogue_sha256": dict(chain.catalogues)} if chain.catalogues else {}  # module catalogue files
    if chain.controller.layout == "modules":  # the nodes of modules/ and their messages (docs/bus.md)
        from mrmgen.codegen.modules_c import node_names
        from mrmgen.messages import MESSAGES

        extra["modules"] = {
            "nodes": node_names(chain),
            "message_bytes": {m.name: m.size(precision) for m in MESSAGES},
        }
    return {
        **extra,
        "generator": GENERATOR,
        "robot": chain.name,
        "joints": [j.name for j in chain.joints],
        "precision": precision,
        "target": target_name,  # whose test program target/ holds (docs/targets.md)
        "config_sha256": chain.description_hash(),  # the configuration as written
        "design_sha256": chain.config_hash(),  # with the design's gains
        "functions": functions,
        "files": sorted(list(files) + [MANIFEST]),
        "sha256": {rel: hashlib.sha256(text.encode("utf-8")).hexdigest() for rel, text in sorted(files.items())},
        "versions": {"mrmgen": __version__, "casadi": casadi.__version__, "sympy": sympy.__version__},  # type: ignore[attr-defined]
        "casadi_codegen_options": dict(sorted(CODEGEN_OPTIONS.items())),
        "interaction_path": chain.controller.interaction_path,  # docs/explanation/model.md, section 9
        "layout": chain.controller.layout,  # "modules": modules/ holds a firmware per node (docs/bus.md)
        "design": chain.design.as_json(),  # the gains, their sources, feasibility, predicted stability
        "warnings": design_warnings(chain.design),  # docs/safety.md
    }


def design_warnings(design) -> list[str]:
    """What generate and run report about the design: the tool point's warnings, and gains
    predicted unstable (generated only with --allow-unstable)."""
    from mrmgen.design import unstable_message

    out = list(design.warnings)
    if not design.stable:
        out.append(unstable_message(design))
    return out


def generate_folder(
    chain: Chain,
    out: Path,
    precision: str = "double",
    mf: ModelFunctions | None = None,
    target_name: str | Target = DEFAULT_TARGET,
) -> GeneratedFolder:
    """Write the generated folder (`generated_files`) into `out`; `mf`: the chain's model
    functions if the caller has them already."""
    out = Path(out)
    check_output_dir(out)  # before the lock, which creates a new folder
    with locked(out):
        old = check_output_dir(out)
        files = generated_files(chain, precision, mf, target_name)
        ours = old + recorded_products(out)  # the earlier generation's build, as mrmgen built it
        manifest = json.loads(files[MANIFEST])
        kept = foreign_products(out, manifest, set(ours), generated_at=float("inf")) if old else []
        write_tree(out, files, ours)
    notes = [
        f"{out / name}: a build product of an earlier generation, or changed since mrmgen build recorded it; "
        "kept (not mrmgen's to remove) but not this generation's: remove it, or run mrmgen build"
        for name in kept
    ]
    return GeneratedFolder(out, list(files), manifest, notes)
