"""Why a target's controller differs from the host's in the last bits: its C library's `exp`,
`sin`, `cos`, `tanh` (the functions the generated C calls) against the host's glibc.

Builds one small program twice, for the host and for each target (the target's compiler, flags,
startup code and C library, as in the generated target/ folder), evaluates each function in float
and double on 2000 arguments in [-4, 4], and counts the results whose bits differ and by how many
units in the last place.

    python benchmarks/check_libm.py [--target cortex-m4 rv32imafc aarch64-linux]
"""

from __future__ import annotations

import argparse
import tempfile
from pathlib import Path

from mrmgen.codegen.folder import generate_folder
from mrmgen.codegen.target_c import family_templates
from mrmgen.config import load
from mrmgen.runtime.build import host_compiler, run_command
from mrmgen.runtime.validation.target import run_on_qemu
from mrmgen.targets import DEFAULT_TARGET, TARGETS
from mrmgen.toolchain import STD

EXAMPLE = Path(__file__).resolve().parents[1] / "examples" / "paper_2dof.toml"
FUNCTIONS = ("expf", "sinf", "cosf", "tanhf", "exp", "sin", "cos", "tanh")
PROGRAM = r"""
#include "platform.h"
#include <math.h>
#include <stdio.h>
#include <string.h>
int main(void) {
    for (int i = 0; i < 2000; ++i) {
        float x = -4.0f + 8.0f * (float)i / 2000.0f, f[4] = {expf(x), sinf(x), cosf(x), tanhf(x)};
        double d = -4.0 + 8.0 * (double)i / 2000.0, g[4] = {exp(d), sin(d), cos(d), tanh(d)};
        unsigned long fb[4];
        unsigned long long gb[4];
        for (int k = 0; k < 4; ++k) {
            unsigned int u;
            memcpy(&u, &f[k], 4);
            fb[k] = u;
            memcpy(&gb[k], &g[k], 8);
        }
        printf("%lx %lx %lx %lx %llx %llx %llx %llx\n", fb[0], fb[1], fb[2], fb[3], gb[0], gb[1], gb[2], gb[3]);
    }
    printf("done\n");
    return 0;
}
"""


def results(text: str) -> list[list[int]]:
    return [[int(v, 16) for v in line.split()] for line in text.splitlines() if line.strip() and line != "done"]


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--target", nargs="+", choices=list(TARGETS), default=[DEFAULT_TARGET])
    args = ap.parse_args()
    with tempfile.TemporaryDirectory() as tmp:
        host_dir = Path(tmp) / "host"
        host_dir.mkdir()
        (host_dir / "platform.h").write_text("")
        (host_dir / "libm.c").write_text(PROGRAM)
        run_command([host_compiler(), STD, "-O2", "libm.c", "-lm", "-o", "libm"], cwd=host_dir)
        host = results(run_command([str(host_dir / "libm")]).stdout)
        print(f"{'target':<14} " + " ".join(f"{f:>12}" for f in FUNCTIONS) + "   (differing of 2000, max ulp)")
        for name in args.target:
            t = TARGETS[name]
            folder = generate_folder(load(EXAMPLE), Path(tmp) / name, target_name=name).path / "target"
            (folder / "libm.c").write_text(PROGRAM)
            extra = [f for f in family_templates(t) if f.endswith(".c")]
            cmd = [t.cc, *t.arch, *t.libc, STD, "-O2", *t.link, "libm.c", *extra, "-lm", "-o", "libm.elf"]
            run_command(cmd, cwd=folder)
            got = results(run_on_qemu(folder / "libm.elf", target_name=name))
            cells = []
            for k in range(len(FUNCTIONS)):
                ulps = [abs(a[k] - b[k]) for a, b in zip(host, got)]
                cells.append(f"{sum(u > 0 for u in ulps):>6} {max(ulps):>5}")
            print(f"{name:<14} " + " ".join(f"{c:>12}" for c in cells), flush=True)


if __name__ == "__main__":
    main()
