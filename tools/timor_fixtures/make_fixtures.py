"""Reference numbers for mrmgen's module expansion, made by Timor itself (timor-python 1.1.1).

For every module set timor-python ships in its data (`timor_sample_robots/*/modules.json`:
IMPROV and geometric_primitive_modules), this script builds serial assemblies with Timor's own
`ModuleAssembly.from_serial_modules(db, ids).robot` (the bundled examples' module orders and
seeded random orders, until every module of the set is in one) and writes, per set,
`tests/data/timor/<set>.json`: per assembly the module order (as an mrmgen `[assembly]` list),
Timor's joint limits and drive parameters, and at seeded q (and qd) Timor's joint frames
(`robot.fk(q, "joints")`), the pose of the last module's free distal connector, the frame
Jacobian there (LOCAL_WORLD_ALIGNED), the mass matrix (`pin.crba` on Timor's model), the gravity
torque (`pin.computeGeneralizedGravity`) and the nonlinear effects (`pin.nonLinearEffects`); and
Timor's URDF export of the assembly (`ModuleAssembly.to_urdf`) as `tests/data/timor/<set>/<name>.urdf`.
An assembly holding something mrmgen refuses (a prismatic joint, a zero motor inertia) records
the key of the refusal mrmgen must give instead of numbers it cannot have. A set's database is
copied beside the fixture when the repository does not already hold it.

A twisted entry (`twist_deg`, mrmgen's turn of a module about the mating axis, c_a Rz(t) Rx(pi)
= c_b) has no word in Timor; the script gives Timor a copy of the module whose proximal connector
pose is multiplied by Rz(t) on the right, which is the same placement (Rx(pi) Rz(t) Rx(pi) =
Rz(-t)).

Run it in a virtualenv outside the repository (it is not part of the package, nor of CI):

    python3 -m venv VENV && VENV/bin/pip install -r tools/timor_fixtures/requirements.txt
    VENV/bin/python tools/timor_fixtures/make_fixtures.py        # from the repository root

Offline: timor-python downloads its JSON schemas and the CoBRA list of module sets when it is
imported, and fails without a network; it and cobra-io also write `~/.config/timor.config` and
`~/.config/cobra.config`. The script therefore points HOME at a temporary directory holding
pre-seeded configuration files (caches and the log in that directory, the schema folder holding
placeholder schemas, so that nothing is downloaded), replaces cobra-io's
`get_available_module_dbs` (the CoBRA list) by one that returns no set, and loads the databases
with `validate=False` (the placeholders validate nothing). The temporary directory is removed at
the end; besides the output folder, only the (empty) cache folder timor-python keeps inside its
own installation is written.
"""

from __future__ import annotations

import copy
import hashlib
import json
import math
import os
import shutil
import sys
import tempfile
from pathlib import Path

ROOT = Path(__file__).resolve().parents[2]
OUT = ROOT / "tests" / "data" / "timor"
SEED = 20260419
N_SAMPLES = 8
ROTOR_INERTIA = 1e-5  # for joints the set gives no motor inertia (see _assembly)
RANDOM_ASSEMBLIES = {"IMPROV": 24, "geometric_primitive_modules": 14}
IN_REPOSITORY = {"IMPROV": "examples/improv/modules.json"}  # databases the repository already holds
EXAMPLES = {"IMPROV": ["improv6", "improv4"]}  # examples/<name>.toml built from that set


def _offline_home() -> Path:
    home = Path(tempfile.mkdtemp(prefix="timor-home-"))
    conf = home / ".config"
    schemata = home / "schemata"
    schemata.mkdir(parents=True)
    conf.mkdir()
    for name in ("PoseSchema", "TaskSchema", "ModuleSchema", "SolutionSchema"):
        placeholder = {"$schema": "https://json-schema.org/draft/2020-12/schema", "$id": f"placeholder:{name}"}
        (schemata / f"{name}.json").write_text(json.dumps(placeholder))
    (conf / "timor.config").write_text(f"[FILE_LOCATIONS]\nschema_dir = {schemata}\n")
    (conf / "cobra.config").write_text(
        f"[LOGGING]\nfilemode = a\nlevel = WARNING\nfilename = {home / 'cobra.log'}\n"
        f"[FILE_LOCATIONS]\ncache = {home / 'cobra_cache'}\n"
        "[API]\nbase_url = https://cobra.invalid/api/\nversion = 2022\n"
    )
    os.environ["HOME"] = str(home)
    return home


HOME = _offline_home()
import importlib  # noqa: E402

# after HOME is set (cobra-io writes its configuration on import); cobra.robot re-exports its
# module's names, so the module itself is taken from importlib
importlib.import_module("cobra.robot.robot").get_available_module_dbs = lambda *a, **k: set()

import numpy as np  # noqa: E402
import pinocchio as pin  # noqa: E402
import timor  # noqa: E402
from timor import ModuleAssembly, ModulesDB  # noqa: E402
from timor.utilities import file_locations  # noqa: E402


def _rz(t: float) -> np.ndarray:
    T = np.eye(4)
    T[:2, :2] = [[math.cos(t), -math.sin(t)], [math.sin(t), math.cos(t)]]
    return T


def _connectors(m: dict) -> list[dict]:
    return [c for b in m["bodies"] for c in b.get("connectors", [])]


def _proximal(m: dict) -> dict:
    return next(c for c in _connectors(m) if c.get("gender") == "f")


def _distal(m: dict) -> dict | None:
    return next((c for c in _connectors(m) if c.get("gender") == "m"), None)


def _fits(a: dict | None, b: dict) -> bool:
    """Timor's Connector.connects for a male distal a and a female proximal b."""
    return a is not None and a.get("type") == b.get("type") and list(a.get("size", [])) == list(b.get("size", []))


def _refusal(m: dict) -> dict | None:
    """What mrmgen refuses in module m whatever the assembly entry says: the key (as mrmgen names
    it) and why."""
    mid = m["header"]["ID"]
    for j in m.get("joints", []):
        if j.get("type", "revolute") != "revolute":
            return {"key": f"module {mid}.joints[{j['ID']}].type", "why": f"a {j['type']} joint"}
    for b in m["bodies"]:
        moments = np.sort(np.linalg.eigvalsh(np.array(b["inertia"], float)))
        if moments[0] + moments[1] < moments[2] * (1 - 1e-9):
            why = f"principal moments {moments.tolist()} break the triangle inequality: no rigid body has them"
            return {"key": f"module {mid}.bodies[{b['ID']}].inertia", "why": why}
    return None


def _no_motor_inertia(m: dict) -> dict | None:
    """A joint without motor inertia: mrmgen refuses it unless the entry gives `rotor_inertia`."""
    mid = m["header"]["ID"]
    for j in m.get("joints", []):
        if not j.get("motorInertia", 0.0) > 0.0:
            return {"key": f"module {mid}.joints[{j['ID']}].motorInertia", "why": "no motor inertia"}
    return None


def _random_order(rng: np.random.Generator, raw: dict, must: str | None, max_len: int) -> list[dict]:
    """Base first, then modules whose proximal connector fits, up to a module with no free fit;
    `must` is placed where it fits first."""
    bases = [mid for mid, m in raw.items() if _proximal(m).get("type") == "base"]
    order = [{"module": str(rng.choice(sorted(bases)))}]
    placed = must in bases
    if must in bases:
        order = [{"module": must}]
    for _ in range(max_len):
        free = _distal(raw[order[-1]["module"]])
        fits = sorted(
            mid
            for mid, m in raw.items()
            if mid not in bases and _fits(free, _proximal(m)) and (_refusal(m) is None or mid == must)
        )  # a module mrmgen refuses only where it is the one to cover
        if not fits:
            break
        joints = [mid for mid in fits if raw[mid].get("joints")]
        onward = [
            mid
            for mid in fits
            if _distal(raw[mid]) is not None
            and any(_fits(_distal(raw[mid]), _proximal(raw[x])) for x in raw if x not in bases)
        ]
        if not placed and must in fits:
            pick, placed = must, True
        elif len(order) < max_len - 1 and onward:
            pool = onward + [x for x in joints if x in onward]  # joint modules twice as likely
            pick = str(rng.choice(pool))
        else:
            ends = [mid for mid in fits if mid not in onward] or fits
            pick = str(rng.choice(ends))
        entry: dict = {"module": pick}
        if rng.random() < 0.3:
            entry["twist_deg"] = float(rng.choice([90.0, -90.0, 180.0, 45.0, 30.0]))
        order.append(entry)
        if pick not in onward:
            break
    return order


def _absolute_files(node, package: Path) -> None:
    """Mesh file names relative to the set's folder made absolute, as Timor's from_json_file does."""
    if isinstance(node, dict):
        for k, v in node.items():
            if k == "file" and isinstance(v, str):
                node[k] = str(package / v)
            else:
                _absolute_files(v, package)
    elif isinstance(node, list):
        for v in node:
            _absolute_files(v, package)


def _timor_db(raw: dict, order: list[dict], package: Path, geometry: bool = True) -> tuple[ModulesDB, list[str]]:
    """The set as Timor reads it, plus a copy of each twisted module with its proximal connector
    turned by Rz(twist) (see the module docstring); `geometry=False`: with only the first visual and
    collision geometry of each body (Timor cannot write a composed geometry to URDF; geometry
    carries no mass)."""
    raw = copy.deepcopy(raw)
    if not geometry:
        for m in raw.values():
            for b in m["bodies"]:
                for kind in ("visual", "collision"):
                    if isinstance(b.get(kind), list):
                        b[kind] = b[kind][:1]
    modules = copy.deepcopy(list(raw.values()))
    ids = []
    for k, e in enumerate(order):
        mid = e["module"]
        if "twist_deg" in e:
            m = copy.deepcopy(raw[mid])
            new_id = f"{mid}__twist{k}"
            m["header"]["ID"] = new_id
            m["header"]["name"] = f"{m['header'].get('name', mid)} twisted {k}"  # names are unique too
            for b in m["bodies"]:
                for c in b.get("connectors", []):
                    c["ID"] = f"{c['ID']}__twist{k}"
                    if c.get("gender") == "f":
                        c["pose"] = (np.array(c["pose"]) @ _rz(math.radians(e["twist_deg"]))).tolist()
            for j in m.get("joints", []):
                j["ID"] = f"{j['ID']}__twist{k}"
            for b in m["bodies"]:
                b["ID"] = f"{b['ID']}__twist{k}"
            for j in m.get("joints", []):
                j["parent"], j["child"] = f"{j['parent']}__twist{k}", f"{j['child']}__twist{k}"
            modules.append(m)
            ids.append(new_id)
        else:
            ids.append(mid)
    _absolute_files(modules, package)
    return ModulesDB.from_json_data({"modules": modules}, name="set", validate=False), ids


def _frame_of_tool(robot, raw_last: dict) -> int:
    """Timor's frame of the last module's free distal connector (`module.body.connector`)."""
    dist = _distal(raw_last)
    assert dist is not None
    names = [f.name for f in robot.model.frames if f.name.split(".")[-1] == dist["ID"]]
    return robot.model.getFrameId(names[-1])


def _samples(robot, tool: int, rng: np.random.Generator) -> list[dict]:
    model, data = robot.model, robot.data
    lo, hi = model.lowerPositionLimit, model.upperPositionLimit
    lo, hi = np.maximum(lo, -math.pi), np.minimum(hi, math.pi)
    out = []
    for _ in range(N_SAMPLES):
        q = rng.uniform(lo, hi)
        qd = rng.uniform(-1.0, 1.0, model.nv)
        frames = [T.homogeneous.tolist() for T in robot.fk(q, kind="joints")]
        pin.framesForwardKinematics(model, data, q)
        tool_pose = data.oMf[tool].homogeneous.tolist()
        J = pin.computeFrameJacobian(model, data, q, tool, pin.ReferenceFrame.LOCAL_WORLD_ALIGNED)
        M = pin.crba(model, data, q)
        M = np.triu(M) + np.triu(M, 1).T  # crba fills the upper triangle
        g = pin.computeGeneralizedGravity(model, data, q)
        h = pin.nonLinearEffects(model, data, q, qd)
        out.append(
            {
                "q": q.tolist(),
                "qd": qd.tolist(),
                "joint_frames": frames,
                "tool_pose": tool_pose,
                "jacobian": np.asarray(J).reshape(6, -1).tolist(),
                "M": np.asarray(M).tolist(),
                "g": np.asarray(g).tolist(),
                "nle": np.asarray(h).tolist(),
            }
        )
    return out


def _drive(robot) -> dict:
    m = robot.model
    return {
        "position_lower": m.lowerPositionLimit.tolist(),
        "position_upper": m.upperPositionLimit.tolist(),
        "velocity": m.velocityLimit.tolist(),
        "torque": m.effortLimit.tolist(),
        "gear_ratio": m.rotorGearRatio.tolist(),
        "motor_inertia": m.rotorInertia.tolist(),
        "friction_coulomb": m.friction.tolist(),
        "friction_viscous": m.damping.tolist(),
        "gravity": m.gravity.linear.tolist(),
    }


def _assembly(raw: dict, name: str, order: list[dict], rng, urdf_dir: Path, package: Path) -> dict:
    entry: dict = {"name": name, "modules": [e if "twist_deg" in e else e["module"] for e in order]}
    refused = next((r for r in (_refusal(raw[e["module"]]) for e in order) if r is not None), None)
    bare = next((r for r in (_no_motor_inertia(raw[e["module"]]) for e in order) if r is not None), None)
    if refused is None and bare is not None:
        # the refusal of the order as it is, and the order with a rotor inertia mrmgen can use (no
        # effect on the kinematics, M or g, which are what is compared)
        entry["refusal_without_override"] = bare
        entry["modules"] = [
            {**e, "rotor_inertia": ROTOR_INERTIA} if _no_motor_inertia(raw[e["module"]]) else entry["modules"][k]
            for k, e in enumerate(order)
        ]
    db, ids = _timor_db(raw, order, package)
    robot = ModuleAssembly.from_serial_modules(db, ids).robot
    assert robot.dof == sum(len(raw[e["module"]].get("joints", [])) for e in order)
    if refused is not None:
        entry["refusal"] = refused
        entry["dof"] = robot.dof
        return entry
    tool = _frame_of_tool(robot, db.by_id[ids[-1]].to_json_data())
    entry["timor_joints"] = list(robot.joints)
    entry["drive"] = _drive(robot)
    entry["mass"] = float(robot.mass)  # every body's, the base's included
    entry["samples"] = _samples(robot, tool, rng)
    bare_db, bare_ids = _timor_db(raw, order, package, geometry=False)
    urdf = ModuleAssembly.from_serial_modules(bare_db, bare_ids).to_urdf(name=name, handle_missing_assets="ignore")
    # mesh files as the set's package names them, not where this machine has them
    urdf = urdf.replace(str(package) + "/", f"package://{package.name}/")
    (urdf_dir / f"{name}.urdf").write_text(urdf)
    entry["urdf"] = f"{urdf_dir.name}/{name}.urdf"
    return entry


def _example_order(name: str) -> list[dict]:
    import tomllib

    return _entries(tomllib.loads((ROOT / "examples" / f"{name}.toml").read_text())["assembly"]["modules"])


def make(set_name: str, rng: np.random.Generator) -> dict:
    db_file = file_locations.get_module_db_files(set_name)
    text = db_file.read_text()
    raw = {m["header"]["ID"]: m for m in json.loads(text)["modules"]}
    digest = hashlib.sha256(text.encode()).hexdigest()
    urdf_dir = OUT / set_name
    shutil.rmtree(urdf_dir, ignore_errors=True)
    urdf_dir.mkdir(parents=True)
    if set_name in IN_REPOSITORY:
        database = IN_REPOSITORY[set_name]
        assert hashlib.sha256((ROOT / database).read_bytes()).hexdigest() == digest
    else:
        database = f"tests/data/timor/{set_name}/modules.json"
        (urdf_dir / "modules.json").write_text(text)
    package = db_file.parent
    assemblies = [_assembly(raw, n, _example_order(n), rng, urdf_dir, package) for n in EXAMPLES.get(set_name, [])]
    covered = {e["module"] for a in assemblies for e in _entries(a["modules"])}
    k = 0
    while k < RANDOM_ASSEMBLIES[set_name] or covered != set(raw):
        must = sorted(set(raw) - covered)[0] if k >= RANDOM_ASSEMBLIES[set_name] // 2 and covered != set(raw) else None
        order = _random_order(rng, raw, must, max_len=int(rng.integers(3, 10)))
        if not any(raw[e["module"]].get("joints") for e in order):
            continue
        a = _assembly(raw, f"random{k:02d}", order, rng, urdf_dir, package)
        assemblies.append(a)
        covered |= {e["module"] for e in _entries(a["modules"])}
        k += 1
    return {
        "module_set": set_name,
        "made_by": f"timor-python {timor.__version__}, tools/timor_fixtures/make_fixtures.py, seed {SEED}",
        "database": database,
        "database_sha256": digest,
        "assemblies": assemblies,
    }


def _entries(modules: list) -> list[dict]:
    """An `[assembly]` modules list with every entry as a table (a bare ID is {"module": ID})."""
    return [e if isinstance(e, dict) else {"module": e} for e in modules]


def main() -> int:
    rng = np.random.default_rng(SEED)
    sets = sorted(d.name for d in file_locations.default_robot_dir.iterdir() if (d / "modules.json").exists())
    OUT.mkdir(parents=True, exist_ok=True)
    for set_name in sets:
        fixture = make(set_name, rng)
        (OUT / f"{set_name}.json").write_text(json.dumps(fixture, indent=1) + "\n")
        n_ref = sum("refusal" in a for a in fixture["assemblies"])
        print(f"{set_name}: {len(fixture['assemblies'])} assemblies ({n_ref} refused by mrmgen)")
    return 0


if __name__ == "__main__":
    try:
        sys.exit(main())
    finally:
        shutil.rmtree(HOME, ignore_errors=True)
