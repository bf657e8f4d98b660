"""The optional configuration sections: every key, its default and its check, in one table.

A key is declared once here; `config.load` validates it, `mrmgen keys` prints the reference from
the same table, and the generators read it as `chain.<section>.<key>`.
Per-joint keys accept a scalar (used for every joint) or a list of one value per joint.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import TYPE_CHECKING, Any

from mrmgen.buses import BUS_KINDS


@dataclass(frozen=True)
class Key:
    default: Any
    kind: str  # number | per_joint | int | list | choice
    doc: str
    positive: bool = False
    nonneg: bool = False
    minimum: float | None = None  # strict lower bound for numbers (exclusive)
    length: int | None = None  # for lists: exact length; None: any length >= 1
    increasing: bool = False  # for lists
    choices: tuple[str, ...] = ()  # for choice: the allowed strings
    maximum: int | None = None  # for int: inclusive upper bound


def _num(default, doc, **kw) -> Key:
    return Key(default, "number", doc, **kw)


def _pj(default, doc, **kw) -> Key:
    return Key(default, "per_joint", doc, **kw)


# ---- bounds checked at load (docs/limits.md gives the measurements behind them)
# Every number of a configuration (but an axis, which is normalised) lies within +-MAX_MAGNITUDE,
# and a non-zero value of a key that must be positive or >= 0 is at least MIN_MAGNITUDE: a product
# or quotient of three configured values then stays a normal float (1e36 < FLT_MAX = 3.4e38).
MAX_MAGNITUDE = 1e12
MIN_MAGNITUDE = 1e-12
MAX_JOINTS = 48  # verify and simulate grow faster than linearly in n (docs/limits.md)
MAX_LABELS = 15  # labels per intention input
MAX_INTENTION_RULES = 1000  # product of the intention sets' label counts: size of controller.c
MAX_IK_ITERATIONS = 100  # damped least-squares steps per period
MAX_SUBSTEPS = 100  # RK4 steps of the plant per period
MAX_SIMULATION_STEPS = 10**6  # controller periods of one simulation (1000 s at 1 kHz)
MAX_SIMULATION_VALUES = 10**7  # periods times joints: the size of the logged trajectory

# The keys of a `[[joints]]` table and of its friction table (in the order f_b, f_c, f_s, f_t
# of eq. (4)); a catalogue's module joints take the same keys but the name.
FRICTION_KEYS = ("viscous", "coulomb", "static", "stribeck")
JOINT_KEYS = frozenset(
    {"name", "axis", "motor_axis", "origin_xyz", "origin_rpy", "rotor_inertia", "gear_ratio", "friction", "link"}
)

# Where the human's torque enters (docs/explanation/model.md, section 9): the physical robot, or the paper's eq. (1).
INTERACTION_PATHS = ("link", "motor")
# What integrates the simulated plant (docs/mujoco.md); scene contact needs MuJoCo.
PLANT_ENGINES = ("mrmgen", "mujoco")
SCENE_CONTACTS = ("none", "plane")
# One controller for the whole arm, or a firmware per joint module and a head node joined by a
# bus (docs/bus.md).
LAYOUTS = ("central", "modules")

SECTIONS: dict[str, dict[str, Key]] = {
    "model": {
        "sign_epsilon": _num(
            0.0,
            "0: exact sgn(qd) with sgn(0) = 0 in friction (4) and regressor (7); "
            "> 0: smooth tanh(qd / sign_epsilon) instead",
            nonneg=True,
        ),
    },
    "controller": {
        "interaction_path": Key(
            "link",
            "choice",
            'where the human\'s torque enters (docs/explanation/model.md, section 9): "link" (the physical robot: the '
            'joint torque sensors measure it, the law is (35) without - tau_jf) or "motor" (the '
            "paper's eq. (1) and (35))",
            choices=INTERACTION_PATHS,
        ),
        "layout": Key(
            "central",
            "choice",
            '"central": one controller for the whole arm; "modules": besides it, a firmware per joint module '
            "and a head node that exchange the messages of modules/<name>_bus.h every period (docs/bus.md)",
            choices=LAYOUTS,
        ),
        "sample_period": _num(1e-3, "T_s in seconds (docs/explanation/model.md, section 6)", positive=True),
        "impedance_inertia": _pj(0.05, "M_d per joint, eq. (23)", positive=True),
        "impedance_damping": _pj(2.0, "C_d per joint, eq. (23)", positive=True),
        "impedance_stiffness": _pj(
            10.0, "G_d per joint, eq. (23); needs C_d^2 >= 4 M_d G_d so that g, h of eq. (28) are real", positive=True
        ),
        "k_g1": _pj(
            1.0,
            "K_g1 per joint, eq. (35); UUB needs > 0 (Young's inequality weighted by K_g1; the paper's "
            "> 0.5 is its unit weight)",
            positive=True,
        ),
        "adaptation_gain": _pj(5.0, "Lambda per joint, eq. (36)", positive=True),
        "sigma": _pj(0.01, "delta per joint (sigma modification), eq. (36)", positive=True),
        "error_centres": Key(
            [-0.2, -0.1, 0.0, 0.1, 0.2],
            "list",
            "Gaussian centres of labels N, Nm, Z, Pm, P for e (rad)",
            length=5,
            increasing=True,
        ),
        "error_width": _num(0.1, "Gaussian width (standard deviation) for e (rad)", positive=True),
        "rate_centres": Key(
            [-1.0, -0.5, 0.0, 0.5, 1.0],
            "list",
            "Gaussian centres of labels N, Nm, Z, Pm, P for ed (rad/s)",
            length=5,
            increasing=True,
        ),
        "rate_width": _num(0.5, "Gaussian width for ed (rad/s)", positive=True),
        "output_scale": _pj(
            0.05,
            "N m per label step of Table I: initial W2 = scale * (N, Nm, Z, Pm, P = -1, -0.5, 0, 0.5, 1)",
            nonneg=True,
        ),
        "weight_bound": _pj(2.0, "projection bound |W2_k| <= bound (N m)", positive=True),
        "torque_limit": _pj(
            2.0,
            "|tau| <= limit (N m, motor side); an assembly from a modules.json: the joint's "
            "limits.peakTorque / gearRatio",
            positive=True,
        ),
        "torque_rate_limit": _pj(200.0, "|dtau/dt| <= limit (N m/s)", positive=True),
        "ik_iterations": Key(
            2,
            "int",
            "damped least-squares steps of inverse kinematics per period",
            minimum=0,
            maximum=MAX_IK_ITERATIONS,
        ),
        "ik_damping": _num(1e-4, "lambda^2 of damped least squares (m^2)", positive=True),
        "ik_residual_damping": _num(
            1.0,
            "extra damping per metre of residual: lambda^2 = ik_damping + "
            "this * reach * |x_hd - fk(q)| (reach = sum of the joint and tool "
            "offsets), so that a target out of reach is approached, not "
            "oscillated about",
            nonneg=True,
        ),
        "ik_posture_gain": _num(
            0.01,
            "redundant chains (n > 3) only: per step, this fraction of the way "
            "back to the initial posture q0 within the (damped) null space of J, "
            "so that the self-motion cannot drift",
            nonneg=True,
        ),
        "force_limit": _num(
            0.0,
            "plausibility bound of each force sensor component (N): a sample beyond it is reported "
            "(status IMPLAUSIBLE_INPUT) and not used, like a non-finite one; 0: derived, "
            "20 * (max |intention.force_centres| + intention.force_width), 200 N by default",
            nonneg=True,
        ),
        "joint_speed_limit": _num(
            0.0,
            "plausibility bound of each measured joint speed |qd_i| (rad/s), as force_limit; 0: derived, "
            "10 * (max |rate_centres| + rate_width), 15 rad/s by default",
            nonneg=True,
        ),
        "position_lower": _pj(
            -MAX_MAGNITUDE,
            "plausibility bound of each measured joint angle: q_i below it gives IMPLAUSIBLE_INPUT, "
            "like a non-finite sample (rad); the default is no bound; an assembly from a modules.json: "
            "the joint's limits.positionLower",
        ),
        "position_upper": _pj(
            MAX_MAGNITUDE,
            "as position_lower, q_i above it (rad); must be > position_lower; an assembly from a "
            "modules.json: limits.positionUpper",
        ),
        "velocity_limit": _pj(
            0.0,
            "plausibility bound of each measured |qd_i| beside joint_speed_limit, the smaller applies "
            "(rad/s); 0: none; an assembly from a modules.json: the joint's limits.velocity",
            nonneg=True,
        ),
        "torque_sensor_limit": _pj(
            0.0,
            "plausibility bound of each joint torque sensor reading |tau_c_j| (N m), as force_limit; 0: derived, "
            "10 * gear_ratio_j * torque_limit_j (tau_c / gear_ratio meets the motor torque, eq. (1))",
            nonneg=True,
        ),
        "joint_angle_limit": _num(
            100.0,
            "plausibility bound of each measured joint angle |q_j| (rad), as force_limit, and of init's q0: "
            "a q0 beyond it is BAD_INIT",
            positive=True,
        ),
        "reference_bandwidth": _num(
            20.0,
            "natural frequency of the critically damped reference filter giving q_d, qd_d, qdd_d (rad/s)",
            positive=True,
        ),
    },
    "intention": {
        "rate": _num(
            8.0,
            "a of the update law W1dot = +a f zeta1(b), eq. (21) with the sign of "
            "docs/explanation/model.md, section 3. The a = 2 of docs/explanation/model.md, section 8 left the estimate "
            "11 % of the motion off in the bundled closed loop (misaligned plant); 8, with "
            "velocity_width 0.5, gives 6 %",
            positive=True,
        ),
        "force_centres": Key([-5.0, 0.0, 5.0], "list", "Gaussian centres for f (N)", increasing=True),
        "force_width": _num(5.0, "Gaussian width for f (N)", positive=True),
        "position_offsets": Key(
            [-0.1, 0.0, 0.1], "list", "Gaussian centres for x, relative to the tool point at start (m)", increasing=True
        ),
        "position_width": _num(0.1, "Gaussian width for x (m)", positive=True),
        "velocity_centres": Key([-0.2, 0.0, 0.2], "list", "Gaussian centres for xd (m/s)", increasing=True),
        "velocity_width": _num(
            0.5,
            "Gaussian width for xd (m/s): wider than the centre spacing, "
            "so that the estimate does not jump with the tool speed",
            positive=True,
        ),
        "max_offset": _num(
            0.5, "projection: each W1 weight stays within this distance of the start point (m)", positive=True
        ),
    },
    # ---- simulation only (docs/explanation/model.md, sections 7-8): never seen by the generated controller
    "human": {
        "stiffness": _num(
            200.0,
            "G_H of the limb model f = G_H (x_Hd - x) - C_H xd (N/m), docs/explanation/model.md, section 8",
            nonneg=True,
        ),
        "damping": _num(10.0, "C_H of the limb model (N s/m)", nonneg=True),
        "amplitude": _pj(
            0.25,
            "intended motion: q_H = q0 + s(t) amplitude sin(2 pi frequency t + "
            "phase), x_Hd = fk(q_H) of the true plant (rad)",
            nonneg=True,
        ),
        "frequency": _pj(0.1, "frequency of the intended joint motion (Hz)", nonneg=True),
        "phase_deg": _pj(0.0, "phase of the intended joint motion (degrees)"),
        "ramp_time": _num(2.0, "s(t): quintic smooth start of the intended motion over this time (s)", nonneg=True),
    },
    "plant": {
        "engine": Key(
            "mrmgen",
            "choice",
            'what integrates the true plant (docs/mujoco.md): "mrmgen" (its own rigid-body plant) or "mujoco" '
            "(the same eq. (1) in MuJoCo: the rigid-body dynamics, RK4 and contact are MuJoCo's)",
            choices=PLANT_ENGINES,
        ),
        "interaction_path": Key(
            "link",
            "choice",
            'the simulated robot (docs/explanation/model.md, section 9): "link" (the human pushes the links, the '
            'torque sensors measure it) or "motor" (the paper\'s eq. (1): tau_jf on the motor side, '
            "unseen by the sensors)",
            choices=INTERACTION_PATHS,
        ),
        "viscous_error": _pj(0.3, "true f_b = nominal * (1 + this)", minimum=-1.0),
        "coulomb_error": _pj(0.3, "true f_c = nominal * (1 + this)", minimum=-1.0),
        "static_error": _pj(-0.3, "true f_s = nominal * (1 + this)", minimum=-1.0),
        "stribeck_error": _pj(0.3, "true f_t = nominal * (1 + this)", minimum=-1.0),
        "rotor_inertia_error": _pj(0.1, "true I_m = nominal * (1 + this)", minimum=-1.0),
        "ripple_amplitude": _pj(
            0.002,
            "f_pos = amplitude sin(periods q + phase), phase drawn from the "
            "seed: position-dependent ripple unknown to the controller (N m, motor "
            "side); left out: a fifth of each joint's nominal Coulomb friction f_c (the value shown "
            "is the paper's drive's, f_c = 0.01)",
            nonneg=True,
        ),
        "ripple_periods": _pj(12.0, "ripple periods per joint revolution", nonneg=True),
        "friction_drift": _pj(
            0.0,
            "the true friction f_b qd + (f_c + f_s exp(-f_t qd^2)) sgn qd (after the *_error keys) is "
            "scaled by 1 + this * s(t / friction_drift_time), s the quintic smooth start: from 1 at "
            "t = 0 to 1 + this (harmonic-drive friction moves 2-3 times with temperature and load)",
            minimum=-1.0,
        ),
        "friction_drift_time": _num(
            30.0, "the time over which friction_drift is reached, then held (s); 0: from the start", nonneg=True
        ),
        "payload_mass": _num(
            0.0,
            "a point mass at the tool (kg), added to the true last link (mass, centre of mass, inertia by "
            "the parallel-axis theorem); the controller does not know it",
            nonneg=True,
        ),
        "payload_com": Key(
            [0.0, 0.0, 0.0],
            "list",
            "where the payload sits, from the tool point, in the last link's frame (m); 3 numbers",
            length=3,
        ),
        "axis_misalignment_deg": _pj(
            1.0,
            "true joint axis = nominal tilted by this angle towards a direction drawn from the seed (degrees)",
            nonneg=True,
        ),
        "motor_misalignment_deg": _pj(
            2.0, "true motor axis = nominal tilted by this angle, direction drawn from the seed (degrees)", nonneg=True
        ),
        "sign_epsilon": _num(
            0.01,
            "the plant's friction uses tanh(qd / this) for sgn(qd), a steep "
            "smooth sign that keeps the ODE well-posed (rad/s)",
            positive=True,
        ),
        # The sensors the controller reads (docs/campaigns.md): reading = true value + bias + noise,
        # the noise white Gaussian per sample instant, drawn from the seed in its own stream.
        "torque_noise": _pj(0.0, "standard deviation of the joint torque sensors' noise (N m, link side)", nonneg=True),
        "torque_bias": _pj(0.0, "constant offset of the joint torque sensors (N m)"),
        "force_noise": _num(0.0, "standard deviation of the force sensor's noise, per base axis (N)", nonneg=True),
        "force_bias": Key(
            [0.0, 0.0, 0.0], "list", "constant offset of the force sensor, base frame (N); 3 numbers", length=3
        ),
        "position_noise": _pj(0.0, "standard deviation of the joint encoders' noise (rad)", nonneg=True),
        "position_bias": _pj(0.0, "constant offset of the joint encoders (rad)"),
        "velocity_noise": _pj(0.0, "standard deviation of the joint velocity readings' noise (rad/s)", nonneg=True),
        "velocity_bias": _pj(0.0, "constant offset of the joint velocity readings (rad/s)"),
    },
    "scene": {  # the world around the robot: what only the MuJoCo engine simulates (docs/mujoco.md)
        "contact": Key(
            "none",
            "choice",
            '"plane": a rigid plane (a table, a wall) the tool tip can touch; needs plant.engine = "mujoco"',
            choices=SCENE_CONTACTS,
        ),
        "plane_point": Key([0.0, 0.0, 0.0], "list", "a point of the plane, base frame (m); 3 numbers", length=3),
        "plane_normal": Key(
            [0.0, 0.0, 1.0], "list", "the plane's normal, towards the robot's side, base frame; 3 numbers", length=3
        ),
        "friction": _num(0.5, "sliding friction coefficient between the tool tip and the plane", nonneg=True),
        "tool_radius": _num(
            0.01, "the tool tip that touches: a sphere of this radius at the tool point (m)", positive=True
        ),
        "time_constant": _num(
            0.005,
            "the contact's stiffness as MuJoCo's solref time constant, critically damped (s); at least "
            "two RK4 steps (T_s / substeps)",
            positive=True,
        ),
    },
    "simulation": {
        "duration": _num(30.0, "simulated time (s); mrmgen simulate --duration overrides", positive=True),
        "initial_position": _pj(
            0.5, "q0, the start (rest) configuration (rad); away from the stretched-out singularity of planar chains"
        ),
        "substeps": Key(
            4,
            "int",
            "RK4 steps of the plant per controller period T_s (the controller is held, zero-order, over the period); "
            "left out, 4 or what the plant's fastest mode (its friction's smooth sign included) needs "
            "for a stable step if more (h |lambda| <= 2); "
            "a value written below that is kept and the run warns",
            minimum=1,
            maximum=MAX_SUBSTEPS,
        ),
        "seed": Key(
            0,
            "int",
            "draws the misalignment directions and ripple phases; --seed overrides",
            minimum=0,
            maximum=2**63 - 1,
        ),
    },
    # The bus between the joint modules and the head of controller.layout = "modules"
    # (docs/bus.md): the generated firmware does not depend on it, `generate` checks that the
    # messages of a period fit the bus, `simulate` runs them over it.
    "bus": {
        "kind": Key(
            "ideal",
            "choice",
            "the bus (`mrmgen buses`): its bit rate, frame format and overheads; ideal: no overhead, no time",
            choices=BUS_KINDS,
        ),
        "bitrate": _num(0.0, "bit rate of the data (bit/s); 0: the kind's (`mrmgen buses`)", nonneg=True),
        "latency_s": _num(
            0.0, "delay of every message after its frames have crossed the bus (s): a gateway, a driver", nonneg=True
        ),
        "jitter_s": _num(0.0, "each message is late by a further uniform draw from [0, jitter_s] (s)", nonneg=True),
        "loss": _num(
            0.0,
            "probability that a message is corrupted on the bus; its receivers' checksum rejects it (0 <= loss < 1)",
            nonneg=True,
        ),
        "drift_ppm": _num(
            0.0,
            "each module's clock is off by a uniform draw from [-drift_ppm, drift_ppm] parts per million: "
            "its period differs from the head's",
            nonneg=True,
        ),
        "timeout_s": _num(
            0.0,
            "a node that has received no new message from a sender it needs for longer than this stops "
            "(zero torque, status BUS_TIMEOUT) until it is initialised again (s); 0: 5 sample periods",
            nonneg=True,
        ),
    },
}


# Sections only the simulation reads: they change no generated file.
SIMULATION_ONLY = frozenset({"human", "plant", "scene", "simulation", "bus"})

#: The keys the design stage (mrmgen.design) chooses when the configuration leaves them out: from
#: the arm's dynamics by a rule, then by a search with the predicted loop (docs/design.md).
DESIGNED_KEYS = {
    "controller": (
        "k_g1",
        "adaptation_gain",
        "output_scale",
        "impedance_inertia",
        "impedance_damping",
        "impedance_stiffness",
        "weight_bound",
        "torque_rate_limit",
    ),
    "intention": ("rate",),
}


class Section:
    """The validated values of one optional section, read as attributes (typed per section in
    mrmgen.sections, which mypy reads instead of the open `__getattr__`)."""

    _name: str
    _values: dict[str, Any]
    derived: dict[str, str]
    written: frozenset[str]

    def __init__(
        self,
        name: str,
        values: dict[str, Any],
        derived: dict[str, str] | None = None,
        written: frozenset[str] | set[str] = frozenset(),
    ):
        object.__setattr__(self, "_name", name)
        object.__setattr__(self, "_values", dict(values))
        # key -> why, for the values the design stage chose (a designed chain's sections only)
        object.__setattr__(self, "derived", dict(derived or {}))
        # the keys the configuration wrote (the others hold their documented defaults)
        object.__setattr__(self, "written", frozenset(written))

    if not TYPE_CHECKING:  # hidden from mypy, so that a misspelt key is an error there

        def __getattr__(self, key: str) -> Any:
            # read through __dict__: while pickle or copy rebuild a Section it has no _values yet
            values = self.__dict__.get("_values", {})
            if key not in values:
                raise AttributeError(f"[{self.__dict__.get('_name')}] has no key {key!r}")
            return values[key]

    def __setattr__(self, key: str, value: Any) -> None:
        raise AttributeError("configuration sections are read-only")

    def as_dict(self) -> dict[str, Any]:
        return {k: list(v) if isinstance(v, tuple) else v for k, v in sorted(self._values.items())}

    def replaced(
        self, changes: dict[str, Any], derived: dict[str, str] | None = None, written: frozenset[str] | None = None
    ) -> Section:
        """This section with the values `changes` (lists kept as tuples, as parse_section does),
        `derived` as the reasons of the values the design chose, and `written` (default: as
        before) as the keys the configuration writes."""
        values = {**self._values, **{k: tuple(v) if isinstance(v, list) else v for k, v in changes.items()}}
        return Section(self._name, values, derived, self.written if written is None else written)

    def __repr__(self) -> str:
        return f"Section({self._name!r}, {self._values!r})"


def parse_section(name: str, raw: dict, n: int, ck) -> Section:
    """Validate one section's table (`ck` is a checker.Checker) and fill defaults."""
    schema = SECTIONS[name]
    ck.unknown(raw, set(schema), name)
    values = {}
    for key, spec in schema.items():
        values[key] = _value(spec, raw.get(key, spec.default), f"{name}.{key}", n, ck)
    if name == "controller":
        for k, (lo, hi) in enumerate(zip(values["position_lower"], values["position_upper"])):
            if not lo < hi:
                ck.fail(f"controller.position_upper[{k}]", f"must be > position_lower[{k}] = {lo:g}, got {hi:g}")
    if name == "bus" and not values["loss"] < 1.0:
        ck.fail("bus.loss", f"must be < 1 (a probability; 1 would lose every message), got {values['loss']:g}")
    return Section(name, values, written=frozenset(raw))


def _value(spec: Key, value: Any, key: str, n: int, ck) -> Any:
    def num(x, k):
        v = ck.number(x, k, positive=spec.positive, nonneg=spec.nonneg)
        if spec.minimum is not None and not v > spec.minimum:
            ck.fail(k, f"must be > {spec.minimum}, got {x}")
        return v

    if spec.kind == "number":
        return num(value, key)
    if spec.kind == "choice":
        if value not in spec.choices:
            ck.fail(key, "must be one of " + ", ".join(f'"{c}"' for c in spec.choices) + f", got {value!r}")
        return value
    if spec.kind == "int":
        if isinstance(value, bool) or not isinstance(value, int):
            ck.fail(key, f"must be a whole number, got {value!r}")
        if spec.minimum is not None and value < spec.minimum:
            ck.fail(key, f"must be >= {spec.minimum}, got {value}")
        if spec.maximum is not None and value > spec.maximum:
            ck.fail(key, f"must be <= {spec.maximum} (docs/limits.md), got {value}")
        return value
    if spec.kind == "per_joint":
        if isinstance(value, list):
            if len(value) != n:
                ck.fail(key, f"must be one number or a list of {n} (one per joint), got {len(value)} entries")
            return tuple(num(x, f"{key}[{k}]") for k, x in enumerate(value))
        return (num(value, key),) * n
    if spec.kind == "list":
        if not isinstance(value, list) or not value:
            ck.fail(key, "must be a non-empty list of numbers")
        if spec.length is not None and len(value) != spec.length:
            ck.fail(key, f"must have {spec.length} entries, got {len(value)}")
        if spec.length is None and len(value) > MAX_LABELS:
            ck.fail(key, f"at most {MAX_LABELS} labels (docs/limits.md), got {len(value)}")
        out = tuple(num(x, f"{key}[{k}]") for k, x in enumerate(value))
        if spec.increasing and any(b <= a for a, b in zip(out, out[1:])):
            ck.fail(key, "must be strictly increasing")
        return out
    raise AssertionError(spec.kind)


def key_reference() -> str:
    """Markdown table of every optional key (for the README)."""
    rows = ["| key | default | meaning |", "| --- | --- | --- |"]
    for sec, schema in SECTIONS.items():
        for key, spec in schema.items():
            default = f"`{spec.default}`"
            if key in DESIGNED_KEYS.get(sec, ()):
                default = f"designed (docs/design.md; paper: `{spec.default}`)"
            rows.append(f"| `{sec}.{key}` | {default} | {spec.doc} |")
    return "\n".join(rows)


# ----------------------------------------------------------------------------- typed sections

_PY_TYPES = {
    "number": "float",
    "per_joint": "tuple[float, ...]",
    "list": "tuple[float, ...]",
    "int": "int",
    "choice": "str",
}


def section_class(name: str) -> str:
    """The class name of section `name` in mrmgen.sections: plant -> PlantSection."""
    return "".join(part.capitalize() for part in name.split("_")) + "Section"


def sections_source() -> str:
    """The text of mrmgen/sections.py: one typed Section class per entry of SECTIONS, and the
    `Sections` base that gives Chain a typed property per section."""
    out = [
        '"""Typed views of the optional sections, written from the options table by',
        "`python -m mrmgen.options --write-sections` (tests check it is current): edit SECTIONS, not this.",
        "",
        "At run time every section is an options.Section; these classes only tell mypy each key's type,",
        'so that `chain.controller.torque_limt` is an error there."""',
        "",
        "from __future__ import annotations",
        "",
        "from typing import cast",
        "",
        "from mrmgen.options import Section",
    ]
    for sec, schema in SECTIONS.items():
        out += ["", "", f"class {section_class(sec)}(Section):", f'    """[{sec}]"""', ""]
        out += [f"    {key}: {_PY_TYPES[spec.kind]}" for key, spec in schema.items()]
    out += [
        "",
        "",
        "class Sections:",
        '    """The optional sections of a Chain by name, typed: chain.controller, chain.plant, ..."""',
        "",
        "    sections: dict[str, Section]",
    ]
    for sec in SECTIONS:
        cls = section_class(sec)
        out += [
            "",
            "    @property",
            f"    def {sec}(self) -> {cls}:",
            f'        return cast({cls}, self.sections["{sec}"])',
        ]
    return "\n".join(out) + "\n"


def main(argv: list[str] | None = None) -> int:
    import argparse
    from pathlib import Path

    parser = argparse.ArgumentParser(prog="python -m mrmgen.options")
    parser.add_argument("--write-sections", action="store_true", help="rewrite mrmgen/sections.py from SECTIONS")
    args = parser.parse_args(argv)
    if not args.write_sections:
        parser.print_help()
        return 0
    Path(__file__).with_name("sections.py").write_text(sections_source())
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
