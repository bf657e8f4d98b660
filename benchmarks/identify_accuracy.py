"""How close `mrmgen identify` comes to the simulated plant's true friction and rotor inertia.

    python benchmarks/identify_accuracy.py [--seeds 0 1 2] [--noise 0.01]

For the paper example and a random 3-joint chain (runtime/testdata/chains.py, seed 1): the
excitation experiment (`identify --excite`) and, for the paper example, the closed loop of the
generated controller with the human (`simulate --log`), both with the plant's ripple f_pos off
and then on. Sensor noise: `--noise` times each reading's peak (speed, joint torque), the
encoders 1e-4 rad. Prints, per case and parameter, the largest relative error over the seeds and
how many seeds identified it (docs/how-to/identify-friction.md quotes the table).
"""

from __future__ import annotations

import argparse
import sys
import tempfile
from pathlib import Path

import numpy as np

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT))

import mrmgen  # noqa: E402
from mrmgen.config import as_chain, with_overrides  # noqa: E402
from mrmgen.runtime.identification.estimate import NAMES, identify  # noqa: E402
from mrmgen.runtime.identification.excite import excite  # noqa: E402
from mrmgen.runtime.identification.log import ExperimentLog, experiment_log  # noqa: E402
from mrmgen.runtime.simulation.perturb import perturbed_chain  # noqa: E402
from mrmgen.runtime.simulation.simulate import run  # noqa: E402
from mrmgen.runtime.testdata.chains import random_config  # noqa: E402


def _log(frame, n) -> ExperimentLog:
    block = lambda k: frame[[f"{k}_{i}" for i in range(1, n + 1)]].to_numpy()  # noqa: E731
    jf = "tau_jf_1" in frame
    return ExperimentLog(
        "log",
        frame["t"].to_numpy(),
        block("q"),
        block("qd"),
        block("tau"),
        block("tau_c"),
        block("tau_jf") if jf else None,
    )


def experiment(kind: str, config, seed: int, noise: float, ripple: bool, human: dict | None):
    """(the log, the chain that ran) with sensor noise `noise` x each reading's peak."""
    plant = {} if ripple else {"ripple_amplitude": 0.0}

    def once(extra):
        ov = {"plant": {**plant, **extra}, **({"human": human} if human else {})}
        if kind == "excite":
            frame, tr = excite(config, seed=seed, overrides=ov)
            return frame, tr
        tr = run(with_overrides(as_chain(config), ov), controller="c", seed=seed)
        return experiment_log(tr), tr

    _, tr = once({})
    sensors = {
        "velocity_noise": list(noise * np.abs(tr.qd).max(axis=0)),
        "torque_noise": list(noise * np.abs(tr.tau_c).max(axis=0)),
        "position_noise": 1e-4,
        "force_noise": float(noise * np.abs(tr.force).max()),
    }
    frame, tr = once(sensors)
    return _log(frame, tr.chain.n), tr.chain


CASES = (
    # (name, config, experiment, human, ripple)
    ("paper, --excite", "paper", "excite", None, False),
    ("paper, --excite, ripple on", "paper", "excite", None, True),
    ("rnd3, --excite", "rnd3", "excite", None, False),
    ("paper, human 0.25 rad 0.1 Hz (normal run)", "paper", "human", None, False),
    ("paper, human 0.8 rad 0.3/0.37 Hz", "paper", "human", {"amplitude": 0.8, "frequency": [0.3, 0.37]}, False),
)


def main() -> None:
    import tomlkit

    ap = argparse.ArgumentParser(description=" ".join(__doc__.split("\n\n")[0].split()))
    ap.add_argument("--seeds", type=int, nargs="+", default=[0, 1, 2])
    ap.add_argument("--noise", type=float, default=0.01)
    args = ap.parse_args()
    rnd = Path(tempfile.mkdtemp(prefix="mrmgen_identify_")) / "rnd3.toml"
    rnd.write_text(tomlkit.dumps(random_config(3, 1, name="rnd3")))
    configs = {"paper": ROOT / "examples" / "paper_2dof.toml", "rnd3": rnd}
    print(f"sensor noise {100 * args.noise:g} % of each reading's peak, seeds {args.seeds}")
    print(f"{'case':<44}" + "".join(f"{n:>16}" for n in NAMES))
    for name, key, kind, human, ripple in CASES:
        worst = np.zeros(len(NAMES))
        found = np.zeros(len(NAMES), int)
        for seed in args.seeds:
            log, chain = experiment(kind, configs[key], seed, args.noise, ripple, human)
            result = identify(mrmgen.load(configs[key]), log)
            true, _ = perturbed_chain(chain, chain.plant, seed)
            for jr, tj in zip(result.joints, true.joints):
                values = [*tj.friction.as_tuple(), tj.rotor_inertia]
                for p, (e, t) in enumerate(zip(jr.estimates, values)):
                    if e.identified:
                        found[p] += 1
                        worst[p] = max(worst[p], abs(e.value / t - 1))
        joints = len(result.joints) * len(args.seeds)
        cells = [f"{100 * w:>8.2f} % {f:>2}/{joints}" if f else f"{'-':>11} 0/{joints}" for w, f in zip(worst, found)]
        print(f"{name:<44}" + "".join(f"{c:>16}" for c in cells), flush=True)


if __name__ == "__main__":
    main()
