"""`diagbt bench household`: what people really ask a home robot, and how it ends.

Runs the household corpus (tests/household/corpus.yaml: everyday instructions, each with
the reply kind and the world facts it must end in) through one-turn sessions over the
default apartment, answering the robot's questions with the entry's `answers`, running
every tree to its end, and reports the share of trees, questions, unknowns and infos,
how many replies have the expected kind, how many of the instructions the world can
serve end in the expected state, and the p50/p95 time to the first reply. The held-out
part (every 4th entry, index % 4 == 3) is reported apart from the rest.

    diagbt bench household [--json] [--every N]
"""

from __future__ import annotations

import argparse
import json
import statistics
import tempfile
import time
from collections.abc import Mapping, Sequence
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import yaml

from diagbt_tui import paths

HELP = "the household corpus: reply kinds, expected end states, p50/p95 time"

#: The put-down reply ("I'm not holding anything to put down."), counted by the
#: report: it is no answer to "put X in Y" for an unknown X or Y.
PUT_DOWN = "not holding anything to put down"
KINDS = ("tree", "question", "unknown", "info", "error")
#: Simulated seconds the world runs on after a plan ends, before its facts are read.
SETTLE_SECONDS = 10.0


@dataclass(frozen=True)
class Entry:
    """One instruction of the corpus and what must come of it."""

    index: int
    say: str
    kind: str
    state: Mapping[str, Any] = field(default_factory=dict)
    answers: tuple[str, ...] = ()
    contains: str = ""

    @property
    def held_out(self) -> bool:
        return self.index % 4 == 3


@dataclass(frozen=True)
class Outcome:
    """How one entry went: the first reply's kind and text, the end state's misses."""

    entry: Entry
    kind: str
    text: str
    ms: float
    misses: tuple[str, ...] = ()
    crash: str = ""

    @property
    def kind_ok(self) -> bool:
        expected = self.entry.kind
        named = not self.entry.contains or self.entry.contains.lower() in self.text.lower()
        return self.kind == expected and named and not self.crash

    @property
    def reached(self) -> bool:
        return bool(self.entry.state) and not self.misses and not self.crash

    @property
    def put_down(self) -> bool:
        return PUT_DOWN in self.text


def corpus_path() -> Path:
    return paths.REPO_DIR / "tests" / "household" / "corpus.yaml"


def load_corpus(path: Path | None = None) -> list[Entry]:
    """The corpus entries in file order (their index fixes the held-out part)."""
    items = yaml.safe_load((path or corpus_path()).read_text(encoding="utf-8")) or []
    return [Entry(i, str(d["say"]), str(d["kind"]), dict(d.get("state") or {}),
                  tuple(str(a) for a in d.get("answers") or ()), str(d.get("contains") or ""))
            for i, d in enumerate(items)]


def fact(facts: Mapping[str, Any], path: str) -> Any:
    """A world fact by dotted path: "objects.cup" -> facts["objects"]["cup"]."""
    value: Any = facts
    for part in path.split("."):
        value = value.get(part) if isinstance(value, Mapping) else None
    return value


def misses(facts: Mapping[str, Any], spoken: Sequence[str],
           state: Mapping[str, Any]) -> tuple[str, ...]:
    """The expected facts that do not hold ("devices.lamp: off, not on")."""
    out = []
    for path, want in state.items():
        if path == "spoken":
            said = " ".join(spoken).lower()
            if str(want).lower() not in said:
                out.append(f"spoken: {said!r} lacks {want!r}")
            continue
        got = fact(facts, path)
        if str(got).lower() != str(want).lower():
            out.append(f"{path}: {got}, not {want}")
    return tuple(out)


def run_entry(turns: Any, entry: Entry, max_sim_seconds: float = 400.0) -> Outcome:
    """Say the entry in a fresh session, answer its questions, run what it plans."""
    from diagbt_tui.dialogue.oneturn import one_turn, run_to_end

    session = turns.session()
    started = time.perf_counter()
    try:
        doc = one_turn(session, entry.say)
        ms = (time.perf_counter() - started) * 1000
        for answer in entry.answers:
            if session.pending is None:
                break
            session.say(answer)
        if not entry.state:
            return Outcome(entry, doc["kind"], doc["text"], ms)
        if session.tree is None or session.pending is not None:
            return Outcome(entry, doc["kind"], doc["text"], ms, ("no tree ran",))
        end = run_to_end(session, max_sim_seconds)
        session.world.advance(SETTLE_SECONDS)  # a heater on heats on after the plan ends
        missed = misses(session.facts(), end["spoken"], entry.state)
        return Outcome(entry, doc["kind"], doc["text"], ms, missed)
    except Exception as err:  # noqa: BLE001 - a crash is what the bench counts
        ms = (time.perf_counter() - started) * 1000
        return Outcome(entry, "crash", "", ms, crash=f"{type(err).__name__}: {err}")


def one_turns(skills_dir: str) -> Any:
    """The one-turn answerer of `diagbt say` over the default apartment, no learned skills."""
    from diagbt_tui.dialogue.oneturn import OneTurn
    from diagbt_tui.language.encoder import shared_encoder
    from diagbt_tui.memory.store import SkillStore
    from diagbt_tui.world.world import World

    world = World.load("apartment")
    return OneTurn(world.copy, SkillStore(user_dir=skills_dir), shared_encoder())


def summary(outcomes: Sequence[Outcome]) -> dict[str, Any]:
    """The figures of a part of the corpus."""
    n = len(outcomes) or 1
    served = [o for o in outcomes if o.entry.state]
    times = sorted(o.ms for o in outcomes) or [0.0]
    share = {k: round(100 * sum(o.kind == k for o in outcomes) / n, 1) for k in KINDS}
    return {
        "instructions": len(outcomes),
        "share_percent": share,
        "kind_as_expected_percent": round(100 * sum(o.kind_ok for o in outcomes) / n, 1),
        "servable": len(served),
        "reached_state": sum(o.reached for o in served),
        "reached_percent": round(100 * sum(o.reached for o in served) / (len(served) or 1), 1),
        "put_down_for_unknown": sum(o.put_down for o in outcomes),
        "crashes": sum(bool(o.crash) for o in outcomes),
        "p50_ms": round(statistics.median(times), 1),
        "p95_ms": round(times[min(len(times) - 1, int(0.95 * len(times)))], 1),
    }


def add_arguments(parser: argparse.ArgumentParser) -> None:
    parser.add_argument("--json", action="store_true", help="print one JSON document")
    parser.add_argument("--every", type=int, default=1, metavar="N",
                        help="run every Nth entry only (default: all)")
    parser.add_argument("--failures", action="store_true",
                        help="list the entries that missed their kind or state")


def run(args: argparse.Namespace) -> int:
    entries = load_corpus()[:: max(1, args.every)]
    with tempfile.TemporaryDirectory() as skills:
        turns = one_turns(skills)
        outcomes = [run_entry(turns, e) for e in entries]
    tuned = summary([o for o in outcomes if not o.entry.held_out])
    held = summary([o for o in outcomes if o.entry.held_out])
    report = {"all": summary(outcomes), "tuned": tuned, "held_out": held}
    if args.json:
        print(json.dumps(report, indent=2))
    else:
        _print(report)
    if args.failures:
        for o in outcomes:
            if not o.kind_ok or (o.entry.state and not o.reached):
                why = o.crash or "; ".join(o.misses) or f"kind {o.kind}"
                print(f"{'H' if o.entry.held_out else ' '} {o.entry.index:3} {o.entry.say!r}: "
                      f"{why} | {o.text[:90]!r}")
    return 0


def _print(report: Mapping[str, Mapping[str, Any]]) -> None:
    print("part       n  tree%  quest%  unkn%  info%  kind-ok%  state-ok   put-down  "
          "crash  p50ms  p95ms")
    for part, s in report.items():
        share = s["share_percent"]
        print(f"{part:<9}{s['instructions']:>4}  {share['tree']:>5}  {share['question']:>6}  "
              f"{share['unknown']:>5}  {share['info']:>5}  {s['kind_as_expected_percent']:>8}  "
              f"{s['reached_state']:>3}/{s['servable']:<3} {s['reached_percent']:>5}%  "
              f"{s['put_down_for_unknown']:>3}  {s['crashes']:>5}  {s['p50_ms']:>5}  "
              f"{s['p95_ms']:>5}")
