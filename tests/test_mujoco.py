"""MuJoCo as the plant (docs/mujoco.md): the chain as MJCF checked against Pinocchio, the MuJoCo
engine's right-hand side and sensors against mrmgen's reference plant and Pinocchio, the two
engines' runs against each other, contact, and export-mjcf's command line."""

from __future__ import annotations

import shutil
import subprocess
import sys
import tomllib

import mujoco
import numpy as np
import pytest
from conftest import EXAMPLE, ROOT, repo_env, robot_file, run_cli
from test_urdf_arms import ARMS

from mrmgen import api
from mrmgen.config import ConfigError, from_dict, load, with_overrides
from mrmgen.dynamics.pinocchio_model import build_pinocchio, jacobian, mass_matrix, nonlinear_effects, rnea
from mrmgen.errors import SimulationInputError
from mrmgen.mjcf import chain_mjcf
from mrmgen.runtime.simulation.mujoco_plant import MujocoPlant, callback_library
from mrmgen.runtime.simulation.passive import PassiveController
from mrmgen.runtime.simulation.perturb import perturbed_chain
from mrmgen.runtime.simulation.plant import Plant
from mrmgen.runtime.simulation.simulate import run, simulate
from mrmgen.runtime.testdata.chains import random_chain
from mrmgen.urdf import import_urdf

pytestmark = pytest.mark.skipif(shutil.which("gcc") is None, reason="needs gcc")

WALL = ROOT / "examples" / "paper_2dof_wall.toml"
ROUNDING = 1e-12  # relative: what MuJoCo and Pinocchio, both in double, agree to (measured 7e-15)


def _relative(a, b) -> float:
    return float(np.max(np.abs(np.asarray(a) - b)) / max(np.max(np.abs(b)), 1e-300))


def _rigid_body_gaps(chain, postures: int = 8, seed: int = 0) -> list[float]:
    """The worst relative gaps of MuJoCo's M (armature subtracted), bias force and tool-site
    Jacobian from Pinocchio's at random postures and rates."""
    m = mujoco.MjModel.from_xml_string(chain_mjcf(chain, friction=False))
    d, pc, n = mujoco.MjData(m), build_pinocchio(chain), chain.n
    rng, worst = np.random.default_rng(seed), [0.0, 0.0, 0.0]
    for _ in range(postures):
        q, qd = rng.uniform(-np.pi, np.pi, n), rng.normal(size=n)
        d.qpos[:], d.qvel[:] = q, qd
        mujoco.mj_forward(m, d)
        M, J = np.zeros((n, n)), np.zeros((3, n))
        mujoco.mj_fullM(m, d, M)
        mujoco.mj_jacSite(m, d, J, None, mujoco.mj_name2id(m, mujoco.mjtObj.mjOBJ_SITE, "tool"))
        gaps = (
            _relative(M - np.diag(m.dof_armature), mass_matrix(pc, q)),
            _relative(d.qfrc_bias, nonlinear_effects(pc, q, qd)),
            _relative(J, jacobian(pc, q)),
        )
        worst = [max(w, g) for w, g in zip(worst, gaps)]
    return worst


# ----------------------------------------------------------------------------- the MJCF


@pytest.mark.parametrize("n, seed", [(1, 0), (2, 1), (3, 2), (5, 3), (7, 4), (7, 5)])
def test_mjcf_rigid_body_terms_are_pinocchios_for_random_chains(n, seed):
    worst = _rigid_body_gaps(random_chain(n, seed), seed=seed)
    assert max(worst) < ROUNDING, worst


@pytest.mark.parametrize("arm", sorted(ARMS))
def test_mjcf_rigid_body_terms_are_pinocchios_for_real_arms(arm):
    rel, base, tip, tool = ARMS[arm]
    chain = from_dict(tomllib.loads(import_urdf(robot_file(rel), base, tip, tool_xyz=tool)))
    worst = _rigid_body_gaps(chain)
    assert max(worst) < ROUNDING, (arm, worst)


def test_mjcf_carries_the_rotor_friction_ranges_and_motors(tmp_path):
    """armature I_m beta^2, damping beta f_b, frictionloss beta f_c (link side), the position
    limits as joint ranges where configured, a motor of gear beta per joint; loaded from the file."""
    data = tomllib.loads(EXAMPLE.read_text())
    data["controller"] = {"position_lower": [-1.0, -2.0], "position_upper": [1.5, 1e12]}
    chain = from_dict(data, source="robot.toml")
    path = tmp_path / "robot.xml"
    path.write_text(chain_mjcf(chain))
    m = mujoco.MjModel.from_xml_path(str(path))
    for k, j in enumerate(chain.joints):
        b = j.gear_ratio
        assert m.dof_armature[k] == pytest.approx(j.rotor_inertia * b**2, rel=1e-15)
        assert m.dof_damping[k] == pytest.approx(b * j.friction.viscous, rel=1e-15)
        assert m.dof_frictionloss[k] == pytest.approx(b * j.friction.coulomb, rel=1e-15)
        assert m.actuator_gear[k, 0] == b
    assert list(m.jnt_limited) == [1, 1]
    assert m.jnt_range.tolist() == [[-1.0, 1.5], [-2.0, 1e12]]
    assert np.allclose(m.actuator_ctrlrange, [[-2.0, 2.0], [-2.0, 2.0]])


def test_the_mjcf_writer_imports_nothing_heavy():
    heavy = "{'mujoco', 'pinocchio', 'casadi', 'sympy', 'matplotlib'}"
    code = f"import sys, mrmgen.mjcf; print(sorted({heavy} & set(sys.modules)))"
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, check=True, env=repo_env())
    assert out.stdout.strip() == "[]"


def test_mjcf_without_position_limits_has_no_ranges():
    m = mujoco.MjModel.from_xml_string(chain_mjcf(load(EXAMPLE)))
    assert list(m.jnt_limited) == [0, 0]


def test_a_massless_link_is_written_at_the_floor_and_said_so():
    data = tomllib.loads(EXAMPLE.read_text())
    data["joints"][0]["link"] = {"mass": 0.0, "inertia": [0.0] * 6}
    text = chain_mjcf(from_dict(data))
    assert "the inertia of shoulder" in text
    m = mujoco.MjModel.from_xml_string(text)
    assert m.body_mass[1] == 1e-12


# a rotated lamina (principal moments 1, 2, 3 g m^2): A + B = C, broken by rounding in the last
# digits, which the configuration accepts and MuJoCo's compiler, without a tolerance, refuses
LAMINA = [0.0026537980527053975, 0.0010234310488893283, 0.0023227708984052756]
LAMINA += [6.358131300234262e-05, 0.00048375342782356674, -0.00013885282236883112]


def test_a_lamina_that_rounding_breaks_is_written_as_mujoco_accepts_it():
    line = 'fullinertia="' + " ".join(map(repr, LAMINA)) + '"'
    plain = f'<mujoco><worldbody><body><joint/><inertial pos="0 0 0" mass="1" {line}/></body></worldbody></mujoco>'
    with pytest.raises(ValueError, match="A \\+ B >= C"):
        mujoco.MjModel.from_xml_string(plain)
    data = tomllib.loads(EXAMPLE.read_text())
    data["joints"][1]["link"]["inertia"] = LAMINA
    chain = from_dict(data)
    assert "the inertia of elbow" in chain_mjcf(chain)
    assert max(_rigid_body_gaps(chain)) < ROUNDING


def test_the_true_plants_mjcf_has_the_seeds_axes_friction_and_rotor():
    chain = load(EXAMPLE)
    true = perturbed_chain(chain, None, 7)[0]
    m = mujoco.MjModel.from_xml_string(api.export_mjcf(chain, seed=7))
    for k, j in enumerate(true.joints):
        assert np.allclose(m.jnt_axis[k], j.axis, rtol=0, atol=1e-15)
        assert m.dof_armature[k] == pytest.approx(j.rotor_inertia * j.gear_ratio**2, rel=1e-15)
        assert m.dof_damping[k] == pytest.approx(j.gear_ratio * j.friction.viscous, rel=1e-15)
    nominal = mujoco.MjModel.from_xml_string(api.export_mjcf(chain))
    assert not np.allclose(nominal.jnt_axis, m.jnt_axis)


# ----------------------------------------------------------------------------- export-mjcf


def test_cli_export_mjcf_writes_a_loadable_model_and_refuses_to_overwrite(tmp_path):
    out = tmp_path / "robot.xml"
    r = run_cli("export-mjcf", EXAMPLE, "-o", out)
    assert r.returncode == 0, r.stderr
    m = mujoco.MjModel.from_xml_path(str(out))
    assert (m.nv, m.nu, m.nsite) == (2, 2, 1)
    first = out.read_bytes()
    r = run_cli("export-mjcf", EXAMPLE, "-o", out, "--seed", "3")
    assert r.returncode == 2 and "exists; refusing to overwrite it without --force" in r.stderr
    assert out.read_bytes() == first
    r = run_cli("export-mjcf", EXAMPLE, "-o", out, "--seed", "3", "--force")
    assert r.returncode == 0, r.stderr
    assert out.read_bytes() != first and "seed 3" in out.read_text()
    assert run_cli("export-mjcf", EXAMPLE, "-o", out, "--force").returncode == 0
    assert out.read_bytes() == first  # deterministic


def test_cli_export_mjcf_bad_input_exits_2_naming_file_and_key_and_writes_nothing(tmp_path):
    data = (
        EXAMPLE.read_text()
        .replace("[scene]", "")
        .replace("[simulation]", '[scene]\ncontact = "plane"\nplane_normal = [0.0, 0.0, 0.0]\n[simulation]')
    )
    config = tmp_path / "robot.toml"
    config.write_text(data)
    out = tmp_path / "robot.xml"
    r = run_cli("export-mjcf", config, "-o", out)
    assert r.returncode == 2
    assert f"{config}: scene.plane_normal: must not be zero" in r.stderr and "Traceback" not in r.stderr
    assert sorted(p.name for p in tmp_path.iterdir()) == ["robot.toml"]
    r = run_cli("export-mjcf", config, "-o", config, "--force")
    assert r.returncode == 2 and "is the configuration itself" in r.stderr
    assert config.read_text() == data
    r = run_cli("export-mjcf", tmp_path / "missing.toml", "-o", out)
    assert r.returncode == 2 and "missing.toml" in r.stderr and not out.exists()


# ----------------------------------------------------------------------------- the MuJoCo plant


def test_the_callback_layout_is_the_pythons():
    callback_library()  # raises where mujoco_plant.c and mujoco_plant.layout disagree


@pytest.mark.parametrize("path", ["link", "motor"])
@pytest.mark.parametrize("n, seed", [(2, 0), (3, 1), (7, 2)])
def test_mujoco_right_hand_side_is_the_reference_plants(path, n, seed):
    """qdd, the torque sensor, the human's force, x, xd, x_Hd and the IDC of the MuJoCo engine
    equal plant.Plant's literal NumPy right-hand side (eq. (1) with the true chain) to rounding:
    the friction, ripple, IDC (its qdd part solved in the callback) and the human all count."""
    chain = random_chain(n, seed, sections={"plant": {"interaction_path": path}})
    reference, plant = Plant(chain, seed=3, backend="numpy"), MujocoPlant(chain, seed=3)
    rng = np.random.default_rng(seed)
    for _ in range(3):
        q, qd, tau, t = rng.uniform(-2, 2, n), rng.normal(size=n), 0.1 * rng.normal(size=n), rng.uniform(0, 5)
        qdd, tau_c, f, x, xd, x_hd = reference.accel_reference(t, q, qd, tau)
        plant.data.qpos[:], plant.data.qvel[:], plant.tau[:] = q, qd, tau  # sense() holds plant.tau
        out = plant.sense(t)
        for got, want in zip(np.split(out, [n, 2 * n, 2 * n + 3, 2 * n + 6, 2 * n + 9]), (tau_c, qdd, f, x, xd, x_hd)):
            assert _relative(got, want) < 1e-12
        L = plant.data.userdata[plant.lay["L"]]
        assert _relative(L, plant.ref.idc(q, qd, qdd)) < 1e-12


def test_mujoco_sensor_is_the_link_side_rigid_body_torque_with_contact():
    """tau_s = M qdd + c + g - J^T f - (the contact's joint torques), from Pinocchio at MuJoCo's
    state and qacc, while the tool presses on the wall."""
    chain = load(WALL)
    plant = MujocoPlant(chain, seed=0)
    pc = build_pinocchio(plant.true_chain)
    n, touched = chain.n, 0
    plant.sense(0.0)
    for k in range(9000):
        out = plant.sense(k * plant.ts)
        tau_s, qdd, f = out[:n], out[n : 2 * n], out[2 * n : 2 * n + 3]
        if k % 100 == 0:
            q, qd = plant.y[:n], plant.y[n:]
            J = jacobian(pc, q)
            want = rnea(pc, q, qd, qdd) - J.T @ f - plant.data.qfrc_constraint
            assert np.max(np.abs(tau_s - want)) < 1e-9 * max(1.0, np.max(np.abs(want)))
            touched += plant.data.ncon > 0
        plant.advance(np.array([0.0, 0.0]))
    assert touched >= 10  # the human pushed the passive arm onto the wall (6.5 s to 8.8 s)


def test_the_callback_leaves_models_without_its_mark_alone():
    callback_library()
    MujocoPlant(load(EXAMPLE))  # installs the callback
    xml = chain_mjcf(load(EXAMPLE), friction=False)
    m = mujoco.MjModel.from_xml_string(xml)
    runs = []
    for callback in (mujoco.get_mjcb_passive(), None):
        mujoco.set_mjcb_passive(callback)
        d = mujoco.MjData(m)
        d.qpos[:] = [0.3, 1.2]
        d.ctrl[:] = [0.01, -0.02]
        mujoco.mj_step(m, d, nstep=200)
        runs.append(d.qpos.copy())
    assert np.array_equal(runs[0], runs[1])


PASSIVE_BOUND = 1e-11  # rad over 5 s; measured 4e-16 (paper_2dof), 9e-16 (improv6), 7e-14 (panda)


def _panda():
    rel, base, tip, tool = ARMS["panda"]
    return from_dict(tomllib.loads(import_urdf(robot_file(rel), base, tip, tool_xyz=tool)), source="panda")


@pytest.mark.parametrize(
    "which", ["paper_2dof", "improv6", pytest.param("panda", marks=pytest.mark.slow)]
)  # fmt: skip
def test_a_passive_run_agrees_between_the_engines(which):
    """Zero controller torque, the human pushing: the engines integrate the same eq. (1) with the
    same RK4 step, so they agree far below what halving the step changes."""
    chain = _panda() if which == "panda" else load(ROOT / "examples" / f"{which}.toml")
    runs = {
        engine: run(
            with_overrides(chain, {"plant": {"engine": engine}}), controller=PassiveController(chain.n), duration=5.0
        )
        for engine in ("mrmgen", "mujoco")
    }
    a, b = runs["mrmgen"], runs["mujoco"]
    assert np.max(np.abs(a.q - a.q[0])) > 0.3  # it moved
    assert np.max(np.abs(a.q - b.q)) < PASSIVE_BOUND
    assert np.max(np.abs(a.tau_c - b.tau_c)) < 1e-9 * max(1.0, np.max(np.abs(a.tau_c)))
    assert (a.settings["engine"], b.settings["engine"]) == ("mrmgen", "mujoco")


@pytest.mark.slow
@pytest.mark.parametrize("example", ["paper_2dof", "paper_2dof_motor", "improv4", "improv6"])
def test_bundled_examples_are_accepted_on_both_engines_with_the_same_metrics(example):
    chain = load(ROOT / "examples" / f"{example}.toml")
    m = {
        engine: simulate(chain, controller="c", progress=False, overrides={"plant": {"engine": engine}})
        for engine in ("mrmgen", "mujoco")
    }
    for engine in m:
        assert m[engine]["acceptance"]["passed"], (engine, m[engine]["acceptance"]["verdict"])
        assert m[engine]["engine"] == engine
    for key in ("rms_intention_error_m", "rms_force_end_n", "max_abs_torque_nm", "rms_joint_error_rad"):
        assert m["mujoco"][key] == pytest.approx(m["mrmgen"][key], rel=1e-9), key


# ----------------------------------------------------------------------------- contact


def test_a_scene_plane_needs_the_mujoco_engine(tmp_path):
    chain = with_overrides(load(WALL), {"plant": {"engine": "mrmgen"}})
    with pytest.raises(SimulationInputError, match=r'scene.contact = "plane" needs plant.engine = "mujoco"'):
        run(chain, controller=PassiveController(2), duration=0.01)
    r = run_cli("simulate", WALL, "-o", tmp_path / "out", "--set", "plant.engine=mrmgen", "--quiet")
    assert r.returncode == 2 and "needs plant.engine" in r.stderr and "Traceback" not in r.stderr


def test_a_zero_plane_normal_is_refused_naming_the_key():
    chain = with_overrides(load(WALL), {"scene": {"plane_normal": [0.0, 0.0, 0.0]}})
    with pytest.raises(ConfigError, match=r"scene.plane_normal: must not be zero"):
        MujocoPlant(chain)


def test_the_wall_stops_the_tool_and_the_run_says_what_contact_did(tmp_path):
    """The human guides the tool into the wall: MuJoCo's contact holds it there (a few mm in, as
    its soft contact allows), the metrics and the contact figure report it."""
    m = simulate(WALL, tmp_path / "out", controller="c", duration=7.0, progress=False)
    assert m["engine"] == "mujoco" and m["first_contact_s"] == pytest.approx(5.84, abs=0.05)
    assert m["max_intended_depth_m"] > 0.04 and m["max_penetration_m"] < 0.02
    assert m["max_contact_force_n"] > 100.0  # the controller presses (docs/mujoco.md)
    assert (tmp_path / "out" / "fig_contact.png").read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"
    free = simulate(WALL, None, controller="c", duration=7.0, progress=False, overrides={"scene": {"contact": "none"}})
    assert "first_contact_s" not in free and free["rms_force_end_n"] < m["rms_force_end_n"] / 10
