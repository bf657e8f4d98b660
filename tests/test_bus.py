"""The bus of controller.layout = "modules" (docs/bus.md): the frame arithmetic against published
frame lengths, the budget and generate's refusal, and the bus in the simulated loop (the ideal bus
is the central loop; latency, loss, drift and timeouts do what the docs say; the latency the
prediction allows is where the simulation stops being stable)."""

from __future__ import annotations

import json

import numpy as np
import pytest
from conftest import EXAMPLE, run_cli, to_toml

from mrmgen.buses import BUSES, bus_budget, cycle_budget, frame_bits, frame_time, timeout_periods
from mrmgen.config import ConfigError, from_dict, load, with_overrides
from mrmgen.messages import STATE, TARGET, crc16
from mrmgen.runtime.simulation.metrics import metrics
from mrmgen.runtime.simulation.simulate import run
from mrmgen.status import NODE_STATUS


def modular(chain, **bus):
    return with_overrides(chain, {"controller": {"layout": "modules"}, "bus": bus})


# ----------------------------------------------------------------------------- frames and budget


def test_can_frames_have_their_published_lengths():
    """CAN 2.0A with an 11-bit identifier: 47 + 8 s bits, worst-case stuffing of the 34 + 8 s bits
    from SOF to the CRC (Davis et al. 2007, "Controller Area Network (CAN) schedulability analysis:
    refuted, revisited and revised"): 55 bits empty, 135 bits with 8 bytes."""
    can = BUSES["can"]
    assert sum(frame_bits(can, 0)) == 55 and sum(frame_bits(can, 8)) == 135
    assert frame_time(can, 8) == pytest.approx(135e-6)
    with pytest.raises(ValueError):
        frame_bits(can, 9)


def test_can_fd_pads_to_its_lengths_and_switches_rates():
    fd = BUSES["can-fd"]
    assert frame_bits(fd, 22) == frame_bits(fd, 24)  # DLC 13: 24 bytes
    nominal, data = frame_bits(fd, 64)
    assert nominal == 34 and data == 37 + 512 + (5 + 512 - 1) // 4  # CRC-21 beyond 16 bytes
    assert frame_time(fd, 64) == pytest.approx(34 / 1e6 + data / 5e6)
    assert frame_time(fd, 64, bitrate=2e6) == pytest.approx(34 / 1e6 + data / 2e6)  # the arbitration stays


def test_ethercat_packs_a_phase_into_one_frame():
    """Two datagrams of 22 bytes: 40 bytes of frame (preamble, MAC header, EtherCAT header, FCS,
    gap) and 2 x (12 + 22): 108 bytes at 100 Mbit/s."""
    b = cycle_budget(2, 1e-3, "double", "ethercat")
    states = [m for m in b.messages if m.message == "state"]
    assert sum(m.time_s for m in states) == pytest.approx(8 * (40 + 2 * (12 + 22)) / 100e6)
    assert b.frames == 2


def test_the_budget_counts_every_message_of_a_period():
    b = cycle_budget(7, 1e-3, "double", "can")
    assert [(m.message, m.node) for m in b.messages] == [("state", i) for i in range(1, 8)] + [
        ("target", i) for i in range(1, 8)
    ]
    assert b.bytes == 7 * (STATE.size() + TARGET.size()) == 7 * (22 + 38)
    assert b.frames == 7 * (3 + 5)  # 22 bytes in 3 CAN frames, 38 in 5
    assert b.bus_time_s == pytest.approx(sum(m.time_s for m in b.messages))
    assert not b.fits and b.lowest_sample_period_s == b.bus_time_s
    assert cycle_budget(7, b.lowest_sample_period_s, "double", "can").fits
    assert cycle_budget(7, 1e-3, "double", "ideal").bus_time_s == 0.0


def test_the_budget_reads_the_chains_bus():
    chain = modular(load(EXAMPLE), kind="can-fd", bitrate=2e6)
    b = bus_budget(chain, "float")
    assert (b.kind, b.bitrate, b.nominal_bitrate, b.precision, b.modules) == ("can-fd", 2e6, 1e6, "float", 2)
    assert bus_budget(chain, kind="can").bitrate == 1e6  # another kind: its own rate


def test_the_crc_is_ccitt_false():
    assert crc16(b"123456789") == 0x29B1


# ----------------------------------------------------------------------------- refusals


def _config(tmp_path, name="robot.toml", **sections) -> str:
    text = (EXAMPLE.read_text() + "\n" + to_toml(sections)) if sections else EXAMPLE.read_text()
    p = tmp_path / name
    p.write_text(text)
    return str(p)


def test_generate_refuses_messages_that_do_not_fit_the_period(tmp_path):
    cfg = _config(tmp_path, controller={"layout": "modules"}, bus={"kind": "can"})
    out = tmp_path / "out"
    r = run_cli("generate", cfg, "-o", out)
    assert r.returncode == 2 and "Traceback" not in r.stderr
    assert "controller.sample_period, bus.kind" in r.stderr and "lowest sample period that fits is 2.08 ms" in r.stderr
    assert not out.exists()
    ok = _config(tmp_path, "fits.toml", controller={"layout": "modules", "sample_period": 0.0021}, bus={"kind": "can"})
    assert run_cli("generate", ok, "-o", out).returncode == 0 and (out / "modules" / "paper_2dof_bus.h").is_file()


def test_a_round_trip_longer_than_the_timeout_is_refused(tmp_path):
    cfg = _config(tmp_path, controller={"layout": "modules"}, bus={"latency_s": 0.003})
    out = tmp_path / "out"
    for verb in (("generate", cfg, "-o", out), ("simulate", cfg, "-o", out, "--duration", "1")):
        r = run_cli(*verb)
        assert r.returncode == 2 and "bus.latency_s" in r.stderr and "Traceback" not in r.stderr
        assert not out.exists()
    r = run_cli("simulate", EXAMPLE, "-o", out, "--set", "bus.timeout_s=0.004", "--set", "bus.latency_s=0.002")
    assert r.returncode == 2 and "bus.latency_s" in r.stderr and not out.exists()
    with pytest.raises(ConfigError, match="bus.loss"):
        modular(load(EXAMPLE), loss=1.0)


def test_the_module_count_is_refused_on_the_command_line(tmp_path):
    from mrmgen.runtime.testdata.chains import random_config

    data = random_config(40, 2)
    data["controller"] = {"layout": "modules"}
    p = tmp_path / "long.toml"
    p.write_text(to_toml(data))
    r = run_cli("generate", p, "-o", tmp_path / "out")
    assert r.returncode == 2 and "controller.layout" in r.stderr and "31" in r.stderr
    assert not (tmp_path / "out").exists()
    with pytest.raises(ConfigError):
        from_dict(data)


def test_buses_lists_the_table_and_a_configurations_budget(tmp_path):
    r = run_cli("buses")
    assert r.returncode == 0 and all(name in r.stdout for name in BUSES) and "55.00-135.00 us" in r.stdout
    r = run_cli("buses", EXAMPLE, "--precision", "float")
    assert r.returncode == 0 and r.stdout.count("per period") == len(BUSES) and "does NOT fit" in r.stdout


# ----------------------------------------------------------------------------- the bus in the loop


@pytest.mark.slow
def test_the_ideal_bus_is_the_central_loop():
    """Every event of a period on t_k, in the central step's order: the same trajectory bit for bit."""
    chain = load(EXAMPLE)
    central = run(chain, controller="c", duration=1.0)
    modules = run(modular(chain), controller="c", duration=1.0)
    for key in ("q", "qd", "tau", "tau_c", "force", "q_d", "x_hat", "z", "w2", "status"):
        assert np.array_equal(getattr(central, key), getattr(modules, key)), key
    bus = modules.settings["bus"]
    assert bus["messages_lost"] == 0 and bus["module_steps_without_new_target"] == 0
    assert bus["max_target_age_periods"] == 0 and bus["messages_sent"] == 4 * 1000


@pytest.mark.slow
def test_latency_loss_and_drift_are_seeded_counted_and_named():
    chain = modular(load(EXAMPLE), kind="can-fd", latency_s=0.0015, jitter_s=0.0003, loss=0.05, drift_ppm=200.0)
    a = run(chain, controller="c", duration=2.5, seed=3)
    b = run(chain, controller="c", duration=2.5, seed=3)
    c = run(chain, controller="c", duration=2.5, seed=4)
    assert np.array_equal(a.tau, b.tau) and a.settings["bus"] == b.settings["bus"]  # seeded
    assert not np.array_equal(a.tau, c.tau)
    bus = a.settings["bus"]
    sent, lost = bus["messages_sent"], bus["messages_lost"]
    assert abs(lost - 0.05 * sent) < 4 * np.sqrt(0.05 * sent)  # binomial: within 4 sigma
    # every lost message is a gap in its sender's sequence at the receiver that needs it, but the
    # losses the end of the run leaves undetected
    assert lost - 2 * chain.n <= bus["sequence_gaps"] <= lost and bus["checksum_rejections"] >= lost
    assert bus["module_steps_without_new_target"] > 0 and bus["max_target_age_periods"] >= 1
    m = metrics(a)
    assert m["bus"]["kind"] == "can-fd" and "modules over can-fd" in m["acceptance"]["verdict"]
    assert m["status_errors"] == 0 and m["controller_layout"] == "modules"


@pytest.mark.slow
def test_a_timeout_stops_every_module_for_good():
    """A third of the messages lost and no period of grace: a module times out, every torque is 0
    from the period after, and stays 0 (the stop is latched until init)."""
    chain = modular(load(EXAMPLE), kind="can-fd", loss=0.3, timeout_s=0.0005)
    assert timeout_periods(chain) == 0
    tr = run(chain, controller="c", duration=2.5)  # judged: longer than the motion's ramp
    bus = tr.settings["bus"]
    assert bus["timeouts"] >= 1 and bus["first_timeout_s"] is not None
    k = int(round(bus["first_timeout_s"] / chain.controller.sample_period)) + 1
    assert np.all(tr.tau[k:] == 0.0) and np.all(tr.status[k:] != 0)
    assert NODE_STATUS["BUS_TIMEOUT"] in tr.status[k - 1 : k + 1]
    m = metrics(tr)
    assert m["status_counts"]["BUS_TIMEOUT"] > 0 and "bus.timeout_s" in m["acceptance"]["verdict"]


@pytest.mark.slow
def test_the_predicted_latency_limit_is_where_the_simulated_loop_starts_to_oscillate():
    """mrmgen.design.latency's largest latency, checked on the simulated loop (intention and adaptation
    on, the timeout out of the way): at 0.7 of it the loop is accepted and hardly touches the rate
    limit, at 1.4 of it the command rides the rate limit (the verdict's oscillation sign)."""
    from mrmgen.design.latency import latency_tolerance

    chain = modular(load(EXAMPLE), kind="can-fd", timeout_s=1.0)
    tol = latency_tolerance(chain)
    assert tol.bounded and 0.0 < tol.max_latency_s < tol.max_latency_frozen_intention_s
    assert tol.radius_without_delay < 1.0
    results = {}
    for factor in (0.7, 1.4):
        c = with_overrides(chain, {"bus": {"latency_s": factor * tol.max_latency_s}})
        results[factor] = metrics(run(c, controller="c", duration=12.0))
    assert results[0.7]["acceptance"]["passed"] and results[0.7]["torque_rate_limited_fraction"] < 0.01
    assert not results[1.4]["acceptance"]["passed"] and results[1.4]["torque_rate_limited_fraction"] > 0.05


@pytest.mark.parametrize("example", ["paper_2dof.toml", "improv6.toml"])
def test_the_prediction_without_delay_is_the_design_stages_loop(example):
    """At zero delay the latency model (written from the module layout's timing) and the design
    stage's linearised loop (mrmgen.design.loop, the central step) are one loop: the same
    eigenvalues, but for the estimate's neutral directions (along an axis the tool cannot move),
    which the latency model leaves out."""
    from mrmgen.design import ensure_designed
    from mrmgen.design.latency import DelayedLoop
    from mrmgen.design.loop import Arm, Gains, linear_loop, posture, sampled_plant
    from mrmgen.dynamics.pinocchio_model import build_pinocchio

    chain = ensure_designed(modular(load(EXAMPLE.parent / example)))
    q0 = np.array(chain.simulation.initial_position, float)
    p = posture(build_pinocchio(chain), chain, q0)
    design_loop = linear_loop(sampled_plant(Arm.of(chain), p, chain.controller.sample_period), Gains.of(chain))

    def moved(eig):  # the eigenvalues off the neutral 1, by modulus
        return np.sort(np.abs(eig[np.abs(eig - 1.0) > 1e-9]))

    delayed = moved(np.linalg.eigvals(DelayedLoop(chain).one_period_map(0.0)))
    central = moved(np.linalg.eigvals(design_loop.Phi))
    assert len(delayed) == len(central)
    np.testing.assert_allclose(delayed, central, rtol=0, atol=1e-6)


def test_a_simulation_of_the_module_layout_writes_the_bus_into_metrics_json(tmp_path):
    cfg = _config(tmp_path, controller={"layout": "modules"}, bus={"kind": "ethercat", "latency_s": 0.0005})
    out = tmp_path / "sim"
    r = run_cli("simulate", cfg, "-o", out, "--duration", "0.3", "--quiet", "--set", "bus.loss=0.01")
    assert r.returncode in (0, 1) and "Traceback" not in r.stderr, r.stderr
    m = json.loads((out / "metrics.json").read_text())
    assert m["bus"]["kind"] == "ethercat" and m["bus"]["latency_s"] == 0.0005 and m["bus"]["loss"] == 0.01
    assert "modules over ethercat" in r.stdout
