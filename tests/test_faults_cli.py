"""The command line itself: Ctrl-C while it starts, a reader that goes away (issue 11, 5f)."""

from __future__ import annotations

import os
import signal
import subprocess
import sys
import time

import pytest
from conftest import EXAMPLE, ROOT

MRMGEN = [sys.executable, "-m", "mrmgen"]  # the console script's path: mrmgen.console.main


def test_starting_imports_nothing_heavy():
    """What runs before main's try is cheap: `import mrmgen.console` loads no NumPy, SymPy, CasADi."""
    code = "import sys, mrmgen.console; print(sorted(m for m in ('numpy', 'sympy', 'casadi') if m in sys.modules))"
    r = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, cwd=ROOT)
    assert r.stdout.strip() == "[]", r.stdout + r.stderr


def test_console_script_entry_point():
    import tomllib

    scripts = tomllib.loads((ROOT / "pyproject.toml").read_text())["project"]["scripts"]
    assert scripts["mrmgen"] == "mrmgen.console:main"


# what the console script runs (pip's wrapper: import main from mrmgen.console, call it)
CONSOLE = "import sys; from mrmgen.console import main; sys.exit(main())"


@pytest.mark.parametrize("delay", [0.01, 0.03, 0.06, 0.1, 0.2, 0.4, 0.6])
def test_ctrl_c_while_starting_exits_130_without_traceback(delay):
    """SIGINT `delay` s after Python's own start-up (its site module, which no program can guard;
    -X importtime reports when it is done): it lands in mrmgen's imports or the command's. The
    millisecond before mrmgen.console's main (the entry script's first lines) is Python's too."""
    proc = subprocess.Popen(
        [sys.executable, "-X", "importtime", "-c", CONSOLE, "verify", str(EXAMPLE)],  # 2 s or more: still running
        stdout=subprocess.PIPE,
        stderr=subprocess.PIPE,
        text=True,
        cwd=ROOT,
    )
    assert proc.stderr is not None
    for line in proc.stderr:
        if line.rstrip().endswith("| site"):
            break
    time.sleep(delay)
    assert proc.poll() is None, "finished before the signal"
    proc.send_signal(signal.SIGINT)
    out, err = proc.communicate(timeout=120)
    err = "\n".join(ln for ln in err.splitlines() if not ln.startswith("import time:"))
    assert "Traceback" not in err and "KeyboardInterrupt" not in err, err
    assert proc.returncode in (130, -signal.SIGINT), (proc.returncode, err)


@pytest.mark.parametrize("args", [["derive", str(EXAMPLE)], ["keys"]])
def test_closed_pipe_exits_quietly(args):
    r, w = os.pipe()
    os.close(r)  # the reader is gone before the first line: `mrmgen ... | true`
    proc = subprocess.run([*MRMGEN, *args], stdout=w, stderr=subprocess.PIPE, text=True, cwd=ROOT)
    os.close(w)
    assert proc.returncode == 141 and proc.stderr == "", (proc.returncode, proc.stderr)
