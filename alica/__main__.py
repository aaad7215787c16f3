"""``python -m alica``: check plan files and draw their plans (see :mod:`alica.cli`)."""

import sys

from alica.cli import main

sys.exit(main())
