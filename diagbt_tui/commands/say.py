"""`diagbt say "INSTRUCTION"`: what the robot makes of one instruction, and optionally
runs it in the world.

    diagbt say "go to the kitchen and get a bowl" [--json] [--run]
    diagbt say --file FILE --json        # one instruction a line, one JSON object a line

Exit status 0 when every instruction gave a tree (and, with --run, it succeeded),
1 otherwise, 2 for a bad argument or file (one line on stderr).
"""

from __future__ import annotations

import argparse
import json
import sys
from typing import Any

HELP = "turn an instruction into a behavior tree (and run it with --run)"


def add_arguments(parser: argparse.ArgumentParser) -> None:
    parser.add_argument("instruction", nargs="?", metavar="INSTRUCTION",
                        help="the instruction, in quotes")
    parser.add_argument("--file", metavar="FILE", help="read one instruction per line")
    parser.add_argument("--world", default="apartment",
                        help="a world name or world file (default: apartment)")
    parser.add_argument("--skills", metavar="DIR",
                        help="the learned-skill folder (default: DIAGBT_SKILLS or user data)")
    parser.add_argument("--json", action="store_true", help="one JSON object per instruction")
    parser.add_argument("--run", action="store_true",
                        help="run it in the world as one turn of a conversation (checks and "
                             "repairs included) and report the status and the world")
    parser.add_argument("--seed", type=int, default=0, help="world seed for --run (default: 0)")
    parser.add_argument("--max-sim-seconds", type=float, default=600.0, metavar="S",
                        help="time limit for --run (default: 600)")


def _instructions(args: argparse.Namespace) -> list[str]:
    from diagbt_tui.errors import DiagbtError, FileFormatError

    if args.file:
        try:
            with open(args.file, encoding="utf-8", errors="replace") as handle:
                return [line.rstrip("\n") for line in handle if line.strip()]
        except OSError as err:
            raise FileFormatError(args.file, f"cannot read: {err.strerror}") from None
    if args.instruction is None:
        raise DiagbtError('say what? e.g. diagbt say "go to the kitchen"')
    return [args.instruction]


def run(args: argparse.Namespace) -> int:
    from diagbt_tui.language.understand import Understander
    from diagbt_tui.memory.store import SkillStore
    from diagbt_tui.world.layout import entities, load_layout

    texts = _instructions(args)
    store = SkillStore(None, user_dir=args.skills)
    for problem in store.problems:
        print(f"warning: {problem}", file=sys.stderr)
    layout = load_layout(args.world)
    understander = Understander(store.all(), entities(layout))
    ok = True
    for text in texts:
        result = understander.understand(text)
        doc: dict[str, Any] = result.to_json()
        if args.run and result.kind == "tree" and result.tree is not None:
            doc.update(_run(args, text))
            ok = ok and doc.get("status") == "SUCCESS"
        ok = ok and doc["kind"] == "tree"
        if args.json:
            print(json.dumps(doc))
        else:
            _print(doc)
    return 0 if ok else 1


def _run(args: argparse.Namespace, text: str) -> dict[str, Any]:
    """One turn of a dialogue session: the same checks and repairs as a conversation
    (a closed door on the way gets opened), then the tree runs until it ends."""
    from diagbt_tui.dialogue.session import Session
    from diagbt_tui.language.encoder import shared_encoder
    from diagbt_tui.world.world import World

    world = World.load(args.world, seed=args.seed)
    session = Session.create(world, args.skills, shared_encoder(), args.seed,
                             world_name=args.world)
    replies = session.say(text)
    first = replies[0] if replies else None
    doc: dict[str, Any] = {}
    if first is not None:
        doc["text"] = " ".join(r.text for r in replies)
    if first is None or first.kind != "tree" or session.tree is None:
        if first is not None:
            doc.update(first.to_dict())
        return doc
    session.run_until_idle(args.max_sim_seconds)
    from diagbt_tui.bt.canonical import to_dict

    doc["tree"] = to_dict(session.tree)
    doc["explain"] = [{"node": w.node_id, "words": w.words, "by": w.by,
                       "score": round(w.score, 3)} for w in session.explain]
    snap = session.snapshot()
    failed = snap.failed_leaf() if snap is not None else None
    doc["status"] = session.status
    doc["failed"] = None if failed is None else {
        "id": failed.id, "node": failed.node.describe(), "feedback": failed.feedback}
    doc["world"] = session.facts()
    return doc


def _print(doc: dict[str, Any]) -> None:
    print(doc["text"])
    if doc["kind"] == "tree":
        from diagbt_tui.bt.canonical import from_dict
        from diagbt_tui.bt.render import render_text

        print(render_text(from_dict(doc["tree"])), end="")
        for e in doc["explain"]:
            print(f"  {e['node']:<8} {e['words']!r:<34} {e['by']} ({e['score']:.2f})")
        if doc.get("runner_up_margin") is not None:
            print(f"  margin over the runner-up: {doc['runner_up_margin']:.3f}")
    if "status" in doc:
        failed = doc.get("failed")
        why = f": {failed['node']}: {failed['feedback']}" if failed else ""
        print(f"status: {doc['status']}{why}; holding {doc['world'].get('holding') or 'nothing'}")
