"""The design stage (mrmgen.design, docs/design.md): the rule's gains, the feasibility, the
prediction checked against the compiled loop it predicts and against the nonlinear closed loop,
the search, the refusals of generate and simulate, and the layering of the description."""

from __future__ import annotations

import ast
import json
import subprocess
import sys

import numpy as np
import pytest
from conftest import EXAMPLE, ROOT, run_cli, to_toml

from mrmgen.codegen.controller_c import design_lines
from mrmgen.config import from_dict, load, with_overrides
from mrmgen.design import design, ensure_designed
from mrmgen.design.loop import Gains
from mrmgen.design.rules import DERIVED_KEYS
from mrmgen.design.stability import Analysis
from mrmgen.design.workspace import robot_postures
from mrmgen.runtime.simulation.metrics import metrics
from mrmgen.runtime.simulation.simulate import run
from mrmgen.runtime.testdata.chains import random_config
from mrmgen.runtime.validation.design_check import impulse_response

PAPER_IMPEDANCE = {"impedance_inertia": 0.05, "impedance_damping": 2.0, "impedance_stiffness": 10.0}
NO_PERTURBATION = {
    k: 0.0
    for k in (
        "viscous_error",
        "coulomb_error",
        "static_error",
        "stribeck_error",
        "rotor_inertia_error",
        "ripple_amplitude",
        "axis_misalignment_deg",
        "motor_misalignment_deg",
    )
}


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


def frictionless(data: dict) -> dict:
    """`data` without Coulomb and static friction (the relay the linearisation leaves out) and with
    a plant without perturbations: the loop the design's map describes."""
    for j in data["joints"]:
        j["friction"] = {"viscous": j.get("friction", {}).get("viscous", 0.002)}
    data["plant"] = dict(NO_PERTURBATION)
    data["human"] = {"amplitude": 0.0}
    return data


# ----------------------------------------------------------------------------- the description


def test_a_loaded_chain_holds_what_the_file_writes():
    """Loading chooses nothing: the designed keys hold their documented defaults until the design."""
    chain = load(EXAMPLE)
    assert not chain.designed and chain.controller.derived == {}
    assert chain.controller.force_limit == 0.0  # 0: derived by the design
    d = design(chain)
    assert d.designed.designed and not d.chain.designed
    assert set(d.designed.controller.derived) == set(DERIVED_KEYS)
    assert d.designed.controller.force_limit > 0


def test_loading_imports_neither_pinocchio_nor_scipy():
    code = (
        "import sys; from mrmgen.config import load; load(sys.argv[1]); "
        "print(sorted(m for m in ('pinocchio', 'scipy', 'casadi', 'sympy', 'numpy') if m in sys.modules))"
    )
    r = subprocess.run([sys.executable, "-c", code, str(EXAMPLE)], capture_output=True, text=True, check=True)
    assert r.stdout.strip() == "[]", r.stdout


def _imports(path) -> set[str]:
    tree = ast.parse(path.read_text())
    out = set()
    for node in ast.walk(tree):
        if isinstance(node, ast.ImportFrom) and node.module:
            out.add(node.module)
        elif isinstance(node, ast.Import):
            out.update(a.name for a in node.names)
    return out


@pytest.mark.parametrize(
    "floor, forbidden",
    [
        (["config.py", "options.py", "sections.py", "checker.py", "soundness.py", "inputs.py", "modules"], "design"),
        (["design", "dynamics"], "runtime"),
        (["design", "dynamics"], "codegen"),
        (["design", "dynamics"], "derivation"),
    ],
)
def test_the_imports_run_one_way(floor, forbidden):
    """description <- analysis (design, dynamics) <- generators <- validation: no module of a lower
    floor imports a higher one (not even inside a function)."""
    files = []
    for part in floor:
        p = ROOT / "mrmgen" / part
        files += sorted(p.rglob("*.py")) if p.is_dir() else [p]
    bad = {str(f.relative_to(ROOT)): m for f in files for m in _imports(f) if m.startswith(f"mrmgen.{forbidden}")}
    assert not bad, bad


# ----------------------------------------------------------------------------- the rule


def test_the_paper_example_keeps_its_gains_and_is_stable():
    d = design(load(EXAMPLE))
    c = d.designed.controller
    assert c.k_g1 == (1.0, 1.0) and c.adaptation_gain == (5.0, 5.0) and c.output_scale == (0.05, 0.05)
    assert c.impedance_inertia == (0.05, 0.05) and c.impedance_stiffness == (10.0, 10.0)
    assert not d.searched and d.feasible and d.stable
    assert d.prediction.margin > 5
    assert {g.source for g in d.gains.values()} == {"rule"}


def test_values_written_win_and_the_rule_follows_the_sample_period():
    chain = from_dict(planar_arm(3, 2.0, controller={"k_g1": 3.0}))
    d = design(chain, search=False)
    c = d.designed.controller
    assert c.k_g1 == (3.0,) * 3 and d.gains["controller.k_g1"].source == "given"
    assert c.impedance_inertia[0] > 0.05  # chosen from the arm: heavier than the paper's
    faster = design(with_overrides(chain, {"controller": {"sample_period": 5e-4}}), search=False).designed.controller
    assert faster.k_g1 == (3.0,) * 3  # still written
    s_slow, s_fast = (np.sqrt(x.impedance_inertia[0] / 0.05) for x in (c, faster))
    assert 1.0 < s_fast < s_slow < 5.0
    part = design(from_dict(planar_arm(3, 2.0, controller={"impedance_inertia": 0.1})), search=False)
    pc = part.designed.controller
    assert pc.impedance_damping == (2.0,) * 3 and pc.impedance_stiffness == (10.0,) * 3
    assert any(ln.startswith("controller.impedance_inertia = [") and "Gamma" in ln for ln in design_lines(d.designed))


@pytest.mark.parametrize("n, inertia", [(3, 2.0), (7, 5.0)])
def test_a_slowed_impedance_keeps_the_inner_loops_stiffness(n, inertia):
    """g is divided by the slow-down s; K_g1 rises by s so that K_g1 g stays the paper drive's,
    as far as the inner rate INNER_RATE_MAX allows (the rule, before any search)."""
    from mrmgen.codegen.controller_c import impedance_factors
    from mrmgen.design.rules import BASE_IMPEDANCE, INNER_RATE, INNER_RATE_MAX

    chain = design(from_dict(planar_arm(n, inertia)), search=False).designed
    c = chain.controller
    _, g, _ = impedance_factors(chain)
    jr = np.array([j.rotor_inertia * j.gear_ratio for j in chain.joints])
    s = np.sqrt(np.array(c.impedance_inertia) / BASE_IMPEDANCE[0])
    assert np.max(s) > 1.0
    rate = np.array(c.k_g1) * c.sample_period / jr
    assert np.all(rate <= INNER_RATE_MAX * (1 + 1e-5))
    kb, kc = BASE_IMPEDANCE[1] / BASE_IMPEDANCE[0], BASE_IMPEDANCE[2] / BASE_IMPEDANCE[0]
    paper_g = kb / 2 + np.sqrt(kb**2 / 4 - kc)
    kept = s <= INNER_RATE_MAX / INNER_RATE
    stiffness = np.array(c.k_g1) * np.array(g)
    np.testing.assert_allclose(stiffness[kept], (INNER_RATE * jr / c.sample_period * paper_g)[kept], rtol=1e-5)
    assert np.all(rate[~kept] == pytest.approx(INNER_RATE_MAX, rel=1e-5))


# ----------------------------------------------------------------------------- the prediction


@pytest.mark.parametrize("n, seed, gravity", [(3, 1, False), (3, 1, True), (2, 5, True)])
def test_the_prediction_is_the_compiled_loop_linearised(n, seed, gravity):
    """The design's one-period map reproduces, period by period, how the generated C controller
    (compiled) and the simulation's plant answer a small displacement of the joints at rest: the
    same loop, not a model of our own beside it."""
    data = frictionless(random_config(n, seed))
    if not gravity:
        data["robot"]["gravity"] = [0.0, 0.0, 0.0]
    r = impulse_response(from_dict(data), 1e-5 * np.linspace(1.0, -1.0, n), steps=300)
    assert np.max(np.abs(r.q_loop[-1])) < np.max(np.abs(r.q_loop[0]))  # a response that decays
    assert r.error() < 1e-3, r.error()


@pytest.mark.slow
def test_the_prediction_is_the_compiled_7_joint_loop_linearised():
    data = frictionless(random_config(7, 3))
    r = impulse_response(from_dict(data), 1e-5 * np.linspace(1.0, -1.0, 7), steps=400)
    assert r.error() < 3e-3, r.error()


@pytest.mark.slow
def test_the_prediction_tells_a_calm_loop_from_one_that_chatters():
    """A heavy, long 3-joint arm with the paper's impedance and viscous friction only (the Coulomb
    and static relay the linearisation leaves out holds a small oscillation that the linear loop
    grows): the predicted largest stable T_s at the simulation's posture is t_max; the simulated
    closed loop (the generated C controller, the plant's parameter errors off, the human moving)
    is calm at 0.8 t_max and chatters at 1.25 t_max."""
    data = planar_arm(3, 2.0, controller=dict(PAPER_IMPEDANCE))
    for j in data["joints"]:
        j["friction"] = {"viscous": j["friction"]["viscous"]}
    chain = ensure_designed(from_dict(data))
    a = Analysis(chain, [chain.simulation.initial_position])
    t_max = a.largest_stable_sample_period(Gains.of(chain))
    assert 2e-4 < t_max < 2e-3, t_max
    chatter = {}
    for f in (0.8, 1.25):
        ch = with_overrides(chain, {"controller": {"sample_period": f * t_max}, "plant": NO_PERTURBATION})
        tau = np.asarray(run(ch, controller="c", duration=1.5, progress=False).tau)
        # rms second difference over the second half (N m per period^2): what a smooth torque lacks
        chatter[f] = float(np.sqrt(np.mean(np.diff(tau[len(tau) // 2 :], n=2, axis=0) ** 2)))
    assert chatter[0.8] < 1e-6 and chatter[1.25] > 100 * chatter[0.8], chatter


@pytest.mark.parametrize("n", [2, 4, 7])
@pytest.mark.parametrize("inertia", [0.01, 0.3, 5.0])
@pytest.mark.parametrize("motor", [(5e-5, 100.0), (2e-4, 50.0), (1e-5, 160.0)])
def test_designs_are_stable_over_the_range_of_arms(n, inertia, motor):
    """2-7 joints, 0.01-5 kg m^2 of link inertia, small and large drives: the design's gains give a
    predicted loop stable at the configured T_s, with at least the search's margin to spare."""
    from mrmgen.design.search import MIN_MARGIN

    d = design(from_dict(planar_arm(n, inertia, rotor=motor[0], gear=motor[1])))
    assert d.stable, d.prediction
    assert d.prediction.margin >= MIN_MARGIN, d.prediction


def test_the_search_stabilises_gains_the_rule_gets_wrong():
    """The paper's impedance is written on a heavy arm: nothing to search there, predicted
    unstable; left out, the rule and the search give a stable design."""
    written = design(from_dict(planar_arm(3, 2.0, controller=dict(PAPER_IMPEDANCE))))
    assert not written.stable and not written.searched
    assert "controller.sample_period <=" in written.refusal()
    left_out = design(from_dict(planar_arm(3, 2.0)))
    assert left_out.stable


def test_the_robot_postures_stay_in_the_joint_ranges():
    data = planar_arm(3, 0.3, controller={"position_lower": [-0.5, -1.0, 0.0], "position_upper": [0.5, 1.0, 2.0]})
    qs = robot_postures(from_dict(data))
    lo, hi = np.array([-0.5, -1.0, 0.0]), np.array([0.5, 1.0, 2.0])
    assert all(np.all(q >= lo) and np.all(q <= hi) for q in qs)


# ----------------------------------------------------------------------------- feasibility and refusals


def weak_shoulder(tmp_path, limit: float = 0.02) -> tuple:
    """The paper example with a shoulder too weak to move the arm as the human intends (it needs
    1.72 N m on the joint side, 0.0215 N m within the headroom)."""
    text = EXAMPLE.read_text() + f"\n[controller]\ntorque_limit = [{limit}, 2.0]\n"
    path = tmp_path / "weak.toml"
    path.write_text(text)
    return path, load(path)


def test_an_arm_that_cannot_hold_itself_is_refused_naming_the_joint(tmp_path):
    path, chain = weak_shoulder(tmp_path)
    d = design(chain)
    assert not d.feasible
    why = d.refusal(allow_unstable=True)
    assert "joint shoulder cannot hold the arm" in why and "controller.torque_limit[0]" in why
    for verb in (["design", path], ["generate", path, "-o", tmp_path / "g"], ["simulate", path, "-o", tmp_path / "s"]):
        r = run_cli(*verb)
        assert r.returncode == 1, (verb, r.stderr)
        assert "joint shoulder cannot hold the arm" in r.stderr and "Traceback" not in r.stderr
    assert not (tmp_path / "g").exists() and not (tmp_path / "s").exists()


@pytest.mark.slow
def test_the_feasibility_boundary_is_the_loops():
    """What the check refuses, the loop cannot do, and what it passes at the boundary, the loop
    does: the shoulder at 0.02 N m (refused) spends most of the run at its limit, not accepted; at
    0.022 N m (78 % of the headroom) the run is accepted. A frozen robot's force share, counted
    before, refused the shoulder up to 0.05 N m, which the loop accepts too."""
    chain = load(EXAMPLE)
    verdicts = {}
    for limit in (0.02, 0.022, 0.05):
        d = design(with_overrides(chain, {"controller": {"torque_limit": [limit, 2.0]}}))
        m = metrics(run(d.designed, controller="c", duration=30.0, seed=0))
        verdicts[limit] = (d.feasible, m["acceptance"]["passed"], m["torque_saturation_by_joint"]["shoulder"])
    assert verdicts[0.02][:2] == (False, False) and verdicts[0.02][2] > 0.5, verdicts
    assert verdicts[0.022][:2] == (True, True) and verdicts[0.05][:2] == (True, True), verdicts


def test_gains_predicted_unstable_need_allow_unstable(tmp_path):
    data = planar_arm(3, 2.0, controller=dict(PAPER_IMPEDANCE))
    path = tmp_path / "arm.toml"
    path.write_text(to_toml(data))
    r = run_cli("generate", path, "-o", tmp_path / "g")
    assert r.returncode == 1 and "predicted sampled loop" in r.stderr and "--allow-unstable" in r.stderr
    assert not (tmp_path / "g").exists()
    r = run_cli("generate", path, "-o", tmp_path / "g", "--allow-unstable")
    assert r.returncode == 0, r.stderr
    manifest = json.loads((tmp_path / "g" / "manifest.json").read_text())
    assert manifest["design"]["stable"] is False
    assert any("unstable" in w for w in manifest["warnings"])


def test_the_arm_path_is_where_the_simulated_redundant_arm_goes():
    """On a redundant chain the arm reaches the human's intended points in postures of its own (the
    inverse kinematics' posture pull), not the intended joint path q_H: design_check.arm_path predicts
    them, checked against the simulated loop at the path's instants."""
    from mrmgen.design.workspace import intended_path
    from mrmgen.runtime.testdata.chains import random_chain
    from mrmgen.runtime.validation.design_check import arm_path

    chain = ensure_designed(random_chain(5, 2))
    t, arm = arm_path(chain)
    _, intended = intended_path(chain)
    tr = run(chain, controller="c", duration=float(t[-1]) + 0.01, seed=0)
    k = np.round(t / chain.controller.sample_period).astype(int)
    sim = tr.q[k]
    off_arm = np.max(np.abs(sim - arm)[len(t) // 4 :])
    off_intended = np.max(np.abs(sim - intended)[len(t) // 4 :])
    assert off_arm < 0.05 and off_arm < 0.25 * off_intended, (off_arm, off_intended)


def _paper_at_eight_times_the_intention_rate():
    return ensure_designed(with_overrides(load(EXAMPLE), {"intention": {"rate": 64.0}}))


def test_the_real_loop_at_rest_is_the_designs_map():
    """The real loop (reference controller and simulated plant) linearised by central differences
    at t = 0 has the radius the design predicts at q0: here an unstable one (the perturbed plant
    the run integrates is not the nominal chain the design takes: 1e-3 apart)."""
    from mrmgen.runtime.validation.loop_jacobian import local_loops

    chain = _paper_at_eight_times_the_intention_rate()
    (real,) = local_loops(chain, [0.0])
    q0 = np.array(chain.simulation.initial_position, float)
    predicted = max(r for r, _ in Analysis(chain, [q0]).radii(Gains.of(chain)))
    assert predicted > 1.01 and abs(real.radius - predicted) < 1e-3, (real.radius, predicted)


def test_the_learned_intention_weights_end_the_start_burst():
    """Why the paper's example at eight times the intention rate bursts at the start and then holds
    (docs/design.md): by t = 2 s the estimate has learned a W1 whose shape, which the design's map
    (W1 uniform) leaves out, makes the loop stable; put W1 back to uniform at the same state and it
    is unstable again."""
    from mrmgen.runtime.validation.loop_jacobian import local_loops

    chain = _paper_at_eight_times_the_intention_rate()
    (learned,) = local_loops(chain, [2.0])
    (uniform,) = local_loops(chain, [2.0], reset=("w1",))
    assert learned.radius < 1.0 + 1e-6 < 1.01 < uniform.radius, (learned.radius, uniform.radius)
    assert any(name.startswith("qd") for name, _ in uniform.mode(3)), uniform.mode(3)


def _imported(tmp_path, rel: str, base: str, tip: str, **overrides):
    """An arm of example-robot-data as import-urdf writes it, its designed gains written as given
    (as benchmarks/bench_prediction.py builds its configurations), then `overrides`."""
    from conftest import robot_file

    from mrmgen.urdf import import_urdf, write_config

    chain = load(write_config(import_urdf(robot_file(rel), base, tip), tmp_path / "arm.toml"))
    return ensure_designed(with_overrides(with_overrides(chain, design(chain).as_written()), overrides))


def _without_coulomb(chain):
    """The chain with no Coulomb or static friction: at qd = 0 their relay (the plant's steep
    tanh) is what a finite difference sees, not the loop the map is of."""
    from dataclasses import replace

    joints = tuple(replace(j, friction=replace(j.friction, coulomb=0.0, static=0.0)) for j in chain.joints)
    return replace(chain, joints=joints)


def test_the_map_of_the_simulated_plant_is_the_real_loop(tmp_path):
    """Given the plant the simulation integrates (its perturbed chain), the map is the real loop's:
    the Panda with its 1 ms gains at 4 ms, at rest at a posture of its path, where the nominal
    chain's map says 1.100 (a period-2 mode) and the perturbed plant's (30 % more viscous
    friction, 10 % more rotor inertia, tilted axes) 1.008, as the real loop does."""
    from mrmgen.runtime.simulation.perturb import perturbed_chain
    from mrmgen.runtime.validation.loop_jacobian import local_loops

    q = [0.424, 0.457, 0.537, 0.579, 0.477, 0.507, 0.499]
    over = {"controller": {"sample_period": 0.004}, "simulation": {"initial_position": q}}
    panda = ("panda_description/urdf/panda.urdf", "panda_link0", "panda_link7")
    chain = _without_coulomb(_imported(tmp_path, *panda, **over))
    true, _ = perturbed_chain(chain, chain.plant, int(chain.simulation.seed))
    (real,) = local_loops(chain, [0.0])
    nominal = max(r for r, _ in Analysis(chain, [np.array(q)]).radii(Gains.of(chain)))
    simulated = max(r for r, _ in Analysis(chain, [np.array(q)], plant_chain=true).radii(Gains.of(chain)))
    assert abs(simulated - real.radius) < 1e-5 < 0.05 < nominal - real.radius, (nominal, simulated, real.radius)


def test_the_fuzzy_weights_decay_as_the_sigma_modification_says():
    """What the run's map takes for W2 at time t, W2_0 exp(-lambda sigma t) per joint (eq. 36 with
    z S1 small), is where the run's W2 is: its projection on W2_0 within 2 %."""
    from mrmgen.dynamics.fuzzy import table_i_levels

    chain = ensure_designed(load(EXAMPLE))
    c = chain.controller
    tr = run(chain, controller="c", duration=6.0, seed=0, weight_every=500)
    w20 = np.array(c.output_scale)[:, None] * table_i_levels().ravel()[None, :]
    share = np.sum(tr.w2 * w20, axis=2) / np.sum(w20 * w20, axis=1)
    decay = np.exp(-np.outer(tr.w_t, np.array(c.adaptation_gain) * np.array(c.sigma)))
    assert decay[-1].max() < 0.9 and np.max(np.abs(share - decay)) < 0.02, (share[-1], decay[-1])


def test_the_runs_map_sees_the_instability_at_the_tool_point(tmp_path):
    """The b1-z1 leg at eight times its intention rate bursts at its motion's turn. There the real
    loop is unstable. The map at the start's point, the estimate's sets at the rest point,
    misses it; the map at the run's point, the sets where the tool is, finds it."""
    from mrmgen.design.stability import RunPoints
    from mrmgen.runtime.validation.loop_jacobian import local_loops

    rel = "b1_description/urdf/b1-z1.urdf"
    base = _imported(tmp_path, rel, "base", "FL_calf")
    chain = ensure_designed(with_overrides(base, {"intention": {"rate": 8 * base.intention.rate}}))
    (real,) = local_loops(chain, [7.0])
    a = Analysis(chain, [real.posture])
    at_rest = max(r for r, _ in a.radii(Gains.of(chain)))
    run_point = a.run_points([7.0], [real.velocity], chain.simulation.initial_position)
    assert isinstance(run_point, RunPoints)
    at_run = max(r for r, _ in a.radii(Gains.of(chain), run=run_point))
    assert at_rest < 1.0 < at_run and real.radius > 1.001, (at_rest, at_run, real.radius)


def test_the_search_prefers_the_set_closest_to_the_rule_that_has_the_margin():
    """Of two stable sets that meet the targets and the margin, the nearer the rule wins however
    robust the other; a set without the margin loses to one with it; an unstable one to any."""
    from mrmgen.design.search import MIN_MARGIN, Candidate

    near = Candidate(1.0, 1.0, 0.25, True, MIN_MARGIN, 0.03, 0.01)
    robust = Candidate(8.0, 0.5, 0.25, True, 4.0, 0.01, 0.01)
    thin = Candidate(1.0, 1.0, 1.0, True, 1.0, 0.02, 0.01)
    unstable = Candidate(1.0, 1.0, 1.0, False, 1.0, float("inf"), float("inf"))
    assert near.departure() < robust.departure()
    assert near.score() > robust.score() > thin.score() > unstable.score()


def test_a_refusal_names_the_written_gain_that_makes_the_loop_unstable():
    """Eight times the design's intention rate is predicted unstable at every sample period down to
    T_s / 100: the refusal names intention.rate, and a shorter period is not offered as the fix."""
    d = design(with_overrides(load(EXAMPLE), {"intention": {"rate": 64.0}}))
    why = d.refusal()
    assert why is not None and d.prediction.largest_stable_sample_period_s == 0.0, why
    assert "leaving intention.rate out" in why and "sample_period <=" not in why, why
    assert "at every sample period down to 1e-05 s" in why, why
    # where a shorter period does hold the written gains, it is offered with its bound
    d = design(with_overrides(load(EXAMPLE), {"controller": {"k_g1": [40.0, 40.0]}}))
    why = d.refusal()
    assert why is not None and d.prediction.largest_stable_sample_period_s > 0.0, why
    assert "controller.sample_period <=" in why and "leaving controller.k_g1 out" in why, why


def test_a_run_of_gains_predicted_unstable_is_judged_on_that_prediction(tmp_path):
    """The paper's example at eight times the intention rate, run anyway: its torque bursts to 58
    times what the task needs from 0.45 s, and the verdict names the design's prediction and the
    key written, not a law that "lurches" and gains nobody wrote."""
    args = ("--duration", "2", "--quiet", "--controller", "python")
    r = run_cli("simulate", EXAMPLE, "--set", "intention.rate=64", "--out", tmp_path / "sim", *args, "--allow-unstable")
    last = r.stdout.strip().splitlines()[-1]
    assert r.returncode == 1 and last.startswith("not accepted: "), r.stdout + r.stderr
    assert "peak torque / what the task needs 58" in last, last
    # no sample period holds these gains (the refusal's test above): the one fix is the rate
    assert "the design predicts it for these gains" in last and last.endswith("change intention.rate"), last
    r = run_cli("simulate", EXAMPLE, "--out", tmp_path / "ok", *args)
    assert r.returncode == 0 and "predicted_unstable" not in json.loads((tmp_path / "ok" / "metrics.json").read_text())


def test_design_json_holds_the_contract(tmp_path):
    r = run_cli("design", EXAMPLE, "--json", "--set", "controller.sample_period=0.0005")
    assert r.returncode == 0, r.stderr
    d = json.loads(r.stdout)
    for key in ("feasible", "stable", "spectral_radius", "largest_stable_sample_period_s", "gains", "reasons"):
        assert key in d
    assert d["sample_period_s"] == 0.0005
    assert d["gains"]["controller.k_g1"]["source"] == "rule"
    r = run_cli("design", EXAMPLE, "--set", "controller.k_g1=-1")
    assert r.returncode == 2 and "--set controller.k_g1" in r.stderr and "Traceback" not in r.stderr


def test_keys_prints_the_chosen_gains(capsys, tmp_path):
    from mrmgen import cli

    assert cli.main(["keys", str(EXAMPLE)]) == 0
    out = capsys.readouterr().out
    assert "controller.k_g1 = [1, 1]: 0.2 I_m beta / T_s" in out
    assert "controller.impedance_inertia = [0.05, 0.05]" in out
    written = tmp_path / "w.toml"
    written.write_text(EXAMPLE.read_text() + "\n[controller]\nk_g1 = 2.0\n")
    assert cli.main(["keys", str(written)]) == 0
    assert "controller.k_g1" not in capsys.readouterr().out
