"""The Python API under repeated use and bad arguments (issue 11, 5d and 5k)."""

from __future__ import annotations

import math
import shutil
import subprocess
import sys
import textwrap

import pytest
from conftest import ROOT

import mrmgen
from mrmgen.runtime.testdata.chains import random_config

TINY_URDF = """<robot name="tiny">
  <link name="base"/>
  <link name="tip">
    <inertial><mass value="1"/><origin xyz="0.1 0 0"/>
      <inertia ixx="1e-3" iyy="1e-3" izz="1e-3" ixy="0" ixz="0" iyz="0"/></inertial>
  </link>
  <joint name="j1" type="revolute"><parent link="base"/><child link="tip"/><axis xyz="0 0 1"/>
    <limit lower="-3" upper="3" effort="10" velocity="5"/></joint>
</robot>
"""

# Every API function once in a fresh interpreter, forward then backward, each called twice in a
# row; after every call every API name must still be the function (a submodule import named like
# a function would replace it, and the next call would raise "'module' object is not callable").
SCRIPT = textwrap.dedent("""
    import shutil, sys
    from pathlib import Path
    import mrmgen
    from mrmgen.config import from_dict
    from mrmgen.runtime.testdata.chains import random_config

    tmp = Path(sys.argv[1])
    with_target = sys.argv[2] == "1"
    names = ["load", "derive", "generate", "build", "verify", "simulate", "target_test", "import_urdf"]
    api = {n: getattr(mrmgen, n) for n in names}
    assert all(callable(f) and not isinstance(f, type(mrmgen)) for f in api.values()), api
    config = tmp / "tiny.toml"
    urdf = tmp / "tiny.urdf"
    counter = iter(range(1000))
    calls = {
        "load": lambda: mrmgen.load(config),
        "derive": lambda: mrmgen.derive(config),
        "generate": lambda: mrmgen.generate(config, tmp / "gen"),
        "build": lambda: mrmgen.build(mrmgen.generate(config, tmp / f"b{next(counter)}").path),
        "verify": lambda: mrmgen.verify(config, samples=2),
        "simulate": lambda: mrmgen.simulate(config, controller="python", duration=0.01, figures=False),
        "target_test": lambda: mrmgen.target_test(config) if with_target else None,
        "import_urdf": lambda: mrmgen.import_urdf(urdf, "base", "tip"),
    }
    for order in (names, names[::-1]):
        for name in order:
            for _ in range(2):
                calls[name]()
                moved = [n for n in names if getattr(mrmgen, n) is not api[n]]
                assert not moved, f"after mrmgen.{name}(): mrmgen.{moved} are no longer the API functions"
    print("api ok")
""")


def test_every_api_function_twice_in_both_orders(tmp_path):
    from conftest import to_toml

    (tmp_path / "tiny.toml").write_text(to_toml(random_config(1, 3, name="tiny")))
    (tmp_path / "tiny.urdf").write_text(TINY_URDF)
    target = shutil.which("arm-none-eabi-gcc") and shutil.which("qemu-system-arm")
    r = subprocess.run(
        [sys.executable, "-c", SCRIPT, str(tmp_path), "1" if target else "0"],
        capture_output=True,
        text=True,
        cwd=ROOT,
        timeout=900,
    )
    assert r.returncode == 0 and "api ok" in r.stdout, r.stdout + r.stderr


def test_no_submodule_is_named_like_an_api_function():
    """The cause of the shadowing: `import mrmgen.<name>` rebinds mrmgen.<name> to the module."""
    import pkgutil

    import mrmgen

    modules = {m.name for m in pkgutil.iter_modules(mrmgen.__path__)}
    assert not modules & set(mrmgen.__all__), modules & set(mrmgen.__all__)


@pytest.fixture(scope="module")
def tiny(tmp_path_factory):
    from conftest import to_toml

    d = tmp_path_factory.mktemp("api")
    (d / "tiny.toml").write_text(to_toml(random_config(1, 3, name="tiny")))
    (d / "tiny.urdf").write_text(TINY_URDF)
    return d


@pytest.mark.parametrize(
    "call,exc,words",
    [
        (lambda d: mrmgen.import_urdf(d / "tiny.urdf", None, None), TypeError, ["base_link"]),
        (lambda d: mrmgen.import_urdf(d / "tiny.urdf", "base", 5), TypeError, ["tip_link"]),
        (lambda d: mrmgen.import_urdf(None, "base", "tip"), TypeError, ["urdf"]),
        (lambda d: mrmgen.simulate(d / "tiny.toml", controller=None), TypeError, ["controller"]),
        (lambda d: mrmgen.simulate(d / "tiny.toml", controller="rust"), ValueError, ["controller", "'rust'"]),
        (lambda d: mrmgen.simulate(d / "tiny.toml", overrides={"plant": 5}), TypeError, ["overrides['plant']"]),
        (lambda d: mrmgen.simulate(d / "tiny.toml", overrides=[1]), TypeError, ["overrides"]),
        (lambda d: mrmgen.simulate(d / "tiny.toml", duration=math.nan), ValueError, ["duration", "nan"]),
        (lambda d: mrmgen.simulate(d / "tiny.toml", duration=-1.0), ValueError, ["duration"]),
        (lambda d: mrmgen.simulate(d / "tiny.toml", duration="1"), TypeError, ["duration"]),
        (lambda d: mrmgen.simulate(d / "tiny.toml", seed=-1), ValueError, ["seed", "-1"]),
        (lambda d: mrmgen.simulate(d / "tiny.toml", seed=1.5), TypeError, ["seed"]),
        (lambda d: mrmgen.verify(d / "tiny.toml", samples=0), ValueError, ["samples", "0"]),
        (lambda d: mrmgen.verify(d / "tiny.toml", seed=-3), ValueError, ["seed"]),
        (lambda d: mrmgen.verify(d / "tiny.toml", precision="half"), ValueError, ["precision"]),
        (lambda d: mrmgen.verify(d / "tiny.toml", samples=True), TypeError, ["samples"]),
        (lambda d: mrmgen.build(d, cc="nosuchcc"), ValueError, ["cc", "nosuchcc", "not found"]),
        (lambda d: mrmgen.build(d, target="mars"), ValueError, ["target"]),
        (lambda d: mrmgen.generate(d / "tiny.toml", None), TypeError, ["out_dir"]),
        (lambda d: mrmgen.generate(d / "tiny.toml", d / "g", precision="half"), ValueError, ["precision"]),
        (lambda d: mrmgen.target_test(d / "tiny.toml", precision=1), ValueError, ["precision"]),
        (lambda d: mrmgen.derive(42), TypeError, ["config"]),
    ],
)
def test_api_arguments_are_named_in_the_error(tiny, call, exc, words):
    with pytest.raises(exc) as info:
        call(tiny)
    msg = str(info.value)
    assert all(w in msg for w in words), msg
    assert "apt-get" not in msg and "\n" not in msg


def test_build_with_a_missing_compiler_on_the_command_line_says_not_found(tiny):
    from conftest import run_cli

    gen = tiny / "gen_cli"
    assert run_cli("generate", tiny / "tiny.toml", "-o", gen).returncode == 0
    r = run_cli("build", gen, "--cc", "nosuchcc")
    assert r.returncode == 3 and "nosuchcc not found" in r.stderr and "apt-get" not in r.stderr, r.stderr
