"""`diagbt say "INSTRUCTION"`: what the robot makes of one instruction, and optionally
runs it in the world.

    diagbt say "go to the kitchen and get a bowl" [--json] [--run]
    diagbt say --file FILE --json        # one instruction a line, one JSON object a line

Exit status 0 when every instruction gave a tree (and, with --run, it succeeded),
1 otherwise, 2 for a bad argument or file (one line on stderr).

The JSON object's `kind` is one of (REPLY_KINDS, also in `--help`):
    tree      {kind, text, tree, parse_ms, explain, runner_up_margin} (+ the run with --run)
    question  {kind, text, options, about}: the robot asks before it can plan
    unknown   {kind, text, clause}: a verb it cannot do (yet: it can be taught)
    info      {kind, text}: an answer in words, no plan (a question answered, a statement
              acknowledged, furniture it cannot move)
    error     {kind, text}: it could not read the instruction
Only a `tree` answer holds a tree (`diagbt export` and `diagbt run` say so of the others).
"""

from __future__ import annotations

import argparse
import json
from typing import Any

HELP = "turn an instruction into a behavior tree (and run it with --run)"
#: The kinds of a `say --json` answer and their fields (README and docs/user-guide.md too).
REPLY_KINDS = (
    "--json prints one object per instruction; its kind is one of: "
    "tree {text, tree, parse_ms, explain, runner_up_margin; with --run also status, "
    "sim_seconds, failed, said, spoken, world}; "
    "question {text, options, about}: it asks first; "
    "unknown {text, clause}: a verb it cannot do yet; "
    "info {text}: an answer in words, no plan (a question answered, a statement "
    "acknowledged, furniture it cannot move); "
    "error {text}: it could not read it. Only a tree answer holds a tree.")


def add_arguments(parser: argparse.ArgumentParser) -> None:
    parser.epilog = REPLY_KINDS
    parser.add_argument("instruction", nargs="?", metavar="INSTRUCTION",
                        help="the instruction, in quotes")
    parser.add_argument("--file", metavar="FILE", help="read one instruction per line")
    parser.add_argument("--world", default="apartment",
                        help="a world name or world file (default: apartment)")
    parser.add_argument("--skills", metavar="DIR",
                        help="the learned-skill folder (default: DIAGBT_SKILLS or user data)")
    parser.add_argument("--json", action="store_true",
                        help="one JSON object per instruction (its kinds: below)")
    parser.add_argument("--run", action="store_true",
                        help="run it in the world as one turn of a conversation (checks and "
                             "repairs included) and report the status and the world")
    parser.add_argument("--seed", type=int, default=0, help="world seed for --run (default: 0)")
    parser.add_argument("--max-sim-seconds", type=float, default=600.0, metavar="S",
                        help="time limit for --run (default: 600)")


def _instructions(args: argparse.Namespace) -> list[str]:
    from diagbt_tui.errors import DiagbtError

    if args.file:
        from diagbt_tui.loading import read_bytes

        # a regular file under the size cap; each line is an instruction of its own, so a
        # bad byte is one bad instruction (an error reply), not a refused file
        text = read_bytes(args.file).decode("utf-8", errors="replace")
        return [line for line in text.split("\n") if line.strip()]
    if args.instruction is None:
        raise DiagbtError('say what? e.g. diagbt say "go to the kitchen"')
    return [args.instruction]


def run(args: argparse.Namespace) -> int:
    from diagbt_tui.commands import check_positive

    check_positive(args.max_sim_seconds, "--max-sim-seconds")
    texts = _instructions(args)
    turns = _one_turn(args)
    _settle_heap()
    ok = True
    for text in texts:
        doc = turns.answer(text, run=args.run, max_sim_seconds=args.max_sim_seconds)
        ok = ok and doc["kind"] == "tree" and (not args.run or doc.get("status") == "SUCCESS")
        if args.json:
            print(json.dumps(doc))
        else:
            _print(doc)
    return 0 if ok else 1


def _settle_heap() -> None:
    """What was built once (world, skills, grammar, encoder: some 60,000 objects) lives
    until the command ends: the garbage collector stops scanning it again every few
    instructions (gc.freeze), while each instruction's own garbage is still collected."""
    import gc

    gc.collect()
    gc.freeze()


def _one_turn(args: argparse.Namespace) -> Any:
    """The world, memory and encoder, built once; each instruction is a one-turn session
    (dialogue/oneturn.py) over a fresh copy of the world: the same checks and repairs as a
    conversation (a closed door on the way gets opened), run only with --run."""
    from diagbt_tui.commands import warn_skipped
    from diagbt_tui.dialogue.oneturn import OneTurn
    from diagbt_tui.language.encoder import shared_encoder
    from diagbt_tui.memory.store import SkillStore
    from diagbt_tui.world.world import World

    store = SkillStore(user_dir=args.skills)
    warn_skipped(store)
    world = World.load(args.world, seed=args.seed)
    fresh = world.copy if args.run else StartingWorld(world)
    return OneTurn(fresh, store, shared_encoder(), args.seed, world_name=args.world)


class StartingWorld:
    """The world at its start, for one instruction after another: the copy lent to the
    last instruction again while that instruction left it as it was (nothing ran), a
    new copy otherwise. Copying the world takes 10-25 ms; checking it, microseconds.

        fresh = StartingWorld(World.load("apartment"))
        fresh() is fresh()   # True while no turn moved the robot or changed a thing
    """

    def __init__(self, start: Any) -> None:
        self.start = start
        self._lent: Any = None

    def __call__(self) -> Any:
        if self._lent is None or not self._as_at_start(self._lent):
            self._lent = self.start.copy()
        return self._lent

    def _as_at_start(self, world: Any) -> bool:
        start = self.start
        return (world.time == start.time and world.motion is None
                and world.state == start.state
                and world.robot_position == start.robot_position
                and world.robot_heading == start.robot_heading)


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
        for text in doc.get("spoken") or ():
            print(f'robot (aloud): "{text}"')
        if doc.get("said"):
            print(f"robot: {doc['said']}")
