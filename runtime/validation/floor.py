"""Absolute floors of the comparisons: how large an output's rounding error may be when the output
itself is (nearly) zero because terms cancel.

A comparison passes when error <= rtol * |reference| + floor (docs/validation.md). A relative
bound alone fails on an output that is structurally zero (e.g. an IDC whose motor axes are
perpendicular to every parent rotation): both sides are rounding noise of terms that cancel, and
their relative difference is 1. The rounding error of a sum is bounded by eps times the sum of the
magnitudes of its terms, so the floor is `FLOOR_OPERATIONS * eps * T`, with T the term magnitude.

T is measured, not guessed: perturbing every parameter of the chain by a small relative (lengths,
masses, inertias, gains) or absolute (axes, angles) amount delta changes each term by about
delta times itself, and cancelling terms no longer cancel; |f(perturbed) - f| / delta is the size
of the terms, structural zeros included. Two random perturbations, the larger change counts.
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import replace

import numpy as np

from mrmgen.config import FRICTION_KEYS, Chain
from mrmgen.runtime.reference import ReferenceModel

# rounding steps of reordered arithmetic on terms of size T: the structurally zero IDC of
# docs/validation.md differs by 0.44 eps T between CasADi and NumPy; 8 leaves a margin of 18
FLOOR_OPERATIONS = 8
PERTURBATION = 1e-6  # delta: large against eps (a clean difference), small against 1 (first order)
DRAWS = 2

EPS = {"double": float(np.finfo(np.float64).eps), "float": float(np.finfo(np.float32).eps)}


def _scaled(values, rng: np.random.Generator, delta: float) -> tuple:
    """Magnitudes: relative perturbation by a factor in [1 + delta/2, 1 + delta] (no sign
    cancellation within a product of parameters)."""
    v = np.asarray(values, dtype=float)
    return tuple((v * (1.0 + delta * rng.uniform(0.5, 1.0, v.shape))).tolist())


def _shifted(values, rng: np.random.Generator, delta: float) -> tuple:
    """Directions and angles: absolute perturbation (an axis component or angle of 0 counts)."""
    v = np.asarray(values, dtype=float)
    return tuple((v + delta * rng.uniform(-1.0, 1.0, v.shape)).tolist())


def perturbed_chain(chain: Chain, rng: np.random.Generator, delta: float = PERTURBATION) -> Chain:
    """`chain` with every model parameter moved by about `delta` (relative or absolute)."""
    joints = []
    for j in chain.joints:
        fr = j.friction
        friction = replace(fr, **dict(zip(FRICTION_KEYS, _scaled(fr.as_tuple(), rng, delta))))
        link = replace(
            j.link,
            mass=_scaled([j.link.mass], rng, delta)[0],
            com=_scaled(j.link.com, rng, delta),
            inertia=_scaled(j.link.inertia, rng, delta),
        )
        joints.append(
            replace(
                j,
                axis=_shifted(j.axis, rng, delta),
                motor_axis=_shifted(j.motor_axis, rng, delta),
                origin_xyz=_scaled(j.origin_xyz, rng, delta),
                origin_rpy=_shifted(j.origin_rpy, rng, delta),
                rotor_inertia=_scaled([j.rotor_inertia], rng, delta)[0],
                gear_ratio=_scaled([j.gear_ratio], rng, delta)[0],
                friction=friction,
                link=link,
            )
        )
    return replace(chain, joints=tuple(joints), tool_xyz=_scaled(chain.tool_xyz, rng, delta))


def _flat(out) -> np.ndarray:
    parts = out if isinstance(out, tuple) else (out,)
    return np.concatenate([np.asarray(p, dtype=float).ravel() for p in parts])


def term_magnitudes(
    chain: Chain, want_fn: Callable, inputs: list[dict], seed: int = 0, delta: float = PERTURBATION
) -> np.ndarray:
    """T per sample: the size of the terms that make up `want_fn(ReferenceModel(chain), a)`,
    the largest over the output's components (see the module docstring)."""
    ref = ReferenceModel(chain)
    rng = np.random.default_rng(seed)
    perturbed = [ReferenceModel(perturbed_chain(chain, rng, delta)) for _ in range(DRAWS)]
    out = np.zeros(len(inputs))
    for s, a in enumerate(inputs):
        base = _flat(want_fn(ref, a))
        out[s] = max(float(np.max(np.abs(_flat(want_fn(p, a)) - base), initial=0.0)) for p in perturbed) / delta
    return out


def floor(term_magnitude, precision: str = "double"):
    """The absolute floor for outputs made of terms of size `term_magnitude`."""
    return FLOOR_OPERATIONS * EPS[precision] * np.asarray(term_magnitude, dtype=float)
