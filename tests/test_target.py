"""The generated code on every target (mrmgen.targets, under QEMU): same outputs as the reference, small."""

from __future__ import annotations

import os
import shutil
import subprocess
from dataclasses import replace
from pathlib import Path

import pytest
from conftest import EXAMPLE, needs_target, run_cli, without_tools

from mrmgen.codegen.folder import generate_folder
from mrmgen.config import load
from mrmgen.runtime.build import BuildError, build_folder, library_sources
from mrmgen.runtime.testdata.chains import random_chain
from mrmgen.runtime.validation.target import TargetReport, precision_advice, target_test
from mrmgen.targets import TARGETS

EVERY_TARGET = [pytest.param(name, marks=needs_target(name)) for name in TARGETS]


@pytest.fixture(scope="module")
def float_folder(tmp_path_factory):
    """The example's float folder, generated once; tests build copies of it."""
    return generate_folder(load(EXAMPLE), tmp_path_factory.mktemp("float") / "g", precision="float").path


def copy_of(folder, tmp_path):
    return Path(shutil.copytree(folder, tmp_path / "g"))


@pytest.fixture(scope="module")
def example_reports():
    """target_test of the example per precision and target, run once for the tests that read it."""
    reports = {}

    def get(precision, target="cortex-m4"):
        if (precision, target) not in reports:
            reports[precision, target] = target_test(load(EXAMPLE), precision, target_name=target)
        return reports[precision, target]

    return get


@pytest.mark.target
@pytest.mark.slow
@needs_target("cortex-m4")
@pytest.mark.parametrize("precision", ["double", "float"])
def test_example_on_target_matches_reference(example_reports, precision):
    report = example_reports(precision)
    assert report.ok, report.table()
    assert {r.function for r in report.rows} >= {"paper_2dof_idc", "paper_2dof_jacobian", "controller tau"}
    assert report.instructions_per_step > 1000
    # the timing check of docs/safety.md on the measured count: within T_s at 168 MHz, and a
    # warning naming the numbers at a clock too slow for it
    assert report.clock_hz == 168e6 and report.warnings == [], report.warnings
    slow = replace(report, clock_hz=0.5 * report.instructions_per_step / report.sample_period)
    assert len(slow.warnings) == 1 and f"{report.instructions_per_step:.0f} cycles" in slow.warnings[0]
    assert "more than the sample period T_s = 1 ms" in slow.warnings[0]


@pytest.mark.target
@pytest.mark.slow
@pytest.mark.parametrize("precision", ["double", "float"])
@pytest.mark.parametrize("name", EVERY_TARGET)
def test_every_target_runs_the_example_as_the_reference(example_reports, name, precision):
    """Each target builds the test program, runs it on its emulator and agrees with the reference;
    the report holds flash, RAM, stack and the cost per step in the target's own unit, and the
    timing check uses the target's own clock."""
    t = TARGETS[name]
    report = example_reports(precision, name)
    assert report.ok, report.table()
    assert report.target == name and report.clock_hz == t.clock_hz
    flash = sum(s["text"] + s["data"] for s in report.footprint.values())
    assert set(report.footprint) == {"paper_2dof_model.c", "paper_2dof_controller.c"} and flash > 4096
    assert 256 < report.step_stack_bytes < 8192 and report.state_bytes > 256
    # a 2-joint step is thousands of instructions on every target (hundreds of ns on none)
    assert report.cost_per_step > 1000, report.table()
    assert f"{t.unit} per controller step: {report.cost_per_step:.0f}" in report.table()
    assert (report.instructions_per_step == report.cost_per_step) == t.counts_cycles
    assert bool(report.warnings) != report.fits
    # at a clock (or with a step) too slow for T_s the warning names the target's numbers
    if t.counts_cycles:
        slow = replace(report, clock_hz=0.5 * report.cost_per_step / report.sample_period)
        assert f"{report.cost_per_step:.0f} cycles" in slow.warnings[0]
    else:  # twice T_s of emulated time
        slow = replace(report, cost_per_step=2e9 * report.sample_period)
        assert "2000 us of emulated time" in slow.warnings[0]
    assert len(slow.warnings) == 1 and "more than the sample period T_s = 1 ms" in slow.warnings[0]
    # a double step that misses T_s gets advice: float, or a target whose FPU computes double
    advice = precision_advice([report])
    assert bool(advice) == (precision == "double" and not report.fits), advice
    if advice and t.fpu != "double":
        assert "--precision float" in advice[0] and "--target cortex-m7" in advice[0], advice


@pytest.mark.target
@pytest.mark.slow
@needs_target("cortex-m4")
def test_seven_joint_chain_on_target_float():
    report = target_test(random_chain(7, 3, name="arm7"), "float")
    assert report.ok, report.table()


@pytest.mark.target
@pytest.mark.slow
@needs_target("cortex-m4")
def test_two_joint_float_controller_fits_the_budget(example_reports):
    """Target: < 16 KiB flash, < 2 KiB RAM for the 2-joint float controller on Cortex-M4.
    Sizes are deterministic for a given compiler, so this is a test, not a benchmark."""
    report = example_reports("float")
    flash = sum(s["text"] + s["data"] for s in report.footprint.values())
    ram = sum(s["data"] + s["bss"] for s in report.footprint.values()) + report.state_bytes + report.step_stack_bytes
    assert flash < 16 * 1024, report.footprint
    assert ram < 2 * 1024, (report.footprint, report.state_bytes, report.step_stack_bytes)


@needs_target("cortex-m4")
def test_cross_build_static_library(tmp_path, float_folder):
    folder = copy_of(float_folder, tmp_path)
    lib = build_folder(folder, target="cortex-m4")
    assert lib.exists()
    # every object of the library is Cortex-M4F code: ARMv7E-M, Thumb-2, single-precision FPv4
    # with the hard-float calling convention (what -mcpu=cortex-m4 -mfpu=fpv4-sp-d16 -mfloat-abi=hard make)
    attrs = subprocess.run(["arm-none-eabi-readelf", "-A", str(lib)], capture_output=True, text=True).stdout
    members = attrs.split("File: ")[1:]
    assert len(members) == len(library_sources(folder)), attrs
    for member in members:
        for tag in (
            "Tag_CPU_arch: v7E-M",
            "Tag_CPU_arch_profile: Microcontroller",
            "Tag_THUMB_ISA_use: Thumb-2",
            "Tag_FP_arch: VFPv4-D16",
            "Tag_ABI_HardFP_use: SP only",
            "Tag_ABI_VFP_args: VFP registers",
        ):
            assert tag in member, member


@pytest.mark.parametrize("name", EVERY_TARGET)
def test_cross_build_every_target(tmp_path, float_folder, name):
    """`mrmgen build DIR --target T` makes the static library with T's compiler: the target's
    own binutils read every member."""
    folder = copy_of(float_folder, tmp_path)
    lib = build_folder(folder, target=name)
    out = subprocess.run([TARGETS[name].size, str(lib)], capture_output=True, text=True)
    assert out.returncode == 0 and len(out.stdout.splitlines()) == 1 + len(library_sources(folder)), out


def test_targets_cli_lists_every_target():
    r = run_cli("targets")
    assert r.returncode == 0, r.stderr
    rows = {line.split()[0]: line for line in r.stdout.splitlines()[1:]}
    assert list(rows) == list(TARGETS) and "(default)" in rows["cortex-m4"]
    for name, t in TARGETS.items():
        assert t.board in rows[name] and f"{t.clock_hz / 1e6:g} MHz" in rows[name] and t.counter in rows[name]


def test_folder_holds_every_toolchain_file_and_the_named_target_program(tmp_path):
    """Every folder has each target's CMake toolchain file; target/ is the named target's test
    program (its family's startup and platform header), the same bytes each time."""
    from mrmgen.codegen.folder import generated_files

    chain = load(EXAMPLE)
    default = generated_files(chain, "float")
    assert {f"{n}.cmake" for n in TARGETS} <= set(default)
    rv = generated_files(chain, "float", target_name="rv32imafc")
    assert rv == generated_files(chain, "float", target_name="rv32imafc")
    assert "target/startup.c" in default and "target/startup.c" not in rv
    assert "mcycle" in rv["target/platform.h"] and "SysTick" in default["target/platform.h"]
    assert "-march=rv32imafc" in rv["target/Makefile"] and '"target": "rv32imafc"' in rv["manifest.json"]
    assert {k: v for k, v in rv.items() if not k.startswith("target/") and k != "manifest.json"} == {
        k: v for k, v in default.items() if not k.startswith("target/") and k != "manifest.json"
    }


def test_generate_for_another_target_replaces_the_target_folder(tmp_path):
    out = tmp_path / "g"
    r = run_cli("generate", EXAMPLE, "-o", out)
    assert r.returncode == 0 and (out / "target" / "link.ld").is_file(), r.stderr
    r = run_cli("generate", EXAMPLE, "-o", out, "--target", "rv32imafc")
    assert r.returncode == 0, r.stderr
    assert not (out / "target" / "link.ld").exists() and not (out / "target" / "startup.c").exists()
    assert "mcycle" in (out / "target" / "platform.h").read_text()


def test_precision_advice_names_float_and_a_double_fpu():
    """A double step over T_s (the M4's measured 148,231 instructions at 100 MHz) is told to use
    the float build, whose measured cost is quoted when it fits, or a double-precision FPU."""
    double = TargetReport("arm", "double", cost_per_step=148231.0, clock_hz=100e6, sample_period=1e-3)
    single = TargetReport("arm", "float", cost_per_step=6195.0, clock_hz=100e6, sample_period=1e-3)
    (advice,) = precision_advice([double, single])
    assert "the float build fits: 6195 instructions per step" in advice and "--target cortex-m7" in advice
    assert precision_advice([single]) == [] and precision_advice([replace(double, clock_hz=200e6)]) == []


@pytest.mark.parametrize("name", EVERY_TARGET)
def test_cmake_toolchain_file_builds(tmp_path, float_folder, name):
    if not shutil.which("cmake"):
        pytest.skip("cmake not installed")
    folder = copy_of(float_folder, tmp_path)
    build = tmp_path / "b"
    r = subprocess.run(
        [
            "cmake",
            "-S",
            str(folder),
            "-B",
            str(build),
            f"-DCMAKE_TOOLCHAIN_FILE={name}.cmake",
            "-DCMAKE_BUILD_TYPE=Release",
        ],
        capture_output=True,
        text=True,
        cwd=folder,
    )
    assert r.returncode == 0, r.stdout + r.stderr
    r = subprocess.run(["cmake", "--build", str(build)], capture_output=True, text=True)
    assert r.returncode == 0, r.stdout + r.stderr
    assert (build / "libpaper_2dof.a").exists()


def test_missing_cross_toolchain_names_debian_package(tmp_path):
    folder = generate_folder(load(EXAMPLE), tmp_path / "g").path
    path = os.environ["PATH"]
    try:
        os.environ["PATH"] = str(tmp_path / "nowhere")
        with pytest.raises(BuildError, match="gcc-arm-none-eabi"):
            build_folder(folder, target="cortex-m4")
    finally:
        os.environ["PATH"] = path


def test_build_cli_reports_missing_toolchain_with_exit_3(tmp_path):
    folder = generate_folder(load(EXAMPLE), tmp_path / "g").path
    r = run_cli("build", folder, "--target", "cortex-m4", env=without_tools())
    assert r.returncode == 3 and "apt-get install" in r.stderr and "Traceback" not in r.stderr


def test_target_test_cli_names_the_packages_of_a_missing_target_toolchain(tmp_path):
    r = run_cli("target-test", EXAMPLE, "--target", "rv32imafc", env=without_tools())
    assert r.returncode == 3 and "Traceback" not in r.stderr, r.stderr
    assert "apt-get install gcc-riscv64-unknown-elf picolibc-riscv64-unknown-elf" in r.stderr, r.stderr


@pytest.mark.target
@pytest.mark.slow
@needs_target("cortex-m4")
def test_target_test_cli():
    r = run_cli("target-test", EXAMPLE, "--precision", "float", "--clock-hz", "4e6")
    assert r.returncode == 0, r.stdout + r.stderr
    assert "instructions per controller step" in r.stdout and "at 4 MHz: at least" in r.stdout
    # ~6,200 instructions at 4 MHz: ~1.5 ms, longer than T_s = 1 ms (a warning, not a failure)
    assert "mrmgen: warning: paper_2dof (float): one controller step takes at least" in r.stderr
