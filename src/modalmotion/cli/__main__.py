"""Run the command line as ``python -m modalmotion.cli``."""

from modalmotion.cli.main import main

raise SystemExit(main())
