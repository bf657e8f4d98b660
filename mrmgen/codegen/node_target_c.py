"""Chain -> `modules/target/`: the node programs of controller.layout = "modules" for one target
(mrmgen.targets), beside the central controller's `target/`.

Per node (the head, every module) a test program, which replays the recorded inputs of
`recorded_node_inputs` as the bus brings them and prints every output (`mrmgen target-test`
compares them with the host build of the same program, and counts), and a processor-in-the-loop
program, which serves the node's calls over named pipes (`mrmgen simulate --controller target`,
runtime/node_pil.py). Each links the node's own firmware alone; the family's platform header,
startup code and linker script are those of `target/`, rendered here again so that the folder
builds on its own.
"""

from __future__ import annotations

from mrmgen.codegen.modules_c import FOLDER, node_names
from mrmgen.codegen.render import render
from mrmgen.codegen.target_c import family_templates
from mrmgen.config import Chain
from mrmgen.messages import STATE, TARGET
from mrmgen.stimuli import CTRL_STEPS, recorded_node_inputs
from mrmgen.targets import SECTIONS, Target

SUBFOLDER = f"{FOLDER}/target"
# the recorded columns and their widths (n: one per module)
_COLUMNS = ("q", "qd", "tau_c", "force", "q_d", "qd_d", "qdd_d", "tau_jf")


def node_label(chain: Chain, stem: str) -> str:
    """'the head' or 'module i' for a node's file stem."""
    suffix = stem.removeprefix(f"{chain.name}_")
    return "the head" if suffix == "head" else f"module {suffix.removeprefix('module')}"


def node_contexts(chain: Chain) -> list[dict]:
    """Per node, what its programs' templates need: its stem, kind, module number, the messages
    it hears in a period (for the test program: the repeated one too)."""
    n, out = chain.n, []
    for stem in node_names(chain):
        head = stem == f"{chain.name}_head"
        m = 0 if head else int(stem.rsplit("module", 1)[1])
        out.append(
            {
                "stem": stem,
                "state": f"{stem}_state",
                "label": node_label(chain, stem),
                "head": head,
                "m": m,
                "max_rx": n + 2 if head else 2 * m + 1,  # + the repeated one, + the corrupted one
            }
        )
    return out


def node_target_sources(chain: Chain, precision: str, t: Target) -> dict[str, str]:
    """Every file of `modules/target/` as {relative name: text}."""
    name, n = chain.name, chain.n
    family = family_templates(t)
    base = {
        "name": name,
        "NAME": name.upper(),
        "R": f"{name}_bus_real",
        "P": f"{name.upper()}_NODE",
        "n": n,
        "precision": precision,
        "t": t,
        "sections": list(SECTIONS),
        "family_sources": [f for f in family if f.endswith(".c")],
        "family_deps": [f for f in family if not f.endswith((".c", ".h"))],
    }
    rec = recorded_node_inputs(chain)
    widths = {k: 3 if k == "force" else n for k in _COLUMNS}
    files = {f"{SUBFOLDER}/{f}": render(f"target/{t.family}/{f}.j2", **base) for f in family}
    files[f"{SUBFOLDER}/{name}_node_inputs.h"] = render(
        "target/node_inputs.h.j2",
        steps=CTRL_STEPS,
        q0=rec["q0"].tolist(),
        columns=[(k, widths[k]) for k in _COLUMNS],
        ctrl={k: rec["ctrl"][k].tolist() for k in _COLUMNS},
        **base,
    )
    max_bytes = max(STATE.size(precision), TARGET.size(precision))
    for node in node_contexts(chain):
        ctx = {**base, **node, "nx": max(n, 3) if node["head"] else 3, "max_bytes": max_bytes}
        files[f"{SUBFOLDER}/{node['stem']}_test.c"] = render("target/node_test.c.j2", **ctx)
        files[f"{SUBFOLDER}/{node['stem']}_pil.c"] = render("target/node_pil.c.j2", **ctx)
    files[f"{SUBFOLDER}/Makefile"] = render("target/nodes_Makefile.j2", nodes=node_names(chain), **base)
    return files
