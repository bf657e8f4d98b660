"""Exception types every stage may raise, in one dependency-free module.

The command line maps them to exit statuses without importing the stages that raise them:
2 for unusable input, 3 for a missing toolchain or failed build, 1 for a diverged simulation or a
design the design stage refuses.
"""

from __future__ import annotations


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


def naming(exc: OSError, path: object) -> OSError:
    """`exc` with the file `path` in its message: a failed write() (a full disk) names none."""
    if exc.errno is None:
        return OSError(f"{exc}: {str(path)!r}")
    return OSError(exc.errno, exc.strerror or str(exc), str(path))
