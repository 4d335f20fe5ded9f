"""`diagbt skills ACTION`: each action is implemented by a module (see ACTIONS) with
`help_for(action)`, `add_arguments(action, parser)` and `run(args) -> int`."""

from __future__ import annotations

import argparse
import importlib

HELP = "the skill memory: list, show, check, rm, import, export, graph, import-diagbt"

#: action -> module (under diagbt_tui) that implements it
ACTIONS = {
    "list": "commands.skill_actions",
    "show": "commands.skill_actions",
    "check": "commands.skill_actions",
    "rm": "commands.skill_actions",
    "import": "commands.skill_actions",
    "export": "commands.skill_actions",
    "graph": "commands.skill_actions",
    "import-diagbt": "bench.diagbt_import",
}


def add_arguments(parser: argparse.ArgumentParser) -> None:
    parser.add_argument("--skills", metavar="DIR", help="the learned-skill folder to use")
    sub = parser.add_subparsers(dest="action", metavar="ACTION", required=True)
    for name, module_name in ACTIONS.items():
        module = importlib.import_module(f"diagbt_tui.{module_name}")
        text = module.help_for(name)
        command = sub.add_parser(name, help=text, description=text)
        module.add_arguments(name, command)
        command.set_defaults(_action=module.run)


def run(args: argparse.Namespace) -> int:
    return int(args._action(args) or 0)
