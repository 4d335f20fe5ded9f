"""`diagbt world check FILE`: is a world file one the robot can live in?

    diagbt world check worlds/office.yaml
    diagbt world check office            # a shipped world by name

Loads the file (a malformed one: one line with path and line, exit 2), checks that the
robot reaches every doorway side, furniture front and room centre from its start with
the doors open (`world/check.py`), and prints an ASCII plan of the world and the result:
exit 0 when every place is reachable, 1 with the one error naming what blocks it.
"""

from __future__ import annotations

import argparse

HELP = "check a world file (every place reachable) and print its plan"


def add_arguments(parser: argparse.ArgumentParser) -> None:
    sub = parser.add_subparsers(dest="world_command", metavar="ACTION", required=True)
    check = sub.add_parser("check", help="check a world file and print its plan",
                           description="check a world file and print its plan")
    check.add_argument("file", metavar="FILE", help="a world file, or a shipped world's name")
    check.add_argument("--no-plan", action="store_true", help="print the result only")


def run(args: argparse.Namespace) -> int:
    from diagbt_tui.world.check import check_world, plan_text

    result = check_world(args.file)
    if not args.no_plan:
        print(plan_text(result))
        print()
    if result.error is not None:
        print(f"diagbt: {result.error}")
        return 1
    layout = result.layout
    print(f"{layout.path}: ok: {len(result.places)} places reachable from the robot's start "
          f"({len(layout.rooms)} rooms, {len(layout.doors)} doors, "
          f"{len(layout.furniture)} pieces of furniture)")
    return 0
