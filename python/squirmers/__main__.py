"""python -m squirmers: see squirmers.cli."""

import sys

from .cli import main

sys.exit(main())
