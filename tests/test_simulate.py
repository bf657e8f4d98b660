"""Closed-loop simulation (docs/explanation/model.md, sections 7-8): plant, simulated human, controller in the loop.

The generated C controller is compiled once per module (gcc); runs use the C controller where
the claim does not depend on which controller runs, because the Python reference costs ~1.5 ms
per period (30 s would take ~50 s) and the two are shown to agree.
"""

from __future__ import annotations

import json
import shutil
import sys

import numpy as np
import pytest
from conftest import EXAMPLE, run_cli

from mrmgen.config import ConfigError, load, with_overrides
from mrmgen.dynamics import pinocchio_model as pm
from mrmgen.dynamics.pinocchio_model import rnea
from mrmgen.runtime.ccontroller import CController, build_c_controller
from mrmgen.runtime.reference import ReferenceModel
from mrmgen.runtime.simulation.human import smooth_start
from mrmgen.runtime.simulation.metrics import ACCEPT_FORCE_RATIO, ACCEPT_INTENTION_RATIO, metrics
from mrmgen.runtime.simulation.outdir import MARKER
from mrmgen.runtime.simulation.perturb import perturbed_chain
from mrmgen.runtime.simulation.plant import Plant
from mrmgen.runtime.simulation.plant_layout import sense_layout
from mrmgen.runtime.simulation.simulate import run, simulate
from mrmgen.runtime.testdata.chains import random_chain

pytestmark = pytest.mark.skipif(shutil.which("gcc") is None, reason="needs gcc")

INTERFACE_KEYS = (
    "rms_intention_error_m",
    "rms_force_start_n",
    "rms_force_end_n",
    "max_abs_torque_nm",
    "rms_joint_error_rad",
)


@pytest.fixture(scope="module")
def chain():
    return load(EXAMPLE)


@pytest.fixture(scope="module")
def c_lib(chain, tmp_path_factory):
    """The example's generated controller as a shared library (built once)."""
    c = build_c_controller(chain, chain.simulation.initial_position, work_dir=tmp_path_factory.mktemp("ctrl"))
    return c.lib


def c_ctrl(chain, lib):
    return CController(lib, chain, chain.simulation.initial_position)


# ----------------------------------------------------------------------------- plant


def test_true_parameters_are_the_configured_perturbations(chain):
    true, ripple = perturbed_chain(chain, seed=3)
    p = chain.plant
    for k, (j, t) in enumerate(zip(chain.joints, true.joints)):
        tilt = np.degrees(np.arccos(np.clip(np.dot(j.axis, t.axis), -1, 1)))
        mtilt = np.degrees(np.arccos(np.clip(np.dot(j.motor_axis, t.motor_axis), -1, 1)))
        assert tilt == pytest.approx(p.axis_misalignment_deg[k], abs=1e-9)
        assert mtilt == pytest.approx(p.motor_misalignment_deg[k], abs=1e-9)
        assert t.friction.coulomb == pytest.approx(j.friction.coulomb * (1 + p.coulomb_error[k]))
        assert t.friction.static == pytest.approx(j.friction.static * (1 + p.static_error[k]))
        assert t.rotor_inertia == pytest.approx(j.rotor_inertia * (1 + p.rotor_inertia_error[k]))
    again, ripple2 = perturbed_chain(chain, seed=3)
    other, _ = perturbed_chain(chain, seed=4)
    assert again.joints == true.joints and np.array_equal(ripple, ripple2)  # reproducible
    assert other.joints[0].axis != true.joints[0].axis  # the seed matters


def test_ripple_acts_with_the_configured_amplitude_and_periods(chain):
    """The plant's ripple f_pos = A sin(P q + phi) (docs/explanation/model.md, section 7) is a motor-side torque: a
    plant without it, driven by tau, accelerates like the plant with it driven by tau + f_pos(q), where
    A and P are the configuration's (phi is the seed's draw)."""
    p = chain.plant
    assert max(p.ripple_amplitude) > 0
    flat = with_overrides(chain, {"plant": {"ripple_amplitude": [0.0] * chain.n}})
    rippled, smooth = Plant(chain, backend="c", seed=5), Plant(flat, backend="c", seed=5)
    phase = perturbed_chain(chain, seed=5)[1][:, 2]
    lay = sense_layout(chain.n)
    rng = np.random.default_rng(2)
    for _ in range(10):
        q, qd, tau = rng.uniform(-2, 2, chain.n), rng.normal(size=chain.n), rng.normal(size=chain.n) * 0.2
        f_pos = np.asarray(p.ripple_amplitude) * np.sin(np.asarray(p.ripple_periods) * q + phase)
        for plant, torque in ((rippled, tau + f_pos), (smooth, tau)):
            plant.reset(q, qd)
            plant.tau[:] = torque
        a, b = rippled.sense(1.0)[lay["qdd"]], smooth.sense(1.0)[lay["qdd"]]
        assert np.allclose(a, b, rtol=1e-12, atol=1e-12)
        rippled.tau[:] = tau  # and the ripple is felt: without the compensation they differ
        assert not np.allclose(rippled.sense(1.0)[lay["qdd"]], b, rtol=1e-9, atol=1e-9)


@pytest.mark.parametrize("path", ["link", "motor"])
def test_kernel_matches_the_literal_reference(chain, path):
    """The C kernel (O(n) IDC recursion, own kinematics) == docs/explanation/model.md, sections 7 and 9 written with
    ReferenceModel(true chain).idc, Pinocchio's M and c + g, NumPy's solve, on both interaction
    paths; and, independently of both, the sensor reading is Pinocchio's rnea at the same
    acceleration, minus J^T f on the link path (docs/explanation/model.md, section 9: M qdd + c + g = tau_s + J^T f),
    with f recomputed from Pinocchio's kinematics and the human's law, and the motor side balances:
    I_m beta qdd + friction + L + tau_s / beta = tau (+ J^T f on the motor path, eq. 1)."""
    chain = with_overrides(chain, {"plant": {"interaction_path": path}})
    pc, pn = Plant(chain, backend="c", seed=1), Plant(chain, backend="numpy", seed=1)
    true = ReferenceModel(pc.true_chain, sign_epsilon=pc.eps)
    gh, ch = chain.human.stiffness, chain.human.damping
    lay = sense_layout(2)
    rng = np.random.default_rng(0)
    for _ in range(20):
        q, qd = rng.uniform(-2, 2, 2), rng.normal(size=2)
        tau, t = rng.normal(size=2) * 0.2, rng.uniform(0, 10)
        for p in (pc, pn):
            p.reset(q, qd)
            p.tau[:] = tau
        a, b = pc.sense(t).copy(), pn.sense(t).copy()
        assert np.allclose(a, b, rtol=1e-11, atol=1e-11)
        qdd, tau_c, f = a[lay["qdd"]], a[lay["tau_c"]], a[lay["f"]]
        J = pm.jacobian(pc.pc, q)
        f_own = gh * (a[lay["x_hd"]] - pm.fk(pc.pc, q)) - ch * J @ qd
        assert np.allclose(f, f_own, rtol=1e-11, atol=1e-11) and np.linalg.norm(J.T @ f) > 1e-3
        tau_jf = J.T @ f_own
        want = rnea(pc.pc, q, qd, qdd) - (tau_jf if path == "link" else 0.0)
        assert np.allclose(tau_c, want, rtol=1e-11, atol=1e-11)
        motor_side = true.im * true.beta * qdd + pc.true_friction(t, q, qd)
        motor_side += true.idc(q, qd, qdd) + tau_c / true.beta
        assert np.allclose(motor_side, tau + (tau_jf if path == "motor" else 0.0), rtol=1e-10, atol=1e-12)


def test_idc_of_the_plant_is_the_reference_idc_with_true_axes(chain):
    """L_qdd qdd + L(q, qd, 0) of the plant's linear system is ReferenceModel(true).idc."""
    plant = Plant(chain, backend="numpy", seed=2)
    ref = ReferenceModel(plant.true_chain)
    nominal = ReferenceModel(chain)
    rng = np.random.default_rng(1)
    q, qd, qdd = rng.normal(size=(3, 2))
    zero = np.zeros(2)
    l_qdd = np.column_stack([plant.ref.idc(q, zero, e) for e in np.eye(2)])
    assert np.allclose(l_qdd @ qdd + plant.ref.idc(q, qd, zero), ref.idc(q, qd, qdd), atol=1e-15)
    assert not np.allclose(ref.idc(q, qd, qdd), nominal.idc(q, qd, qdd))  # the axes are off


@pytest.mark.slow
def test_numpy_and_c_plant_give_the_same_closed_loop(chain, c_lib):
    a = run(chain, controller=c_ctrl(chain, c_lib), duration=0.3, plant="reference", plant_backend="c")
    b = run(chain, controller=c_ctrl(chain, c_lib), duration=0.3, plant="reference", plant_backend="numpy")
    assert np.max(np.abs(a.q - b.q)) < 1e-12 and np.max(np.abs(a.tau - b.tau)) < 1e-10


@pytest.mark.slow
def test_halving_the_step_changes_the_trajectory_by_less_than_the_tolerance(chain, c_lib):
    """Default h = T_s / 4 = 0.25 ms. Halving it changes q by < 1e-8 rad and qd by < 1e-6 rad/s
    over 5 s of the closed loop (measured ~7e-11 rad, ~8e-9 rad/s); the change shrinks by about
    2^4 per halving (RK4), so h resolves the plant's fastest dynamics."""
    tr = {s: run(chain, controller=c_ctrl(chain, c_lib), duration=5.0, substeps=s) for s in (2, 4, 8)}
    d = lambda a, b, k: np.max(np.abs(getattr(tr[a], k) - getattr(tr[b], k)))  # noqa: E731
    assert d(4, 8, "q") < 1e-8 and d(4, 8, "qd") < 1e-6
    assert d(4, 8, "tau") < 1e-6 and d(4, 8, "force") < 1e-5
    assert d(2, 4, "q") / d(4, 8, "q") > 8  # fourth order, not a plateau


@pytest.mark.parametrize("engine, compiled", [("mrmgen", True), ("mrmgen", False), ("mujoco", True)])
def test_a_run_starts_with_the_arm_held_at_rest(engine, compiled):
    """At t = 0 the arm rests at q0, held until the controller's first command (start.py): the
    acceleration the sensor sees is zero and the torque sensor reads the static load, g(q0) of the
    true chain, on each plant the loops run."""
    from mrmgen.runtime.simulation.simulate import _plant

    chain = random_chain(3, 1)
    q0 = np.array(chain.simulation.initial_position, float)
    pl = _plant(chain, q0, 0, 8, engine, compiled, "c")
    lay = sense_layout(chain.n)
    out = pl.sense(0.0).copy()
    g = rnea(pm.build_pinocchio(pl.true_chain), q0, np.zeros(3), np.zeros(3))
    assert np.max(np.abs(out[lay["qdd"]])) < 1e-9 * np.max(np.abs(g)), out[lay["qdd"]]
    assert np.allclose(out[lay["tau_c"]], g, rtol=1e-9, atol=1e-12), (out[lay["tau_c"]], g)
    assert np.max(np.abs(g)) > 0.1  # a load to hold: the check is not of an arm that needs none


def test_smooth_start_and_intended_motion(chain):
    plant = Plant(chain)
    hu = plant.human
    assert np.allclose(hu.intended_joints(0.0), plant.q0)
    eps = 1e-4
    v0 = (hu.intended_joints(eps) - hu.intended_joints(0.0)) / eps
    assert np.all(np.abs(v0) < 1e-6)  # starts at rest
    assert smooth_start(hu.ramp_time, hu.ramp_time) == 1.0
    # the human is at rest where the robot starts: no force at t = 0
    out = plant.sense(0.0)
    assert np.allclose(out[sense_layout(plant.n)["f"]], 0.0, atol=1e-12)


# ----------------------------------------------------------------------------- controller in the loop


@pytest.mark.slow
def test_python_and_c_controllers_give_the_same_trajectories(chain, c_lib):
    """Same plant, same human: the reference and the compiled C agree to rounding, in the loop."""
    a = run(chain, controller="python", duration=2.0)
    b = run(chain, controller=c_ctrl(chain, c_lib), duration=2.0)
    assert np.max(np.abs(a.q - b.q)) < 1e-9
    assert np.max(np.abs(a.tau - b.tau)) < 1e-8
    assert np.max(np.abs(a.x_hat - b.x_hat)) < 1e-9
    assert np.max(np.abs(a.w2 - b.w2)) < 1e-9
    assert np.all(a.status == 0) and np.all(b.status == 0)


@pytest.mark.slow
def test_the_estimate_converges_to_the_humans_intention(chain, c_lib):
    """The sign of the intention law (docs/explanation/model.md, section 3: W1dot = +a f zeta): the estimate follows
    x_Hd. With the opposite sign it runs away (docs/explanation/model.md, section 3: 6.5 times the motion)."""
    tr = run(chain, controller=c_ctrl(chain, c_lib), duration=12.0)
    late = tr.t >= 4.0
    motion = tr.x_hd[late] - tr.x0
    est = tr.x_hat[late] - tr.x0
    err = np.sqrt(np.mean(np.sum((est - motion) ** 2, axis=1)))
    size = np.sqrt(np.mean(np.sum(motion**2, axis=1)))
    assert err < 0.25 * size
    for d in (0, 1):  # the plane of motion
        assert np.corrcoef(est[:, d], motion[:, d])[0, 1] > 0.98
    off = run(chain, controller=c_ctrl(chain, c_lib), duration=12.0, intention=False)
    assert np.allclose(off.x_hat, off.x_hat[0])  # holds its start
    assert np.sqrt(np.mean(np.sum((off.x_hat[late] - tr.x_hd[late]) ** 2, axis=1))) > 3 * err


def test_switches_freeze_the_weights(chain, c_lib):
    tr = run(chain, controller=c_ctrl(chain, c_lib), duration=1.0, adaptation=False)
    assert np.allclose(tr.w2, tr.w2[0])
    tr = run(chain, controller=c_ctrl(chain, c_lib), duration=1.0)
    assert not np.allclose(tr.w2, tr.w2[0])


# ----------------------------------------------------------------------------- acceptance


def _assert_accepted(m):
    assert m["intention_error_ratio"] < ACCEPT_INTENTION_RATIO, m
    assert m["force_ratio_end"] < ACCEPT_FORCE_RATIO, m
    assert np.all(np.array(m["max_abs_torque_per_joint_nm"]) <= np.array(m["torque_limit_nm"]))
    assert m["status_errors"] == 0
    assert m["acceptance"]["passed"]


@pytest.mark.slow
def test_acceptance_of_the_bundled_example(chain, c_lib):
    """30 s, the example as configured, the C controller (~5 s)."""
    _assert_accepted(metrics(run(chain, controller=c_ctrl(chain, c_lib), duration=30.0)))


@pytest.mark.slow
@pytest.mark.parametrize("seed", [1, 2])
def test_acceptance_does_not_hang_on_one_draw_of_the_perturbations(chain, c_lib, seed):
    """Other misalignment directions and ripple phases (same magnitudes)."""
    _assert_accepted(metrics(run(chain, controller=c_ctrl(chain, c_lib), duration=30.0, seed=seed)))


# ----------------------------------------------------------------------------- outputs


@pytest.mark.slow
def test_metrics_json_and_figures(chain, tmp_path, capsys, monkeypatch):
    out = tmp_path / "sim"
    monkeypatch.setattr(sys.stderr, "isatty", lambda: True)  # the captured stderr stands for a terminal
    m = simulate(EXAMPLE, out, controller="c", duration=1.5, seed=7, progress=True)
    data = json.loads((out / "metrics.json").read_text())
    for key in INTERFACE_KEYS:
        assert np.isfinite(data[key]) and data[key] == pytest.approx(m[key])
    assert data["seed"] == 7 and data["duration_s"] == pytest.approx(1.5)
    assert data["controller"] == "c" and data["status_errors"] == 0
    names = {
        "fig1_joint_positions.png",
        "fig2_intention_error.png",
        "fig3_tracking_errors.png",
        "fig4_control_torques.png",
        "fig5_fuzzy_weights.png",
        "fig6_membership_functions.png",
        "fig7_intention_estimate.png",
        "fig8_interaction_force.png",
        "fig9_impedance_error.png",
        "fig10_verdict.png",
    }
    assert names <= set(data["figures"])
    for name in names:
        assert (out / name).read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"
    err = capsys.readouterr().err
    assert "100%" in err and "[" in err  # the progress bar, on stderr
    monkeypatch.setattr(sys.stderr, "isatty", lambda: False)  # a pipe or a log: no bar
    simulate(EXAMPLE, None, controller="python", duration=0.05, progress=True)
    assert capsys.readouterr().err == ""


def test_overrides_are_validated_like_the_file(chain):
    with pytest.raises(ConfigError, match="plant.axis_misalignment_deg"):
        with_overrides(chain, {"plant": {"axis_misalignment_deg": -1.0}})
    with pytest.raises(ConfigError, match="unknown key"):
        with_overrides(chain, {"human": {"stifness": 1.0}})
    c = with_overrides(chain, {"human": {"stiffness": 150.0}})
    assert c.human.stiffness == 150.0 and chain.human.stiffness == 200.0


@pytest.mark.slow
def test_cli_simulate(tmp_path):
    out = tmp_path / "cli"
    r = run_cli("simulate", EXAMPLE, "--out", out, "--controller", "c", "--duration", "2", "--seed", "2")
    assert r.returncode == 0, r.stderr
    assert r.stdout.strip().splitlines()[-1] == "accepted"  # the verdict, last (1 s is too short to be)
    assert "warning" not in r.stderr
    data = json.loads((out / "metrics.json").read_text())
    assert data["seed"] == 2 and data["duration_s"] == pytest.approx(2.0) and data["controller"] == "c"
    for key in INTERFACE_KEYS:
        assert np.isfinite(data[key]) and data[key] >= 0
        assert f"{key:<26} {data[key]:.4g}" in r.stdout  # what it printed is what it wrote
    assert "\r" not in r.stderr  # not a terminal: no progress bar


@pytest.mark.slow
def test_cli_simulate_owns_its_folder(tmp_path):
    """Like generate: a folder simulate wrote before is taken back, its stale files (here a
    7-joint run's figure) removed, anything else kept; a foreign non-empty folder is refused."""
    out = tmp_path / "sim"
    argv = ("simulate", EXAMPLE, "--controller", "python", "--duration", "0.05", "--quiet")
    # 0.05 s is too short to be accepted (exit 1); the folder is written all the same
    assert run_cli(*argv, "-o", out).returncode == 1
    marker = json.loads((out / MARKER).read_text())
    assert "metrics.json" in marker["files"] and "fig1_joint_positions.png" in marker["files"]
    (out / "joint7_position.png").write_bytes(b"old")
    (out / MARKER).write_text(json.dumps({**marker, "files": [*marker["files"], "joint7_position.png"]}))
    (out / "notes.txt").write_text("mine")
    assert run_cli(*argv, "--output", out).returncode == 1
    assert not (out / "joint7_position.png").exists() and (out / "notes.txt").read_text() == "mine"
    assert (out / "metrics.json").exists()

    foreign = tmp_path / "foreign"
    foreign.mkdir()
    (foreign / "thesis.tex").write_text("keep")
    r = run_cli(*argv, "-o", foreign)
    assert r.returncode == 2 and "refusing" in r.stderr and "Traceback" not in r.stderr
    assert sorted(p.name for p in foreign.iterdir()) == ["thesis.tex"]


def test_the_verdict_is_known_before_the_figures_and_an_interrupted_drawing_keeps_the_earlier_run(
    tmp_path, monkeypatch
):
    """The metrics (and so the verdict) are handed out before any figure is drawn; metrics.json
    and the figures are swapped in together, so a run stopped while drawing leaves the earlier
    run's files, every one, and no scratch folder."""
    from mrmgen.runtime.simulation import figure_cache

    out = tmp_path / "sim"
    simulate(EXAMPLE, out, controller="c", duration=0.3, seed=1, progress=False)
    assert (out / "fig10_verdict.png").exists()
    earlier = {p.name: p.read_bytes() for p in out.iterdir()}
    seen = {}
    real = figure_cache.figure_files

    def drawing(tr, m):
        seen["drawn after the metrics"] = "metrics" in seen
        return real(tr, m)

    monkeypatch.setattr(figure_cache, "figure_files", drawing)
    m = simulate(
        EXAMPLE, out, controller="c", duration=0.3, seed=2, progress=False, on_metrics=lambda m: seen.update(metrics=m)
    )
    assert seen["drawn after the metrics"] and seen["metrics"]["seed"] == 2
    assert sorted(json.loads((out / MARKER).read_text())["files"]) == sorted(["metrics.json", *m["figures"]])
    assert all((out / name).read_bytes()[:8] == b"\x89PNG\r\n\x1a\n" for name in m["figures"])
    earlier = {p.name: p.read_bytes() for p in out.iterdir()}

    def stopped(*_a, **_k):
        raise KeyboardInterrupt

    monkeypatch.setattr(figure_cache, "figure_files", stopped)
    with pytest.raises(KeyboardInterrupt):
        simulate(EXAMPLE, out, controller="c", duration=0.3, seed=3, progress=False)
    assert {p.name: p.read_bytes() for p in out.iterdir()} == earlier
    assert sorted(p.name for p in tmp_path.iterdir()) == ["sim"]  # no scratch folder beside it
