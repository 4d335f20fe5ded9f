"""`diagbt [tui]`: the app; `--headless --transcript F --screenshot OUT.svg` for docs."""

from __future__ import annotations

import argparse
from pathlib import Path
from typing import NoReturn

HELP = "the app: chat with the robot, watch its behavior tree and the apartment"


def add_arguments(parser: argparse.ArgumentParser) -> None:
    parser.add_argument("--world", default="apartment", help="world name or file")
    parser.add_argument("--skills", type=Path, default=None, metavar="DIR",
                        help="learned-skill folder (default: DIAGBT_SKILLS or the user folder)")
    parser.add_argument("--seed", type=int, default=0)
    parser.add_argument("--headless", action="store_true",
                        help="no terminal: play --transcript and save --screenshot")
    parser.add_argument("--transcript", type=Path, default=None, metavar="FILE",
                        help="a transcript to play (with --headless)")
    parser.add_argument("--screenshot", type=Path, default=None, metavar="OUT.svg",
                        help="where to save the final screen as SVG (with --headless)")
    parser.add_argument("--size", default="160x45", metavar="WxH",
                        help="terminal size in headless mode")


def run(args: argparse.Namespace) -> int:
    from diagbt_tui.errors import DiagbtError
    from diagbt_tui.paths import world_file

    if not world_file(args.world).is_file():
        raise DiagbtError(f"no world called {args.world!r} (looked for {world_file(args.world)})")

    if args.headless:
        from diagbt_tui.tui.replay import run_headless

        if args.screenshot is None:
            raise DiagbtError("--headless needs --screenshot OUT.svg")
        return run_headless(args.transcript, args.screenshot, _size(args.size),
                            world=args.world, skills_dir=args.skills, seed=args.seed)
    from diagbt_tui.tui.app import DiagbtApp

    _log_to_file()
    app = DiagbtApp(world=args.world, skills_dir=args.skills, seed=args.seed)
    leave_now(int(app.run() or 0))


def leave_now(code: int) -> NoReturn:
    """End the process with `code` once the app has closed the terminal: the exit
    handlers run (the log file is flushed) and so are stdout and stderr, but the
    interpreter does not take every module apart (the encoder's, numpy's, Textual's)
    the way a normal exit does: the user said quit, and nothing is left to save.

        leave_now(0)   # like `raise SystemExit(0)`, minus the teardown
    """
    import atexit
    import os
    import sys

    atexit._run_exitfuncs()
    for stream in (sys.stdout, sys.stderr):
        try:
            stream.flush()
        except (OSError, ValueError):  # a closed pipe: nothing more can be said there
            pass
    os._exit(code)


def _size(text: str) -> tuple[int, int]:
    from diagbt_tui.errors import DiagbtError

    width, sep, height = text.lower().partition("x")
    if not sep or not width.isdigit() or not height.isdigit():
        raise DiagbtError(f"--size must look like 160x45, got {text!r}")
    return int(width), int(height)


def _log_to_file() -> None:
    """The app owns the terminal: log records go to the user log folder instead."""
    import logging

    from platformdirs import user_log_dir

    folder = Path(user_log_dir("diagbt", appauthor=False))
    folder.mkdir(parents=True, exist_ok=True)
    logging.basicConfig(filename=folder / "diagbt.log", level=logging.INFO,
                        format="%(asctime)s %(name)s %(levelname)s %(message)s")
