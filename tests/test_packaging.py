"""What a non-editable install (a wheel) holds: every file the package reads beside its Python
modules must be named by `[tool.setuptools.package-data]`, or `pip install .` leaves it out."""

from __future__ import annotations

import os
import tomllib
from pathlib import Path

from conftest import ROOT


def test_every_template_and_c_source_of_the_package_is_package_data():
    globs = tomllib.loads((ROOT / "pyproject.toml").read_text())["tool"]["setuptools"]["package-data"]
    named = {
        f.resolve() for pkg, patterns in globs.items() for g in patterns for f in (ROOT / pkg.replace(".", "/")).glob(g)
    }
    data = {
        Path(top, name).resolve()
        for top, dirs, names in os.walk(ROOT / "mrmgen", followlinks=True)  # into templates/, runtime/, derive/
        for name in names
        if "__pycache__" not in top and not name.endswith((".py", ".pyc"))
    }
    assert not data - named, sorted(str(p.relative_to(ROOT)) for p in data - named)
