"""Entry point for ``python -m blursim``."""

from blursim.cli import main

raise SystemExit(main())
