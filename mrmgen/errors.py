"""Exception types every stage may raise, in one dependency-free module.

The command line maps them to exit statuses without importing the stages that raise them:
2 for unusable input, 3 for a missing toolchain or failed build, 1 for a diverged simulation or a
design the design stage refuses, 4 for a file system that refused a write or a load (full,
read-only, noexec).
"""

from __future__ import annotations

import errno as _errno


class OutputDirError(ValueError):
    """The output folder cannot be used (not ours, not a folder); exit status 2 like a bad config."""


class NotGeneratedError(ValueError):
    """The folder to build is not a generated folder (exit status 2: bad input)."""


class SimulationInputError(ValueError):
    """A simulation request that cannot run: too short a duration, an unknown controller kind
    (exit status 2 on the command line, like a bad configuration)."""


class LogError(ValueError):
    """A logged experiment that identification cannot read: a missing column, the wrong number of
    joints, a value that is not finite, too few samples (exit status 2, the file and the column
    named)."""


class BuildError(RuntimeError):
    """A toolchain is missing or a compilation failed (exit status 3 on the command line);
    the message carries the command and the compiler's output."""


class LibraryError(BuildError):
    """A compiled library that cannot be loaded safely: a link, someone else's file, writable by
    others, or bytes that are not the ones recorded when it was built (exit status 3)."""


class CompilerNotFoundError(BuildError, ValueError):
    """The compiler an API call was given (`cc`) does not exist: a wrong argument value for a
    caller, a missing toolchain (exit status 3) for the command line."""


class DesignRefused(RuntimeError):
    """The design stage refuses the configuration (exit status 1, like a failed check): the arm
    cannot hold itself (the message names the joint, the posture, what it needs and the limit),
    or its gains are predicted unstable and --allow-unstable was not given (docs/design.md)."""


class PlantError(RuntimeError):
    """The plant's linear system became singular or its state non-finite (a diverged run)."""


class CampaignDirError(OutputDirError):
    """A campaign folder made by another configuration, other --vary ranges, seed or duration:
    refused (exit status 2) rather than mixed."""


class SchedulerError(ValueError):
    """`--scheduler` names no usable Dask scheduler (a bad address, silence, not Dask's answer, no
    worker) or the cluster stopped answering: exit status 2, the address named."""


class Terminated(KeyboardInterrupt):
    """SIGTERM (or SIGHUP) received: stop like Ctrl-C, keep what finished; `signum` gives the exit
    status 128 + signum."""

    def __init__(self, signum: int):
        super().__init__(f"signal {signum}")
        self.signum = signum


class CacheDirError(OutputDirError):
    """The compiled-library cache is not private to this user (a symlink, another user's folder,
    writable by others): refused (exit status 2) rather than loading code from it."""


class FileSystemError(OSError):
    """The file system refused a write or a load for a reason of its own, not of the input: it is
    full (or over quota), mounted read-only, or mounted noexec where a compiled library must be
    loaded. Exit status 4; the message names the path."""


# what a file system answers when it refuses a write for a reason of its own
FILE_SYSTEM_ERRNOS = {_errno.ENOSPC, _errno.EDQUOT, _errno.EROFS, _errno.EFBIG}


def file_system_error(exc: OSError) -> FileSystemError | None:
    """`exc` as a FileSystemError when it is the file system's refusal (FILE_SYSTEM_ERRNOS)."""
    if isinstance(exc, FileSystemError):
        return exc
    if exc.errno in FILE_SYSTEM_ERRNOS:
        return FileSystemError(exc.errno, exc.strerror or str(exc), exc.filename)
    return None


def naming(exc: OSError, path: object) -> OSError:
    """`exc` with the file `path` in its message: a failed write() (a full disk) names none. A
    full or read-only file system gives a FileSystemError."""
    if exc.errno is None:
        return OSError(f"{exc}: {str(path)!r}")
    cls = FileSystemError if exc.errno in FILE_SYSTEM_ERRNOS else OSError
    return cls(exc.errno, exc.strerror or str(exc), str(path))
