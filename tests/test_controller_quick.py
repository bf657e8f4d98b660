"""The quick loop's share of tests/test_controller.py (whose runs take minutes and are all slow):
the generated controller of the two-joint example against the Python reference, step by step,
in double and in float, on shorter recordings of the same input sequences, and with each part
of the law switched off (docs/explanation/tests.md)."""

from __future__ import annotations

import shutil

import numpy as np
import pytest
from test_controller import (
    DOUBLE_BOUND,
    FLOAT_BOUND,
    _chain,
    _q0,
    _record,
    closed_loop_run,
    random_run,
    rel_err,
    replay,
)

from mrmgen.runtime.ccontroller import cached_c_controller
from mrmgen.runtime.controller import OK, ReferenceController
from mrmgen.status import ALL_FLAGS, FLAGS, PARTS

pytestmark = pytest.mark.skipif(shutil.which("gcc") is None, reason="needs gcc")

KEY = "paper"  # the bundled two-joint example
STEPS = {"closed": 2_000, "random": 500}


@pytest.fixture(scope="module")
def runs():
    return {"closed": closed_loop_run(KEY, STEPS["closed"]), "random": random_run(KEY, STEPS["random"])}


@pytest.mark.parametrize("kind", ["closed", "random"])
@pytest.mark.parametrize("prec", ["double", "float"])
def test_the_two_joint_controller_matches_the_reference(runs, kind, prec):
    run = runs[kind]
    out = replay(cached_c_controller(_chain(KEY), _q0(KEY), prec), run, _q0(KEY))
    assert np.all(run["status"] == OK) and np.array_equal(out["status"], run["status"])
    errs = {name: rel_err(out[name], run[name]) for name in ("tau", "q_d", "x_hd")}
    errs["W1"] = rel_err((out["W1"] - run["x0"][:, None]).T, (run["W1"] - run["x0"][:, None]).T)
    errs["W2"] = rel_err(out["W2"].T, run["W2"].T)
    assert max(errs.values()) <= (DOUBLE_BOUND if prec == "double" else FLOAT_BOUND), errs


@pytest.mark.parametrize("part", list(PARTS))
def test_each_switch_matches_the_reference(runs, part):
    """The C step with one part's flag cleared follows the reference with the same switch off."""
    run = runs["closed"]
    chain, q0 = _chain(KEY), _q0(KEY)
    c = cached_c_controller(chain, q0, "double", **{part: False})
    ref = ReferenceController(chain, q0, **{part: False})
    rec: dict = {k: [] for k in ("q", "qd", "tau_c", "force", "tau", "status", "q_d", "x_hd")}
    for inputs in zip(run["q"], run["qd"], run["tau_c"], run["force"]):
        _record(rec, ref, inputs)
    got = replay(c, run, q0)
    assert c.flags_word() == ALL_FLAGS & ~FLAGS[PARTS[part]]
    assert np.array_equal(got["status"], np.array(rec["status"]))
    assert rel_err(got["tau"], np.array(rec["tau"])) <= DOUBLE_BOUND
    assert rel_err(got["x_hd"], np.array(rec["x_hd"])) <= DOUBLE_BOUND
