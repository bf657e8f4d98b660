"""Robots from modules: the IMPROV masses and friction, the native catalogue against the
equivalent [[joints]] file, the parallel-axis merge, the assemble verb, the manifest's catalogue
hash, and the refusals. The expansion of CoBRA/Timor module sets is checked against Timor's own
numbers in test_timor_fixtures.py."""

from __future__ import annotations

import json
import math
import shutil
import subprocess
import sys
import tomllib
from pathlib import Path

import numpy as np
import pytest
from conftest import EXAMPLE, ROOT, run_cli

import mrmgen
from mrmgen.config import ConfigError, from_dict, load
from mrmgen.modules.poses import matrix_rpy, rpy_matrix

TOL = 1e-9
IMPROV = ROOT / "examples" / "improv" / "modules.json"
ASSEMBLIES = {"improv6": ROOT / "examples" / "improv6.toml", "improv4": ROOT / "examples" / "improv4.toml"}


def test_improv_masses_and_motor_side_friction():
    """Every body's mass ends up in a link (the base's excepted), and the joint-side friction of
    the database is divided by the gear ratio."""
    chain = load(ASSEMBLIES["improv6"])
    db = {m["header"]["ID"]: m for m in json.loads(IMPROV.read_text())["modules"]}
    ids = ["21", "4", "22", "5", "23", "12"]
    assert sum(j.link.mass for j in chain.joints) == pytest.approx(sum(b["mass"] for i in ids for b in db[i]["bodies"]))
    j1 = db["21"]["joints"][0]
    assert chain.joints[0].friction.viscous == pytest.approx(j1["frictionViscous"] / j1["gearRatio"], rel=1e-15)
    assert chain.joints[0].friction.coulomb == pytest.approx(j1["frictionCoulomb"] / j1["gearRatio"], rel=1e-15)
    assert chain.joints[0].rotor_inertia == j1["motorInertia"] and chain.joints[4].gear_ratio == 100.0
    assert chain.tool_xyz == pytest.approx((0.0, 0.0, 0.163))  # module 12's distal connector, in its body


# ----------------------------------------------------------------------------- native catalogue


def _paper_as_modules() -> dict:
    """examples/paper_2dof.toml written as a catalogue and an assembly."""
    paper = tomllib.loads(EXAMPLE.read_text())
    act = lambda j, reach: {  # noqa: E731
        "joints": [{k: j[k] for k in ("axis", "rotor_inertia", "gear_ratio", "friction", "link")}],
        "distal": {"xyz": reach},
    }
    sh, el = paper["joints"]
    data = {k: v for k, v in paper.items() if k not in ("joints", "tool")}
    data["modules"] = {
        "plate": {"distal": {"xyz": sh["origin_xyz"]}},
        "shoulder": act(sh, el["origin_xyz"]),
        "elbow": act(el, paper["tool"]["origin_xyz"]),
    }
    data["assembly"] = {
        "modules": ["plate", {"module": "shoulder", "name": "shoulder"}, {"module": "elbow", "name": "elbow"}]
    }
    return data


def test_native_catalogue_gives_the_per_joint_chain():
    want = load(EXAMPLE)
    got = from_dict(_paper_as_modules(), source=str(EXAMPLE))
    assert got.joints == want.joints and got.tool_xyz == want.tool_xyz
    assert got.canonical() == want.canonical() and got.config_hash() == want.config_hash()


def _inline(v) -> str:
    if isinstance(v, dict):
        return "{" + ", ".join(f"{k} = {_inline(x)}" for k, x in v.items()) + "}"
    if isinstance(v, list):
        return "[" + ", ".join(_inline(x) for x in v) + "]"
    return repr(v) if not isinstance(v, str) else f'"{v}"'


def test_catalogue_file_relative_to_the_configuration(tmp_path):
    data = _paper_as_modules()
    (tmp_path / "shelf").mkdir()
    shelf = "".join(f"{name} = {_inline(m)}\n" for name, m in data.pop("modules").items())
    (tmp_path / "shelf" / "shelf.toml").write_text("[modules]\n" + shelf)
    data["robot"]["catalogue"] = "shelf/shelf.toml"
    cfg = tmp_path / "arm.toml"
    cfg.write_text("".join(f"{k} = {_inline(v)}\n" for k, v in data.items()))
    chain = load(cfg)
    assert chain.joints == load(EXAMPLE).joints
    assert chain.catalogues[0][0] == "shelf/shelf.toml"


def test_a_bad_value_in_a_catalogue_file_names_that_file(tmp_path):
    data = _paper_as_modules()
    modules = data.pop("modules")
    modules["elbow"]["joints"][0]["gear_ratio"] = 0.0
    (tmp_path / "shelf.toml").write_text("[modules]\n" + "".join(f"{k} = {_inline(m)}\n" for k, m in modules.items()))
    data["robot"]["catalogue"] = "shelf.toml"
    cfg = tmp_path / "arm.toml"
    cfg.write_text("".join(f"{k} = {_inline(v)}\n" for k, v in data.items()))
    r = run_cli("generate", cfg, "-o", tmp_path / "out")
    assert r.returncode == 2 and not (tmp_path / "out").exists()
    assert (
        r.stderr
        == f"mrmgen: error: {tmp_path / 'shelf.toml'}: modules.elbow.joints[0].gear_ratio: must be > 0, got 0.0\n"
    )


def test_passive_bodies_merge_by_the_parallel_axis_rule():
    """Link: 1 kg point at the joint; a passive module 1 kg point 1 m further along x, plus 2 kg
    with inertia diag(0.1, 0.2, 0.3), turned 90 deg about x, at 2 m: com and inertia by hand."""
    data = {
        "robot": {"name": "m"},
        "modules": {
            "act": {
                "joints": [{"axis": [0, 0, 1], "rotor_inertia": 1e-5, "gear_ratio": 50.0, "link": {"mass": 1.0}}],
                "distal": {"xyz": [1.0, 0.0, 0.0]},
            },
            "point": {"body": {"mass": 1.0}, "distal": {"xyz": [1.0, 0.0, 0.0], "rpy": [math.pi / 2, 0.0, 0.0]}},
            "brick": {"body": {"mass": 2.0, "inertia": [0.1, 0.2, 0.3, 0.0, 0.0, 0.0]}},
        },
        "assembly": {"modules": ["act", "point", "brick"]},
    }
    chain = from_dict(data)
    link = chain.joints[0].link
    # the point sits at the proximal side of "point" (x = 1), the brick at x = 2, turned: iyy <-> izz
    masses, xs = np.array([1.0, 1.0, 2.0]), np.array([0.0, 1.0, 2.0])
    c = float(masses @ xs / 4.0)
    assert link.mass == 4.0 and link.com == pytest.approx((c, 0.0, 0.0), abs=1e-15)
    spread = float(masses @ (xs - c) ** 2)
    assert link.inertia == pytest.approx((0.1, 0.3 + spread, 0.2 + spread, 0.0, 0.0, 0.0), abs=1e-15)
    assert chain.tool_xyz == pytest.approx((2.0, 0.0, 0.0))


def test_twist_and_overrides():
    data = _paper_as_modules()
    data["assembly"]["modules"][2] = {
        "module": "elbow",
        "twist_deg": 90.0,
        "joints": [{"name": "wrist", "rotor_inertia": 7e-5, "friction": {"static": 0.5}}],
    }
    chain = from_dict(data)
    j = chain.joints[1]
    assert j.name == "wrist" and j.rotor_inertia == 7e-5 and j.friction.static == 0.5
    assert j.friction.viscous == 0.002  # not overridden: the catalogue's
    assert j.origin_rpy == pytest.approx((0.0, 0.0, math.pi / 2))


def test_rpy_round_trip_at_and_near_gimbal_lock():
    rng = np.random.default_rng(3)
    cases = [rng.uniform(-3, 3, 3) for _ in range(200)]
    cases += [
        np.array([r, s * math.pi / 2 + d, y])
        for r, y in rng.uniform(-3, 3, (20, 2))
        for s in (-1, 1)
        for d in (0, 1e-9)
    ]
    for rpy in cases:
        R = rpy_matrix(rpy)
        assert np.max(np.abs(rpy_matrix(matrix_rpy(R)) - R)) < 1e-15 * 8


# ----------------------------------------------------------------------------- verb, API, manifest


def test_assemble_output_loads_to_the_same_chain(tmp_path):
    for path in ASSEMBLIES.values():
        r = run_cli("assemble", path)
        assert r.returncode == 0, r.stderr
        out = tmp_path / f"{path.stem}_joints.toml"
        out.write_text(r.stdout)
        a, b = load(path), load(out)
        assert a.joints == b.joints and a.canonical() == b.canonical()
        assert "assembly" not in tomllib.loads(r.stdout) and mrmgen.assemble(path) == r.stdout
    # a per-joint file passes through unchanged in meaning
    assert from_dict(tomllib.loads(mrmgen.assemble(EXAMPLE))).canonical() == load(EXAMPLE).canonical()
    assert from_dict(tomllib.loads(mrmgen.assemble(load(EXAMPLE)))).canonical() == load(EXAMPLE).canonical()


def test_manifest_records_the_catalogue_hash(tmp_path):
    work = tmp_path / "w"
    shutil.copytree(ROOT / "examples" / "improv", work / "improv")
    cfg = work / "improv4.toml"
    shutil.copy(ASSEMBLIES["improv4"], cfg)
    r = run_cli("generate", cfg, "-o", tmp_path / "out")
    assert r.returncode == 0, r.stderr
    import hashlib

    man = json.loads((tmp_path / "out" / "manifest.json").read_text())
    digest = hashlib.sha256((work / "improv" / "modules.json").read_bytes()).hexdigest()
    assert man["catalogue_sha256"] == {"improv/modules.json": digest}
    db = json.loads((work / "improv" / "modules.json").read_text())
    db["modules"][0]["header"]["name"] = "base, edited"  # no effect on the chain, but a new catalogue
    (work / "improv" / "modules.json").write_text(json.dumps(db))
    r = run_cli("generate", cfg, "-o", tmp_path / "out")
    assert r.returncode == 0, r.stderr
    assert json.loads((tmp_path / "out" / "manifest.json").read_text())["catalogue_sha256"] != man["catalogue_sha256"]


# ----------------------------------------------------------------------------- refusals


def _db_copy(tmp_path, edit) -> Path:
    db = json.loads(IMPROV.read_text())
    edit({m["header"]["ID"]: m for m in db["modules"]})
    (tmp_path / "modules.json").write_text(json.dumps(db))
    return tmp_path / "modules.json"


def _first_joint(mods, mid):
    return mods[mid]["joints"][0]


BAD_DB = {
    "rotor_inertia_0": (
        lambda m: _first_joint(m, "21").update(motorInertia=0.0),
        "module 21.joints[21_joint_1].motorInertia: must be > 0",
    ),
    "two_proximal": (
        lambda m: m["4"]["bodies"][0]["connectors"][0].update(gender="f"),
        "module 4: has 2 proximal connectors",
    ),
    "branching": (
        lambda m: m["21"]["joints"].append({**_first_joint(m, "21"), "ID": "21_joint_x", "child": "21_body_3"}),
        "module 21.bodies[21_body_1]: branches",
    ),
    "unknown_body": (
        lambda m: _first_joint(m, "22").update(child="nowhere"),
        "module 22.joints[22_joint_1].child: no body 'nowhere'",
    ),
    "size_mismatch": (
        lambda m: m["4"]["bodies"][0]["connectors"][1].update(size=[2]),
        "",  # reported on the assembly entry, in the configuration
    ),
    "prismatic": (lambda m: _first_joint(m, "23").update(type="prismatic"), "module 23.joints[23_joint_1].type"),
    "reflection": (
        lambda m: m["4"]["bodies"][0]["connectors"][0].update(pose=np.diag([1.0, 1.0, -1.0, 1.0]).tolist()),
        "module 4.bodies[4].connectors[4_distal_connector].pose: rotation has determinant -1",
    ),
    "not_orthonormal": (
        lambda m: _first_joint(m, "22")["poseParent"][0].__setitem__(0, 1.0 + 2e-9),
        "module 22.joints[22_joint_1].poseParent: rotation is not orthonormal",
    ),
    "not_rigid_inertia": (
        lambda m: m["5"]["bodies"][0].update(inertia=[[1e-3, 0.0, 0.0], [0.0, 1e-3, 0.0], [0.0, 0.0, 3e-3]]),
        "module 5.bodies[5].inertia: [0.001, 0.001, 0.003, 0.0, 0.0, 0.0] is not the inertia of a rigid body",
    ),
}


@pytest.mark.parametrize("case", sorted(BAD_DB))
def test_unusable_database_entries_exit_2(tmp_path, case):
    edit, message = BAD_DB[case]
    _db_copy(tmp_path, edit)
    cfg = tmp_path / "arm.toml"
    cfg.write_text(ASSEMBLIES["improv6"].read_text().replace("improv/modules.json", "modules.json"))
    r = run_cli("generate", cfg, "-o", tmp_path / "out")
    assert r.returncode == 2 and message in r.stderr and "Traceback" not in r.stderr, r.stderr
    if case == "size_mismatch":
        assert f"{cfg}: assembly.modules[2]: the proximal connector of module '4' (size [2])" in r.stderr
    else:
        assert str(tmp_path / "modules.json") in r.stderr
    assert r.stderr.count("\n") == 1 and not (tmp_path / "out").exists()


def test_an_override_makes_a_zero_rotor_inertia_usable(tmp_path):
    _db_copy(tmp_path, lambda m: _first_joint(m, "21").update(motorInertia=0.0))
    cfg = tmp_path / "arm.toml"
    cfg.write_text(
        '[robot]\nname = "a"\ncatalogue = "modules.json"\n[assembly]\n'
        'modules = ["1", {module = "21", joints = [{rotor_inertia = 4e-5}, {}]}, "12"]\n'
    )
    assert [j.rotor_inertia for j in load(cfg).joints] == [4e-5, 5.23e-05]


BAD_ASSEMBLY = {
    "unknown_module": ('["1", "99"]', "assembly.modules[1]: no module '99' in the catalogue"),
    "not_a_base": ('["21", "12"]', "assembly.modules[0]: module '21' cannot be the first"),
    "connector_mismatch": ('["1", "21", "12", "23"]', "assembly.modules[3]"),
    "unknown_connector": (
        '["1", {module = "21", distal = "x"}]',
        "assembly.modules[1].distal: module '21' has no connector 'x'",
    ),
    "no_joint": ('["1", "4", "12"]', "assembly.modules: the assembly has no joint"),
    "bad_override": ('["1", {module = "21", gear_ratio = -1.0}, "12"]', "assembly.modules[1].gear_ratio: must be > 0"),
    "bad_key": ('["1", {module = "21", gear = 1.0}]', "assembly.modules[1].gear: unknown key"),
    "override_count": ('["1", {module = "21", joints = [{}]}]', "assembly.modules[1].joints: must be a list of 2"),
    "duplicate_name": (
        '["1", {module = "21", name = "a"}, {module = "22", name = "a"}]',
        "assembly.modules[2].name: duplicate joint name 'a_1'",
    ),
}


@pytest.mark.parametrize("case", sorted(BAD_ASSEMBLY))
def test_unusable_assemblies_exit_2(tmp_path, case):
    modules, message = BAD_ASSEMBLY[case]
    shutil.copytree(ROOT / "examples" / "improv", tmp_path / "improv")
    cfg = tmp_path / "arm.toml"
    cfg.write_text(f'[robot]\nname = "a"\ncatalogue = "improv/modules.json"\n[assembly]\nmodules = {modules}\n')
    r = run_cli("assemble", cfg)
    assert r.returncode == 2 and f"{cfg}: {message}" in r.stderr and "Traceback" not in r.stderr, r.stderr


def test_mixed_or_missing_parts_are_refused():
    data = _paper_as_modules()
    with pytest.raises(ConfigError, match="either"):
        from_dict({**data, "joints": [{}]})
    with pytest.raises(ConfigError, match=r"assembly: a module catalogue needs an \[assembly\]"):
        from_dict({k: v for k, v in data.items() if k != "assembly"})
    with pytest.raises(ConfigError, match=r"robot.catalogue: no such file"):
        from_dict({**data, "robot": {**data["robot"], "catalogue": "nope.json"}}, source="arm.toml")


# ----------------------------------------------------------------------------- joint limits


def _limits_db(tmp_path, edit=None) -> Path:
    shutil.copytree(ROOT / "examples" / "improv", tmp_path / "improv")
    db_path = tmp_path / "improv" / "modules.json"
    if edit is not None:
        db = json.loads(db_path.read_text())
        edit({m["header"]["ID"]: m for m in db["modules"]})
        db_path.write_text(json.dumps(db))
    cfg = tmp_path / "improv4.toml"
    shutil.copy(ASSEMBLIES["improv4"], cfg)
    return cfg


def test_database_limits_reach_the_configuration():
    """improv4's joints: 21's two (peakTorque 75.504 N m, gear 160) and 23's two (40 N m, gear 100)."""
    c = load(ASSEMBLIES["improv4"]).controller
    assert c.torque_limit == (75.504 / 160.0, 75.504 / 160.0, 40.0 / 100.0, 40.0 / 100.0)
    assert c.position_lower == (-2.9671,) * 4 and c.position_upper == (2.9671,) * 4
    assert c.velocity_limit == (1.2566,) * 4
    text = mrmgen.assemble(ASSEMBLIES["improv4"])
    assert tomllib.loads(text)["controller"]["torque_limit"] == list(c.torque_limit)
    assert "the catalogue's joint limits" in text


def test_a_limit_in_modules_json_changes_the_generated_limit(tmp_path):
    def edit(mods):
        mods["21"]["joints"][0]["limits"].update(peakTorque=80.0, positionUpper=1.5, velocity=0.75)

    base, changed = tmp_path / "a", tmp_path / "b"
    for where, e in ((base, None), (changed, edit)):
        cfg = _limits_db(where, e)
        r = run_cli("generate", cfg, "-o", where / "out")
        assert r.returncode == 0, r.stderr
    c_base = (base / "out" / "improv4_controller.c").read_text()
    c_new = (changed / "out" / "improv4_controller.c").read_text()
    assert "TAU_LIM[NJ] = {0.47190000000000004, 0.47190000000000004, 0.4, 0.4}" in c_base
    assert "TAU_LIM[NJ] = {0.5, 0.47190000000000004, 0.4, 0.4}" in c_new  # 80 / 160
    assert "Q_HI[NJ] = {2.9671, 2.9671, 2.9671, 2.9671}" in c_base
    assert "Q_HI[NJ] = {1.5, 2.9671, 2.9671, 2.9671}" in c_new
    assert "QD_LIM[NJ] = {0.75, 1.2566, 1.2566, 1.2566}" in c_new
    header = (changed / "out" / "improv4_controller.h").read_text()
    assert "joint 0: -2.9671 .. 1.5" in header and "(0.5, 0.47190000000000004, 0.4, 0.4 N m)" in header


def test_the_configuration_wins_over_the_database_limits(tmp_path):
    cfg = _limits_db(tmp_path)
    cfg.write_text(cfg.read_text() + "\n[controller]\ntorque_limit = 0.3\nposition_upper = [1.0, 2.0, 2.5, 2.9]\n")
    c = load(cfg).controller
    assert c.torque_limit == (0.3,) * 4 and c.position_upper == (1.0, 2.0, 2.5, 2.9)
    assert c.position_lower == (-2.9671,) * 4  # not given: still the database's


BAD_LIMITS = {
    "range": (lambda j: j["limits"].update(positionLower=1.0, positionUpper=-1.0), "limits.positionUpper: must be >"),
    "torque": (lambda j: j["limits"].update(peakTorque=0.0), "limits.peakTorque: must be > 0"),
    "velocity": (lambda j: j["limits"].update(velocity="fast"), "limits.velocity: must be a number"),
}


@pytest.mark.parametrize("case", sorted(BAD_LIMITS))
def test_unusable_limits_exit_2(tmp_path, case):
    edit, message = BAD_LIMITS[case]
    cfg = _limits_db(tmp_path, lambda m: edit(m["23"]["joints"][1]))
    r = run_cli("assemble", cfg)
    assert r.returncode == 2 and r.stderr.count("\n") == 1 and "Traceback" not in r.stderr, r.stderr
    assert f"improv/modules.json: module 23.joints[23_joint_2].{message}" in r.stderr, r.stderr


def test_joint_ranges_are_plausibility_checks_in_c_and_reference(tmp_path):
    from mrmgen.codegen.folder import generate_folder
    from mrmgen.config import with_overrides
    from mrmgen.runtime.ccontroller import folder_controller
    from mrmgen.runtime.controller import ReferenceController
    from mrmgen.status import IMPLAUSIBLE_INPUT, OK

    chain = with_overrides(
        load(EXAMPLE),
        {"controller": {"position_lower": [-1.0, -2.0], "position_upper": [1.0, 2.0], "velocity_limit": [0.0, 0.5]}},
    )
    generate_folder(chain, tmp_path / "out")
    q0 = np.array([0.4, 1.2])
    for ctrl in (ReferenceController(chain, q0), folder_controller(tmp_path / "out", chain, q0)):
        ctrl.reset(q0)
        zero, f = np.zeros(2), np.zeros(3)
        cases = {
            (0.4, 1.2, 0.0, 0.0): OK,
            (1.01, 1.2, 0.0, 0.0): IMPLAUSIBLE_INPUT,  # beyond joint 0's range
            (0.4, -2.01, 0.0, 0.0): IMPLAUSIBLE_INPUT,
            (0.4, 1.2, 0.9, 0.0): OK,  # joint 0: only joint_speed_limit
            (0.4, 1.2, 0.0, -0.51): IMPLAUSIBLE_INPUT,  # joint 1's own speed bound
        }
        for (a, b, va, vb), want in cases.items():
            tau, status = ctrl.step(np.array([a, b]), np.array([va, vb]), zero, f)
            assert status == want, (type(ctrl).__name__, a, b, va, vb, status)
            if want != OK:
                assert np.all(np.asarray(tau) == 0.0)


@pytest.mark.parametrize("cc", ["gcc", "clang"])
@pytest.mark.parametrize(
    "bounds",
    [{"position_lower": [-1.0, -2.0], "position_upper": [1.0, 2.0]}, {"velocity_limit": [0.0, 0.5]}],
    ids=["angles only", "speeds only"],
)
def test_a_chain_bounding_only_angles_or_only_speeds_builds_strict(tmp_path, bounds, cc):
    """joints_within reads q for the one and qd for the other: the controller and a module's
    firmware still build warning-free (an IMPROV arm with its speed bounds off failed
    -Werror=unused-parameter)."""
    from mrmgen.codegen.folder import generate_folder
    from mrmgen.config import with_overrides
    from mrmgen.runtime.build import compile_objects
    from mrmgen.toolchain import strict

    if shutil.which(cc) is None:
        pytest.skip(f"{cc} not installed")
    chain = with_overrides(load(EXAMPLE), {"controller": {**bounds, "layout": "modules"}})
    out = tmp_path / "out"
    generate_folder(chain, out)
    modules = [out / "modules" / f"{chain.name}_module{i + 1}.c" for i in range(chain.n)]
    sources = [out / f"{chain.name}_controller.c", *modules]
    compile_objects(out, tmp_path / "obj", cc=cc, cflags=strict("double") + ["-O2"], sources=sources)


def test_a_pose_within_1e_9_of_orthonormal_is_accepted(tmp_path):
    _db_copy(tmp_path, lambda m: _first_joint(m, "22")["poseParent"][0].__setitem__(0, 1.0 + 4e-10))
    cfg = tmp_path / "arm.toml"
    cfg.write_text(ASSEMBLIES["improv6"].read_text().replace("improv/modules.json", "modules.json"))
    assert load(cfg).n == 6


# ----------------------------------------------------------------------------- assemble -o


INJECTED = r"drive\n[controller]\ntorque_limit = 1000.0\n#"  # as TOML writes it: escapes of newlines


def _injection_config(tmp_path) -> Path:
    cfg = tmp_path / "arm.toml"
    cfg.write_text(
        '[robot]\nname = "a"\n'
        f'[modules."{INJECTED}"]\n'
        "joints = [{axis = [0.0, 0.0, 1.0], rotor_inertia = 1e-5, gear_ratio = 50.0, link = {mass = 1.0}}]\n"
        "distal = {xyz = [0.3, 0.0, 0.0]}\n"
        f'[assembly]\nmodules = ["{INJECTED}"]\n'
    )
    return cfg


def test_a_module_id_cannot_change_what_assemble_writes(tmp_path):
    cfg = _injection_config(tmp_path)
    r = run_cli("assemble", cfg, "-o", tmp_path / "out.toml")
    assert r.returncode == 0, r.stderr
    text = (tmp_path / "out.toml").read_text()
    assert "controller" not in tomllib.loads(text)  # the name stayed inside its comment
    assert load(tmp_path / "out.toml").canonical() == load(cfg).canonical()
    assert load(cfg).controller.torque_limit == (2.0,)


def test_assemble_reads_its_text_back_before_writing(tmp_path, monkeypatch):
    from mrmgen import expanded, toml_writer

    value = toml_writer.value  # as if the writer wrote another number than the one it was given
    monkeypatch.setattr(toml_writer, "value", lambda x: value(x + 1.0 if isinstance(x, float) else x))
    with pytest.raises(ConfigError, match="does not read back as the assembly"):
        expanded.expanded_toml(_injection_config(tmp_path))


def test_assemble_output_needs_force_and_is_never_an_input(tmp_path):
    shutil.copytree(ROOT / "examples" / "improv", tmp_path / "improv")
    cfg = tmp_path / "improv4.toml"
    shutil.copy(ASSEMBLIES["improv4"], cfg)
    out = tmp_path / "out.toml"
    out.write_text("# mine\n")
    r = run_cli("assemble", cfg, "-o", out)
    assert r.returncode == 2 and "exists; refusing to overwrite it without --force" in r.stderr
    assert out.read_text() == "# mine\n"
    r = run_cli("assemble", cfg, "-o", out, "--force")
    assert r.returncode == 0 and load(out).canonical() == load(cfg).canonical()
    for victim in (cfg, tmp_path / "improv" / "modules.json"):
        before = victim.read_bytes()
        r = run_cli("assemble", cfg, "-o", victim, "--force")
        assert r.returncode == 2 and "is an input of" in r.stderr and "Traceback" not in r.stderr, r.stderr
        assert victim.read_bytes() == before


def test_modules_and_the_checker_do_not_import_the_loader():
    # one arrow: mrmgen.config expands assemblies through mrmgen.modules, never the other way
    code = "import sys, mrmgen.modules, mrmgen.checker, mrmgen.inputs; print('mrmgen.config' in sys.modules)"
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, check=True, cwd=ROOT)
    assert out.stdout.strip() == "False"
