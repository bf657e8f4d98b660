"""Safe on the physical robot (docs/explanation/model.md, section 9, docs/safety.md): the interaction paths of
controller and plant, the simulation's verdict, and the warnings with the numbers behind them.

The 2 x 2 matrix (law x plant) runs 10 s of the bundled example per cell: one period of its
0.1 Hz intended motion, so that the acceptance windows (estimate after the first third, force
over the last fifth) see the human move both ways. 30 s gives the same verdicts, the ratios
within 16 % (docs/safety.md, measured with benchmarks/interaction_paths.py).
"""

from __future__ import annotations

import json
import shutil
import tomllib

import numpy as np
import pytest
from conftest import EXAMPLE, run_cli

from mrmgen.codegen.folder import generate_folder
from mrmgen.config import from_dict, load, with_overrides
from mrmgen.hazards import PATH_SINGULAR_VALUE_M, TOOL_AXIS_DISTANCE_M, tool_axis_distance
from mrmgen.runtime.ccontroller import CController, build_c_controller
from mrmgen.runtime.simulation.metrics import (
    ACCEPT_FORCE_RATIO,
    ACCEPT_INTENTION_RATIO,
    ACCEPT_SATURATION_FRACTION,
    metrics,
)
from mrmgen.runtime.simulation.simulate import run

pytestmark = pytest.mark.skipif(shutil.which("gcc") is None, reason="needs gcc")

MATRIX_S = 10.0
PATHS = ("link", "motor")


@pytest.fixture(scope="module")
def chain():
    return load(EXAMPLE)


def _paths(chain, law: str, plant: str):
    return with_overrides(chain, {"controller": {"interaction_path": law}, "plant": {"interaction_path": plant}})


@pytest.fixture(scope="module")
def libs(chain, tmp_path_factory):
    """The example's generated controller per law (the plant's path is simulation-only)."""
    q0 = chain.simulation.initial_position
    return {
        law: build_c_controller(_paths(chain, law, "link"), q0, work_dir=tmp_path_factory.mktemp(law)).lib
        for law in PATHS
    }


def _run(chain, libs, law, plant, duration=MATRIX_S, **sections):
    variant = with_overrides(_paths(chain, law, plant), sections) if sections else _paths(chain, law, plant)
    ctrl = CController(libs[law], variant, variant.simulation.initial_position)
    tr = run(variant, controller=ctrl, duration=duration)
    return tr, metrics(tr)


# ----------------------------------------------------------------------------- the 2 x 2 matrix


@pytest.mark.parametrize("path", PATHS)
def test_matched_paths_meet_the_criteria(chain, libs, path):
    _, m = _run(chain, libs, path, path)
    a = m["acceptance"]
    assert a["passed"] and a["verdict"] == "accepted", a
    assert m["intention_error_ratio"] < ACCEPT_INTENTION_RATIO and m["force_ratio_end"] < ACCEPT_FORCE_RATIO
    assert m["torque_saturation_fraction"] == 0.0 and m["status_errors"] == 0
    assert m["warnings"] == []
    assert (m["controller_interaction_path"], m["plant_interaction_path"]) == (path, path)


def test_the_papers_law_on_the_physical_robot_pushes_back(chain, libs):
    """The hazard of docs/explanation/model.md, section 9: the "motor" law (35) with its - tau_jf on the "link" plant,
    whose torque sensors already carry the human's torque into C. The robot pushes against the human:
    the human feels far more than against a robot that does not move at all, the estimate is
    several times the motion off, and the torque sits at its limit for a good part of the run."""
    tr, m = _run(chain, libs, "motor", "link")
    _, ok = _run(chain, libs, "link", "link")
    assert not m["acceptance"]["passed"]
    assert m["force_ratio_end"] > 3.0  # > 3 times a frozen robot's force (measured 9.4)
    assert m["rms_force_end_n"] > 300 * ok["rms_force_end_n"]  # measured 199 N against 0.22 N
    assert m["intention_error_ratio"] > 3.0  # measured 7.0 times the motion
    # The mismatched loop is chaotic: the compiled and the reference plant agree to 1e-14 at first,
    # and their difference grows tenfold about every 0.3 s (1e-7 after 2 s), so how long the torque
    # sits at its limit depends on rounding (10 s: 0.19 of the time with the compiled plant, 0.98
    # with the reference plant); that it sits there for a good part of the run does not.
    assert m["torque_saturation_fraction"] > 0.1
    # saturation as the fraction of samples with some joint at its limit (to rounding), not a flag
    at_limit = np.abs(tr.tau) >= np.array(chain.controller.torque_limit) * (1 - 1e-9)
    assert m["torque_saturation_fraction"] == pytest.approx(np.mean(np.any(at_limit, axis=1)), abs=1e-12)
    verdict = m["acceptance"]["verdict"]
    assert verdict.startswith("not accepted: ") and "\n" not in verdict
    for words in ("intention error / motion", "force at the end", "fraction of time at the torque limit"):
        assert words in verdict
    assert len(m["warnings"]) == 1 and "pushes back" in m["warnings"][0]
    assert 'controller.interaction_path = "motor" but plant.interaction_path = "link"' in m["warnings"][0]


@pytest.mark.slow
def test_the_link_law_on_the_papers_plant_is_accepted_but_warned(chain, libs):
    """The other mismatch: the human's motor-side torque stays unseen and uncompensated, which the
    impedance loop absorbs here; still a mismatch the tool names."""
    _, m = _run(chain, libs, "link", "motor")
    assert m["acceptance"]["passed"], m["acceptance"]
    assert len(m["warnings"]) == 1 and "uncompensated" in m["warnings"][0]


def test_the_motor_example_is_the_example_with_both_paths_motor(chain):
    motor = load(EXAMPLE.with_name("paper_2dof_motor.toml"))
    assert motor.config_hash() == _paths(chain, "motor", "motor").config_hash()
    assert chain.controller.interaction_path == chain.plant.interaction_path == "link"  # the defaults


# ----------------------------------------------------------------------------- verdict


def test_metrics_record_each_criterion_with_its_threshold(chain, libs):
    _, m = _run(chain, libs, "link", "link", duration=1.0)
    crit = m["acceptance"]["criteria"]
    assert set(crit) == {"intention", "force", "saturation", "torque", "status"}
    assert crit["intention"]["threshold"] == ACCEPT_INTENTION_RATIO
    assert crit["force"]["threshold"] == ACCEPT_FORCE_RATIO
    assert crit["saturation"]["threshold"] == ACCEPT_SATURATION_FRACTION
    for c in crit.values():
        if c.get("measured_against") == "kinematic_floor":  # the floor alone reaches the threshold
            assert c["value"] == max(0.0, m[c["metric"]] - c["floor"])
        else:
            assert c["value"] == m[c["metric"]]
        assert isinstance(c["passed"], bool)
    assert not m["acceptance"]["judged"]  # 1 s is inside the 2 s motion ramp
    assert m["acceptance"]["passed"] is False and m["acceptance"]["verdict"].startswith("not judged: ")


def _config_with(tmp_path, text: str):
    path = tmp_path / "variant.toml"
    path.write_text(EXAMPLE.read_text() + "\n" + text)
    return path


# The CLI tests run the Python reference controller: the verdict does not depend on which
# controller runs (the two agree, test_simulate.py), and it spares generating and compiling.


def test_cli_simulate_judges_a_legal_bad_tuning(tmp_path):
    """k_g1 = 500 with M_d = 0.001 is a legal configuration the design predicts unstable: refused
    (exit 1, nothing written) unless --allow-unstable, then simulated and judged, exit 1."""
    cfg = _config_with(tmp_path, "[controller]\nk_g1 = 500.0\nimpedance_inertia = 0.001\n")
    out = tmp_path / "sim"
    r = run_cli("simulate", cfg, "--out", out, "--duration", "2", "--quiet", "--controller", "python")
    assert r.returncode == 1 and "predicted sampled loop of controller and arm is unstable" in r.stderr, r.stderr
    assert not out.exists()
    r = run_cli(
        "simulate", cfg, "--out", out, "--duration", "2", "--quiet", "--controller", "python", "--allow-unstable"
    )
    assert r.returncode == 1, r.stdout + r.stderr
    last = r.stdout.strip().splitlines()[-1]
    assert last.startswith("not accepted: ") and "fraction of time at the torque limit" in last, last
    assert "Traceback" not in r.stderr
    data = json.loads((out / "metrics.json").read_text())
    assert not data["acceptance"]["passed"] and data["acceptance"]["verdict"] == last
    # the loop is unstable: the joints swing past the plausible speed (status 4, zero torque, in
    # 945 of the 2000 periods), in between the torque sits at its limit (0.245 of the time) and
    # the command changes at its rate limit in 39 % of the periods; the verdict names the cause
    # the design predicted, and the gains the file writes
    assert data["torque_saturation_fraction"] > 0.1 and data["status_errors"] > 0
    assert data["status_counts"]["IMPLAUSIBLE_INPUT"] == data["status_errors"]
    assert data["predicted_unstable"]["spectral_radius"] > 1.0
    assert "the design predicts it for these gains" in last, last
    assert "controller.k_g1" in last and "controller.impedance_inertia" in last


def test_cli_simulate_warns_when_the_paths_differ(tmp_path):
    cfg = _config_with(tmp_path, '[controller]\ninteraction_path = "motor"\n')
    out = tmp_path / "sim"
    r = run_cli("simulate", cfg, "--out", out, "--duration", "2", "--quiet", "--controller", "python")
    assert r.returncode == 1, r.stdout + r.stderr
    assert r.stdout.strip().splitlines()[-1].startswith("not accepted: ")
    assert 'mrmgen: warning: controller.interaction_path = "motor" but plant.interaction_path = "link"' in r.stderr
    data = json.loads((out / "metrics.json").read_text())
    assert len(data["warnings"]) == 1 and "pushes back" in data["warnings"][0]


# ----------------------------------------------------------------------------- other warnings


def test_a_path_near_a_singularity_is_warned(chain, libs):
    """Elbow at 0.2 rad with 0.25 rad of intended motion: the path crosses the stretched-out
    pose (measured smallest singular value 0.5 mm over 10 s)."""
    _, m = _run(chain, libs, "link", "link", simulation={"initial_position": [0.3, 0.2]})
    sv = m["intended_path_min_singular_value_m"]
    assert sv < PATH_SINGULAR_VALUE_M
    assert any(f"{sv:.3g} m, below {PATH_SINGULAR_VALUE_M:g} m" in w for w in m["warnings"]), m["warnings"]


HANDLE = "origin_xyz = [0.25, 0.0, 0.0]    # the handle"


def _with_tool(xyz) -> str:
    """The example's text with the tool point moved to xyz (in the elbow's link frame)."""
    return EXAMPLE.read_text().replace(HANDLE, f"origin_xyz = {list(xyz)}  #")


def test_tool_axis_distance(chain):
    assert tool_axis_distance(chain) == pytest.approx(0.25)  # the handle, 0.25 m along x, axis z
    for xyz, want in (([0.0, 0.0, 0.3], 0.0), ([0.003, 0.004, -0.2], 0.005)):
        c = from_dict(tomllib.loads(_with_tool(xyz)), source="tool.toml")
        assert tool_axis_distance(c) == pytest.approx(want, abs=1e-15)


def test_generate_warns_of_a_tool_on_the_last_axis(tmp_path):
    cfg = tmp_path / "tool.toml"
    cfg.write_text(_with_tool([0.0, 0.004, 0.05]))
    out = tmp_path / "gen"
    r = run_cli("generate", cfg, "-o", out)
    assert r.returncode == 0, r.stderr
    want = (
        "tool.origin_xyz: the tool point lies 4 mm from the axis of the last joint (elbow), "
        f"below {TOOL_AXIS_DISTANCE_M * 1000:g} mm"
    )
    assert f"mrmgen: warning: tool.toml: {want}" in r.stderr
    manifest = json.loads((out / "manifest.json").read_text())
    assert manifest["warnings"] == [want + ": that joint can hardly move it"]
    assert manifest["interaction_path"] == "link"
    # the example itself: no warning
    assert generate_folder(load(EXAMPLE), tmp_path / "ok").manifest["warnings"] == []
