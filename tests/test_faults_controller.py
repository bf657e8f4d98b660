"""Faults of the generated controller's inputs and build flags (issue 11, items 5i and 5j).

- 5i: -ffast-math / -ffinite-math-only let compilers drop isfinite: the controller refuses them at
  compile time, and when allowed anyway (<NAME>_CTRL_ALLOW_FAST_MATH) its input checks, which
  test the bits, still catch every NaN and Inf (gcc and clang).
- 5j: one finite but absurd force or joint speed sample is reported (IMPLAUSIBLE_INPUT), commands
  zero torque and is not fed to the intention estimate or the adaptive laws: the C and the Python
  reference agree on it, and the torque is back to what an undisturbed run gives within 20 ms.
"""

from __future__ import annotations

import math
import shutil
import subprocess

import numpy as np
import pytest
from conftest import EXAMPLE

from mrmgen.codegen.folder import generate_folder
from mrmgen.config import load
from mrmgen.design import ensure_designed
from mrmgen.errors import BuildError
from mrmgen.runtime.build import compile_program
from mrmgen.runtime.ccontroller import folder_controller
from mrmgen.runtime.controller import ReferenceController
from mrmgen.status import IMPLAUSIBLE_INPUT, NONFINITE_INPUT, OK

COMPILERS = [cc for cc in ("gcc", "clang") if shutil.which(cc)]
FAST_FLAGS = ["-ffast-math", "-ffinite-math-only"]

# Every entry of every input in turn NaN, +Inf, -Inf between normal steps; prints the statuses.
DRIVER = r"""
#include <math.h>
#include <stdio.h>
#include "NAME_controller.h"
int main(void) {
    static NAME_ctrl_state s;
    NAME_real q0[N], q[N], qd[N], tc[N], f[3], tau[N];
    NAME_real *inputs[4];
    const int sizes[4] = {N, N, N, 3};
    int j, which, pos, bad, st, zero;
    volatile double inf = 1e308;        /* made at run time: no constant the compiler can reason about */
    inf = inf * 10.0;
    for (j = 0; j < N; ++j) q0[j] = q[j] = (NAME_real)(0.3 + 0.1 * j);
    for (j = 0; j < N; ++j) qd[j] = tc[j] = (NAME_real)0;
    for (j = 0; j < 3; ++j) f[j] = (NAME_real)0.5;
    inputs[0] = q; inputs[1] = qd; inputs[2] = tc; inputs[3] = f;
    NAME_ctrl_init(&s, q0);
    for (which = 0; which < 4; ++which)
        for (pos = 0; pos < sizes[which]; ++pos)
            for (bad = 0; bad < 3; ++bad) {
                NAME_real keep = inputs[which][pos];
                printf("ok %d\n", NAME_ctrl_step(&s, q, qd, tc, f, tau));
                inputs[which][pos] = (NAME_real)(bad == 0 ? inf - inf : bad == 1 ? inf : -inf);
                st = NAME_ctrl_step(&s, q, qd, tc, f, tau);
                zero = 1;
                for (j = 0; j < N; ++j) zero = zero && tau[j] == (NAME_real)0;
                printf("bad %d %d\n", st, zero);
                inputs[which][pos] = keep;
            }
    return 0;
}
"""


@pytest.fixture(scope="module")
def folders(tmp_path_factory):
    chain = load(EXAMPLE)
    base = tmp_path_factory.mktemp("faults")
    return chain, {p: generate_folder(chain, base / p, precision=p).path for p in ("double", "float")}


def _driver(folder, chain, out, cc, flags):
    main = out.parent / f"{out.name}.c"
    main.write_text(DRIVER.replace("NAME", chain.name).replace('\n#include "', f'\n#define N {chain.n}\n#include "', 1))
    return compile_program(folder, out, main, cc=cc, cflags=["-std=c99", "-O2", *flags])


@pytest.mark.parametrize("cc", COMPILERS)
@pytest.mark.parametrize("flag", FAST_FLAGS)
def test_fast_math_is_refused(folders, tmp_path, cc, flag):
    chain, by_prec = folders
    with pytest.raises(BuildError, match="must be built without -ffast-math"):
        _driver(by_prec["double"], chain, tmp_path / "drv", cc, [flag])


@pytest.mark.parametrize("cc", COMPILERS)
@pytest.mark.parametrize("flag", FAST_FLAGS)
@pytest.mark.parametrize("prec", ["double", "float"])
def test_input_checks_survive_fast_math(folders, tmp_path, cc, flag, prec):
    """Allowed anyway, every NaN/Inf input still gives NONFINITE_INPUT and zero torque."""
    chain, by_prec = folders
    exe = _driver(by_prec[prec], chain, tmp_path / "drv", cc, [flag, f"-D{chain.name.upper()}_CTRL_ALLOW_FAST_MATH"])
    lines = subprocess.run([str(exe)], capture_output=True, text=True, timeout=60, check=True).stdout.split("\n")
    bad = [ln for ln in lines if ln.startswith("bad")]
    assert len(bad) == 3 * (3 * chain.n + 3)
    assert set(bad) == {f"bad {NONFINITE_INPUT} 1"}, sorted(set(bad))
    assert {ln for ln in lines if ln.startswith("ok")} == {f"ok {OK}"}


def _at_rest(ctrl, chain, q0, steps, spike_at=None, spike=None):
    """`steps` periods at rest at q0 (qd = 0, tau_c = 0, a steady 0.5 N push on x) with one
    input replaced by `spike` (which, value) at period `spike_at`: torques and statuses."""
    taus, sts, xs = [], [], []
    for k in range(steps):
        q, qd, tc, f = q0.copy(), np.zeros(chain.n), np.zeros(chain.n), np.array([0.5, 0.0, 0.0])
        if k == spike_at:
            {"force": f, "qd": qd}[spike[0]][0] = spike[1]
        tau, st = ctrl.step(q, qd, tc, f)
        taus.append(np.array(tau, float))
        sts.append(st)
        xs.append(np.array(ctrl.desired()[1], float))
    return np.array(taus), np.array(sts), np.array(xs)


@pytest.mark.parametrize("prec", ["double", "float"])
@pytest.mark.parametrize("spike", [("force", 1e3), ("force", -600.0), ("qd", 1e3), ("qd", -40.0)])
def test_one_absurd_sample_is_not_used(folders, prec, spike):
    chain, by_prec = folders
    q0 = np.array([0.4, 1.2], np.float32).astype(float)
    steps, at = 600, 100
    c = folder_controller(by_prec[prec], chain, q0, precision=prec)
    for make in (lambda: ReferenceController(chain, q0), lambda: c):
        ctrl = make()
        ctrl.reset(q0)
        tau0, st0, x0 = _at_rest(ctrl, chain, q0, steps)
        ctrl.reset(q0)
        tau1, st1, x1 = _at_rest(ctrl, chain, q0, steps, at, spike)
        assert st1[at] == IMPLAUSIBLE_INPUT and np.all(tau1[at] == 0.0)
        assert np.all(np.delete(st1, at) == OK) and np.all(st0 == OK)
        # the estimate did not move; the torque is back within 20 periods (it ramps up from 0
        # at the rate limit, then the state is the undisturbed one, one period late)
        tol = 1e-9 if prec == "double" or isinstance(ctrl, ReferenceController) else 1e-5
        assert np.max(np.abs(x1[at:] - x0[at - 1 : -1])) <= tol
        late = slice(at + 20, steps)
        shifted = slice(at + 19, steps - 1)
        assert np.max(np.abs(tau1[late] - tau0[shifted])) <= tol * max(1.0, np.abs(tau0).max())


def test_limits_default_from_the_labels():
    chain = ensure_designed(load(EXAMPLE))  # the bounds left at 0 are derived by the design
    it, c = chain.intention, chain.controller
    assert c.force_limit == pytest.approx(20.0 * (max(map(abs, it.force_centres)) + it.force_width))
    assert c.joint_speed_limit == pytest.approx(10.0 * (max(map(abs, c.rate_centres)) + c.rate_width))
    assert math.isfinite(c.force_limit) and c.force_limit > 0
