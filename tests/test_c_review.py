"""The generated C as an embedded reviewer reads it: a prototype for every external symbol, and
cppcheck with its MISRA C:2012 addon, whose findings must be the deviations docs/misra.md keeps."""

from __future__ import annotations

import re
import shutil
import subprocess

import pytest
from conftest import EXAMPLE, ROOT

from mrmgen.codegen.folder import generate_folder
from mrmgen.config import load
from mrmgen.runtime.build import library_sources
from mrmgen.runtime.testdata.chains import random_chain
from mrmgen.toolchain import strict

VARIANTS = {
    "paper double": (lambda: load(EXAMPLE), "double"),
    "paper float": (lambda: load(EXAMPLE), "float"),
    "rnd7 float": (lambda: random_chain(7, 0), "float"),
}


@pytest.fixture(scope="module")
def folders(tmp_path_factory):
    out = {}
    for key, (chain, precision) in VARIANTS.items():
        out[key] = generate_folder(chain(), tmp_path_factory.mktemp(key.replace(" ", "_")), precision=precision).path
    return out


@pytest.mark.parametrize("cc", ["gcc", "clang"])
@pytest.mark.parametrize("key", list(VARIANTS))
def test_every_external_symbol_has_a_prototype(folders, key, cc):
    if shutil.which(cc) is None:
        pytest.skip(f"{cc} not installed")
    folder = folders[key]
    for src in library_sources(folder):
        cmd = [cc, *strict(VARIANTS[key][1]), "-Wmissing-prototypes", f"-I{folder}", "-c", str(src), "-o", "/dev/null"]
        r = subprocess.run(cmd, capture_output=True, text=True)
        assert r.returncode == 0 and r.stderr == "", r.stderr


def test_status_codes_are_an_enum_and_the_state_uses_its_macros(folders):
    header = (folders["rnd7 float"] / "rnd_controller.h").read_text()
    assert re.search(r"typedef enum rnd_ctrl_status \{[^}]*RND_CTRL_OK = 0,", header)
    assert "\nint rnd_ctrl_step(" in header  # docs/reference/c-api.md: step returns int, the enum's value
    state = header[header.index("typedef struct rnd_ctrl_state") : header.index("} rnd_ctrl_state;")]
    assert "[RND_CTRL_N]" in state and "[RND_CTRL_IMPEDANCE_RULES]" in state and "[RND_CTRL_INTENTION_RULES]" in state
    assert not re.search(r"\[(7|25|\d{2,})\]", state), state  # no literal sizes


def _deviations() -> dict[str, set[str]]:
    """docs/misra.md's table: rule -> the files ('model', 'controller') it is kept for."""
    table = {}
    for line in (ROOT / "docs" / "misra.md").read_text().splitlines():
        m = re.match(r"\| (\d+\.\d+) \| \w+ \| ([a-z, ]+) \|", line)
        if m:
            table[m.group(1)] = {f.strip() for f in m.group(2).split(",")}
    return table


@pytest.mark.slow
@pytest.mark.skipif(shutil.which("cppcheck") is None, reason="needs cppcheck (.ci/install)")
@pytest.mark.parametrize("key", list(VARIANTS))
def test_cppcheck_and_misra_findings_are_the_documented_deviations(folders, key):
    folder = folders[key]
    kept = _deviations()
    assert len(kept) >= 10  # the table was read
    for src in library_sources(folder):
        kind = "model" if src.name.endswith("_model.c") else "controller"
        r = subprocess.run(
            [
                "cppcheck",
                "--std=c99",
                "--enable=warning,portability",
                "--addon=misra",
                "--quiet",
                f"-I{folder}",
                str(src),
            ],
            capture_output=True,
            text=True,
        )
        findings = re.findall(r"^(\S+?):\d+:\d+: (\w+): .*\[([\w.-]+)\]$", r.stderr, re.M)
        assert findings or r.returncode == 0, r.stderr
        other = [f for f in findings if not f[2].startswith("misra-c2012-")]
        assert other == [], other  # cppcheck's own checks: nothing
        for file, _, rule in findings:
            kind = "model" if "_model." in file else "controller"  # a header's finding counts for it
            number = rule.removeprefix("misra-c2012-")
            assert kind in kept.get(number, set()), f"{file}: MISRA C:2012 rule {number} is not a documented deviation"
