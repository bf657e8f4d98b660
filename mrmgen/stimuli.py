"""The inputs the generated code is checked on: random model samples and the target's recorded
interaction sequence. Dependency-free but for NumPy, so that the verifier and the target runner
read the same stimuli as the generator without importing it; fixed seeds keep them reproducible.
"""

from __future__ import annotations

import numpy as np

from mrmgen.config import Chain

MODEL_SAMPLES = 12
CTRL_STEPS = 500


def random_inputs(n: int, rng: np.random.Generator, zero_rates: float = 0.15) -> dict[str, np.ndarray]:
    """One sample of every model input; a `zero_rates` share of the rates is exactly 0, to
    exercise sgn(0) = 0."""
    qd = rng.uniform(-3.0, 3.0, n)
    qd[rng.random(n) < zero_rates] = 0.0
    return {
        "q": rng.uniform(-np.pi, np.pi, n),
        "qd": qd,
        "qdd": rng.uniform(-10.0, 10.0, n),
        "tau": rng.uniform(-2.0, 2.0, n),
        "tau_c": rng.uniform(-50.0, 50.0, n),
        "tau_jf": rng.uniform(-1.0, 1.0, n),
    }


def recorded_inputs(chain: Chain) -> dict:
    """The inputs the target program replays: model samples and a smooth interaction sequence."""
    n = chain.n
    rng = np.random.default_rng(20240)
    model = [random_inputs(n, rng, zero_rates=0.2) for _ in range(MODEL_SAMPLES)]
    ts = chain.controller.sample_period
    t = np.arange(CTRL_STEPS) * ts
    q0 = np.array([0.4 * (-1) ** i for i in range(n)])  # away from the stretched singularity
    phase = np.linspace(0.0, np.pi, n)
    w = 2 * np.pi * 0.5
    ramp = np.minimum(1.0, t / 0.1)[:, None]
    q = q0 + 0.01 * ramp * np.sin(w * t[:, None] + phase)  # small: a robot near its target
    qd = np.gradient(q, ts, axis=0)
    tau_c = 0.05 * np.sin(2 * np.pi * 0.8 * t[:, None] + phase)
    force = (
        0.3
        * ramp
        * np.stack(
            [np.sin(2 * np.pi * 0.3 * t), np.cos(2 * np.pi * 0.2 * t) - 1.0, 0.2 * np.sin(2 * np.pi * 0.7 * t)], axis=1
        )
    )
    return {"model": model, "q0": q0, "ctrl": {"q": q, "qd": qd, "tau_c": tau_c, "force": force}}


def recorded_node_inputs(chain: Chain) -> dict:
    """What the node test programs of controller.layout = "modules" replay (docs/targets.md): the
    sensors and the force of `recorded_inputs`, and the head's targets for every module, made up
    rather than computed (the modules' programs need no head): references off the recorded motion
    by up to the outermost labels of e and ed (so that the law visits every membership of S1), a
    reference acceleration and an interaction torque, all smooth and ramped in like the force."""
    rec = recorded_inputs(chain)
    c, n = chain.controller, chain.n
    ctrl = rec["ctrl"]
    t = np.arange(CTRL_STEPS) * c.sample_period
    ramp = np.minimum(1.0, t / 0.1)[:, None]
    phase = np.linspace(0.5, 2.5, n)
    e_amp = max([abs(x) for x in c.error_centres] + [c.error_width])
    r_amp = max([abs(x) for x in c.rate_centres] + [c.rate_width])
    targets = {
        "q_d": ctrl["q"] + e_amp * ramp * np.sin(2 * np.pi * 1.1 * t[:, None] + phase),
        "qd_d": ctrl["qd"] + r_amp * ramp * np.sin(2 * np.pi * 0.9 * t[:, None] + 2 * phase),
        "qdd_d": 2.0 * ramp * np.cos(2 * np.pi * 0.7 * t[:, None] + phase),
        "tau_jf": 0.2 * ramp * np.sin(2 * np.pi * 0.4 * t[:, None] + phase),
    }
    return {"q0": rec["q0"], "ctrl": {**ctrl, **targets}}
