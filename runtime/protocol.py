"""What the closed loop needs of a controller (MODEL.md 7): the Python reference
(`controller.ReferenceController`) and the compiled C (`ccontroller.CController`) both have it."""

from __future__ import annotations

from typing import Protocol

import numpy as np


class Controller(Protocol):
    """The simulation also reads `z` (eq. 30) and `W2` (eq. 29) where a controller has them."""

    kind: str  # "python" or "c", as the trajectory and the metrics name it
    adaptation: bool  # eq. 28-29 weight updates on/off
    intention: bool  # eq. 31-33 intention estimate on/off

    def reset(self, q0) -> None:
        """Back to the initial state at joint position `q0`."""

    def step(self, q, qd, tau_c, force) -> tuple[np.ndarray, int]:
        """One sample period: the sensors in, (tau, status) out."""

    def desired(self) -> tuple[np.ndarray, np.ndarray]:
        """(q_d, x_Hd estimate) after the last step."""
