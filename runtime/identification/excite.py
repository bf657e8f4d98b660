"""The identification experiment on the simulated plant (`mrmgen identify --excite`,
docs/how-to/identify-friction.md): every joint follows its own excitation profile, no human
touches the robot, and the log is what the sensors read.

The profile of joint i, about its start q0_i (simulation.initial_position): the speed is a
triangle wave between -V_i and +V_i, so that every speed in between is crossed at the same rate
(the Stribeck region as often as the fast one, eq. 4), the speed reverses twice a period (f_c
apart from f_s and from an offset) and the acceleration is +-a_i = V_i^2 / (2 A_i) (the rotor
inertia apart from the friction). Position amplitude A_i, period 8 A_i / V_i; the periods differ
from joint to joint (A_i shrinks along the chain), and a quintic ramp over the first period starts
the motion from rest.

The controller follows the profile by computed torque with the configured (nominal) model at the
reference, eq. (1) with the rigid-body torque M qdd + c + g of the links in place of the torque
sensor, plus a joint PD of `bandwidth` Hz on the effective inertia I_m beta + M_ii / beta. Its
command depends on the readings only through the PD, with gains a few times the friction's own
slope: the impedance controller's strong reaction to the speed reading would otherwise be part
of the log (measured: the generated controller's command jitters by more than the friction
torque at 1 % speed noise).
"""

from __future__ import annotations

import math

import numpy as np

from mrmgen.config import Chain, as_chain, with_overrides
from mrmgen.errors import SimulationInputError

DEFAULT_AMPLITUDE = 0.5  # rad
STRIBECK_SPEEDS = 5.0  # the default peak speed, in Stribeck velocities 1/sqrt(f_t)
DEFAULT_SPEED = 1.0  # rad/s, for a joint without a Stribeck term (f_t = 0)
BANDWIDTH = 5.0  # Hz
AMPLITUDE_SPREAD = 0.15  # A_i = A (1 - spread * i / (n - 1)): unequal periods
BLOCK = 1000  # reference samples computed at once
DURATION = 60.0  # s: some 16 crossings of the Stribeck region per joint (f_t within 2 % at 1 % noise)


def triangle_profile(t, speed, amplitude):
    """(p, p', p'') of the centred profile: speed a triangle wave between -speed and +speed,
    p between -amplitude and +amplitude, p(0) = 0 (arrays broadcast over joints)."""
    t = np.asarray(t, float)[..., None]
    period = 8.0 * amplitude / speed
    ph = np.mod(t / period, 1.0)
    rising = ph < 0.5
    p = np.where(rising, speed * period * (2 * ph**2 - ph), speed * period * (3 * ph - 2 * ph**2 - 1))
    v = np.where(rising, speed * (4 * ph - 1), speed * (3 - 4 * ph))
    a = np.where(rising, 4 * speed / period, -4 * speed / period)
    return p, v, a


def _ramp(t, T):
    """s, s', s'' of the quintic smooth start over T (as runtime/simulation/human.py)."""
    u = np.clip(np.asarray(t, float) / T, 0.0, 1.0)[..., None]
    inside = (np.asarray(t, float) < T)[..., None]
    s = u**3 * (10 - 15 * u + 6 * u * u)
    s1 = np.where(inside, 30 * u**2 * (1 - u) ** 2 / T, 0.0)
    s2 = np.where(inside, 60 * u * (1 - u) * (1 - 2 * u) / T**2, 0.0)
    return s, s1, s2


def profile_speeds(chain: Chain, speed: float | None) -> np.ndarray:
    """V_i: `speed`, or STRIBECK_SPEEDS Stribeck velocities of the configured f_t."""
    if speed is not None:
        return np.full(chain.n, float(speed))
    ft = np.array([j.friction.stribeck for j in chain.joints])
    return np.where(ft > 0, STRIBECK_SPEEDS / np.sqrt(np.where(ft > 0, ft, 1.0)), DEFAULT_SPEED)


class ExcitationController:
    """The experiment's controller (the runtime.protocol.Controller the closed loop runs)."""

    kind = "excitation"
    adaptation = intention = fuzzy = idc = jtf = False  # none of the paper's parts

    def __init__(self, chain: Chain, q0, speed: float | None = None, amplitude: float = DEFAULT_AMPLITUDE):
        import pinocchio as pin

        from mrmgen.dynamics.pinocchio_model import build_pinocchio
        from mrmgen.runtime.reference import ReferenceModel

        self._pin = pin
        self.ref = ReferenceModel(chain)
        self.pc = build_pinocchio(chain)
        n = chain.n
        self.speed = profile_speeds(chain, speed)
        spread = AMPLITUDE_SPREAD * np.arange(n) / max(n - 1, 1)
        self.amplitude = float(amplitude) * (1.0 - spread)
        self.ramp_time = float(np.max(8.0 * self.amplitude / self.speed))
        self.ts = float(chain.controller.sample_period)
        self.reset(q0)

    def set_switches(self, **on: bool) -> None:
        """The paper's parts do not exist here: nothing to switch."""

    def reset(self, q0) -> None:
        pin, ref = self._pin, self.ref
        self.q0 = np.array(q0, float)
        self.k = 0
        self._block = -1
        M = pin.crba(self.pc.model, self.pc.data, self.q0)
        inertia = ref.im * ref.beta + np.diag(M) / ref.beta  # what the motor accelerates
        w = 2 * math.pi * BANDWIDTH
        self.kp, self.kd = inertia * w * w, 2.0 * inertia * w  # critically damped
        self.q_r = self.q0.copy()

    def reference(self, t):
        """q_r, qd_r, qdd_r at the times `t` (rows)."""
        p, v, a = triangle_profile(t, self.speed, self.amplitude)
        s, s1, s2 = _ramp(t, self.ramp_time)
        return self.q0 + s * p, s1 * p + s * v, s2 * p + 2 * s1 * v + s * a

    def _feedforward(self, block: int) -> None:
        """The reference and its computed torque for samples block*BLOCK .. +BLOCK."""
        pin, ref = self._pin, self.ref
        t = (block * BLOCK + np.arange(BLOCK)) * self.ts
        q, v, a = self.reference(t)
        links = np.array([pin.rnea(self.pc.model, self.pc.data, q[k], v[k], a[k]) for k in range(BLOCK)])
        self._ref = q, v
        self._ff = ref.im * ref.beta * a + ref.friction(None, v) + links / ref.beta
        self._block = block

    def step(self, q, qd, tau_c, force) -> tuple[np.ndarray, int]:
        block, row = divmod(self.k, BLOCK)
        if block != self._block:
            self._feedforward(block)
        q_r, v_r = self._ref[0][row], self._ref[1][row]
        self.q_r = q_r
        self.k += 1
        tau = self._ff[row] + self.kp * (q_r - np.asarray(q)) + self.kd * (v_r - np.asarray(qd))
        return tau, 0

    def desired(self) -> tuple[np.ndarray, np.ndarray]:
        return self.q_r, np.zeros(3)


def excite(
    config,
    *,
    duration: float | None = None,
    seed: int | None = None,
    overrides: dict | None = None,
    speed: float | None = None,
    amplitude: float = DEFAULT_AMPLITUDE,
):
    """Run the experiment on the simulated plant (its [plant] section: true parameters, sensors)
    for `duration` s (default DURATION) and return (the log as a DataFrame, the Trajectory). No
    human: [human] stiffness and damping 0."""
    from mrmgen.runtime.identification.log import experiment_log
    from mrmgen.runtime.simulation.simulate import run

    for name, value in (("speed", speed), ("amplitude", amplitude)):
        if value is not None and not (math.isfinite(value) and value > 0):
            raise SimulationInputError(f"{name}: must be a positive number, got {value!r}")
    base = with_overrides(as_chain(config), overrides)
    chain = with_overrides(base, {"human": {"stiffness": 0.0, "damping": 0.0}})
    q0 = np.array(chain.simulation.initial_position, float)
    lower, upper = np.array(chain.controller.position_lower), np.array(chain.controller.position_upper)
    amp = float(amplitude) * np.ones(chain.n)
    for i, j in enumerate(chain.joints):
        if q0[i] - amp[i] < lower[i] or q0[i] + amp[i] > upper[i]:
            raise SimulationInputError(
                f"controller.position_lower/upper: joint {j.name}'s excitation q0 +- {amp[i]:g} rad leaves "
                f"[{lower[i]:g}, {upper[i]:g}]; give a smaller amplitude"
            )
    ctrl = ExcitationController(chain, q0, speed=speed, amplitude=amplitude)
    duration = float(DURATION if duration is None else duration)
    if duration < 2 * ctrl.ramp_time:
        raise SimulationInputError(
            f"duration: the excitation's periods last up to {ctrl.ramp_time:.3g} s; "
            f"run at least two ({2 * ctrl.ramp_time:.3g} s), got {duration:g}"
        )
    tr = run(chain, controller=ctrl, duration=duration, seed=seed)
    return experiment_log(tr), tr
