"""`diagbt say` as a one-turn session: the same checks and repairs as a conversation.

A closed door on the way gets opened, an object in a closed container gets its container
opened, a give fetches the thing first; only a question stops the tree from running.
The result is the `diagbt say --json` contract (kind tree | question | unknown | error).

`OneTurn` builds the slow parts once per command (skill memory, phrases, merge rules,
encoder, the world at its start) and gives every instruction a fresh session over a copy
of that world, so a file of instructions is answered independently and deterministically.
What the sessions share never changes once built: the language layer's index of the
skills and of the entities (`SkillIndex.shared`, `EntityIndex.shared`) and the
primitives bound to a world lent again unchanged.
"""

from __future__ import annotations

import time
from collections.abc import Callable, Sequence
from typing import Any

from diagbt_tui.bt.canonical import to_dict
from diagbt_tui.bt.registry import Registry
from diagbt_tui.bt.spec import Node, iter_nodes
from diagbt_tui.dialogue.explain import Why
from diagbt_tui.dialogue.phrases import Phrases, load_phrases
from diagbt_tui.dialogue.questions import (
    ConflictQuestion,
    LessonUnderWay,
    OfferToTeach,
    Question,
)
from diagbt_tui.dialogue.session import Session
from diagbt_tui.dialogue.skill_memory import SkillMemory
from diagbt_tui.dialogue.world_access import DialogueWorld, spoken_of
from diagbt_tui.language.encoder import Encoder
from diagbt_tui.language.merger import Merger


class OneTurn:
    """Answers instructions one at a time, each as the only turn of a fresh session."""

    def __init__(
        self,
        fresh_world: Callable[[], DialogueWorld],
        store: SkillMemory,
        encoder: Encoder,
        seed: int = 0,
        world_name: str = "apartment",
        phrases: Phrases | None = None,
        merger: Merger | None = None,
    ) -> None:
        """`fresh_world()` gives the world at its start, anew for each instruction (say
        passes a loaded world's `copy`: 5 ms against 40-60 ms for loading the file)."""
        self.fresh_world = fresh_world
        self.store = store
        self.encoder = encoder
        self.seed = seed
        self.world_name = world_name
        self.phrases = phrases or load_phrases()
        self.merger = merger or Merger.load()
        self._bound: tuple[DialogueWorld, Registry] | None = None

    def session(self) -> Session:
        """A new session over a fresh copy of the starting world (about 1 ms when the
        world is the one lent to the instruction before, unchanged)."""
        world = self.fresh_world()
        return Session.create(world, self.store, self.encoder, self.seed,
                              registry=self._registry(world), phrases=self.phrases,
                              merger=self.merger, world_name=self.world_name)

    def _registry(self, world: DialogueWorld) -> Registry:
        """The world's primitives bound to `world`: made again only for another world
        object (a registry is never changed once made; its behaviours act on `world`)."""
        if self._bound is None or self._bound[0] is not world:
            self._bound = (world, world.registry())
        return self._bound[1]

    def answer(self, text: str, run: bool = False,
               max_sim_seconds: float = 600.0) -> dict[str, Any]:
        """The `diagbt say --json` object for `text` (with `run`, how running it ended)."""
        return one_turn(self.session(), text, run, max_sim_seconds)


def one_turn(session: Session, text: str, run: bool = False,
             max_sim_seconds: float = 600.0) -> dict[str, Any]:
    """What the robot makes of `text` (and, with `run`, how running it ended)."""
    session.last_understanding = None
    started = time.perf_counter()
    replies = session.say(text)
    elapsed_ms = (time.perf_counter() - started) * 1000
    said = " ".join(r.text for r in replies)
    pending = session.pending
    doc: dict[str, Any]
    understood = session.last_understanding
    if isinstance(pending, (LessonUnderWay, OfferToTeach)):
        # One turn has no second: not the teaching prompt, just what the robot cannot do.
        known = understood is not None and understood.kind == "unknown"
        doc = {"kind": "unknown", "text": understood.text if known and understood else said,
               "clause": pending.about or pending.request}
    elif pending is not None:
        last = replies[-1]
        doc = {"kind": "question", "text": said, "options": list(last.option_ids),
               "about": pending.about or _subject(session, pending)}
    elif replies and replies[-1].kind == "tree" and session.tree is not None:
        doc = {"kind": "tree", "text": said, "tree": to_dict(session.tree),
               "parse_ms": round(elapsed_ms if understood is None else understood.parse_ms, 2),
               "explain": _explain(session.tree, session.explain),
               "runner_up_margin": None if understood is None else understood.runner_up_margin}
    else:
        kind = "error" if not replies or replies[-1].kind == "error" else replies[-1].kind
        doc = {"kind": kind, "text": said}
    if run and doc["kind"] == "tree":
        doc.update(run_to_end(session, max_sim_seconds))
    return doc


def _explain(tree: Node, explain: Sequence[Why]) -> list[dict[str, Any]]:
    """The session's reasons, one per node: a composite the dialogue put in itself (the
    sequence around a single step it repaired) is said to be the plan's order."""
    given = {w.node_id: w for w in explain}
    out = []
    for node_id, node in iter_nodes(tree):
        why = given.get(node_id)
        if why is None and not node.is_leaf:
            why = Why(node_id, "", "plan: the steps in order, repairs included")
        if why is not None:
            out.append(why.to_json())
    return out


def _subject(session: Session, question: Question) -> str:
    """What a yes/no question about a conflict is about ("the cup"), in the user's words."""
    if not isinstance(question, ConflictQuestion) or question.conflict is None:
        return ""
    subject = question.conflict.subject
    return session.speaker.the(subject) if subject else ""


def run_to_end(session: Session, max_sim_seconds: float) -> dict[str, Any]:
    """Run the session's task until it ends (or the limit): status, failure, what the robot
    said when it ended ("Done.", "No, the tv is off."), what it said aloud on the way
    (say, report_seen), world facts."""
    started, before = session.sim_time, len(spoken_of(session.world))
    session.run_until_idle(max_sim_seconds)
    said = " ".join(r.text for r in session.pop_events())
    snapshot = session.snapshot()
    failed = snapshot.failed_leaf() if snapshot is not None else None
    if session.status == "SUCCESS":
        failed = None  # a check that failed under an inverter or a fallback is no failure
    return {
        "status": session.status,
        "sim_seconds": round(session.sim_time - started, 1),
        "failed": {"node": failed.id, "feedback": failed.feedback} if failed else None,
        "said": said,
        "spoken": spoken_of(session.world)[before:],  # said aloud while it ran
        "world": session.facts(),
    }
