from stickinsect.sim.cli import main

raise SystemExit(main())
