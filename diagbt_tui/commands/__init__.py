"""The sub-commands of `diagbt`, one module each (see `diagbt_tui.cli`)."""

import math
import sys
from typing import Any


def check_positive(value: float, option: str) -> None:
    """A time limit or speed must be a positive, finite number (nan ran nothing, inf a
    tree that never ends for ever); DiagbtError otherwise."""
    from diagbt_tui.errors import DiagbtError

    if not (math.isfinite(value) and value > 0):
        raise DiagbtError(f"{option} must be a positive number, got {value:g}")


def warn_skipped(store: Any) -> None:
    """Say, on stderr, each skill file (or skill) the memory skipped, with path and line."""
    for problem in store.problems:
        print(f"diagbt: warning: skipped {problem}", file=sys.stderr)
