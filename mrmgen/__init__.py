"""mrmgen: modular robot manipulator -> validated embedded adaptive fuzzy impedance controller.

The Python API mirrors the command line: `load` a configuration, `derive` its symbolic model,
`generate` the C folder, `build` it, `verify` it against the NumPy reference, `simulate` the
closed loop, `campaign` it across what is uncertain, `tune` its gains, `target_test` it on a Cortex-M4 under QEMU,
`import_urdf` a real arm, `assemble` a robot from modules, `identify` its friction from a logged
experiment; `run` chains derive, generate, build, verify and simulate.
"""

from __future__ import annotations

import importlib

from mrmgen.version import __version__

TYPE_CHECKING = False  # not typing's: `import typing` would cost more than all the rest here
if TYPE_CHECKING:
    from typing import Any

    from mrmgen.api import (
        assemble,
        build,
        campaign,
        derive,
        generate,
        identify,
        import_urdf,
        run,
        simulate,
        target_test,
        tune,
        verify,
    )
    from mrmgen.config import Chain, ConfigError, load

__all__ = [
    "Chain",
    "ConfigError",
    "load",
    "derive",
    "generate",
    "build",
    "verify",
    "simulate",
    "campaign",
    "tune",
    "target_test",
    "import_urdf",
    "assemble",
    "identify",
    "run",
    "__version__",
]

# Imported on first use, so that `import mrmgen` (and the command line's start, which must be
# interruptible without a traceback) costs nothing until a function is called.
_HOME = {"Chain": "mrmgen.config", "ConfigError": "mrmgen.config", "load": "mrmgen.config"}


def __getattr__(name: str) -> Any:
    if name in __all__:
        value = getattr(importlib.import_module(_HOME.get(name, "mrmgen.api")), name)
        globals()[name] = value
        return value
    raise AttributeError(f"module 'mrmgen' has no attribute {name!r}")


def __dir__() -> list[str]:
    return sorted(set(globals()) | set(__all__))
