"""Processor in the loop: the generated controller executing on an emulated target closes the
loop with the host's plant, and gives the metrics the host-compiled controller gives."""

from __future__ import annotations

import math
import shutil
from dataclasses import replace

import numpy as np
import pytest
from conftest import EXAMPLE, needs_target, require_sanitizers, run_cli

from mrmgen.config import load
from mrmgen.errors import BuildError
from mrmgen.runtime.pil import TargetController, metric_numbers
from mrmgen.runtime.simulation.metrics import metrics
from mrmgen.runtime.simulation.simulate import run
from mrmgen.targets import TARGETS, Target

DURATION = 0.5  # s: 500 periods, enough for every metric to move


def host_target(cc: str, **fields) -> Target:
    """This machine as a target of the Linux family: the PIL program built by `cc`, run directly
    (`fields`: other Target fields to replace, such as link)."""
    t = TARGETS["aarch64-linux"]
    return replace(t, name=f"host-{cc}", cc=cc, arch=(), run=(), unit_per_tick=1.0, **fields)


@pytest.fixture(scope="module")
def host_runs():
    runs = {}

    def get(precision):
        if precision not in runs:
            runs[precision] = run(EXAMPLE, controller="c", precision=precision, duration=DURATION)
        return runs[precision]

    return get


@pytest.mark.target
@pytest.mark.slow
@pytest.mark.parametrize(
    "name,precision,identical",
    [
        pytest.param("cortex-m4", "float", False, marks=needs_target("cortex-m4")),
        pytest.param("cortex-m4", "double", False, marks=needs_target("cortex-m4")),
        pytest.param("cortex-m7", "float", True, marks=needs_target("cortex-m7")),
        pytest.param("rv32imafc", "float", False, marks=needs_target("rv32imafc")),
        pytest.param("aarch64-linux", "double", True, marks=needs_target("aarch64-linux")),
    ],
)
def test_target_in_the_loop_gives_the_host_metrics(host_runs, name, precision, identical):
    """Same verdict and every metric within 1 % of `--controller c --precision` on the host.
    The generated C has no contracted multiply-adds on any target (-std=c99: GCC's default is
    -ffp-contract=off), so what differs is the C library: where the target's exp, sin, cos give
    glibc's bits (glibc on aarch64-linux; newlib's float functions for the M7), the loop is
    identical to the bit; newlib's and picolibc's differ by one ulp on some arguments elsewhere."""
    host = host_runs(precision)
    pil = run(EXAMPLE, controller="target", target=name, precision=precision, duration=DURATION)
    assert pil.controller == "target" and len(pil.t) == len(host.t)
    mh, mp = metrics(host), metrics(pil)
    assert mp["acceptance"]["verdict"] == mh["acceptance"]["verdict"]
    a, b = metric_numbers(mh), metric_numbers(mp)
    assert a.keys() == b.keys()
    for k in a:
        assert math.isclose(b[k], a[k], rel_tol=0.01, abs_tol=1e-9), (k, a[k], b[k])
    assert np.array_equal(pil.status, host.status)
    cost = pil.timing["target"]
    assert cost["target"] == name and cost["steps"] == len(pil.t) and cost["unit"] == TARGETS[name].unit
    assert 1000 < cost["mean_per_step"] <= cost["max_per_step"]
    assert cost["fraction_of_period"] > 0
    if identical:  # the target's libm gives glibc's bits (benchmarks/check_libm.py): so does the loop
        for k in ("tau", "q", "qd", "q_d", "x_hat", "force"):
            assert np.array_equal(getattr(pil, k), getattr(host, k)), k


@pytest.mark.target
@needs_target("cortex-m4")
def test_a_target_that_dies_is_reported_not_waited_for():
    chain = load(EXAMPLE)
    ctrl = TargetController(chain, [0.3, 1.2], "cortex-m4", "float")
    try:
        tau, status = ctrl.step([0.3, 1.2], [0.0, 0.0], [0.0, 0.0], [0.0, 0.0, 0.0])
        assert status == 0 and np.all(np.isfinite(tau))
        ctrl._proc.kill()
        with pytest.raises(BuildError, match="stopped answering"):
            ctrl.step([0.3, 1.2], [0.0, 0.0], [0.0, 0.0], [0.0, 0.0, 0.0])
    finally:
        ctrl.close()


@pytest.mark.target
@pytest.mark.slow
@needs_target("cortex-m7")
def test_simulate_cli_on_target(tmp_path):
    out = tmp_path / "s"
    r = run_cli(
        "simulate", EXAMPLE, "-o", out, "--controller", "target", "--target", "cortex-m7",
        "--precision", "float", "--duration", "0.2",
    )  # fmt: skip
    assert r.returncode in (0, 1) and "Traceback" not in r.stderr, r.stderr
    assert "on cortex-m7 (float):" in r.stdout and "instructions per step on average" in r.stdout
    assert '"target": "cortex-m7"' in (out / "metrics.json").read_text()


@pytest.mark.parametrize(
    "args,message",
    [
        (("--controller", "c", "--target", "cortex-m7"), "--target goes with --controller target"),
        (("--controller", "python", "--precision", "float"), "computes in double"),
    ],
)
def test_simulate_cli_refuses_contradicting_flags(tmp_path, args, message):
    r = run_cli("simulate", EXAMPLE, "-o", tmp_path / "s", *args)
    assert r.returncode == 2 and message in r.stderr and "Traceback" not in r.stderr, r.stderr
    assert not (tmp_path / "s").exists()


@pytest.mark.parametrize("cc", ["gcc", "clang"])
def test_pil_program_runs_clean_under_sanitizers_on_the_host(host_runs, cc):
    """pil.c (the Linux family's) and the controller built for the host with ASan and UBSan, run
    as a target in the loop: no finding, and the host controller's trajectory to the bit."""
    from mrmgen.runtime.build import SANITIZE

    if not shutil.which(cc):
        pytest.skip(f"{cc} not installed")
    require_sanitizers(cc)
    chain = load(EXAMPLE)
    ctrl = TargetController(chain, chain.simulation.initial_position, host_target(cc, link=(*SANITIZE, "-g")), "double")
    try:
        pil = run(EXAMPLE, controller=ctrl, duration=DURATION)
    finally:
        ctrl.close()
    assert ctrl._proc.returncode == 0, (ctrl._dir / "pil.log").read_text()
    ref = host_runs("double")
    for k in ("tau", "q", "q_d", "x_hat"):
        assert np.array_equal(getattr(pil, k), getattr(ref, k)), k


def test_metric_numbers_are_the_measured_values_by_dotted_key():
    m = {
        "controller": "target",
        "warnings": ["slow"],
        "acceptance": {"passed": True, "ratio": 0.5, "criteria": {"z": {"value": 2}}},
        "rms": [1.0, 2],
    }
    want = {"acceptance.ratio": 0.5, "acceptance.criteria.z.value": 2.0, "rms[0]": 1.0, "rms[1]": 2.0}
    assert metric_numbers(m) == want


@pytest.mark.target
def test_the_switches_reach_the_target_program(tmp_path):
    """adaptation and intention switched off on a running program (run by the host itself) give
    the host library's steps with the same switches to the bit, and differ from both on."""
    from mrmgen.runtime.ccontroller import build_c_controller

    if not shutil.which("gcc"):
        pytest.skip("gcc not installed")
    host = host_target("gcc")
    chain = load(EXAMPLE)
    q0 = chain.simulation.initial_position
    lib = build_c_controller(chain, q0, tmp_path / "c", adaptation=False, intention=False)
    on = build_c_controller(chain, q0, tmp_path / "on")
    ctrl = TargetController(chain, q0, host, "double", work_dir=tmp_path / "pil")
    try:
        ctrl.adaptation = ctrl.intention = False
        assert (ctrl.adaptation, ctrl.intention) == (False, False)
        rng = np.random.default_rng(1)
        for _ in range(50):
            q, qd = np.asarray(q0) + 0.1 * rng.normal(size=2), 0.2 * rng.normal(size=2)
            sensors = (q, qd, np.zeros(2), 5.0 * rng.normal(size=3))
            tau, status = ctrl.step(*sensors)
            want, want_status = lib.step(*sensors)
            assert status == want_status and np.array_equal(tau, want)
            on.step(*sensors)
        assert np.array_equal(ctrl.W2, lib.W2) and np.array_equal(ctrl.desired()[1], lib.desired()[1])
        assert np.max(np.abs(on.W2 - lib.W2)) > 1e-9 and np.max(np.abs(on.desired()[1] - lib.desired()[1])) > 1e-9
    finally:
        ctrl.close()
