"""Generated C against the NumPy reference: compile, load with casadi.external, compare.

This module imports nothing of `mrmgen.derivation`: what it checks arrives as compiled C, what it
checks against is `reference.ReferenceModel`.
"""

from __future__ import annotations

import hashlib
import tempfile
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import casadi as ca
import numpy as np

from mrmgen.config import Chain
from mrmgen.errors import NotGeneratedError
from mrmgen.runtime.build import check_compiler, compile_shared, require_loadable
from mrmgen.runtime.reference import ReferenceModel
from mrmgen.runtime.validation.floor import floor, term_magnitudes
from mrmgen.stimuli import random_inputs
from mrmgen.toolchain import MODEL_CHECK_OPT, strict

TOLERANCE = 1e-10  # relative, per sample, against the size of the reference output
# float: single precision's eps (1.2e-7) times the few dozen rounding steps behind one output
FLOAT_TOLERANCE = 1e-5
TOLERANCES = {"double": TOLERANCE, "float": FLOAT_TOLERANCE}

# Generated function -> how the reference computes the same thing from the same inputs.
CHECKS = {
    "idc": lambda ref, a: ref.idc(a["q"], a["qd"], a["qdd"]),
    "friction": lambda ref, a: ref.friction(a["q"], a["qd"]),
    "friction_regressor": lambda ref, a: ref.friction_regressor(a["qd"]),
    "subsystem": lambda ref, a: ref.subsystem(a["q"], a["qd"], a["tau"], a["tau_c"], a["tau_jf"]),
    "fk": lambda ref, a: ref.fk(a["q"]),
    "jacobian": lambda ref, a: ref.jacobian(a["q"]),
    "known_dynamics": lambda ref, a: ref.known_dynamics(a["qd"], a["tau_c"]),
    "kinematics": lambda ref, a: (ref.fk(a["q"]), ref.jacobian(a["q"])),
}


@dataclass
class Row:
    """One compared output: passes when every sample's error <= tolerance * |reference| + floor."""

    function: str
    samples: int
    max_rel_error: float  # at the worst sample: max |got - want| / max |want|
    tolerance: float  # relative
    floor: float = 0.0  # absolute, at the worst sample (floor.py)
    ratio: float | None = None  # worst error / bound; None: relative error against tolerance only
    worst: str = ""  # where the worst sample is and both values there

    @property
    def ok(self) -> bool:
        if self.ratio is None:
            return bool(self.max_rel_error <= self.tolerance)
        return bool(self.ratio <= 1.0)


@dataclass
class VerifyReport:
    robot: str
    library: Path
    rows: list[Row] = field(default_factory=list)
    precision: str = "double"
    files: list[str] = field(default_factory=list)  # a generated folder's files that differ from its manifest

    @property
    def ok(self) -> bool:
        return all(r.ok for r in self.rows) and not self.files

    def table(self) -> str:
        lines = [rows_table(self.rows, "function", prefix=self.robot + "_")]
        lines += [f"MISMATCH: {why}" for why in self.files]
        return "\n".join(lines)


def rows_table(rows: list[Row], heading: str, prefix: str = "") -> str:
    """The comparison table that verify and target-test print; a MISMATCH names where and both values."""
    lines = [
        f"{heading:<34} {'samples':>7} {'max rel. error':>15} {'tolerance':>10} {'abs. floor':>10}  result",
        "-" * 89,
    ]
    for r in rows:
        result = "ok" if r.ok else "MISMATCH" + (f" at {r.worst}" if r.worst else "")
        lines.append(
            f"{prefix + r.function:<34} {r.samples:>7} {r.max_rel_error:>15.3e} "
            f"{r.tolerance:>10.1e} {r.floor:>10.1e}  {result}"
        )
    return "\n".join(lines)


def relative_error(got: np.ndarray, want: np.ndarray) -> float:
    scale = float(np.max(np.abs(want)))
    diff = float(np.max(np.abs(got - want)))
    if scale == 0.0:
        return 0.0 if diff == 0.0 else float("inf")
    return diff / scale


class Worst:
    """The worst sample of one compared output: error against tolerance * |reference| + floor."""

    def __init__(self, tolerance: float):
        self.tolerance, self.ratio, self.rel, self.floor, self.worst = tolerance, 0.0, 0.0, 0.0, ""

    def add(self, got, want, floor: float, where: str, labels: list[str] | None = None) -> None:
        """One sample: `got` and `want` of the same shape (flattened alike), `where` names the
        sample or step, `labels` each component (default: its index)."""
        got, want = np.asarray(got, dtype=float).ravel(), np.asarray(want, dtype=float).ravel()
        diff = np.abs(got - want)
        diff[~np.isfinite(diff)] = np.inf
        i = int(np.argmax(diff)) if diff.size else 0
        d = float(diff[i]) if diff.size else 0.0
        scale = float(np.max(np.abs(want), initial=0.0))
        bound = self.tolerance * scale + float(floor)
        ratio = d / bound if bound > 0 else (0.0 if d == 0.0 else float("inf"))
        if ratio > self.ratio or (ratio == self.ratio == 0.0 and not self.worst):
            self.ratio, self.floor = ratio, float(floor)
            self.rel = d / scale if scale > 0 else (0.0 if d == 0.0 else float("inf"))
            label = labels[i] if labels else f"[{i}]"
            self.worst = f"{where}, {label}: got {got[i]:.9g}, reference {want[i]:.9g}" if diff.size else where

    def row(self, name: str, samples: int) -> Row:
        return Row(name, samples, self.rel, self.tolerance, self.floor, self.ratio, self.worst)

    def fail(self, why: str) -> None:
        self.ratio, self.rel, self.worst = float("inf"), float("inf"), why


def output_labels(chain: Chain, shape: tuple[int, ...]) -> list[str]:
    """Names of the components of an output of `shape` (column-major): joint names where a
    dimension is the number of joints, indices elsewhere."""
    names = [j.name for j in chain.joints]
    shape = tuple(shape) if len(shape) == 2 else (int(np.prod(shape)), 1)
    rows, cols = shape
    out = []
    for c in range(cols):
        for r in range(rows):
            if cols == 1:
                out.append(names[r] if rows == chain.n else f"[{r}]")
            elif cols == chain.n:
                out.append(f"[{r}, {names[c]}]")
            else:
                out.append(f"[{names[r] if rows == chain.n else r}, {c}]")
    return out


def as_precision(x, precision: str) -> np.ndarray:
    x = np.asarray(x, dtype=float)
    return x.astype(np.float32).astype(float) if precision == "float" else x


def compare_library(
    chain: Chain,
    library: Path,
    samples: int = 200,
    seed: int = 0,
    tolerance: float | None = None,
    precision: str = "double",
) -> VerifyReport:
    """Load every generated function from `library` and compare it with the reference; a float
    library is called through ctypes (casadi.external expects double) on inputs rounded to float."""
    ref = ReferenceModel(chain)
    rng = np.random.default_rng(seed)
    inputs = [{k: as_precision(v, precision) for k, v in random_inputs(chain.n, rng).items()} for _ in range(samples)]
    report = VerifyReport(chain.name, Path(library), precision=precision)
    rtol = TOLERANCES[precision] if tolerance is None else tolerance
    require_loadable(Path(library))
    for short, want_fn in CHECKS.items():
        f: Any
        if precision == "float":
            f = FloatFunction(library, f"{chain.name}_{short}")
        else:
            f = ca.external(f"{chain.name}_{short}", str(library))
        floors = floor(term_magnitudes(chain, want_fn, inputs, seed=seed), precision)
        worst = Worst(rtol)
        for s, a in enumerate(inputs):
            got = f(*[a[f.name_in(i)] for i in range(f.n_in())])
            got = [got] if f.n_out() == 1 else list(got)
            want = want_fn(ref, a)
            want = [want] if f.n_out() == 1 else list(want)
            g = np.concatenate([np.asarray(x, dtype=float).ravel(order="F") for x in got])
            w = np.concatenate([np.asarray(x, dtype=float).ravel(order="F") for x in want])
            labels = [
                (f"{f.name_out(o)}" if f.n_out() > 1 else "") + lab
                for o, x in enumerate(want)
                for lab in output_labels(chain, np.shape(np.asarray(x)))
            ]
            worst.add(g, w, floors[s], f"sample {s}", labels)
        report.rows.append(worst.row(short, samples))
    return report


class FloatFunction:
    """A generated function of a float build, called through ctypes the way CasADi's generated
    code is called (arg, res, iw, w, mem), with casadi.external's call convention."""

    def __init__(self, library: Path, name: str):
        import ctypes

        self._ct = ctypes
        lib = ctypes.CDLL(str(Path(library).resolve()))
        self._f = getattr(lib, name)
        ll = ctypes.c_longlong
        for suffix, res in (("n_in", ll), ("n_out", ll)):
            getattr(lib, f"{name}_{suffix}").restype = res
        self._n_in, self._n_out = int(getattr(lib, f"{name}_n_in")()), int(getattr(lib, f"{name}_n_out")())
        for suffix in ("name_in", "name_out", "sparsity_in", "sparsity_out"):
            getattr(lib, f"{name}_{suffix}").argtypes = [ll]
        getattr(lib, f"{name}_name_in").restype = getattr(lib, f"{name}_name_out").restype = ctypes.c_char_p
        getattr(lib, f"{name}_sparsity_in").restype = ctypes.POINTER(ll)
        getattr(lib, f"{name}_sparsity_out").restype = ctypes.POINTER(ll)
        self._names_in = [getattr(lib, f"{name}_name_in")(i).decode() for i in range(self._n_in)]
        self._names_out = [getattr(lib, f"{name}_name_out")(i).decode() for i in range(self._n_out)]
        self._shape_in = [self._shape(getattr(lib, f"{name}_sparsity_in")(i)) for i in range(self._n_in)]
        self._shape_out = [self._shape(getattr(lib, f"{name}_sparsity_out")(i)) for i in range(self._n_out)]
        sz = [ll() for _ in range(4)]
        getattr(lib, f"{name}_work")(*[ctypes.byref(v) for v in sz])
        self._sz = [int(v.value) for v in sz]

    @staticmethod
    def _shape(sp) -> tuple[int, int]:
        rows, cols = int(sp[0]), int(sp[1])
        if int(sp[2]) != 1:  # CasADi's compressed column storage; the generator writes dense outputs
            nnz = int(sp[2 + cols])
            if nnz != rows * cols:
                raise ValueError("sparse outputs are not supported by the float verifier")
        return rows, cols

    def n_in(self) -> int:
        return self._n_in

    def n_out(self) -> int:
        return self._n_out

    def name_in(self, i: int) -> str:
        return self._names_in[i]

    def name_out(self, i: int) -> str:
        return self._names_out[i]

    def __call__(self, *args):
        ct = self._ct
        real = ct.c_float
        ins = [np.ascontiguousarray(np.asarray(a, dtype=np.float32).ravel(order="F")) for a in args]
        outs = [np.zeros(r * c, dtype=np.float32) for r, c in self._shape_out]
        n_arg, n_res, n_iw, n_w = self._sz
        arg = (ct.POINTER(real) * max(n_arg, 1))(*[x.ctypes.data_as(ct.POINTER(real)) for x in ins])
        res = (ct.POINTER(real) * max(n_res, 1))(*[x.ctypes.data_as(ct.POINTER(real)) for x in outs])
        iw = (ct.c_longlong * (n_iw + 1))()
        w = (real * (n_w + 1))()
        rc = self._f(arg, res, iw, w, ct.c_int(0))
        if rc != 0:
            raise RuntimeError(f"generated function returned {rc}")
        got = [o.astype(float).reshape(shape, order="F") for o, shape in zip(outs, self._shape_out)]
        return got[0] if self._n_out == 1 else tuple(got)


def verify_chain(
    chain: Chain,
    out_dir: Path | None = None,
    samples: int = 200,
    seed: int = 0,
    cc: str | None = None,
    mf=None,
    precision: str = "double",
) -> VerifyReport:
    """Generate (`precision`), compile the model (`check_compiler`), compare with the
    reference; in double the controller too, step by step, as `verify_folder` does (its C and its
    baked-in parameters). `mf`: the chain's model functions if the caller has them already."""
    from mrmgen.runtime.validation.controller_check import compare_controller

    with tempfile.TemporaryDirectory() as tmp:
        folder = Path(out_dir) if out_dir is not None else Path(tmp) / chain.name
        controller = precision == "double"  # the step-by-step reference check is double's
        lib = model_library(
            chain,
            folder,
            Path(tmp) / f"lib{chain.name}_model.so",
            cc=cc,
            cflags=strict(precision),
            mf=mf,
            precision=precision,
            controller=controller,
        )
        report = compare_library(chain, lib, samples=samples, seed=seed, precision=precision)
        if controller:
            report.rows += compare_controller(chain, lib, seed=seed)
        return report


def verify_folder(chain: Chain, folder: Path, samples: int = 200, seed: int = 0, cc: str | None = None) -> VerifyReport:
    """Check every file of an existing generated folder (generated from `chain`, double) against
    the SHA-256 its manifest records, compile its model and controller, and compare both with
    the references (the model's functions; the controller step by step, controller_check.py);
    a folder of another configuration is refused. The folder is read-locked meanwhile (no
    generate nor build), and a library or object there that is not this generation's (an
    earlier one's, or changed since mrmgen build recorded it) is a mismatch."""
    from mrmgen.codegen.generation import foreign_products, reading
    from mrmgen.runtime.validation.controller_check import compare_controller

    folder = Path(folder)
    with reading(folder, chain, "double") as manifest:
        changed = changed_files(folder, manifest)
        changed += [
            f"{name}: not built from this generation (an earlier generation's, or changed since mrmgen build "
            "recorded it): remove it, or run mrmgen build"
            for name in foreign_products(folder, manifest, set(manifest.get("files", [])))
        ]
        with tempfile.TemporaryDirectory() as tmp:
            lib = compile_shared(
                folder,
                Path(tmp) / f"lib{chain.name}.so",
                cc=check_compiler(cc),
                cflags=[*strict("double"), MODEL_CHECK_OPT],
                sources=[f"{chain.name}_model.c", f"{chain.name}_controller.c"],
            )
            report = compare_library(chain, lib, samples=samples, seed=seed)
            report.rows += compare_controller(chain, lib, seed=seed)
    report.files = changed
    return report


def changed_files(folder: Path, manifest: dict) -> list[str]:
    """What differs between `folder` and the SHA-256 of each file its manifest records."""
    digests = manifest.get("sha256")
    if not isinstance(digests, dict) or not digests:
        raise NotGeneratedError(
            f"{folder}: its manifest.json records no SHA-256 of the files (an older mrmgen); generate it again"
        )
    out = []
    for rel, want in sorted(digests.items()):
        path = folder / rel
        try:
            got = hashlib.sha256(path.read_bytes()).hexdigest()
        except OSError as exc:
            out.append(f"{rel}: cannot be read ({exc.strerror})")
            continue
        if got != want:
            out.append(f"{rel}: SHA-256 {got[:16]}... differs from the manifest's {str(want)[:16]}... (changed)")
    return out


def model_library(
    chain: Chain,
    folder: Path,
    lib: Path,
    cc: str | None = None,
    cflags=(),
    mf=None,
    precision: str = "double",
    controller: bool = False,
) -> Path:
    """Generate `chain` into `folder` and compile its `<name>_model.c` (with `controller`, its
    controller too) into the shared library `lib`, which casadi.external (double) or
    FloatFunction (float) loads; the folder stays locked from the one to the other."""
    from mrmgen.codegen.folder import generate_folder  # generation is a stage before this one
    from mrmgen.codegen.output_dir import locked

    sources = [f"{chain.name}_model.c", *([f"{chain.name}_controller.c"] if controller else [])]
    with locked(folder):
        generate_folder(chain, folder, precision=precision, mf=mf)
        cc = check_compiler(cc)
        return compile_shared(folder, lib, cc=cc, cflags=[*cflags, MODEL_CHECK_OPT], sources=sources)
