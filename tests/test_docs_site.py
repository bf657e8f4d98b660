"""The documentation site as a newcomer meets it: the home page (and the README) lead to every
page of the navigation, and the site's own style keeps code readable."""

from __future__ import annotations

import re

import pytest
import yaml
from conftest import ROOT, nav_pages, site_config

SITE = site_config()
SECTIONS = {name: nav_pages(entries) for item in SITE["nav"] for name, entries in item.items() if name != "Home"}


@pytest.mark.parametrize("section", sorted(SECTIONS))
def test_the_home_page_and_the_readme_link_every_page_of_each_section(section):
    """The home page listed one how-to of five."""
    home = (ROOT / "docs" / "index.md").read_text(encoding="utf-8")
    readme = (ROOT / "README.md").read_text(encoding="utf-8")
    linked_home = set(re.findall(r"\]\(([^)#]+\.md)", home))
    linked_readme = {p.removeprefix("docs/") for p in re.findall(r"\]\((docs/[^)#]+\.md)", readme)}
    pages = SECTIONS[section]
    assert pages
    assert [p for p in pages if p not in linked_home] == [], "docs/index.md"
    assert [p for p in pages if p not in linked_readme] == [], "README.md"


class _UniqueKeys(yaml.SafeLoader):
    """A YAML loader that refuses a key written twice in one mapping (PyYAML keeps the last)."""


def _unique_mapping(loader: yaml.SafeLoader, node: yaml.MappingNode, deep: bool = False) -> dict:
    keys = [loader.construct_object(k, deep=deep) for k, _ in node.value]
    twice = sorted({str(k) for k in keys if keys.count(k) > 1})
    if twice:
        raise yaml.constructor.ConstructorError(None, None, f"keys written twice: {twice}", node.start_mark)
    return loader.construct_mapping(node, deep=deep)


_UniqueKeys.add_constructor(yaml.resolver.BaseResolver.DEFAULT_MAPPING_TAG, _unique_mapping)


def test_the_site_configuration_writes_each_key_once():
    """A second `extra_css:` (KaTeX's style sheet) silently replaced the first (the site's own)."""
    yaml.load((ROOT / "mkdocs.yml").read_text(encoding="utf-8"), Loader=_UniqueKeys)  # noqa: S506


def test_the_sites_style_keeps_code_whole_and_clear_of_the_copy_button():
    """Material breaks inline code anywhere and lays the copy button over a block's first line."""
    assert "stylesheets/extra.css" in SITE["extra_css"]
    css = (ROOT / "docs" / "stylesheets" / "extra.css").read_text(encoding="utf-8")
    text = re.sub(r"/\*.*?\*/", "", css, flags=re.S)
    rules = {k.strip(): v for k, v in re.findall(r"([^{}]+)\{([^}]*)\}", text)}
    assert "padding-right" in rules[".md-typeset pre > code"]
    table_code = rules[".md-typeset table:not([class]) code"]
    assert "word-break: normal" in table_code and "overflow-wrap: normal" in table_code
    assert "white-space: nowrap" in rules[".md-typeset table:not([class]) td:first-child code"]
