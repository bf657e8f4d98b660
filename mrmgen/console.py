"""The `mrmgen` command: `mrmgen.cli.main` behind an import that Ctrl-C may interrupt quietly.

The console script imports this module first; everything heavy (the command line's own imports,
then each command's) happens inside `main`, where an interrupt exits 130 without a traceback.
"""

from __future__ import annotations

import sys


def _redeliver_interrupts(default=sys.unraisablehook):
    """A Ctrl-C that lands in a callback Python cannot raise from (an import lock's weakref
    callback, a finaliser) is printed as "Exception ignored" and lost; deliver it again instead,
    to the main thread, where it stops the command like any other."""
    import _thread
    import threading
    import time

    def later() -> None:  # once the hook has returned: raised inside it, it would be lost again
        time.sleep(0.01)
        _thread.interrupt_main()

    def hook(unraisable) -> None:
        if unraisable.exc_type is not None and issubclass(unraisable.exc_type, KeyboardInterrupt):
            threading.Thread(target=later, daemon=True).start()
            return
        default(unraisable)

    sys.unraisablehook = hook


def main(argv: list[str] | None = None) -> int:
    _redeliver_interrupts()
    try:
        from mrmgen.cli import main as cli_main
    except KeyboardInterrupt:
        return 130
    return cli_main(argv)


if __name__ == "__main__":
    sys.exit(main())
