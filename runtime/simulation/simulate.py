"""Closed-loop simulation (docs/explanation/model.md, sections 7-8): plant + simulated human + the
controller in the loop.

One controller period k (T_s = controller.sample_period):
  1. the plant's sensors at t_k: q, qd, tau_c (torque sensor), f (force sensor, the human's force);
  2. the controller (Python reference or compiled generated C) -> tau_k, status;
  3. the plant advances to t_{k+1} with tau_k held (zero-order hold), `substeps` RK4 steps.
The controller never sees the human's intended point x_Hd(t); it is logged for the metrics only.

`simulate(...)` runs, computes the metrics (the keys of docs/verdicts.md and more), writes metrics.json and
the figures; `run(...)` returns the logged trajectory. Metrics are in `metrics.py`, the ablation
study in `ablation.py`.
"""

from __future__ import annotations

import math
import threading
import time
from collections.abc import Callable
from concurrent.futures import ThreadPoolExecutor
from dataclasses import dataclass, field
from pathlib import Path
from typing import TYPE_CHECKING

import numpy as np

from mrmgen.config import Chain, as_chain, with_overrides
from mrmgen.errors import SimulationInputError
from mrmgen.runtime.design_cache import designed
from mrmgen.runtime.progress import progress_bar
from mrmgen.runtime.protocol import Controller
from mrmgen.runtime.simulation.compiled_plant import CompiledPlant, kernel_library
from mrmgen.runtime.simulation.metrics import metrics, warm_up
from mrmgen.runtime.simulation.outdir import owned, publish, strict_json
from mrmgen.runtime.simulation.sensors import sensor_errors
from mrmgen.runtime.simulation.start import hold_at_rest
from mrmgen.runtime.simulation.stiffness import run_substeps, substeps_needed
from mrmgen.runtime.switches import switches_off
from mrmgen.soundness import simulation_steps_problem
from mrmgen.status import PARTS

if TYPE_CHECKING:
    from mrmgen.runtime.simulation.mujoco_plant import MujocoPlant
    from mrmgen.runtime.simulation.plant import Plant

PLANTS = ("compiled", "reference")  # compiled_plant.CompiledPlant, plant.Plant (Pinocchio from Python)

# ----------------------------------------------------------------------------- trajectory


@dataclass
class Trajectory:
    """Everything logged at the sample instants t_k = k T_s, k = 0..N-1 (the command tau[k] is
    the one held over [t_k, t_k+1)). Vectors are rows."""

    chain: Chain
    controller: str
    t: np.ndarray
    q: np.ndarray
    qd: np.ndarray
    q_d: np.ndarray  # the controller's target after step k
    q_h: np.ndarray  # the human's intended joint motion (never seen by the robot)
    tau: np.ndarray
    tau_c: np.ndarray
    force: np.ndarray  # the human's force at the tool (what the force sensor reads)
    x: np.ndarray  # the tool point (true)
    x_hd: np.ndarray  # the human's intended point x_Hd(t)
    x_hat: np.ndarray  # the controller's estimate of it
    status: np.ndarray
    z: np.ndarray | None  # z = ed + g e + tau_jfl of the controller (eq. 30), when readable
    w_t: np.ndarray  # times of the weight snapshots
    w2: np.ndarray  # (snapshots, n, 25) or empty when the controller has no accessor
    x0: np.ndarray  # the true tool point at t = 0
    settings: dict = field(default_factory=dict)
    timing: dict = field(default_factory=dict)
    contact: np.ndarray | None = None  # with a [scene] plane: its force on the tool tip (base frame, N)


def make_controller(
    chain: Chain, q0, kind: str, *, precision="double", work_dir=None, target=None, **switches: bool
) -> Controller:
    """A `kind` controller ("python", "c", "target") of `chain` at rest at `q0`, with `switches`
    (runtime.switches: adaptation, intention, fuzzy, idc, jtf; each on unless given False)."""
    ctrl: Controller
    if kind == "python":
        from mrmgen.runtime.controller import ReferenceController

        ctrl = ReferenceController(chain, q0)
    elif kind == "c" and work_dir is None:  # compiled once per generated source text
        from mrmgen.runtime.ccontroller import cached_c_controller

        ctrl = cached_c_controller(chain, q0, precision=precision)
    elif kind == "c":
        from mrmgen.runtime.ccontroller import build_c_controller

        ctrl = build_c_controller(chain, q0, work_dir=work_dir, precision=precision)
    elif kind == "target":  # processor in the loop (docs/targets.md)
        from mrmgen.runtime.pil import TargetController
        from mrmgen.targets import DEFAULT_TARGET

        ctrl = TargetController(chain, q0, target or DEFAULT_TARGET, precision, work_dir=work_dir)
    else:
        raise SimulationInputError(f"controller must be python, c or target, got {kind!r}")
    ctrl.set_switches(**switches)
    return ctrl


def run(
    config,
    *,
    controller: str | Controller = "python",
    duration: float | None = None,
    seed: int | None = None,
    progress: bool = False,
    adaptation: bool = True,
    intention: bool = True,
    without: tuple[str, ...] = (),
    overrides: dict | None = None,
    substeps: int | None = None,
    plant_backend: str = "auto",
    precision: str = "double",
    work_dir=None,
    weight_every: int = 10,
    profile: bool = False,
    plant: str = "compiled",
    target: str | None = None,
) -> Trajectory:
    """The closed loop of docs/explanation/model.md, section 7 for `duration` seconds; returns the logged Trajectory.
    `plant`: "compiled" (compiled_plant.py, the plant's own recursions; with a double-precision C
    controller the whole loop runs in one compiled call) or "reference" (Pinocchio from Python per
    RK4 stage). `without`: the parts of the law switched off (mrmgen.status.PARTS;
    `adaptation=False` and `intention=False` are the same as naming them)."""
    off = set(without) | {p for p, on in (("adaptation", adaptation), ("intention", intention)) if not on}
    switches = switches_off(sorted(off))
    chain = designed(with_overrides(as_chain(config), overrides))  # its gains (mrmgen.design; cached)
    sim = chain.simulation
    duration = float(sim.duration if duration is None else duration)
    seed = int(sim.seed if seed is None else seed)
    ts = float(chain.controller.sample_period)
    N = _periods(duration, ts, chain.n)
    q0 = np.array(sim.initial_position, float)
    if plant not in PLANTS:
        raise SimulationInputError(f"plant must be one of {', '.join(PLANTS)}, got {plant!r}")
    engine = chain.plant.engine  # docs/mujoco.md
    if engine == "mujoco" and plant != "compiled":
        raise SimulationInputError(f'plant {plant!r} is one of mrmgen\'s own; plant.engine is "mujoco"')
    if engine != "mujoco" and chain.scene.contact != "none":
        raise SimulationInputError(
            f'{chain.source}: scene.contact = "{chain.scene.contact}" needs plant.engine = "mujoco" '
            "(mrmgen's own plant has no contact)"
        )
    compiled = plant == "compiled" and engine == "mrmgen"
    shown = None if progress else False  # on a terminal only
    needed = substeps_needed(chain)  # RK4 steps per period the plant's fastest mode asks for
    if substeps is None:
        substeps = run_substeps(chain)
    if chain.controller.layout == "modules":  # the module firmware over the bus (bus_loop.py)
        from mrmgen.runtime.simulation.bus_loop import modules_loop

        pl = _plant(chain, q0, seed, substeps, engine, compiled, plant_backend)
        noise = sensor_errors(chain.plant, chain.n, seed, N)  # added to what the controller reads
        log, timing, bus = modules_loop(
            chain, controller, pl, q0, N, noise, weight_every, shown, seed, precision, {p: p not in off for p in PARTS},
            target=target, work_dir=work_dir,
        )  # fmt: skip
        t = np.arange(N) * ts
        kind = "target" if "target" in timing else "c"  # each node on its own emulated processor, or the host
        settings = _settings(pl, t, N * ts, seed, sorted(off), kind, q0, plant) | {"bus": bus, "engine": engine}
        settings["substeps_needed"] = needed
        return Trajectory(
            chain=chain, controller=kind, t=t, q_h=pl.human.intended_joints(t), w_t=t[::weight_every],
            settings=settings, timing=timing, **log,
        )  # fmt: skip
    if isinstance(controller, str):
        with ThreadPoolExecutor(1) as pool:  # a first run compiles the plant's kernel beside the controller
            kernel = pool.submit(kernel_library, chain.n) if compiled else None
            ctrl = make_controller(
                chain, q0, controller, precision=precision, work_dir=work_dir, target=target, **switches
            )
            if kernel is not None:
                kernel.result()
    else:  # a ready controller object (e.g. a CController on a built library)
        ctrl = controller
        ctrl.reset(q0)
        ctrl.set_switches(**{p: p not in off for p in PARTS})
    pl = _plant(chain, q0, seed, substeps, engine, compiled, plant_backend)
    noise = sensor_errors(chain.plant, chain.n, seed, N)  # added to what the controller reads
    if isinstance(pl, CompiledPlant) and not profile and getattr(ctrl, "dtype", None) == np.float64:
        log, timing = _compiled_loop(pl, ctrl, N, noise, weight_every, shown)
    else:
        log, timing = _stepped_loop(pl, ctrl, N, noise, weight_every, shown, profile)
        if hasattr(ctrl, "cost_summary"):  # a controller on a target: its measured cost per step
            timing["target"] = ctrl.cost_summary()
            if isinstance(controller, str):  # made here: stop its emulator
                getattr(ctrl, "close")()  # noqa: B009 (beyond the Controller protocol)
    t = np.arange(N) * ts
    settings = _settings(pl, t, N * ts, seed, sorted(off), ctrl.kind, q0, plant)
    unstable = _predicted_unstable(chain)
    if unstable is not None:  # gains run although predicted unstable (--allow-unstable): the verdict says so
        settings["predicted_unstable"] = unstable
    settings["engine"] = engine
    settings["substeps_needed"] = needed
    return Trajectory(
        chain=chain,
        controller=ctrl.kind,
        t=t,
        q_h=pl.human.intended_joints(t),
        w_t=t[::weight_every][: len(log["w2"])],
        settings=settings,
        timing=timing,
        **log,
    )


def _plant(
    chain: Chain, q0, seed: int, substeps, engine: str, compiled: bool, backend: str
) -> Plant | CompiledPlant | MujocoPlant:
    """The true plant the loop integrates: MuJoCo's, the compiled one, or the reference."""
    pl: Plant | CompiledPlant | MujocoPlant
    if engine == "mujoco":
        from mrmgen.runtime.simulation.mujoco_plant import MujocoPlant

        pl = MujocoPlant(chain, q0, seed=seed, substeps=substeps)
    elif compiled:
        pl = CompiledPlant(chain, q0, seed=seed, substeps=substeps)
    else:
        from mrmgen.runtime.simulation.plant import Plant  # Pinocchio from Python: imported for it only

        pl = Plant(chain, q0, seed=seed, substeps=substeps, backend=backend)
    hold_at_rest(pl)  # the arm held at rest until the first command (start.py)
    return pl


def _periods(duration: float, ts: float, n: int) -> int:
    """The number N of controller periods in `duration`, at least 5."""
    too_long = simulation_steps_problem(duration, ts, n)  # before the step count: 1e308 / ts overflows
    if too_long:
        raise SimulationInputError(f"duration: {too_long}")
    N = int(round(duration / ts))
    if not (math.isfinite(duration) and N >= 5):
        raise SimulationInputError(f"duration must be at least 5 sample periods ({5 * ts:g} s), got {duration}")
    return N


def _compiled_loop(pl: CompiledPlant, ctrl: Controller, N: int, noise, weight_every: int, shown):
    """The controller (double-precision C) and the plant in one compiled call: the Trajectory's
    logged arrays, and the wall time."""
    bar = progress_bar(N, f"simulate {pl.chain.name} ({ctrl.kind}, compiled loop)", shown, unit="period")
    warm = threading.Thread(target=warm_up, name="mrmgen-warm-up", daemon=True)
    warm.start()
    t_start = time.perf_counter()
    on_chunk = (lambda k: bar.update(k - bar.n)) if not bar.disable else None  # noqa: E731
    log = pl.loop(ctrl, N, noise, weight_every, on_chunk)
    wall = time.perf_counter() - t_start
    warm.join()
    bar.update(N - bar.n)
    bar.close()
    keys = ("q", "qd", "q_d", "tau", "tau_c", "force", "x", "x_hd", "x_hat", "w2")
    out = {k: log[k] for k in keys}
    out.update(status=log["status"].astype(int), z=log["z"] if log["has_z"] else None, x0=log["x"][0].copy())
    return out, {"loop_s": wall}


def _stepped_loop(pl, ctrl: Controller, N: int, noise, weight_every: int, shown, profile: bool):
    """One controller period at a time from Python (steps 1-3 of the module docstring): the
    Trajectory's logged arrays, and the wall time (with `profile`, per part of a period)."""
    n, ts = pl.n, pl.ts
    Q, QD, QDES, TAU, TC = (np.zeros((N, n)) for _ in range(5))
    F, X, XHD, XHAT = (np.zeros((N, 3)) for _ in range(4))
    ST = np.zeros(N, dtype=int)
    has_z = getattr(ctrl, "z", None) is not None
    ZS = np.zeros((N, n))
    wn = (N + weight_every - 1) // weight_every
    has_w2 = getattr(ctrl, "W2", None) is not None
    W2 = np.zeros((wn, n, 25)) if has_w2 else np.zeros((0, n, 25))
    from mrmgen.runtime.simulation.plant_layout import sense_layout

    bar = progress_bar(N, f"simulate {pl.chain.name} ({ctrl.kind})", shown, unit="period")
    out = pl.sense(0.0)
    lay = sense_layout(n)
    sl_tc, sl_f, sl_x, sl_xhd = lay["tau_c"], lay["f"], lay["x"], lay["x_hd"]
    x0 = out[sl_x].copy()
    y, step, desired, sense, advance = pl.y, ctrl.step, ctrl.desired, pl.sense, pl.advance
    contact = getattr(pl, "contact_force", None) if getattr(pl, "plane", None) is not None else None
    CF = np.zeros((N, 3)) if contact is not None else None  # the plane's force on the tool (MuJoCo)
    contact = contact or (lambda: None)
    tick = time.perf_counter
    tm = dict.fromkeys(("sense", "controller", "advance", "bookkeeping"), 0.0)
    t_start = tick()
    noisy = bool(np.any(noise))
    for k in range(N):
        t0 = tick() if profile else 0.0
        out = sense(k * ts)
        t1 = tick() if profile else 0.0
        if noisy:  # what the controller reads: q, qd, tau_c, f plus sensors.sensor_errors
            e = noise[k]
            tau, st = step(y[:n] + e[:n], y[n:] + e[n : 2 * n], out[sl_tc] + e[2 * n : 3 * n], out[sl_f] + e[3 * n :])
        else:
            tau, st = step(y[:n], y[n:], out[sl_tc], out[sl_f])
        q_des, x_hat = desired()
        t2 = tick() if profile else 0.0
        Q[k], QD[k], TC[k], F[k], X[k], XHD[k] = y[:n], y[n:], out[sl_tc], out[sl_f], out[sl_x], out[sl_xhd]
        TAU[k], ST[k], QDES[k], XHAT[k] = tau, st, q_des, x_hat
        if has_z:
            ZS[k] = getattr(ctrl, "z")  # noqa: B009 (optional, beyond the Controller protocol)
        if CF is not None:
            CF[k] = contact()
        if has_w2 and k % weight_every == 0:
            W2[k // weight_every] = getattr(ctrl, "W2")  # noqa: B009
        bar.update()
        t3 = tick() if profile else 0.0
        advance(tau)
        if profile:
            t4 = tick()
            tm["sense"] += t1 - t0
            tm["controller"] += t2 - t1
            tm["bookkeeping"] += t3 - t2
            tm["advance"] += t4 - t3
    wall = tick() - t_start
    bar.close()
    log = {
        "q": Q, "qd": QD, "q_d": QDES, "tau": TAU, "tau_c": TC, "force": F, "x": X, "x_hd": XHD, "x_hat": XHAT,
        "status": ST, "z": ZS if has_z else None, "w2": W2, "x0": x0,
    }  # fmt: skip
    if CF is not None:
        log["contact"] = CF
    return log, {"loop_s": wall, **({f"{k}_s": v for k, v in tm.items()} if profile else {})}


def _predicted_unstable(chain: Chain) -> dict | None:
    """The prediction of the design the designed `chain` came from, where it calls the gains
    unstable, with the keys its refusal names as the fix; None otherwise."""
    from mrmgen.design import ControllerDesign

    d = chain.design
    if not isinstance(d, ControllerDesign) or d.stable or not d.feasible:
        return None
    p = d.prediction
    return {
        "spectral_radius": p.spectral_radius,
        "worst_posture_rad": list(p.worst_posture),
        "largest_stable_sample_period_s": p.largest_stable_sample_period_s,
        "keys": d.fix_keys(),
    }


def _settings(plant, t, duration, seed, without, kind, q0, plant_kind) -> dict:
    return {
        "intended_path_min_singular_value_m": _path_conditioning(plant, t),
        "controller_interaction_path": plant.chain.controller.interaction_path,  # docs/explanation/model.md, section 9
        "plant_interaction_path": plant.interaction_path,
        "duration_s": duration,
        "sample_period_s": float(plant.ts),
        "substeps": plant.substeps,
        "rk4_step_s": plant.h,
        "seed": seed,
        "adaptation": "adaptation" not in without,
        "intention": "intention" not in without,
        "without": list(without),  # the parts of the law switched off (--without)
        "controller": kind,
        "controller_layout": plant.chain.controller.layout,  # "modules": the bus in "bus" (docs/bus.md)
        "initial_position_rad": q0.tolist(),
        "plant": plant_kind,
    }


def _path_conditioning(plant, t) -> float:
    """Smallest singular value of the true J (3 x n) along the human's intended path: how far the
    scenario stays from a singularity (m/rad)."""
    qh = plant.human.intended_joints(t[:: max(1, len(t) // 300)])
    return float(np.min(np.linalg.svd(plant.ref.jacobian_many(qh), compute_uv=False)[:, -1]))


# ----------------------------------------------------------------------------- entry point


def simulate(
    chain,
    out_dir=None,
    *,
    controller: str | Controller = "python",
    duration: float | None = None,
    seed: int | None = None,
    progress: bool = True,
    adaptation: bool = True,
    intention: bool = True,
    without: tuple[str, ...] = (),
    overrides: dict | None = None,
    figures: bool = True,
    precision: str = "double",
    work_dir=None,
    plant: str = "compiled",
    target: str | None = None,
    on_metrics: Callable[[dict], None] | None = None,
    log: bool = False,
) -> dict:
    """Run the closed loop of `chain` (a Chain or a configuration path) and return the metrics;
    with `out_dir`, write `metrics.json` and the PNG figures there (outdir.py: the folder is
    checked and locked first), and with `log` also `log.parquet`, the readings and commands as
    `mrmgen identify` reads them. `on_metrics(m)` is called as soon as the metrics are known,
    before the figures are drawn (the command line prints the verdict there); the files are then
    swapped in together, so the folder holds either the earlier run's files or all of this run's:
    an interrupted drawing loses nothing of the earlier run."""
    out = None if out_dir is None else Path(out_dir)
    with owned(out) as old:
        tr = run(
            chain,
            controller=controller,
            duration=duration,
            seed=seed,
            progress=progress,
            adaptation=adaptation,
            intention=intention,
            without=without,
            overrides=overrides,
            precision=precision,
            work_dir=work_dir,
            plant=plant,
            target=target,
        )
        m = metrics(tr)
        if "target" in tr.timing:
            m["target"] = tr.timing["target"]
        if tr.contact is not None:  # a [scene] plane (docs/mujoco.md)
            from mrmgen.runtime.simulation.contact import contact_metrics

            m.update(contact_metrics(tr))
        if out is None:
            if on_metrics is not None:
                on_metrics(m)
            return m
        if figures:
            from mrmgen.runtime.simulation.figure_cache import figure_names

            m["figures"] = figure_names(tr) + (["fig_contact.png"] if tr.contact is not None else [])
        if on_metrics is not None:
            on_metrics(m)
        drawn: dict[str, bytes] = {}
        if figures:
            from mrmgen.runtime.simulation.figure_cache import figure_files

            drawn = figure_files(tr, m)
            if tr.contact is not None:
                from mrmgen.runtime.simulation.contact import contact_png

                drawn["fig_contact.png"] = contact_png(tr)
            assert list(drawn) == m["figures"], (list(drawn), m["figures"])
        if log:
            from mrmgen.runtime.identification.log import experiment_log, log_bytes

            drawn["log.parquet"] = log_bytes(experiment_log(tr))
        publish(out, {"metrics.json": strict_json(m), **drawn}, old)
    return m
