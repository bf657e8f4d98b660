"""Speed of the closed-loop simulation (target: 30 s of the two-joint experiment with the
C controller in the loop in under 10 s) and where the time goes.

For each controller (compiled generated C, Python reference): the seconds to build it
(generate + compile, C only), to run the loop (plain, then instrumented per phase: plant sensors,
controller, logging, plant advance), and to write the metrics and figures. The plant advance is
split further by timing its two parts alone: the C kernel's RK4 stages and Pinocchio's crba +
nonLinearEffects called from Python once per stage.

Then the compiled plant (runtime/simulation/compiled_plant.py) against that reference plant in
the same run, loop only, with the same compiled controller (targets: the two-joint 30 s loop at
least 10x faster; a 7-joint arm's 30 s loop under 2 s; figures timed apart, made only by simulate).

`--stages` times what `mrmgen simulate` does, stage by stage, in one process (target: 30 s of
the two-joint experiment under 1 s in all, interpreter start-up and imports apart): the
controller's build through the content-addressed cache (a first run compiles, a rerun loads),
the plant's set-up and the loop, the metrics, and the figures.

`--command` times the command itself, `mrmgen simulate CONFIG -o DIR --quiet` in a new process,
interpreter start-up and imports included, to the verdict line and to the exit, in three cases:
a first run on an empty cache (derive, generate, compile, draw), a rerun (everything read back
from the cache), and a new trajectory (`--seed`: the controller and the plant from the cache,
the figures drawn); and, apart, what loading the configuration costs in a new process.

`--figures` times the twelve figures of one run: importing the plotting module (matplotlib) in a
new process, each figure's CPU time in this process (best of `--repeats`), and the whole set,
import included, drawn in one new process and split over two forked ones.

`--first-compile` times, in a new process with an empty cache, what a first run of
`random_chain(7, 0)` builds before its loop: the controller (derived, generated, compiled) with
the plant's kernel compiled beside it in a second thread, as `simulate` does, and each alone.

`--mujoco` runs the 7-joint arm (`random_chain(7, 0)`) for `--duration` seconds three ways, in
alternating rounds: the compiled closed loop (`simulate`'s, generated C controller and compiled
plant), and MuJoCo's RK4 at the same step (T_s / substeps) on the same true chain written as MJCF
(armature I_m beta^2 and viscous friction beta^2 f_b on the joints), once from Python with a PD
law each period (`mj_step(m, d, substeps)`) and once all in C (`rollout`, the torques given in
advance). The script first checks that MuJoCo's M (less the armature) and bias forces are the
plant's. MuJoCo is optional: without it the option says so and exits 0.

    python benchmarks/bench_simulate.py [--config examples/paper_2dof.toml] [--duration 30]
                                        [--python-duration 30] [--skip-python] [--plants-only]
                                        [--stages [--repeats 3]] [--command [--repeats 3]]
                                        [--figures [--repeats 3]] [--mujoco [--repeats 3]]
                                        [--first-compile [--repeats 3]]
"""

from __future__ import annotations

import argparse
import tempfile
import time
from pathlib import Path

import pinocchio as pin

from mrmgen.config import load, with_overrides
from mrmgen.runtime.ccontroller import CController, build_c_controller
from mrmgen.runtime.simulation.metrics import metrics
from mrmgen.runtime.simulation.plant import Plant
from mrmgen.runtime.simulation.plots import write_figures
from mrmgen.runtime.simulation.simulate import run

ROOT = Path(__file__).resolve().parents[1]


def advance_split(chain, periods: int = 3000) -> dict:
    """Seconds per period of the kernel stages alone and of the Pinocchio calls alone."""
    plant = Plant(chain)
    stages = 4 * plant.substeps
    s, stage = plant._sref, plant._stage_c
    plant.sense(0.0)
    t0 = time.perf_counter()
    for _ in range(periods):
        plant._s.stage = 0
        plant.ys[:] = plant.y
        for _ in range(stages):
            stage(s)
    t_kernel = (time.perf_counter() - t0) / periods
    model, data = plant.pc.model, plant.pc.data
    qs, qds, M, nle = plant.ys[: chain.n], plant.ys[chain.n :], plant.M, plant.nle
    t0 = time.perf_counter()
    for _ in range(periods * stages):
        M[...] = pin.crba(model, data, qs)
        nle[...] = pin.nonLinearEffects(model, data, qs, qds)
    t_pin = (time.perf_counter() - t0) / periods
    return {"kernel": t_kernel, "pinocchio": t_pin, "stages": stages}


def bench(chain, kind: str, duration: float, work: Path) -> dict:
    q0 = chain.simulation.initial_position
    row = {"controller": kind, "duration": duration}
    t0 = time.perf_counter()
    if kind == "c":
        lib = build_c_controller(chain, q0, work_dir=work / "c").lib
        make = lambda: CController(lib, chain, q0)  # noqa: E731
    else:
        make = lambda: "python"  # noqa: E731
    row["build"] = time.perf_counter() - t0
    t0 = time.perf_counter()
    tr = run(chain, controller=make(), duration=duration, plant="reference")
    row["loop"] = time.perf_counter() - t0
    t0 = time.perf_counter()
    m = metrics(tr)
    write_figures(tr, work / f"fig-{kind}")
    row["outputs"] = time.perf_counter() - t0
    prof = run(chain, controller=make(), duration=duration, profile=True, plant="reference").timing
    row.update({f"t_{k}": prof[f"{k}_s"] for k in ("sense", "controller", "bookkeeping", "advance")})
    row["passed"] = m["acceptance"]["passed"]
    return row


def simulate_stages(chain, duration: float, work: Path, repeats: int) -> None:
    """Seconds of each stage of `simulate` with the C controller, `repeats` times in a row."""
    import numpy as np

    from mrmgen.runtime.ccontroller import cached_c_controller

    q0 = np.array(chain.simulation.initial_position, float)
    print(f"\n`mrmgen simulate` of {chain.name}, {duration:g} s, C controller, compiled plant, by stage (s):\n")
    print("| run | controller (cache) | plant set-up + loop | of which loop | metrics | figures (drawn) | total |")
    print("| --- | --- | --- | --- | --- | --- | --- |")
    for k in range(repeats):
        t0 = time.perf_counter()
        ctrl = cached_c_controller(chain, q0)
        t1 = time.perf_counter()
        tr = run(chain, controller=ctrl, duration=duration)
        t2 = time.perf_counter()
        m = metrics(tr)
        t3 = time.perf_counter()
        write_figures(tr, work / f"stages-{k}", m)
        t4 = time.perf_counter()
        print(
            f"| {k + 1} | {t1 - t0:.3f} | {t2 - t1:.3f} | {tr.timing['loop_s']:.3f} | {t3 - t2:.3f} | "
            f"{t4 - t3:.3f} | {t4 - t0:.2f} |"
        )


_LOAD_PROBE = """
import sys, time
t0 = time.perf_counter()
import numpy
t1 = time.perf_counter()
from mrmgen.config import load
t2 = time.perf_counter()
load(sys.argv[1])
t3 = time.perf_counter()
print(t1 - t0, t2 - t1, t3 - t2)
"""


def command_table(config: str, repeats: int) -> None:
    """Wall seconds to the verdict and to the exit, and CPU seconds, of `mrmgen simulate` in a new
    process, `repeats` times per case; and, in new processes too, what loading the configuration
    costs (`from mrmgen.config import load; load(CONFIG)`: its default gains need Pinocchio and
    the gain rule), so that the totals without it can be told."""
    import os
    import resource
    import subprocess
    import sys

    # as an installed package runs: with bytecode (pip compiles it at install; an environment with
    # PYTHONDONTWRITEBYTECODE would compile every module of mrmgen anew in each process)
    scratch = tempfile.TemporaryDirectory()
    base_env = {k: v for k, v in os.environ.items() if k != "PYTHONDONTWRITEBYTECODE"}
    base_env["PYTHONPYCACHEPREFIX"] = str(Path(scratch.name) / "bytecode")

    def timed(cache: Path, out: Path, *extra: str) -> tuple[float, float, float]:
        cmd = [sys.executable, "-m", "mrmgen.cli", "simulate", config, "-o", str(out), "--quiet", *extra]
        before = resource.getrusage(resource.RUSAGE_CHILDREN)
        t0 = time.perf_counter()
        env = {**base_env, "XDG_CACHE_HOME": str(cache)}
        with subprocess.Popen(cmd, stdout=subprocess.PIPE, text=True, env=env) as proc:
            verdict = None
            for line in proc.stdout or ():
                if line.startswith(("accepted", "not accepted", "not judged")):
                    verdict = time.perf_counter() - t0
        wall = time.perf_counter() - t0
        after = resource.getrusage(resource.RUSAGE_CHILDREN)
        cpu = (after.ru_utime - before.ru_utime) + (after.ru_stime - before.ru_stime)
        return verdict if verdict is not None else float("nan"), wall, cpu

    def yardstick() -> float:  # the interpreter and NumPy starting, in the same series
        t0 = time.perf_counter()
        subprocess.run([sys.executable, "-c", "import numpy"], check=True, env=base_env)
        return time.perf_counter() - t0

    timed(Path(scratch.name) / "warm", Path(scratch.name) / "warm-out")  # writes the bytecode, untimed

    rows: dict[str, list[tuple[float, float, float]]] = {"first run, empty cache": [], "rerun": [], "new seed": []}
    loads: list[list[float]] = []
    sticks: list[float] = []
    with tempfile.TemporaryDirectory() as tmp:
        for k in range(repeats):
            cache = Path(tmp) / f"cache{k}"
            sticks.append(yardstick())
            rows["first run, empty cache"].append(timed(cache, Path(tmp) / f"a{k}"))
            rows["rerun"].append(timed(cache, Path(tmp) / f"b{k}"))
            rows["new seed"].append(timed(cache, Path(tmp) / f"c{k}", "--seed", str(1000 + k)))
            probe = [sys.executable, "-c", _LOAD_PROBE, config]
            done = subprocess.run(probe, capture_output=True, text=True, env=base_env)
            loads.append([float(v) for v in done.stdout.split()])
            sticks.append(yardstick())
    stick = [min(a, b) for a, b in zip(sticks[::2], sticks[1::2])]  # before and after each run's cases
    print(f"\n`mrmgen simulate {Path(config).name} -o DIR --quiet`, new process each, load average "
          f"{os.getloadavg()[0]:.2f} (s, each of {repeats} runs: to the verdict / to the exit / CPU; "
          "in brackets the two wall times over the yardstick's):\n")  # fmt: skip
    print("| case | " + " | ".join(f"run {k + 1}" for k in range(repeats)) + " |")
    print("| --- |" + " ---: |" * repeats)
    for case, times in rows.items():
        cells = [f"{v:.2f} / {w:.2f} / {c:.2f} [{v / y:.1f}x / {w / y:.1f}x]" for (v, w, c), y in zip(times, stick)]
        print(f"| {case} | " + " | ".join(cells) + " |")
    print("| yardstick: `python -c 'import numpy'` | " + " | ".join(f"{y:.3f}" for y in stick) + " |")
    print("\nIn a new process (s, each run: start-up and NumPy / `import mrmgen.config` / `load(CONFIG)`):\n")
    print("| " + " | ".join(f"run {k + 1}" for k in range(repeats)) + " |")
    print("|" + " ---: |" * repeats)
    print("| " + " | ".join(f"{a:.2f} / {b:.2f} / {c:.2f}" for a, b, c in loads) + " |")
    scratch.cleanup()


_SPLIT_DRAW = """
import os, pickle, sys, time
tr, m = pickle.loads(open(sys.argv[1], "rb").read())
parts, out = int(sys.argv[2]), sys.argv[3]
t0 = time.perf_counter()
rank = 0
for k in range(1, parts):
    if os.fork() == 0:
        rank = k
        break
from mrmgen.runtime.simulation import plots
t_import = time.perf_counter() - t0
save, count = plots._save, iter(range(100))
def share(fig, out, name, written):  # every figure is built, each process saves its share
    if next(count) % parts == rank:
        save(fig, out, name, written)
plots._save = share
plots.write_figures(tr, f"{out}/{rank}", m)
if rank:
    os._exit(0)
for _ in range(parts - 1):
    os.wait()
print(t_import, time.perf_counter() - t0)
"""


def figures_table(chain, duration: float, repeats: int) -> None:
    """Seconds of the figures of one run: the plotting module's import, each figure, the set."""
    import os
    import pickle
    import subprocess
    import sys

    from mrmgen.runtime.ccontroller import cached_c_controller
    from mrmgen.runtime.simulation import plots

    tr = run(chain, controller=cached_c_controller(chain, chain.simulation.initial_position), duration=duration)
    m = metrics(tr)
    cpu: dict[str, float] = {}
    with tempfile.TemporaryDirectory() as tmp:
        real = plots._save
        for k in range(repeats):
            last = [time.process_time()]

            def timed(fig, out, name, written, last=last):
                real(fig, out, name, written)
                now = time.process_time()
                cpu[name] = min(cpu.get(name, float("inf")), now - last[0])  # built and saved
                last[0] = now

            plots._save = timed
            try:
                write_figures(tr, Path(tmp) / f"cpu{k}", m)
            finally:
                plots._save = real
        data = Path(tmp) / "run.pickle"
        data.write_bytes(pickle.dumps((tr, m)))
        split: dict[int, list[tuple[float, float]]] = {1: [], 2: []}
        for k in range(repeats):
            for parts in split:
                out = Path(tmp) / f"split{parts}-{k}"
                cmd = [sys.executable, "-c", _SPLIT_DRAW, str(data), str(parts), str(out)]
                done = subprocess.run(cmd, check=True, capture_output=True, text=True).stdout.split()
                split[parts].append((float(done[0]), float(done[1])))
    print(f"\nFigures of {chain.name}, {duration:g} s, load average {os.getloadavg()[0]:.2f}\n")
    print(f"| figure | CPU s (best of {repeats}) |")
    print("| --- | ---: |")
    for name, t in cpu.items():
        print(f"| {name} | {t:.3f} |")
    print(f"| all {len(cpu)} | {sum(cpu.values()):.3f} |")
    print("\nThe set in a new process, import included (wall s: import / import + figures):\n")
    print("| processes | " + " | ".join(f"run {k + 1}" for k in range(repeats)) + " |")
    print("| --- |" + " ---: |" * repeats)
    for parts, times in split.items():
        print(f"| {parts} | " + " | ".join(f"{a:.2f} / {b:.2f}" for a, b in times) + " |")


def plant_loops(chain, duration: float, work: Path, repeats: int = 2) -> dict:
    """Loop seconds (best of `repeats`) of the reference and the compiled plant with one compiled
    controller, and of the figures; the plant's interaction path is the controller's."""
    q0 = chain.simulation.initial_position
    lib = build_c_controller(chain, q0, work_dir=work / f"c{chain.n}").lib
    row: dict = {"n": chain.n, "duration": duration}
    for plant in ("reference", "compiled"):
        best, tr = float("inf"), None
        for _ in range(repeats):
            tr = run(chain, controller=CController(lib, chain, q0), duration=duration, plant=plant)
            best = min(best, tr.timing["loop_s"])
        row[plant] = best
        row[f"{plant}_passed"] = metrics(tr)["acceptance"]["passed"]
    t0 = time.perf_counter()
    write_figures(tr, work / f"fig-plant-{chain.n}")
    row["figures"] = time.perf_counter() - t0
    return row


def plants_table(chain, duration: float, work: Path, path: str | None = None) -> None:
    """`path`: the plant's interaction path (default: the controller's own, as it should be)."""
    from mrmgen.runtime.testdata.chains import random_chain

    seven = random_chain(7, 0)
    rows = [
        plant_loops(
            with_overrides(c, {"plant": {"interaction_path": path or c.controller.interaction_path}}), duration, work
        )
        for c in (chain, seven)
    ]
    print(f"\nCompiled plant against the reference plant, {duration:g} s, C controller, loop only (best of 2):\n")
    print("| joints | reference loop (s) | compiled loop (s) | speed-up | figures (s) | accepted (ref / compiled) |")
    print("| --- | --- | --- | --- | --- | --- |")
    for r in rows:
        print(
            f"| {r['n']} | {r['reference']:.2f} | {r['compiled']:.3f} | {r['reference'] / r['compiled']:.1f}x | "
            f"{r['figures']:.2f} | {r['reference_passed']} / {r['compiled_passed']} |"
        )
    two, sev = rows
    ratio = two["reference"] / two["compiled"]
    print(
        f"\ntwo joints: {ratio:.1f}x ({'meets' if ratio >= 10 else 'MISSES'} the 10x target); seven joints: "
        f"{sev['compiled']:.2f} s ({'meets' if sev['compiled'] < 2.0 else 'MISSES'} the 2 s target)"
    )


_FIRST_COMPILE = """
import sys, time
from concurrent.futures import ThreadPoolExecutor
from mrmgen.runtime.ccontroller import cached_c_controller, controller_source
from mrmgen.runtime.simulation.compiled_plant import kernel_library
from mrmgen.runtime.testdata.chains import random_chain
chain = random_chain(7, 0)
q0 = chain.simulation.initial_position
if sys.argv[1] == "both":
    t0 = time.perf_counter()
    with ThreadPoolExecutor(1) as pool:
        kernel = pool.submit(kernel_library, chain.n)
        cached_c_controller(chain, q0)
        kernel.result()
    print(time.perf_counter() - t0)
elif sys.argv[1] == "kernel":
    t0 = time.perf_counter()
    kernel_library(chain.n)
    print(time.perf_counter() - t0)
else:
    t0 = time.perf_counter()
    controller_source(chain)
    t1 = time.perf_counter()
    cached_c_controller(chain, q0)
    print(t1 - t0, time.perf_counter() - t1)
"""


def first_compile_table(repeats: int) -> None:
    """Seconds a first run of the 7-joint arm spends building before its loop, new processes."""
    import os
    import subprocess
    import sys

    rows: dict[str, list[str]] = {"controller and kernel, as simulate builds them": [], "kernel alone": [],
                                  "controller alone: derive + generate / compile": []}  # fmt: skip
    for _ in range(repeats):
        for cells, mode in zip(rows.values(), ("both", "kernel", "controller")):
            with tempfile.TemporaryDirectory() as cache:
                env = {**os.environ, "XDG_CACHE_HOME": cache}
                out = subprocess.run([sys.executable, "-c", _FIRST_COMPILE, mode], env=env, check=True,
                                     capture_output=True, text=True).stdout.split()  # fmt: skip
            cells.append(" / ".join(f"{float(v):.2f}" for v in out))
    print(
        f"\nA first run of random_chain(7, 0), empty cache, new processes, load average {os.getloadavg()[0]:.2f} (s):\n"
    )
    print("| what | " + " | ".join(f"run {k + 1}" for k in range(repeats)) + " |")
    print("| --- |" + " ---: |" * repeats)
    for name, cells in rows.items():
        print(f"| {name} | " + " | ".join(cells) + " |")


def mujoco_xml(true_chain, h: float) -> str:
    """The true chain as MJCF: one body per link in its joint's frame, hinge joints about the true
    axes, the link inertias about their centres of mass, docs/explanation/model.md, section 7's reflected rotor inertia
    as armature and the viscous friction reflected to the link side as damping; RK4 at step h."""
    from mrmgen.runtime.reference import rot_rpy

    def quat(rpy) -> str:
        import numpy as np

        R = rot_rpy(rpy)
        w = np.sqrt(max(1e-16, 1.0 + R[0, 0] + R[1, 1] + R[2, 2])) / 2
        x, y, z = (R[2, 1] - R[1, 2]) / (4 * w), (R[0, 2] - R[2, 0]) / (4 * w), (R[1, 0] - R[0, 1]) / (4 * w)
        return " ".join(repr(float(c)) for c in (w, x, y, z))

    def vec(v) -> str:
        return " ".join(repr(float(x)) for x in v)

    bodies, close = [], []
    for k, j in enumerate(true_chain.joints):
        ixx, iyy, izz, ixy, ixz, iyz = j.link.inertia
        b2 = j.gear_ratio**2
        bodies.append(
            f'<body name="l{k}" pos="{vec(j.origin_xyz)}" quat="{quat(j.origin_rpy)}">'
            f'<joint name="j{k}" type="hinge" axis="{vec(j.axis)}" armature="{j.rotor_inertia * b2!r}" '
            f'damping="{j.friction.viscous * b2!r}"/>'
            f'<inertial pos="{vec(j.link.com)}" mass="{j.link.mass!r}" '
            f'fullinertia="{vec((ixx, iyy, izz, ixy, ixz, iyz))}"/>'
        )
        close.append("</body>")
    motors = "".join(f'<motor joint="j{k}" gear="{j.gear_ratio!r}"/>' for k, j in enumerate(true_chain.joints))
    return (
        f'<mujoco><option timestep="{h!r}" integrator="RK4" gravity="{vec(true_chain.gravity)}"/>'
        f"<worldbody>{''.join(bodies)}{''.join(close)}</worldbody><actuator>{motors}</actuator></mujoco>"
    )


def mujoco_table(duration: float, repeats: int) -> None:
    """The 7-joint closed loop against MuJoCo's RK4 at the same step, side by side."""
    import os
    import statistics

    import numpy as np

    try:
        import mujoco
        from mujoco import rollout
    except ImportError:
        print("MuJoCo is not installed (pip install mujoco): the comparison is skipped")
        return
    from mrmgen.runtime.ccontroller import cached_c_controller
    from mrmgen.runtime.simulation.perturb import perturbed_chain
    from mrmgen.runtime.testdata.chains import random_chain

    chain = random_chain(7, 0)
    q0 = np.array(chain.simulation.initial_position, float)
    ts, nsub = float(chain.controller.sample_period), int(chain.simulation.substeps)
    periods = round(duration / ts)
    true, _ = perturbed_chain(chain, seed=0)
    model = mujoco.MjModel.from_xml_string(mujoco_xml(true, ts / nsub))
    data = mujoco.MjData(model)
    ctrl = cached_c_controller(chain, q0)
    # the same rigid bodies: MuJoCo's M less the armature, and its bias forces, are the plant's
    from mrmgen.runtime.simulation.compiled_plant import CompiledPlant

    q, qd = q0 + 0.3, np.linspace(-1.0, 1.0, chain.n)
    data.qpos[:], data.qvel[:] = q, qd
    mujoco.mj_forward(model, data)
    M = np.zeros((chain.n, chain.n))
    mujoco.mj_fullM(model, data, M)
    M_plant, nle_plant = CompiledPlant(chain, seed=0).rigid(q, qd)
    armature = np.diag([j.rotor_inertia * j.gear_ratio**2 for j in true.joints])
    assert np.allclose(M - armature, M_plant, atol=1e-10) and np.allclose(data.qfrc_bias, nle_plant, atol=1e-10)

    def ours() -> float:
        return run(chain, controller=ctrl, duration=duration, seed=0).timing["loop_s"]

    def from_python() -> float:
        mujoco.mj_resetData(model, data)
        data.qpos[:] = q0
        step = mujoco.mj_step
        t0 = time.perf_counter()
        for _ in range(periods):
            data.ctrl[:] = -0.5 * (data.qpos - q0) - 0.05 * data.qvel
            step(model, data, nsub)
        return time.perf_counter() - t0

    state0 = np.zeros(mujoco.mj_stateSize(model, mujoco.mjtState.mjSTATE_FULLPHYSICS))
    mujoco.mj_resetData(model, data)
    data.qpos[:] = q0
    mujoco.mj_getState(model, data, state0, mujoco.mjtState.mjSTATE_FULLPHYSICS)
    controls = np.repeat(0.01 * np.sin(np.arange(periods) * ts)[:, None], nsub, axis=0) * np.ones(chain.n)

    def in_c() -> float:
        t0 = time.perf_counter()
        rollout.rollout(model, data, state0[None], controls[None])
        return time.perf_counter() - t0

    rows: dict[str, list[float]] = {"compiled closed loop (mrmgen)": [], "MuJoCo RK4, PD from Python": [],
                                    "MuJoCo RK4, rollout in C": []}  # fmt: skip
    for _ in range(repeats):
        for times, fn in zip(rows.values(), (ours, from_python, in_c)):
            times.append(fn())
    base = rows["compiled closed loop (mrmgen)"]
    print(
        f"\n7 joints (random_chain(7, 0)), {duration:g} s at T_s = {ts * 1e3:g} ms, {nsub} RK4 steps per period "
        f"({periods * nsub} steps), load average {os.getloadavg()[0]:.2f}; median of {repeats} alternating rounds:\n"
    )
    print("| loop | s | mrmgen / this (per round, median) |")
    print("| --- | ---: | ---: |")
    for name, times in rows.items():
        ratio = statistics.median(a / b for a, b in zip(base, times))
        print(f"| {name} | {statistics.median(times):.3f} | {ratio:.2f} |")


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--config", default=str(ROOT / "examples" / "paper_2dof.toml"))
    ap.add_argument("--duration", type=float, default=30.0)
    ap.add_argument(
        "--python-duration",
        type=float,
        default=None,
        help="simulated seconds for the Python controller (default: --duration)",
    )
    ap.add_argument("--skip-python", action="store_true")
    ap.add_argument("--plants-only", action="store_true", help="only the compiled against the reference plant")
    ap.add_argument(
        "--path", choices=("link", "motor"), help="the plant's interaction path (default: the controller's)"
    )
    ap.add_argument("--stages", action="store_true", help="only the stages of `mrmgen simulate`")
    ap.add_argument("--command", action="store_true", help="only `mrmgen simulate` itself, in new processes")
    ap.add_argument("--figures", action="store_true", help="only the figures: import, each figure, 1 or 2 processes")
    ap.add_argument("--mujoco", action="store_true", help="only the 7-joint loop against MuJoCo's RK4 loop")
    ap.add_argument("--first-compile", action="store_true", help="only what a 7-joint first run builds")
    ap.add_argument(
        "--repeats", type=int, default=3, help="runs of --stages, --command or --figures (the first may compile)"
    )
    args = ap.parse_args()
    if args.mujoco:
        mujoco_table(args.duration, args.repeats)
        return
    if args.first_compile:
        first_compile_table(args.repeats)
        return
    if args.command:
        command_table(args.config, args.repeats)
        return
    chain = load(args.config)
    if args.figures:
        figures_table(chain, args.duration, args.repeats)
        return
    if args.stages:
        with tempfile.TemporaryDirectory() as tmp:
            simulate_stages(chain, args.duration, Path(tmp), args.repeats)
        return
    if args.plants_only:
        with tempfile.TemporaryDirectory() as tmp:
            plants_table(chain, args.duration, Path(tmp), args.path)
        return
    with tempfile.TemporaryDirectory() as tmp:
        work = Path(tmp)
        rows = [bench(chain, "c", args.duration, work)]
        if not args.skip_python:
            rows.append(bench(chain, "python", args.python_duration or args.duration, work))
    split = advance_split(chain)
    periods = round(args.duration / chain.controller.sample_period)

    print(
        f"{chain.name}: n = {chain.n}, T_s = {chain.controller.sample_period * 1e3:g} ms, "
        f"RK4 {split['stages'] // 4} steps per period ({split['stages']} Pinocchio + kernel "
        f"evaluations), machine load as it is\n"
    )
    print(
        "| controller | simulated (s) | build (s) | loop (s) | loop / simulated | metrics + figures (s) "
        "| total (s) | accepted |"
    )
    print("| --- | --- | --- | --- | --- | --- | --- | --- |")
    for r in rows:
        total = r["build"] + r["loop"] + r["outputs"]
        print(
            f"| {r['controller']} | {r['duration']:g} | {r['build']:.2f} | {r['loop']:.2f} | "
            f"{r['loop'] / r['duration']:.3f} | {r['outputs']:.2f} | {total:.2f} | "
            f"{'yes' if r['passed'] else 'no'} |"
        )
    print("\nWhere the loop time goes (instrumented run, seconds; per period in microseconds):\n")
    print(
        "| controller | plant sensors | controller | logging + progress | plant advance "
        "| of which kernel RK4 | of which Pinocchio | of which Python glue |"
    )
    print("| --- | --- | --- | --- | --- | --- | --- | --- |")
    for r in rows:
        n = round(r["duration"] / chain.controller.sample_period)
        k, p = split["kernel"] * n, split["pinocchio"] * n
        glue = max(r["t_advance"] - k - p, 0.0)

        def cell(s: float, n: int = n) -> str:
            return f"{s:.2f} ({s / n * 1e6:.1f} us)"

        print(
            f"| {r['controller']} | {cell(r['t_sense'])} | {cell(r['t_controller'])} | "
            f"{cell(r['t_bookkeeping'])} | {cell(r['t_advance'])} | {cell(k)} | {cell(p)} | {cell(glue)} |"
        )
    c = rows[0]
    verdict = "meets" if c["loop"] < 10.0 else "MISSES"
    print(
        f"\n{args.duration:g} s with the C controller: loop {c['loop']:.2f} s, "
        f"{c['build'] + c['loop'] + c['outputs']:.2f} s with build and figures: {verdict} the 10 s "
        f"budget ({periods} periods)."
    )
    with tempfile.TemporaryDirectory() as tmp:
        plants_table(chain, args.duration, Path(tmp), args.path)


if __name__ == "__main__":
    main()
