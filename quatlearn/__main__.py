from quatlearn.cli import main

raise SystemExit(main())
