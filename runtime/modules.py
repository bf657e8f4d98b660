"""The generated module firmware and head node (controller.layout = "modules", docs/bus.md),
compiled on the host and driven through ctypes.

`NodeLibrary` loads one shared library built from every node's sources of `modules/` (each
node's .c compiled as its own translation unit, as on its own processor); `Module` and `Head`
wrap one node's state and calls; `IdealBus` runs a whole period with every message delivered
before it is used (the layout's reference, which the central controller must equal) behind the
controller interface of the simulation (runtime.protocol).
"""

from __future__ import annotations

import ctypes
import hashlib
import tempfile
from pathlib import Path

import numpy as np

from mrmgen.config import Chain
from mrmgen.runtime.build import compile_shared, generator_digest, host_compiler, load_shared
from mrmgen.runtime.switches import FlagSwitches
from mrmgen.status import OK

_REAL = {"double": ctypes.c_double, "float": ctypes.c_float}
_DTYPE = {"double": np.float64, "float": np.float32}


def module_sources(chain: Chain, precision: str = "double") -> dict[str, str]:
    """The files of the chain's `modules/` folder, by name within it (generated, nothing written)."""
    from mrmgen.codegen.modules_c import FOLDER, modules_sources
    from mrmgen.derivation import derive_model, model_functions

    files = modules_sources(chain, precision, model_functions(derive_model(chain)))
    return {f.removeprefix(f"{FOLDER}/"): text for f, text in files.items()}


def build_node_library(files: dict[str, str], out: Path, precision: str = "double", cflags=("-O2",)) -> Path:
    """Every node's .c of `files` (module_sources) compiled with the strict flags into one shared
    library `out`."""
    from mrmgen.toolchain import strict

    with tempfile.TemporaryDirectory(prefix="mrmgen-modules-") as tmp:
        for name, text in files.items():
            (Path(tmp) / name).write_text(text)
        sources = sorted(f for f in files if f.endswith(".c"))
        return compile_shared(Path(tmp), out, cflags=[*cflags, *strict(precision)], sources=sources)


def cached_node_library(chain: Chain, precision: str = "double") -> Path:
    """The chain's node library, compiled once per configuration, precision, compiler and
    generator in the user's cache (runtime.cache), as cached_c_controller does for the central one."""
    from mrmgen.runtime.cache import cached_file

    key = f"modules\n{chain.config_hash()}\n{precision}\n{host_compiler()}\n{generator_digest()}"
    digest = hashlib.sha256(key.encode()).hexdigest()[:32]

    def build(out: Path) -> None:
        build_node_library(module_sources(chain, precision), out, precision)

    return cached_file(digest, f"lib{chain.name}_nodes.so", build)


class _Node:
    """One node's state buffer and functions `<stem>_<fn>` of the library."""

    def __init__(self, lib: ctypes.CDLL, stem: str, precision: str):
        self.lib, self.stem, self.precision = lib, stem, precision
        self.real = _REAL[precision]
        size = self.fn("state_size", ctypes.c_size_t)
        self._state = (ctypes.c_double * (size() // 8 + 1))()  # 8-byte aligned
        self.sp = ctypes.cast(self._state, ctypes.c_void_p)
        self._receive = self.fn("receive", ctypes.c_int, ctypes.c_void_p, ctypes.c_char_p, ctypes.c_size_t)
        self._set_flags = self.fn("set_flags", None, ctypes.c_void_p, ctypes.c_uint)
        self._set_timeout = self.fn("set_timeout", None, ctypes.c_void_p, ctypes.c_uint32)
        self._counters = self.fn("counters", None, ctypes.c_void_p, ctypes.POINTER(ctypes.c_uint32))
        self._counts = (ctypes.c_uint32 * 3)()

    def fn(self, name: str, restype, *argtypes):
        f = getattr(self.lib, f"{self.stem}_{name}")
        f.restype, f.argtypes = restype, list(argtypes)
        return f

    def receive(self, msg: bytes) -> int:
        """A message heard on the bus -> the node's <name>_bus_rx code."""
        return self._receive(self.sp, msg, len(msg))

    def set_flags(self, flags: int) -> None:
        self._set_flags(self.sp, flags)

    def set_timeout(self, periods: int) -> None:
        self._set_timeout(self.sp, periods)

    def counters(self) -> dict[str, int]:
        """The node's bus counters: messages dropped (length, kind, checksum), messages its
        sequence numbers say were lost, and whether it has timed out."""
        self._counters(self.sp, self._counts)
        return dict(zip(("rx_bad", "rx_lost", "timed_out"), self._counts[:]))


class Module(_Node):
    """Joint module m (1-based)."""

    def __init__(self, lib: ctypes.CDLL, name: str, m: int, precision: str, state_bytes: int):
        super().__init__(lib, f"{name}_module{m}", precision)
        r, ptr = self.real, ctypes.POINTER(self.real)
        self.m = m
        self._init = self.fn("init", None, ctypes.c_void_p, r)
        self._sense = self.fn("sense", ctypes.c_int, ctypes.c_void_p, r, r, r, ctypes.c_char_p)
        self._step = self.fn("step", ctypes.c_int, ctypes.c_void_p, r, r, r, ptr)
        u32 = ctypes.POINTER(ctypes.c_uint32)
        self._internals = self.fn("internals", None, ctypes.c_void_p, ptr, ptr, ptr, u32)
        self._msg = ctypes.create_string_buffer(state_bytes)
        self._tau = r()
        self._w2, self._z, self._age = (r * 25)(), r(), ctypes.c_uint32()

    def reset(self, q0: float) -> None:
        self._init(self.sp, q0)

    def sense(self, q: float, qd: float, tau_c: float) -> tuple[int, bytes]:
        """(input status, the STATE message)"""
        st = self._sense(self.sp, q, qd, tau_c, self._msg)
        return st, self._msg.raw

    def step(self, q: float, qd: float, tau_c: float) -> tuple[float, int]:
        st = self._step(self.sp, q, qd, tau_c, ctypes.byref(self._tau))
        return float(self._tau.value), st

    def internals(self) -> dict:
        """W2 (25), z, and the age of the held target in periods."""
        self._internals(self.sp, self._w2, ctypes.byref(self._z), None, ctypes.byref(self._age))
        return {"w2": np.array(self._w2[:], float), "z": float(self._z.value), "age": int(self._age.value)}


class Head(_Node):
    def __init__(self, lib: ctypes.CDLL, name: str, n: int, precision: str, target_bytes: int, rules: int):
        super().__init__(lib, f"{name}_head", precision)
        ptr = ctypes.POINTER(self.real)
        self.n, self.target_bytes = n, target_bytes
        self._init = self.fn("init", None, ctypes.c_void_p, ptr)
        self._ready = self.fn("ready", ctypes.c_int, ctypes.c_void_p)
        self._step = self.fn("step", ctypes.c_int, ctypes.c_void_p, ptr, ctypes.c_char_p)
        self._desired = self.fn("desired", None, ctypes.c_void_p, ptr, ptr)
        self._weights = self.fn("weights", None, ctypes.c_void_p, ptr)
        self._q0 = (self.real * n)()
        self._force = (self.real * 3)()
        self._targets = ctypes.create_string_buffer(n * target_bytes)
        self._q_d, self._x_hd = (self.real * n)(), (self.real * 3)()
        self._w1 = (self.real * (3 * rules))()
        self.rules = rules

    def reset(self, q0) -> None:
        self._q0[:] = [float(v) for v in q0]
        self._init(self.sp, self._q0)

    def ready(self) -> bool:
        return bool(self._ready(self.sp))

    def step(self, force) -> tuple[int, list[bytes]]:
        """(status, the TARGET message for each module)"""
        self._force[:] = [float(v) for v in force]
        st = self._step(self.sp, self._force, self._targets)
        raw, b = self._targets.raw, self.target_bytes
        return st, [raw[i * b : (i + 1) * b] for i in range(self.n)]

    def desired(self) -> tuple[np.ndarray, np.ndarray]:
        self._desired(self.sp, self._q_d, self._x_hd)
        return np.array(self._q_d[:], float), np.array(self._x_hd[:], float)

    def weights(self) -> np.ndarray:
        self._weights(self.sp, self._w1)
        return np.array(self._w1[:], float).reshape(3, self.rules)


class Nodes(FlagSwitches):
    """The head and the n modules of a chain, from one node library; the switches apply to all."""

    def __init__(self, lib, chain: Chain, q0, precision: str = "double"):
        from mrmgen.messages import STATE, TARGET

        self.lib = lib if isinstance(lib, ctypes.CDLL) else load_shared(Path(lib))
        self.chain, self.n, self.precision = chain, chain.n, precision
        self.dtype = _DTYPE[precision]
        it = chain.intention
        rules = len(it.force_centres) * len(it.position_offsets) * len(it.velocity_centres)
        self.head = Head(self.lib, chain.name, chain.n, precision, TARGET.size(precision), rules)
        self.modules = [
            Module(self.lib, chain.name, m, precision, STATE.size(precision)) for m in range(1, chain.n + 1)
        ]
        self.reset(q0)

    def reset(self, q0) -> None:
        q0 = np.asarray(q0, float)
        self.head.reset(q0)
        for mod, q in zip(self.modules, q0):
            mod.reset(float(q))
        self._apply_flags()

    def _apply_flags(self) -> None:
        flags = self._flags()
        for node in (self.head, *self.modules):
            node.set_flags(flags)

    def set_timeout(self, periods: int) -> None:
        for node in (self.head, *self.modules):
            node.set_timeout(periods)


class IdealBus(Nodes):
    """The nodes with every message of a period delivered before it is used: one `step` is the
    period of docs/bus.md with no delay and no loss, behind the interface of the central
    controller (runtime.protocol), so that the two can be compared step by step."""

    kind = "modules"

    def step(self, q, qd, tau_c, force) -> tuple[np.ndarray, int]:
        states = []
        first = OK
        for mod, a, b, c in zip(self.modules, q, qd, tau_c):
            st, msg = mod.sense(float(a), float(b), float(c))
            states.append(msg)
            first = first or st
        for i, msg in enumerate(states):  # the head and the modules after the sender hear it
            self.head.receive(msg)
            for mod in self.modules[i + 1 :]:
                mod.receive(msg)
        st, targets = self.head.step(force)
        first = first or st
        for i, msg in enumerate(targets):  # module i + 1 and those after it
            for mod in self.modules[i:]:
                mod.receive(msg)
        tau = np.zeros(self.n)
        for i, (mod, a, b, c) in enumerate(zip(self.modules, q, qd, tau_c)):
            tau[i], st = mod.step(float(a), float(b), float(c))
            first = first or st
        return tau, first

    def desired(self) -> tuple[np.ndarray, np.ndarray]:
        return self.head.desired()

    @property
    def W1(self) -> np.ndarray:
        return self.head.weights()

    @property
    def W2(self) -> np.ndarray:
        return np.array([mod.internals()["w2"] for mod in self.modules])

    @property
    def z(self) -> np.ndarray:
        return np.array([mod.internals()["z"] for mod in self.modules])
