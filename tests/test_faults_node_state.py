"""The nodes of controller.layout = "modules" refuse a state they did not make, as the central
controller does (tests/test_faults_controller_state.py): a zeroed module or head state, an index
overwritten after init (w2_cur = 7 in a module, w1_cur = 7 in the head: out-of-bounds reads and
writes before), switches, fault or timed_out overwritten, or a check word changed. step returns
BAD_STATE with zero torque, sense says BAD_STATE in its STATE, receive keeps nothing
(RX_BAD_STATE), the readers write zeros and nothing of the state is written; the head's targets
carry BAD_STATE, so a bad node stops every module. The driver runs the nodes of a generated
modules/ folder under AddressSanitizer and UndefinedBehaviorSanitizer (double and float)."""

from __future__ import annotations

import shutil
import subprocess

import pytest
from conftest import EXAMPLE, require_sanitizers

from mrmgen.codegen.folder import generate_folder
from mrmgen.config import load, with_overrides
from mrmgen.runtime.build import SANITIZE
from mrmgen.status import ALL_FLAGS, BAD_STATE, BUS_TIMEOUT, OK, UPSTREAM_FAULT
from mrmgen.toolchain import strict

RX_USED, RX_BAD_STATE = 0, 5  # <name>_bus_rx: kept; not looked at, the node's own state fails its check

COMMON = r"""
#include <math.h>
#include <stdio.h>
#include <string.h>
#include "NAME_head.h"
#include "NAME_module1.h"
#include "NAME_module2.h"
#define N 2
#define NR1 NAMEU_HEAD_INTENTION_RULES
typedef NAME_bus_real real;
static const real Q0[N] = {(real)0.4, (real)1.2};
static const real FORCE[3] = {(real)0.5, (real)-0.25, (real)0.5};
static int all_zero(const real *v, int m) {
    int i;
    for (i = 0; i < m; ++i) if (v[i] != (real)0) return 0;
    return 1;
}
/* the case `what` alone: `setup` on the state `st`, then `probe` */
#define CASE(what, st, setup, probe) \
    if (!strcmp(only, what)) { setup; probe(what, &st); }
static void poison(real *v, int m) {  /* NaN: what a reader leaves unwritten shows */
    int i;
    for (i = 0; i < m; ++i) v[i] = (real)NAN;
}
"""

# Module M's probe: receive its TARGET, step, every reader and setter; `untouched` whether the
# state's bytes are as before, `seq_only` whether sense then changed its sequence number alone.
MODULE = r"""
static void probe_mM(const char *what, NAME_moduleM_state *s) {
    static NAME_moduleM_state before, after;
    const NAME_bus_target_msg tm = {M, NAMEU_NODE_OK, 1u, Q0[M - 1], 0, 0, 0};
    uint8_t tgt[NAMEU_BUS_TARGET_BYTES], msg[NAMEU_BUS_STATE_BYTES];
    NAME_bus_state_msg sm;
    real tau = (real)NAN, w2[25], z = (real)NAN, tau_jfl = (real)NAN;
    uint32_t age = 99u, c[3] = {9u, 9u, 9u};
    int rx, st, sensed, untouched, readers;
    unsigned int flags;
    poison(w2, 25);
    NAME_bus_pack_target(&tm, tgt);
    memcpy(&before, s, sizeof *s);
    rx = NAME_moduleM_receive(s, tgt, sizeof tgt);
    st = NAME_moduleM_step(s, Q0[M - 1], (real)0, (real)0, &tau);
    NAME_moduleM_internals(s, w2, &z, &tau_jfl, &age);
    NAME_moduleM_counters(s, c);
    flags = NAME_moduleM_flags(s);
    readers = all_zero(w2, 25) && z == (real)0 && tau_jfl == (real)0 && age == 0u && c[0] == 0u && c[1] == 0u
              && c[2] == 0u && flags == 0u;
    NAME_moduleM_set_flags(s, 3u);
    NAME_moduleM_set_timeout(s, 7u);
    untouched = memcmp(&before, s, sizeof *s) == 0;
    memcpy(&before, s, sizeof *s);
    sensed = NAME_moduleM_sense(s, Q0[M - 1], (real)0.125, (real)0, msg);
    memcpy(&after, s, sizeof *s);
    after.tx_seq = before.tx_seq;
    (void)NAME_bus_unpack_state(msg, sizeof msg, &sm);
    printf("mM_%s step=%d tau0=%d rx=%d readers0=%d flags=%u untouched=%d sense=%d msg=%u values0=%d "
           "seq_only=%d seq=%u\n",
           what, st, tau == (real)0, rx, readers, flags, untouched, sensed, (unsigned)sm.status,
           sm.q == (real)0 && sm.qd == (real)0, memcmp(&after, &before, sizeof after) == 0,
           (unsigned)(uint16_t)(s->tx_seq - before.tx_seq));
}

/* One case per run (argv[2]), so that a case that crashes hides no other. */
static void cases_mM(const char *only) {
    static NAME_moduleM_state s, copy;
    real tau;
    CASE("zeroed", s, (void)0, probe_mM);
    CASE("zeroed_flags", s, NAME_moduleM_set_flags(&s, 3u), probe_mM);  /* does not make it a state */
    NAME_moduleM_init(&s, Q0[M - 1]);
    CASE("fresh", s, (void)0, probe_mM);
    CASE("copy", copy, memcpy(&copy, &s, sizeof s), probe_mM);          /* a copy of a good state is one */
    CASE("w2_cur", s, s.w2_cur = 7u, probe_mM);
    CASE("w2_flip", s, s.w2_cur = 1u - s.w2_cur, probe_mM);
    CASE("flags", s, s.flags = 1u, probe_mM);
    CASE("fault", s, s.fault = 1, probe_mM);
    CASE("timed_out", s, s.timed_out = 1, probe_mM);
    CASE("timed_out9", s, s.timed_out = 9, probe_mM);
    CASE("check", s, s.check ^= 1u, probe_mM);
    CASE("magic", s, s.magic = 0u, probe_mM);
    CASE("set_flags", s, NAME_moduleM_set_flags(&s, 1u), probe_mM);   /* changed through the API: still good */
    /* timed out through its steps: still a state, BUS_TIMEOUT */
    CASE("timeout_api", s,
         (NAME_moduleM_set_timeout(&s, 0u), (void)NAME_moduleM_step(&s, Q0[M - 1], (real)0, (real)0, &tau),
          (void)NAME_moduleM_step(&s, Q0[M - 1], (real)0, (real)0, &tau)),
         probe_mM);
}
"""

HEAD = r"""
/* The head's probe: receive every module's STATE, ready and every reader and setter, then step
 * and unpack its TARGETs as a module does. */
static void probe_head(const char *what, NAME_head_state *s) {
    static NAME_head_state before, after;
    uint8_t msg[NAMEU_BUS_STATE_BYTES], targets[N][NAMEU_BUS_TARGET_BYTES];
    real q_d[N], x_hd[3], w1[3 * NR1];
    uint32_t c[3] = {9u, 9u, 9u};
    int rx = 0, ready, st, untouched, readers, j, statuses = 1, values0 = 1, codes = 1;
    unsigned int flags;
    poison(q_d, N);
    poison(x_hd, 3);
    poison(w1, 3 * NR1);
    memcpy(&before, s, sizeof *s);
    for (j = 0; j < N; ++j) {
        const NAME_bus_state_msg sm = {(uint8_t)(j + 1), NAMEU_NODE_OK, 1u, Q0[j], 0};
        NAME_bus_pack_state(&sm, msg);
        rx |= NAME_head_receive(s, msg, sizeof msg);
    }
    ready = NAME_head_ready(s);
    NAME_head_desired(s, q_d, x_hd);
    NAME_head_weights(s, w1);
    NAME_head_counters(s, c);
    flags = NAME_head_flags(s);
    readers = all_zero(q_d, N) && all_zero(x_hd, 3) && all_zero(w1, 3 * NR1) && c[0] == 0u && c[1] == 0u
              && c[2] == 0u && flags == 0u;
    NAME_head_set_flags(s, 3u);
    NAME_head_set_timeout(s, 7u);
    untouched = memcmp(&before, s, sizeof *s) == 0;
    memcpy(&before, s, sizeof *s);
    st = NAME_head_step(s, FORCE, targets);
    memcpy(&after, s, sizeof *s);
    after.tx_seq = before.tx_seq;
    for (j = 0; j < N; ++j) {
        NAME_bus_target_msg tm;
        codes &= NAME_bus_unpack_target(targets[j], sizeof targets[j], &tm) == NAMEU_BUS_RX_USED && tm.node == j + 1;
        statuses &= tm.status == (uint8_t)st;
        values0 &= tm.q_d == (real)0 && tm.qd_d == (real)0 && tm.qdd_d == (real)0 && tm.tau_jf == (real)0;
    }
    printf("head_%s step=%d rx=%d ready=%d readers0=%d flags=%u untouched=%d targets=%d carried=%d values0=%d "
           "seq_only=%d seq=%u\n",
           what, st, rx, ready, readers, flags, untouched, codes, statuses, values0,
           memcmp(&after, &before, sizeof after) == 0, (unsigned)(uint16_t)(s->tx_seq - before.tx_seq));
}

static void cases_head(const char *only) {
    static NAME_head_state s, copy;
    uint8_t targets[N][NAMEU_BUS_TARGET_BYTES];
    CASE("zeroed", s, (void)0, probe_head);
    CASE("zeroed_flags", s, NAME_head_set_flags(&s, 3u), probe_head);
    NAME_head_init(&s, Q0);
    CASE("fresh", s, (void)0, probe_head);
    CASE("copy", copy, memcpy(&copy, &s, sizeof s), probe_head);
    CASE("w1_cur", s, s.w1_cur = 7u, probe_head);
    CASE("w1_flip", s, s.w1_cur = 1u - s.w1_cur, probe_head);
    CASE("flags", s, s.flags = 1u, probe_head);
    CASE("fault", s, s.fault = 1, probe_head);
    CASE("timed_out", s, s.timed_out = 1, probe_head);
    CASE("timed_out9", s, s.timed_out = 9, probe_head);
    CASE("check", s, s.check ^= 1u, probe_head);
    CASE("magic", s, s.magic = 0u, probe_head);
    CASE("set_flags", s, NAME_head_set_flags(&s, 1u), probe_head);
    /* timed out through its steps (no STATE came): still a state, BUS_TIMEOUT */
    CASE("timeout_api", s,
         (NAME_head_set_timeout(&s, 0u), (void)NAME_head_step(&s, FORCE, targets),
          (void)NAME_head_step(&s, FORCE, targets)),
         probe_head);
}

/* The bus: a good period, then one node's state overwritten; two more periods. Each prints the
 * head's receive codes of the STATEs, its step and every module's step. */
static NAME_head_state h;
static NAME_module1_state m1;
static NAME_module2_state m2;
static void bus_period(const char *what) {
    uint8_t s1[NAMEU_BUS_STATE_BYTES], s2[NAMEU_BUS_STATE_BYTES], targets[N][NAMEU_BUS_TARGET_BYTES];
    real tau1 = (real)NAN, tau2 = (real)NAN;
    int r1, r2, hs, st1, st2;
    (void)NAME_module1_sense(&m1, Q0[0], (real)0, (real)0, s1);
    (void)NAME_module2_sense(&m2, Q0[1], (real)0, (real)0, s2);
    r1 = NAME_head_receive(&h, s1, sizeof s1);
    r2 = NAME_head_receive(&h, s2, sizeof s2);
    (void)NAME_module2_receive(&m2, s1, sizeof s1);
    hs = NAME_head_step(&h, FORCE, targets);
    (void)NAME_module1_receive(&m1, targets[0], sizeof targets[0]);
    (void)NAME_module2_receive(&m2, targets[0], sizeof targets[0]);
    (void)NAME_module2_receive(&m2, targets[1], sizeof targets[1]);
    st1 = NAME_module1_step(&m1, Q0[0], (real)0, (real)0, &tau1);
    st2 = NAME_module2_step(&m2, Q0[1], (real)0, (real)0, &tau2);
    printf("bus_%s rx=%d,%d head=%d m1=%d m2=%d tau0=%d\n", what, r1, r2, hs, st1, st2,
           (st1 == 0 || tau1 == (real)0) && (st2 == 0 || tau2 == (real)0));
}
static void bus_init(void) {
    NAME_head_init(&h, Q0);
    NAME_module1_init(&m1, Q0[0]);
    NAME_module2_init(&m2, Q0[1]);
}

/* argv[1] argv[2]: "m1 CASE", "m2 CASE", "head CASE", "bus module1" or "bus head" */
int main(int argc, char **argv) {
    const char *node = argc > 2 ? argv[1] : "", *only = argc > 2 ? argv[2] : "";
    if (!strcmp(node, "m1")) cases_m1(only);
    if (!strcmp(node, "m2")) cases_m2(only);
    if (!strcmp(node, "head")) cases_head(only);
    if (!strcmp(node, "bus")) {
        bus_init();
        bus_period("good");
        if (!strcmp(only, "module1")) m1.w2_cur = 7u;
        if (!strcmp(only, "head")) h.w1_cur = 7u;
        bus_period("a");
        bus_period("b");
    }
    return 0;
}
"""


def driver(name: str) -> str:
    modules = [
        MODULE.replace("moduleM", f"module{m}").replace("_mM", f"_m{m}").replace("mM_", f"m{m}_") for m in (1, 2)
    ]
    modules = [text.replace("[M - 1]", f"[{m - 1}]").replace("{M, ", f"{{{m}, ") for m, text in zip((1, 2), modules)]
    return (COMMON + "".join(modules) + HEAD).replace("NAMEU", name.upper()).replace("NAME", name)


def _rows(stdout: str) -> dict[str, dict]:
    """`name key=value ...` lines -> {name: {key: int, or the text of a list}}"""
    rows = {}
    for line in stdout.splitlines():
        what, *fields = line.split()
        rows[what] = {k: v if "," in v else int(v) for k, v in (f.split("=") for f in fields)}
    return rows


REFUSED_MODULE = ["zeroed", "zeroed_flags", "w2_cur", "w2_flip", "flags", "fault", "timed_out", "timed_out9"]
REFUSED_MODULE += ["check", "magic"]
REFUSED_HEAD = [w.replace("w2_", "w1_") for w in REFUSED_MODULE]
GOOD = ["fresh", "copy", "set_flags", "timeout_api"]
RUNS = [(node, w) for node in ("m1", "m2") for w in [*REFUSED_MODULE, *GOOD]]
RUNS += [("head", w) for w in [*REFUSED_HEAD, *GOOD]] + [("bus", "module1"), ("bus", "head")]
COMPILERS = [cc for cc in ("gcc", "clang") if shutil.which(cc)]


@pytest.fixture(scope="module", params=[(p, cc) for p in ("double", "float") for cc in COMPILERS], ids="-".join)
def runs(request, tmp_path_factory) -> dict[tuple[str, str], dict]:
    """Per case of RUNS its rows, or {"failed": the sanitizers' report}: the driver built from a
    generated modules/ folder with the strict flags, ASan and UBSan, one process per case."""
    precision, cc = request.param
    require_sanitizers(cc)
    chain = with_overrides(load(EXAMPLE), {"controller": {"layout": "modules"}})
    tmp = tmp_path_factory.mktemp(f"nodes-{precision}-{cc}")
    folder = generate_folder(chain, tmp / "gen", precision=precision).path / "modules"
    (folder / "driver.c").write_text(driver(chain.name))
    sources = ["driver.c"] + [
        f"{chain.name}_{node}{s}.c" for node in ("head", "module1", "module2") for s in ("", "_model")
    ]
    flags = [*strict(precision), "-g", "-O1", *SANITIZE, "-fno-omit-frame-pointer"]
    r = subprocess.run([cc, *flags, *sources, "-lm", "-o", "driver"], cwd=folder, capture_output=True, text=True)
    assert r.returncode == 0, r.stderr
    out = {}
    for case in RUNS:
        proc = subprocess.run([str(folder / "driver"), *case], capture_output=True, text=True, timeout=60)
        clean = proc.returncode == 0 and "runtime error" not in proc.stderr
        out[case] = _rows(proc.stdout) if clean else {"failed": proc.stdout + proc.stderr[-3000:]}
    return out


def _row(runs, node: str, what: str) -> dict:
    """The row of case `what` of `node`: its run ended clean and printed it."""
    rows = runs[(node, what)]
    assert "failed" not in rows, rows["failed"]
    assert f"{node}_{what}" in rows, rows
    return rows[f"{node}_{what}"]


def _subset(row: dict, want: dict) -> dict:
    return {k: row[k] for k in want}


@pytest.mark.parametrize("what", REFUSED_MODULE)
@pytest.mark.parametrize("m", [1, 2])
def test_a_module_refuses_a_state_init_did_not_make(runs, m, what):
    """Zero torque and BAD_STATE from step, a STATE saying BAD_STATE with zero values and the next
    sequence number, nothing kept from a message, zeros from every reader, and no byte of the state
    written but the sequence number."""
    want = {"step": BAD_STATE, "tau0": 1, "rx": RX_BAD_STATE, "readers0": 1, "flags": 0, "untouched": 1}
    want |= {"sense": BAD_STATE, "msg": BAD_STATE, "values0": 1, "seq_only": 1, "seq": 1}
    assert _row(runs, f"m{m}", what) == want


# A state init made, a copy of one, one whose switches were changed through the API, and one timed
# out through its steps (a state still, sealed with timed_out: the timeout is its status).
MODULE_GOOD = {
    "fresh": {"step": OK, "rx": RX_USED, "flags": ALL_FLAGS, "sense": OK, "msg": OK, "values0": 0},
    "set_flags": {"step": OK, "flags": 1},
    "timeout_api": {"step": BUS_TIMEOUT, "sense": BUS_TIMEOUT, "msg": BUS_TIMEOUT, "rx": RX_USED, "readers0": 0},
}
MODULE_GOOD["copy"] = MODULE_GOOD["fresh"]
HEAD_GOOD = {
    "fresh": {"step": OK, "rx": RX_USED, "ready": 1, "flags": ALL_FLAGS, "readers0": 0, "targets": 1},
    "set_flags": {"step": OK, "flags": 1},
    "timeout_api": {"step": BUS_TIMEOUT, "rx": RX_USED, "readers0": 0, "targets": 1},
}
HEAD_GOOD["fresh"] |= {"carried": 1, "values0": 0}
HEAD_GOOD["timeout_api"] |= {"carried": 1}
HEAD_GOOD["copy"] = HEAD_GOOD["fresh"]


@pytest.mark.parametrize("what", GOOD)
@pytest.mark.parametrize("m", [1, 2])
def test_a_module_works_as_before_on_the_states_init_makes(runs, m, what):
    want = MODULE_GOOD[what]
    assert _subset(_row(runs, f"m{m}", what), want) == want


@pytest.mark.parametrize("what", REFUSED_HEAD)
def test_the_head_refuses_a_state_init_did_not_make(runs, what):
    """BAD_STATE from step, in every TARGET (with zero values and the next sequence number), nothing
    kept from a STATE, not ready, zeros from every reader, no byte written but the sequence number."""
    want = {"step": BAD_STATE, "rx": RX_BAD_STATE, "ready": 0, "readers0": 1, "flags": 0, "untouched": 1}
    want |= {"targets": 1, "carried": 1, "values0": 1, "seq_only": 1, "seq": 1}
    assert _row(runs, "head", what) == want


@pytest.mark.parametrize("what", GOOD)
def test_the_head_works_as_before_on_the_states_init_makes(runs, what):
    want = HEAD_GOOD[what]
    assert _subset(_row(runs, "head", what), want) == want


@pytest.mark.parametrize("bad", ["module1", "head"])
def test_a_bad_node_stops_every_module(runs, bad):
    """A module's overwritten state: its STATEs (taken, as each has the next sequence number) make
    the head send UPSTREAM_FAULT, so the other module stops too; the head's: its BAD_STATE targets
    stop both modules. Every stopped module commands zero."""
    rows = runs[("bus", bad)]
    assert "failed" not in rows, rows["failed"]
    assert rows["bus_good"] == {"rx": "0,0", "head": OK, "m1": OK, "m2": OK, "tau0": 1}
    if bad == "module1":
        want = {"rx": "0,0", "head": UPSTREAM_FAULT, "m1": BAD_STATE, "m2": UPSTREAM_FAULT, "tau0": 1}
    else:
        want = {"rx": "5,5", "head": BAD_STATE, "m1": UPSTREAM_FAULT, "m2": UPSTREAM_FAULT, "tau0": 1}
    assert rows["bus_a"] == rows["bus_b"] == want
