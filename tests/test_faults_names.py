"""Names: what the configuration accepts is what CasADi and C accept, and no URDF name can inject
TOML into an imported configuration (issue 11, 5c)."""

from __future__ import annotations

import json
import tomllib
from xml.sax.saxutils import quoteattr

import casadi as ca
import pytest
from conftest import base_config, run_cli, to_toml
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from mrmgen.config import MAX_NAME_LENGTH, ConfigError, from_dict
from mrmgen.urdf import import_urdf

FUNCTIONS = ("idc", "friction", "friction_regressor", "subsystem", "fk", "jacobian", "known_dynamics", "kinematics")


def _with_robot_name(name):
    data = base_config()
    data["robot"]["name"] = name
    return data


@pytest.mark.parametrize("name", ["arm\n", "arm_", "a__b", "_x", "null", "jac", "hess", "a" * 65, "a" * 300, "2a"])
def test_robot_names_casadi_or_c_refuse_exit_2(write_config, name):
    # json.dumps: a TOML basic string with the newline escaped
    p = write_config(to_toml(_with_robot_name("PLACEHOLDER")).replace('"PLACEHOLDER"', json.dumps(name)))
    r = run_cli("generate", p, "-o", p.parent / "out")
    assert r.returncode == 2 and "Traceback" not in r.stderr, r.stderr
    assert "robot.toml: robot.name:" in r.stderr and r.stderr.count("\n") == 1, r.stderr
    assert not (p.parent / "out").exists()


@pytest.mark.parametrize("name", ["j1\n", "j" * 65, "j-1", "1j"])
def test_joint_names_refused(name):
    data = base_config()
    data["joints"][1]["name"] = name
    with pytest.raises(ConfigError, match=r"joints\[1\]\.name"):
        from_dict(data)


@pytest.mark.parametrize("name", ["arm", "a1_b2", "A" * MAX_NAME_LENGTH, "x_1_y"])
def test_good_robot_names_generate(tmp_path, write_config, name):
    p = write_config(_with_robot_name(name))
    r = run_cli("generate", p, "-o", tmp_path / "out")
    assert r.returncode == 0, r.stderr


@settings(max_examples=300, deadline=None)
@given(st.text(alphabet="abAZ09_\n -$", min_size=0, max_size=70))
def test_every_accepted_robot_name_is_a_casadi_name(name):
    try:
        chain = from_dict(_with_robot_name(name))
    except ConfigError as exc:
        assert "robot.name" in str(exc)
        return
    assert len(chain.name) <= MAX_NAME_LENGTH
    for short in FUNCTIONS:
        assert ca.Function.check_name(f"{chain.name}_{short}"), chain.name
    assert ca.Function.check_name(f"{chain.name}_model")


def _urdf(robot: str, tip: str, finger_joint: str, finger_link: str) -> str:
    inertial = (
        '<inertial><mass value="1"/><origin xyz="0.1 0 0"/>'
        '<inertia ixx="1e-3" iyy="1e-3" izz="1e-3" ixy="0" ixz="0" iyz="0"/></inertial>'
    )

    def esc(s):  # an XML attribute; newlines as character references, so the parser keeps them
        return quoteattr(s, {"\n": "&#10;", "\r": "&#13;", "\t": "&#9;"})

    return f"""<robot name={esc(robot)}>
  <link name="base"/>
  <link name={esc(tip)}>{inertial}</link>
  <link name={esc(finger_link)}>{inertial}</link>
  <joint name="j1" type="revolute"><parent link="base"/><child link={esc(tip)}/><axis xyz="0 0 1"/>
    <limit lower="-3" upper="3" effort="10" velocity="5"/></joint>
  <joint name={esc(finger_joint)} type="revolute"><parent link={esc(tip)}/><child link={esc(finger_link)}/>
    <origin xyz="0.2 0 0"/><axis xyz="0 1 0"/><limit lower="-3" upper="3" effort="10" velocity="5"/></joint>
</robot>
"""


def _keys(data, prefix=""):
    out = set()
    for k, v in data.items():
        out.add(prefix + k)
        if isinstance(v, dict):
            out |= _keys(v, prefix + k + ".")
        elif isinstance(v, list) and v and isinstance(v[0], dict):
            for item in v:
                out |= _keys(item, prefix + k + ".")
    return out


# import-urdf also writes the motor torque limits estimated from the URDF's <limit effort>
EXPECTED_KEYS = _keys(tomllib.loads(to_toml(base_config()))) | {
    "robot.gravity",
    "joints.origin_rpy",
    "controller",
    "controller.torque_limit",
}


def test_newline_names_do_not_inject_toml(tmp_path):
    urdf = tmp_path / "evil.urdf"
    urdf.write_text(_urdf("evil", "tool\n[robot]", "finger\nx = 1", "pad\n[tool]\norigin_xyz = [9, 9, 9]"))
    keep = tmp_path / "keep.toml"
    keep.write_text("# mine\n")
    r = run_cli("import-urdf", urdf, "--base", "base", "--tip", "tool\n[robot]", "-o", keep)
    assert r.returncode == 2 and "--force" in r.stderr and keep.read_text() == "# mine\n"  # kept
    r = run_cli(
        "import-urdf", urdf, "--base", "base", "--tip", "tool\n[robot]", "-o", keep, "--force", "--tool", "0", "0", "0"
    )
    assert r.returncode == 0, r.stderr
    data = tomllib.loads(keep.read_text())
    assert _keys(data) <= EXPECTED_KEYS, _keys(data) - EXPECTED_KEYS
    assert data["tool"]["origin_xyz"] == [0.0, 0.0, 0.0]  # the one given, not the injected [9, 9, 9]
    from_dict(data)


@settings(max_examples=40, deadline=None, suppress_health_check=[HealthCheck.function_scoped_fixture])
@given(
    names=st.lists(
        st.text(
            alphabet=st.sampled_from(list("ab[]=#\"'\\ \n\r\t.{}") + ["\u00e9", "\u2028"]), min_size=1, max_size=12
        ),
        min_size=4,
        max_size=4,
        unique=True,
    ).filter(lambda ns: all(n.strip() and n != "base" and n.strip() == n for n in ns))
)
def test_any_urdf_names_give_toml_that_says_only_the_chain(tmp_path, names):
    robot, tip, finger_joint, finger_link = names
    urdf = tmp_path / "any.urdf"
    urdf.write_text(_urdf(robot, tip, finger_joint, finger_link), encoding="utf-8")
    try:
        text = import_urdf(urdf, "base", tip)
    except ConfigError as exc:  # a name the URDF parser itself rejects or changes
        assert str(urdf.name) in str(exc)
        return
    data = tomllib.loads(text)
    assert _keys(data) <= EXPECTED_KEYS
    assert len(data["joints"]) == 1 and data["joints"][0]["name"] == "j1"
    from_dict(data)


def test_import_urdf_output_errors_exit_2_and_keep_the_old_file(tmp_path):
    urdf = tmp_path / "ok.urdf"
    urdf.write_text(_urdf("ok", "tip", "finger", "pad"))
    keep = tmp_path / "keep.toml"
    keep.write_text("# mine\n")
    r = run_cli("import-urdf", urdf, "--base", "base", "--tip", "nosuchlink", "-o", keep)
    assert r.returncode == 2 and "Traceback" not in r.stderr and keep.read_text() == "# mine\n", r.stderr
    folder = tmp_path / "a_folder"
    folder.mkdir()
    r = run_cli("import-urdf", urdf, "--base", "base", "--tip", "tip", "-o", folder)
    assert r.returncode == 2 and "Traceback" not in r.stderr and r.stderr.count("\n") == 1, r.stderr
    r = run_cli("import-urdf", urdf, "--base", "base", "--tip", "tip", "-o", keep / "under_a_file.toml")
    assert r.returncode == 2 and "Traceback" not in r.stderr and keep.read_text() == "# mine\n", r.stderr
    assert sorted(p.name for p in tmp_path.iterdir()) == ["a_folder", "keep.toml", "ok.urdf"]
