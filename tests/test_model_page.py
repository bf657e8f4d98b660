"""The project's own model page (docs/explanation/model.md): its sections are numbered so that code
can cite them, every citation names a section that exists, and the site renders its formulas with
the KaTeX copy it carries, from no CDN."""

from __future__ import annotations

import html
import json
import re
import shutil
import subprocess
from pathlib import Path

import pytest
from conftest import ROOT, build_site

PAGE = ROOT / "docs" / "explanation" / "model.md"

# "## 7. Title { #section-7 }", "### 1a. Title { #section-1a }"
HEADING = re.compile(r"^(#{2,3}) (\d+[a-z]?)\. .*\{ #section-(\w+) \}$", re.M)
# "model.md, section 7", "model.md, sections 3-6", "model.md, sections 7 and 9", "section 1a"
CITATION = re.compile(r"model\.md, sections? (\d+[a-z]?(?:(?:-|, | and )\d+[a-z]?)*)")
# a script or a style sheet the page loads from another host
REMOTE = re.compile(r"<(?:script|link)\b[^>]*\b(?:src|href)=\"(?:https?:)?//[^\"]+\"[^>]*>", re.I)


def page_sections(text: str) -> list[str]:
    """The section numbers of the page, in order: "1", "1a", ..., "2", ..."""
    found = []
    for level, number, anchor in HEADING.findall(text):
        assert anchor == number, f"section {number} has the anchor #section-{anchor}"
        assert (level == "##") == number.isdigit(), f"section {number} is a {level} heading"
        found.append(number)
    return found


def cited_sections(text: str) -> set[str]:
    """Every section number a text cites as `model.md, section N` (ranges expanded)."""
    cited: set[str] = set()
    for group in CITATION.findall(text):
        for part in re.split(r", | and ", group):
            lo, _, hi = part.partition("-")
            if hi:
                cited.update(str(k) for k in range(int(lo), int(hi) + 1))
            else:
                cited.add(lo)
    return cited


def repository_texts() -> dict[str, str]:
    """The text of every file git tracks, or would track (untracked, not ignored), by its path."""
    listed = subprocess.run(
        ["git", "ls-files", "-z", "--cached", "--others", "--exclude-standard"],
        cwd=ROOT,
        capture_output=True,
        text=True,
        check=True,
    ).stdout.split("\0")
    texts = {}
    for name in filter(None, listed):
        path = ROOT / name
        if path.is_file() and not path.is_symlink():
            try:
                texts[name] = path.read_text(encoding="utf-8")
            except UnicodeDecodeError:  # a figure or another binary
                continue
    return texts


def test_the_page_numbers_its_sections_one_to_n():
    sections = page_sections(PAGE.read_text(encoding="utf-8"))
    top = [s for s in sections if s.isdigit()]
    assert top == [str(k) for k in range(1, len(top) + 1)], top
    assert len(top) >= 11  # joint subsystem .. firmware per module
    for sub in (s for s in sections if not s.isdigit()):
        assert sub[:-1] in top, f"subsection {sub} outside its section"


def test_cited_sections_are_read_with_ranges_and_lists():
    text = "docs/explanation/model.md, sections 3-6; model.md, sections 7 and 9; model.md, section 1a, the IDC"
    assert cited_sections(text) == {"3", "4", "5", "6", "7", "9", "1a"}


def test_every_citation_of_the_page_names_a_section_it_has():
    have = set(page_sections(PAGE.read_text(encoding="utf-8")))
    missing = {
        name: sorted(cited - have)
        for name, text in repository_texts().items()
        if (cited := cited_sections(text)) - have
    }
    assert not missing, f"cited sections the model page lacks: {missing}"


def test_nothing_cites_a_design_note_outside_the_repository():
    """The repository documents itself: no file names the notes it was specified from."""
    outside = re.compile(r"\b(?:MODEL|INTERFACE|ARCHITECTURE)\.md\b|design\snotes")
    citing = {name: outside.findall(text) for name, text in repository_texts().items() if outside.search(text)}
    assert not citing, f"cite a file outside the repository: {citing}"


def test_mkdocs_loads_no_script_style_or_font_from_elsewhere():
    yaml = pytest.importorskip("yaml")
    config = yaml.safe_load((ROOT / "mkdocs.yml").read_text(encoding="utf-8"))
    assert config["theme"].get("font") is False  # Material's default fetches its fonts from a font CDN
    for asset in config.get("extra_javascript", []) + config.get("extra_css", []):
        assert "//" not in str(asset), asset
    for page in (ROOT / "docs").rglob("*.md"):
        text = page.read_text(encoding="utf-8")
        assert not REMOTE.search(text), f"{page.relative_to(ROOT)} loads {REMOTE.search(text).group(0)}"


@pytest.fixture(scope="module")
def site(tmp_path_factory) -> Path:
    """The site, built as CI builds it (with the KaTeX that `npm ci` installs)."""
    pytest.importorskip("mkdocs", reason="the docs extra: pip install -e '.[docs]'")
    out = tmp_path_factory.mktemp("site")
    done = build_site(out)
    assert done.returncode == 0, done.stderr[-3000:]
    return out


def test_the_built_site_carries_its_math_renderer_and_loads_nothing_from_elsewhere(site):
    model = (site / "explanation" / "model" / "index.html").read_text(encoding="utf-8")
    assert 'src="../../assets/katex/katex.min.js"' in model
    assert 'href="../../assets/katex/katex.min.css"' in model
    assert 'src="../../javascripts/katex-render.js"' in model
    for rel in ("katex.min.js", "katex.min.css", "fonts/KaTeX_Main-Regular.woff2"):
        assert (site / "assets" / "katex" / rel).is_file(), rel
    remote = {
        str(page.relative_to(site)): REMOTE.findall(page.read_text(encoding="utf-8")) for page in site.rglob("*.html")
    }
    assert not {k: v for k, v in remote.items() if v}
    css = "\n".join(p.read_text(encoding="utf-8") for p in site.rglob("*.css"))
    assert not re.search(r"@import|url\(\s*['\"]?(?:https?:)?//", css)


def formulas(page_html: str) -> list[tuple[str, bool]]:
    """(TeX, displayed) of every formula pymdownx.arithmatex left in the page, as
    docs/javascripts/katex-render.js reads them."""
    found = []
    for tag, body in re.findall(r'<(span|div) class="arithmatex">(.*?)</\1>', page_html, flags=re.S):
        tex = html.unescape(body).strip()
        display = tag == "div"
        tex = re.sub(r"^\\\[|\\\]$", "", tex) if display else re.sub(r"^\\\(|\\\)$", "", tex)
        found.append((tex, display))
    return found


def test_katex_renders_every_formula_of_the_model_page(site):
    """Every formula is TeX that KaTeX parses: a page of red error text (or raw TeX) would fail here."""
    node = shutil.which("node")
    if node is None:
        pytest.skip("node is not installed (bash .ci/install installs it)")
    found = formulas((site / "explanation" / "model" / "index.html").read_text(encoding="utf-8"))
    assert len(found) > 100 and sum(d for _, d in found) > 30
    script = (
        "const katex = require(process.argv[1]); let bad = [];"
        "for (const [tex, display] of JSON.parse(require('fs').readFileSync(0, 'utf8'))) {"
        "  try { katex.renderToString(tex, {displayMode: display, throwOnError: true, strict: 'ignore'}); }"
        "  catch (e) { bad.push(tex + ': ' + e.message); } }"
        "console.log(JSON.stringify(bad));"
    )
    katex = ROOT / "node_modules" / "katex"
    done = subprocess.run(
        [node, "-e", script, str(katex)], input=json.dumps(found), capture_output=True, text=True, timeout=120
    )
    assert done.returncode == 0, done.stderr[-3000:]
    assert json.loads(done.stdout) == []
