"""The Python API: each function is one stage of the data flow; the CLI is a thin layer over it."""
from __future__ import annotations

from pathlib import Path
from typing import TYPE_CHECKING

from .config import Chain, load

if TYPE_CHECKING:
    from .derive.symbolic import SymbolicModel


def _chain(config: "Chain | str | Path") -> Chain:
    return config if isinstance(config, Chain) else load(config)


def derive(config: "Chain | str | Path") -> "SymbolicModel":
    """Derive the SymPy model (kinematics, IDC, friction, regressor, subsystem) of a chain."""
    from .derive.symbolic import derive_model
    return derive_model(_chain(config))


def generate(config, out_dir, precision: str = "double"):
    """Write the generated folder (model C, controller C, build files, manifest) into `out_dir`."""
    from .generate import generate_folder
    return generate_folder(_chain(config), Path(out_dir), precision=precision)


def build(out_dir, target: str = "host", **kw):
    """Compile a generated folder; returns the path of the built library."""
    from .runtime.build import build_folder
    return build_folder(Path(out_dir), target=target, **kw)


def verify(config, out_dir=None, samples: int = 200, seed: int = 0):
    """Generate, compile, and compare every generated function with the NumPy reference."""
    from .runtime.verify import verify_chain
    return verify_chain(_chain(config), out_dir=out_dir, samples=samples, seed=seed)


def target_test(config, precision: str = "double", work_dir=None):
    """Build the generated target program for Cortex-M4, run it on QEMU, compare with the reference."""
    from .runtime.target import target_test as run
    return run(_chain(config), precision=precision, work_dir=work_dir)


def import_urdf(urdf, base_link: str, tip_link: str, **options) -> str:
    """TOML configuration text for the chain between two links of a URDF (see mrmgen.urdf)."""
    from .urdf import import_urdf as run
    return run(urdf, base_link, tip_link, **options)


def simulate(config, out_dir=None, controller: str = "c", duration: float | None = None,
             seed: int | None = None, progress: bool = False, **options) -> dict:
    """Closed loop of MODEL.md 7-8 (true plant, simulated human, the controller); returns the
    metrics, and with `out_dir` writes metrics.json and the figures (see runtime/simulate.py)."""
    from .runtime.simulate import simulate as run
    return run(_chain(config), out_dir, controller=controller, duration=duration, seed=seed,
               progress=progress, **options)
