"""Comparisons with an absolute floor, float tolerances from the conditioning of the step, and
MISMATCH lines that say where (issue 11, items 3 and 4)."""

from __future__ import annotations

import copy
import shutil

import numpy as np
import pytest
from conftest import EXAMPLE, robot_file, run_cli

import mrmgen
from mrmgen.config import from_dict
from mrmgen.runtime.controller import ReferenceController
from mrmgen.runtime.reference import ReferenceModel
from mrmgen.runtime.validation.floor import floor, term_magnitudes
from mrmgen.runtime.validation.target import MODEL_FUNCTIONS, compare, controller_tolerance, ik_condition
from mrmgen.runtime.validation.verify import CHECKS, Worst, verify_chain
from mrmgen.stimuli import recorded_inputs
from mrmgen.urdf import urdf_config_dict

# two joints on parallel z axes, the second turned by 90 degrees about x: its axis (and its motor's)
# is perpendicular to the first, so the IDC is identically zero and both sides compute rounding noise
ZERO_IDC = {
    "robot": {"name": "zero"},
    "joints": [
        {"name": "j1", "axis": [0, 0, 1], "rotor_inertia": 5e-5, "gear_ratio": 100},
        {
            "name": "j2",
            "axis": [0, 0, 1],
            "origin_xyz": [0.3, 0, 0],
            "origin_rpy": [1.5707963267948966, 0, 0],
            "rotor_inertia": 5e-5,
            "gear_ratio": 100,
        },
    ],
    "tool": {"origin_xyz": [0.25, 0, 0]},
}


@pytest.mark.parametrize("precision", ["double", "float"])
def test_structurally_zero_idc_passes_verify(precision):
    report = verify_chain(from_dict(ZERO_IDC), samples=40, precision=precision)
    assert report.ok, report.table()
    idc = report.rows[0]
    assert idc.function == "idc" and idc.floor > 0


def test_structurally_zero_idc_has_a_floor_of_its_terms():
    """The IDC's terms are I_m (h_m . h_q) qdd: of size ~ I_m |qdd|, however they cancel; the
    floor is eps-sized against them, so a real error of 1e-9 I_m |qdd| is still caught."""
    chain = from_dict(ZERO_IDC)
    ref = ReferenceModel(chain)
    a = {"q": np.array([0.3, -0.2]), "qd": np.array([1.0, 2.0]), "qdd": np.array([4.0, -3.0])}
    want = ref.idc(a["q"], a["qd"], a["qdd"])
    assert np.max(np.abs(want)) < 1e-18  # rounding noise only
    t = term_magnitudes(chain, CHECKS["idc"], [a])[0]
    assert 0.1 * 5e-5 * 4.0 < t < 10 * 5e-5 * 4.0 * 3
    fl = float(floor(t))
    assert fl < 1e-17
    w = Worst(1e-10)
    w.add(want + 1e-9 * 5e-5 * 4.0, want, fl, "sample 0", ["j1", "j2"])
    assert w.ratio > 1 and "sample 0, j" in w.worst


def test_floor_does_not_loosen_an_ordinary_output():
    """For outputs that do not cancel, the floor is far below the relative tolerance."""
    from mrmgen.runtime.testdata.chains import random_chain

    chain = random_chain(3, 2)
    rng = np.random.default_rng(1)
    from mrmgen.stimuli import random_inputs

    inputs = [random_inputs(3, rng) for _ in range(5)]
    ref = ReferenceModel(chain)
    for short, fn in CHECKS.items():
        if short in ("kinematics", "friction_regressor"):
            continue
        fl = floor(term_magnitudes(chain, fn, inputs))
        for a, f in zip(inputs, fl):
            size = float(np.max(np.abs(np.asarray(fn(ref, a)))))
            assert f <= 1e-3 * 1e-10 * size, (short, f, size)


def _printed_from_reference(chain, precision="double"):
    """What a correct target program prints, computed by the reference (for compare's own tests)."""
    rec = recorded_inputs(chain)
    ref = ReferenceModel(chain)
    model = {}
    for short, fn in MODEL_FUNCTIONS.items():
        model[f"{chain.name}_{short}"] = [
            (0, list(np.asarray(fn(ref, a), dtype=float).ravel(order="F"))) for a in rec["model"]
        ]
    rc = ReferenceController(chain, rec["q0"])
    ctrl, status = [], []
    c = rec["ctrl"]
    for k in range(len(c["q"])):
        tau, st = rc.step(c["q"][k], c["qd"][k], c["tau_c"][k], c["force"][k])
        q_d, x_hd = rc.desired()
        ctrl.append([*tau, *q_d, *x_hd])
        status.append(int(st))
    return {"model": model, "ctrl": ctrl, "status": status, "ticks": 1, "steps": 1}


def test_mismatch_line_names_step_joint_and_both_values():
    chain = mrmgen.load(EXAMPLE)
    printed = _printed_from_reference(chain)
    assert compare(chain, "double", printed).ok
    bad = copy.deepcopy(printed)
    good = bad["ctrl"][17][1]
    bad["ctrl"][17][1] = good * 1.01 + 1e-3
    report = compare(chain, "double", bad)
    assert not report.ok
    table = report.table()
    line = next(ln for ln in table.splitlines() if ln.startswith("controller tau"))
    name = chain.joints[1].name
    assert f"MISMATCH at step 17, tau[{name}]: got {bad['ctrl'][17][1]:.9g}, reference {good:.9g}" in line, table
    bad = copy.deepcopy(printed)
    bad["model"][f"{chain.name}_jacobian"][3][1][4] += 0.5
    line = next(ln for ln in compare(chain, "double", bad).table().splitlines() if "_jacobian" in ln)
    assert "MISMATCH at sample 3, [1, " in line and "got" in line and "reference" in line, line


def _anymal_leg(tip: str):
    return from_dict(urdf_config_dict(robot_file("anymal_b_simple_description/robots/anymal.urdf"), "base", tip))


def test_float_controller_tolerance_follows_the_ik_conditioning():
    """anymal's LF leg passes within 1e-2 m (in singular value) of a singular configuration on the
    recorded path: the condition number of the IK step is ~35 times the RH leg's, and so is the bound."""
    lf, rh = _anymal_leg("LF_FOOT"), _anymal_leg("RH_FOOT")
    k_lf = ik_condition(lf, recorded_inputs(lf)["ctrl"]["q"])
    k_rh = ik_condition(rh, recorded_inputs(rh)["ctrl"]["q"])
    assert k_lf > 20 * k_rh
    # the measured float errors (QEMU, docs/validation.md): 1.846e-4 (LF) and 5.8e-6 (RH)
    assert controller_tolerance(lf, "float", recorded_inputs(lf)["ctrl"]["q"]) > 10 * 1.846e-4
    assert controller_tolerance(rh, "float", recorded_inputs(rh)["ctrl"]["q"]) < 2e-4
    # double keeps its tolerance on well-conditioned paths
    assert controller_tolerance(rh, "double", recorded_inputs(rh)["ctrl"]["q"]) == 1e-9


@pytest.mark.slow
@pytest.mark.target
@pytest.mark.skipif(
    not (shutil.which("arm-none-eabi-gcc") and shutil.which("qemu-system-arm")),
    reason="needs gcc-arm-none-eabi, libnewlib-arm-none-eabi and qemu-system-arm (.ci/install)",
)
def test_anymal_lf_leg_float_on_target():
    report = mrmgen.target_test(_anymal_leg("LF_FOOT"), precision="float")
    assert report.ok, report.table()


def test_verify_cli_float_precision():
    r = run_cli("verify", EXAMPLE, "--samples", "20", "--precision", "float")
    assert r.returncode == 0, r.stdout + r.stderr
    assert "paper_2dof_subsystem" in r.stdout and "MISMATCH" not in r.stdout


def test_float_verify_catches_a_wrong_library(tmp_path):
    """--precision float really compares the float build: a library generated from a chain whose
    first rotor inertia is 0.1 % off fails against the true chain's reference."""
    from dataclasses import replace

    from mrmgen.runtime.validation.verify import compare_library, model_library

    chain = mrmgen.load(EXAMPLE)
    j0 = chain.joints[0]
    off = replace(chain, joints=(replace(j0, rotor_inertia=j0.rotor_inertia * 1.001), *chain.joints[1:]))
    lib = model_library(off, tmp_path / "gen", tmp_path / "lib.so", precision="float")
    report = compare_library(chain, lib, samples=20, precision="float")
    assert report.precision == "float" and not report.ok
    bad = {r.function for r in report.rows if not r.ok}
    assert "known_dynamics" in bad and "fk" not in bad, report.table()
