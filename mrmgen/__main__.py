"""`python -m mrmgen`: the `mrmgen` command."""

import sys

from mrmgen.console import main

sys.exit(main())
