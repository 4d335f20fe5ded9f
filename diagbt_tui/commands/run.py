"""`diagbt run TREE_FILE`: run a tree file in the simulated apartment, headless.

Exit status: 0 when the tree succeeds, 1 when it fails, 3 when the time limit passes
with it still running, 2 for a bad file or argument (one line on stderr).
"""

from __future__ import annotations

import argparse
import json

HELP = "run a tree file in the simulated world headless and report how it went"


def add_arguments(parser: argparse.ArgumentParser) -> None:
    parser.epilog = ("exit status: 0 the tree succeeded, 1 it failed, 3 still running when "
                     "the time limit passed, 2 a bad file or argument")
    parser.add_argument("tree_file", metavar="TREE_FILE",
                        help="a tree file (canonical YAML or JSON, or BT.CPP XML)")
    parser.add_argument("--world", default="apartment",
                        help="a world name or world file (default: apartment)")
    parser.add_argument("--skills", metavar="DIR",
                        help="the learned-skill folder the tree's subtrees come from "
                             "(default: DIAGBT_SKILLS or user data)")
    parser.add_argument("--seed", type=int, default=0, help="random seed (default: 0)")
    parser.add_argument("--max-sim-seconds", type=float, default=600.0, metavar="S",
                        help="stop after this much simulated time (default: 600)")
    parser.add_argument("--json", action="store_true", help="print one JSON document")


def run(args: argparse.Namespace) -> int:
    from diagbt_tui.bt.files import unknown_nodes_error
    from diagbt_tui.commands import check_positive, warn_skipped
    from diagbt_tui.commands.tree_files import check_calls, read_tree_file
    from diagbt_tui.errors import UnknownNodeError
    from diagbt_tui.memory.store import SkillStore
    from diagbt_tui.world.runner import run_tree
    from diagbt_tui.world.world import World

    check_positive(args.max_sim_seconds, "--max-sim-seconds")
    store = SkillStore(user_dir=args.skills)
    warn_skipped(store)
    tree_file = read_tree_file(args.tree_file, store)
    check_calls(tree_file, store)
    world = World.load(args.world, seed=args.seed)
    try:
        result = run_tree(world, tree_file.tree, args.max_sim_seconds,
                          resolve_subtree=lambda name, call: tree_file.expand(store, name, call))
    except UnknownNodeError as err:  # say where in the file, as for any other mistake in it
        raise unknown_nodes_error(args.tree_file, err.names) from None
    if args.json:
        print(json.dumps(result.to_json(world)))
    else:
        _print_report(result.to_json(world))
    return {"SUCCESS": 0, "FAILURE": 1}.get(result.status.value, 3)


def _print_report(doc: dict) -> None:  # type: ignore[type-arg]
    status = doc["status"] if doc["status"] != "RUNNING" else "RUNNING (time limit reached)"
    print(f"status: {status} after {doc['sim_seconds']:g} simulated seconds")
    failed = doc["failed"]
    if failed:
        print(f"failed: {failed['node']} [{failed['id']}]: {failed['feedback']}")
    w = doc["world"]
    near = f", near the {w['robot_near'].replace('_', ' ')}" if w["robot_near"] else ""
    holding = w["holding"] or "nothing"
    print(f"robot: in the {str(w['robot_room']).replace('_', ' ')}{near}, holding {holding}, "
          f"battery {w['battery']:g} %")
    for key in ("objects", "doors", "devices", "containers", "known"):
        items = ", ".join(f"{k}={_word(v)}" for k, v in w[key].items())
        print(f"{key}: {items}")


def _word(value: object) -> str:
    if isinstance(value, bool):
        return "yes" if value else "no"
    return str(value)
