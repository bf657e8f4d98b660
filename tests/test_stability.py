"""The sampled-data stability analysis (mrmgen.stability) against the nonlinear closed loop, and
the gains chosen from the arm (mrmgen.defaults) over the range of plausible arms (docs/stability.md)."""

from __future__ import annotations

import copy
import tomllib

import numpy as np
import pytest
from conftest import EXAMPLE

from mrmgen.config import from_dict, load, with_overrides
from mrmgen.defaults import DERIVED_KEYS, explain
from mrmgen.hazards import generation_warnings
from mrmgen.runtime.simulation.simulate import run
from mrmgen.stability import Analysis, largest_stable_sample_period, spectral_radius

PAPER_IMPEDANCE = {"impedance_inertia": 0.05, "impedance_damping": 2.0, "impedance_stiffness": 10.0}


def planar_arm(n: int, link_inertia: float, *, rotor=5e-5, gear=100.0, controller=None) -> dict:
    """n revolute joints about z in a horizontal plane, links of 0.3 m whose mass puts about
    `link_inertia` kg m^2 of link inertia on the first joint (the arm stretched out)."""
    length = 0.3
    reach = n * length
    mass = link_inertia / (reach * reach / 3)  # a uniform rod of the arm's length about its end
    joints = []
    for i in range(n):
        joints.append(
            {
                "name": f"j{i}",
                "axis": [0.0, 0.0, 1.0],
                "origin_xyz": [length if i else 0.0, 0.0, 0.0],
                "rotor_inertia": rotor,
                "gear_ratio": gear,
                "friction": {"viscous": 0.002, "coulomb": 0.01, "static": 0.005, "stribeck": 20.0},
                "link": {
                    "mass": mass / n,
                    "com": [length / 2, 0.0, 0.0],
                    "inertia": [1e-5, mass / n * length**2 / 12, mass / n * length**2 / 12, 0.0, 0.0, 0.0],
                },
            }
        )
    data = {"robot": {"name": f"arm{n}", "gravity": [0.0, 0.0, -9.81]}, "joints": joints, "tool": {}}
    data["tool"]["origin_xyz"] = [length, 0.0, 0.0]
    data["model"] = {"sign_epsilon": 0.01}
    data["simulation"] = {"initial_position": [0.3] + [0.6] * (n - 1)}
    if controller:
        data["controller"] = controller
    return data


def test_the_paper_example_keeps_its_gains_and_is_stable():
    chain = load(EXAMPLE)
    c = chain.controller
    assert c.k_g1 == (1.0, 1.0) and c.adaptation_gain == (5.0, 5.0) and c.output_scale == (0.05, 0.05)
    assert c.impedance_inertia == (0.05, 0.05) and c.impedance_stiffness == (10.0, 10.0)
    assert set(c.derived) == set(DERIVED_KEYS)
    assert spectral_radius(chain) < 1
    assert largest_stable_sample_period(chain) > 5 * c.sample_period


@pytest.mark.slow
def test_the_analysis_predicts_the_nonlinear_loop():
    """A heavy, long 3-joint arm with the paper's impedance: at the simulation's posture the
    analysis puts the largest stable T_s at t_max; the simulated closed loop (Pinocchio's M(q) in
    the compiled plant, the generated C controller, the plant's parameter errors off so that it is
    the loop analysed) is calm at 0.8 t_max and chatters at 1.25 t_max."""
    chain = from_dict(planar_arm(3, 2.0, controller=dict(PAPER_IMPEDANCE)))
    t_max = Analysis(chain, qs=[chain.simulation.initial_position]).largest_stable_sample_period()
    assert 2e-4 < t_max < 2e-3, t_max
    chatter = {}
    for f in (0.8, 1.25):
        ch = with_overrides(
            chain,
            {"controller": {"sample_period": f * t_max}, "plant": {"rotor_inertia_error": 0.0, "viscous_error": 0.0}},
        )
        tau = np.asarray(run(ch, controller="c", duration=1.5, progress=False).tau)
        chatter[f] = float(np.sqrt(np.mean(np.diff(tau[len(tau) // 2 :], axis=0) ** 2)))  # N m per period
    assert chatter[0.8] < 1e-4 and chatter[1.25] > 100 * chatter[0.8], chatter


@pytest.mark.parametrize("n", [2, 4, 7])
@pytest.mark.parametrize("inertia", [0.01, 0.3, 5.0])
@pytest.mark.parametrize("motor", [(5e-5, 100.0), (2e-4, 50.0), (1e-5, 160.0)])
def test_defaults_are_stable_over_the_range_of_arms(n, inertia, motor):
    """2-7 joints, 0.01-5 kg m^2 of link inertia, small and large drives: the chosen gains give a
    sampled loop stable at the configured T_s, with at least a factor 1.5 to spare."""
    chain = from_dict(planar_arm(n, inertia, rotor=motor[0], gear=motor[1]))
    a = Analysis(chain)
    assert a.stable(), a.spectral_radius()
    assert a.stable(1.5 * chain.controller.sample_period), a.spectral_radius(1.5 * chain.controller.sample_period)


def test_values_written_win_and_the_rule_follows_the_sample_period():
    data = planar_arm(3, 2.0, controller={"k_g1": 3.0})
    chain = from_dict(data)
    assert chain.controller.k_g1 == (3.0,) * 3 and "k_g1" not in chain.controller.derived
    # the impedance is chosen from the arm: heavier than the paper's for a heavy joint 1
    assert chain.controller.impedance_inertia[0] > 0.05
    faster = with_overrides(chain, {"controller": {"sample_period": 5e-4}})
    assert faster.controller.k_g1 == (3.0,) * 3  # still written
    # adaptation follows the rule's K_g1: 1 / T_s, times the slow-down s (smaller at the shorter T_s)
    s_slow, s_fast = (np.sqrt(ch.controller.impedance_inertia[0] / 0.05) for ch in (chain, faster))
    assert 1.0 < s_fast < s_slow < 5.0
    assert faster.controller.adaptation_gain[0] == pytest.approx(
        2 * s_fast / s_slow * chain.controller.adaptation_gain[0], rel=1e-5
    )
    # an impedance target written in part keeps the paper's other values
    part = from_dict(planar_arm(3, 2.0, controller={"impedance_inertia": 0.1}))
    assert part.controller.impedance_damping == (2.0,) * 3 and part.controller.impedance_stiffness == (10.0,) * 3
    lines = explain(chain)
    assert any(ln.startswith("controller.impedance_inertia = [") and "Gamma" in ln for ln in lines)


def test_generate_warns_with_the_largest_stable_period():
    chain = from_dict(planar_arm(3, 2.0, controller=dict(PAPER_IMPEDANCE)))
    warnings = [w for w in generation_warnings(chain) if "unstable" in w]
    assert len(warnings) == 1
    t_max = largest_stable_sample_period(chain)
    assert f"largest stable T_s = {t_max:.3g} s" in warnings[0]
    assert f"controller.sample_period <= {t_max:.3g}" in warnings[0]
    assert "controller.impedance_inertia" in warnings[0]
    assert not [w for w in generation_warnings(from_dict(planar_arm(3, 2.0))) if "unstable" in w]


def test_the_bundled_examples_parse_the_same_way_twice():
    """The chosen values are a function of the file: the same configuration, the same hash."""
    text = (EXAMPLE).read_text()
    a, b = from_dict(tomllib.loads(text)), from_dict(copy.deepcopy(tomllib.loads(text)))
    assert a.config_hash() == b.config_hash()


def test_keys_prints_the_chosen_gains(capsys, tmp_path):
    from mrmgen import cli

    assert cli.main(["keys", str(EXAMPLE)]) == 0
    out = capsys.readouterr().out
    assert "controller.k_g1 = [1, 1]: 0.2 I_m beta / T_s" in out
    assert "controller.impedance_inertia = [0.05, 0.05]" in out
    written = tmp_path / "w.toml"
    text = (EXAMPLE).read_text()
    written.write_text(text + "\n[controller]\nk_g1 = 2.0\n")
    assert cli.main(["keys", str(written)]) == 0
    assert "controller.k_g1" not in capsys.readouterr().out


@pytest.mark.parametrize("n, inertia", [(3, 2.0), (7, 5.0)])
def test_a_slowed_impedance_keeps_the_inner_loops_stiffness(n, inertia):
    """g is divided by the slow-down s; K_g1 rises by s so that K_g1 g, the stiffness against what
    the feed-forward leaves (the intention estimate of a 7-joint arm drifted without it,
    docs/stability.md), stays the paper drive's, as far as the inner rate INNER_RATE_MAX allows."""
    from mrmgen.codegen.controller_c import impedance_factors
    from mrmgen.defaults import BASE_IMPEDANCE, INNER_RATE, INNER_RATE_MAX

    chain = from_dict(planar_arm(n, inertia))
    c = chain.controller
    _, g, _ = impedance_factors(chain)
    jr = np.array([j.rotor_inertia * j.gear_ratio for j in chain.joints])
    s = np.sqrt(np.array(c.impedance_inertia) / BASE_IMPEDANCE[0])
    assert np.max(s) > 1.0  # the impedance is slowed on this arm
    rate = np.array(c.k_g1) * c.sample_period / jr
    assert np.all(rate <= INNER_RATE_MAX * (1 + 1e-5))
    paper_g = (BASE_IMPEDANCE[1] / BASE_IMPEDANCE[0]) / 2 + np.sqrt(
        (BASE_IMPEDANCE[1] / BASE_IMPEDANCE[0]) ** 2 / 4 - BASE_IMPEDANCE[2] / BASE_IMPEDANCE[0]
    )
    kept = s <= INNER_RATE_MAX / INNER_RATE
    stiffness = np.array(c.k_g1) * np.array(g)
    np.testing.assert_allclose(stiffness[kept], (INNER_RATE * jr / c.sample_period * paper_g)[kept], rtol=1e-5)
    assert np.all(rate[~kept] == pytest.approx(INNER_RATE_MAX, rel=1e-5))
    assert Analysis(chain).stable()


def test_a_written_impedance_sets_how_far_k_g1_rises():
    """K_g1 follows the target in effect: the paper's impedance written on a heavy arm (g not
    slowed) leaves it at the inner rate INNER_RATE, one written twice as slow doubles it."""
    from mrmgen.defaults import INNER_RATE

    for scale, factor in ((1.0, 1.0), (2.0, 2.0)):
        target = {"impedance_inertia": 0.05 * scale**2, "impedance_damping": 2.0 * scale, "impedance_stiffness": 10.0}
        chain = from_dict(planar_arm(3, 2.0, controller=target))
        c = chain.controller
        jr = np.array([j.rotor_inertia * j.gear_ratio for j in chain.joints])
        np.testing.assert_allclose(c.k_g1, factor * INNER_RATE * jr / c.sample_period, rtol=1e-5)
