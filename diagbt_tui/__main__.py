"""`python -m diagbt_tui` is the `diagbt` command."""

from diagbt_tui.cli import main

raise SystemExit(main())
