"""The `mrmgen` command: `mrmgen.cli.main` behind an import that Ctrl-C may interrupt quietly.

The console script imports this module first; everything heavy (the command line's own imports,
then each command's) happens inside `main`, where an interrupt exits 130 without a traceback.
"""

from __future__ import annotations

import sys


def main(argv: list[str] | None = None) -> int:
    try:
        from mrmgen.cli import main as cli_main
    except KeyboardInterrupt:
        return 130
    return cli_main(argv)


if __name__ == "__main__":
    sys.exit(main())
