"""``python -m hrc_tree COMMAND …``: the package's offline tools."""

import sys

from hrc_tree.cli import main

sys.exit(main())
