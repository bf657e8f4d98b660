"""Every command block of the tutorials and how-to guides runs, in a scratch folder holding a copy
of the bundled examples, so that a page cannot drift from the command line.

The pages are those under "Tutorials" and "How-to guides" in mkdocs.yml. A command block is a
fenced ```sh block; it runs under bash with `set -e`, one scratch folder per page, the page's
blocks in order (a block runs the quick blocks before it first, a slow block every block before
it). An HTML comment right before a block says how, `;` between the words:

    <!-- docs-test: slow -->                   long: marked slow
    <!-- docs-test: target cortex-m4 -->       needs that target's compiler and emulator
    <!-- docs-test: exit 1 -->                 the status the block ends with (default 0)
    <!-- docs-test: replace "A" "B" (why) -->  run with A replaced by B (a shorter run, say)
    <!-- docs-test: skip (why) -->             not run offline, and why
    <!-- docs-test: output -->                 (a text block) lines the block before prints
    <!-- docs-test: file PATH -->              (a text or TOML block) lines of a file it wrote

In an `output` or `file` block, a line `...` stands for any lines and a line ending in ` ...`
for any line that starts with what comes before. The terminal summary says how many blocks ran.
"""

from __future__ import annotations

import os
import re
import shlex
import shutil
import subprocess
import sys
from dataclasses import dataclass, field
from pathlib import Path

import pytest
from conftest import ROOT, nav_pages, needs_target, site_config

COMMAND_LANGS = {"sh", "bash", "shell"}
#: a line starting with one of these is a command, and belongs in a command block
COMMAND_WORDS = ("mrmgen ", "python ", "python3 ", "dask ", "pip ", "mkdir ", "$ ")
MAX_LINE = 80  # a longer command line ends under the copy button (docs/stylesheets/extra.css)
TIMEOUT_S = 1800
_DIRECTIVE = re.compile(r"^<!--\s*docs-test:\s*(.*?)\s*-->$")
_FENCE = re.compile(r"^```(\S*)\s*$")


@dataclass
class Block:
    page: str
    line: int  # of the opening fence, 1-based
    lang: str
    text: str
    words: list[str] = field(default_factory=list)  # the directive's parts
    checks: list[Block] = field(default_factory=list)  # output / file blocks after it

    @property
    def id(self) -> str:
        return f"{self.page}:{self.line}"

    def directive(self, name: str) -> str | None:
        """The argument of directive `name` ("" when it has none), None when absent."""
        for w in self.words:
            head, _, rest = w.partition(" ")
            if head == name:
                return rest.strip()
        return None

    @property
    def slow(self) -> bool:
        return self.directive("slow") is not None

    @property
    def script(self) -> str:
        text = self.text
        for w in self.words:
            if w.startswith("replace "):
                old, new = re.match(r'replace\s+"([^"]*)"\s+"([^"]*)"', w).groups()  # type: ignore[union-attr]
                text = text.replace(old, new)
        return text


NAV = site_config()["nav"]
PAGES = [p for item in NAV for name, v in item.items() if name in ("Tutorials", "How-to guides") for p in nav_pages(v)]


def parse(page: str) -> list[Block]:
    """The fenced blocks of docs/`page`, each with the directive right before it."""
    lines = (ROOT / "docs" / page).read_text(encoding="utf-8").splitlines()
    blocks, words, i = [], None, 0
    while i < len(lines):
        d, fence = _DIRECTIVE.match(lines[i].strip()), _FENCE.match(lines[i])
        if d:
            words = [w.strip() for w in d.group(1).split(";") if w.strip()]
        elif fence:
            end = next(j for j in range(i + 1, len(lines)) if lines[j].startswith("```"))
            blocks.append(Block(page, i + 1, fence.group(1), "\n".join(lines[i + 1 : end]) + "\n", words or []))
            words, i = None, end
        elif lines[i].strip():
            words = None  # a directive belongs to the block right after it
        i += 1
    return blocks


def command_blocks() -> list[Block]:
    """Every command block of the pages, the output and file checks attached to the block before."""
    out: list[Block] = []
    for page in PAGES:
        last = None
        for b in parse(page):
            if b.lang in COMMAND_LANGS:
                out.append(b)
                last = b
            elif b.directive("output") is not None or b.directive("file") is not None:
                assert last is not None, f"{b.id}: an output or file check with no command block before it"
                last.checks.append(b)
    return out


BLOCKS = command_blocks()
RAN: list[str] = []  # the blocks run in this session, for the terminal summary (conftest.py)


def summary() -> str:
    skipped = [b for b in BLOCKS if b.directive("skip") is not None]
    checks = sum(len(b.checks) for b in BLOCKS if b.id in RAN)
    return (
        f"docs commands: ran {len(RAN)} of {len(BLOCKS)} command blocks of {len(PAGES)} tutorial and how-to pages "
        f"({checks} output and file checks), {len(skipped)} marked not run offline"
    )


def _params():
    for b in BLOCKS:
        marks = []
        reason = b.directive("skip")
        if reason is not None:
            marks.append(pytest.mark.skip(reason=f"{b.id}: marked not run: {reason.strip('()') or '?'}"))
        if b.slow:
            marks.append(pytest.mark.slow)
        targets = (b.directive("target") or "").split()
        if targets:
            marks += [pytest.mark.target, *(needs_target(t) for t in targets)]
        yield pytest.param(b, id=b.id, marks=marks)


class Workspace:
    """One page's scratch folder: a copy of examples/, `mrmgen` and `python3` on PATH as this
    interpreter running this checkout, and the results of the blocks run so far."""

    def __init__(self, folder: Path):
        self.folder = folder
        shutil.copytree(ROOT / "examples", folder / "examples")
        bin_ = folder.parent / f"{folder.name}-bin"
        bin_.mkdir()
        for name, args in (("mrmgen", "-m mrmgen.console"), ("python3", "")):
            shim = bin_ / name
            shim.write_text(f'#!/bin/sh\nexec {shlex.quote(sys.executable)} {args} "$@"\n')
            shim.chmod(0o755)
        self.env = {**os.environ, "PATH": f"{bin_}{os.pathsep}{os.environ['PATH']}", "PYTHONPATH": str(ROOT)}
        self.done: dict[str, subprocess.CompletedProcess] = {}

    def run(self, b: Block) -> subprocess.CompletedProcess:
        if b.id not in self.done:
            self.done[b.id] = subprocess.run(
                ["bash", "-e", "-o", "pipefail", "-c", b.script],
                cwd=self.folder,
                env=self.env,
                capture_output=True,
                text=True,
                timeout=TIMEOUT_S,
            )
            RAN.append(b.id)
        return self.done[b.id]


@pytest.fixture(scope="session")
def workspaces(tmp_path_factory):
    made: dict[str, Workspace] = {}

    def get(page: str) -> Workspace:
        if page not in made:
            made[page] = Workspace(tmp_path_factory.mktemp(page.replace("/", "-").removesuffix(".md")))
        return made[page]

    return get


def _expected(b: Block) -> int:
    return int(b.directive("exit") or 0)


def _said(b: Block, r: subprocess.CompletedProcess) -> str:
    return f"{b.id}: exit {r.returncode}\n$ {b.script}\nstdout:\n{r.stdout[-3000:]}\nstderr:\n{r.stderr[-3000:]}"


def _shown(lines: list[str], check: Block, where: str) -> None:
    """Each line of the check block is one of `lines` (`...`: any lines; `X ...`: a line that
    starts with X)."""
    have = [line.rstrip() for line in lines]
    for want in check.text.splitlines():
        want = want.rstrip()
        if not want or want.strip() == "...":
            continue
        if want.endswith(" ..."):
            ok = any(h.startswith(want[:-4]) for h in have)
        else:
            ok = want in have
        assert ok, f"{check.id}: {want!r} is not a line of {where}"


@pytest.mark.parametrize("block", list(_params()))
def test_a_command_block_runs_as_written(block: Block, workspaces):
    ws = workspaces(block.page)
    before = [
        b
        for b in BLOCKS
        if b.page == block.page
        and b.line < block.line
        and b.directive("skip") is None
        and (block.slow or not b.slow)  # a quick block never waits for a slow one
    ]
    for b in before:
        r = ws.run(b)
        assert r.returncode == _expected(b), "a block before it failed: " + _said(b, r)
    r = ws.run(block)
    assert r.returncode == _expected(block), _said(block, r)
    assert "Traceback" not in r.stderr, _said(block, r)
    for check in block.checks:
        path = check.directive("file")
        if path:
            _shown((ws.folder / path).read_text(encoding="utf-8").splitlines(), check, path)
        else:
            _shown((r.stdout + r.stderr).splitlines(), check, f"the output of {block.id}")


def test_every_command_on_the_pages_is_in_a_block_that_runs_or_says_why_not():
    """A command outside a command block, or a block marked without a reason, would be a tutorial
    the test does not check."""
    import markdown

    assert len(PAGES) >= 8 and len(BLOCKS) >= 20
    known = {"slow", "target", "exit", "replace", "skip", "output", "file"}
    for page in PAGES:
        for b in parse(page):
            for w in b.words:
                assert w.split()[0] in known, f"{b.id}: unknown directive {w!r}"
            commands = [line for line in b.text.splitlines() if line.startswith(COMMAND_WORDS)]
            if b.lang not in COMMAND_LANGS:
                assert not commands, f"{b.id}: commands in a {b.lang or 'plain'} block: {commands[0]!r}"
                continue
            assert commands, f"{b.id}: a command block without a command"
            if b.directive("skip") is not None:
                assert b.directive("skip").strip("() "), f"{b.id}: skip needs a reason"  # type: ignore[union-attr]
            for w in b.words:
                if w.startswith("replace "):
                    old = re.match(r'replace\s+"([^"]*)"\s+"([^"]*)"', w)
                    assert old and old.group(1) in b.text, f"{b.id}: {w!r} replaces nothing"
            long = [line for line in b.text.splitlines() if len(line) > MAX_LINE]
            assert not long, f"{b.id}: longer than {MAX_LINE} characters: {long[0]!r}"
        # an indented code block: rendered as <pre><code> outside the highlighted fences
        html = markdown.markdown(
            (ROOT / "docs" / page).read_text(encoding="utf-8"),
            extensions=["tables", "admonition", "pymdownx.superfences"],
        )
        plain = re.findall(r"<pre><code>(.*?)</code></pre>", html, flags=re.S)  # fences: <pre><span>
        assert not [p for p in plain if "mrmgen" in p], f"{page}: an indented code block holds a command"
