"""What the closed loop needs of a controller (docs/explanation/model.md, section 7): the Python reference
(`controller.ReferenceController`) and the compiled C (`ccontroller.CController`) both have it."""

from __future__ import annotations

from typing import Protocol

import numpy as np


class Controller(Protocol):
    """The simulation also reads `z` (eq. 30) and `W2` (eq. 29) where a controller has them."""

    kind: str  # "python" or "c", as the trajectory and the metrics name it
    adaptation: bool  # eq. (36) weight updates on/off
    intention: bool  # eq. (15)-(22) intention estimate on/off
    fuzzy: bool  # eq. (35) the term W2^T S1 on/off
    idc: bool  # eq. (2)-(3) the nominal coupling feed-forward on/off
    jtf: bool  # eq. (10) the joint torque feedback tau_c / beta in C_i on/off

    def set_switches(self, **on: bool) -> None:
        """Set switches by part name (runtime.switches.FlagSwitches)."""

    def reset(self, q0) -> None:
        """Back to the initial state at joint position `q0`."""

    def step(self, q, qd, tau_c, force) -> tuple[np.ndarray, int]:
        """One sample period: the sensors in, (tau, status) out."""

    def desired(self) -> tuple[np.ndarray, np.ndarray]:
        """(q_d, x_Hd estimate) after the last step."""
