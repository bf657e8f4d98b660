"""The generated code on a Cortex-M4 (QEMU mps2-an386): same outputs as the reference, small."""

from __future__ import annotations

import os
import shutil
import subprocess
from dataclasses import replace

import pytest
from conftest import EXAMPLE, run_cli

from mrmgen.codegen.folder import generate_folder
from mrmgen.config import load
from mrmgen.runtime.build import BuildError, build_folder, library_sources
from mrmgen.runtime.testdata.chains import random_chain
from mrmgen.runtime.validation.target import target_test

needs_target = pytest.mark.skipif(
    not (shutil.which("arm-none-eabi-gcc") and shutil.which("qemu-system-arm")),
    reason="needs gcc-arm-none-eabi, libnewlib-arm-none-eabi and qemu-system-arm (.ci/install)",
)


@pytest.fixture(scope="module")
def example_reports():
    """target_test of the example per precision, run once for the tests that read its report."""
    reports = {}

    def get(precision):
        if precision not in reports:
            reports[precision] = target_test(load(EXAMPLE), precision)
        return reports[precision]

    return get


@pytest.mark.target
@pytest.mark.slow
@needs_target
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
@needs_target
def test_seven_joint_chain_on_target_float():
    report = target_test(random_chain(7, 3, name="arm7"), "float")
    assert report.ok, report.table()


@pytest.mark.target
@pytest.mark.slow
@needs_target
def test_two_joint_float_controller_fits_the_budget(example_reports):
    """Target: < 16 KiB flash, < 2 KiB RAM for the 2-joint float controller on Cortex-M4.
    Sizes are deterministic for a given compiler, so this is a test, not a benchmark."""
    report = example_reports("float")
    flash = sum(s["text"] + s["data"] for s in report.footprint.values())
    ram = sum(s["data"] + s["bss"] for s in report.footprint.values()) + report.state_bytes + report.step_stack_bytes
    assert flash < 16 * 1024, report.footprint
    assert ram < 2 * 1024, (report.footprint, report.state_bytes, report.step_stack_bytes)


@needs_target
def test_cross_build_static_library(tmp_path):
    folder = generate_folder(load(EXAMPLE), tmp_path / "g", precision="float").path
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


@needs_target
def test_cmake_toolchain_file_builds(tmp_path):
    if not shutil.which("cmake"):
        pytest.skip("cmake not installed")
    folder = generate_folder(load(EXAMPLE), tmp_path / "g", precision="float").path
    build = tmp_path / "b"
    r = subprocess.run(
        [
            "cmake",
            "-S",
            str(folder),
            "-B",
            str(build),
            "-DCMAKE_TOOLCHAIN_FILE=cortex-m4.cmake",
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
    import sys

    env = dict(os.environ, PATH=os.path.dirname(sys.executable))
    r = subprocess.run(
        [sys.executable, "-m", "mrmgen.cli", "build", str(folder), "--target", "cortex-m4"],
        capture_output=True,
        text=True,
        env=env,
    )
    assert r.returncode == 3 and "apt-get install" in r.stderr and "Traceback" not in r.stderr


@pytest.mark.target
@pytest.mark.slow
@needs_target
def test_target_test_cli():
    r = run_cli("target-test", EXAMPLE, "--precision", "float", "--clock-hz", "4e6")
    assert r.returncode == 0, r.stdout + r.stderr
    assert "instructions per controller step" in r.stdout and "at 4 MHz: at least" in r.stdout
    # ~6,200 instructions at 4 MHz: ~1.5 ms, longer than T_s = 1 ms (a warning, not a failure)
    assert "mrmgen: warning: paper_2dof (float): one controller step takes at least" in r.stderr
