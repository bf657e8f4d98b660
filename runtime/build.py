"""Compiler driver: build a generated folder for the host or a target (mrmgen.targets), and compile
its sources into shared libraries, programs or objects for tests and benchmarks.

The generated Makefile is the build description for users; this module picks the toolchain,
passes CC/CFLAGS, and reports a missing toolchain by the Debian package that provides it.
"""

from __future__ import annotations

import ctypes
import errno
import functools
import json
import os
import shutil
import subprocess
import tempfile
from collections.abc import Callable, Iterable, Sequence
from pathlib import Path
from typing import NamedTuple

from mrmgen.errors import BuildError, FileSystemError, NotGeneratedError, OutputDirError
from mrmgen.targets import TARGETS as CROSS_TARGETS
from mrmgen.targets import tool_packages


class Target(NamedTuple):
    """A build target: its compiler and archiver, default CFLAGS, and where the compiler comes from."""

    cc: str | None  # None: the host compiler ($CC, gcc, clang)
    ar: str | None  # None: the Makefile's default
    cflags: list[str]
    package: str  # the Debian packages of cc


TARGETS = {
    "host": Target(None, None, ["-O2"], "gcc"),
    **{name: Target(t.cc, t.ar, list(t.cflags), t.packages) for name, t in CROSS_TARGETS.items()},
}
_PACKAGES = {
    "gcc": "gcc",
    "cc": "gcc",
    "clang": "clang",
    **tool_packages(),
    "size": "binutils",
    "make": "make",
}


def require_tool(name: str) -> str:
    path = shutil.which(name)
    if path is None:
        if name not in _PACKAGES:  # a compiler the user named: no package to suggest
            raise BuildError(f"{name} not found: no such executable on PATH")
        pkg = _PACKAGES[name]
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


def check_compiler(cc: str | None = None) -> str:
    """The compiler of mrmgen's own check builds of the model file (verify, bench_model.py): `cc`
    or $CC when given, else clang when installed (it compiles the 24-joint model file at -O0 in
    0.52 s against gcc's 0.81-0.95 s, `benchmarks/bench_model.py --sizes 24 --cc ...`), else the
    host compiler. Both compile the generated C warning-free with the strict flags."""
    if cc or os.environ.get("CC") or not shutil.which("clang"):
        return host_compiler(cc)
    return "clang"


def run_command(
    cmd: list[str], cwd: Path | None = None, env: dict | None = None, writes: Path | None = None
) -> subprocess.CompletedProcess:
    """Run `cmd`; a failure raises BuildError with its output, or FileSystemError when the folder
    it `writes` into is on a file system that refused (full, read-only): not the build's fault."""
    proc = subprocess.run(cmd, cwd=cwd, env=env, capture_output=True, text=True)
    if proc.returncode != 0:
        refused = _refusing(Path(writes), proc.stdout + proc.stderr) if writes is not None else None
        if refused is not None:
            raise refused
        raise BuildError(f"command failed ({proc.returncode}): {' '.join(cmd)}\n{proc.stdout}{proc.stderr}")
    return proc


def _refusing(folder: Path, output: str) -> FileSystemError | None:
    """The file system of `folder` refusing writes, judged after a command that wrote there failed
    printing `output`: mounted read-only, or full (the system's message for it printed, or no
    space left)."""
    try:
        st = os.statvfs(folder)
    except OSError:
        return None
    if st.f_flag & os.ST_RDONLY:
        return FileSystemError(errno.EROFS, os.strerror(errno.EROFS), str(folder))
    if os.strerror(errno.ENOSPC) in output or st.f_bavail == 0:
        return FileSystemError(errno.ENOSPC, os.strerror(errno.ENOSPC), str(folder))
    return None


def require_loadable(library: Path) -> None:
    """Refuse, naming its folder, a library on a file system mounted noexec, from which no code can
    be loaded by its path (casadi.external, ctypes): a FileSystemError, not a load failure."""
    folder = Path(library).parent
    try:
        noexec = bool(os.statvfs(folder).f_flag & os.ST_NOEXEC)
    except OSError:
        return
    if noexec:
        temporary = folder.is_relative_to(tempfile.gettempdir())
        hint = " (set TMPDIR to a folder on another file system)" if temporary else ""
        why = f"the file system is mounted noexec: compiled code cannot be loaded from it{hint}"
        raise FileSystemError(errno.EACCES, why, str(folder))


def _manifest(folder: Path) -> dict:
    """The manifest of the generated folder `folder`, or NotGeneratedError."""
    try:
        manifest = json.loads((Path(folder) / "manifest.json").read_text())
    except (OSError, ValueError):
        manifest = None
    if not isinstance(manifest, dict) or not isinstance(manifest.get("robot"), str):
        raise NotGeneratedError(
            f"{folder}: not a generated folder (no readable manifest.json); "
            f"run mrmgen generate CONFIG -o {folder} first"
        )
    return manifest


def build_folder(
    folder: Path, target: str = "host", cc: str | None = None, cflags: list[str] | None = None, werror: bool = True
) -> Path:
    """Run the generated Makefile for `target`; returns the static library it built. The folder
    is locked for it (no generate, verify or other build meanwhile); a link or anything but a
    regular file where the Makefile writes is refused; what it built is recorded in build.json
    (codegen/folder.py), so that a new generation drops it and verify can tell it is this one's."""
    from mrmgen.codegen.generation import BUILD_RECORD, build_products
    from mrmgen.codegen.output_dir import locked

    folder = Path(folder)
    if target not in TARGETS:
        raise NotGeneratedError(f"unknown target {target!r} (choose {', '.join(TARGETS)})")
    with locked(folder, exclusive=True, create=False):
        manifest = _manifest(folder)
        name = str(manifest["robot"])
        products = build_products(manifest)
        for rel in [*products, BUILD_RECORD]:
            p = folder / rel
            if p.is_symlink() or (os.path.lexists(p) and not p.is_file()):
                raise OutputDirError(
                    f"{p}: {'a symbolic link' if p.is_symlink() else 'not a plain file'} where the Makefile writes; "
                    "refusing to build through it (remove it)"
                )
        tgt = TARGETS[target]
        compiler = host_compiler(cc) if tgt.cc is None else require_tool(cc or tgt.cc)
        make = require_tool("make")
        flags = list(cflags if cflags is not None else tgt.cflags) + (["-Werror"] if werror else [])
        args = [f"CC={compiler}", f"CFLAGS={' '.join(flags)}"] + ([f"AR={require_tool(tgt.ar)}"] if tgt.ar else [])
        (folder / BUILD_RECORD).unlink(missing_ok=True)  # no record of products being replaced
        run_command([make, "-s", "clean"], cwd=folder, writes=folder)
        run_command([make, "-s", *args], cwd=folder, writes=folder)
        _record_build(folder, manifest, products, target)
    return folder / f"lib{name}.a"


def _record_build(folder: Path, manifest: dict, products: list[str], target: str) -> None:
    """build.json: the products there now with their SHA-256, for the generation built."""
    import hashlib

    from mrmgen.codegen.generation import BUILD_RECORD, BUILDER
    from mrmgen.codegen.output_dir import write_file

    files = {}
    for rel in products:
        p = folder / rel
        if p.is_file() and not p.is_symlink():
            files[rel] = hashlib.sha256(p.read_bytes()).hexdigest()
    record = {"generator": BUILDER, "config_sha256": manifest.get("config_sha256"), "target": target, "files": files}
    fd, tmp = tempfile.mkstemp(dir=folder, prefix=f".{BUILD_RECORD}.")
    os.close(fd)
    try:
        write_file(Path(tmp), json.dumps(record, indent=2, sort_keys=True) + "\n", folder / BUILD_RECORD)
        mask = os.umask(0)
        os.umask(mask)
        os.chmod(tmp, 0o666 & ~mask)  # mkstemp's 0600 would become the file's mode
        os.replace(tmp, folder / BUILD_RECORD)
    finally:
        Path(tmp).unlink(missing_ok=True)


def object_sizes(objects: Sequence[Path], size_tool: str = "size") -> list[tuple[int, int, int]]:
    """(text, data, bss) of each object, in order, from binutils' `size`."""
    out = run_command([require_tool(size_tool), *map(str, objects)]).stdout
    rows = [[int(v) for v in line.split()[:3]] for line in out.splitlines()[1:]]
    return [(text, data, bss) for text, data, bss in rows]


def library_sources(folder: Path) -> list[Path]:
    """Every .c of a generated folder except the example program."""
    return sorted(p for p in Path(folder).glob("*.c") if p.name != "example_main.c")


def _sources(folder: Path, sources) -> list[str]:
    if sources is None:
        return [str(s) for s in library_sources(folder)]
    return [str(s if Path(s).is_absolute() else Path(folder) / s) for s in sources]


def compile_shared(
    folder: Path,
    out: Path,
    cc: str | None = None,
    cflags: Sequence[str] = ("-O2",),
    sources: Iterable[str | Path] | None = None,
) -> Path:
    """`cc -shared -fPIC cflags sources -lm -o out` (for casadi.external or ctypes); sources are
    relative to `folder` and default to its library sources. The library is linked under a
    temporary name beside `out` and renamed onto it, then its SHA-256 is recorded beside it
    (`intact_library`): an interrupted or killed build never leaves a torn `out` that looks
    finished."""
    from mrmgen.runtime.cache import DIGEST_SUFFIX, file_digest

    folder, out = Path(folder), Path(out)
    out.parent.mkdir(parents=True, exist_ok=True)
    digest = out.with_name(out.name + DIGEST_SUFFIX)
    digest.unlink(missing_ok=True)  # no record of a library that is being replaced
    with tempfile.TemporaryDirectory(prefix=f".{out.name}.", dir=out.parent) as tmp:
        part = Path(tmp) / out.name
        run_command(
            [
                host_compiler(cc),
                "-shared",
                "-fPIC",
                *cflags,
                f"-I{folder}",
                *_sources(folder, sources),
                "-o",
                str(part),
                "-lm",
            ],
            writes=out.parent,
        )
        with open(part, "rb") as f:
            os.fsync(f.fileno())
        os.replace(part, out)
        (Path(tmp) / digest.name).write_text(file_digest(out) + "\n")
        os.replace(Path(tmp) / digest.name, digest)
    return out


def intact_library(path: Path) -> bool:
    """`path` is a library compile_shared finished: its SHA-256 is the one recorded beside it."""
    from mrmgen.runtime.cache import intact

    return intact(Path(path))


def compile_program(
    folder: Path,
    out: Path,
    main: Path,
    cc: str | None = None,
    cflags: Sequence[str] = ("-O2",),
    sources: Iterable[str | Path] | None = None,
    ldflags: Sequence[str] = (),
) -> Path:
    """An executable from `main` plus the folder's library sources."""
    folder, out = Path(folder), Path(out)
    out.parent.mkdir(parents=True, exist_ok=True)
    run_command(
        [
            host_compiler(cc),
            *cflags,
            f"-I{folder}",
            str(main),
            *_sources(folder, sources),
            "-o",
            str(out),
            *ldflags,
            "-lm",
        ],
        writes=out.parent,
    )
    return out


def compile_objects(
    folder: Path,
    outdir: Path,
    cc: str | None = None,
    cflags: Sequence[str] = ("-O2",),
    sources: Iterable[str | Path] | None = None,
) -> list[Path]:
    """One object per source (`cc -c`), e.g. to measure code size."""
    folder, outdir = Path(folder), Path(outdir)
    outdir.mkdir(parents=True, exist_ok=True)
    objs = []
    for src in _sources(folder, sources):
        obj = outdir / (Path(src).stem + ".o")
        run_command([host_compiler(cc), *cflags, f"-I{folder}", "-c", src, "-o", str(obj)], writes=outdir)
        objs.append(obj)
    return objs


def load_shared(path: Path) -> ctypes.CDLL:
    """The shared library `path`, loaded from the bytes of one checked descriptor whose SHA-256
    is the one recorded beside it when it was built (runtime/cache.py `load_library`): never a
    path checked earlier, nor someone else's file."""
    from mrmgen.runtime.cache import load_library

    return load_library(Path(path))


# The Debian packages that hold each compiler's sanitizer runtime (clang only recommends its own,
# so an install without recommends leaves it out).
SANITIZER_PACKAGES = {"clang": "libclang-rt-dev", "gcc": "libasan8 libubsan1", "cc": "libasan8 libubsan1"}
SANITIZE = ("-fsanitize=address,undefined", "-fno-sanitize-recover=all")


def sanitizer_problem(cc: str | None = None) -> str | None:
    """None if `cc` compiles, links and runs a program with SANITIZE; else why not, naming the
    Debian package that provides the runtime (one probe per compiler and process)."""
    compiler = host_compiler(cc)
    if compiler not in _SANITIZER_PROBES:
        _SANITIZER_PROBES[compiler] = _probe_sanitizers(compiler)
    return _SANITIZER_PROBES[compiler]


_SANITIZER_PROBES: dict[str, str | None] = {}


def _probe_sanitizers(compiler: str) -> str | None:
    with tempfile.TemporaryDirectory() as tmp:
        src, exe = Path(tmp) / "probe.c", Path(tmp) / "probe"
        src.write_text("int main(void) { return 0; }\n")
        proc = subprocess.run([compiler, *SANITIZE, str(src), "-o", str(exe)], capture_output=True, text=True)
        if proc.returncode == 0:
            proc = subprocess.run([str(exe)], capture_output=True, text=True)
        if proc.returncode == 0:
            return None
    name = Path(compiler).name
    pkg = next((p for k, p in SANITIZER_PACKAGES.items() if name.startswith(k)), SANITIZER_PACKAGES["clang"])
    first = (proc.stderr.strip().splitlines() or ["(no output)"])[-1]
    return (
        f"{name} cannot build programs with {' '.join(SANITIZE)}: its sanitizer runtime is missing "
        f"(install the Debian package {pkg}: apt-get install {pkg}); {first}"
    )


@functools.cache  # once per compiler and process: a compiler is not replaced under a run
def compiler_identity(cc: str) -> str:
    """What names the code a compiler makes: its resolved path and the first line of its
    `--version` (an upgrade changes it), for the cache keys of compiled libraries."""
    path = shutil.which(cc) or cc
    try:
        out = subprocess.run([path, "--version"], capture_output=True, text=True, timeout=60).stdout
    except (OSError, subprocess.SubprocessError):
        out = ""
    return f"{os.path.realpath(path)} {(out.splitlines() or ['(no --version)'])[0]}"


def _strict_flags(opt: str) -> list[str]:
    """The flags `_compile_text` compiles with: `opt` and the strict flags."""
    from mrmgen.toolchain import strict

    return [opt, *strict("double")]


def _library_key(*parts: str, opt: str) -> str:
    """A cache key of a compiled library: `parts`, every flag it is compiled with, and the
    compiler's identity (path and version)."""
    import hashlib

    compiler = host_compiler()
    text = "\n".join([*parts, " ".join(_strict_flags(opt)), compiler, compiler_identity(compiler)])
    return hashlib.sha256(text.encode()).hexdigest()[:32]


def cached_shared_library(name: str, source: str, opt: str = "-O2") -> Path:
    """C `source` compiled with the strict flags and `opt` into `lib<name>.so`, once per name,
    source text, flags and compiler (its path and version), in the user's private cache
    (runtime/cache.py: built beside, published by a rename, its SHA-256 checked before every use)."""
    from mrmgen.runtime.cache import cached_file

    key = _library_key(name, source, opt=opt)
    return cached_file(key, f"lib{name}.so", lambda out: _compile_text(out, name, source, opt, out.parent))


def _compile_text(out: Path, name: str, source: str, opt: str, src_dir: Path) -> None:
    """C `source`, written to `src_dir/<name>.c`, compiled with the strict flags and `opt` into `out`."""
    src = src_dir / f"{name}.c"
    src.write_text(source)
    compile_shared(out.parent, out, cc=host_compiler(), cflags=_strict_flags(opt), sources=[src])


_SOURCE_SUFFIXES = {".py", ".j2", ".c", ".h"}
_GENERATOR_PACKAGES = ("sympy", "casadi")


@functools.cache  # the sources do not change under a running process
def generator_digest() -> str:
    """SHA-256 over every source file of the installed package (derivation, generators, templates,
    loader, plant) and the versions of the packages that generate C (SymPy, CasADi): what,
    beside a configuration, decides a generated text. Computed without importing any of them."""
    import hashlib

    import mrmgen

    package = Path(mrmgen.__file__).parent
    files = sorted(
        Path(top, f).relative_to(package)
        for top, _, names in os.walk(package, followlinks=True)  # into derive/, templates/, runtime/
        for f in names
        if Path(f).suffix in _SOURCE_SUFFIXES
    )
    h = hashlib.sha256("".join(f"{p} {installed_version(p)}\n" for p in _GENERATOR_PACKAGES).encode())
    for rel in files:
        h.update(f"{rel.as_posix()}\n".encode() + (package / rel).read_bytes())
    return h.hexdigest()


@functools.cache
def installed_version(name: str) -> str:
    """The installed version of distribution `name`, from its `<name>-<version>.dist-info` folder on
    sys.path (importlib.metadata is the fallback: importing it costs a rerun 30-60 ms)."""
    import re
    import sys

    wanted = re.sub(r"[-_.]+", "_", name).lower()
    for entry in sys.path:
        try:
            names = os.listdir(entry or ".")
        except OSError:
            continue
        for folder in names:
            stem, dot, ext = folder.rpartition(".")
            dist, _, ver = stem.partition("-")
            if dot and ext == "dist-info" and re.sub(r"[-_.]+", "_", dist).lower() == wanted and ver:
                return ver
    from importlib.metadata import version

    return version(name)


def cached_library_by_content(name: str, identity: str, source: Callable[[], str], opt: str = "-O2") -> Path:
    """`lib<name>.so` of the C text `source()` generates, cached by what decides that text rather
    than by the text itself: `identity` (e.g. a configuration's hash) with `generator_digest()`,
    the flags and the compiler. A hit loads the library without deriving or generating anything; a
    miss generates and compiles it as `cached_shared_library` does, into this entry only."""
    from mrmgen.runtime.cache import cached_file

    def build(out: Path) -> None:
        with tempfile.TemporaryDirectory(prefix=f"mrmgen-{name}-") as tmp:  # the entry holds the library only
            _compile_text(out, name, source(), opt, Path(tmp))

    key = _library_key("by-content", name, identity, generator_digest(), opt=opt)
    return cached_file(key, f"lib{name}.so", build)
