"""The target test program builds with the library's strict flags (warnings as errors)."""

from __future__ import annotations

import shutil
import subprocess

import pytest

from mrmgen.codegen.folder import generate_folder
from mrmgen.runtime.testdata.chains import random_chain
from mrmgen.runtime.validation.target import build_target_program
from mrmgen.toolchain import strict

needs_cross = pytest.mark.skipif(
    not shutil.which("arm-none-eabi-gcc"), reason="needs gcc-arm-none-eabi, libnewlib-arm-none-eabi (.ci/install)"
)


@needs_cross
@pytest.mark.parametrize("precision", ["double", "float"])
def test_target_program_builds_warning_free_with_strict_flags(tmp_path, precision):
    folder = generate_folder(random_chain(2, 5, name="tt"), tmp_path / "gen", precision=precision).path
    makefile = (folder / "target" / "Makefile").read_text()
    assert " ".join(strict(precision)) in makefile
    # the folder's own Makefile, as a user runs it: no warning at all (CasADi's casadi_int work arrays)
    r = subprocess.run(["make", "-s", "-C", str(folder / "target")], capture_output=True, text=True)
    assert r.returncode == 0 and "warning" not in r.stderr, r.stderr
    assert build_target_program(folder, precision).is_file()


@needs_cross
def test_target_build_driver_passes_werror(tmp_path):
    """Even a Makefile edited down to no warning flags is built with -Werror by target-test."""
    folder = generate_folder(random_chain(1, 2, name="tw"), tmp_path / "gen").path
    mk = folder / "target" / "Makefile"
    mk.write_text(mk.read_text().replace("WARN    :=", "WARN    := -Wno-everything-here #"))
    test_c = folder / "target" / "target_test.c"
    test_c.write_text(test_c.read_text().replace("casadi_int iw[", "int iw["))
    from mrmgen.errors import BuildError

    with pytest.raises(BuildError, match="incompatible-pointer-types"):
        build_target_program(folder, "double")
