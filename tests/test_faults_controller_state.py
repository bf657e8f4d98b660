"""The generated controller refuses a state it did not make (issue 29, item 5): a zeroed state
that never went through init, a corrupted index (w1_cur = 7: an out-of-bounds read and write
before), switches or the init fault overwritten, or the check word changed. step returns
BAD_STATE with zero torque, the readers write zeros, and nothing is read out of bounds: the
driver runs under AddressSanitizer and UndefinedBehaviorSanitizer (double and float)."""

from __future__ import annotations

import ctypes
import subprocess

import numpy as np
import pytest
from conftest import EXAMPLE, require_sanitizers

from mrmgen.codegen.folder import generate_folder
from mrmgen.config import load
from mrmgen.runtime.build import SANITIZE, compile_objects, compile_program
from mrmgen.runtime.ccontroller import folder_controller
from mrmgen.status import ALL_FLAGS, BAD_STATE, OK

DRIVER = r"""
#include <math.h>
#include <stdio.h>
#include <string.h>
#include "NAME_controller.h"
#define NR1 NAMEU_CTRL_INTENTION_RULES
static NAME_real q0[N], q[N], qd[N], tc[N], f[3], tau[N], qdes[N], x[3], w1[3 * NR1], w2[25 * N], z[N];
static int all_zero(const NAME_real *v, int m) {
    int i;
    for (i = 0; i < m; ++i) if (v[i] != (NAME_real)0) return 0;
    return 1;
}
static void poison(void) {          /* every output NaN: what the readers leave unwritten shows */
    int i;
    for (i = 0; i < N; ++i) tau[i] = qdes[i] = z[i] = (NAME_real)NAN;
    for (i = 0; i < 3; ++i) x[i] = (NAME_real)NAN;
    for (i = 0; i < 3 * NR1; ++i) w1[i] = (NAME_real)NAN;
    for (i = 0; i < 25 * N; ++i) w2[i] = (NAME_real)NAN;
}
/* step on `s` and every reader; prints the status and whether all outputs are zero */
static void probe(const char *what, NAME_ctrl_state *s) {
    int st;
    unsigned int flags;
    poison();
    st = NAME_ctrl_step(s, q, qd, tc, f, tau);
    NAME_ctrl_desired(s, qdes, x);
    NAME_ctrl_weights(s, w1, w2);
    NAME_ctrl_internals(s, NULL, NULL, NULL, z, NULL);
    flags = NAME_ctrl_flags(s);
    printf("%s %d %d %d %u\n", what, st, all_zero(tau, N),
           all_zero(qdes, N) && all_zero(x, 3) && all_zero(w1, 3 * NR1) && all_zero(w2, 25 * N)
               && all_zero(z, N),
           flags);
}
int main(void) {
    static NAME_ctrl_state zeroed, s, copy;
    int j;
    for (j = 0; j < N; ++j) { q0[j] = q[j] = (NAME_real)(0.3 + 0.1 * j); qd[j] = tc[j] = (NAME_real)0; }
    for (j = 0; j < 3; ++j) f[j] = (NAME_real)0.5;
    probe("zeroed", &zeroed);
    NAME_ctrl_set_flags(&zeroed, 3u);     /* does not make it a state */
    probe("zeroed_flags", &zeroed);

    NAME_ctrl_init(&s, q0);
    probe("fresh", &s);
    memcpy(&copy, &s, sizeof s);          /* a copy of a good state is one */
    probe("copy", &copy);

    s.w1_cur = 7u;  probe("w1_cur", &s);  NAME_ctrl_init(&s, q0);
    s.w2_cur = 2u;  probe("w2_cur", &s);  NAME_ctrl_init(&s, q0);
    s.w1_cur = 1u - s.w1_cur;  probe("w1_flip", &s);  NAME_ctrl_init(&s, q0);
    s.flags = 1u;   probe("flags", &s);   NAME_ctrl_init(&s, q0);
    s.fault = 1;    probe("fault", &s);   NAME_ctrl_init(&s, q0);
    s.fault = 9;    probe("fault9", &s);  NAME_ctrl_init(&s, q0);
    s.check ^= 1u;  probe("check", &s);   NAME_ctrl_init(&s, q0);
    s.magic = 0u;   probe("magic", &s);
    NAME_ctrl_init(&s, q0);
    NAME_ctrl_set_flags(&s, 1u);
    probe("set_flags", &s);               /* changed through the API: still good */
    return 0;
}
"""


@pytest.fixture(scope="module")
def chain():
    return load(EXAMPLE)


@pytest.mark.parametrize("precision", ["double", "float"])
def test_a_state_init_did_not_make_is_refused_without_reading_it(tmp_path, chain, precision):
    require_sanitizers()
    folder = generate_folder(chain, tmp_path / "gen", precision=precision).path
    main = tmp_path / "driver.c"
    main.write_text(
        DRIVER.replace("NAMEU", chain.name.upper())
        .replace("NAME", chain.name)
        .replace('\n#include "', f'\n#define N {chain.n}\n#include "', 1)
    )
    flags = ["-std=c99", "-g", "-O1", *SANITIZE, "-fno-omit-frame-pointer"]
    objs = compile_objects(folder, tmp_path / "obj", cflags=flags)
    exe = compile_program(folder, tmp_path / "driver", main, cflags=flags, sources=objs)
    proc = subprocess.run([str(exe)], capture_output=True, text=True, timeout=120)
    assert proc.returncode == 0 and "runtime error" not in proc.stderr, proc.stdout + proc.stderr
    rows = {line.split()[0]: [int(v) for v in line.split()[1:]] for line in proc.stdout.splitlines()}
    refused = ["zeroed", "zeroed_flags", "w1_cur", "w2_cur", "w1_flip", "flags", "fault", "fault9", "check", "magic"]
    for what in refused:
        assert rows[what] == [BAD_STATE, 1, 1, 0], (what, rows[what])
    for what in ("fresh", "copy"):
        assert rows[what][0] == OK and rows[what][3] == ALL_FLAGS, (what, rows[what])
    assert rows["set_flags"][0] == OK and rows["set_flags"][3] == 1
    assert "BAD_STATE = 5" in (folder / f"{chain.name}_controller.h").read_text()


def test_the_wrapper_reports_a_zeroed_state(tmp_path, chain):
    q0 = np.array(chain.simulation.initial_position)
    generate_folder(chain, tmp_path / "gen")
    c = folder_controller(tmp_path / "gen", chain, q0)
    assert c.step(q0, np.zeros(chain.n), np.zeros(chain.n), np.zeros(3))[1] == OK
    ctypes.memset(c._state, 0, ctypes.sizeof(c._state))
    tau, status = c.step(q0, np.zeros(chain.n), np.zeros(chain.n), np.full(3, 0.5))
    assert status == BAD_STATE and np.all(tau == 0.0)
    c.reset(q0)
    assert c.step(q0, np.zeros(chain.n), np.zeros(chain.n), np.zeros(3))[1] == OK
