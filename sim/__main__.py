from stickinsect.__main__ import main

raise SystemExit(main())
