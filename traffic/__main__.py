"""``python -m traffic``: the same as the ``traffic`` command."""

import sys

from traffic.cli import main

sys.exit(main())
