"""``python -m stickinsect``: the command line."""

from stickinsect.sim.cli import main

raise SystemExit(main())
