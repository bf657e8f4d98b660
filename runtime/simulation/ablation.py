"""The ablation study: the same scenario with each part of the controller switched off, the plant
stressed, or the interaction paths of MODEL.md 9 changed (README table; `benchmarks/ablation.py`
prints it)."""

from __future__ import annotations

from mrmgen.config import as_chain, with_overrides
from mrmgen.runtime.protocol import Controller
from mrmgen.runtime.simulation.simulate import simulate

#: "plant perturbations raised": every [plant] error several times its default.
RAISED_PLANT = {
    "viscous_error": 1.0,
    "coulomb_error": 1.0,
    "static_error": -0.6,
    "stribeck_error": 1.0,
    "rotor_inertia_error": 0.3,
    "ripple_amplitude": 0.008,
    "axis_misalignment_deg": 5.0,
    "motor_misalignment_deg": 10.0,
}

ABLATION_COLUMNS = [
    ("intention_error_ratio", "intention err / motion", "{:.3f}"),
    ("rms_intention_error_m", "intention err (m)", "{:.4f}"),
    ("force_ratio_end", "force end / frozen", "{:.3f}"),
    ("rms_force_start_n", "force start (N)", "{:.3f}"),
    ("rms_force_end_n", "force end (N)", "{:.3f}"),
    ("max_abs_torque_nm", "max abs tau (N m)", "{:.3f}"),
    ("torque_saturation_fraction", "time at torque limit", "{:.3f}"),
    ("rms_joint_error_rad", "joint err (rad)", "{:.4f}"),
    ("rms_impedance_error_z", "rms z (rad/s)", "{:.4f}"),
    ("rms_kinematic_model_error_m", "kinematic model err (m)", "{:.4f}"),
    ("status_errors", "status errors", "{}"),
]


#: MODEL.md 9: both paths "motor" is the paper's idealisation; the "motor" law on the default
#: "link" plant (the physical robot) is the hazard the tool warns of.
MOTOR_PATHS = {"controller": {"interaction_path": "motor"}, "plant": {"interaction_path": "motor"}}
MOTOR_LAW_ON_LINK_PLANT = {"controller": {"interaction_path": "motor"}, "plant": {"interaction_path": "link"}}


def ablation_variants() -> list[tuple[str, dict]]:
    return [
        ("full controller", {}),
        ("paper's idealisation (both paths motor)", {"overrides": MOTOR_PATHS}),
        ("motor law on the link plant (mismatch)", {"overrides": MOTOR_LAW_ON_LINK_PLANT}),
        ("adaptation off (W2 frozen)", {"adaptation": False}),
        ("intention off (holds its start)", {"intention": False}),
        ("plant perturbations raised", {"overrides": {"plant": RAISED_PLANT}}),
        ("raised, adaptation off", {"adaptation": False, "overrides": {"plant": RAISED_PLANT}}),
        (
            "nominal plant (no perturbation)",
            {
                "overrides": {
                    "plant": {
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
                }
            },
        ),
    ]


def ablation(
    config,
    *,
    controller: str = "c",
    duration: float | None = None,
    seed: int | None = None,
    overrides: dict | None = None,
    progress: bool = False,
) -> tuple[list[tuple[str, dict]], str]:
    """The same scenario with each part switched off or stressed: (rows, markdown table).
    `overrides` apply to every variant (merged under the variant's own)."""
    chain, rows, built = as_chain(config), [], {}
    for label, kw in ablation_variants():
        kw = dict(kw)
        merged = {sec: dict(vals) for sec, vals in (overrides or {}).items()}
        for sec, vals in kw.pop("overrides", {}).items():
            merged.setdefault(sec, {}).update(vals)
        ctrl: str | Controller = controller
        if controller == "c":
            # one build per generated configuration: the variants differ in switches and in the
            # simulation-only sections, which the generated code does not depend on
            variant = with_overrides(chain, merged)
            key = variant.config_hash()
            if key not in built:
                from mrmgen.runtime.ccontroller import build_c_controller

                built[key] = build_c_controller(variant, variant.simulation.initial_position)
            ctrl = built[key]
        rows.append(
            (
                label,
                simulate(
                    chain,
                    None,
                    controller=ctrl,
                    duration=duration,
                    seed=seed,
                    progress=progress,
                    figures=False,
                    overrides=merged,
                    **kw,
                ),
            )
        )
    return rows, ablation_table(rows)


def ablation_table(rows) -> str:
    head = "| variant | " + " | ".join(c[1] for c in ABLATION_COLUMNS) + " | accepted |"
    lines = [head, "|" + " --- |" * (len(ABLATION_COLUMNS) + 2)]
    for label, m in rows:
        cells = [fmt.format(m[key]) for key, _, fmt in ABLATION_COLUMNS]
        lines.append(f"| {label} | " + " | ".join(cells) + f" | {'yes' if m['acceptance']['passed'] else 'no'} |")
    return "\n".join(lines)
