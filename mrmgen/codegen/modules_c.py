"""Chain -> `modules/`: the firmware of every joint module, the head node and the messages between
them (controller.layout = "modules", docs/bus.md).

Module i runs the central controller's per-joint law for joint i (templates/controller_law.j2,
the same text as the central controller's) with the constants of joint i, computed by
`controller_constants` like the central ones; the head runs what needs the whole chain. Each
node's sources build on their own for a target: `<node>.c`, its model `<node>_model.c` (CasADi,
only the functions it calls) and the shared `<name>_bus.h`.

The model functions of a node are the central model's, restricted: module i's C_i of eq. (10)
from its own qd_i, tau_c_i, and its IDC term L_i of eq. (2)-(3) from the joints before it (the
states and targets it hears on the bus); the head's kinematics. CasADi builds them from the same
expression graph as `<name>_model.c`, so they compute the same operations on the same numbers.
"""

from __future__ import annotations

import casadi as ca

from mrmgen.buses import TIMEOUT_PERIODS
from mrmgen.codegen.controller_c import TINY, check_constants, controller_constants, membership_set
from mrmgen.codegen.model_c import model_sources
from mrmgen.codegen.render import c_array, c_real, render
from mrmgen.config import Chain
from mrmgen.derivation import ModelFunctions
from mrmgen.messages import (
    CRC_BYTES,
    CRC_CHECK,
    HEADER_BYTES,
    KIND_BITS,
    MAX_MODULES,
    NODE_BITS,
    REAL_BYTES,
    STATE,
    TARGET,
    crc16_nibble_table,
)
from mrmgen.status import ALL_FLAGS, FLAGS, NODE_STATUS

FOLDER = "modules"
# the constants of controller_constants that hold one value per joint
PER_JOINT = (
    "g",
    "lp_decay",
    "lp_gain",
    "k_g1",
    "im_beta",
    "ts_lambda",
    "w2_decay",
    "w2_init",
    "weight_bound",
    "torque_limit",
    "torque_step",
    "torque_sensor_limit",
    "position_lower",
    "position_upper",
    "velocity_limit",
)
_UNBOUNDED = 1e12  # options.MAX_MAGNITUDE: a joint range the configuration leaves open


def node_names(chain: Chain) -> list[str]:
    """The nodes' file stems: `<name>_head`, then `<name>_module1` .. `<name>_module<n>`."""
    return [f"{chain.name}_head"] + [f"{chain.name}_module{m}" for m in range(1, chain.n + 1)]


def node_model_functions(chain: Chain, mf: ModelFunctions) -> dict[str, ModelFunctions]:
    """Per node stem, the model functions it calls, cut from the central model's graph: module m
    gets known_dynamics (C of its joint) and, after the first, idc (its L from joints 1..m-1);
    the head kinematics and fk."""
    n, name = chain.n, chain.name
    q, qd, qdd, tau_c = (ca.SX.sym(s, n) for s in ("q", "qd", "qdd", "tau_c"))
    known = mf["known_dynamics"](qd, tau_c)
    coupling = mf["idc"](q, qd, qdd)
    out: dict[str, ModelFunctions] = {}
    for m in range(1, n + 1):
        j, stem = m - 1, f"{name}_module{m}"
        fns = {
            "known_dynamics": ca.Function(
                f"{stem}_known_dynamics", [qd[j], tau_c[j]], [known[j]], ["qd", "tau_c"], ["c"]
            )
        }
        if j > 0:  # L_1 = 0: the base does not move; L_j needs the joints before j only
            fns["idc"] = ca.Function(f"{stem}_idc", [q[:j], qd[:j], qdd[:j]], [coupling[j]], ["q", "qd", "qdd"], ["l"])
        out[stem] = ModelFunctions(stem, fns)
    p, jac = mf["kinematics"](q)
    head = f"{name}_head"
    out[head] = ModelFunctions(
        head,
        {
            "fk": ca.Function(f"{head}_fk", [q], [p], ["q"], ["p"]),
            "kinematics": ca.Function(f"{head}_kinematics", [q], [p, jac], ["q"], ["p", "J"]),
        },
    )
    return out


def joint_constants(k: dict, j: int) -> dict:
    """The central constants `k` for joint j alone (its per-joint values as lists of one), with
    its own range and speed checks: a module checks its joint's bounds, if it has any."""
    kj = {key: ([v[j]] if key in PER_JOINT else v) for key, v in k.items()}
    kj["position_bounds"] = k["position_lower"][j] > -_UNBOUNDED or k["position_upper"][j] < _UNBOUNDED
    kj["velocity_bounds"] = k["velocity_limit"][j] < k["joint_speed_limit"]
    return kj


def _sets(chain: Chain, precision: str) -> dict[str, dict]:
    c, it = chain.controller, chain.intention
    return {
        "force": membership_set("force", it.force_centres, it.force_width, "f_i (N)", precision),
        "position": membership_set("position", it.position_offsets, it.position_width, "x_i - x0_i (m)", precision),
        "velocity": membership_set("velocity", it.velocity_centres, it.velocity_width, "xd_i (m/s)", precision),
        "error": membership_set("error", c.error_centres, c.error_width, "e (rad)", precision),
        "rate": membership_set("rate", c.rate_centres, c.rate_width, "ed (rad/s)", precision),
    }


def _need_half(sets: list[dict]) -> bool:
    return any(st["m"] > 1 and not st["uniform"] for st in sets)


def message_context(precision: str) -> list[dict]:
    """The messages as the bus header's template reads them."""
    return [
        {
            "name": m.name,
            "NAME": m.name.upper(),
            "kind": m.kind,
            "sender": m.sender,
            "receivers": m.receivers,
            "doc": m.doc,
            "fields": m.fields,
            "bytes": m.size(precision),
            "layout": m.layout(precision),
        }
        for m in (STATE, TARGET)
    ]


def modules_sources(chain: Chain, precision: str, mf: ModelFunctions) -> dict[str, str]:
    """Every file of `modules/` as {relative name: text}, from `chain`'s design (mrmgen.design)."""
    from mrmgen.design import ensure_designed

    chain = ensure_designed(chain)
    k = controller_constants(chain)
    sets = _sets(chain, precision)
    check_constants(chain, k, list(sets.values()), precision)
    name, n = chain.name, chain.n
    base = {
        "name": name,
        "NAME": name.upper(),
        "R": f"{name}_bus_real",
        "P": f"{name.upper()}_NODE",
        "precision": precision,
        "fs": "f" if precision == "float" else "",
        "lit": lambda x: c_real(x, precision),
        "arr": lambda xs: c_array(xs, precision),
        "tiny": TINY[precision],
        "interaction_path": chain.controller.interaction_path,
        "status": NODE_STATUS,
        "flags": FLAGS,
        "all_flags": ALL_FLAGS,
        "modules": n,
        "ts": chain.controller.sample_period,
    }
    files: dict[str, str] = {}
    bus_ctx = {
        **base,
        "messages": message_context(precision),
        "real_bytes": REAL_BYTES[precision],
        "header_bytes": HEADER_BYTES,
        "crc_bytes": CRC_BYTES,
        "crc_table": crc16_nibble_table(),
        "crc_check": CRC_CHECK,
        "kind_bits": KIND_BITS,
        "node_bits": NODE_BITS,
        "max_modules": MAX_MODULES,
        "timeout_periods": TIMEOUT_PERIODS,
        "joints": [j.name for j in chain.joints],
    }
    files[f"{FOLDER}/{name}_bus.h"] = render("bus.h.j2", **bus_ctx)
    node_mf = node_model_functions(chain, mf)
    for fns in node_mf.values():
        files.update({f"{FOLDER}/{f}": text for f, text in model_sources(fns, precision).items()})
    head_sets = [sets["force"], sets["position"], sets["velocity"]]
    head = {
        **base,
        "k": k,
        "n": n,
        "sets": head_sets,
        "nf": head_sets[0]["m"],
        "nx": head_sets[1]["m"],
        "nv": head_sets[2]["m"],
        "need_half": _need_half(head_sets),
        "dls_dim": min(n, 3),
        "state": f"{name}_head_state",
        "stem": f"{name}_head",
    }
    files[f"{FOLDER}/{name}_head.h"] = render("head.h.j2", **head)
    files[f"{FOLDER}/{name}_head.c"] = render("head.c.j2", **head)
    module_sets = [sets["error"], sets["rate"]]
    for m in range(1, n + 1):
        stem = f"{name}_module{m}"
        ctx = {
            **base,
            "k": joint_constants(k, m - 1),
            "n": 1,  # the law's loops run over the module's own joint
            "m": m,
            "up": m - 1,  # modules before this one: the inputs of its IDC term
            "joint": chain.joints[m - 1].name,
            "sets": module_sets,
            "need_half": _need_half(module_sets),
            "state": f"{stem}_state",
            "stem": stem,
        }
        files[f"{FOLDER}/{stem}.h"] = render("module.h.j2", **ctx)
        files[f"{FOLDER}/{stem}.c"] = render("module.c.j2", **ctx)
    files[f"{FOLDER}/Makefile"] = render("modules_Makefile.j2", nodes=list(node_mf), **base)
    return files
