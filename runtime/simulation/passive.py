"""A controller that commands no torque: the plant alone with the simulated human pushing it
(what the two plant engines are compared on, docs/mujoco.md)."""

from __future__ import annotations

import numpy as np


class PassiveController:
    """The Controller protocol (runtime/protocol.py) with tau = 0 and status 0 at every step."""

    kind = "passive"

    def __init__(self, n: int):
        self.n = n
        self.adaptation = self.intention = self.fuzzy = self.idc = self.jtf = False  # no law to switch
        self._q = np.zeros(n)

    def set_switches(self, **on: bool) -> None:
        """Nothing to switch: the torque is zero whatever the parts of a law would be."""

    def reset(self, q0) -> None:
        self._q = np.array(q0, float)

    def step(self, q, qd, tau_c, force) -> tuple[np.ndarray, int]:
        self._q = np.array(q, float)
        return np.zeros(self.n), 0

    def desired(self) -> tuple[np.ndarray, np.ndarray]:
        return self._q, np.zeros(3)
