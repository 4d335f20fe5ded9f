"""`diagbt run TREE_FILE`: run a tree file in the simulated apartment, headless.

Exit status: 0 when the tree succeeds, 1 when it fails, 3 when the time limit passes
with it still running, 2 for a bad file or argument (one line on stderr).
"""

from __future__ import annotations

import argparse
import json
from typing import Any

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
    from diagbt_tui.bt.files import load_tree, unknown_nodes_error
    from diagbt_tui.commands import check_positive, warn_skipped
    from diagbt_tui.errors import UnknownNodeError
    from diagbt_tui.memory.store import SkillStore
    from diagbt_tui.world.runner import run_tree
    from diagbt_tui.world.world import World

    check_positive(args.max_sim_seconds, "--max-sim-seconds")
    store = SkillStore(user_dir=args.skills)
    warn_skipped(store)
    spec = load_tree(args.tree_file, known=leaf_kinds(store))
    _check_calls(args.tree_file, spec, store)
    world = World.load(args.world, seed=args.seed)
    try:
        result = run_tree(world, spec, args.max_sim_seconds, resolve_subtree=store.expand)
    except UnknownNodeError as err:  # say where in the file, as for any other mistake in it
        raise unknown_nodes_error(args.tree_file, err.names) from None
    if args.json:
        print(json.dumps(result.to_json(world)))
    else:
        _print_report(result.to_json(world))
    return {"SUCCESS": 0, "FAILURE": 1}.get(result.status.value, 3)


def leaf_kinds(store: Any) -> dict[str, str]:
    """The primitives a BT.CPP file may use without declaring them, by kind."""
    return {s.name: s.kind for s in store.all() if s.kind in ("action", "condition")}


def _check_calls(path: str, spec: Any, store: Any) -> None:
    """Refuse, with the file's line, a step no skill provides or one whose arguments do
    not fit the skill it calls (they used to run and fail, or go somewhere, later)."""
    from diagbt_tui.bt.files import id_line, name_lines, unknown_nodes_error
    from diagbt_tui.bt.spec import get_node
    from diagbt_tui.errors import FileFormatError
    from diagbt_tui.loading import read_text
    from diagbt_tui.memory.calls import call_problems

    unknown = sorted({leaf.name for leaf in spec.leaves() if leaf.name not in store})
    if unknown:
        error = unknown_nodes_error(path, unknown)
        skipped = [n for n in unknown if store.skipped(n) is not None]
        why = (f"{skipped[0]} was skipped when the memory was read: {store.skipped(skipped[0])}"
               if skipped else f"no primitive or learned skill in {store.user_dir} has that "
               "name (--skills picks the folder)")
        raise FileFormatError(path, f"{error.message}; {why}", error.line)
    problems = call_problems(spec, store.get)
    if not problems:
        return
    node_id, message = problems[0]
    text = read_text(path)
    name = str(get_node(spec, node_id).name)
    line = (name_lines(text, [name]).get(name) if path.lower().endswith(".xml")
            else id_line(text, node_id))
    more = f" (and {len(problems) - 1} more)" if len(problems) > 1 else ""
    raise FileFormatError(path, message + more, line)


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
