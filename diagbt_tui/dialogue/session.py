"""The conversation: one world, one skill memory, a turn loop, no UI.

The TUI, `diagbt replay`, `diagbt say` and the tests all open it the same way:

    session = Session.create(world, skills_dir, encoder, seed=0)
    replies = session.say("go to the bedroom")   # [Reply(kind="tree", text="I'll ...")]
    session.run_until_idle()                      # world at 60 Hz, tree at 10 Hz
    session.snapshot()                            # statuses for the tree pane

Where the words of a message go is the table `routing.TURN` ("never mind", the answer to
the question waiting, a question to the robot, skill talk, an edit of the running tree,
or a new task, in that order); a new task walks `routing.NEW_TASK`. The session only
walks those tables: each entry asks a part of `Parts` (dialogue/parts.py, built by
dialogue/building.py), and every part reads and writes the one `Conversation` (the
plan and its undo stack, the habits, the things referred to, the question waiting).
Everything the robot says comes from skills/dialogue.yaml.
"""

from __future__ import annotations

import logging
from pathlib import Path
from typing import TYPE_CHECKING, Any

from diagbt_tui.bt.engine import RunningTree
from diagbt_tui.bt.registry import Registry
from diagbt_tui.bt.snapshot import Snapshot
from diagbt_tui.bt.spec import Node
from diagbt_tui.dialogue import routing
from diagbt_tui.dialogue.building import Words, build_parts, startup_report
from diagbt_tui.dialogue.conversation import Conversation
from diagbt_tui.dialogue.explain import Why
from diagbt_tui.dialogue.phrases import Phrases
from diagbt_tui.dialogue.questions import Question
from diagbt_tui.dialogue.reply import Reply, ReplyKind
from diagbt_tui.dialogue.routing import TaskContext, TurnContext
from diagbt_tui.dialogue.skill_memory import SkillMemory
from diagbt_tui.dialogue.transcript import (
    Transcript,
    Turn,
    UserTurn,
    WaitTurn,
    portable_source,
    start_meta,
)
from diagbt_tui.dialogue.world_access import DialogueWorld
from diagbt_tui.errors import DiagbtError
from diagbt_tui.language.encoder import Encoder
from diagbt_tui.language.merger import Merger

if TYPE_CHECKING:
    from diagbt_tui.language.understand import Understanding

log = logging.getLogger(__name__)


class Session:
    """A conversation with the robot over one world and one skill memory."""

    def __init__(self, world: DialogueWorld, registry: Registry, store: SkillMemory,
                 encoder: Encoder, seed: int = 0, *, words: Words | None = None,
                 transcript_name: str | None = None, world_name: str = "apartment",
                 skills_source: str = "shipped") -> None:
        """A session over an open skill memory; `Session.create` is the builder to call."""
        self.world, self.store, self.seed = world, store, seed
        self.world_name, self.skills_source = world_name, skills_source
        self.conversation = Conversation()
        self.parts = build_parts(world, registry, store, encoder, self.conversation, self,
                                 words or Words.load(), transcript_name)
        p = self.parts
        self.phrases, self.merger, self.speaker = p.phrases, p.merger, p.speaker
        self.entities, self.meanings, self.teacher = list(p.entities), p.meanings, p.teacher
        self.disambiguator = p.disambiguator
        self.transcript: list[Turn] = []
        self.last_replies: list[Reply] = []
        self.startup: list[Reply] = startup_report(world, store, self.phrases)
        self._skills_at_start = {s.name: s.to_dict() for s in store.all() if s.is_learned}

    @classmethod
    def create(cls, world: DialogueWorld, memory: SkillMemory | str | Path | None,
               encoder: Encoder, seed: int = 0, *, registry: Registry | None = None,
               phrases: Phrases | None = None, merger: Merger | None = None,
               transcript_name: str | None = None, world_name: str = "apartment",
               skills_source: str = "shipped") -> Session:
        """A session over `world` with the shipped skills and `memory` (a skill memory,
        or the folder of learned skills; None: the user's own); `registry` binds the
        world's primitives (by default the world's own `registry()`)."""
        if memory is None or isinstance(memory, str | Path):
            from diagbt_tui.memory.store import SkillStore

            memory = SkillStore(user_dir=memory)
        registry = registry if registry is not None else world.registry()
        return cls(world, registry, memory, encoder, seed,
                   words=Words.load(phrases, merger), transcript_name=transcript_name,
                   world_name=world_name, skills_source=skills_source)

    # --- the state, as the app and the tests read it ---------------------------------------
    @property
    def pending(self) -> Question | None:
        """The question the robot waits on, if any."""
        return self.conversation.question

    @property
    def tree(self) -> Node | None:
        """The plan as it runs now (edits included), None before any."""
        return self.conversation.plan.tree

    @property
    def explain(self) -> list[Why]:
        return self.conversation.plan.explain

    @property
    def last_edit_ids(self) -> tuple[str, ...]:
        return self.conversation.plan.last_edit_ids

    @property
    def habits(self) -> list[str]:
        return self.conversation.habits

    @property
    def last_understanding(self) -> Understanding | None:
        """The last parse (parse_ms, runner-up margin), None before any."""
        return self.parts.reader.last_understanding

    @last_understanding.setter
    def last_understanding(self, value: Understanding | None) -> None:
        self.parts.reader.last_understanding = value

    @property
    def running(self) -> RunningTree | None:
        return self.parts.runner.running

    @property
    def sim_time(self) -> float:
        return self.parts.runner.sim_time

    @property
    def busy(self) -> bool:
        """True while a tree runs (not finished, not halted)."""
        return self.parts.runner.busy

    @property
    def idle(self) -> bool:
        """Nothing to run: no task in progress, or a question waits for the user."""
        return self.parts.runner.idle

    @property
    def status(self) -> str:
        """The task's root status, "NONE" before any task."""
        running = self.parts.runner.running
        return "NONE" if running is None else running.status.value

    def snapshot(self) -> Snapshot | None:
        """The running tree's statuses (None before any tree)."""
        return self.parts.runner.snapshot()

    def facts(self) -> dict[str, Any]:
        return self.parts.facts()

    def transcript_document(self) -> Transcript:
        """The conversation so far in the transcript format (ctrl+s in the TUI)."""
        return Transcript(self.world_name, self.seed, portable_source(self.skills_source),
                          tuple(self.transcript),
                          meta=start_meta(self._skills_at_start, self.world_name))

    # --- the clock ---------------------------------------------------------------------------
    def step(self, sim_seconds: float) -> None:
        """Advance the world by `sim_seconds` (60 Hz), ticking the tree at 10 Hz."""
        self.parts.runner.step(sim_seconds)

    def run_until_idle(self, max_sim_seconds: float = 300.0) -> bool:
        """Step until the task ends or the robot asks; False if the limit came first."""
        idle = self.parts.runner.run_until_idle(max_sim_seconds)
        self.transcript.append(WaitTurn(None))
        return idle

    def pop_events(self) -> list[Reply]:
        """What the robot said on its own since the last call (task done or failed)."""
        runner = self.parts.runner
        out, runner.events = runner.events, []
        return out

    # --- the turn loop ---------------------------------------------------------------------
    def say(self, text: str) -> list[Reply]:
        """Answer one user message."""
        at = self.sim_time
        heard = text if isinstance(text, str) else str(text)
        self.conversation.heard = heard
        try:
            replies = self.reread(heard)
        except DiagbtError as err:
            replies = [Reply(ReplyKind.ERROR, str(err))]
        except Exception as err:  # a bug: say so in one line, keep the session usable
            log.exception("session.say(%r) failed", text)
            self.parts.answering.drop_question()
            replies = [Reply(ReplyKind.ERROR,
                             self.phrases.say("internal", what=type(err).__name__))]
        self.last_replies = replies
        self.transcript.append(UserTurn(text, round(at, 3), " ".join(r.text for r in replies)))
        return replies

    def undo(self) -> list[Reply]:
        """Revert the last edit of the plan (ctrl+z in the TUI, "undo" in words); while
        a question waits, take back the last step taught or drop the question."""
        parts = self.parts
        replies = (parts.answering.undo_answer() if self.conversation.question is not None
                   else parts.stops.undo())
        self.last_replies = replies
        return replies

    # --- `Turns`: the routing the parts hand words back to -----------------------------------
    def reread(self, text: str) -> list[Reply]:
        """The replies of the first entry of `routing.TURN` that takes `text`."""
        said = text.strip()
        return routing.walk(routing.TURN, said, self.conversation,
                            TurnContext(said, self.facts(), self.parts))

    def dispatch(self, said: str) -> list[Reply]:
        """An edit of the running tree if the merge rules say so, else a new task."""
        return routing.walk(routing.EDIT_OR_TASK, said, self.conversation,
                            TurnContext(said, self.facts(), self.parts))

    def new_task(self, text: str, answered: set[tuple[str, str]] | None = None) -> list[Reply]:
        """The habits `text` switches on, then the replies of `routing.NEW_TASK` to the rest."""
        replies: list[Reply] = []
        rest, habits = self.merger.split_habits(text)
        for name in habits:
            replies += self.parts.habit_talk.switch_on(name, say=not rest)
        if not rest:
            return replies
        return replies + routing.walk_task(rest, self.conversation,
                                           TaskContext(self.parts, answered or set()))

    def plan(self, tree: Node, request: str, answered: set[tuple[str, str]]) -> list[Reply]:
        """Check, repair, guard and run `tree`; or ask about its first conflict."""
        return self.parts.planner.plan(tree, request, answered)
