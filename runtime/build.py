"""Compiler driver: build a generated folder for the host or a Cortex-M4 target.

The generated Makefile is the build description; this module only picks the toolchain, passes
CC/CFLAGS, and reports a missing toolchain by the Debian package that provides it.
"""
from __future__ import annotations

import json
import os
import shutil
import subprocess
from pathlib import Path

STRICT = ["-std=c99", "-Wall", "-Wextra", "-Wpedantic", "-Wconversion", "-Wshadow"]

TARGETS = {
    # target: (compiler, CFLAGS, Debian package)
    "host": (None, ["-O2"], "gcc"),
    "cortex-m4": ("arm-none-eabi-gcc",
                  ["-mcpu=cortex-m4", "-mthumb", "-mfloat-abi=hard", "-mfpu=fpv4-sp-d16", "-O2",
                   "-ffunction-sections", "-fdata-sections"],
                  "gcc-arm-none-eabi libnewlib-arm-none-eabi"),
}
_PACKAGES = {"gcc": "gcc", "cc": "gcc", "clang": "clang", "arm-none-eabi-gcc": TARGETS["cortex-m4"][2],
             "qemu-system-arm": "qemu-system-arm", "make": "make"}


class BuildError(RuntimeError):
    """A toolchain is missing or a compilation failed (exit status 3 on the command line)."""


def require_tool(name: str) -> str:
    path = shutil.which(name)
    if path is None:
        pkg = _PACKAGES.get(name, name)
        what = "packages" if " " in pkg else "package"
        raise BuildError(f"{name} not found: install the Debian {what} {pkg} (apt-get install {pkg})")
    return path


def host_compiler(cc: str | None = None) -> str:
    if cc:
        return require_tool(cc)
    env = os.environ.get("CC")
    if env:
        return require_tool(env)
    for cand in ("gcc", "clang", "cc"):
        if shutil.which(cand):
            return cand
    return require_tool("gcc")


def _run(cmd: list[str], cwd: Path | None = None, env: dict | None = None) -> None:
    proc = subprocess.run(cmd, cwd=cwd, env=env, capture_output=True, text=True)
    if proc.returncode != 0:
        raise BuildError(f"command failed ({proc.returncode}): {' '.join(cmd)}\n{proc.stdout}{proc.stderr}")


def robot_name(folder: Path) -> str:
    try:
        return json.loads((Path(folder) / "manifest.json").read_text())["robot"]
    except (OSError, ValueError, KeyError):
        raise BuildError(f"{folder}: not a generated folder (no readable manifest.json)") from None


def build_folder(folder: Path, target: str = "host", cc: str | None = None,
                 cflags: list[str] | None = None, werror: bool = True) -> Path:
    """Run the generated Makefile for `target`; returns the static library it built."""
    folder = Path(folder)
    if target not in TARGETS:
        raise BuildError(f"unknown target {target!r} (choose {', '.join(TARGETS)})")
    name = robot_name(folder)
    tool, flags, _ = TARGETS[target]
    compiler = host_compiler(cc) if tool is None else require_tool(cc or tool)
    make = require_tool("make")
    flags = list(cflags if cflags is not None else flags) + (["-Werror"] if werror else [])
    args = [f"CC={compiler}", f"CFLAGS={' '.join(flags)}"]
    if target != "host":
        args.append(f"AR={require_tool('arm-none-eabi-ar')}")
    _run([make, "-s", "clean"], cwd=folder)
    _run([make, "-s", *args], cwd=folder)
    return folder / f"lib{name}.a"


def compile_shared(folder: Path, sources: list[str], out: Path, cc: str | None = None,
                   cflags: list[str] | None = None) -> Path:
    """Compile sources of a generated folder into a shared library (for casadi.external/ctypes)."""
    folder, out = Path(folder), Path(out)
    out.parent.mkdir(parents=True, exist_ok=True)
    flags = cflags if cflags is not None else ["-O2"]
    cmd = [host_compiler(cc), *STRICT, "-Werror", *flags, "-fPIC", "-shared",
           *[str(folder / s) for s in sources], "-o", str(out), "-lm"]
    _run(cmd)
    return out
