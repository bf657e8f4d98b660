"""mrmgen's expansion of CoBRA/Timor module sets against Timor's own numbers.

`tests/data/timor/<set>.json` was written by timor-python 1.1.1 (tools/timor_fixtures): per
assembly of every module set it ships (the bundled examples and seeded random orders covering
every module), Timor's joint frames, tool pose, Jacobian, M, g and c + g at seeded states, its
drive parameters and limits, and its URDF export. mrmgen loads the same database and order and
must agree to 1e-9 relative: the Chain through mrmgen's Pinocchio model (the plant's) and through
its URDF export (the compiled plant's), the generated CasADi fk and Jacobian for the examples.
Where Timor builds what mrmgen refuses, the fixture names the key mrmgen must refuse it with.
"""

from __future__ import annotations

import copy
import hashlib
import json
from pathlib import Path

import numpy as np
import pinocchio as pin
import pytest
from conftest import ROOT

from mrmgen.config import ConfigError, from_dict
from mrmgen.dynamics.pinocchio_model import build_pinocchio, mass_matrix, nonlinear_effects
from mrmgen.urdf.export import chain_urdf

TOL = 1e-9
DATA = ROOT / "tests" / "data" / "timor"
SETS = {p.stem: json.loads(p.read_text()) for p in sorted(DATA.glob("*.json"))}
CASES = [(s, a["name"]) for s, f in SETS.items() for a in f["assemblies"]]


def _assembly(set_name: str, name: str) -> dict:
    return next(a for a in SETS[set_name]["assemblies"] if a["name"] == name)


NUMERIC = [c for c in CASES if "refusal" not in _assembly(*c)]
REFUSED = [c for c in CASES if "refusal" in _assembly(*c) or "refusal_without_override" in _assembly(*c)]


def _database(set_name: str) -> Path:
    return ROOT / SETS[set_name]["database"]


def _config(set_name: str, a: dict, modules=None) -> dict:
    robot = {"name": "timor", "catalogue": str(_database(set_name))}
    if "drive" in a:
        robot["gravity"] = a["drive"]["gravity"]
    return {"robot": robot, "assembly": {"modules": copy.deepcopy(modules if modules is not None else a["modules"])}}


def _nrel(a, b, scale: float = 0.0) -> float:
    """|a - b| relative to |b|, or to `scale` where that is larger: a torque that vanishes (a com
    on a joint axis) is compared with the torques the same robot makes elsewhere."""
    a, b = np.asarray(a, float), np.asarray(b, float)
    assert a.shape == b.shape, (a.shape, b.shape)
    return float(np.linalg.norm(a - b) / max(np.linalg.norm(b), scale))


def _torque_scales(a: dict) -> tuple[float, float]:
    """The size of g and of c + g for this robot: its weight at its reach (the farthest joint or
    tool point of any sample), and that plus the largest M times the largest qd^2."""
    g = np.linalg.norm(a["drive"]["gravity"])
    points = [np.array(T)[:3, 3] for s in a["samples"] for T in s["joint_frames"] + [s["tool_pose"]]]
    weight = a["mass"] * g * max(np.linalg.norm(p) for p in points)
    inertial = max(np.linalg.norm(s["M"]) * max(np.square(s["qd"])) for s in a["samples"])
    return weight, weight + inertial


def test_fixtures_cover_every_module_of_every_set():
    assert set(SETS) == {"IMPROV", "geometric_primitive_modules"}
    for set_name, f in SETS.items():
        db = _database(set_name).read_bytes()
        assert hashlib.sha256(db).hexdigest() == f["database_sha256"]  # the database Timor read
        ids = {m["header"]["ID"] for m in json.loads(db)["modules"]}
        used = {e if isinstance(e, str) else e["module"] for a in f["assemblies"] for e in a["modules"]}
        assert used == ids
        assert sum("samples" in a for a in f["assemblies"]) >= 10


@pytest.mark.parametrize("set_name,name", NUMERIC)
def test_chain_matches_timor(set_name, name):
    a = _assembly(set_name, name)
    chain = from_dict(_config(set_name, a), source=str(ROOT / "arm.toml"))
    assert chain.n == len(a["timor_joints"])
    pc = build_pinocchio(chain)
    urdf = pin.buildModelFromXML(chain_urdf(chain))
    urdf.gravity = pin.Motion(np.array(chain.gravity), np.zeros(3))
    urdf_data = urdf.createData()
    g_scale, h_scale = _torque_scales(a)
    for s in a["samples"]:
        q, qd = np.array(s["q"]), np.array(s["qd"])
        pin.forwardKinematics(pc.model, pc.data, q)
        pin.updateFramePlacements(pc.model, pc.data)
        for jid, want in zip(pc.joint_ids, s["joint_frames"]):
            assert _nrel(pc.data.oMi[jid].homogeneous, want) < TOL
        assert _nrel(pc.data.oMf[pc.tool_frame_id].translation, np.array(s["tool_pose"])[:3, 3]) < TOL
        J = pin.computeFrameJacobian(pc.model, pc.data, q, pc.tool_frame_id, pin.ReferenceFrame.LOCAL_WORLD_ALIGNED)
        assert _nrel(np.reshape(J, (6, -1)), s["jacobian"]) < TOL  # eigenpy squeezes 6 x 1 to (6,)
        assert _nrel(mass_matrix(pc, q), s["M"]) < TOL
        assert _nrel(pin.computeGeneralizedGravity(pc.model, pc.data, q), s["g"], g_scale) < TOL
        assert _nrel(nonlinear_effects(pc, q, qd), s["nle"], h_scale) < TOL
        qc = np.ravel(np.column_stack([np.cos(q), np.sin(q)]))  # the export's joints are "continuous"
        M = pin.crba(urdf, urdf_data, qc)
        assert _nrel(np.triu(M) + np.triu(M, 1).T, s["M"]) < TOL
        assert _nrel(pin.nonLinearEffects(urdf, urdf_data, qc, qd), s["nle"], h_scale) < TOL


@pytest.mark.parametrize("set_name,name", NUMERIC)
def test_drive_parameters_match_timor(set_name, name):
    """Gear ratio and motor inertia as Timor's model holds them; mrmgen's friction is motor side."""
    a = _assembly(set_name, name)
    chain = from_dict(_config(set_name, a), source=str(ROOT / "arm.toml"))
    d = a["drive"]
    overridden = "refusal_without_override" in a
    for k, j in enumerate(chain.joints):
        assert j.gear_ratio == d["gear_ratio"][k]
        assert overridden or j.rotor_inertia == d["motor_inertia"][k]
        assert j.friction.viscous * j.gear_ratio == pytest.approx(d["friction_viscous"][k], rel=1e-15)
        assert j.friction.coulomb * j.gear_ratio == pytest.approx(d["friction_coulomb"][k], rel=1e-15)


@pytest.mark.parametrize("set_name,name", [c for c in NUMERIC if "urdf" in _assembly(*c)])
def test_timor_urdf_export_holds_the_same_numbers(set_name, name):
    """Timor's URDF export, read by Pinocchio, gives Timor's M and c + g: the fixture is
    self-consistent on Timor's side too."""
    a = _assembly(set_name, name)
    model = pin.buildModelFromXML((DATA / a["urdf"]).read_text())
    data = model.createData()
    assert model.nq == len(a["timor_joints"])
    _, h_scale = _torque_scales(a)
    for s in a["samples"]:
        q, qd = np.array(s["q"]), np.array(s["qd"])
        M = pin.crba(model, data, q)
        assert _nrel(np.triu(M) + np.triu(M, 1).T, s["M"]) < TOL
        assert _nrel(pin.nonLinearEffects(model, data, q, qd), s["nle"], h_scale) < TOL


@pytest.mark.parametrize("set_name,name", REFUSED)
def test_what_mrmgen_cannot_build_is_refused_with_the_recorded_key(set_name, name):
    a = _assembly(set_name, name)
    if "refusal" in a:
        want, modules = a["refusal"], a["modules"]
    else:
        want = a["refusal_without_override"]
        drop = lambda e: {k: v for k, v in e.items() if k != "rotor_inertia"} if isinstance(e, dict) else e  # noqa: E731
        modules = [drop(e) for e in a["modules"]]
    with pytest.raises(ConfigError) as err:
        from_dict(_config(set_name, a, modules), source=str(ROOT / "arm.toml"))
    assert err.value.key == want["key"] and err.value.file == str(_database(set_name))


@pytest.mark.parametrize("name", ["improv6", "improv4"])
def test_generated_kinematics_match_timor(name):
    """The generated CasADi fk and Jacobian of the bundled examples against Timor's tool point."""
    from mrmgen.config import load
    from mrmgen.derivation import derive_model, model_functions

    a = _assembly("IMPROV", name)
    chain = load(ROOT / "examples" / f"{name}.toml")
    mf = model_functions(derive_model(chain))
    for s in a["samples"]:
        q = np.array(s["q"])
        assert _nrel(np.array(mf["fk"](q)).ravel(), np.array(s["tool_pose"])[:3, 3]) < TOL
        assert _nrel(np.array(mf["jacobian"](q)), np.array(s["jacobian"])[:3]) < TOL
