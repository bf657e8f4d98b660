"""The README and the documentation site describe the software as it is: the reference pages are
what the code produces, and every README snippet runs as written."""

from __future__ import annotations

import re
import subprocess
import sys
import tomllib

import pytest
from conftest import ROOT, build_site, repo_env, run_cli

from mrmgen import reference_docs

README = (ROOT / "README.md").read_text(encoding="utf-8")


def _blocks(text: str, lang: str) -> list[str]:
    return re.findall(rf"^```{lang}\n(.*?)^```", text, flags=re.S | re.M)


def test_reference_pages_equal_what_the_code_produces():
    stale = [
        name
        for name, text in reference_docs.pages().items()
        if (ROOT / "docs" / "reference" / name).read_text(encoding="utf-8") != text
    ]
    assert not stale, f"docs/reference/{stale} differ from the code: run `python -m mrmgen.reference_docs`"


def test_cli_reference_describes_every_argument_of_every_verb():
    page = reference_docs.cli()
    for name, verb in reference_docs._subparsers(__import__("mrmgen.cli").cli.parser()).choices.items():
        assert f"## {name}\n" in page
        for action in verb._actions:
            assert action.help, f"{name}: {action.dest} has no help text"


def test_key_reference_escapes_the_pipes_of_its_cells():
    page = reference_docs.configuration_keys()
    rows = [line for line in page.splitlines() if line.startswith("| `")]
    assert rows and all(len(re.split(r"(?<!\\)\|", r)) == 7 for r in rows)  # 5 cells, 6 bars


def test_readme_is_short_and_starts_with_the_two_setup_commands():
    assert len(README) <= 12_000
    assert README.startswith(
        "# mrmgen\n\n```sh\n"
        "bash .ci/install && mrmgen run examples/paper_2dof.toml -o out/paper_2dof\n"
        "bash .ci/install && python3 -m pytest -q\n```\n"
    )
    for history in ("this round", "issue ", "bbc2023", "before /"):
        assert history not in README


def test_readme_configuration_is_the_bundled_examples_first_joint(tmp_path):
    from mrmgen import load

    (toml,) = _blocks(README, "toml")
    tomllib.loads(toml)
    (tmp_path / "arm.toml").write_text(toml, encoding="utf-8")
    shown, bundled = load(tmp_path / "arm.toml"), load(ROOT / "examples" / "paper_2dof.toml")
    assert shown.joints[0] == bundled.joints[0]
    assert shown.tool_xyz == bundled.tool_xyz


@pytest.mark.slow
def test_readme_python_snippet_runs_as_a_script(tmp_path):
    """In a script file, where Dask's workers import the main module again."""
    (snippet,) = _blocks(README, "python")
    (tmp_path / "examples").symlink_to(ROOT / "examples")
    (tmp_path / "tour.py").write_text(snippet, encoding="utf-8")
    done = subprocess.run(
        [sys.executable, "tour.py"], cwd=tmp_path, env=repo_env(), capture_output=True, text=True, timeout=600
    )
    assert done.returncode == 0, done.stderr[-3000:]
    assert "accepted" in done.stdout
    # every sample judged (a run shorter than the motion ramp judged none and printed "0 of 4")
    assert re.fullmatch(r"[1-4] of 4 accepted", done.stdout.splitlines()[-1]), done.stdout[-500:]
    assert (tmp_path / "out" / "tour" / "campaign" / "results.parquet").exists()
    assert "Traceback" not in done.stderr


@pytest.mark.slow
def test_readme_run_output_is_what_run_prints(tmp_path):
    """The README's `mrmgen run` lines, with its output folder, are lines the command prints."""
    (shown,) = [b for b in _blocks(README, "text") if b.startswith("[1/5]")]
    done = run_cli("run", "examples/paper_2dof.toml", "-o", tmp_path / "o", cwd=ROOT, env=repo_env(), timeout=600)
    assert done.returncode == 0, done.stderr

    def timeless(text: str) -> list[str]:  # a stage's seconds vary from run to run
        return re.sub(r"\(\d+\.\d+ s\)", "(s)", text).splitlines()

    printed = timeless(done.stdout.replace(str(tmp_path / "o"), "out/paper_2dof"))
    for line in timeless(shown):
        if line.strip() != "...":
            assert line in printed, line


@pytest.mark.slow
@pytest.mark.target
def test_api_tour_runs_every_call(tmp_path):
    done = subprocess.run(
        [sys.executable, str(ROOT / "examples" / "api_tour.py"), "--keep", str(tmp_path)],
        env=repo_env(),
        capture_output=True,
        text=True,
        timeout=900,
    )
    assert done.returncode == 0, done.stderr[-3000:]
    for call in (
        "load",
        "derive",
        "generate",
        "build",
        "verify",
        "target_test",
        "simulate",
        "campaign",
        "assemble",
        "import_urdf",
        "identify",
        "run",
    ):
        assert f"[{call}]" in done.stdout, call
    assert done.stdout.rstrip().endswith("done")


def test_the_site_builds_with_warnings_as_errors(tmp_path):
    pytest.importorskip("mkdocs", reason="the docs extra: pip install -e '.[docs]'")
    done = build_site(tmp_path / "site")
    assert done.returncode == 0, done.stderr[-3000:]
    assert (tmp_path / "site" / "reference" / "cli" / "index.html").exists()
