"""``python -m granaudit`` runs the command line."""

import sys

from granaudit.cli import main

sys.exit(main())
