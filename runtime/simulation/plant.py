"""The simulation plant (docs/explanation/model.md, sections 7 and 9): eq. (1) with TRUE parameters, not
the controller's model.

- Where the human's torque enters, `[plant] interaction_path` (docs/explanation/model.md, section 9): "link" (the
  default, the physical robot: J^T f acts on the links, so M qdd + c + g = tau_s + J^T f and the torque
  sensor reads tau_s = M qdd + c + g - J^T f; the motor side has no separate tau_jf) or "motor"
  (the paper's eq. (1), docs/explanation/model.md, section 7: tau_jf beside tau on the motor
  side, unseen by the sensor).

- True parameters (`perturb.perturbed_chain`): joint and motor axes tilted by the configured angles in
  directions drawn from the seed (alignment errors, eq. 2), friction and rotor inertia scaled by
  the configured relative errors, plus a ripple f_pos = A sin(P q + phi) unknown to the controller;
  a payload at the tool folded into the last link; the friction scaled over time by the drift
  (the law, for every backend, is in perturb.py's docstring).
- tau_c = M(q) qdd + c(q, qd) + g(q) from Pinocchio (crba, nonLinearEffects) built from the true
  chain; eq. (1) and the sensor together are one linear system per evaluation,
      (diag(I_m beta) + L_qdd(q) + M(q)/beta) qdd = tau + tau_jf - f - L_qd(q, qd) - (c + g)/beta,
  with L = L_qdd qdd + L_qd the IDC of eq. (2) at the true axes, tau_jf = J^T f_human.
- sgn(qd) of the true friction is tanh(qd / plant.sign_epsilon): a steep smooth sign, so that the
  ODE has a Lipschitz right-hand side and fixed-step RK4 converges (checked by step halving).
- Time stepping: the motor torque is held over each controller period T_s (zero-order hold);
  inside it `substeps` classical RK4 steps integrate (q, qd); the human force is part of the plant
  and is evaluated at every RK4 stage.
- Sensor: at a sample instant t_k the controller gets tau_c(t_k) = M qdd(t_k^-) + c + g, with
  qdd(t_k^-) the acceleration at the sampled state under the torque held over the period that
  just ended (the command computed from this reading acts only afterwards: no algebraic loop).

Two implementations of the same right-hand side:
- `accel_reference`: NumPy, literal: L_qdd, L_qd from `ReferenceModel(true chain).idc`, M and c + g
  from `pinocchio_model`; the definition the tests check against. Slow (~0.5 ms per call).
- the C kernel `plant_kernel.c` (compiled once with the host compiler, cached): the same equations with the
  IDC as the O(n) recursion of docs/explanation/model.md, section 1a; only M and c + g come from Pinocchio through
  Python per RK4 stage. A 30 s run needs ~0.5 M evaluations, hence the kernel (see
  benchmarks/bench_simulate.py for where the time goes).
"""

from __future__ import annotations

import warnings
from ctypes import byref

import numpy as np
import pinocchio as pin

from mrmgen.config import Chain
from mrmgen.dynamics.pinocchio_model import build_pinocchio, mass_matrix, nonlinear_effects
from mrmgen.errors import PlantError
from mrmgen.runtime.reference import ReferenceModel, rot_rpy
from mrmgen.runtime.simulation.human import Human
from mrmgen.runtime.simulation.perturb import friction_drift, friction_scale, perturbed_chain
from mrmgen.runtime.simulation.plant_kernel import DoubleArray, PlantStruct, kernel_library

# ----------------------------------------------------------------------------- the plant


class Plant:
    """Eq. (1) of the true chain with the simulated human, advanced one controller period at a
    time. `backend`: "c" (the kernel), "numpy" (`accel_reference`, for checks; ~100 times
    slower) or "auto" (the kernel, or numpy with a warning when no C compiler works)."""

    def __init__(
        self,
        chain: Chain,
        q0=None,
        *,
        plant=None,
        human=None,
        seed: int = 0,
        substeps: int | None = None,
        backend: str = "auto",
    ):
        n = chain.n
        self.chain, self.n = chain, n
        sim = chain.simulation
        self.true_chain, self.ripple = perturbed_chain(chain, plant, seed)
        self.drift, self.drift_time = friction_drift(plant or chain.plant)
        self.eps = float((plant or chain.plant).sign_epsilon)
        self.interaction_path = str((plant or chain.plant).interaction_path)
        self.link = self.interaction_path == "link"
        self.ref = ReferenceModel(self.true_chain, sign_epsilon=self.eps)
        self.pc = build_pinocchio(self.true_chain)  # the true axes (misaligned)
        self.q0 = np.array(sim.initial_position if q0 is None else q0, float)
        self.human = Human.from_section(human or chain.human, self.q0)
        self.ts = float(chain.controller.sample_period)
        self.substeps = int(sim.substeps if substeps is None else substeps)
        self.h = self.ts / self.substeps
        if backend == "auto":
            try:
                kernel_library()
                backend = "c"
            except Exception as exc:  # no compiler: slow but correct
                warnings.warn(
                    f"plant kernel unavailable ({str(exc).splitlines()[0]}); using the NumPy plant",
                    RuntimeWarning,
                    stacklevel=2,
                )
                backend = "numpy"
        self.backend = backend
        # state, held torque, stage state
        self.y = np.zeros(2 * n)
        self.ys = np.zeros(2 * n)
        self.tau = np.zeros(n)
        self.M, self.nle = np.zeros((n, n)), np.zeros(n)
        self.out = np.zeros(2 * n + 12)
        if backend == "c":
            self._setup_kernel()
        elif backend != "numpy":
            raise ValueError(f"backend must be c or numpy, got {backend!r}")
        self.reset()

    # ------------------------------------------------------------------ reference right-hand side
    def ripple_torque(self, q) -> np.ndarray:
        a, per, ph = self.ripple.T
        return a * np.sin(per * np.asarray(q, float) + ph)

    def true_friction(self, t, q, qd) -> np.ndarray:
        """The true friction at time t (perturb.py's docstring): eq. (4) with the true parameters
        scaled by the drift, plus the ripple f_pos."""
        scale = friction_scale(t, self.drift, self.drift_time)
        return scale * self.ref.friction(q, qd) + self.ripple_torque(q)

    def accel_reference(self, t, q, qd, tau):
        """(qdd, tau_c, f, x, xd, x_hd) by docs/explanation/model.md, section 7 (motor path) or 9 (link path), literally
        (NumPy, ReferenceModel, Pinocchio)."""
        ref = self.ref
        q, qd, tau = (np.asarray(v, float) for v in (q, qd, tau))
        A, B = ref.idc_coefficients(q)  # L = I_m (A qdd + B(qd, qd)), eq. (2)
        l_qd = ref.im * np.einsum("isk,s,k->i", B, qd, qd)  # L(q, qd, 0)
        l_qdd = ref.im[:, None] * A  # d L / d qdd
        M, nle = mass_matrix(self.pc, q), nonlinear_effects(self.pc, q, qd)
        x, J = ref.fk(q), ref.jacobian(q)
        xd = J @ qd
        x_hd = self.human.intended_point(t, ref.fk)
        f = self.human.force(x_hd, x, xd)
        fric = self.true_friction(t, q, qd)
        S = np.diag(ref.im * ref.beta) + l_qdd + M / ref.beta[:, None]
        tau_jf = J.T @ f
        # docs/explanation/model.md, section 9: the links take J^T f, the sensor sees M qdd + c + g - J^T f
        if self.link:
            qdd = np.linalg.solve(S, tau - fric - l_qd - (nle - tau_jf) / ref.beta)
            return qdd, M @ qdd + nle - tau_jf, f, x, xd, x_hd
        qdd = np.linalg.solve(S, tau + tau_jf - fric - l_qd - nle / ref.beta)  # docs/explanation/model.md, section 7
        return qdd, M @ qdd + nle, f, x, xd, x_hd

    # ------------------------------------------------------------------ kernel plumbing
    def _setup_kernel(self) -> None:
        lib = kernel_library()
        n, tc = self.n, self.true_chain
        hu = self.human
        self._par = {
            "origin": np.array([j.origin_xyz for j in tc.joints], float).ravel(),
            "rot": np.array([rot_rpy(j.origin_rpy) for j in tc.joints], float).ravel(),
            "axis": self.ref.axis_local.T.ravel().copy(),
            "motor": self.ref.motor_local.T.ravel().copy(),
            "im": self.ref.im.copy(),
            "beta": self.ref.beta.copy(),
            "fric": self.ref.fr.ravel().copy(),
            "ripple": self.ripple.ravel().copy(),
            "drift": self.drift.copy(),
            "tool": np.array(tc.tool_xyz, float),
            "human": np.column_stack([hu.q0, hu.amplitude, 2 * np.pi * hu.frequency, hu.phase]).ravel(),
        }
        self._work = np.zeros(19 * n + n * n + 12)  # plant_t.work
        s = PlantStruct()
        s.n, s.nsub, s.stage, s.h, s.t = n, self.substeps, 0, self.h, 0.0
        for k, v in self._par.items():
            setattr(s, k, v.ctypes.data_as(DoubleArray))
        s.eps, s.gh, s.ch, s.ramp = self.eps, hu.stiffness, hu.damping, hu.ramp_time
        s.drift_time = self.drift_time
        for k in ("y", "ys", "M", "nle", "tau", "out"):
            setattr(s, k, getattr(self, k).ctypes.data_as(DoubleArray))
        s.work = self._work.ctypes.data_as(DoubleArray)
        s.link = int(self.link)
        self._s, self._sref = s, byref(s)
        self._sense_c, self._stage_c = lib.plant_sense, lib.plant_stage

    def _pinocchio_at_ys(self) -> None:
        q, qd = self.ys[: self.n], self.ys[self.n :]
        self.M[...] = pin.crba(self.pc.model, self.pc.data, q)
        self.nle[...] = pin.nonLinearEffects(self.pc.model, self.pc.data, q, qd)

    # ------------------------------------------------------------------ public stepping
    def reset(self, q0=None, qd0=None) -> None:
        n = self.n
        if q0 is not None:
            self.q0 = np.array(q0, float)
        self.y[:n], self.y[n:] = self.q0, (0.0 if qd0 is None else qd0)
        self.ys[:] = self.y
        self.tau[:] = 0.0
        self.t = 0.0
        if self.backend == "c":
            self._s.stage, self._s.t = 0, 0.0
        self._pinocchio_at_ys()

    def set_state(self, q, qd) -> None:
        """Put the plant at (q, qd) at the time of the last sense() (the held torque kept)."""
        n = self.n
        self.y[:n], self.y[n:] = q, qd
        self.ys[:] = self.y
        if self.backend == "c":
            self._s.stage = 0
        self._pinocchio_at_ys()

    def sense(self, t: float) -> np.ndarray:
        """Sensor readings at the sample instant t (the current state): a view of
        [tau_c (n), qdd (n), f (3), x (3), xd (3), x_hd (3)], valid until the next call."""
        self.t = t
        if self.backend == "c":
            self._s.t = t
            if self._sense_c(self._sref):
                raise PlantError(f"plant diverged at t = {t:.4f} s")
        else:
            n = self.n
            qdd, tau_c, f, x, xd, x_hd = self.accel_reference(t, self.y[:n], self.y[n:], self.tau)
            self.out[:] = np.concatenate([tau_c, qdd, f, x, xd, x_hd])
        return self.out

    def advance(self, tau) -> None:
        """Hold `tau` over one controller period from the time of the last sense()."""
        self.tau[:] = tau
        if self.backend == "c":
            self._s.t = self.t
            stage, ref = self._stage_c, self._sref
            crba, nle_fn = pin.crba, pin.nonLinearEffects
            model, data = self.pc.model, self.pc.data
            M, nle, qs, qds = self.M, self.nle, self.ys[: self.n], self.ys[self.n :]
            for _ in range(4 * self.substeps):
                if stage(ref):
                    raise PlantError(f"plant diverged after t = {self.t:.4f} s")
                M[...] = crba(model, data, qs)
                nle[...] = nle_fn(model, data, qs, qds)
        else:
            self.y[:] = self._rk4_numpy(self.t, self.y, self.tau)
            self.ys[:] = self.y
            self._pinocchio_at_ys()

    def _rk4_numpy(self, t, y, tau):
        n, h = self.n, self.h

        def f(tt, yy):
            return np.concatenate([yy[n:], self.accel_reference(tt, yy[:n], yy[n:], tau)[0]])

        for s in range(self.substeps):
            ts = t + s * h
            k1 = f(ts, y)
            k2 = f(ts + h / 2, y + h / 2 * k1)
            k3 = f(ts + h / 2, y + h / 2 * k2)
            k4 = f(ts + h, y + h * k3)
            y = y + h / 6 * (k1 + 2 * k2 + 2 * k3 + k4)
        if not np.all(np.isfinite(y)):
            raise PlantError(f"plant diverged after t = {t:.4f} s")
        return y
