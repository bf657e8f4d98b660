"""The design read back from the cache (runtime/design_cache.py): the same design as one made
again, without Pinocchio in the process; a damaged entry or a changed configuration makes it
again."""

from __future__ import annotations

import json
import math
import subprocess
import sys

from conftest import EXAMPLE, ROOT

from mrmgen.config import load, with_overrides

READ = """
import json, sys
from mrmgen.config import load
from mrmgen.runtime.design_cache import designed
ch = designed(load(sys.argv[1]))
print(json.dumps({"pinocchio": "pinocchio" in sys.modules, "design": ch.design.as_json(),
                  "hash": ch.config_hash()}))
"""


def _in_new_process(cache_home, config) -> dict:
    env = {"XDG_CACHE_HOME": str(cache_home), "PYTHONPATH": str(ROOT), "PATH": "/usr/bin:/bin", "HOME": "/tmp"}
    out = subprocess.run([sys.executable, "-c", READ, str(config)], env=env, capture_output=True, text=True, check=True)
    return json.loads(out.stdout.strip().splitlines()[-1])


def test_a_design_read_back_is_the_design_made_again_without_pinocchio(cache_home):
    first = _in_new_process(cache_home, EXAMPLE)
    again = _in_new_process(cache_home, EXAMPLE)
    assert first["pinocchio"] and not again["pinocchio"]  # made, then read
    assert again["design"] == first["design"] and again["hash"] == first["hash"]
    from mrmgen.design import design

    fresh = json.loads(json.dumps(design(load(EXAMPLE)).as_json()))
    # made in this process: the same gains and chain; the predicted ratios to the eigensolver's
    # rounding, which differs between processes (where BLAS finds its arrays)
    assert fresh["gains"] == again["design"]["gains"] and fresh["feasibility"] == again["design"]["feasibility"]
    assert design(load(EXAMPLE)).designed.config_hash() == again["hash"]
    for key in ("spectral_radius", "predicted_intention_error_ratio", "predicted_force_ratio", "margin"):
        assert math.isclose(fresh["prediction"][key], again["design"]["prediction"][key], rel_tol=1e-9), key


def test_a_damaged_entry_or_another_configuration_is_made_again(cache_home, tmp_path):
    _in_new_process(cache_home, EXAMPLE)
    (entry,) = (cache_home / "mrmgen" / "designs").glob("*.json")
    entry.write_text("{not json")
    assert _in_new_process(cache_home, EXAMPLE)["pinocchio"]  # made again, and kept again
    assert json.loads(entry.read_text())["layout"] == 2
    other = tmp_path / "other.toml"
    other.write_text(EXAMPLE.read_text() + "\n[controller]\nsample_period = 0.002\n")
    made = _in_new_process(cache_home, other)
    assert made["pinocchio"] and made["design"]["sample_period_s"] == 0.002
    assert len(list((cache_home / "mrmgen" / "designs").glob("*.json"))) == 2


def test_a_design_read_back_generates_the_same_files(cache_home):
    """The controller's header lists the designed gains in the design's order: one read back
    from the cache writes the same bytes (a cache that sorted them changed the golden folder)."""
    import mrmgen.design as d
    from mrmgen.codegen.folder import generated_files
    from mrmgen.runtime.design_cache import cached_design

    chain = load(EXAMPLE)
    made = generated_files(cached_design(chain).designed)
    d._MEMO.clear()
    read = cached_design(chain)
    assert generated_files(read.designed) == made


def test_the_simulation_reads_the_fastest_mode_from_the_cache(cache_home):
    """The rerun's RK4 steps are the first run's: the plant's fastest mode is in the entry."""
    from mrmgen.runtime.design_cache import cached_design
    from mrmgen.runtime.simulation.stiffness import RK4_REACH, _fastest_mode, substeps_needed

    chain = with_overrides(load(EXAMPLE), {"simulation": {"duration": 3.0}})
    d = cached_design(chain)
    entry = json.loads(next((cache_home / "mrmgen" / "designs").glob("*.json")).read_text())
    assert entry["fastest_mode_per_s"] == _fastest_mode(d.designed)
    ts = d.designed.controller.sample_period
    assert substeps_needed(d.designed) == max(1, math.ceil(ts * entry["fastest_mode_per_s"] / RK4_REACH))
