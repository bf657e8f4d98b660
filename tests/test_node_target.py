"""The module layout on the targets (docs/targets.md): every node's firmware builds alone for every
target with the strict flags, runs under QEMU as its host build does, and is small and fast enough."""

from __future__ import annotations

import shutil
import subprocess
from pathlib import Path

import numpy as np
import pytest
from conftest import EXAMPLE, needs_target, run_cli

from mrmgen.codegen.folder import generate_folder, generated_files
from mrmgen.codegen.node_target_c import SUBFOLDER, node_target_sources
from mrmgen.config import load, with_overrides
from mrmgen.runtime.build import host_compiler
from mrmgen.runtime.testdata.chains import random_chain
from mrmgen.runtime.validation.node_target import (
    NodesReport,
    _run_host,
    build_node_programs,
    compare_node,
    host_target,
    parse_node_output,
)
from mrmgen.runtime.validation.target import run_on_qemu, target_test
from mrmgen.stimuli import CTRL_STEPS
from mrmgen.targets import TARGETS

EVERY_TARGET = [pytest.param(name, marks=needs_target(name)) for name in TARGETS]
NODES = ("paper_2dof_head", "paper_2dof_module1", "paper_2dof_module2")
MODULE_STEP_BUDGET = 2500  # instructions of a module's float step on the Cortex-M4F, a 7-joint chain


def modular(chain, **bus):
    return with_overrides(chain, {"controller": {"layout": "modules"}, "bus": {"kind": "can-fd", **bus}})


@pytest.fixture(scope="module")
def example():
    return modular(load(EXAMPLE))


@pytest.fixture(scope="module")
def reports():
    """target_test of a chain's nodes per precision and target, run once for the tests that read it."""
    done: dict = {}

    def get(chain, precision="float", target="cortex-m4"):
        key = (chain.name, chain.n, precision, target)
        if key not in done:
            done[key] = target_test(chain, precision, target_name=target)
        return done[key]

    return get


def test_the_module_layout_writes_every_nodes_programs_for_its_target(example):
    """modules/target/ holds a test and a processor-in-the-loop program per node, the recorded
    inputs and the target's platform files, the same bytes each time; the central target/ is as
    without the module layout."""
    files = generated_files(example, "float")
    ours = {f for f in files if f.startswith(f"{SUBFOLDER}/")}
    programs = {f"{SUBFOLDER}/{node}_{kind}.c" for node in NODES for kind in ("test", "pil")}
    family = {f"{SUBFOLDER}/{f}" for f in ("platform.h", "startup.c", "link.ld")}
    assert ours == programs | family | {f"{SUBFOLDER}/Makefile", f"{SUBFOLDER}/paper_2dof_node_inputs.h"}
    assert files == generated_files(example, "float")
    assert "arm-none-eabi-gcc" in files[f"{SUBFOLDER}/Makefile"] and "SysTick" in files[f"{SUBFOLDER}/platform.h"]
    central = generated_files(load(EXAMPLE), "float")
    assert all(files[f] == text for f, text in central.items() if f.startswith("target/"))
    rv = node_target_sources(example, "float", TARGETS["rv32imafc"])
    assert f"{SUBFOLDER}/startup.c" not in rv and "-march=rv32imafc" in rv[f"{SUBFOLDER}/Makefile"]
    # every node program includes its own node's header and no other node's
    for node in NODES:
        text = files[f"{SUBFOLDER}/{node}_test.c"]
        assert f'#include "{node}.h"' in text
        assert not any(f'#include "{other}.h"' in text for other in NODES if other != node)


def _symbols(nm: str, elf: Path) -> set[str]:
    out = subprocess.run([nm, "--defined-only", str(elf)], capture_output=True, text=True, check=True).stdout
    return {line.split()[-1] for line in out.splitlines() if line.strip()}


@pytest.mark.parametrize("precision", ["float", pytest.param("double", marks=pytest.mark.slow)])
@pytest.mark.parametrize("name", EVERY_TARGET)
def test_every_node_builds_alone_for_every_target(tmp_path, example, name, precision):
    """`make` and `make pil` in modules/target/ with the strict flags (warnings as errors): one
    program per node, which holds that node's functions and no other node's."""
    t = TARGETS[name]
    generate_folder(example, tmp_path / "g", precision=precision, target_name=name)
    where = build_node_programs(tmp_path / "g", precision, t.cc, "all")
    build_node_programs(tmp_path / "g", precision, t.cc, "pil")
    nm = t.cc.removesuffix("gcc") + "nm"
    for node in NODES:
        for kind in ("test", "pil"):
            symbols = _symbols(nm, where / f"{node}_{kind}.elf")
            assert f"{node}_step" in symbols and f"{node}_receive" in symbols, (node, kind)
            assert not any(f"{other}_step" in symbols for other in NODES if other != node), (node, kind)


@pytest.fixture(scope="module")
def host_outputs(tmp_path_factory, example):
    """What each node's test program printed, built for the host (no emulator)."""
    folder = tmp_path_factory.mktemp("host")
    files = generated_files(example, "float", target_name=host_target())
    for rel, text in files.items():
        if rel.startswith("modules/"):
            (folder / rel).parent.mkdir(parents=True, exist_ok=True)
            (folder / rel).write_text(text)
    where = build_node_programs(folder, "float", host_compiler())
    return {node: parse_node_output(_run_host(where / f"{node}_test.elf", 60.0)) for node in NODES}


def test_the_test_programs_exercise_the_bus_faults(host_outputs):
    """Halfway a message arrives corrupted (BAD_CRC, 3) before the intact one, then one twice (STALE,
    4); every step is OK and the STATE bytes carry the recorded q, qd; the counters saw the one."""
    half = CTRL_STEPS // 2
    for node, out in host_outputs.items():
        codes = {int(p[0]): [int(c) for c in p[1:]] for p in out["rx"]}
        head = node.endswith("_head")
        corrupt, repeat = (codes[half][1:], codes[half + 1][1:]) if head else (codes[half], codes[half + 1])
        assert 3 in corrupt and 4 in repeat, node
        assert all(c == 0 for k, cs in codes.items() if k not in (half, half + 1) for c in (cs[1:] if head else cs))
        assert all(int(p[1]) == 0 for p in out["step"]), node
        assert out["counters"][0] == 1 and len(out["step"]) == CTRL_STEPS
    assert len(host_outputs["paper_2dof_module2"]["sense"][0]) == 2 + 14  # k, status, the 14 bytes (float)


def test_a_difference_from_the_host_build_is_a_mismatch(host_outputs):
    """The comparison is not vacuous: a real beyond the bound, a receive code or a STATE byte
    changed, a missing step each fail and say where."""
    want = host_outputs["paper_2dof_module2"]
    same = compare_node("m2", "module 2", False, 2, want, want, "float", 1e-4)
    assert same.ok and same.exact_ok
    got = {k: [list(p) for p in v] if k in ("sense", "rx", "step") else v for k, v in want.items()}
    size = max(abs(float(p[3])) for p in want["step"])
    got["step"][100][3] = repr(float(got["step"][100][3]) + 1e-3 * size)  # tau, ten times its bound off
    bad = compare_node("m2", "module 2", False, 2, got, want, "float", 1e-4)
    assert not bad.ok and bad.exact_ok and "step 100" in next(r.worst for r in bad.rows if not r.ok)
    for tag, i in (("rx", 7), ("sense", 9)):  # its last receive code, its CRC's high byte
        got = {k: [list(p) for p in v] if k in ("sense", "rx", "step") else v for k, v in want.items()}
        got[tag][i][-1] = str(int(got[tag][i][-1]) ^ 1)
        report = compare_node("m2", "module 2", False, 2, got, want, "float", 1e-4)
        assert not report.exact_ok and f"{tag} of period {i}" in report.exact_diff
    got = {**want, "step": want["step"][:-1]}
    assert not compare_node("m2", "module 2", False, 2, got, want, "float", 1e-4).ok
    head = host_outputs["paper_2dof_head"]
    got = {k: [list(p) for p in v] if k in ("sense", "rx", "step") else v for k, v in head.items()}
    size = max(abs(float(p[8])) for p in head["step"])
    got["step"][50][8] = repr(float(got["step"][50][8]) + 1e-3 * size)  # module 1's qdd_d
    report = compare_node("h", "the head", True, 2, got, head, "float", 1e-4, wn=1.0)
    assert [r.function for r in report.rows if not r.ok] == ["TARGET qdd_d"]


@pytest.mark.target
@pytest.mark.slow
@needs_target("cortex-m4")
def test_every_node_on_the_m4_is_its_host_build(tmp_path, example, reports):
    report = reports(example)
    assert isinstance(report, NodesReport) and report.ok, report.table()
    assert [n.label for n in report.nodes] == ["the head", "module 1", "module 2"]
    for node in report.nodes:
        assert set(node.footprint) == {f"modules/{node.stem}.c", f"modules/{node.stem}_model.c"}
        assert node.flash > 1024 and 128 < node.stack_bytes < 4096 and node.state_bytes > 100
        assert 500 < node.step_cost < node.period_cost, node  # a period: sense and receive besides the step
    head, m1, m2 = report.nodes
    assert head.step_cost > m1.step_cost and m2.period_cost > m1.period_cost  # module 2 hears more
    assert report.fits and report.warnings == []
    table = report.table()
    assert "instr./step" in table and "module 2" in table and "statuses, receive codes" in table
    assert report.cost_per_step == head.step_cost


@pytest.mark.target
@pytest.mark.slow
@needs_target("cortex-m4")
def test_a_seven_joint_chains_modules_step_in_under_2500_instructions_on_the_m4(reports):
    """The module's own law is small: its memberships, the 25 rules, C_i, the IDC from its
    parents, the limits. Instruction counts under -icount are repeatable: a test, not a benchmark."""
    report = reports(modular(random_chain(7, 0), kind="ethercat"))
    assert report.ok, report.table()
    modules = report.nodes[1:]
    assert len(modules) == 7 and all(m.step_cost < MODULE_STEP_BUDGET for m in modules), report.footprint_table()
    # the IDC from more parents costs more: the step grows along the chain
    assert all(a.step_cost < b.step_cost for a, b in zip(modules, modules[1:]))


@pytest.mark.target
@pytest.mark.slow
@pytest.mark.parametrize("name", EVERY_TARGET)
def test_every_target_runs_every_node_as_its_host_build(example, reports, name):
    report = reports(example, "float", name)
    assert report.ok, report.table()
    assert report.target == name and len(report.nodes) == 3
    assert all(node.step_cost > 100 for node in report.nodes), report.footprint_table()


@pytest.mark.target
@pytest.mark.slow
@pytest.mark.parametrize("name", [pytest.param(n, marks=needs_target(n)) for n in ("cortex-m4", "cortex-m7")])
def test_the_double_build_of_every_node_is_its_host_build(example, reports, name):
    report = reports(example, "double", name)
    assert report.ok, report.table()


@pytest.mark.target
@pytest.mark.slow
@needs_target("cortex-m3")
def test_a_slow_clock_is_named_per_node(example, reports):
    """The soft-float M3: a warning names each node whose calls of a period exceed T_s at the clock."""
    from dataclasses import replace

    report = reports(example, "float", "cortex-m3")
    assert report.ok and report.fits, report.table()
    slow = replace(report, clock_hz=0.5 * report.nodes[0].period_cost / report.sample_period)
    assert not slow.fits and any(w.startswith("the head: its calls of a period take") for w in slow.warnings)


@pytest.mark.target
@pytest.mark.slow
@needs_target("cortex-m4")
def test_target_test_cli_prints_every_nodes_footprint(tmp_path):
    cfg = tmp_path / "robot.toml"
    cfg.write_text(EXAMPLE.read_text() + '\n[controller]\nlayout = "modules"\n\n[bus]\nkind = "can-fd"\n')
    r = run_cli("target-test", cfg, "--target", "cortex-m4", "--precision", "float", "--keep", tmp_path / "keep")
    assert r.returncode == 0, r.stdout + r.stderr
    for label in ("the head", "module 1", "module 2"):
        assert any(line.startswith(label) and "yes" in line for line in r.stdout.splitlines()), r.stdout
    assert "target outputs agree with the reference (cortex-m4)" in r.stdout
    kept = tmp_path / "keep" / "float" / SUBFOLDER
    out = parse_node_output(run_on_qemu(kept / "paper_2dof_module1_test.elf", 60.0, "cortex-m4"))
    assert len(out["step"]) == CTRL_STEPS and np.isfinite([float(p[3]) for p in out["step"]]).all()
    shutil.rmtree(tmp_path / "keep")
