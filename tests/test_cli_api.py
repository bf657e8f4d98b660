"""The command line is a layer over mrmgen.api: each verb hands its work to the API function of
the same stage, with every option the API takes."""

from __future__ import annotations

import pytest
from conftest import EXAMPLE, run_cli

from mrmgen import api, cli
from mrmgen.errors import SimulationInputError

CFG = str(EXAMPLE)


@pytest.mark.parametrize(
    "argv, function, passed",
    [
        (["derive", CFG], "derive", {}),
        (["generate", CFG, "-o", "OUT", "--target", "cortex-m7"], "generate", {"target": "cortex-m7"}),
        (["build", "OUT", "--target", "rv32imac"], "build", {"target": "rv32imac"}),
        (["target-test", CFG, "--timeout", "7", "--target", "cortex-m3"], "target_test", {"timeout": 7.0}),
        (["import-urdf", "arm.urdf", "--base", "a", "--tip", "b"], "import_urdf", {}),
        (["assemble", CFG], "assemble", {}),
        (["simulate", CFG, "-o", "OUT", "--plant", "reference"], "simulate", {"plant": "reference"}),
        (["campaign", CFG, "-o", "OUT", "--samples", "3", "--workers", "2"], "campaign", {"workers": 2}),
    ],
)
def test_each_verb_calls_its_api_function(monkeypatch, tmp_path, argv, function, passed):
    seen: dict = {}

    def recorder(*args, **kwargs):
        seen.update(kwargs, args=args)
        raise SimulationInputError("stopped at the API")

    monkeypatch.setattr(api, function, recorder)
    argv = [str(tmp_path / a) if a == "OUT" else a for a in argv]
    assert cli.main(argv) == 2
    assert seen and all(seen.get(k) == v for k, v in passed.items()), seen


def test_target_test_timeout_is_checked_by_the_api():
    with pytest.raises(ValueError, match="timeout"):
        api.target_test(EXAMPLE, timeout=-1.0)


def test_generate_target_is_checked_by_the_api(tmp_path):
    with pytest.raises(ValueError, match="target"):
        api.generate(EXAMPLE, tmp_path / "g", target="pdp-11")
    assert not (tmp_path / "g").exists()


def test_verify_with_a_missing_compiler_exits_3_without_a_traceback():
    r = run_cli("verify", CFG, "--cc", "nosuchcc")
    assert r.returncode == 3 and "nosuchcc not found" in r.stderr and "Traceback" not in r.stderr, r.stderr
