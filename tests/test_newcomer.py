"""What a newcomer met in the first hour: a configuration without a tool point, the names its
warnings and advice use, and import-urdf's note on a value given on its command line."""

from __future__ import annotations

import math
from dataclasses import replace

from conftest import EXAMPLE, robot_file, run_cli

from mrmgen.config import load
from mrmgen.hazards import PATH_SINGULAR_VALUE_M, tool_warnings
from mrmgen.runtime.simulation.verdict import _causes


def test_a_file_without_tool_is_refused_naming_the_file_and_key(tmp_path):
    text = EXAMPLE.read_text()
    start = text.index("[tool]")
    cfg = tmp_path / "notool.toml"
    cfg.write_text(text[:start] + text[text.index("\n\n", start) :])
    r = run_cli("simulate", cfg, "-o", tmp_path / "sim")
    assert r.returncode == 2 and "Traceback" not in r.stderr, r.stderr
    assert r.stderr.startswith(f"mrmgen: error: {cfg}: tool: missing section [tool]"), r.stderr
    assert not (tmp_path / "sim").exists()  # refused before anything was written


def test_the_tool_warning_names_the_key_as_the_file_writes_it():
    [said] = tool_warnings(replace(load(EXAMPLE), tool_xyz=(0.0, 0.0, 0.0)))
    assert said.startswith("tool.origin_xyz: the tool point lies 0 mm from the axis") and "tool_xyz" not in said


def _intention_failed(sigma: float) -> list[dict]:
    m = {
        "torque_rate_limited_fraction": 0.0,
        "rms_intention_motion_m": 0.1,
        "intended_path_min_singular_value_m": sigma,
        "status_counts": {},
    }
    return _causes(["intention"], m, {"intention": {"floor": math.nan}})


def test_an_intention_failure_near_a_singularity_names_the_geometry_not_the_estimator():
    """A tool point on the last joint's axis (smallest singular value 0 along the path) failed
    the intention criterion with advice to change the estimator's keys, which cannot help."""
    [near] = _intention_failed(0.0)
    assert near["keys"][0] == "tool.origin_xyz" and "singularity" in near["cause"]
    assert not any(k.startswith("intention.") for k in near["keys"])
    [away] = _intention_failed(10 * PATH_SINGULAR_VALUE_M)
    assert away["keys"][0] == "intention.rate"


def test_a_gear_ratio_given_is_not_marked_default(tmp_path):
    """`--gear-ratio 100` equals the placeholder value, but the user chose it: the file says so."""
    urdf = robot_file("panda_description/urdf/panda.urdf")
    out = tmp_path / "panda.toml"
    args = ("--base", "panda_link0", "--tip", "panda_hand", "--tool", "0", "0", "0.1034", "--rotor-inertia", "1e-4")
    r = run_cli("import-urdf", urdf, *args, "--gear-ratio", "100", "-o", out)
    assert r.returncode == 0, r.stderr
    ratios = [line for line in out.read_text().splitlines() if line.startswith("gear_ratio")]
    assert len(ratios) == 7 and all(line.endswith("# not in a URDF: given") for line in ratios), ratios
    r = run_cli("import-urdf", urdf, *args)  # left out: estimated from the URDF's limits, and said so
    assert r.returncode == 0 and "# estimated from the URDF <limit velocity" in r.stdout, r.stderr
