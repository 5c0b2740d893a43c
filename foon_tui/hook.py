"""``python -m foon_tui.hook``: the pre-commit entry of earlier manifests (see :mod:`foon_tui.cli.hook`)."""

import sys

from .cli.hook import main

if __name__ == "__main__":
    sys.exit(main())
