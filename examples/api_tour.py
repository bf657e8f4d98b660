"""A tour of the mrmgen Python API, notebook style: run it top to bottom.

    python examples/api_tour.py

Each section is one stage of the data flow: configuration -> symbolic model -> generated C ->
verification against the NumPy reference; then the same for an arm imported from a URDF.
"""

# %% Setup: everything this tour writes goes to a temporary folder
import importlib.metadata
import shutil
import tempfile
from pathlib import Path

import sympy as sp

import mrmgen
from mrmgen.urdf import import_urdf, write_config

HERE = Path(__file__).resolve().parent
work = Path(tempfile.mkdtemp(prefix="mrmgen_tour_"))

# %% 1. Load a configuration: a validated, normalised Chain
chain = mrmgen.load(HERE / "paper_2dof.toml")
print(f"{chain.name}: {chain.n} joints {[j.name for j in chain.joints]}, tool at {chain.tool_xyz}")
print(
    "joint 1 axis",
    chain.joints[0].axis,
    "rotor inertia",
    chain.joints[0].rotor_inertia,
    "gear ratio",
    chain.joints[0].gear_ratio,
)
print("optional sections come with defaults, e.g. sample period", chain.controller.sample_period, "s")

# %% 2. Derive the symbolic model (SymPy)
model = mrmgen.derive(chain)
idc = model.programs["idc"]  # a straight-line program: inputs, assignments, outputs
print(
    f"\nidc program: {len(idc.assignments)} assignments, inputs "
    f"{[name for name, _ in idc.inputs]}, outputs {[name for name, _ in idc.outputs]}"
)
print("L (the IDC torques of eq. 2), written in q, qd, qdd:")
sp.pprint(sp.simplify(idc.expanded("L")))
print("A of eq. (2): A[i, n] = h_m,i . h_q,n (n < i); here both axes are vertical, so A[1, 0] = 1")
sp.pprint(model.idc_A())
print("C_i of eq. (10), the part known at joint i alone:")
for i, c in enumerate(model.known_part(), 1):
    print(f"  C_{i} =", c)

# %% 3. Generate the C folder (model, embedded controller, build files, manifest)
folder = mrmgen.generate(chain, work / chain.name)
print(
    f"\ngenerated {len(folder.files)} files in a temporary folder, e.g.",
    ", ".join(f for f in folder.files if f.endswith((".c", ".h"))),
)
print("functions:", [f["name"] for f in folder.manifest["functions"]])

# %% 4. Verify: compile the generated model and compare every function with the NumPy reference
report = mrmgen.verify(chain, samples=50)
print()
print(report.table())
assert report.ok

# %% 5. Simulate the closed loop: the true plant, a simulated human, the generated C controller
metrics = mrmgen.simulate(chain, work / "simulation", controller="c", duration=5.0)
print(
    f"\n5 s closed loop: intention error {metrics['intention_error_ratio']:.3f} of the motion, "
    f"human force {metrics['force_ratio_end']:.3f} of a frozen robot's, "
    f"peak torque {metrics['max_abs_torque_nm']:.3f} N m"
)


# %% 6. Import an arm from a URDF (the example-robot-data package ships real ones)
def example_robot(rel: str) -> Path | None:
    try:
        dist = importlib.metadata.distribution("example-robot-data")
    except importlib.metadata.PackageNotFoundError:
        return None
    hits = [f for f in dist.files or [] if f.as_posix().endswith("robots/" + rel)]
    return Path(dist.locate_file(hits[0])) if hits else None


urdf = example_robot("panda_description/urdf/panda.urdf")
if urdf is None:
    print("\nexample-robot-data is not installed (pip install example-robot-data): URDF section skipped")
else:
    # base link to hand, tool point at the fingertips (in the hand's frame); the motor data a URDF
    # lacks comes from the arguments and is marked in the TOML for you to edit
    text = import_urdf(
        urdf, "panda_link0", "panda_hand", tool_xyz=(0.0, 0.0, 0.1034), rotor_inertia=1e-4, gear_ratio=100.0
    )
    print("\n" + "\n".join(text.splitlines()[:26]) + "\n  ...")
    config = write_config(text, work / "panda.toml")
    panda = mrmgen.load(config)
    print(f"{panda.name}: {panda.n} joints, tool at {panda.tool_xyz} in the last link frame")
    report = mrmgen.verify(panda, samples=20)
    print(report.table())
    assert report.ok

# %% Clean up (comment this out to look at the generated folders first)
shutil.rmtree(work)
print("\ndone")
