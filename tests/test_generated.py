"""Generated model C against the independent reference and against Pinocchio."""

from __future__ import annotations

import os
import subprocess
import sys
import textwrap
from pathlib import Path

import casadi as ca
import numpy as np
import pytest
from conftest import EXAMPLE, ROOT, require_sanitizers, run_cli

from mrmgen.codegen.folder import generate_folder, generated_files
from mrmgen.config import load
from mrmgen.dynamics.pinocchio_model import build_pinocchio, idc_pinocchio
from mrmgen.runtime.build import host_compiler
from mrmgen.runtime.reference import ReferenceModel
from mrmgen.runtime.testdata.chains import random_chain
from mrmgen.runtime.validation.verify import compare_library, model_library
from mrmgen.toolchain import strict

SIZES = [(1, 10), (2, 11), (3, 12), (4, 13), (5, 14), (6, 15), (7, 16)]


@pytest.fixture(scope="module")
def libraries(tmp_path_factory):
    """One compiled model library per random chain (skewed axes, misaligned motors)."""
    out = {}
    for n, seed in SIZES:
        chain = random_chain(n, seed, name=f"rnd{n}")
        folder = tmp_path_factory.mktemp(f"rnd{n}")
        out[n] = (chain, model_library(chain, folder / "gen", folder / "lib.so"))
    return out


# the one- and two-joint chains run in the quick loop (-m "not slow"), the longer ones only in the full suite
@pytest.mark.parametrize("n", [n if n <= 2 else pytest.param(n, marks=pytest.mark.slow) for n, _ in SIZES])
def test_every_function_matches_reference(libraries, n):
    chain, lib = libraries[n]
    report = compare_library(chain, lib, samples=100, seed=n)
    assert [r.function for r in report.rows] == [
        "idc",
        "friction",
        "friction_regressor",
        "subsystem",
        "fk",
        "jacobian",
        "known_dynamics",
        "kinematics",
    ]
    assert report.ok, report.table()


@pytest.mark.parametrize("n", [2, 4, 7])
def test_idc_is_rotor_inertia_times_parent_angular_acceleration(libraries, n):
    """Eq. (2)'s physical meaning, by Pinocchio's second-order forward kinematics."""
    chain, lib = libraries[n]
    idc = ca.external(f"{chain.name}_idc", str(lib))
    pc = build_pinocchio(chain)
    rng = np.random.default_rng(100 + n)
    for _ in range(20):
        q, qd, qdd = rng.uniform(-3, 3, n), rng.uniform(-2, 2, n), rng.uniform(-5, 5, n)
        got = np.array(idc(q, qd, qdd)).ravel()
        want = idc_pinocchio(pc, chain, q, qd, qdd)
        assert np.max(np.abs(got - want)) <= 1e-10 * max(np.max(np.abs(want)), 1e-300)


@pytest.mark.parametrize("n", [1, 3, 7])
def test_friction_regressor_first_order(libraries, n):
    """f(nominal + dF) - f(nominal) = Z dF + O(dF^2), eq. (5)-(7), Z from the generated C."""
    chain, lib = libraries[n]
    Z = ca.external(f"{chain.name}_friction_regressor", str(lib))
    nominal = np.array([j.friction.as_tuple() for j in chain.joints])
    rng = np.random.default_rng(n)
    qd = rng.uniform(-0.5, 0.5, n)
    q = np.zeros(n)
    f0 = ReferenceModel(chain).friction(q, qd)
    Zq = np.array(Z(qd))
    direction = rng.uniform(-1, 1, (n, 4)) * np.maximum(nominal, 1e-3)
    errors = []
    for h in (0.1, 0.05, 0.025):
        dF = h * direction
        f1 = ReferenceModel(chain, friction=nominal + dF).friction(q, qd)
        errors.append(np.max(np.abs(f1 - f0 - np.sum(Zq * dF, axis=1))))
    # second order: halving dF quarters the remainder
    assert 3.5 < errors[0] / errors[1] < 4.5 and 3.5 < errors[1] / errors[2] < 4.5, errors
    # exact in f_b and f_c
    dF = np.zeros((n, 4))
    dF[:, :2] = direction[:, :2]
    f1 = ReferenceModel(chain, friction=nominal + dF).friction(q, qd)
    assert np.allclose(f1 - f0, np.sum(Zq * dF, axis=1), atol=1e-14)


@pytest.mark.slow
def test_generation_is_byte_identical_across_processes(tmp_path):
    """Same configuration, fresh interpreters with different hash seeds: identical bytes."""
    outs = []
    for seed in ("1", "2"):
        out = tmp_path / f"g{seed}"
        env = dict(os.environ, PYTHONHASHSEED=seed)
        r = subprocess.run(
            [sys.executable, "-m", "mrmgen.cli", "generate", str(EXAMPLE), "-o", str(out)],
            env=env,
            capture_output=True,
            text=True,
        )
        assert r.returncode == 0, r.stderr
        outs.append(out)
    first, second = (_tree(out) for out in outs)
    assert "target/target_test.c" in first and "target/target_inputs.h" in first  # subfolders too
    assert sorted(first) == sorted(second)
    assert [k for k in first if first[k] != second[k]] == []


def _tree(folder: Path) -> dict[str, bytes]:
    """Every file under `folder`, subfolders included, by relative path."""
    return {p.relative_to(folder).as_posix(): p.read_bytes() for p in sorted(folder.rglob("*")) if p.is_file()}


def test_committed_generated_folder_is_current():
    """generated/ is output: regenerate it with `mrmgen generate examples/paper_2dof.toml -o generated/paper_2dof`."""
    folder = ROOT / "generated" / "paper_2dof"
    want = generated_files(load(EXAMPLE))
    have = {p.relative_to(folder).as_posix(): p.read_text() for p in folder.rglob("*") if p.is_file()}
    stale = sorted(k for k in want if have.get(k) != want[k])
    extra = sorted(set(have) - set(want))
    assert not stale and not extra, f"stale: {stale}, not generated: {extra}"


def test_committed_simulation_folder_is_current(tmp_path):
    """generated/paper_2dof_simulation is output too (its README gives the command): its metrics
    and settings are what simulate writes today, byte for byte (the metrics a verdict added were
    missing from it)."""
    out = tmp_path / "s"
    r = run_cli("simulate", EXAMPLE, "--out", out, "--quiet")
    assert r.returncode == 0, r.stderr
    folder = ROOT / "generated" / "paper_2dof_simulation"
    for name in ("metrics.json", "mrmgen_simulation.json"):
        assert (out / name).read_bytes() == (folder / name).read_bytes(), name


@pytest.mark.slow
def test_regenerating_over_own_folder_is_allowed(tmp_path):
    out = tmp_path / "g"
    assert run_cli("generate", EXAMPLE, "-o", out).returncode == 0
    (out / "build").mkdir()  # a user's build folder survives regeneration
    r = run_cli("generate", EXAMPLE, "-o", out, "--precision", "float")
    assert r.returncode == 0, r.stderr
    assert (out / "build").is_dir()
    assert '"precision": "float"' in (out / "manifest.json").read_text()


@pytest.mark.slow
def test_generates_into_an_empty_folder_and_restores_a_removed_subfolder(tmp_path):
    """generate (docs/output.md) refuses only other non-empty folders: an empty one is like a new one, and an
    earlier generation that lost its target/ subfolder is regenerated whole."""
    out = tmp_path / "g"
    out.mkdir()
    r = run_cli("generate", EXAMPLE, "-o", out)
    assert r.returncode == 0, r.stderr
    want = set(generated_files(load(EXAMPLE)))
    have = lambda: {p.relative_to(out).as_posix() for p in out.rglob("*") if p.is_file()}  # noqa: E731
    assert have() == want
    for f in (out / "target").iterdir():
        f.unlink()
    (out / "target").rmdir()
    r = run_cli("generate", EXAMPLE, "-o", out)
    assert r.returncode == 0, r.stderr
    assert have() == want


def test_manifest_lists_functions_shapes_hash_versions():
    import json

    man = json.loads(generated_files(load(EXAMPLE))["manifest.json"])
    names = [f["name"] for f in man["functions"]]
    assert names[:6] == [
        "paper_2dof_idc",
        "paper_2dof_friction",
        "paper_2dof_friction_regressor",
        "paper_2dof_subsystem",
        "paper_2dof_fk",
        "paper_2dof_jacobian",
    ]
    sub = man["functions"][3]
    assert [i["name"] for i in sub["inputs"]] == ["q", "qd", "tau", "tau_c", "tau_jf"]
    assert man["functions"][2]["outputs"][0]["shape"] == [2, 4]
    assert man["functions"][5]["outputs"][0]["shape"] == [3, 2]
    assert man["config_sha256"] == load(EXAMPLE).config_hash()
    assert set(man["versions"]) >= {"mrmgen", "casadi", "sympy"}


MODEL_DRIVER = textwrap.dedent("""\
    /* Calls every generated model function through CasADi's calling convention with
       caller-owned work arrays sized by the _SZ_ macros. */
    #include <stdio.h>
    #include "NAME_model.h"
    #define N NJ
    #define CALL(fn, ...) do { \\
        const casadi_real* arg[fn##_SZ_ARG > 5 ? fn##_SZ_ARG : 5] = {__VA_ARGS__}; \\
        casadi_real* res[fn##_SZ_RES] = {out}; \\
        casadi_int iw[fn##_SZ_IW + 1]; casadi_real w[fn##_SZ_W + 1]; \\
        if (fn(arg, res, iw, w, 0) != 0) return 1; \\
        for (int k = 0; k < 3 * N + 4 * N; ++k) sum += out[k]; \\
    } while (0)
    int main(void) {
        casadi_real q[N], qd[N], qdd[N], tau[N], out[7 * N], sum = 0;
        for (int i = 0; i < N; ++i) { q[i] = (casadi_real)0.3 * (casadi_real)i; qd[i] = (casadi_real)(i % 2);
                                      qdd[i] = (casadi_real)1; tau[i] = (casadi_real)0.1; }
        for (int k = 0; k < 7 * N; ++k) out[k] = 0;
        CALL(NAME_idc, q, qd, qdd);
        CALL(NAME_friction, q, qd);
        CALL(NAME_friction_regressor, qd);
        CALL(NAME_subsystem, q, qd, tau, tau, tau);
        CALL(NAME_fk, q);
        CALL(NAME_jacobian, q);
        CALL(NAME_known_dynamics, qd, tau);
        CALL(NAME_kinematics, q);
        printf("%g\\n", (double)sum);
        return 0;
    }
""")


@pytest.mark.parametrize("precision", ["double", "float"])
@pytest.mark.parametrize("cc", ["gcc", "clang"])
def test_model_strict_build_and_sanitizers(tmp_path, precision, cc):
    require_sanitizers(cc)
    chain = random_chain(4, 3, name="san")
    folder = generate_folder(chain, tmp_path / "gen", precision=precision).path
    (folder / "driver.c").write_text(MODEL_DRIVER.replace("NAME", "san").replace("NJ", "4"))
    # the model is promotion-free in both precisions: the float build's warnings for both
    flags = [*strict("float"), "-g", "-O1", "-fsanitize=address,undefined", "-fno-sanitize-recover=all"]
    exe = tmp_path / "driver"
    r = subprocess.run(
        [
            host_compiler(cc),
            *flags,
            str(folder / "san_model.c"),
            str(folder / "driver.c"),
            "-I",
            str(folder),
            "-o",
            str(exe),
            "-lm",
        ],
        capture_output=True,
        text=True,
    )
    assert r.returncode == 0 and not r.stderr, r.stderr
    run = subprocess.run([str(exe)], capture_output=True, text=True)
    assert run.returncode == 0 and not run.stderr, run.stderr
    assert np.isfinite(float(run.stdout))


def test_float_model_is_single_precision():
    text = generated_files(random_chain(3, 1, name="f32"), precision="float")["f32_model.c"]
    body = text[text.index("static int casadi_f0") :]
    assert "sin(" not in body and "cos(" not in body and "exp(" not in body
    assert "sinf(" in body and "expf(" in body
    import re

    assert not re.search(r"\d\.\d+e[+-]\d+(?!f)\b", body)


@pytest.mark.slow
def test_verify_cli_prints_table_and_passes():
    r = run_cli("verify", EXAMPLE, "--samples", "50")
    assert r.returncode == 0, r.stdout + r.stderr
    assert "paper_2dof_idc" in r.stdout and "MISMATCH" not in r.stdout
