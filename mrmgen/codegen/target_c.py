"""Chain -> `target/`: the generated test program for one target (mrmgen.targets).

The program (the recorded inputs, and its family's startup code, linker script and platform
header: templates/target/<family>/) runs the model functions and the controller on the target
and prints their outputs; `mrmgen target-test` builds it, runs it and compares with the Python
reference on the same recorded inputs, which `recorded_inputs` reproduces exactly (fixed seed),
so the folder stays deterministic. Every target's CMake toolchain file goes into every folder.
"""

from __future__ import annotations

from pathlib import Path

from mrmgen import templates
from mrmgen.codegen.render import render
from mrmgen.config import Chain
from mrmgen.derivation import ModelFunctions
from mrmgen.stimuli import CTRL_STEPS, recorded_inputs
from mrmgen.targets import SECTIONS, TARGETS, Target


def family_templates(t: Target) -> list[str]:
    """The file names templates/target/<family>/ renders into target/ (name.j2 -> name)."""
    folder = Path(templates.__file__).parent / "target" / t.family
    return sorted(p.name.removesuffix(".j2") for p in folder.glob("*.j2"))


def toolchain_files() -> dict[str, str]:
    """`<target>.cmake` for every target: the library cross-built with CMake."""
    return {f"{t.name}.cmake": render("toolchain.cmake.j2", t=t, sections=SECTIONS) for t in TARGETS.values()}


def target_sources(chain: Chain, precision: str, sources: list[str], mf: ModelFunctions, t: Target) -> dict[str, str]:
    rec = recorded_inputs(chain)
    # the model functions the program evaluates: all but kinematics (fk and jacobian cover it),
    # with their inputs and the length of their one output
    calls = [
        {"name": f.name(), "inputs": [f.name_in(i) for i in range(f.n_in())], "count": f.numel_out(0)}
        for short, f in mf.functions.items()
        if short != "kinematics"
    ]
    ctx = {
        "name": chain.name,
        "NAME": chain.name.upper(),
        "n": chain.n,
        "precision": precision,
        "R": f"{chain.name}_real",
        "sources": sources,
        "model_calls": calls,
        "t": t,
        "sections": list(SECTIONS),
    }
    family = family_templates(t)
    ctx["family_sources"] = [f for f in family if f.endswith(".c")]
    ctx["family_deps"] = [f for f in family if not f.endswith((".c", ".h"))]
    columns = {k: [s[k].tolist() for s in rec["model"]] for k in rec["model"][0]}
    ctrl = {k: v.tolist() for k, v in rec["ctrl"].items()}
    return {
        **{f"target/{f}": render(f"target/{t.family}/{f}.j2", **ctx) for f in family},
        "target/Makefile": render("target/Makefile.j2", **ctx),
        "target/target_test.c": render("target/target_test.c.j2", **ctx),
        "target/pil.c": render("target/pil.c.j2", **ctx),
        "target/target_inputs.h": render(
            "target/target_inputs.h.j2",
            samples=len(rec["model"]),
            model_columns=columns,
            q0=rec["q0"].tolist(),
            ctrl=ctrl,
            steps=CTRL_STEPS,
            **ctx,
        ),
    }
