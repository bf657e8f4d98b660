"""Whether the check build's compiler and level change what the model computes: the 24-joint
random chain's model file built with gcc and clang at -O0, -O1 and -O2, every function evaluated
through casadi.external on the same 50 random inputs, the largest difference from gcc -O2
printed per build (docs/validation.md: verify builds at -O0, with clang when installed).

    python benchmarks/check_builds.py [--joints 24] [--samples 50]
"""

from __future__ import annotations

import argparse
import shutil
import tempfile
from pathlib import Path

import casadi as ca
import numpy as np

from mrmgen.codegen.model_c import model_sources
from mrmgen.derivation import derive_model, model_functions
from mrmgen.runtime.build import compile_shared
from mrmgen.runtime.testdata.chains import random_chain
from mrmgen.toolchain import strict


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--joints", type=int, default=24)
    ap.add_argument("--samples", type=int, default=50)
    args = ap.parse_args()
    chain = random_chain(args.joints, 1, name="chk")
    mf = model_functions(derive_model(chain))
    rng = np.random.default_rng(0)
    inputs = {
        f.name(): [[rng.normal(0, 1, f.numel_in(i)) for i in range(f.n_in())] for _ in range(args.samples)] for f in mf
    }
    builds = [(cc, opt) for cc in ("gcc", "clang") if shutil.which(cc) for opt in ("-O0", "-O1", "-O2")]
    with tempfile.TemporaryDirectory() as tmp:
        folder = Path(tmp)
        for name, text in model_sources(mf).items():
            (folder / name).write_text(text)
        outputs = {}
        for cc, opt in builds:
            lib = compile_shared(
                folder, folder / f"lib{cc}{opt}.so", cc=cc, cflags=[*strict("double"), opt], sources=["chk_model.c"]
            )
            outputs[cc, opt] = {
                f.name(): [np.concatenate([np.ravel(np.array(r)) for r in _call(ca.external(f.name(), str(lib)), x)])
                           for x in inputs[f.name()]]
                for f in mf
            }  # fmt: skip
    ref = outputs["gcc", "-O2"]
    print(f"{args.joints} joints, {len(mf.functions)} functions, {args.samples} inputs each\n")
    print("| build | max abs difference from gcc -O2 |")
    print("| --- | ---: |")
    for key, out in outputs.items():
        diff = max(float(np.max(np.abs(a - b))) for name in out for a, b in zip(out[name], ref[name]))
        print(f"| {key[0]} {key[1]} | {diff:g} |")


def _call(fn: ca.Function, args) -> list:
    out = fn(*args)
    return list(out) if isinstance(out, (list, tuple)) else [out]


if __name__ == "__main__":
    main()
