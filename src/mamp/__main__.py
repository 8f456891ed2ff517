"""``python -m mamp``: the command-line entry point (see :mod:`mamp.cli`)."""

from mamp.cli import main

raise SystemExit(main())
