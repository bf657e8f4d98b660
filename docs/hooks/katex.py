"""MkDocs hook: the site's math renderer travels with the site.

KaTeX (the npm package pinned in package.json, installed by `npm ci`, which .ci/install runs)
is added to the site's files under assets/katex/, so that a built site renders its formulas
offline: no page loads a script, a style or a font from anywhere else. pymdownx.arithmatex
(generic mode) leaves each formula as TeX in a `span.arithmatex` or `div.arithmatex`, and
docs/javascripts/katex-render.js renders them with this copy.
"""

from __future__ import annotations

from pathlib import Path

from mkdocs.exceptions import PluginError
from mkdocs.structure.files import File, Files

KATEX = Path(__file__).resolve().parents[2] / "node_modules" / "katex" / "dist"
SITE_FOLDER = "assets/katex"  # where the site holds it; mkdocs.yml's extra_javascript and extra_css name it


def katex_assets(dist: Path = KATEX) -> list[str]:
    """The files of KaTeX's distribution the site serves, relative to `dist`: the library, its
    style sheet and the fonts the style sheet names."""
    if not (dist / "katex.min.js").is_file():
        raise PluginError(
            f"KaTeX is not installed (no {dist / 'katex.min.js'}): run `npm ci` in the repository "
            "(bash .ci/install does), which installs the version package.json pins"
        )
    fonts = sorted(p.relative_to(dist).as_posix() for p in (dist / "fonts").iterdir() if p.is_file())
    return ["katex.min.js", "katex.min.css", *fonts]


def on_files(files: Files, config) -> Files:
    """Adds KaTeX's files to the site's, so that `mkdocs build` copies them and `mkdocs serve` serves them."""
    for rel in katex_assets():
        files.append(
            File(
                rel,
                src_dir=str(KATEX),
                dest_dir=config["site_dir"],
                use_directory_urls=config["use_directory_urls"],
                dest_uri=f"{SITE_FOLDER}/{rel}",
            )
        )
    return files
