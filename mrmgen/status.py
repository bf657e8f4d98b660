"""Facts the generated controller and its Python twins share: status codes and runtime switches.

Dependency-free, so that the generator (`codegen.controller_c`), the Python reference controller
and the ctypes wrapper read the same numbers without importing each other.
"""

from __future__ import annotations

# Status codes of <name>_ctrl_step (documented in the header as an enum).
STATUS = {"OK": 0, "NONFINITE_INPUT": 1, "NONFINITE_INTERNAL": 2, "BAD_INIT": 3, "IMPLAUSIBLE_INPUT": 4, "BAD_STATE": 5}
OK, NONFINITE_INPUT, NONFINITE_INTERNAL, BAD_INIT = (
    STATUS[k] for k in ("OK", "NONFINITE_INPUT", "NONFINITE_INTERNAL", "BAD_INIT")
)
# a finite qd or force sample beyond [controller] joint_speed_limit / force_limit: not used, like a non-finite one
IMPLAUSIBLE_INPUT = STATUS["IMPLAUSIBLE_INPUT"]
# a state that init did not make, or whose indices or check word were overwritten: not read
BAD_STATE = STATUS["BAD_STATE"]
# The nodes of controller.layout = "modules" (docs/bus.md) add two: a message a node needs is
# older than bus.timeout_s (the node stays stopped until init), and a node it depends on (the head,
# or a module whose state it reads) reported a non-zero status in its message.
NODE_STATUS = {**STATUS, "BUS_TIMEOUT": 6, "UPSTREAM_FAULT": 7}
BUS_TIMEOUT, UPSTREAM_FAULT = NODE_STATUS["BUS_TIMEOUT"], NODE_STATUS["UPSTREAM_FAULT"]
# Runtime switches in the state (<name>_ctrl_set_flags); init turns every one on. Each switches one
# part of the law off for an ablation (`mrmgen simulate --without PART`, docs/verdicts.md):
# ADAPTATION the W2 update of eq. (36), INTENTION the estimate of eq. (15)-(22), FUZZY the term
# W2^T S1 of eq. (35), IDC the nominal coupling feed-forward L_i of eq. (2)-(3), JTF the joint
# torque feedback (the paper's name for building the subsystem (1) on the torque sensors): the
# tau_c / beta that C_i of eq. (10) feeds forward.
FLAGS = {"ADAPTATION": 1, "INTENTION": 2, "FUZZY": 4, "IDC": 8, "JTF": 16}
ALL_FLAGS = sum(FLAGS.values())
#: the parts `--without` names, and the flag each clears
PARTS = {"adaptation": "ADAPTATION", "intention": "INTENTION", "fuzzy": "FUZZY", "idc": "IDC", "jtf": "JTF"}
