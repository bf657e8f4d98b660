"""mrmgen: modular robot manipulator -> validated embedded adaptive fuzzy impedance controller.

The Python API mirrors the command line: `load` a configuration, `derive` its symbolic model,
`generate` the C folder, `build` it, `verify` it against the NumPy reference, `simulate` the
closed loop, `target_test` it on a Cortex-M4 under QEMU, `import_urdf` a real arm; `run`
chains derive, generate, build, verify and simulate.
"""

from mrmgen.api import build, derive, generate, import_urdf, run, simulate, target_test, verify
from mrmgen.config import Chain, ConfigError, load
from mrmgen.version import __version__

__all__ = [
    "Chain",
    "ConfigError",
    "load",
    "derive",
    "generate",
    "build",
    "verify",
    "simulate",
    "target_test",
    "import_urdf",
    "run",
    "__version__",
]
