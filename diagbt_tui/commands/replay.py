"""`diagbt replay FILE [--check] [--strict] [--json] [--skills DIR] [--world W] [--tui]`.

Plays a transcript headless on a real world and session, printing each turn. Learned
skills go to a temporary memory (a copy of the transcript's `skills:` folder, if it
names one) unless `--skills DIR` says where. With `--check` the exit status is 0 only
if every `expect:` held; `--strict` also compares the robot's lines with the recorded ones
(which `--check` does on its own for a saved session, one with no `expect:` turns). A
transcript the app saved is refused, in one line, when a skill it started with is
missing or different, or when `--world` is not the world it was recorded in.
"""

from __future__ import annotations

import argparse
import json
import sys
import tempfile
from pathlib import Path
from typing import Any

HELP = "play a recorded conversation (transcript) headless, and check its expectations"


def add_arguments(parser: argparse.ArgumentParser) -> None:
    parser.add_argument("file", metavar="FILE", help="the transcript (YAML)")
    parser.add_argument("--check", action="store_true",
                        help="exit 1 unless every expect: holds (with none, unless the "
                             "robot says what was recorded)")
    parser.add_argument("--strict", action="store_true",
                        help="also compare what the robot says with the recorded lines")
    parser.add_argument("--json", action="store_true", help="one JSON object per turn")
    parser.add_argument("--world", metavar="WORLD",
                        help="play it in this world (a name or a world file) instead of the "
                             "transcript's own")
    parser.add_argument("--skills", metavar="DIR",
                        help="the learned-skill folder to use (default: a temporary one)")
    parser.add_argument("--tui", action="store_true", help="play it visibly in the app")
    parser.add_argument("--speed", type=float, default=4.0,
                        help="with --tui: simulation speed (default 4x)")


def open_session(world_name: str, seed: int, skills_dir: Path, encoder: Any = None,
                 transcript_name: str | None = None, skills_source: str = "shipped") -> Any:
    """A real world, its primitives, the skill memory in `skills_dir`, and a Session."""
    from diagbt_tui.dialogue.session import Session
    from diagbt_tui.language.encoder import shared_encoder
    from diagbt_tui.world.world import World

    return Session.create(World.load(world_name, seed), skills_dir,
                          encoder or shared_encoder(), seed, transcript_name=transcript_name,
                          world_name=world_name, skills_source=skills_source)


def run(args: argparse.Namespace) -> int:
    from diagbt_tui.dialogue.replay import different_world, missing_skill, seed_memory
    from diagbt_tui.dialogue.transcript import load_transcript
    from diagbt_tui.errors import FileFormatError

    transcript = load_transcript(args.file)
    other_world = different_world(transcript, args.world)
    if other_world:  # never green while replaying something else, in the app or not
        raise FileFormatError(args.file, other_world)
    if args.tui:
        return _tui(args)
    with tempfile.TemporaryDirectory(prefix="diagbt-replay-") as tmp:
        skills_dir = Path(args.skills) if args.skills else seed_memory(transcript, tmp,
                                                                         Path(args.file))
        session = open_session(args.world or transcript.world, transcript.seed, skills_dir,
                               transcript_name=Path(args.file).name,
                               skills_source=transcript.skills)
        other_skill = missing_skill(transcript, session.store)
        if other_skill:
            raise FileFormatError(args.file, other_skill)
        return _play(session, transcript, args)


def _play(session: Any, transcript: Any, args: argparse.Namespace) -> int:
    from diagbt_tui.dialogue.replay import play
    from diagbt_tui.dialogue.transcript import ExpectTurn, UserTurn

    expects = any(isinstance(t, ExpectTurn) for t in transcript.turns)
    recorded = any(isinstance(t, UserTurn) and t.robot is not None for t in transcript.turns)
    strict = args.strict or (args.check and not expects)  # a saved session: its own lines
    failed = 0
    out = sys.stdout
    if args.json and session.startup:
        print(json.dumps({"startup": [r.to_dict() for r in session.startup]}), file=out)
    elif session.startup:
        for reply in session.startup:
            print(f"robot: {reply.text}", file=out)
    for result in play(session, transcript, strict=strict):
        failed += len(result.failures)
        if args.json:
            print(json.dumps(result.to_dict()), file=out)
        else:
            _print(result, out)
        out.flush()
    nothing = args.check and not expects and not recorded
    if not args.json:
        verdict = ("nothing to check (no expect: turns and no recorded robot lines)" if nothing
                   else "all expectations hold" if not failed
                   else f"{failed} expectation(s) failed")
        print(f"-- {len(transcript.turns)} turns, {session.sim_time:.1f} sim s, "
              f"status {session.status}: {verdict}", file=out)
    return 1 if (args.check or args.strict) and (failed or nothing) else 0


def _print(result: Any, out: Any) -> None:
    from diagbt_tui.dialogue.transcript import ExpectTurn, MoveTurn, UserTurn

    turn = result.turn
    if isinstance(turn, UserTurn):
        print(f"[{result.sim_time:7.1f}s] you: {turn.text}", file=out)
        for reply in result.replies:
            print(f"{'':11}robot ({reply.kind}): {reply.text}", file=out)
    elif isinstance(turn, ExpectTurn):
        mark = "ok" if result.ok else "FAILED"
        print(f"{'':11}expect {mark}", file=out)
        for failure in result.failures:
            print(f"{'':13}- {failure}", file=out)
    elif isinstance(turn, MoveTurn):
        print(f"[{result.sim_time:7.1f}s] (moved {turn.thing} to {turn.to})", file=out)
    else:
        what = "until idle" if turn.idle else f"{turn.seconds:g} s"
        print(f"[{result.sim_time:7.1f}s] (waited {what}; status {result.status})", file=out)
        for reply in result.replies:
            print(f"{'':11}robot ({reply.kind}): {reply.text}", file=out)
    for failure in result.failures if not isinstance(turn, ExpectTurn) else ():
        print(f"{'':13}- {failure}", file=out)


def _tui(args: argparse.Namespace) -> int:
    from diagbt_tui.commands import check_positive

    check_positive(args.speed, "--speed")
    from diagbt_tui.tui.replay import run_replay

    skills = Path(args.skills) if args.skills else None
    return run_replay(Path(args.file), speed=args.speed, skills_dir=skills, world=args.world)
