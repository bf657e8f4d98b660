"""URDF import: real arms from example-robot-data against Pinocchio loaded directly from the same
URDF, small hand-written URDFs for the values worked out by hand and for the refusals."""

from __future__ import annotations

import math
import tomllib
from pathlib import Path

import casadi as ca
import numpy as np
import pinocchio as pin
import pytest
from conftest import robot_file

from mrmgen.config import ConfigError, from_dict, load
from mrmgen.dynamics.pinocchio_model import build_pinocchio, rnea
from mrmgen.runtime.validation.floor import floor, term_magnitudes
from mrmgen.runtime.validation.verify import CHECKS, Worst, model_library, relative_error
from mrmgen.urdf import DEFAULT_FRICTION, DEFAULT_GEAR_RATIO, c_identifier, import_urdf, urdf_config_dict, write_config

TOL = 1e-10

# id: (file inside example-robot-data's robots/, base link, tip link, tool point in the tip link, name)
ROBOTS = {
    # fingers (prismatic + mimic) past the tip are locked; the hand is fixed to link 7
    "panda": ("panda_description/urdf/panda.urdf", "panda_link0", "panda_hand", (0.0, 0.0, 0.1034), None),
    # base on a moving, rotated link (gravity is not -z there): joints 1-2 stay at zero, the chain is 3..7
    "panda_l2": ("panda_description/urdf/panda.urdf", "panda_link2", "panda_link8", (0.01, 0.02, 0.03), "panda_l2"),
    "ur5": ("ur_description/urdf/ur5_robot.urdf", "base_link", "tool0", (0.0, 0.0, 0.05), None),
    # continuous joints (Pinocchio's nq = 2 for them)
    "kinova": (
        "kinova_description/robots/kinova.urdf",
        "j2s6s200_link_base",
        "j2s6s200_end_effector",
        (0.0, 0.0, 0.02),
        None,
    ),
    # 'gripperStator' names a fixed joint and a link; the revolute gripper past the tip is locked
    "z1": ("z1_description/urdf/z1.urdf", "link00", "gripperStator", (0.05, 0.0, 0.0), None),
    "double_pendulum": (
        "double_pendulum_description/urdf/double_pendulum_continuous.urdf",
        "base_link",
        "link2",
        (0.0, 0.0, 0.2),
        None,
    ),
}


@pytest.fixture(scope="module")
def built(tmp_path_factory):
    """Robot id -> (chain, compiled library, TOML text, URDF path), built once per module."""
    cache = {}

    def get(rid):
        if rid not in cache:
            rel, base, tip, tool, name = ROBOTS[rid]
            path = robot_file(rel)
            text = import_urdf(path, base, tip, tool_xyz=tool, name=name)
            chain = from_dict(urdf_config_dict(path, base, tip, tool_xyz=tool, name=name))
            folder = tmp_path_factory.mktemp(rid)
            cache[rid] = (chain, model_library(chain, folder / "gen", folder / "lib.so"), text, path)
        return cache[rid]

    return get


class Direct:
    """Pinocchio's own model of the whole URDF; the chain's joints found by their URDF names."""

    def __init__(self, path: Path, chain, base: str, tip: str, tool_in_tip=(0.0, 0.0, 0.0)):
        self.m = m = pin.buildModelFromUrdf(str(path))
        self.fb = m.getFrameId(base, pin.FrameType.BODY)
        ft = m.getFrameId(tip, pin.FrameType.BODY)
        tool = m.frames[ft].placement * pin.SE3(np.eye(3), np.array(tool_in_tip, float))
        self.tool = m.addFrame(pin.Frame("mrmgen_tool", m.frames[ft].parentJoint, ft, tool, pin.FrameType.OP_FRAME))
        self.d = m.createData()
        self.jids = [m.getJointId(j.name) for j in chain.joints]
        assert all(j < m.njoints for j in self.jids)
        self.vcols = [m.idx_vs[j] for j in self.jids]

    def state(self, q, qd, qdd):
        m = self.m
        x, v, a = pin.neutral(m), np.zeros(m.nv), np.zeros(m.nv)
        for jid, qi, vi, ai in zip(self.jids, q, qd, qdd):
            iq, iv = m.idx_qs[jid], m.idx_vs[jid]
            if m.nqs[jid] == 2:  # continuous: (cos q, sin q)
                x[iq : iq + 2] = math.cos(qi), math.sin(qi)
            else:
                x[iq] = qi
            v[iv], a[iv] = vi, ai
        return x, v, a

    def evaluate(self, q, qd, qdd):
        """fk and jacobian in the base link frame, and L_i = I_m,i h_m,i . omegadot_parent."""
        m, d = self.m, self.d
        x, v, a = self.state(q, qd, qdd)
        pin.forwardKinematics(m, d, x, v, a)
        pin.computeJointJacobians(m, d, x)
        pin.updateFramePlacements(m, d)
        base = d.oMf[self.fb]
        p = base.actInv(d.oMf[self.tool].translation)
        J = pin.getFrameJacobian(m, d, self.tool, pin.ReferenceFrame.LOCAL_WORLD_ALIGNED)[:3, self.vcols]
        J = base.rotation.T @ J
        wd = lambda j: d.oMi[j].rotation @ d.a[j].angular  # noqa: E731  world omegadot of a body
        # the motor axis is the joint axis (a URDF has no other), in the world: the angular
        # column of the joint's own Jacobian
        h = [pin.getJointJacobian(m, d, j, pin.ReferenceFrame.WORLD)[3:, m.idx_vs[j]] for j in self.jids]
        return p, J, np.array([hk @ wd(m.parents[j]) for hk, j in zip(h, self.jids)])


@pytest.mark.parametrize("rid", list(ROBOTS))
def test_generated_model_matches_pinocchio_on_the_urdf(built, rid):
    chain, lib, _, path = built(rid)
    _, base, tip, tool, _ = ROBOTS[rid]
    ref = Direct(path, chain, base, tip, tool)
    fk, jac, idc = (ca.external(f"{chain.name}_{f}", str(lib)) for f in ("fk", "jacobian", "idc"))
    im = np.array([j.rotor_inertia for j in chain.joints])
    rng = np.random.default_rng(len(rid))
    inputs = []
    for _ in range(50):
        q, qd, qdd = rng.uniform(-np.pi, np.pi, chain.n), rng.uniform(-3, 3, chain.n), rng.uniform(-10, 10, chain.n)
        inputs.append({"q": q, "qd": qd, "qdd": qdd})
    # error <= TOL |want| + the absolute floor of the terms (docs/validation.md)
    floors = {k: floor(term_magnitudes(chain, CHECKS[k], inputs)) for k in ("fk", "jacobian", "idc")}
    worst = {k: Worst(TOL) for k in floors}
    rel = dict.fromkeys(floors, 0.0)
    for s, a in enumerate(inputs):
        q, qd, qdd = a["q"], a["qd"], a["qdd"]
        p, J, wd = ref.evaluate(q, qd, qdd)
        for k, got, want in (
            ("fk", np.array(fk(q)).ravel(), p),
            ("jacobian", np.array(jac(q)), J),
            ("idc", np.array(idc(q, qd, qdd)).ravel(), im * wd),
        ):
            worst[k].add(got, want, floors[k][s], f"sample {s}")
            rel[k] = max(rel[k], relative_error(got, want))
    print(rid, {k: f"{v:.1e}" for k, v in rel.items()})
    assert all(w.ratio <= 1.0 for w in worst.values()), {k: w.worst for k, w in worst.items()}


# not z1: Pinocchio's buildReducedModel stops at its link and fixed joint both named 'gripperStator'
@pytest.mark.parametrize("rid", ["panda", "panda_l2", "ur5", "kinova", "double_pendulum"])
def test_link_inertias_give_pinocchios_joint_torques(built, rid):
    """Masses, coms, inertias and gravity: the chain's rigid-body torques equal those of the URDF
    model with every other joint locked at zero (Pinocchio's own reduction)."""
    chain, _, _, path = built(rid)
    _, base, tip, _, _ = ROBOTS[rid]
    ref = Direct(path, chain, base, tip)
    m = ref.m
    locked = [j for j in range(1, m.njoints) if j not in ref.jids]
    red = pin.buildReducedModel(m, locked, pin.neutral(m))
    rd = red.createData()
    jids = [red.getJointId(j.name) for j in chain.joints]
    pc = build_pinocchio(chain)
    rng = np.random.default_rng(7)
    for _ in range(20):
        q, qd, qdd = rng.uniform(-np.pi, np.pi, chain.n), rng.uniform(-2, 2, chain.n), rng.uniform(-5, 5, chain.n)
        x, v, a = pin.neutral(red), np.zeros(red.nv), np.zeros(red.nv)
        for jid, qi, vi, ai in zip(jids, q, qd, qdd):
            iq, iv = red.idx_qs[jid], red.idx_vs[jid]
            x[iq : iq + red.nqs[jid]] = (math.cos(qi), math.sin(qi)) if red.nqs[jid] == 2 else (qi,)
            v[iv], a[iv] = vi, ai
        want = pin.rnea(red, rd, x, v, a)[[red.idx_vs[j] for j in jids]]
        assert relative_error(rnea(pc, q, qd, qdd), want) <= TOL


@pytest.mark.parametrize("rid", list(ROBOTS))
def test_toml_round_trips_through_load(built, rid, tmp_path):
    chain, _, text, path = built(rid)
    written = write_config(text, tmp_path / "sub" / f"{rid}.toml")
    assert load(written).canonical() == chain.canonical()
    # the header names the file, not where it lies on this machine
    assert path.name in text and str(path.parent) not in text
    assert "default" in text and "[tool]" in text
    assert not list((tmp_path / "sub").glob(".*"))  # no temporary file left behind


def test_write_config_replaces_an_existing_file(tmp_path):
    p = tmp_path / "a.toml"
    p.write_text("old")
    write_config("new\n", p)
    assert p.read_text() == "new\n" and p.stat().st_mode & 0o777 != 0o600


# ----------------------------------------------------------------------------- small URDFs


def _origin(xyz=(0, 0, 0), rpy=(0, 0, 0)) -> str:
    return f'<origin xyz="{" ".join(map(str, xyz))}" rpy="{" ".join(map(str, rpy))}"/>'


def _link(name, mass=None, com=(0, 0, 0), rpy=(0, 0, 0), diag=(1e-3, 1e-3, 1e-3)) -> str:
    if mass is None:
        return f'<link name="{name}"/>'
    return (
        f'<link name="{name}"><inertial>{_origin(com, rpy)}<mass value="{mass}"/>'
        f'<inertia ixx="{diag[0]}" iyy="{diag[1]}" izz="{diag[2]}" ixy="0" ixz="0" iyz="0"/>'
        f"</inertial></link>"
    )


def _joint(name, kind, parent, child, xyz=(0, 0, 0), rpy=(0, 0, 0), axis=(0, 0, 1), extra="") -> str:
    limit = '<limit lower="-3" upper="3" effort="10" velocity="2"/>' if kind in ("revolute", "prismatic") else ""
    ax = f'<axis xyz="{" ".join(map(str, axis))}"/>' if kind != "fixed" else ""
    return (
        f'<joint name="{name}" type="{kind}"><parent link="{parent}"/><child link="{child}"/>'
        f"{_origin(xyz, rpy)}{ax}{limit}{extra}</joint>"
    )


def _urdf(tmp_path, parts, robot="test_bot", name="robot.urdf") -> Path:
    p = tmp_path / name
    p.write_text(f'<?xml version="1.0"?>\n<robot name="{robot}">\n' + "\n".join(parts) + "\n</robot>\n")
    return p


HALF_PI = math.pi / 2


@pytest.fixture
def hand_urdf(tmp_path):
    """Fixed mount, rotated inertial, a fixed link merged, a rotated flange, a finger past it."""
    return _urdf(
        tmp_path,
        [
            _link("base"),
            _link("mount"),
            _joint("mount_fix", "fixed", "base", "mount", xyz=(0, 0, 0.1), rpy=(0, 0, HALF_PI)),
            _link("l1", mass=2.0, com=(0.1, 0, 0), rpy=(0, 0, HALF_PI), diag=(1.0, 2.0, 3.0)),
            _joint(
                "j1",
                "revolute",
                "mount",
                "l1",
                xyz=(0.2, 0, 0),
                axis=(0, 1, 0),
                extra='<dynamics damping="0.5" friction="0.2"/>',
            ),
            _link("l1b", mass=1.0, com=(0, 0, 0)),
            _joint("l1b_fix", "fixed", "l1", "l1b", xyz=(0.3, 0, 0)),
            _link("l2", mass=1.0, com=(0.1, 0, 0), diag=(0.01, 0.01, 0.01)),
            _joint("j2", "continuous", "l1b", "l2", xyz=(0.1, 0, 0), axis=(0, 0, 2)),
            _link("flange"),
            _joint("flange_fix", "fixed", "l2", "flange", xyz=(0, 0, 0.05), rpy=(math.pi, 0, 0)),
            _link("finger", mass=0.5, com=(0, 0, 0)),
            _joint("finger_joint", "revolute", "flange", "finger", xyz=(0, 0, 0.2), axis=(1, 0, 0)),
        ],
        robot="my-robot 2",
    )


def test_hand_worked_values(hand_urdf):
    d = urdf_config_dict(hand_urdf, "base", "flange", tool_xyz=(0, 0, 0.1), gear_ratio=50.0)
    assert d["robot"]["name"] == "my_robot_2" and d["robot"]["gravity"] == [0.0, 0.0, -9.81]
    j1, j2 = d["joints"]
    # mount (z 0.1, yaw 90 deg) composed into j1's origin
    assert np.allclose(j1["origin_xyz"], [0, 0.2, 0.1], atol=1e-15)
    assert np.allclose(j1["origin_rpy"], [0, 0, HALF_PI], atol=1e-15)
    assert j1["axis"] == [0.0, 1.0, 0.0] and j2["axis"] == [0.0, 0.0, 1.0]  # normalised
    assert np.allclose(j2["origin_xyz"], [0.4, 0, 0]) and j2["origin_rpy"] == [0.0, 0.0, 0.0]
    # l1: inertial rotated by yaw 90 deg (ixx <-> iyy), l1b's point mass merged at x = 0.3
    link = j1["link"]
    assert link["mass"] == pytest.approx(3.0)
    assert np.allclose(link["com"], [0.5 / 3, 0, 0])
    par = 2 * (1 / 15) ** 2 + 1 * (2 / 15) ** 2  # parallel axis to the merged com
    assert np.allclose(link["inertia"], [2.001, 1.001 + par, 3.001 + par, 0, 0, 0], rtol=1e-12, atol=1e-15)
    # l2 plus the finger past the tip (at flange z 0.2, the flange flipped: l2 z = 0.05 - 0.2)
    assert j2["link"]["mass"] == pytest.approx(1.5)
    assert np.allclose(j2["link"]["com"], [0.1 / 1.5, 0, -0.15 * 0.5 / 1.5])
    # the tool point in the flipped flange, in l2's frame
    assert np.allclose(d["tool"]["origin_xyz"], [0, 0, -0.05])
    # <dynamics> is joint side: divided by the gear ratio; the rest the default drive's, scaled
    # to the motor's torque limit (effort 10 / gear 50 = 0.2 N m against the default's 2 N m)
    assert j1["friction"] == pytest.approx(
        {"viscous": 0.01, "coulomb": 0.004, "static": DEFAULT_FRICTION[2] * 0.1, "stribeck": DEFAULT_FRICTION[3]}
    )
    assert j2["friction"] == dict(zip(("viscous", "coulomb", "static", "stribeck"), DEFAULT_FRICTION))  # no limit
    assert j1["gear_ratio"] == 50.0
    off = urdf_config_dict(hand_urdf, "base", "flange", urdf_dynamics=False)
    assert off["joints"][0]["friction"]["viscous"] == float(f"{DEFAULT_FRICTION[0] * (10 / 150) / 2:.3g}")  # 3 digits
    # motor data left out: from <limit effort="10" velocity="2">, by urdf.motors' documented rule
    assert off["joints"][0]["gear_ratio"] == 150.0  # 300 rad/s of motor speed at 2 rad/s
    # the continuous joint 2 has no <limit>: the defaults, and the controller's default torque limit
    assert off["joints"][1]["gear_ratio"] == DEFAULT_GEAR_RATIO
    assert off["controller"]["torque_limit"] == [pytest.approx(10 / 150, rel=1e-3), 2.0]


def _m11_over_q2(hand_urdf, points: int) -> np.ndarray:
    """M_11 of the hand's chain (j1, j2; the finger past the tip locked) over j2's whole turn,
    by Pinocchio's CRBA on the URDF itself."""
    model = pin.buildModelFromUrdf(str(hand_urdf))
    data = model.createData()
    out = []
    for t in np.linspace(-math.pi, math.pi, points):
        q = pin.neutral(model)
        j2 = model.getJointId("j2")
        q[model.idx_qs[j2]], q[model.idx_qs[j2] + 1] = math.cos(t), math.sin(t)  # continuous: (cos, sin)
        out.append(pin.crba(model, data, q)[model.idx_vs[model.getJointId("j1")]][model.idx_vs[model.getJointId("j1")]])
    return np.array(out)


def test_a_rotor_too_light_for_its_load_is_sized_to_it(hand_urdf):
    """The similarity law gives joint 1 (effort 10 N m) a rotor of 3.4e-7 kg m^2, whose inertia
    through the 150:1 gear is a hundredth of the 3-4 kg m^2 link it moves: the estimate is
    raised to max M_11 / (10 beta^2) (servo sizing, urdf.motors), and the TOML says so."""
    off = urdf_config_dict(hand_urdf, "base", "flange", urdf_dynamics=False)
    law = 5e-5 * (10 / 200) ** (5 / 3)
    m11 = _m11_over_q2(hand_urdf, 721)
    got = off["joints"][0]["rotor_inertia"]
    beta2 = 150.0**2
    assert law < m11.min() / (10 * beta2) * 0.1  # the law alone is far too light here
    # sized to the largest M_11 the import found: between the smallest and the largest on the turn
    assert m11.min() / (10 * beta2) <= got <= m11.max() / (10 * beta2) * (1 + 5e-3)  # 3 digits written
    text = import_urdf(hand_urdf, "base", "flange")
    line = next(ln for ln in text.splitlines() if ln.startswith("rotor_inertia"))
    assert "sized to the load" in line and "10 gear_ratio^2" in line, line
    # a rotor given is never changed
    given = urdf_config_dict(hand_urdf, "base", "flange", rotor_inertia=1e-9)
    assert [j["rotor_inertia"] for j in given["joints"]] == [1e-9, 1e-9]


def test_default_friction_scales_with_the_motor_and_a_given_one_does_not(hand_urdf):
    off = urdf_config_dict(hand_urdf, "base", "flange", urdf_dynamics=False)
    k = (10 / 150) / 2.0  # the motor's torque limit against the default drive's 2 N m
    f = off["joints"][0]["friction"]
    assert [f["viscous"], f["coulomb"], f["static"]] == pytest.approx([d * k for d in DEFAULT_FRICTION[:3]], rel=2e-3)
    assert f["stribeck"] == DEFAULT_FRICTION[3]  # a velocity scale, not a torque
    given = urdf_config_dict(hand_urdf, "base", "flange", urdf_dynamics=False, friction=DEFAULT_FRICTION)
    assert list(given["joints"][0]["friction"].values()) == list(DEFAULT_FRICTION)
    text = import_urdf(hand_urdf, "base", "flange", urdf_dynamics=False)
    assert "default, scaled to the torque limit" in text


def test_motor_estimates_are_marked_and_flags_win(hand_urdf):
    """Estimated motor data say so in the TOML; explicit values replace the estimates, and the
    torque limit follows the gear ratio given."""
    text = import_urdf(hand_urdf, "base", "flange")
    lines = [ln for ln in text.splitlines() if ln.startswith(("rotor_inertia", "gear_ratio", "torque_limit"))]
    # joint 1: the effort's estimate is lighter than its load asks, so the rotor is sized to it
    assert len(lines) == 5 and "sized to the load" in lines[0] and "estimated" in lines[1], lines
    assert all("default" in ln for ln in lines[2:4]), lines  # joint 2: no <limit>
    assert "estimated: URDF <limit effort> / gear_ratio" in text
    given = urdf_config_dict(hand_urdf, "base", "flange", gear_ratio=50.0, rotor_inertia=2e-5)
    assert [j["gear_ratio"] for j in given["joints"]] == [50.0, 50.0]
    assert [j["rotor_inertia"] for j in given["joints"]] == [2e-5, 2e-5]
    assert given["controller"]["torque_limit"] == [0.2, 2.0]  # effort 10 / 50; joint 2 has none
    text = import_urdf(hand_urdf, "base", "flange", gear_ratio=50.0, rotor_inertia=2e-5)
    assert "estimated from the URDF <limit" not in text


def test_per_joint_arguments_and_name(hand_urdf):
    d = urdf_config_dict(
        hand_urdf,
        "base",
        "l2",
        rotor_inertia=[1e-5, 2e-5],
        gear_ratio=(80, 120),
        friction=[(0, 0, 0, 0), (1, 2, 3, 4)],
        urdf_dynamics=False,
        name="arm",
    )
    assert d["robot"]["name"] == "arm"
    assert [j["rotor_inertia"] for j in d["joints"]] == [1e-5, 2e-5]
    assert [j["gear_ratio"] for j in d["joints"]] == [80.0, 120.0]
    assert d["joints"][1]["friction"] == {"viscous": 1.0, "coulomb": 2.0, "static": 3.0, "stribeck": 4.0}
    text = import_urdf(hand_urdf, "base", "l2", name="arm")
    assert "robot.urdf" in text and "'base'" in text and "'l2'" in text
    assert "finger_joint" in text  # locked past the tip, said so


@pytest.mark.parametrize(
    "text, want",
    [
        ("panda", "panda"),
        ("2dof_planar", "robot_2dof_planar"),
        ("UF ROBOT", "UF_ROBOT"),
        ("a--b", "a_b"),
        ("double", "robot_double"),  # "double_" would make CasADi names like double__idc
        ("jac", "robot_jac"),
        ("a" * 70, "a" * 64),
        ("", "robot"),
        ("---", "robot"),
    ],
)
def test_c_identifier(text, want):
    assert c_identifier(text, "robot") == want


def _error(path, base, tip, **kw) -> ConfigError:
    with pytest.raises(ConfigError) as info:
        urdf_config_dict(path, base, tip, **kw)
    assert str(info.value).startswith(str(path))
    return info.value


def _serial(tmp_path, kinds, **kw) -> Path:
    """base -> j1 -> l1 -> j2 -> l2 ... with the given joint types."""
    parts = [_link("base")]
    for k, kind in enumerate(kinds, 1):
        parts += [
            _link(f"l{k}", mass=1.0),
            _joint(f"j{k}", kind, "base" if k == 1 else f"l{k - 1}", f"l{k}", xyz=(0.1, 0, 0)),
        ]
    return _urdf(tmp_path, parts, **kw)


@pytest.mark.parametrize("kind, word", [("prismatic", "prismatic"), ("floating", "floating"), ("planar", "planar")])
def test_refuses_non_revolute_joint_in_chain(tmp_path, kind, word):
    e = _error(_serial(tmp_path, ["revolute", kind, "revolute"]), "base", "l3")
    assert e.key == "j2" and word in e.problem
    # past the tip it does not matter
    assert (
        len(urdf_config_dict(_serial(tmp_path, ["revolute", "revolute", kind], name="b.urdf"), "base", "l2")["joints"])
        == 2
    )


def test_refuses_unreachable_tip(tmp_path):
    p = _urdf(
        tmp_path,
        [
            _link("base"),
            _link("a"),
            _link("b"),
            _joint("ja", "revolute", "base", "a"),
            _joint("jb", "revolute", "base", "b"),
        ],
    )
    e = _error(p, "a", "b")
    assert e.key == "b" and "not reachable" in e.problem
    e = _error(_serial(tmp_path, ["revolute", "revolute"]), "l2", "l1")  # reversed
    assert e.key == "l1" and "not reachable" in e.problem


def test_refuses_unknown_link_and_joint_name(tmp_path):
    p = _serial(tmp_path, ["revolute"])
    e = _error(p, "base", "nope")
    assert e.key == "nope" and "no link" in e.problem and "l1" in e.problem
    e = _error(p, "bse", "l1")
    assert e.key == "bse"
    e = _error(p, "base", "j1")
    assert e.key == "j1" and "is a joint" in e.problem


def test_refuses_branch_between_base_and_tip(tmp_path):
    p = _urdf(
        tmp_path,
        [
            _link("base"),
            _link("l1"),
            _link("l2"),
            _link("side"),
            _link("fixed_side", mass=1.0),
            _joint("j1", "revolute", "base", "l1"),
            _joint("j2", "revolute", "l1", "l2"),
            _joint("j3", "revolute", "l1", "side"),
            _joint("f", "fixed", "l1", "fixed_side"),
        ],
    )
    e = _error(p, "base", "l2")
    assert e.key == "j3" and "branches" in e.problem and "l1" in e.problem
    # a fixed link on the side is part of l1, not a branch
    q = _urdf(
        tmp_path,
        [
            _link("base"),
            _link("l1"),
            _link("l2"),
            _link("fixed_side", mass=1.0),
            _joint("j1", "revolute", "base", "l1"),
            _joint("j2", "revolute", "l1", "l2"),
            _joint("f", "fixed", "l1", "fixed_side", xyz=(0.5, 0, 0)),
        ],
        name="ok.urdf",
    )
    assert urdf_config_dict(q, "base", "l2")["joints"][0]["link"]["mass"] == 1.0


def test_refuses_mimic_joint_in_chain(tmp_path):
    p = _urdf(
        tmp_path,
        [
            _link("base"),
            _link("l1"),
            _link("l2"),
            _joint("j1", "revolute", "base", "l1"),
            _joint("j2", "revolute", "l1", "l2", extra='<mimic joint="j1" multiplier="1"/>'),
        ],
    )
    e = _error(p, "base", "l2")
    assert e.key == "j2" and "mimic" in e.problem
    assert len(urdf_config_dict(p, "base", "l1")["joints"]) == 1  # locked past the tip


def test_refuses_tip_on_the_base_body_and_bad_files(tmp_path):
    p = _urdf(
        tmp_path,
        [
            _link("base"),
            _link("plate"),
            _joint("f", "fixed", "base", "plate"),
            _link("l1"),
            _joint("j1", "revolute", "plate", "l1"),
        ],
    )
    e = _error(p, "base", "plate")
    assert e.key == "plate" and "no joint moves it" in e.problem
    e = _error(tmp_path / "missing.urdf", "base", "l1")
    assert e.key == "" and "no such file" in e.problem
    bad = tmp_path / "bad.urdf"
    bad.write_text(
        '<robot name="x"><link name="a"/><joint name="j" type="revolute"><parent link="a"/>'
        '<child link="b"/></joint><link name="b"/></robot>'
    )
    e = _error(bad, "a", "b")
    assert "not a valid URDF" in e.problem and "limits" in e.problem  # urdfdom's reason, quoted


def test_refuses_bad_arguments(tmp_path):
    p = _serial(tmp_path, ["revolute", "revolute"])
    # ranges: checked once, by the configuration, naming the file, the key and the URDF joint
    e = _error(p, "base", "l2", gear_ratio=0.0)
    assert (e.file, e.key) == (str(p), "joints[0].gear_ratio") and "'j1'" in e.problem and "> 0" in e.problem
    e = _error(p, "base", "l2", rotor_inertia=[1e-5, -1.0])
    assert e.key == "joints[1].rotor_inertia" and "'j2'" in e.problem
    e = _error(p, "base", "l2", friction=(1, -2, 3, 4))
    assert e.key == "joints[0].friction.coulomb" and "'j1'" in e.problem
    # shapes: the importer's (only it knows the number of joints)
    assert _error(p, "base", "l2", rotor_inertia=[1e-5]).key == "rotor_inertia"
    assert _error(p, "base", "l2", friction=(1, 2, 3)).key == "friction"
    assert _error(p, "base", "l2", tool_xyz=(0, 1)).key == "tool_xyz"


# ----------------------------------------------------------------------------- the import-urdf command


def _cli(capsys, *argv) -> tuple[int, str, str]:
    """mrmgen's exit status, stdout and stderr (argparse's own refusals included)."""
    from mrmgen.cli import main

    try:
        status = main([str(a) for a in argv])
    except SystemExit as exc:
        status = int(exc.code or 0)
    out, err = capsys.readouterr()
    return status, out, err


def test_cli_list_prints_the_tree(hand_urdf, capsys):
    status, out, _ = _cli(capsys, "import-urdf", hand_urdf, "--list")
    assert status == 0
    assert out == (
        "base\n"
        "  mount_fix (fixed) -> mount\n"
        "    j1 (revolute) -> l1\n"
        "      l1b_fix (fixed) -> l1b\n"
        "        j2 (continuous) -> l2\n"
        "          flange_fix (fixed) -> flange\n"
        "            finger_joint (revolute) -> finger\n"
    )


def test_cli_wrong_link_gets_suggestions(tmp_path, capsys):
    p = _serial(tmp_path, ["revolute", "revolute"])
    status, _, err = _cli(capsys, "import-urdf", p, "--base", "bsae", "--tip", "l2")
    assert status == 2 and "did you mean 'base'" in err and "Traceback" not in err


def test_cli_reports_a_bad_flag_under_its_name(tmp_path, capsys):
    p = _serial(tmp_path, ["revolute", "revolute"])
    for args, words in (
        (["--gear-ratio", "0"], "--gear-ratio: must be positive, got 0"),
        (["--rotor-inertia", "1e-5", "-1"], "--rotor-inertia: must be positive, got -1"),
        (["--rotor-inertia", "1e-5", "2e-5", "3e-5"], "--rotor-inertia: must be one value or a list of 2"),
        (["--friction", "1", "2", "3", "4", "5"], "--friction: give 4 values"),
        (["--friction", "1", "-2", "3", "4"], "--friction: must be >= 0, got -2"),
    ):
        status, _, err = _cli(capsys, "import-urdf", p, "--base", "base", "--tip", "l2", *args)
        assert status == 2 and words in err, err
        assert "joints[" not in err and "Traceback" not in err  # not the TOML key the flag fills


def test_cli_per_joint_values(tmp_path, capsys):
    p = _serial(tmp_path, ["revolute", "revolute"])
    argv = ["import-urdf", p, "--base", "base", "--tip", "l2", "--no-urdf-dynamics"]
    status, out, _ = _cli(
        capsys, *argv, "--gear-ratio", "80", "120", "--friction", "0", "0", "0", "0", "1", "2", "3", "4"
    )
    assert status == 0
    chain = from_dict(tomllib.loads(out))
    assert [j.gear_ratio for j in chain.joints] == [80.0, 120.0]
    assert chain.joints[1].friction.as_tuple() == (1.0, 2.0, 3.0, 4.0)
    status, out, _ = _cli(capsys, *argv, "--gear-ratio", "70")
    assert [j.gear_ratio for j in from_dict(tomllib.loads(out)).joints] == [70.0, 70.0]


def test_cli_output_needs_force_to_overwrite(tmp_path, capsys):
    p = _serial(tmp_path, ["revolute"])
    target = tmp_path / "arm.toml"
    target.write_text("# mine\n")
    argv = ["import-urdf", p, "--base", "base", "--tip", "l1", "-o", target]
    status, _, err = _cli(capsys, *argv)
    assert status == 2 and "--force" in err and target.read_text() == "# mine\n"
    status, _, _ = _cli(capsys, *argv, "--force")
    assert status == 0 and "[[joints]]" in target.read_text()


def test_the_default_tool_moves_off_an_axis_to_the_links_centre_of_mass():
    """A leg's shank link has its frame on the knee's axis: the knee could not move that point, and
    the human's force along the direction the tool cannot move would leave the intention estimate
    to drift. Left out, the tool point is the shank's centre of mass, off every axis; given, it is
    kept."""
    from mrmgen.hazards import tool_axis_distance

    urdf = robot_file("anymal_b_simple_description/robots/anymal.urdf")
    auto = import_urdf(urdf, "base", "LF_SHANK")
    chain = from_dict(tomllib.loads(auto))
    assert tool_axis_distance(chain) > 0.05 and "centre of mass" in auto
    given = from_dict(tomllib.loads(import_urdf(urdf, "base", "LF_SHANK", tool_xyz=(0.0, 0.0, 0.0))))
    assert tool_axis_distance(given) < 1e-9
