"""The `diagbt` command: one sub-command per module of `diagbt_tui.commands`.

Each command module has `HELP` (one line), `add_arguments(parser)` and
`run(args) -> int`. Modules import their heavy dependencies (torch, pymunk,
Textual) inside `run`, so `diagbt --help` stays instant. Any error reaches the user
as one line and exit status 2 (expected errors) or 1 (a bug, logged with its
traceback to the log file), never as a traceback.
"""

from __future__ import annotations

import argparse
import importlib
import logging
import sys
from collections.abc import Sequence

from diagbt_tui import __version__
from diagbt_tui.errors import DiagbtError, printable

#: Sub-command -> module under diagbt_tui.commands, in the order `--help` lists them.
COMMANDS = {
    "tui": "tui",
    "say": "say",
    "run": "run",
    "replay": "replay",
    "export": "export",
    "skills": "skills",
    "world": "world",
    "bench": "bench",
}
DEFAULT_COMMAND = "tui"

log = logging.getLogger("diagbt")


def build_parser() -> argparse.ArgumentParser:
    parser = argparse.ArgumentParser(
        prog="diagbt",
        description="Teach a robot by talking to it: instructions become behavior trees.",
    )
    parser.add_argument("--version", action="version", version=f"diagbt {__version__}")
    parser.add_argument("--max-file-mb", type=float, metavar="MB", default=None,
                        help="the largest file diagbt reads, in MB (default 8; also "
                             "DIAGBT_MAX_FILE_MB)")
    sub = parser.add_subparsers(dest="command", metavar="COMMAND")
    for name, module_name in COMMANDS.items():
        module = importlib.import_module(f"diagbt_tui.commands.{module_name}")
        command = sub.add_parser(name, help=module.HELP, description=module.HELP)
        module.add_arguments(command)
        command.set_defaults(_run=module.run)
    return parser


def _with_default_command(argv: list[str]) -> list[str]:
    """`diagbt` and `diagbt --world W` mean `diagbt tui ...` (after `--max-file-mb N`)."""
    head: list[str] = []
    while argv and argv[0].startswith("--max-file-mb"):
        take = 1 if "=" in argv[0] else 2
        head, argv = head + argv[:take], argv[take:]
    if not argv or (argv[0].startswith("-") and argv[0] not in ("-h", "--help", "--version")):
        return [*head, DEFAULT_COMMAND, *argv]
    return [*head, *argv]


def main(argv: Sequence[str] | None = None) -> int:
    args_list = _with_default_command(list(sys.argv[1:] if argv is None else argv))
    parser = build_parser()
    args = parser.parse_args(args_list)
    try:
        _set_limits(args.max_file_mb)
        return int(args._run(args) or 0)
    except DiagbtError as err:
        print(f"diagbt: {printable(str(err))}", file=sys.stderr)
        return 2
    except KeyboardInterrupt:
        print("diagbt: interrupted", file=sys.stderr)
        return 130
    except BrokenPipeError:
        return 0
    except Exception as err:  # a bug: one line for the user, the traceback to the log
        path = _log_crash()
        print(f"diagbt: internal error: {err!r} (details in {path})", file=sys.stderr)
        return 1


def _set_limits(max_file_mb: float | None) -> None:
    """`--max-file-mb` raises (or lowers) the size cap of every file read (loading.py)."""
    import math
    import os

    from diagbt_tui.loading import MAX_MB_ENV

    if max_file_mb is None:
        return
    if not (math.isfinite(max_file_mb) and max_file_mb > 0):
        raise DiagbtError(f"--max-file-mb must be a positive number, got {max_file_mb:g}")
    os.environ[MAX_MB_ENV] = repr(max_file_mb)


def _log_crash() -> str:
    import traceback
    from pathlib import Path

    from platformdirs import user_log_dir

    folder = Path(user_log_dir("diagbt", appauthor=False))
    folder.mkdir(parents=True, exist_ok=True)
    path = folder / "crash.log"
    with path.open("a", encoding="utf-8") as fh:
        fh.write(traceback.format_exc())
    return str(path)


if __name__ == "__main__":
    raise SystemExit(main())
