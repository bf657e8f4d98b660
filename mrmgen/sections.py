"""Typed views of the optional sections, written from the options table by
`python -m mrmgen.options --write-sections` (tests check it is current): edit SECTIONS, not this.

At run time every section is an options.Section; these classes only tell mypy each key's type,
so that `chain.controller.torque_limt` is an error there."""

from __future__ import annotations

from typing import cast

from mrmgen.options import Section


class ModelSection(Section):
    """[model]"""

    sign_epsilon: float


class ControllerSection(Section):
    """[controller]"""

    interaction_path: str
    layout: str
    sample_period: float
    impedance_inertia: tuple[float, ...]
    impedance_damping: tuple[float, ...]
    impedance_stiffness: tuple[float, ...]
    k_g1: tuple[float, ...]
    adaptation_gain: tuple[float, ...]
    sigma: tuple[float, ...]
    error_centres: tuple[float, ...]
    error_width: float
    rate_centres: tuple[float, ...]
    rate_width: float
    output_scale: tuple[float, ...]
    weight_bound: tuple[float, ...]
    torque_limit: tuple[float, ...]
    torque_rate_limit: tuple[float, ...]
    ik_iterations: int
    ik_damping: float
    ik_residual_damping: float
    ik_posture_gain: float
    force_limit: float
    joint_speed_limit: float
    position_lower: tuple[float, ...]
    position_upper: tuple[float, ...]
    velocity_limit: tuple[float, ...]
    torque_sensor_limit: tuple[float, ...]
    joint_angle_limit: float
    reference_bandwidth: float


class IntentionSection(Section):
    """[intention]"""

    rate: float
    force_centres: tuple[float, ...]
    force_width: float
    position_offsets: tuple[float, ...]
    position_width: float
    velocity_centres: tuple[float, ...]
    velocity_width: float
    max_offset: float


class HumanSection(Section):
    """[human]"""

    stiffness: float
    damping: float
    amplitude: tuple[float, ...]
    frequency: tuple[float, ...]
    phase_deg: tuple[float, ...]
    ramp_time: float


class PlantSection(Section):
    """[plant]"""

    engine: str
    interaction_path: str
    viscous_error: tuple[float, ...]
    coulomb_error: tuple[float, ...]
    static_error: tuple[float, ...]
    stribeck_error: tuple[float, ...]
    rotor_inertia_error: tuple[float, ...]
    ripple_amplitude: tuple[float, ...]
    ripple_periods: tuple[float, ...]
    friction_drift: tuple[float, ...]
    friction_drift_time: float
    payload_mass: float
    payload_com: tuple[float, ...]
    axis_misalignment_deg: tuple[float, ...]
    motor_misalignment_deg: tuple[float, ...]
    sign_epsilon: float
    torque_noise: tuple[float, ...]
    torque_bias: tuple[float, ...]
    force_noise: float
    force_bias: tuple[float, ...]
    position_noise: tuple[float, ...]
    position_bias: tuple[float, ...]
    velocity_noise: tuple[float, ...]
    velocity_bias: tuple[float, ...]


class SceneSection(Section):
    """[scene]"""

    contact: str
    plane_point: tuple[float, ...]
    plane_normal: tuple[float, ...]
    friction: float
    tool_radius: float
    time_constant: float


class SimulationSection(Section):
    """[simulation]"""

    duration: float
    initial_position: tuple[float, ...]
    substeps: int
    seed: int


class BusSection(Section):
    """[bus]"""

    kind: str
    bitrate: float
    latency_s: float
    jitter_s: float
    loss: float
    drift_ppm: float
    timeout_s: float


class Sections:
    """The optional sections of a Chain by name, typed: chain.controller, chain.plant, ..."""

    sections: dict[str, Section]

    @property
    def model(self) -> ModelSection:
        return cast(ModelSection, self.sections["model"])

    @property
    def controller(self) -> ControllerSection:
        return cast(ControllerSection, self.sections["controller"])

    @property
    def intention(self) -> IntentionSection:
        return cast(IntentionSection, self.sections["intention"])

    @property
    def human(self) -> HumanSection:
        return cast(HumanSection, self.sections["human"])

    @property
    def plant(self) -> PlantSection:
        return cast(PlantSection, self.sections["plant"])

    @property
    def scene(self) -> SceneSection:
        return cast(SceneSection, self.sections["scene"])

    @property
    def simulation(self) -> SimulationSection:
        return cast(SimulationSection, self.sections["simulation"])

    @property
    def bus(self) -> BusSection:
        return cast(BusSection, self.sections["bus"])
