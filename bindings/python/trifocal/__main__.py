"""``python -m trifocal ARGS``: the same as the `tft` command."""

import sys

from ._cli import main

if __name__ == "__main__":
    sys.exit(main())
