"""The compiled plant (runtime/simulation/compiled_plant.py): M and c + g of its own recursions
against Pinocchio, the right-hand side and one period against the NumPy definition (Plant.accel_reference,
and the link path of docs/explanation/model.md, section 9 written out here), both paths, the sensor errors, and the
compiled closed loop against the reference plant's loop."""

from __future__ import annotations

import shutil
import subprocess

import numpy as np
import pinocchio as pin
import pytest
from conftest import EXAMPLE

from mrmgen.config import load, with_overrides
from mrmgen.dynamics.pinocchio_model import build_pinocchio, mass_matrix, nonlinear_effects
from mrmgen.runtime.ccontroller import CController, build_c_controller
from mrmgen.runtime.simulation.compiled_plant import SOURCE, CompiledPlant
from mrmgen.runtime.simulation.perturb import perturbed_chain
from mrmgen.runtime.simulation.plant import Plant
from mrmgen.runtime.simulation.plant_harness import write_harness
from mrmgen.runtime.simulation.plant_layout import with_layout
from mrmgen.runtime.simulation.simulate import run
from mrmgen.runtime.testdata.chains import random_chain
from mrmgen.toolchain import strict
from mrmgen.urdf.export import chain_urdf

pytestmark = pytest.mark.skipif(shutil.which("gcc") is None, reason="needs gcc")
TOL = 1e-10


def _motor(chain):
    return with_overrides(chain, {"plant": {"interaction_path": "motor"}})


@pytest.fixture(scope="module")
def example():
    return load(EXAMPLE)


@pytest.fixture(scope="module")
def c_lib(example, tmp_path_factory):
    return build_c_controller(example, example.simulation.initial_position, work_dir=tmp_path_factory.mktemp("c")).lib


def _states(n, seed, count=5):
    rng = np.random.default_rng(seed)
    return [
        (rng.uniform(-3, 3, n), rng.normal(0, 2, n), rng.normal(0, 0.3, n), rng.uniform(0, 10)) for _ in range(count)
    ]


@pytest.mark.parametrize("n, seed", [(2, 0), (7, 4)])
def test_rigid_body_terms_match_pinocchio(example, n, seed):
    chain = example if n == 2 else random_chain(n, seed)
    true, _ = perturbed_chain(chain, seed=seed)
    plant = CompiledPlant(chain, seed=seed)
    pc = build_pinocchio(true)
    for q, qd, _, _ in _states(n, seed):
        M, nle = plant.rigid(q, qd)
        Mp = mass_matrix(pc, q)
        assert np.max(np.abs(M - Mp)) < TOL * max(1.0, np.max(np.abs(Mp)))
        assert np.max(np.abs(nle - nonlinear_effects(pc, q, qd))) < TOL * max(1.0, np.max(np.abs(nle)))


def test_urdf_export_is_the_chain(example):
    """Pinocchio reading the exported URDF builds the chain's own model (M, c + g, tool point)."""
    true, _ = perturbed_chain(random_chain(5, 2), seed=1)
    model = pin.buildModelFromXML(chain_urdf(true))
    model.gravity = pin.Motion(np.array(true.gravity, float), np.zeros(3))
    data, pc = model.createData(), build_pinocchio(true)
    tool = model.getFrameId("tool")
    for q, qd, _, _ in _states(5, 3):
        qc = np.column_stack([np.cos(q), np.sin(q)]).ravel()  # continuous joints: (cos, sin) each
        assert np.allclose(pin.crba(model, data, qc), pin.crba(pc.model, pc.data, q), atol=1e-12)
        assert np.allclose(pin.nonLinearEffects(model, data, qc, qd), nonlinear_effects(pc, q, qd), atol=1e-12)
        pin.framesForwardKinematics(model, data, qc)
        pin.framesForwardKinematics(pc.model, pc.data, q)
        assert np.allclose(data.oMf[tool].translation, pc.data.oMf[pc.tool_frame_id].translation, atol=1e-12)


def _link_reference(ref_plant, t, q, qd, tau):
    """docs/explanation/model.md, section 9, literally: (diag(I_m beta) + L_qdd + M/beta) qdd = tau - f - L_qd - (c + g
    - J^T f)/beta, sensor tau_s = M qdd + c + g - J^T f (pieces from ReferenceModel and Pinocchio)."""
    ref = ref_plant.ref
    A, B = ref.idc_coefficients(q)
    l_qd = ref.im * np.einsum("isk,s,k->i", B, qd, qd)
    M, nle = mass_matrix(ref_plant.pc, q), nonlinear_effects(ref_plant.pc, q, qd)
    x, J = ref.fk(q), ref.jacobian(q)
    f = ref_plant.human.force(ref_plant.human.intended_point(t, ref.fk), x, J @ qd)
    fric = ref_plant.true_friction(t, q, qd)
    S = np.diag(ref.im * ref.beta) + ref.im[:, None] * A + M / ref.beta[:, None]
    qdd = np.linalg.solve(S, tau - fric - l_qd - (nle - J.T @ f) / ref.beta)
    return qdd, M @ qdd + nle - J.T @ f


@pytest.mark.parametrize("path", ["motor", "link"])
@pytest.mark.parametrize("n, seed", [(2, 0), (7, 4)])
def test_right_hand_side_and_period_match_the_numpy_definition(example, path, n, seed):
    chain = with_overrides(example if n == 2 else random_chain(n, seed), {"plant": {"interaction_path": path}})
    cp = CompiledPlant(chain, seed=seed)
    ref = Plant(_motor(chain), seed=seed, backend="numpy")  # accel_reference: the paper's eq. (1)

    def accel(t, q, qd, tau):
        if path == "motor":
            qdd, tau_c, *_ = ref.accel_reference(t, q, qd, tau)
            return qdd, tau_c
        return _link_reference(ref, t, q, qd, tau)

    for q, qd, tau, t in _states(n, seed):
        cp.y[:n], cp.y[n:], cp.tau[:] = q, qd, tau
        out = cp.sense(t)
        qdd, tau_s = accel(t, q, qd, tau)
        scale = max(1.0, np.max(np.abs(qdd)))
        assert np.max(np.abs(out[n : 2 * n] - qdd)) < TOL * scale
        assert np.max(np.abs(out[:n] - tau_s)) < TOL * max(1.0, np.max(np.abs(tau_s)))
        # one controller period: RK4 substeps with the torque held, the human at every stage
        y = np.concatenate([q, qd])
        for s in range(cp.substeps):
            h, ts = cp.h, t + s * cp.h

            def f(tt, yy, tau=tau):
                return np.concatenate([yy[n:], accel(tt, yy[:n], yy[n:], tau)[0]])

            k1 = f(ts, y)
            k2 = f(ts + h / 2, y + h / 2 * k1)
            k3 = f(ts + h / 2, y + h / 2 * k2)
            k4 = f(ts + h, y + h * k3)
            y = y + h / 6 * (k1 + 2 * k2 + 2 * k3 + k4)
        cp.t = t
        cp.advance(tau)
        assert np.max(np.abs(cp.y - y)) < TOL * max(1.0, np.max(np.abs(y)))


def test_the_paths_differ_by_the_human_torque(example):
    """Same state: the motor path adds J^T f on the motor side, the link path feeds it through
    the sensor; the sensors differ by exactly J^T f when qdd is held equal."""
    a = CompiledPlant(_motor(example), seed=1)
    b = CompiledPlant(with_overrides(example, {"plant": {"interaction_path": "link"}}), seed=1)
    q, qd = np.array([0.2, 1.0]), np.array([0.3, -0.2])
    for p in (a, b):
        p.y[:2], p.y[2:] = q, qd
    oa, ob = a.sense(5.0).copy(), b.sense(5.0).copy()
    assert np.max(np.abs(oa[2:4] - ob[2:4])) > 1e-3  # different accelerations: the paths are not the same
    f, J = oa[4:7], a.ref.jacobian(q)
    M, nle = a.rigid(q, qd)
    assert np.allclose(ob[:2], M @ ob[2:4] + nle - J.T @ f, atol=1e-12)


def test_compiled_loop_matches_the_reference_plant(example, c_lib):
    """The whole closed loop in one compiled call against the reference plant (Pinocchio from
    Python per RK4 stage) driving the same compiled controller, with sensor errors on."""
    noisy = {
        "interaction_path": "motor",
        "torque_noise": 0.002,
        "torque_bias": [0.001, -0.002],
        "force_noise": 0.05,
        "force_bias": [0.1, 0.0, -0.1],
        "position_noise": 1e-4,
        "velocity_noise": 1e-3,
    }
    chain = with_overrides(example, {"plant": noisy})
    q0 = chain.simulation.initial_position
    a = run(chain, controller=CController(c_lib, chain, q0), duration=0.5, seed=3, plant="compiled")
    b = run(chain, controller=CController(c_lib, chain, q0), duration=0.5, seed=3, plant="reference")
    clean = run(_motor(example), controller=CController(c_lib, example, q0), duration=0.5, seed=3)
    for k in ("q", "qd", "tau", "tau_c", "force", "x", "x_hd", "x_hat", "q_d", "z", "w2"):
        va, vb = getattr(a, k), getattr(b, k)
        assert np.max(np.abs(va - vb)) < 1e-10 * max(1.0, np.max(np.abs(vb))), k
    assert np.array_equal(a.status, b.status)
    assert np.max(np.abs(a.tau - clean.tau)) > 1e-4  # the sensor errors reached the controller


def test_sources_compile_clean_with_gcc_and_clang(tmp_path):
    src = tmp_path / "plant.c"
    src.write_text(with_layout(SOURCE.read_text()))
    for cc in ("gcc", "clang"):
        if shutil.which(cc) is None:
            continue
        for s, extra in ((src, ()), (src, ("-O3", "-DCPLANT_NJ=7"))):
            r = subprocess.run(
                [cc, "-O2", *extra, *strict("double"), "-fPIC", "-c", str(s), "-o", str(tmp_path / "x.o")],
                capture_output=True,
                text=True,
            )
            assert r.returncode == 0 and not r.stderr, (cc, s.name, r.stderr)


@pytest.mark.parametrize("path, fixed", [("link", True), ("motor", True), ("link", False)])
def test_the_compiled_loop_runs_clean_under_sanitizers(example, path, fixed, tmp_path):
    """The plant's C in a C program under ASan and UBSan, against
    the same loop driven from Python (sense, the same PD law, advance)."""
    if shutil.which("gcc") is None:
        pytest.skip("needs gcc")
    chain = with_overrides(example, {"plant": {"interaction_path": path}})
    cp = CompiledPlant(chain, seed=2)
    n, periods = chain.n, 200
    srcs = [str(p) for p in write_harness(cp, tmp_path, periods)]
    exe = tmp_path / "loop"
    # as compiled_plant.py builds it for this joint count (-DCPLANT_NJ), and for any count
    flags = [*strict("double"), "-g", "-O1", "-fsanitize=address,undefined", "-fno-sanitize-recover=all"]
    flags += [f"-DCPLANT_NJ={n}"] if fixed else []
    r = subprocess.run(["gcc", *flags, *srcs, "-lm", "-o", str(exe)], capture_output=True, text=True)
    assert r.returncode == 0 and not r.stderr, r.stderr
    r = subprocess.run([str(exe)], capture_output=True, text=True, timeout=300)
    assert r.returncode == 0 and not r.stderr, r.stderr
    y = np.array(r.stdout.split(), float)
    for k in range(periods):  # the same loop from Python
        cp.sense(k * cp.ts)
        cp.advance(-0.5 * (cp.y[:n] - cp.q0) - 0.05 * cp.y[n:])
    assert np.max(np.abs(y - cp.y)) < 1e-12 and np.max(np.abs(y[:n] - cp.q0)) > 1e-6


def _panda():
    from conftest import robot_file

    from mrmgen.urdf import import_urdf

    rel = "panda_description/urdf/panda.urdf"
    return import_urdf(robot_file(rel), "panda_link0", "panda_hand", tool_xyz=(0.0, 0.0, 0.1034))


@pytest.mark.parametrize("arm", ["panda", "improv6"])
def test_real_arms_match_pinocchio_and_the_numpy_definition(arm, tmp_path):
    """An imported Panda (7 joints, off-axis centres of mass, full inertia tensors) and a
    module-built arm: M and c + g against Pinocchio, qdd and the sensor against accel_reference."""
    from conftest import ROOT

    from mrmgen.urdf import write_config

    chain = (
        load(write_config(_panda(), tmp_path / "panda.toml"))
        if arm == "panda"
        else load(ROOT / "examples" / "improv6.toml")
    )
    chain = _motor(chain)
    cp, ref = CompiledPlant(chain, seed=3), Plant(chain, seed=3, backend="numpy")
    pc = build_pinocchio(cp.true_chain)
    for q, qd, tau, t in _states(chain.n, 5):
        M, nle = cp.rigid(q, qd)
        Mp, nlep = mass_matrix(pc, q), nonlinear_effects(pc, q, qd)
        assert np.max(np.abs(M - Mp)) < TOL * max(1.0, np.max(np.abs(Mp)))
        assert np.max(np.abs(nle - nlep)) < TOL * max(1.0, np.max(np.abs(nlep)))
        cp.y[: chain.n], cp.y[chain.n :], cp.tau[:] = q, qd, tau
        out = cp.sense(t)
        qdd, tau_c, *_ = ref.accel_reference(t, q, qd, tau)
        assert np.max(np.abs(out[chain.n : 2 * chain.n] - qdd)) < TOL * max(1.0, np.max(np.abs(qdd)))
        assert np.max(np.abs(out[: chain.n] - tau_c)) < TOL * max(1.0, np.max(np.abs(tau_c)))


def test_every_inertial_parameter_comes_from_the_true_chain(example, monkeypatch):
    """A payload folded into the true chain's last link (as perturb.py may do) reaches the plant:
    the kernel reads the true chain's masses, centres of mass and inertias at run time."""
    from dataclasses import replace

    from mrmgen.runtime.simulation import compiled_plant

    def with_payload(chain, plant=None, seed=0):
        true, ripple = perturbed_chain(chain, plant, seed)
        last = true.joints[-1]
        link = replace(
            last.link, mass=last.link.mass + 1.5, com=(0.2, 0.03, -0.02), inertia=(0.01, 0.02, 0.015, 1e-3, -2e-3, 5e-4)
        )
        return replace(true, joints=(*true.joints[:-1], replace(last, link=link))), ripple

    plain = CompiledPlant(example, seed=2)
    monkeypatch.setattr(compiled_plant, "perturbed_chain", with_payload)
    loaded = CompiledPlant(example, seed=2)
    pc = build_pinocchio(loaded.true_chain)
    for q, qd, _, _ in _states(2, 6):
        M, nle = loaded.rigid(q, qd)
        assert np.max(np.abs(M - mass_matrix(pc, q))) < TOL and np.max(np.abs(nle - nonlinear_effects(pc, q, qd))) < TOL
        assert np.max(np.abs(M - plain.rigid(q, qd)[0])) > 1e-3  # the payload moved it
