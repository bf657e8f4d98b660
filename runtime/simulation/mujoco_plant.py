"""The true plant in MuJoCo (`[plant] engine = "mujoco"`, docs/mujoco.md): the same eq. (1) as
plant.py (docs/explanation/model.md, sections 7 and 9), with the rigid-body dynamics, the
integrator and contact MuJoCo's.

- The model: `mrmgen.mjcf.chain_mjcf` of the TRUE chain (`perturb.perturbed_chain`: misaligned
  joint and motor axes, friction and rotor-inertia errors, anything perturb folds into the links),
  with the rotor's reflected inertia I_m beta^2 as armature, one motor per joint (gear beta, its
  control the motor-side torque tau), no MJCF friction (eq. (4) is applied as below), a mocap body
  `human` at the human's intended point, and with `[scene] contact = "plane"` the plane and the
  tool tip sphere that touches it. opt.integrator RK4, opt.timestep T_s / substeps.
- What MJCF has no word for is a passive force from a C callback (mjcb_passive,
  `mujoco_plant.c`), so MuJoCo evaluates it at each of its RK4 stages as the mrmgen plant
  evaluates its right-hand side: the friction of eq. (4) with the true parameters and the
  ripple, times beta (link side); the IDC of eq. (2)-(3), L_i = I_m,i h_m,i . omegadot_(i-1),
  times beta, from MuJoCo's own kinematics; and the human f = G_H (x_Hd(t) - x) - C_H xd at the
  tool site, as J^T f (link path) or beta J^T f (motor path, the paper's eq. (1)). A force
  computed once per substep and held in qfrc_applied would make the friction, whose tanh(qd /
  sign_epsilon) is steep, a forward-Euler term inside the RK4 step.
- The IDC needs the accelerations it is part of (an algebraic loop): the callback solves
  (M + armature + K) x = F for MuJoCo's smooth force F (mj_rne, mj_fullM) and adds -K x, so that
  MuJoCo's qacc is x, eq. (1) exactly; with contact or a joint limit active, the constraint
  force in F is the one of the evaluation before.
- Sensors at t_k (as plant.py: the torque held over the period that just ended): the joint torque
  sensor reads what reaches the link through the gear, tau_s = (motor torque and rotor forces
  through the gear) - armature qacc, which is M qdd + c + g - J^T f on the link path
  (docs/explanation/model.md, section 9; minus the contact forces on the links where there is contact) and M qdd + c + g
  on the motor path; the force sensor reads the human's force f (not a contact force on the tool tip).

The callback is process-wide (MuJoCo has one mjcb_passive); it acts on models whose
mjData.userdata carries its mark and leaves others alone.
"""

from __future__ import annotations

import ctypes
from pathlib import Path

import numpy as np

from mrmgen.config import Chain
from mrmgen.errors import PlantError, SimulationInputError
from mrmgen.mjcf import TOOL_GEOM, TOOL_SITE, chain_mjcf, scene_plane
from mrmgen.runtime.reference import ReferenceModel, rot_rpy
from mrmgen.runtime.simulation.human import Human
from mrmgen.runtime.simulation.perturb import friction_drift, perturbed_chain

SOURCE = Path(__file__).with_name("mujoco_plant.c")
MAGIC = 1297566319.0  # MJP_MAGIC of mujoco_plant.c
HEADER = ("magic", "n", "link", "eps", "gh", "ch", "ramp", "site", "drift_time")
# the blocks after the header, in mujoco_plant.c's order, with their sizes in n
BLOCKS = (
    *((k, 1) for k in ("beta", "im", "fb", "fc", "fs", "ft", "ra", "rp", "rph", "hq0", "hamp", "hw", "hph", "drift")),
    *((k, 3) for k in ("hmb", "orig", "axis")),
    ("rot", 9),
    *((k, 0) for k in ("tool", "f", "xhd", "x", "xd")),  # 0: three values whatever n
    *((k, 1) for k in ("motor", "L", "fric", "qacc")),
)


def layout(n: int) -> tuple[dict[str, slice], int]:
    """Where each parameter and output of the callback lives in mjData.userdata, and its size."""
    at, out = len(HEADER), {}
    for name, per in BLOCKS:
        size = per * n if per else 3
        out[name] = slice(at, at + size)
        at += size
    return out, at


_LIB: list = []


def callback_library() -> ctypes.CDLL:
    """mujoco_plant.c compiled (cached by its text and MuJoCo's version, as the plant kernels are),
    given MuJoCo's mj_fullM and mj_rne, its layout checked against `layout`."""
    if not _LIB:
        import hashlib

        import mujoco

        from mrmgen.runtime.build import compile_shared, host_compiler, load_shared
        from mrmgen.runtime.cache import cached_file
        from mrmgen.toolchain import strict

        include = Path(mujoco.__file__).parent / "include"
        source = SOURCE.read_text()
        key = f"mrmgen_mjplant\n{mujoco.__version__}\n{include}\n{host_compiler()}\n{source}"

        def build(out: Path) -> None:
            src = out.parent / SOURCE.name
            src.write_text(source)
            flags = ["-O2", *strict("double"), "-isystem", str(include)]  # MuJoCo's headers: not ours to warn about
            compile_shared(out.parent, out, cc=host_compiler(), cflags=flags, sources=[src])

        lib = load_shared(cached_file(hashlib.sha256(key.encode()).hexdigest()[:32], "libmrmgen_mjplant.so", build))
        core = ctypes.CDLL(str(_mujoco_library()))
        lib.mjp_setup.argtypes = [ctypes.c_void_p, ctypes.c_void_p]
        addr = [ctypes.cast(getattr(core, f), ctypes.c_void_p).value for f in ("mj_fullM", "mj_rne")]
        lib.mjp_setup(*addr)
        for n in (1, 7):
            offsets = (ctypes.c_int * 64)()
            nb = lib.mjp_layout(n, offsets)
            ours, size = layout(n)
            if nb != len(BLOCKS) or [offsets[b] for b in range(nb + 1)] != [s.start for s in ours.values()] + [size]:
                raise AssertionError("mujoco_plant.c and mujoco_plant.layout disagree")
        _LIB.append(lib)
    return _LIB[0]


def _mujoco_library() -> Path:
    import mujoco

    found = sorted(Path(mujoco.__file__).parent.glob("libmujoco.so*"))
    if not found:
        raise PlantError(f"MuJoCo's library is not beside {mujoco.__file__}")
    return found[0]


class MujocoPlant:
    """Eq. (1) of the true chain with the simulated human in MuJoCo, with the interface of
    `plant.Plant` (`sense(t)`, `advance(tau)`, `reset`, `y`, `human`, `ref`, `substeps`, `h`)."""

    engine = "mujoco"

    def __init__(self, chain: Chain, q0=None, *, plant=None, human=None, seed: int = 0, substeps: int | None = None):
        import mujoco

        n = chain.n
        self.chain, self.n = chain, n
        sim = chain.simulation
        sec = plant if plant is not None else chain.plant
        self.true_chain, self.ripple = perturbed_chain(chain, sec, seed)
        self.interaction_path = str(sec.interaction_path)
        self.eps = float(sec.sign_epsilon)
        self.ref = ReferenceModel(self.true_chain, sign_epsilon=self.eps)
        self.q0 = np.array(sim.initial_position if q0 is None else q0, float)
        self.human = Human.from_section(human or chain.human, self.q0)
        self.ts = float(chain.controller.sample_period)
        self.substeps = int(sim.substeps if substeps is None else substeps)
        self.h = self.ts / self.substeps
        self.plane = scene_plane(chain, self.h)
        self.lay, size = layout(n)
        self.xml = chain_mjcf(
            self.true_chain,
            timestep=self.h,
            friction=False,
            torque_limits=False,
            human=True,
            plane=self.plane,
            nuserdata=size,
            note=f"the true plant of {chain.name}, seed {seed}, for mrmgen's MuJoCo engine",
        )
        try:
            self.model = mujoco.MjModel.from_xml_string(self.xml)
        except ValueError as exc:  # e.g. a link inertia MuJoCo refuses (the triangle inequality)
            raise SimulationInputError(f"{chain.source}: MuJoCo refuses the chain: {exc}") from None
        self.data = mujoco.MjData(self.model)
        self._mj = mujoco
        self._lib = callback_library()
        self.site = mujoco.mj_name2id(self.model, mujoco.mjtObj.mjOBJ_SITE, TOOL_SITE)
        self._tip = mujoco.mj_name2id(self.model, mujoco.mjtObj.mjOBJ_GEOM, TOOL_GEOM)
        self.armature = self.model.dof_armature.copy()
        lay = self.lay
        self._motor = np.arange(lay["motor"].start, lay["motor"].stop)
        self._readings = np.concatenate([np.arange(lay[k].start, lay[k].stop) for k in ("f", "x", "xd", "xhd")])
        self._callback, self._install = self._lib.mjp_passive, mujoco.set_mjcb_passive
        self._forward, self._step = mujoco.mj_forward, mujoco.mj_step
        self._userdata = self._parameters(size)
        self.y = np.zeros(2 * n)
        self.tau = np.zeros(n)
        self.out = np.zeros(2 * n + 12)
        self.t = 0.0
        self.reset()

    def _parameters(self, size: int) -> np.ndarray:
        """mjData.userdata: the callback's mark, the true parameters and the human's."""
        u, lay, ref, hu, tc = np.zeros(size), self.lay, self.ref, self.human, self.true_chain
        link = float(self.interaction_path == "link")
        drift, drift_time = friction_drift(self.chain.plant)  # the true friction's drift (perturb.py)
        header = (MAGIC, self.n, link, self.eps, hu.stiffness, hu.damping, hu.ramp_time, self.site, drift_time)
        u[: len(HEADER)] = header
        fb, fc, fs, ft = ref.fr.T
        ra, rp, rph = self.ripple.T
        per_joint = {
            "beta": ref.beta, "im": ref.im, "fb": fb, "fc": fc, "fs": fs, "ft": ft, "ra": ra, "rp": rp, "rph": rph,
            "hq0": hu.q0, "hamp": hu.amplitude, "hw": 2 * np.pi * hu.frequency, "hph": hu.phase, "drift": drift,
        }  # fmt: skip
        for k, v in per_joint.items():
            u[lay[k]] = v
        rots = [rot_rpy(j.origin_rpy) for j in tc.joints]
        u[lay["hmb"]] = np.concatenate([r @ ref.motor_local[:, k] for k, r in enumerate(rots)])  # parent link frame
        u[lay["orig"]] = np.ravel([j.origin_xyz for j in tc.joints])
        u[lay["axis"]] = ref.axis_local.T.ravel()
        u[lay["rot"]] = np.ravel(rots)
        u[lay["tool"]] = ref.tool
        return u

    def reset(self, q0=None, qd0=None) -> None:
        mj, d, n = self._mj, self.data, self.n
        if q0 is not None:
            self.q0 = np.array(q0, float)
        mj.mj_resetData(self.model, d)
        d.userdata[:] = self._userdata
        d.qpos[:], d.qvel[:] = self.q0, (0.0 if qd0 is None else qd0)
        self.y[:n], self.y[n:] = d.qpos, d.qvel
        self.tau[:] = 0.0
        self.t = 0.0
        self._install(self._callback)
        mj.mj_forward(self.model, d)  # puts the mocap body at x_Hd(0)
        d.mocap_pos[0] = d.userdata[self.lay["xhd"]]

    def sense(self, t: float) -> np.ndarray:
        """[tau_s (n), qdd (n), f, x, xd, x_hd (3 each)] at t and the current state (a view)."""
        d, n = self.data, self.n
        self.t = t
        d.time = t
        self._install(self._callback)  # the process's one mjcb_passive: ours again, if another took it
        d.ctrl[:] = self.tau  # the torque held over the period that just ended (start.py sets it at t = 0)
        self._forward(self.model, d)
        u, out, qacc = d.userdata, self.out, d.qacc
        out[:n] = u[self._motor] - self.armature * qacc
        out[n : 2 * n] = qacc
        out[2 * n :] = u[self._readings]
        if not np.all(np.isfinite(out)):
            raise PlantError(f"plant diverged at t = {t:.4f} s (MuJoCo)")
        return out

    def advance(self, tau) -> None:
        """Hold `tau` over one controller period from the time of the last sense()."""
        d, n = self.data, self.n
        self.tau[:] = tau
        d.ctrl[:] = self.tau
        d.time = self.t
        self._step(self.model, d, self.substeps)
        y = self.y
        y[:n], y[n:] = d.qpos, d.qvel
        # MuJoCo resets the state on a bad acceleration (mj_checkAcc) and goes on: its clock shows it
        if not (abs(d.time - self.t - self.ts) < 0.5 * self.h and np.all(np.isfinite(y))):
            raise PlantError(f"plant diverged after t = {self.t:.4f} s (MuJoCo)")

    def contact_force(self) -> np.ndarray:
        """The plane's force on the tool tip (base frame, N) at the last evaluation: zero without contact."""
        mj, m, d = self._mj, self.model, self.data
        total, local = np.zeros(3), np.zeros(6)
        for i in range(d.ncon):
            c = d.contact[i]
            mj.mj_contactForce(m, d, i, local)
            f = c.frame.reshape(3, 3).T @ local[:3]  # on geom2 (the contact normal points from geom1 to geom2)
            total += f if c.geom2 == self._tip else -f
        return total
