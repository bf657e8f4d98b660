"""A tour of the whole mrmgen Python API: run it top to bottom.

    python examples/api_tour.py [--keep DIR]

Each step is one call of `mrmgen`, in the order of the data flow: load a configuration, derive
the symbolic model, generate the C folder, build it, verify it against the NumPy reference, run
it on a Cortex-M4 under QEMU, simulate the closed loop, run a small campaign on Dask, expand a
module assembly, import an arm from a URDF, identify its friction from a simulated experiment,
and the whole job at once with `run`. It writes into a temporary folder (or DIR with --keep)
and takes about a minute.

The steps run inside `main()`, called under `if __name__ == "__main__":`, because `campaign`
starts Dask worker processes that import this file again: unguarded code would run in each.
"""

from __future__ import annotations

import argparse
import importlib.metadata
import shutil
import tempfile
from pathlib import Path

import sympy as sp

import mrmgen

HERE = Path(__file__).resolve().parent


def example_robot(rel: str) -> Path | None:
    """A URDF shipped by the example-robot-data package, if it is installed."""
    try:
        dist = importlib.metadata.distribution("example-robot-data")
    except importlib.metadata.PackageNotFoundError:
        return None
    hits = [f for f in dist.files or [] if f.as_posix().endswith("robots/" + rel)]
    return Path(dist.locate_file(hits[0])) if hits else None


def main(work: Path) -> None:
    # 1. load: a validated, normalised Chain; optional sections come with their defaults
    chain = mrmgen.load(HERE / "paper_2dof.toml")
    print(f"[load] {chain.name}: {chain.n} joints {[j.name for j in chain.joints]}, tool at {chain.tool_xyz}")
    print(f"       gear ratio {chain.joints[0].gear_ratio}, sample period {chain.controller.sample_period} s")

    # 2. derive: the symbolic model (SymPy), one straight-line program per generated function
    model = mrmgen.derive(chain)
    idc = model.programs["idc"]
    print(f"[derive] idc: {len(idc.assignments)} assignments; L (eq. 2) in q, qd, qdd:")
    sp.pprint(sp.simplify(idc.expanded("L")))
    print("A of eq. (2) (here both axes are vertical, so A[1, 0] = 1):")
    sp.pprint(model.idc_A())
    for i, c in enumerate(model.known_part(), 1):
        print(f"  C_{i} (eq. 10) =", c)

    # 3. generate: model C, controller C, build files and manifest
    folder = mrmgen.generate(chain, work / "generated", precision="float")
    print(f"[generate] {len(folder.files)} files:", ", ".join(f for f in folder.files if f.endswith((".c", ".h"))))

    # 4. build: the static library with the generated Makefile, warnings as errors
    library = mrmgen.build(work / "generated", target="host")
    print(f"[build] {library.name}")

    # 5. verify: compile the model and compare every function with the NumPy reference
    report = mrmgen.verify(chain, samples=50)
    print("[verify]\n" + report.table())
    assert report.ok

    # 6. target_test: the target program on a Cortex-M4 (QEMU mps2-an386), compared step by step
    target = mrmgen.target_test(chain, "float")
    print("[target_test]\n" + target.table())
    assert target.ok

    # 7. simulate: the true plant, a simulated human, the generated C controller; metrics and figures
    metrics = mrmgen.simulate(chain, work / "simulation", controller="c", duration=5.0)
    print(
        f"[simulate] 5 s: intention error {metrics['intention_error_ratio']:.3f} of the motion, "
        f"peak torque {metrics['max_abs_torque_nm']:.3f} N m; {metrics['acceptance']['verdict']}"
    )

    # 8. campaign: seeded closed loops with keys drawn per sample, on a local Dask cluster
    summary = mrmgen.campaign(
        chain, work / "campaign", 4, seed=1, duration=2.0, vary=["plant.coulomb_error=-0.5:1.0"], workers=1
    )
    print(f"[campaign] {summary['samples_finished']} samples, {summary['accepted']} accepted")

    # 9. assemble: a robot built from catalogue modules, as the per-joint TOML it expands to
    joints_toml = mrmgen.assemble(HERE / "improv6.toml")
    print(f"[assemble] improv6.toml -> {joints_toml.count('[[joints]]')} joints")

    # 10. import_urdf: a configuration for the chain between two links of a URDF
    urdf = example_robot("panda_description/urdf/panda.urdf")
    if urdf is None:
        print("[import_urdf] skipped: pip install example-robot-data for its URDFs")
    else:
        text = mrmgen.import_urdf(
            urdf, "panda_link0", "panda_hand", tool_xyz=(0.0, 0.0, 0.1034), rotor_inertia=1e-4, gear_ratio=100.0
        )
        (work / "panda.toml").write_text(text, encoding="utf-8")
        panda = mrmgen.load(work / "panda.toml")
        print(f"[import_urdf] {panda.name}: {panda.n} joints; the motor values marked '# default' are to edit")

    # 11. identify: the identification experiment on the simulated plant, and the joints'
    #     friction and rotor inertia estimated from its log (the plant's ripple off: it is no
    #     parameter of eq. (4) identify estimates)
    ident = mrmgen.identify(
        work / "log.parquet",
        chain,
        excite=True,
        duration=10.0,
        overrides={"plant": {"ripple_amplitude": 0.0}},
    )
    found = sum(len(j.identified()) for j in ident.joints)
    print(f"[identify] {found} of {5 * chain.n} values identified from a 10 s experiment")

    # 12. run: the five stages of `mrmgen run` (derive, generate, build, verify, simulate)
    result = mrmgen.run(chain, work / "job", duration=2.0, log=print)
    assert result.ok and result.metrics is not None
    print(f"[run] {result.metrics['acceptance']['verdict']}")


if __name__ == "__main__":
    cli = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    cli.add_argument("--keep", type=Path, help="write into this folder and keep it")
    args = cli.parse_args()
    out = args.keep or Path(tempfile.mkdtemp(prefix="mrmgen_tour_"))
    try:
        main(out)
    finally:
        if args.keep is None:
            shutil.rmtree(out, ignore_errors=True)
    print("done")
