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
# Runtime switches in the state (<name>_ctrl_set_flags); init turns both on.
FLAGS = {"ADAPTATION": 1, "INTENTION": 2}
