"""What `mrmgen simulate` reuses on a rerun: the controller and the plant's rigid-body library
keyed by the configuration and the generators' sources, the figures by the trajectory."""

from __future__ import annotations

import dataclasses
import re
import shutil
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest
from conftest import EXAMPLE

import mrmgen
from mrmgen.config import load, with_overrides
from mrmgen.runtime import ccontroller
from mrmgen.runtime.build import cached_shared_library, generator_digest
from mrmgen.runtime.simulation import compiled_plant, figure_cache, plots
from mrmgen.runtime.simulation.metrics import metrics
from mrmgen.runtime.simulation.simulate import run


def _refuse(*_a, **_k):
    raise AssertionError("generated again")


def test_a_rerun_loads_the_controller_without_deriving_and_a_changed_gain_derives(cache_home, monkeypatch):
    chain = load(EXAMPLE)
    q0 = np.array(chain.simulation.initial_position)
    first = ccontroller.cached_c_controller(chain, q0)
    monkeypatch.setattr(ccontroller, "controller_source", _refuse)
    again = ccontroller.cached_c_controller(chain, q0)
    assert again.lib._name == first.lib._name
    for precision, overrides in (("float", None), ("double", {"controller": {"weight_bound": 7.5}})):
        with pytest.raises(AssertionError, match="generated again"):  # a new key: generated, not reused
            ccontroller.cached_c_controller(with_overrides(chain, overrides), q0, precision)


def test_the_cached_controller_is_the_one_generated_now(cache_home):
    chain = load(EXAMPLE)
    q0 = np.array(chain.simulation.initial_position)
    ccontroller.cached_c_controller(chain, q0)
    lib = ccontroller.cached_c_controller(chain, q0).path
    assert (lib.parent / lib.name.replace(".so", ".c")).exists() is False  # the entry holds the library only
    source = ccontroller.controller_source(chain)
    by_text = cached_shared_library(f"{chain.name}_ctrl", source)  # keyed by the text generated now
    assert by_text.read_bytes() == lib.read_bytes()


def test_the_generator_digest_covers_every_template_and_source(tmp_path, monkeypatch):
    package = Path(mrmgen.__file__).parent
    fake = tmp_path / "mrmgen"
    shutil.copytree(package, fake, symlinks=False, ignore=shutil.ignore_patterns("__pycache__"))
    monkeypatch.setattr(mrmgen, "__file__", str(fake / "__init__.py"))

    def digest() -> str:
        generator_digest.cache_clear()
        return generator_digest()

    base = digest()
    for rel in ("templates/controller.c.j2", "derivation/symbolic.py", "codegen/model_c.py", "options.py"):
        path = fake / rel
        text = path.read_text()
        path.write_text(text + "\n")
        assert digest() != base, rel
        path.write_text(text)
    assert digest() == base
    generator_digest.cache_clear()


def test_the_rigid_body_library_is_loaded_by_geometry_without_adam(cache_home, monkeypatch):
    chain = load(EXAMPLE)
    monkeypatch.setattr(compiled_plant, "_RIGID_LIBS", {})
    lib, iw, w = compiled_plant._rigid_library(chain)
    text = compiled_plant.rigid_body_source(compiled_plant.rigid_body_function(chain))
    said = {k: int(re.search(rf"if \(sz_{k}\) \*sz_{k} = (\d+);", text)[1]) for k in ("arg", "res", "iw", "w")}
    assert (said["arg"], said["res"]) == (3, 2) and (iw, w) == (said["iw"], said["w"])  # as generated
    monkeypatch.setattr(compiled_plant, "_RIGID_LIBS", {})
    monkeypatch.setattr(compiled_plant, "rigid_body_function", _refuse)
    assert compiled_plant._rigid_library(chain)[1:] == (iw, w)
    j0 = chain.joints[0]
    heavy = dataclasses.replace(j0, link=dataclasses.replace(j0.link, mass=2 * j0.link.mass))
    heavier = dataclasses.replace(chain, joints=(heavy, *chain.joints[1:]))
    with pytest.raises(AssertionError, match="generated again"):
        compiled_plant._rigid_library(heavier)


@pytest.fixture(scope="module")
def short_run():
    tr = run(load(EXAMPLE), controller="c", duration=1.0)
    return tr, metrics(tr)


def test_figures_are_drawn_once_per_trajectory(cache_home, monkeypatch, short_run, tmp_path):
    tr, m = short_run
    files = figure_cache.figure_files(tr, m)
    drawn = plots.write_figures(tr, tmp_path, m)
    assert list(files) == drawn and all(files[n] == (tmp_path / n).read_bytes() for n in drawn)
    monkeypatch.setattr(plots, "write_figures", _refuse)
    assert figure_cache.figure_files(tr, m) == files  # read back, not drawn
    nudged = dataclasses.replace(tr, q=tr.q.copy())
    nudged.q[-1, 0] += 1e-12  # one sample of one joint
    with pytest.raises(AssertionError, match="generated again"):
        figure_cache.figure_files(nudged, m)
    with pytest.raises(AssertionError, match="generated again"):
        figure_cache.figure_files(tr, {**m, "rms_joint_error_rad": 1.0})


def test_only_the_newest_sets_of_figures_are_kept(cache_home, monkeypatch, short_run):
    tr, m = short_run
    monkeypatch.setattr(figure_cache, "KEEP", 2)
    keys = []
    for k in range(4):
        varied = dataclasses.replace(tr, settings={**tr.settings, "variant": k})
        figure_cache.figure_files(varied, m)
        keys.append(figure_cache.figures_key(varied, m))
    kept = {p.parent.name for p in cache_home.glob(f"mrmgen/*/{figure_cache.FILENAME}")}
    assert kept == set(keys[-2:])


def test_a_rerun_of_simulate_neither_imports_sympy_nor_matplotlib(cache_home, tmp_path):
    probe = (
        "import sys, runpy\n"
        "sys.argv = ['mrmgen', 'simulate', sys.argv[1], '-o', sys.argv[2], '--quiet']\n"
        "try:\n    runpy.run_module('mrmgen.cli', run_name='__main__')\n"
        "except SystemExit as e:\n    assert not e.code, e.code\n"
        "print(sorted(m for m in ('sympy', 'matplotlib', 'adam', 'scipy.linalg') if m in sys.modules))\n"
    )
    env = {**__import__("os").environ, "XDG_CACHE_HOME": str(cache_home)}
    out = []
    for k in range(2):
        p = subprocess.run(
            [sys.executable, "-c", probe, str(EXAMPLE), str(tmp_path / f"out{k}")],
            capture_output=True, text=True, env=env, timeout=600,
        )  # fmt: skip
        assert p.returncode == 0, p.stderr
        out.append(p.stdout.strip().splitlines()[-1])
    assert out[0] != "[]" and out[1] == "[]", out
    names = sorted(f.name for f in (tmp_path / "out1").iterdir())
    assert names == sorted(f.name for f in (tmp_path / "out0").iterdir())
    assert all((tmp_path / "out0" / n).read_bytes() == (tmp_path / "out1" / n).read_bytes() for n in names)
