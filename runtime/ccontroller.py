"""The compiled generated C controller behind the same interface as the Python reference.

`CController(lib, chain)` wraps `<name>_ctrl_*` of a shared library built from a generated folder
(docs/reference/c-api.md): `step(q, qd, tau_c, force) -> (tau, status)`,
`desired() -> (q_d, x_hd)`, the switches of runtime.switches (adaptation, intention, fuzzy, idc,
jtf) and `W1`, `W2` (read through `<name>_ctrl_weights` when the library has it).
`build_c_controller` generates and compiles one. The state lives in a buffer of
`<name>_ctrl_state_size()` bytes that this object owns.
"""

from __future__ import annotations

import ctypes
import tempfile
from pathlib import Path

import numpy as np

from mrmgen.config import Chain
from mrmgen.runtime.build import cached_library_by_content, compile_shared, load_shared
from mrmgen.runtime.switches import ALL_ON, FlagSwitches


class CController(FlagSwitches):
    """`lib`: path of the shared library (or a loaded ctypes.CDLL); `precision` as generated."""

    kind = "c"  # as make_controller and Trajectory name it

    def __init__(self, lib, chain: Chain, q0, precision: str = "double", **switches: bool):
        self.path = None if isinstance(lib, ctypes.CDLL) else Path(lib)  # the library file, when given
        self.lib = lib if self.path is None else load_shared(self.path)
        self.chain, self.n, self.name = chain, chain.n, chain.name
        self.dtype = {"double": np.float64, "float": np.float32}[precision]
        ct = {"double": ctypes.c_double, "float": ctypes.c_float}[precision]
        ptr = ctypes.POINTER(ct)
        fn = lambda s: getattr(self.lib, f"{self.name}_ctrl_{s}")  # noqa: E731
        self._init, self._step, self._desired = fn("init"), fn("step"), fn("desired")
        self._init.restype, self._desired.restype = None, None
        self._step.restype = ctypes.c_int
        self._init.argtypes = [ctypes.c_void_p, ptr]
        self._step.argtypes = [ctypes.c_void_p, ptr, ptr, ptr, ptr, ptr]
        self._desired.argtypes = [ctypes.c_void_p, ptr, ptr]
        size_fn = fn("state_size")
        size_fn.restype, size_fn.argtypes = ctypes.c_size_t, []
        # 8-byte aligned storage for the caller-owned state struct
        self._state = (ctypes.c_double * (size_fn() // 8 + 1))()
        self._sp = ctypes.cast(self._state, ctypes.c_void_p)
        # optional extras of the generated API (weights, flags, internals)
        self._weights = getattr(self.lib, f"{self.name}_ctrl_weights", None)
        if self._weights is not None:
            self._weights.restype, self._weights.argtypes = None, [ctypes.c_void_p, ptr, ptr]
        self._internals = getattr(self.lib, f"{self.name}_ctrl_internals", None)
        if self._internals is not None:
            self._internals.restype, self._internals.argtypes = None, [ctypes.c_void_p] + [ptr] * 5
        self._set_flags = getattr(self.lib, f"{self.name}_ctrl_set_flags", None)
        if self._set_flags is not None:
            self._set_flags.restype, self._set_flags.argtypes = None, [ctypes.c_void_p, ctypes.c_uint]
        self.rules1 = (
            len(chain.intention.force_centres)
            * len(chain.intention.position_offsets)
            * len(chain.intention.velocity_centres)
        )

        # Persistent argument buffers: step() copies into them, no per-call ctypes conversion.
        n = self.n
        self._buf = {
            k: np.zeros(m, self.dtype)
            for k, m in (
                ("q", n),
                ("qd", n),
                ("tau_c", n),
                ("force", 3),
                ("tau", n),
                ("q_d", n),
                ("x_hd", 3),
                ("w1", 3 * self.rules1),
                ("w2", 25 * n),
                ("q_t", n),
                ("qd_d", n),
                ("qdd_d", n),
                ("z", n),
                ("tau_jfl", n),
            )
        }
        self._p = {k: v.ctypes.data_as(ptr) for k, v in self._buf.items()}
        self.set_switches(**switches)  # before init: reset applies them to the new state
        self.reset(q0)

    # ------------------------------------------------------------------ reference-like interface
    def reset(self, q0) -> None:
        self._buf["q"][:] = q0
        self._init(self._sp, self._p["q"])
        self._apply_flags()

    def _apply_flags(self) -> None:
        flags = self._flags()
        if self._set_flags is None:
            if flags != ALL_ON:
                raise RuntimeError(f"{self.name}_ctrl_set_flags is missing: cannot switch parts off")
            return
        self._set_flags(self._sp, flags)

    def flags_word(self) -> int:
        """The flag bits the library's state holds (`<name>_ctrl_flags`): what its step reads."""
        fn = getattr(self.lib, f"{self.name}_ctrl_flags")
        fn.restype, fn.argtypes = ctypes.c_uint, [ctypes.c_void_p]
        return int(fn(self._sp))

    def step(self, q, qd, tau_c, force):
        b, p = self._buf, self._p
        b["q"][:], b["qd"][:], b["tau_c"][:], b["force"][:] = q, qd, tau_c, force
        status = self._step(self._sp, p["q"], p["qd"], p["tau_c"], p["force"], p["tau"])
        return b["tau"].astype(float), status

    def desired(self):
        self._desired(self._sp, self._p["q_d"], self._p["x_hd"])
        return self._buf["q_d"].astype(float), self._buf["x_hd"].astype(float)

    def weights(self):
        """(W1 3 x rules, W2 n x 25) as float arrays, or None when the library has no accessor."""
        if self._weights is None:
            return None
        self._weights(self._sp, self._p["w1"], self._p["w2"])
        return (
            self._buf["w1"].reshape(3, self.rules1).astype(float),
            self._buf["w2"].reshape(self.n, 25).astype(float),
        )

    def internals(self):
        """{q_t, qd_d, qdd_d, z, tau_jfl} of the last step, or None without the accessor."""
        if self._internals is None:
            return None
        keys = ("q_t", "qd_d", "qdd_d", "z", "tau_jfl")
        self._internals(self._sp, *(self._p[k] for k in keys))
        return {k: self._buf[k].astype(float) for k in keys}

    @property
    def z(self):
        """z = ed + g e + tau_jfl of the last step (eq. 30), the error the adaptive law drives to 0."""
        if self._internals is None:
            return None
        self._internals(self._sp, None, None, None, self._p["z"], None)
        return self._buf["z"].astype(float)

    @property
    def W1(self):
        w = self.weights()
        return None if w is None else w[0]

    @property
    def W2(self):
        w = self.weights()
        return None if w is None else w[1]


def build_c_controller(
    chain: Chain, q0, work_dir=None, precision: str = "double", *, cc: str | None = None, cflags=("-O2",), **switches
) -> CController:
    """Generate `chain`'s folder (mrmgen.codegen.folder.generate_folder), compile it into a shared
    library and wrap it. `work_dir` None: a temporary folder, removed once the library is loaded.
    `cc` None: $CC, gcc or clang (build.host_compiler)."""
    from mrmgen.codegen.folder import generate_folder
    from mrmgen.codegen.output_dir import locked

    with tempfile.TemporaryDirectory(prefix=f"mrmgen-{chain.name}-") as tmp:
        work = Path(work_dir if work_dir is not None else tmp)
        with locked(work / "generated"):  # from the generation to the compiled library
            generate_folder(chain, work / "generated", precision)
            return folder_controller(work / "generated", chain, q0, precision, cc, cflags, lib_dir=work, **switches)


def controller_translation_unit(files: dict[str, str], sources: tuple[str, ...]) -> str:
    """The `sources` of a generated folder (`files`: name -> text) as one C text, each local
    header inlined where it is first included: one source text to compile, hash and cache."""
    seen: set[str] = set()

    def expand(name: str) -> list[str]:
        lines = []
        for line in files[name].splitlines():
            head = line.strip()
            if head.startswith('#include "') and head.endswith('"') and head[10:-1] in files:
                header = head[10:-1]
                if header not in seen:
                    seen.add(header)
                    lines += expand(header)
                continue
            lines.append(line)
        return lines

    return "\n".join(line for src in sources for line in expand(src)) + "\n"


def controller_source(chain: Chain, precision: str = "double") -> str:
    """The generated model and controller of `chain` as one translation unit."""
    from mrmgen.codegen.controller_c import controller_sources
    from mrmgen.codegen.model_c import model_sources
    from mrmgen.derivation import derive_model, model_functions

    files = dict(model_sources(model_functions(derive_model(chain)), precision))
    files.update(controller_sources(chain, precision))
    return controller_translation_unit(files, (f"{chain.name}_model.c", f"{chain.name}_controller.c"))


def cached_c_controller(chain: Chain, q0, precision: str = "double", **switches) -> CController:
    """The generated controller of `chain`, compiled once per content in the user's cache: keyed
    by the configuration's hash (`Chain.config_hash`) and the precision (runtime.build's
    `cached_library_by_content`), so a rerun loads the library without deriving or generating."""
    identity = f"controller {chain.config_hash()} {precision}"
    lib = cached_library_by_content(f"{chain.name}_ctrl", identity, lambda: controller_source(chain, precision))
    return CController(lib, chain, q0, precision=precision, **switches)


def folder_controller(
    folder: Path,
    chain: Chain,
    q0,
    precision: str = "double",
    cc: str | None = None,
    cflags=("-O2",),
    lib_dir: Path | None = None,
    **switches,
) -> CController:
    """The controller of an already generated `folder`, compiled into a shared library in
    `lib_dir` (None: a temporary folder, removed once the library is loaded). The folder must
    hold `chain`'s generation in `precision`, and is read-locked while it is compiled."""
    from mrmgen.codegen.generation import reading

    with reading(folder, chain, precision), tempfile.TemporaryDirectory(prefix=f"mrmgen-{chain.name}-") as tmp:
        so = Path(lib_dir if lib_dir is not None else tmp) / f"lib{chain.name}_ctrl.so"
        lib = load_shared(compile_shared(folder, so, cc=cc, cflags=list(cflags)))
    return CController(lib, chain, q0, precision=precision, **switches)
