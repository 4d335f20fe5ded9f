"""The sub-commands of `diagbt`, one module each (see `diagbt_tui.cli`)."""
