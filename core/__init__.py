"""mrmgen: modular robot manipulator -> validated embedded adaptive fuzzy impedance controller.

The Python API mirrors the command line: `load` a configuration, `derive` its symbolic model,
`generate` the C folder, `build` it, `verify` it against the NumPy reference.
"""
from .config import Chain, ConfigError, load
from .api import derive, generate, build, verify, target_test, import_urdf

__all__ = ["Chain", "ConfigError", "load", "derive", "generate", "build", "verify", "target_test",
           "import_urdf"]
__version__ = "0.1.0"
