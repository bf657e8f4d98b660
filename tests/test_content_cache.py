"""What `mrmgen simulate` reuses on a rerun: the controller keyed by the configuration and the
generators' sources, the plant's kernel by its source, flags and compiler, the figures by the
trajectory."""

from __future__ import annotations

import dataclasses
import shutil
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest
from conftest import EXAMPLE

import mrmgen
from mrmgen.config import load, with_overrides
from mrmgen.runtime import build, ccontroller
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


def test_one_plant_kernel_serves_every_chain_and_seed_of_a_joint_count(cache_home):
    """The plant reads every parameter at run time: a heavier link and another seed load the same
    library and give another mass matrix."""
    chain = load(EXAMPLE)
    j0 = chain.joints[0]
    heavy = dataclasses.replace(j0, link=dataclasses.replace(j0.link, mass=2 * j0.link.mass))
    heavier = dataclasses.replace(chain, joints=(heavy, *chain.joints[1:]))
    a, b = compiled_plant.CompiledPlant(chain, seed=1), compiled_plant.CompiledPlant(heavier, seed=5)
    assert a._lib is b._lib
    q, qd = np.array([0.3, 1.2]), np.zeros(2)
    assert b.rigid(q, qd)[0][0, 0] > a.rigid(q, qd)[0][0, 0] + 0.01


def test_a_compiled_helper_is_keyed_by_its_compiler_and_flags(cache_home, monkeypatch):
    source = "int mrmgen_probe(void) { return 7; }\n"
    first = cached_shared_library("mrmgen_probe", source)
    monkeypatch.setattr(build, "_compile_text", _refuse)
    assert cached_shared_library("mrmgen_probe", source) == first  # read back
    with pytest.raises(AssertionError, match="generated again"):
        cached_shared_library("mrmgen_probe", source, opt="-O1")  # other flags
    monkeypatch.setattr(build, "compiler_identity", lambda cc: "gcc /usr/bin/gcc-99 gcc (Debian 99.1) 99.1")
    with pytest.raises(AssertionError, match="generated again"):
        cached_shared_library("mrmgen_probe", source)  # another compiler version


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


def test_a_rerun_of_simulate_neither_imports_sympy_nor_matplotlib_nor_designs(cache_home, tmp_path):
    probe = (
        "import sys, runpy\n"
        "sys.argv = ['mrmgen', 'simulate', sys.argv[1], '-o', sys.argv[2], '--quiet']\n"
        "try:\n    runpy.run_module('mrmgen.cli', run_name='__main__')\n"
        "except SystemExit as e:\n    assert not e.code, e.code\n"
        "made = ['the design made again'] if sys.modules['mrmgen.design']._GAIN_MEMO else []\n"
        "print(sorted(m for m in ('sympy', 'matplotlib', 'adam', 'scipy.linalg') if m in sys.modules) + made)\n"
    )  # the design is read back from the cache (runtime/design_cache.py), not made again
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


@pytest.mark.parametrize("name", ["sympy", "casadi", "matplotlib", "numpy", "pin"])
def test_installed_versions_are_the_ones_importlib_metadata_reads(name):
    from importlib.metadata import version

    from mrmgen.runtime.build import installed_version

    assert installed_version(name) == version(name)
