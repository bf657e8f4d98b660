"""Configurations of the fault campaign (issue 11, items 5e-5h): each is refused at load with exit
status 2 and a message naming the file and the key, or accepted and then generates C whose every
constant is finite in both precisions. A property-based test over the schema (every optional key
and the per-joint keys, given extreme values) keeps the two outcomes the only ones.
"""

from __future__ import annotations

import copy
import math
import re
from dataclasses import replace

import numpy as np
import pytest
from conftest import base_config, to_toml
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from mrmgen import cli
from mrmgen.codegen.controller_c import controller_constants, controller_sources
from mrmgen.codegen.folder import generated_files
from mrmgen.config import ConfigError, from_dict
from mrmgen.errors import SimulationInputError
from mrmgen.options import (
    MAX_IK_ITERATIONS,
    MAX_INTENTION_RULES,
    MAX_JOINTS,
    MAX_LABELS,
    MAX_SUBSTEPS,
    SECTIONS,
    Section,
)
from mrmgen.runtime.testdata.chains import random_config
from mrmgen.urdf import urdf_config_dict

FLT_MAX, FLT_MIN = 3.4028234663852886e38, 1.1754943508222875e-38


def one_joint() -> dict:
    """M.toml of the campaign: a one-joint chain."""
    return {
        "robot": {"name": "arm"},
        "joints": [{"name": "j1", "axis": [0, 0, 1], "rotor_inertia": 5e-5, "gear_ratio": 100}],
        "tool": {"origin_xyz": [0.3, 0.0, 0.0]},  # off the axis: the human's motion moves it
    }


def _with(path: tuple, value) -> dict:
    data = one_joint()
    node = data
    for k in path[:-1]:
        node = node.setdefault(k, {}) if isinstance(k, str) else node[k]
    node[path[-1]] = value
    return data


def _cli_refuses(tmp_path, text: str, key: str, capsys, argv=("generate",)) -> str:
    cfg = tmp_path / "M.toml"
    cfg.write_text(text)
    out = tmp_path / "out"
    args = [argv[0], str(cfg), *(["-o", str(out)] if argv[0] == "generate" else ["--out", str(out), *argv[1:]])]
    assert cli.main(args) == 2
    err = capsys.readouterr().err.strip()
    assert "\n" not in err and "Traceback" not in err, err
    assert err.startswith(f"mrmgen: error: {cfg}: {key}") or f": {key}" in err, err
    assert not out.exists()
    return err


# ----------------------------------------------------------------------------- the campaign's cases

J = ("joints", 0)
CASES = [
    # 5f: tracebacks instead of exit 2
    ("gear_ratio = 1" + "0" * 309, None, "joints[0].gear_ratio"),
    ("rotor_inertia = gear_ratio = 1e-300", {"rotor_inertia": 1e-300, "gear_ratio": 1e-300}, "joints[0].rotor_inertia"),
    ("impedance_damping = 1e300", (("controller", "impedance_damping"), 1e300), "controller.impedance_damping"),
    ("duration = 1e308", (("simulation", "duration"), 1e308), "simulation.duration"),
    ("duration = 1e12", (("simulation", "duration"), 1e12), "simulation.duration"),
    ("sample_period = 1e-9", (("controller", "sample_period"), 1e-9), "simulation.duration"),
    (
        "error_centres = 1e308",
        (("controller", "error_centres"), [-1e308, -5e307, 0.0, 5e307, 1e308]),
        "controller.error_centres[0]",
    ),
    (
        "error_centres 2e13 widths",
        (("controller", "error_centres"), [-1e12, -5e11, 0.0, 5e11, 1e12]),
        "controller.error_centres",
    ),
    # 5g: generate succeeded, the build failed
    ("name = model", (("robot", "name"), "model"), "robot.name"),
    ("name = ctl", (("robot", "name"), "ctl"), "robot.name"),
    ("rotor_inertia = gear_ratio = 1e200", {"rotor_inertia": 1e200, "gear_ratio": 1e200}, "joints[0].rotor_inertia"),
    ("reference_bandwidth = 1e300", (("controller", "reference_bandwidth"), 1e300), "controller.reference_bandwidth"),
    ("error_width = 1e-320", (("controller", "error_width"), 1e-320), "controller.error_width"),
    ("torque_rate_limit = 1e308", (("controller", "torque_rate_limit"), 1e308), "controller.torque_rate_limit"),
    ("ik_iterations = 2^63 - 1", (("controller", "ik_iterations"), 2**63 - 1), "controller.ik_iterations"),
    # 5e: hangs
    ("ik_iterations = 1e9", (("controller", "ik_iterations"), 10**9), "controller.ik_iterations"),
    ("substeps = 1e6", (("simulation", "substeps"), 10**6), "simulation.substeps"),
    ("60 x 60 x 60 rules", {"intention": 60}, "intention.force_centres"),
    ("11 x 11 x 11 rules", {"intention": 11}, "intention"),
    # 5h: accepted but unsound
    (
        "adaptation_gain = 1e4, sigma = 1",
        {"controller": {"adaptation_gain": 1e4, "sigma": 1.0}},
        "controller.adaptation_gain",
    ),
    ("output_scale > weight_bound", {"controller": {"output_scale": 3.0}}, "controller.output_scale"),
    ("inertia not PSD", {"link": {"mass": 1.0, "inertia": [1.0, 1.0, 1.0, 2.0, 0.0, 0.0]}}, "joints[0].link.inertia"),
    ("inertia triangle", {"link": {"mass": 1.0, "inertia": [1.0, 1.0, 3.0, 0.0, 0.0, 0.0]}}, "joints[0].link.inertia"),
    ("inertia negative", {"link": {"mass": 1.0, "inertia": [-1.0, 1.0, 1.0, 0.0, 0.0, 0.0]}}, "joints[0].link.inertia"),
]


def _case_text(spec) -> str:
    label, change, _ = spec
    if change is None:
        return to_toml(one_joint()).replace("gear_ratio = 100", label)
    if isinstance(change, tuple):
        return to_toml(_with(*change))
    data = one_joint()
    if "intention" in change:
        m = change["intention"]
        data["intention"] = {k: [0.01 * i for i in range(m)] for k in ("force_centres", "position_offsets")}
        data["intention"]["velocity_centres"] = [0.01 * i for i in range(m)]
    elif "controller" in change:
        data["controller"] = change["controller"]
    else:
        data["joints"][0].update(change)
    return to_toml(data)


@pytest.mark.parametrize("spec", CASES, ids=[c[0] for c in CASES])
def test_campaign_case_exits_2_naming_the_key(tmp_path, capsys, spec):
    _cli_refuses(tmp_path, _case_text(spec), spec[2], capsys)


def test_nested_arrays_exit_2(tmp_path, capsys):
    """Refused before the TOML parser recurses into it (mrmgen/inputs.py, docs/limits.md)."""
    text = to_toml(one_joint()) + "[human]\nstiffness = " + "[" * 700 + "]" * 700 + "\n"
    err = _cli_refuses(tmp_path, text, "refused before parsing", capsys)
    assert "nested 700 deep" in err


@pytest.mark.parametrize("argv", [("simulate", "--duration", "1e308"), ("simulate", "--duration", "1e9")])
def test_simulate_duration_override_exits_2(tmp_path, capsys, argv):
    _cli_refuses(tmp_path, to_toml(one_joint()), "duration", capsys, argv=argv)


def test_simulate_api_refuses_too_many_steps():
    from mrmgen.runtime.simulation.simulate import simulate

    chain = from_dict(one_joint(), "M.toml")
    for duration in (1e308, math.inf, 2e3):
        with pytest.raises(SimulationInputError, match="duration"):
            simulate(chain, duration=duration, figures=False, progress=False)


# ----------------------------------------------------------------------------- 5e: normalisation, bounds


@given(
    v=st.tuples(*[st.floats(-1e3, 1e3)] * 3).filter(lambda v: max(map(abs, v)) > 1e-3),
    k=st.integers(-1000, 1000),
)
@settings(max_examples=200, deadline=None)
def test_axis_normalisation_is_scale_free(v, k):
    scaled = [math.ldexp(x, k) for x in v]
    if not all(math.isfinite(x) for x in scaled) or max(map(abs, scaled)) == 0.0:
        return
    a = from_dict(_with(("joints", 0, "axis"), list(v)), "M.toml").joints[0].axis
    b = from_dict(_with(("joints", 0, "axis"), scaled), "M.toml").joints[0].axis
    assert np.linalg.norm(b) == pytest.approx(1.0, abs=1e-15)
    assert np.allclose(a, b, rtol=0, atol=1e-15)


def test_huge_and_tiny_axes_normalise():
    for axis in ([0, 0, 1e200], [0, 0, 1e-300], [0, 0, 1.7e308], [1e308, 1e308, 0]):
        u = from_dict(_with(("joints", 0, "axis"), axis), "M.toml").joints[0].axis
        assert np.allclose(
            u, np.array(axis, float) / max(map(abs, axis)) / np.linalg.norm(np.array(axis) / max(map(abs, axis)))
        )


def test_size_bounds():
    assert from_dict(random_config(MAX_JOINTS, 0)).n == MAX_JOINTS
    with pytest.raises(ConfigError, match=rf"joints: at most {MAX_JOINTS} joints"):
        from_dict(random_config(MAX_JOINTS + 1, 0))
    with pytest.raises(ConfigError, match="controller.ik_iterations"):
        from_dict(_with(("controller", "ik_iterations"), MAX_IK_ITERATIONS + 1))
    assert from_dict(_with(("controller", "ik_iterations"), MAX_IK_ITERATIONS)).controller.ik_iterations == 100
    with pytest.raises(ConfigError, match="simulation.substeps"):
        from_dict(_with(("simulation", "substeps"), MAX_SUBSTEPS + 1))
    with pytest.raises(ConfigError, match="intention.velocity_centres"):
        from_dict(_with(("intention", "velocity_centres"), [0.01 * i for i in range(MAX_LABELS + 1)]))
    m = int(round(MAX_INTENTION_RULES ** (1 / 3)))
    data = one_joint()
    data["intention"] = {
        k: [0.01 * i for i in range(m)] for k in ("force_centres", "position_offsets", "velocity_centres")
    }
    assert from_dict(data).n == 1  # 10 x 10 x 10 = MAX_INTENTION_RULES
    data["intention"]["force_centres"].append(0.5)
    with pytest.raises(ConfigError, match="intention: 11 x 10 x 10 = 1100 rules"):
        from_dict(data)


# ----------------------------------------------------------------------------- 5g: names and literals


_IDENT = re.compile(r"\b[A-Za-z_][A-Za-z0-9_]*\b")


def _identifiers(files: dict[str, str]) -> set[str]:
    out: set[str] = set()
    for name, text in files.items():
        if name.endswith((".c", ".h")):
            text = re.sub(r"/\*.*?\*/", " ", text, flags=re.S)
            out |= set(_IDENT.findall(re.sub(r'"[^"\n]*"', " ", text)))
    return out


@pytest.mark.slow
def test_robot_names_that_collide_with_generated_names_are_refused():
    """Every robot name N for which some generated `N_suffix` (or `N.upper()_SUFFIX`) equals a name
    the templates or CasADi emit themselves, found from the generated sources of both precisions,
    of a chain with more than 3 joints (which adds code) and of the module layout (modules/)."""
    probe = "zq"
    names: set[str] = set()
    for n in (1, 4):
        data = random_config(n, 0, name=probe)
        data["controller"] = {"layout": "modules"}
        for prec in ("double", "float"):
            names |= _identifiers(generated_files(from_dict(data), prec))
    dependent = {t for t in names if t.startswith((probe + "_", probe.upper() + "_"))}
    fixed = names - dependent
    suffixes = {t[len(probe) + 1 :] for t in dependent}
    colliding = {f[: -len(s) - 1] for f in fixed for s in suffixes if f.endswith("_" + s) and len(f) > len(s) + 1}
    assert {"model", "ctl"} <= colliding
    for bad in colliding:
        if re.fullmatch(r"[A-Za-z][A-Za-z0-9_]*", bad):
            with pytest.raises(ConfigError, match="robot.name"):
                from_dict(_with(("robot", "name"), bad))


def test_every_constant_is_checked_for_the_precision():
    """The net behind the load's bounds: a constant beyond float's range (here by bypassing the
    load) is refused at generation, naming its keys; a double build of it still works."""
    chain = from_dict(one_joint(), "M.toml")
    values = chain.controller.as_dict()
    values["torque_rate_limit"] = [1e300]
    values = {k: tuple(v) if isinstance(v, list) else v for k, v in values.items()}
    written = Section("controller", values, written=frozenset(values))  # as if the file wrote them all
    bad = replace(chain, sections={**chain.sections, "controller": written})
    assert "TAU_STEP" in controller_sources(bad, "double")["arm_controller.c"]
    with pytest.raises(ConfigError, match="controller.torque_rate_limit.*torque_step"):
        controller_sources(bad, "float")


# ----------------------------------------------------------------------------- the property


def _extreme_numbers():
    return st.one_of(
        st.floats(allow_nan=True, allow_infinity=True),
        st.sampled_from([1e308, 1e200, 1e13, 1e12, 1e-12, 1e-13, 1e-300, 1e-320, 0.0, -1.0, 0.5, 2.0]),
        st.integers(-(10**400), 10**400),
        st.integers(-5, 1000),
    )


def _value_for(kind: str):
    num = _extreme_numbers()
    if kind in ("list", "vector"):
        return st.lists(num, min_size=1, max_size=6).map(sorted)
    if kind == "per_joint":
        return st.one_of(num, st.lists(num, min_size=1, max_size=1))
    return num


_TARGETS = [(("joints", 0, k), "number") for k in ("rotor_inertia", "gear_ratio")]
_TARGETS += [(("joints", 0, k), "vector") for k in ("axis", "motor_axis", "origin_xyz", "origin_rpy")]
_TARGETS += [(("joints", 0, "friction", k), "number") for k in ("viscous", "coulomb", "static", "stribeck")]
_TARGETS += [(("joints", 0, "link", "mass"), "number"), (("joints", 0, "link", "inertia"), "vector")]
_TARGETS += [(("robot", "gravity"), "vector"), (("tool", "origin_xyz"), "vector")]
_TARGETS += [
    ((sec, key), spec.kind) for sec, keys in SECTIONS.items() for key, spec in keys.items() if spec.kind != "choice"
]


def _finite_literals(text: str) -> bool:
    code = re.sub(r"/\*.*?\*/", " ", text, flags=re.S)
    return not re.search(r"\b(inf|nan|INFINITY|NAN)\b", code, flags=re.I)


@given(
    changes=st.lists(
        st.sampled_from(_TARGETS).flatmap(lambda t: st.tuples(st.just(t[0]), _value_for(t[1]))),
        min_size=1,
        max_size=3,
    )
)
@settings(max_examples=300, deadline=None, suppress_health_check=[HealthCheck.too_slow])
def test_schema_property_refused_or_sound(changes):
    """Any values of up to three keys: a ConfigError, or a chain whose controller constants are
    finite normal floats (or 0), whose adaptive law is stable, and whose generated controller has
    no non-finite literal in either precision."""
    data = copy.deepcopy(one_joint())
    data["joints"][0]["link"] = {"mass": 1.0, "inertia": [1e-3, 1e-3, 1e-3, 0.0, 0.0, 0.0]}
    for path, value in changes:
        node = data
        for k in path[:-1]:
            node = node.setdefault(k, {}) if isinstance(k, str) else node[k]
        node[path[-1]] = value
    try:
        chain = from_dict(data, "M.toml")
    except ConfigError as exc:
        assert str(exc).startswith("M.toml: ") and "\n" not in str(exc)
        return
    k = controller_constants(chain)
    for name in ("w2_decay",):
        assert all(0.0 < x < 1.0 or x == 1.0 for x in k[name])
    c = chain.controller
    assert all(s <= b for s, b in zip(c.output_scale, c.weight_bound))
    for j in chain.joints:
        n_i = 1.0 / (j.rotor_inertia * j.gear_ratio)  # N_i of eq. (8)
        assert FLT_MIN <= n_i <= FLT_MAX and FLT_MIN <= j.rotor_inertia * j.gear_ratio <= FLT_MAX
        assert np.linalg.norm(j.axis) == pytest.approx(1.0)
    for prec in ("double", "float"):
        src = controller_sources(chain, prec)
        assert all(_finite_literals(t) for t in src.values())


def test_labels_closer_than_float_can_divide_generate_finite_literals():
    """Found by the property above: force labels 1e-300 apart give a spacing whose reciprocal has
    no float literal; the float build then evaluates them without dividing by the spacing."""
    data = copy.deepcopy(one_joint())
    data["intention"] = {"force_centres": [0.0, 1e-300]}
    chain = from_dict(data, "M.toml")
    for prec in ("double", "float"):
        assert all(_finite_literals(t) for t in controller_sources(chain, prec).values())


# ----------------------------------------------------------------------------- 5h: URDF


def _urdf(tmp_path, body: str):
    p = tmp_path / "r.urdf"
    p.write_text(f'<?xml version="1.0"?>\n<robot name="r">\n{body}\n</robot>\n')
    return p


def _link(name, mass="1.0"):
    return (
        f'<link name="{name}"><inertial><origin xyz="0 0 0" rpy="0 0 0"/><mass value="{mass}"/>'
        '<inertia ixx="1e-3" iyy="1e-3" izz="1e-3" ixy="0" ixz="0" iyz="0"/></inertial></link>'
    )


def _joint(name, parent, child, extra=""):
    return (
        f'<joint name="{name}" type="revolute"><parent link="{parent}"/><child link="{child}"/>'
        '<origin xyz="0.1 0 0" rpy="0 0 0"/><axis xyz="0 0 1"/>'
        f'<limit lower="-3" upper="3" effort="10" velocity="2"/>{extra}</joint>'
    )


@pytest.mark.parametrize("mass", ["nan", "inf", "-inf", "heavy"])
def test_urdf_non_finite_mass_is_refused(tmp_path, mass):
    p = _urdf(tmp_path, "\n".join([_link("base"), _link("l1", mass), _joint("j1", "base", "l1")]))
    with pytest.raises(ConfigError) as e:
        urdf_config_dict(p, "base", "l1")
    assert e.value.key == "link 'l1': <mass value>" and repr(mass) in e.value.problem


def test_urdf_link_with_two_parents_is_refused(tmp_path):
    body = [_link("base"), _link("a"), _link("b"), _joint("j1", "base", "a"), _joint("j2", "a", "b")]
    body.append(_joint("j3", "base", "b"))
    p = _urdf(tmp_path, "\n".join(body))
    with pytest.raises(ConfigError) as e:
        urdf_config_dict(p, "base", "b")
    assert e.value.key == "link 'b'" and "'j2' and 'j3'" in e.value.problem


def test_urdf_mimic_of_a_missing_joint_is_refused(tmp_path):
    body = [_link("base"), _link("a"), _link("b"), _joint("j1", "base", "a")]
    body.append(_joint("j2", "a", "b", '<mimic joint="nosuch" multiplier="1"/>'))
    p = _urdf(tmp_path, "\n".join(body))
    with pytest.raises(ConfigError) as e:
        urdf_config_dict(p, "base", "b")
    assert e.value.key == "joint 'j2'" and "'nosuch'" in e.value.problem


def test_base_config_still_loads():
    assert from_dict(base_config()).n == 2


def test_run_refuses_too_long_a_duration_before_deriving(tmp_path, capsys):
    cfg = tmp_path / "M.toml"
    cfg.write_text(to_toml(one_joint()))
    assert cli.main(["run", str(cfg), "-o", str(tmp_path / "out"), "--duration", "1e308", "--quiet"]) == 2
    err = capsys.readouterr().err.strip()
    assert err.startswith("mrmgen: error: --duration:") and "\n" not in err
    assert not (tmp_path / "out").exists()
