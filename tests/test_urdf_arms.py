"""Real arms and legs of example-robot-data, imported with import-urdf's defaults (motor data
estimated from the URDF's limits) and simulated with the defaults (gains chosen from the arm,
docs/design.md): each is accepted. Heavy and light, long and short reach, 3 to 7 joints
(docs/design.md lists the arms tried that are not accepted, and why)."""

from __future__ import annotations

import numpy as np
import pytest
from conftest import robot_file

from mrmgen.config import load
from mrmgen.design import design
from mrmgen.runtime.simulation.metrics import acceptance
from mrmgen.runtime.simulation.simulate import simulate
from mrmgen.urdf import import_urdf, write_config

# id: (file inside example-robot-data's robots/, base link, tip link, tool point in the tip link)
ARMS = {
    "ur3": ("ur_description/urdf/ur3_robot.urdf", "base_link", "tool0", (0.0, 0.0, 0.05)),  # 6 joints, light
    "ur5": ("ur_description/urdf/ur5_robot.urdf", "base_link", "tool0", (0.0, 0.0, 0.05)),  # 6, 0.85 m reach
    "kinova": (  # 6 joints, continuous
        "kinova_description/robots/kinova.urdf",
        "j2s6s200_link_base",
        "j2s6s200_end_effector",
        (0.0, 0.0, 0.02),
    ),
    "z1": ("z1_description/urdf/z1.urdf", "link00", "gripperStator", (0.05, 0.0, 0.0)),  # 6, short
    "so100": ("so_arm_description/urdf/so100.urdf", "base", "gripper", (0.0, -0.05, 0.0)),  # 5, tiny
    "ur10": ("ur_description/urdf/ur10_robot.urdf", "base_link", "tool0", (0.0, 0.0, 0.05)),  # 6, heavy, 1.3 m
    "panda": ("panda_description/urdf/panda.urdf", "panda_link0", "panda_hand", (0.0, 0.0, 0.1034)),  # 7
    # 7 joints; the tool import-urdf places (link7's centre of mass): 5 cm along link7's z lies on
    # joint 7's axis, which the design warns of (the intention error 0.155 of the motion in 8 s)
    "xarm7": ("xarm_description/urdf/xarm7.urdf", "link_base", "link7", None),
    "go1_leg": ("go1_description/urdf/go1.urdf", "trunk", "FL_foot", (0.0, 0.0, 0.0)),  # 3 joints, a leg
    # 7 finger joints of 13 mN m each: a fixed 2 mN m ripple (the plant's default before it
    # scaled with f_c) left its intention error at 0.169 of the motion
    "tiago_index": ("tiago_description/robots/tiago.urdf", "arm_7_link", "hand_index_flex_3_link", None),
    # 6 leg joints, the pitches carrying a third of their limits: started at zero torque, the arm
    # dropped and the jolt took the hip yaw's torque to 5.5 times what its task needs
    "romeo_leg": ("romeo_description/urdf/romeo.urdf", "base_link", "l_ankle", None),
    # 2 finger joints: the rule's gains hold it (0.096 of the motion), the search's most robust set
    # (the impedance 8 times slower, the intention rate a quarter) did not (0.35)
    "g1_index": (
        "g1_description/urdf/g1_29dof_with_hand_rev_1_0.urdf",
        "left_wrist_yaw_link",
        "left_hand_index_1_link",
        None,
    ),
}
# s: the 2 s motion ramp, then the criteria's windows (from T/3 and the last fifth). The UR10's
# slowed impedance (docs/design.md) needs the paper's 30 s: its intention error is 0.127 of
# the motion over 8 s, 0.075 over 30 s.
DURATION = {"ur10": 30.0, "tiago_index": 30.0, "g1_index": 30.0}


@pytest.mark.slow
@pytest.mark.parametrize("arm", sorted(ARMS))
def test_an_imported_arm_is_accepted_by_default(arm, tmp_path):
    rel, base, tip, tool = ARMS[arm]
    path = write_config(import_urdf(robot_file(rel), base, tip, tool_xyz=tool), tmp_path / f"{arm}.toml")
    d = design(load(path))
    assert d.feasible and d.stable, d.refusal()
    m = simulate(d.designed, controller="c", duration=DURATION.get(arm, 8.0), progress=False, figures=False)
    verdict = acceptance(m)
    assert verdict["passed"], (arm, verdict["verdict"], {k: m[k] for k in ("intention_error_ratio", "force_ratio_end")})


@pytest.mark.slow
def test_the_stiff_plants_rk4_steps_agree_with_an_implicit_integrator(tmp_path):
    """The step count of the test below checked against SciPy's Radau (implicit, adaptive, nobody
    here wrote it) on the same right-hand side: the hextilt's last joint started at 5 mrad/s inside
    the friction's smooth sign, its holding torque held for 10 ms. The run's RK4 steps follow
    Radau; the 5 steps counted without the friction's slope do not."""
    from scipy.integrate import solve_ivp

    from mrmgen.design import ensure_designed
    from mrmgen.runtime.simulation.plant import Plant
    from mrmgen.runtime.simulation.start import holding_torque
    from mrmgen.runtime.simulation.stiffness import run_substeps

    urdf = robot_file("hextilt_description/urdf/hextilt_flying_arm_5.urdf")
    path = write_config(import_urdf(urdf, "hextilt__base_link", "flying_arm_5__link_5"), tmp_path / "hx.toml")
    chain = ensure_designed(load(path))
    n, q0 = chain.n, np.array(chain.simulation.initial_position, float)
    qd0 = np.zeros(n)
    qd0[-1] = 0.005
    duration = 0.01

    def rk4(substeps: int) -> np.ndarray:
        pl = Plant(chain, q0, seed=0, substeps=substeps)
        tau = holding_torque(pl)
        pl.set_state(q0, qd0)
        for k in range(int(round(duration / pl.ts))):
            pl.sense(k * pl.ts)
            pl.advance(tau)
        return pl.y.copy()

    ref_plant = Plant(chain, q0, seed=0, substeps=1, backend="numpy")
    tau = holding_torque(ref_plant)

    def rhs(t, y):
        return np.concatenate([y[n:], ref_plant.accel_reference(t, y[:n], y[n:], tau)[0]])

    radau = solve_ivp(rhs, (0.0, duration), np.concatenate([q0, qd0]), method="Radau", rtol=1e-9, atol=1e-12).y[:, -1]
    steps = run_substeps(chain)
    assert steps > 500
    assert np.max(np.abs(rk4(steps) - radau)) < 1e-6
    assert np.max(np.abs(rk4(5) - radau)) > 0.1  # the joint speed: RK4 at 5 steps is unstable here


@pytest.mark.slow
def test_a_stiff_plant_gets_the_rk4_steps_it_needs(tmp_path):
    """The hextilt's flying arm: its last link (22 g, 1e-5 kg m^2 about its axis) on a rotor sized
    to it, under the true friction's smooth sign (slope (f_c + f_s) / eps at qd = 0), has a mode of
    1.2e6 / s, beyond RK4's reach at T_s / 4. The default step is raised to what that mode needs
    (581 per period): the run has no status error and the last joint, which neither gravity nor the
    human moves (the tool on its axis), stays where it started. Counted without the friction's
    slope the step was 5 per period, and RK4 drove that joint from 0.5 to -1.57 rad in a second.
    4 steps written in the file are kept, the integrator's instability shows (the joint speed
    beyond its bound from the second period) and the run warns naming simulation.substeps."""
    from mrmgen.config import with_overrides
    from mrmgen.runtime.simulation.metrics import metrics
    from mrmgen.runtime.simulation.simulate import run

    urdf = robot_file("hextilt_description/urdf/hextilt_flying_arm_5.urdf")
    path = write_config(import_urdf(urdf, "hextilt__base_link", "flying_arm_5__link_5"), tmp_path / "hx.toml")
    chain = load(path)
    tr = run(chain, controller="c", duration=3.0, seed=0)
    m = metrics(tr)
    assert m["substeps"] == m["substeps_needed"] >= 500 and m["status_errors"] == 0, m["substeps"]
    assert not any("simulation.substeps" in w for w in m["warnings"])
    drift = float(np.max(np.abs(tr.q[:, -1] - tr.q[0, -1])))
    assert drift < 0.05, drift
    m = metrics(run(with_overrides(chain, {"simulation": {"substeps": 4}}), controller="c", duration=3.0, seed=0))
    assert m["substeps"] == 4 and m["status_errors"] > 1000
    assert any("simulation.substeps = 4 is below the" in w for w in m["warnings"]), m["warnings"]
