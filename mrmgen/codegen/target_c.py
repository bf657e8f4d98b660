"""Chain -> `target/`: the generated test program for QEMU's mps2-an386 (Cortex-M4F).

The program (startup code, linker script, semihosting I/O, the recorded inputs) runs the model
functions and the controller on the target and prints their outputs; `mrmgen target-test`
builds it, runs it and compares with the Python reference on the same recorded inputs, which
`recorded_inputs` reproduces exactly (fixed seed), so the folder stays deterministic.
"""

from __future__ import annotations

from mrmgen.codegen.render import render
from mrmgen.config import Chain
from mrmgen.derivation import ModelFunctions
from mrmgen.stimuli import CTRL_STEPS, recorded_inputs


def target_sources(chain: Chain, precision: str, sources: list[str], mf: ModelFunctions) -> dict[str, str]:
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
    }
    columns = {k: [s[k].tolist() for s in rec["model"]] for k in rec["model"][0]}
    ctrl = {k: v.tolist() for k, v in rec["ctrl"].items()}
    return {
        "target/Makefile": render("target/Makefile.j2", **ctx),
        "target/startup.c": render("target/startup.c.j2", **ctx),
        "target/mps2_an386.ld": render("target/mps2_an386.ld.j2", **ctx),
        "target/target_test.c": render("target/target_test.c.j2", **ctx),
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
