"""The compiled plant: docs/explanation/model.md, section 7 (path "motor") and 9 (path "link") of the TRUE chain in
compiled code, one call per controller period, or the whole closed loop in one call.

`compiled_plant.c` is compiled once per source version and joint count (CPLANT_NJ: loops of
constant trip count) and reads every parameter of the chain at run time, so one binary serves
every chain of that joint count and every seed (the true axes, the rotor inertias, friction,
and the link inertias, payload included, all come from `perturb.perturbed_chain`):
- the kinematics of the true axes in z-frames (`z_frames`), the tool point and Jacobian;
- M(q) and c + g of the true chain by O(n) recursions in the base frame (docs/campaigns.md, "The
  compiled plant"): Newton-Euler with qdd = 0 for c + g and the composite-rigid-body algorithm for M,
  written for this plant alone (the controller's model in derive/ and the reference plant's
  Pinocchio share none of it; tests/test_compiled_plant.py checks both against Pinocchio);
- the IDC of eq. (2), true friction with the ripple, the human at every RK4 stage, the linear system
      link:  (diag(I_m beta) + L_qdd + M/beta) qdd = tau - f - L_qd - (c + g - J^T f)/beta,
             sensor tau_s = M qdd + c + g - J^T f
      motor: (diag(I_m beta) + L_qdd + M/beta) qdd = tau + J^T f - f - L_qd - (c + g)/beta,
             sensor tau_c = M qdd + c + g
  classical RK4 with the torque held over the period, and `cplant_loop`: the generated C
  controller (double precision) and the plant in one compiled loop, the log handed back as arrays.
The NumPy definition it is checked against is `Plant.accel_reference` (plant.py).
"""

from __future__ import annotations

import ctypes
import math
from pathlib import Path
from typing import Any

import numpy as np

from mrmgen.config import Chain
from mrmgen.errors import PlantError
from mrmgen.runtime.reference import ReferenceModel, rot_rpy
from mrmgen.runtime.simulation.human import Human
from mrmgen.runtime.simulation.perturb import friction_drift, perturbed_chain

SOURCE = Path(__file__).with_name("compiled_plant.c")

_D = ctypes.POINTER(ctypes.c_double)
_I = ctypes.POINTER(ctypes.c_int)


class _CPlant(ctypes.Structure):
    """cplant_t of plant_layout.h"""

    _fields_ = [
        ("n", ctypes.c_int),
        ("nsub", ctypes.c_int),
        ("link", ctypes.c_int),
        ("h", ctypes.c_double),
        ("origin", _D),
        ("rot", _D),
        ("axis", _D),
        ("motor", _D),
        ("im", _D),
        ("beta", _D),
        ("fric", _D),
        ("ripple", _D),
        ("tool", _D),
        ("eps", ctypes.c_double),
        ("gh", ctypes.c_double),
        ("ch", ctypes.c_double),
        ("ramp", ctypes.c_double),
        ("human", _D),
        ("body", _D),
        ("gravity", _D),
        ("y", _D),
        ("work", _D),
        ("xhd_t", ctypes.c_double),
        ("xhd_last", ctypes.c_double * 3),
        ("xhd_valid", ctypes.c_int),
        ("drift", _D),
        ("drift_time", ctypes.c_double),
    ]


class _CCtrl(ctypes.Structure):
    """cctrl_t of plant_layout.h"""

    _fields_ = [
        ("state", ctypes.c_void_p),
        ("step", ctypes.c_void_p),
        ("desired", ctypes.c_void_p),
        ("internals", ctypes.c_void_p),
        ("weights", ctypes.c_void_p),
        ("w1", _D),
    ]


_LOG_KEYS = ("q", "qd", "q_d", "tau", "tau_c", "force", "x", "x_hd", "x_hat", "z", "w2")


class _CLog(ctypes.Structure):
    """clog_t of plant_layout.h"""

    _fields_ = [(k, _D) for k in _LOG_KEYS] + [("status", _I)]


_KERNELS: dict[int, ctypes.CDLL] = {}  # by joint count


def kernel_library(n: int) -> ctypes.CDLL:
    """`compiled_plant.c` for n joints (CPLANT_NJ: loops of constant trip count), at -O3, which
    runs the 2-joint loop in 13 % fewer instructions than -O2 without CPLANT_NJ (callgrind)."""
    if n not in _KERNELS:
        from mrmgen.runtime.build import cached_shared_library, load_shared
        from mrmgen.runtime.simulation.plant_layout import with_layout

        source = f"#define CPLANT_NJ {int(n)}\n" + with_layout(SOURCE.read_text())
        lib = load_shared(cached_shared_library("mrmgen_cplant", source, opt="-O3"))
        for name in ("cplant_sense", "cplant_period", "cplant_loop", "cplant_work_doubles"):
            getattr(lib, name).restype = ctypes.c_int
        lib.cplant_work_doubles.argtypes = [ctypes.c_int]
        lib.cplant_rigid.restype = None
        lib.cplant_rigid.argtypes = [ctypes.c_void_p, _D, _D, _D, _D]
        lib.cplant_sense.argtypes = [ctypes.c_void_p, ctypes.c_double, _D, _D]
        lib.cplant_period.argtypes = [ctypes.c_void_p, ctypes.c_double, _D]
        lib.cplant_loop.argtypes = [ctypes.c_void_p, ctypes.c_void_p, ctypes.c_int, ctypes.c_int, ctypes.c_double]
        lib.cplant_loop.argtypes += [ctypes.c_int]
        lib.cplant_loop.argtypes += [_D] * 4 + [ctypes.c_void_p]
        _KERNELS[n] = lib
    return _KERNELS[n]


# ----------------------------------------------------------------------------- the plant


def _z_to(a: np.ndarray) -> np.ndarray:
    """A rotation taking e_z to the unit vector a (about e_z x a; a half turn about x for -e_z)."""
    c = float(a[2])
    if c > 1.0 - 1e-12:
        return np.eye(3)
    if c < -1.0 + 1e-12:
        return np.diag([1.0, -1.0, -1.0])
    v = np.array([-a[1], a[0], 0.0])  # e_z x a
    vx = np.array([[0.0, -v[2], v[1]], [v[2], 0.0, -v[0]], [-v[1], v[0], 0.0]])
    return np.eye(3) + vx + vx @ vx / (1.0 + c)


def z_frames(chain: Chain, axes: np.ndarray, motors: np.ndarray) -> dict[str, np.ndarray]:
    """The kernel's constants of `chain` with unit joint and motor axes (3 x n, joint frames): with
    A_k taking z to axis k, joint origins r_k = A_(k-1)^T origin_k, rotations
    K_k = A_(k-1)^T rot_k A_k, motor axes A_(k-1)^T rot_k motor_k, the tool A_(n-1)^T tool, so that
    a joint costs the kernel one product with K_k and a turn about z; and each link's mass, centre
    of mass A_k^T com and inertia A_k^T I A_k about it (xx yy zz xy xz yz), as z-frame k sees
    them (the link's own frame is z-frame k turned back by A_k^T)."""
    prev = np.eye(3)
    r, K, m, body = [], [], [], []
    for k, j in enumerate(chain.joints):
        rot, A = rot_rpy(j.origin_rpy), _z_to(axes[:, k])
        r.append(prev.T @ np.asarray(j.origin_xyz, float))
        K.append(prev.T @ rot @ A)
        m.append(prev.T @ rot @ motors[:, k])
        ixx, iyy, izz, ixy, ixz, iyz = j.link.inertia
        inertia = A.T @ np.array([[ixx, ixy, ixz], [ixy, iyy, iyz], [ixz, iyz, izz]], float) @ A
        com = A.T @ np.asarray(j.link.com, float)
        body.append([j.link.mass, *com, *np.diag(inertia), inertia[0, 1], inertia[0, 2], inertia[1, 2]])
        prev = A
    tool = prev.T @ np.asarray(chain.tool_xyz, float)
    return {"origin": np.ravel(r), "rot": np.ravel(K), "motor": np.ravel(m), "tool": tool, "body": np.ravel(body)}


class CompiledPlant:
    """The plant of docs/explanation/model.md, sections 7 and 9 in compiled code, with the interface of `plant.Plant`
    (`sense(t)`, `advance(tau)`, `y`, `human`, `ref`, `substeps`, `h`) plus `loop(...)`."""

    def __init__(self, chain: Chain, q0=None, *, plant=None, human=None, seed: int = 0, substeps: int | None = None):
        n = chain.n
        self.chain, self.n = chain, n
        sim = chain.simulation
        sec = plant if plant is not None else chain.plant
        self.true_chain, self.ripple = perturbed_chain(chain, sec, seed)
        self.drift, self.drift_time = friction_drift(sec)
        self.interaction_path = str(getattr(sec, "interaction_path", "link"))
        self.eps = float(sec.sign_epsilon)
        self.ref = ReferenceModel(self.true_chain, sign_epsilon=self.eps)
        self.q0 = np.array(sim.initial_position if q0 is None else q0, float)
        self.human = Human.from_section(human or chain.human, self.q0)
        self.ts = float(chain.controller.sample_period)
        self.substeps = int(sim.substeps if substeps is None else substeps)
        self.h = self.ts / self.substeps
        self._lib = kernel_library(n)
        tc, hu = self.true_chain, self.human
        self._par = {
            **z_frames(tc, self.ref.axis_local, self.ref.motor_local),
            "axis": self.ref.axis_local.T.ravel().copy(),
            "im": self.ref.im.copy(),
            "beta": self.ref.beta.copy(),
            "fric": self.ref.fr.ravel().copy(),
            "ripple": self.ripple.ravel().copy(),
            "human": np.column_stack([hu.q0, hu.amplitude, 2 * np.pi * hu.frequency, hu.phase]).ravel(),
            "gravity": np.array(tc.gravity, float),
            "drift": self.drift.copy(),
        }
        self.y = np.zeros(2 * n)
        self.tau = np.zeros(n)
        self.out = np.zeros(2 * n + 12)
        self._work = np.zeros(self._lib.cplant_work_doubles(n))
        s = _CPlant()
        s.n, s.nsub, s.link, s.h = n, self.substeps, int(self.interaction_path == "link"), self.h
        for k, v in self._par.items():
            setattr(s, k, v.ctypes.data_as(_D))
        s.eps, s.gh, s.ch, s.ramp = self.eps, hu.stiffness, hu.damping, hu.ramp_time
        s.drift_time = self.drift_time
        s.y, s.work = self.y.ctypes.data_as(_D), self._work.ctypes.data_as(_D)
        self._s = s
        self._sref = ctypes.byref(s)
        self._tau_p, self._out_p = self.tau.ctypes.data_as(_D), self.out.ctypes.data_as(_D)
        self.reset()

    def rigid(self, q, qd) -> tuple[np.ndarray, np.ndarray]:
        """(M(q), c(q, qd) + g(q)) of the true chain, as the kernel computes them."""
        n = self.n
        q, qd = (np.ascontiguousarray(v, float) for v in (q, qd))
        M, nle = np.zeros((n, n)), np.zeros(n)
        self._lib.cplant_rigid(self._sref, *(v.ctypes.data_as(_D) for v in (q, qd, M, nle)))
        return M, nle

    def reset(self, q0=None, qd0=None) -> None:
        n = self.n
        if q0 is not None:
            self.q0 = np.array(q0, float)
        self.y[:n], self.y[n:] = self.q0, (0.0 if qd0 is None else qd0)
        self.tau[:] = 0.0
        self.t = 0.0

    def sense(self, t: float) -> np.ndarray:
        """[tau_s (n), qdd (n), f, x, xd, x_hd (3 each)] at t and the current state (a view)."""
        self.t = t
        if self._lib.cplant_sense(self._sref, t, self._tau_p, self._out_p):
            raise PlantError(f"plant diverged at t = {t:.4f} s")
        return self.out

    def advance(self, tau) -> None:
        """Hold `tau` over one controller period from the time of the last sense()."""
        self.tau[:] = tau
        if self._lib.cplant_period(self._sref, self.t, self._tau_p):
            raise PlantError(f"plant diverged after t = {self.t:.4f} s")

    def advance_for(self, duration: float, tau) -> None:
        """Hold `tau` for `duration` s (up to a period) from the time of the last sense() or
        advance_for(), in RK4 steps of equal length no longer than the period's: for torques that
        change within a period (the module layout's bus loop)."""
        self.tau[:] = tau
        steps = max(1, math.ceil(duration / self.h - 1e-9))
        s = self._s
        s.nsub, s.h = steps, duration / steps
        try:
            failed = self._lib.cplant_period(self._sref, self.t, self._tau_p)
        finally:
            s.nsub, s.h = self.substeps, self.h
        if failed:
            raise PlantError(f"plant diverged after t = {self.t:.4f} s")
        self.t += duration

    def loop(self, ctrl, N: int, noise: np.ndarray, weight_every: int = 10, progress=None) -> dict:
        """The closed loop with a double-precision CController `ctrl` for N periods, in one
        compiled call (or, with `progress(k)`, in 100 calls with the callback between them);
        returns the logged arrays (N rows each; w2 every `weight_every`)."""
        n = self.n
        wn = (N + weight_every - 1) // weight_every
        logs: dict[str, Any] = {
            k: np.zeros((N, 3 if k in ("force", "x", "x_hd", "x_hat") else n)) for k in _LOG_KEYS[:-1]
        }
        has_w2 = ctrl._weights is not None
        logs["w2"] = np.zeros((wn if has_w2 else 0, n, 25))
        logs["status"] = np.zeros(N, np.intc)
        cl = _CLog(**{k: v.ctypes.data_as(_D) for k, v in logs.items() if k != "status"})
        cl.status = logs["status"].ctypes.data_as(_I)
        c = _CCtrl()
        c.state = ctrl._sp.value
        addr = lambda f: ctypes.cast(f, ctypes.c_void_p).value if f is not None else None  # noqa: E731
        c.step, c.desired = addr(ctrl._step), addr(ctrl._desired)
        c.internals, c.weights = addr(ctrl._internals), addr(ctrl._weights) if has_w2 else None
        w1 = np.zeros(3 * max(1, ctrl.rules1))
        c.w1 = w1.ctypes.data_as(_D)
        noise = np.ascontiguousarray(noise, float)
        assert noise.shape == (N, 3 * n + 3)
        meas = np.zeros(3 * n + 3)  # the held torque self.tau starts as reset() or start.hold_at_rest left it
        bounds = np.linspace(0, N, 101 if progress else 2).round().astype(int)
        args = (weight_every, noise.ctypes.data_as(_D), self._tau_p, self._out_p, meas.ctypes.data_as(_D))
        for k0, k1 in zip(bounds[:-1], bounds[1:]):
            k = self._lib.cplant_loop(self._sref, ctypes.byref(c), int(k0), int(k1), self.ts, *args, ctypes.byref(cl))
            if k >= 0:
                raise PlantError(f"plant diverged at t = {k * self.ts:.4f} s")
            if progress:
                progress(int(k1))
        logs["has_z"] = ctrl._internals is not None
        return logs
