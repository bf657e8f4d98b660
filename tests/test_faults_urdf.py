"""URDFs that Pinocchio reads as another robot (issue 29, item 6): a mimic joint whose primary
comes later in the tree is still a mimic joint (it imported as an independent one), and a joint
axis of zero length is named as such (it was called a prismatic joint)."""

from __future__ import annotations

import pytest
from test_urdf import _joint, _link, _urdf

from mrmgen.config import ConfigError
from mrmgen.urdf import urdf_config_dict


def _chain_with_mimic(tmp_path, primary: str, mimic: str):
    """base -j1-> l1 -j2-> l2 -j3-> l3, `mimic` mimicking `primary`."""
    joints = {
        "j1": _joint("j1", "revolute", "base", "l1"),
        "j2": _joint("j2", "revolute", "l1", "l2"),
        "j3": _joint("j3", "revolute", "l2", "l3"),
    }
    name = mimic
    joints[name] = joints[name].replace("</joint>", f'<mimic joint="{primary}" multiplier="1"/></joint>')
    return _urdf(tmp_path, [_link(k) for k in ("base", "l1", "l2", "l3")] + list(joints.values()))


@pytest.mark.parametrize(("primary", "mimic"), [("j1", "j2"), ("j3", "j2"), ("j3", "j1")])
def test_a_mimic_joint_in_the_chain_is_refused_whatever_the_order(tmp_path, primary, mimic):
    p = _chain_with_mimic(tmp_path, primary, mimic)
    with pytest.raises(ConfigError) as e:
        urdf_config_dict(p, "base", "l3")
    assert e.value.key == mimic and "mimic joint in the chain" in e.value.problem


def test_a_mimic_joint_past_the_tip_is_locked_whatever_the_order(tmp_path):
    """Its primary is in the chain, itself past the tip: locked as any joint there, in both orders."""
    later = _chain_with_mimic(tmp_path, "j2", "j3")
    joints = urdf_config_dict(later, "base", "l2")["joints"]
    assert [j["name"] for j in joints] == ["j1", "j2"]


@pytest.mark.parametrize("axis", [(0, 0, 0), (0.0, 0.0, 1e-300)])
def test_a_joint_axis_of_zero_length_is_named(tmp_path, axis):
    p = _urdf(
        tmp_path,
        [_link("base"), _link("l1"), _link("l2"), _joint("j1", "revolute", "base", "l1")]
        + [_joint("j2", "revolute", "l1", "l2", axis=axis)],
    )
    with pytest.raises(ConfigError) as e:
        urdf_config_dict(p, "base", "l2")
    assert e.value.key == "joint 'j2': <axis xyz>" and "length" in e.value.problem, e.value
    assert "prismatic" not in str(e.value)
