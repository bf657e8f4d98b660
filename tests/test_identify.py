"""mrmgen identify: friction and rotor inertia recovered from logs of simulated plants with known
parameters, parameters a log does not excite reported and kept, bad logs refused, the
configuration written back with its comments."""

from __future__ import annotations

import tomllib

import numpy as np
import pytest
from conftest import EXAMPLE, run_cli, to_toml

import mrmgen
from mrmgen.config import load, with_overrides
from mrmgen.runtime.identification.estimate import NAMES
from mrmgen.runtime.identification.excite import excite
from mrmgen.runtime.identification.log import columns, experiment_log, log_bytes, log_frame, read_log
from mrmgen.runtime.reference import ReferenceModel
from mrmgen.runtime.simulation.perturb import perturbed_chain
from mrmgen.runtime.testdata.chains import random_config

NOISE = 0.01  # of each reading's peak over the experiment
NO_RIPPLE = {"plant": {"ripple_amplitude": 0.0}}  # f_pos is not a parameter identify estimates


def true_values(chain, seed):
    """(n x 5) f_b, f_c, f_s, f_t, I_m of the plant simulate builds for `chain` and `seed`."""
    true, _ = perturbed_chain(chain, chain.plant, seed)
    return np.array([[*j.friction.as_tuple(), j.rotor_inertia] for j in true.joints])


def noisy_experiment(config, seed, tmp_path):
    """The excitation experiment with sensor noise of NOISE times each reading's peak (the
    encoders at 1e-4 rad: 1 % of the motion would be 0.01 rad, which no encoder has), its log
    written to tmp_path; (the log's path, the chain it ran, the plant's true values)."""
    _, tr = excite(config, seed=seed, overrides=NO_RIPPLE)
    plant = {
        "ripple_amplitude": 0.0,
        "velocity_noise": list(NOISE * np.abs(tr.qd).max(axis=0)),
        "torque_noise": list(NOISE * np.abs(tr.tau_c).max(axis=0)),
        "position_noise": 1e-4,
    }
    frame, tr = excite(config, seed=seed, overrides={"plant": plant})
    path = tmp_path / "log.parquet"
    path.write_bytes(log_bytes(frame))
    return path, tr.chain, true_values(tr.chain, seed)


def assert_within(result, true, tolerance):
    errors = {}
    for j, row in zip(result.joints, true):
        for e, t in zip(j.estimates, row):
            assert e.identified, (j.name, e.name, e.reason)
            errors[f"{j.name}.{e.name}"] = e.value / t - 1
    worst = max(errors, key=lambda k: abs(errors[k]))
    assert abs(errors[worst]) < tolerance, (worst, errors)
    return errors


@pytest.mark.slow
def test_paper_example_recovers_the_plant_within_5_percent(tmp_path):
    """The plant's true friction (30 % off the configured) and rotor inertia (10 % off), from the
    compiled plant's log at 1 % sensor noise: every parameter within 5 %."""
    log, chain, true = noisy_experiment(EXAMPLE, 0, tmp_path)
    result = mrmgen.identify(log, EXAMPLE)
    assert_within(result, true, 0.05)
    configured = np.array([[*j.friction.as_tuple(), j.rotor_inertia] for j in load(EXAMPLE).joints])
    assert np.all(np.abs(true / configured - 1) >= 0.1 - 1e-9)  # what was found is not the start


@pytest.mark.slow
def test_random_three_joint_chain_recovers_the_plant_within_5_percent(tmp_path):
    """Skewed axes, tilted motors, gravity across the axes: the same, on a random chain."""
    path = tmp_path / "rnd3.toml"
    path.write_text(to_toml(random_config(3, 1, name="rnd3")))
    log, chain, true = noisy_experiment(path, 0, tmp_path)
    result = mrmgen.identify(log, path)
    assert_within(result, true, 0.05)


@pytest.mark.slow
def test_the_human_of_a_normal_run_does_not_excite_the_stribeck_shape(tmp_path):
    """The paper example's closed loop, 0.25 rad at 0.1 Hz: the joints never reach the Stribeck
    velocity (0.22 rad/s), so f_t is reported as not identified and keeps its configured value."""
    out = tmp_path / "sim"
    m = mrmgen.simulate(EXAMPLE, out, controller="c", figures=False, log=True, overrides=NO_RIPPLE)
    assert m["acceptance"]["passed"]
    written = tmp_path / "identified.toml"
    result = mrmgen.identify(out / "log.parquet", EXAMPLE, written)
    for j in result.joints:
        ft = next(e for e in j.estimates if e.name == "f_t")
        assert not ft.identified and ft.value == 20.0 and "Stribeck velocity" in ft.reason, ft
    joints = tomllib.loads(written.read_text())["joints"]
    assert [j["friction"]["stribeck"] for j in joints] == [20.0, 20.0]


# ----------------------------------------------------------------------------- synthetic logs
# What identify must report about a log's excitation, not how well it knows a plant (the tests
# above): logs of one joint written out here, eq. (1) with the configured parameters, a made-up
# link (inertia LINK, torque LOAD sin q) and a PD following a chosen speed profile, the command
# held over each period as in a real log.

LINK, LOAD = 0.01, 0.2


def joint_log(chain, profile, duration=20.0, ts=1e-3, substeps=4):
    """The log of `chain`'s single joint following profile(t) -> (position offset, speed, acceleration)."""
    ref = ReferenceModel(chain)
    beta, motor = float(ref.beta[0]), float(ref.im[0] * ref.beta[0])
    inertia = motor + LINK / beta

    def qdd(q, qd, tau):
        return (tau - ref.friction(None, np.array([qd]))[0] - LOAD * np.sin(q) / beta) / inertia

    t = np.arange(0.0, duration, ts)
    p, v, a = profile(t)
    q0 = 0.3
    kp, kd = inertia * (2 * np.pi * 5) ** 2, 2 * inertia * 2 * np.pi * 5
    rows = np.zeros((len(t), 4))  # q, qd, tau, tau_c
    q, qd, tau = q0, 0.0 + v[0], 0.0
    for k in range(len(t)):
        tau_c = LINK * qdd(q, qd, tau) + LOAD * np.sin(q)  # read at t_k, before the new command acts
        tau = motor * a[k] + ref.friction(None, np.array([v[k]]))[0] + (LINK * a[k] + LOAD * np.sin(q0 + p[k])) / beta
        tau += kp * (q0 + p[k] - q) + kd * (v[k] - qd)
        rows[k] = q, qd, tau, tau_c
        h = ts / substeps
        for _ in range(substeps):  # RK4 with the command held
            k1 = (qd, qdd(q, qd, tau))
            k2 = (qd + h / 2 * k1[1], qdd(q + h / 2 * k1[0], qd + h / 2 * k1[1], tau))
            k3 = (qd + h / 2 * k2[1], qdd(q + h / 2 * k2[0], qd + h / 2 * k2[1], tau))
            k4 = (qd + h * k3[1], qdd(q + h * k3[0], qd + h * k3[1], tau))
            q += h / 6 * (k1[0] + 2 * k2[0] + 2 * k3[0] + k4[0])
            qd += h / 6 * (k1[1] + 2 * k2[1] + 2 * k3[1] + k4[1])
    return log_frame(t, rows[:, :1], rows[:, 1:2], rows[:, 2:3], rows[:, 3:4])


def triangle(speed, amplitude):
    from mrmgen.runtime.identification.excite import triangle_profile

    return lambda t: tuple(x[:, 0] for x in triangle_profile(t, np.array([speed]), np.array([amplitude])))


def sine(offset, amplitude, hz):
    w = 2 * np.pi * hz
    return lambda t: (
        offset * t - amplitude / w * np.cos(w * t) + amplitude / w,
        offset + amplitude * np.sin(w * t),
        amplitude * w * np.cos(w * t),
    )


@pytest.fixture(scope="module")
def single():
    from mrmgen.config import from_dict

    data = tomllib.loads(EXAMPLE.read_text())
    data["joints"] = data["joints"][:1]
    data["simulation"]["initial_position"] = 0.3
    return from_dict(data, source="<one joint>")


def identify_frame(chain, frame, tmp_path, name="log.csv"):
    path = tmp_path / name
    path.write_bytes(log_bytes(frame, "csv" if name.endswith(".csv") else "parquet"))
    return mrmgen.identify(path, chain)


def estimate(result, name):
    return next(e for e in result.joints[0].estimates if e.name == name)


def test_a_log_that_excites_everything_identifies_everything(single, tmp_path):
    """The check that the three tests below fail for the log's sake, not the estimator's: the
    excitation experiment's profile, the configured parameters found."""
    result = identify_frame(single, joint_log(single, triangle(1.1, 0.5)), tmp_path)
    for e in result.joints[0].estimates:
        assert e.identified, e
        assert abs(e.value / e.configured - 1) < 0.002, e


def test_no_speed_above_the_stribeck_velocity_leaves_f_t_unexcited(single, tmp_path):
    result = identify_frame(single, joint_log(single, sine(0.0, 0.12, 0.5)), tmp_path)  # v_s = 0.22 rad/s
    ft = estimate(result, "f_t")
    assert not ft.identified and ft.value == ft.configured and "Stribeck velocity" in ft.reason, ft


def test_no_velocity_reversal_leaves_coulomb_confounded_with_an_offset(single, tmp_path):
    result = identify_frame(single, joint_log(single, sine(0.6, 0.5, 0.3)), tmp_path)  # always > 0
    fc = estimate(result, "f_c")
    assert not fc.identified and fc.value == fc.configured, fc
    assert "reversal" in fc.reason, fc


def test_no_acceleration_leaves_the_rotor_inertia_unexcited(single, tmp_path):
    result = identify_frame(single, joint_log(single, sine(0.5, 0.0, 0.3)), tmp_path)  # constant speed
    im = estimate(result, "I_m")
    assert not im.identified and im.value == im.configured and "acceleration" in im.reason, im


# ----------------------------------------------------------------------------- the log written by simulate


def test_simulate_log_holds_what_the_controller_read(tmp_path):
    """simulate --log: exactly the columns identify reads; the speeds are the true ones plus the
    configured sensor noise, the same draw the controller saw."""
    from mrmgen.runtime.simulation.simulate import run

    chain = with_overrides(load(EXAMPLE), {"plant": {"velocity_noise": 0.02, "torque_noise": 0.01}})
    tr = run(chain, controller="python", duration=0.5)
    frame = experiment_log(tr)
    assert list(frame.columns) == columns(2)
    for i in (1, 2):
        e = frame[f"qd_{i}"].to_numpy() - tr.qd[:, i - 1]
        assert 0.018 < np.std(e) < 0.022
        np.testing.assert_array_equal(frame[f"tau_{i}"].to_numpy(), tr.tau[:, i - 1])
    r = run_cli(
        "simulate", EXAMPLE, "-o", tmp_path / "sim", "--controller", "python", "--duration", "0.2", "--log", "--quiet"
    )
    assert r.returncode in (0, 1), r.stderr
    log = read_log(tmp_path / "sim" / "log.parquet", load(EXAMPLE))
    assert log.tau_jf is None and len(log.t) == 200


def test_motor_path_log_carries_tau_jf(tmp_path):
    from mrmgen.runtime.simulation.simulate import run

    motor = EXAMPLE.parent / "paper_2dof_motor.toml"
    tr = run(motor, controller="python", duration=0.3)
    frame = experiment_log(tr)
    assert list(frame.columns) == columns(2, tau_jf=True)
    J = ReferenceModel(tr.chain).jacobian_many(tr.q)
    np.testing.assert_allclose(frame[["tau_jf_1", "tau_jf_2"]].to_numpy(), np.einsum("kan,ka->kn", J, tr.force))


# ----------------------------------------------------------------------------- bad input, outputs


def synthetic_log(chain, qd_of_t, duration, ts=1e-3):
    """A log of `chain`'s joints moving at qd_of_t(t) (N x n), eq. (1) at the configured
    parameters sampled in continuous time (not held: the estimate is off by some per cent,
    which these tests of the command line do not look at)."""
    t = np.arange(0.0, duration, ts)
    qd = qd_of_t(t)
    q = 0.3 + np.cumsum(qd, axis=0) * ts
    qdd = np.gradient(qd, ts, axis=0)
    ref = ReferenceModel(chain)
    tau_c = 0.2 * np.sin(q)
    tau = [ref.im * ref.beta * qdd[k] + ref.friction(None, qd[k]) + ref.idc(q[k], qd[k], qdd[k]) for k in range(len(t))]
    return log_frame(t, q, qd, np.array(tau) + tau_c / ref.beta, tau_c)


@pytest.fixture
def good_log(tmp_path):
    """A valid CSV log of the paper example, 3 s of a synthetic rich motion."""
    chain = load(EXAMPLE)
    tri = lambda t: np.column_stack([1.1 * (1 - 4 * np.abs(np.mod(t / 1.8, 1.0) - 0.5))] * 2)  # noqa: E731
    frame = synthetic_log(chain, tri, duration=3.0)
    path = tmp_path / "good.csv"
    path.write_bytes(log_bytes(frame, "csv"))
    return path, frame


def _refused(tmp_path, frame, name, *words):
    path = tmp_path / name
    if frame is not None:
        path.write_bytes(log_bytes(frame, "csv"))
    out = tmp_path / "out.toml"
    r = run_cli("identify", path, EXAMPLE, "-o", out)
    assert r.returncode == 2, r.stdout + r.stderr
    assert "Traceback" not in r.stderr and str(path) in r.stderr, r.stderr
    for w in words:
        assert w in r.stderr, (w, r.stderr)
    assert not out.exists()  # nothing half-written


def test_a_missing_column_is_named(good_log, tmp_path):
    _refused(tmp_path, good_log[1].drop(columns="tau_c_2"), "a.csv", "tau_c_2")


def test_a_column_of_a_joint_the_configuration_lacks_is_named(good_log, tmp_path):
    frame = good_log[1].copy()
    frame["q_3"] = 0.0
    _refused(tmp_path, frame, "b.csv", "q_3", "2 joints")


def test_a_value_that_is_not_finite_is_named_with_its_row(good_log, tmp_path):
    frame = good_log[1].copy()
    frame.loc[4, "qd_1"] = np.nan
    _refused(tmp_path, frame, "c.csv", "qd_1", "row 5")
    frame = good_log[1].copy()
    frame["tau_2"] = frame["tau_2"].astype(object)
    frame.loc[7, "tau_2"] = "abc"
    _refused(tmp_path, frame, "d.csv", "tau_2", "row 8")


def test_a_log_too_short_is_refused(good_log, tmp_path):
    _refused(tmp_path, good_log[1].iloc[:500], "e.csv", "rows", "at least")


def test_uneven_time_and_other_formats_are_refused(good_log, tmp_path):
    frame = good_log[1].copy()
    frame.loc[100:, "t"] += 0.0005
    _refused(tmp_path, frame, "f.csv", "column t", "row 101")
    (tmp_path / "g.txt").write_text("t\n0\n")
    _refused(tmp_path, None, "g.txt", ".csv or .parquet")
    (tmp_path / "h.parquet").write_text("not parquet")
    _refused(tmp_path, None, "h.parquet", "Parquet")
    _refused(tmp_path, None, "missing.csv", "no such file")


def test_outputs_never_replace_an_input_or_an_existing_file_unasked(good_log, tmp_path):
    log, _ = good_log
    config = tmp_path / "robot.toml"
    config.write_text(EXAMPLE.read_text())
    before = config.read_text()
    r = run_cli("identify", log, config, "-o", config, "--force")
    assert r.returncode == 2 and "is the configuration" in r.stderr, r.stderr
    r = run_cli("identify", log, config, "-o", log, "--force")
    assert r.returncode == 2 and "is the log" in r.stderr, r.stderr
    existing = tmp_path / "existing.toml"
    existing.write_text("keep me")
    r = run_cli("identify", log, config, "-o", existing)
    assert r.returncode == 2 and "--force" in r.stderr and existing.read_text() == "keep me", r.stderr
    r = run_cli("identify", "--excite", tmp_path / "new.parquet", config, "-o", tmp_path / "new.parquet")
    assert r.returncode == 2 and "is the log" in r.stderr and not (tmp_path / "new.parquet").exists(), r.stderr
    r = run_cli("identify", log, config, "--duration", "5")
    assert r.returncode == 2 and "--excite" in r.stderr, r.stderr
    r = run_cli("identify", log, config, "-o", existing, "--force")
    assert r.returncode == 0, r.stderr
    assert config.read_text() == before


def test_the_written_configuration_keeps_the_comments_and_changes_only_what_was_identified(good_log, tmp_path):
    log, _ = good_log
    out = tmp_path / "identified.toml"
    result = mrmgen.identify(log, EXAMPLE, out)
    old, new = EXAMPLE.read_text().splitlines(), out.read_text().splitlines()
    assert len(old) == len(new)
    changed = [(a, b) for a, b in zip(old, new) if a != b]
    identified = {(j.name, e.key): e for j in result.joints for e in j.estimates if e.identified}
    assert len(changed) == len(identified) == 10
    for a, b in changed:
        key = a.split("=")[0].strip()
        assert b.startswith(f"{key} = ") and "identified from good.csv" in b, b
        if "#" in a:
            assert a.split("#", 1)[1].strip() in b, (a, b)  # the old comment kept
    got = load(out)
    for i, j in enumerate(got.joints):
        for e in result.joints[i].estimates:
            value = j.rotor_inertia if e.key == "rotor_inertia" else getattr(j.friction, e.key.split(".")[1])
            assert value == pytest.approx(e.value, rel=1e-4)


def test_an_assembly_is_refused_before_any_work(good_log, tmp_path):
    log, _ = good_log
    r = run_cli("identify", log, EXAMPLE.parent / "improv6.toml", "-o", tmp_path / "x.toml")
    assert r.returncode == 2 and "assemble" in r.stderr, r.stderr


def test_every_parameter_is_reported(good_log):
    log, _ = good_log
    result = mrmgen.identify(log, EXAMPLE)
    text = result.table()
    for j in result.joints:
        assert [e.name for e in j.estimates] == list(NAMES)
        assert f"joint {j.name}" in text
    for word in ("configured", "estimate", "std. error", "excitation", "offset"):
        assert word in text
