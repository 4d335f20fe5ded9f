"""The conversation: one world, one skill memory, a turn loop, no UI.

The TUI, `diagbt replay` and the tests all drive this one object:

    session = Session(world, registry, store, encoder, seed=0)
    replies = session.say("go to the bedroom")   # [Reply(kind="tree", text="I'll ...")]
    session.run_until_idle()                      # world at 60 Hz, tree at 10 Hz
    session.snapshot()                            # statuses for the tree pane

Where the words of a message go is the table `routing.TURN` ("never mind", the answer to
the question waiting, a question to the robot, skill talk, an edit of the running tree,
or a new task, in that order); a new task walks `routing.NEW_TASK`. A new task is
understood, checked and repaired (disambiguator), guarded by the habits in force, and
run. The question waiting is one of the classes of dialogue/questions.py. Everything the
robot says comes from skills/dialogue.yaml.

This module holds the turn loop and new tasks; the rest are mixins in their own modules:
running (the clock, how a task ended), questions_to_robot, asking_the_user (the robot's questions),
user_answers (the user's answers), skill_words (words against the skill memory),
forgetting (the skills taught, listed and forgotten), editing
(edits of the running plan) and putting (put down, put back). A mixin declares what it
uses of the others for the type checker; the bases come before LiveEdits and PutRequests,
whose stand-ins raise NotImplementedError (tests/dialogue/test_session_parts.py).
"""

from __future__ import annotations

import logging
from collections.abc import Mapping, Sequence
from pathlib import Path
from typing import Any

from diagbt_tui.bt.engine import Engine, RunningTree
from diagbt_tui.bt.registry import Registry
from diagbt_tui.bt.snapshot import Snapshot, Status
from diagbt_tui.bt.spec import (
    ArgValue,
    Node,
    NodeType,
    iter_nodes,
    sequence,
)
from diagbt_tui.dialogue import resolve, routing
from diagbt_tui.dialogue.asking_the_user import (
    AskingTheUser,
)
from diagbt_tui.dialogue.conversation import Conversation
from diagbt_tui.dialogue.disambiguator import ConflictKind, Disambiguator
from diagbt_tui.dialogue.dropping import removal, steps_about
from diagbt_tui.dialogue.editing import (
    ALL_ANSWERED,
    LiveEdits,
    Undo,
)
from diagbt_tui.dialogue.explain import Why, explain_tree
from diagbt_tui.dialogue.forgetting import SkillTalk
from diagbt_tui.dialogue.phrases import (
    Phrases,
    capitalised,
    join_words,
    load_phrases,
)
from diagbt_tui.dialogue.putting import PutRequests
from diagbt_tui.dialogue.questions import LessonUnderWay, Question
from diagbt_tui.dialogue.questions_to_robot import QuestionsToRobot
from diagbt_tui.dialogue.reply import Reply, ReplyKind
from diagbt_tui.dialogue.routing import TaskContext, TurnContext
from diagbt_tui.dialogue.running import PlanRunning
from diagbt_tui.dialogue.skill_words import SkillWords
from diagbt_tui.dialogue.speech import PlanSpeaker
from diagbt_tui.dialogue.teacher import Teacher, mentions, you_form
from diagbt_tui.dialogue.transcript import (
    Transcript,
    Turn,
    UserTurn,
    portable_source,
    start_meta,
)
from diagbt_tui.dialogue.user_answers import UserAnswers
from diagbt_tui.dialogue.world_access import (
    DialogueWorld,
    closed_doors_on_way,
    doors_on_way,
    facts_of,
    members_of,
    near_now,
    room_links,
)
from diagbt_tui.dialogue.world_answers import Answers, only_checks
from diagbt_tui.errors import DiagbtError, UnknownNodeError
from diagbt_tui.language.encoder import Encoder
from diagbt_tui.language.entities import Entity
from diagbt_tui.language.grammar import load_grammar
from diagbt_tui.language.merger import Merger
from diagbt_tui.memory.semantics import Meanings, roles_of

log = logging.getLogger(__name__)


class Session(PlanRunning, QuestionsToRobot, AskingTheUser, UserAnswers, SkillWords,
              SkillTalk, LiveEdits, PutRequests):
    """A conversation with the robot over one world and one skill memory."""

    def __init__(
        self,
        world: DialogueWorld,
        registry: Registry,
        store: Any,
        encoder: Encoder,
        seed: int = 0,
        *,
        phrases: Phrases | None = None,
        merger: Merger | None = None,
        transcript_name: str | None = None,
        world_name: str = "apartment",
        skills_source: str = "shipped",
    ) -> None:
        self.world = world
        self.registry = registry
        self.store = store
        self.encoder = encoder
        self.seed = seed
        self.phrases = phrases or load_phrases()
        self.merger = merger or Merger.load()
        self.transcript_name = transcript_name
        self.world_name = world_name
        self.skills_source = skills_source
        self.entities: list[Entity] = list(world.entities())
        self.names = {e.id: e.name for e in self.entities}
        #: what the primitives need and change, their `{role: R}` resolved in this world
        self.meanings = Meanings.of(store.all(), roles_of(self.entities))
        into = frozenset(e.id for e in self.entities
                         if e.kind == "room" or "container" in e.categories)
        self.speaker = PlanSpeaker(self.phrases, self.names, self._is_guard, self._example_of,
                                   into, self.meanings)
        self.answers = Answers(self.phrases, self.speaker,
                               load_grammar().word_set("not_plurals"),
                               links=lambda: room_links(self.world), meanings=self.meanings)
        self.engine = Engine(registry, self._resolve_subtree, clock=lambda: self.sim_time,
                             sets=world)
        self.disambiguator = Disambiguator(
            self.entities, self._skills, lambda: facts_of(self.world),
            lambda target: closed_doors_on_way(self.world, target),
            near=lambda target: near_now(self.world, target),
            links=lambda: room_links(self.world),
            members=lambda set_name: members_of(self.world, set_name),
        )
        self.teacher = Teacher(
            self.phrases, self.entities, self._parse_step, self._skills, encoder,
            save=self._save_skill, add_synonym=self._add_synonym,
            provenance=self._provenance, contrast=self._contrast_rest,
        )
        self.running: RunningTree | None = None
        self.tree: Node | None = None
        self.explain: list[Why] = []
        self._understood: tuple[Node | None, list[Any]] = (None, [])
        self._request = ""
        self._planned: Node | None = None  # the plan `_request` became (habit guards off)
        self._again_from: Node | None = None  # the edited plan "try again" planned last
        self._said: list[Node] = []  # the steps the user asked for (no repairs), edits too
        self._heard = ""
        self._knowledge: Any = None
        self.last_edit_ids: tuple[str, ...] = ()
        self.pending: Question | None = None
        self.conversation = Conversation()
        self.habits: list[str] = []
        self.transcript: list[Turn] = []
        self.events: list[Reply] = []
        self.last_replies: list[Reply] = []
        self.frames = 0
        self._undo: list[Undo] = []
        self._snapshot: Snapshot | None = None
        self._reported = True
        self._understander: Any = None
        self.last_understanding: Any = None  # the last parse (parse_ms, runner-up margin)
        self._build_understander()
        self.startup: list[Reply] = self._startup_report()
        self._skills_at_start = {s.name: s.to_dict() for s in self._skills() if s.is_learned}

    @classmethod
    def create(
        cls,
        world: DialogueWorld,
        skills_dir: str | Path | None,
        encoder: Encoder,
        seed: int = 0,
        registry: Registry | None = None,
        **options: Any,
    ) -> Session:
        """A session over `world` with the shipped skills and `skills_dir` as memory.

        `registry` binds the world's primitives; when omitted the world must offer a
        `registry()` method (the core never imports the world package).
        """
        from diagbt_tui.memory.store import SkillStore

        if registry is None:
            make = getattr(world, "registry", None)
            if make is None:
                raise DiagbtError("Session.create needs the world's primitive registry")
            registry = make() if callable(make) else make
        store = SkillStore(user_dir=skills_dir)
        return cls(world, registry, store, encoder, seed, **options)

    def undo(self) -> list[Reply]:
        """Revert the last edit of the plan (ctrl+z in the TUI, "undo" in words); while
        a question waits, take back the last step taught or drop the question."""
        replies = self._undo_answer() if self.pending is not None else self._do_undo()
        self.last_replies = replies
        return replies

    def pop_events(self) -> list[Reply]:
        """What the robot said on its own since the last call (task done or failed)."""
        out, self.events = self.events, []
        return out

    # --- reading -------------------------------------------------------------------------
    def snapshot(self) -> Snapshot | None:
        """The running tree's statuses (None before any tree)."""
        if self.running is None:
            return None
        return self.running.snapshot()

    @property
    def status(self) -> str:
        """The task's root status, "NONE" before any task."""
        if self.running is None:
            return "NONE"
        return self.running.status.value

    def facts(self) -> dict[str, Any]:
        return facts_of(self.world)

    def transcript_document(self) -> Transcript:
        """The conversation so far in the transcript format (ctrl+s in the TUI)."""
        return Transcript(self.world_name, self.seed, portable_source(self.skills_source),
                          tuple(self.transcript),
                          meta=start_meta(self._skills_at_start, self.world_name))

    # --- the turn loop ---------------------------------------------------------------------
    def say(self, text: str) -> list[Reply]:
        """Answer one user message."""
        at = self.sim_time
        self._heard = text if isinstance(text, str) else str(text)
        try:
            replies = self._say(text if isinstance(text, str) else str(text))
        except DiagbtError as err:
            replies = [Reply(ReplyKind.ERROR, str(err))]
        except Exception as err:  # a bug: say so in one line, keep the session usable
            log.exception("session.say(%r) failed", text)
            self.pending = None
            self.teacher.cancel()
            replies = [Reply(ReplyKind.ERROR,
                             self.phrases.say("internal", what=type(err).__name__))]
        self.last_replies = replies
        self.transcript.append(UserTurn(text, round(at, 3), " ".join(r.text for r in replies)))
        return replies

    def _say(self, text: str) -> list[Reply]:
        """The replies of the first entry of `routing.TURN` that takes `text`."""
        said = text.strip()
        return routing.walk(routing.TURN, said, self, TurnContext(said, self.facts()))

    def _dispatch(self, said: str) -> list[Reply]:
        """An edit of the running tree if the merge rules say so, else a new task."""
        return routing.walk(routing.EDIT_OR_TASK, said, self, TurnContext(said, self.facts()))

    def _escape(self, said: str) -> list[Reply] | None:
        """"stop" or "undo" while a question waits: drop the question (stop also halts)."""
        match = self.merger.classify(said)
        if match is None or match.kind not in ("cancel", "undo"):
            return None
        if match.kind == "cancel":
            return self._never_mind()
        return self._undo_answer()

    def _undo_answer(self) -> list[Reply]:
        """"undo" while a question waits: in a lesson the last step told is taken back;
        otherwise (or with no step yet) the question is dropped."""
        if isinstance(self.pending, LessonUnderWay) and self.teacher.active:
            took = self.teacher.take_back()
            if took is not None:
                return [Reply(ReplyKind.QUESTION, took.text)]
        self.pending = None
        self.teacher.cancel()
        return [Reply(ReplyKind.INFO, self.phrases.say("question_dropped"))]

    def _never_mind(self) -> list[Reply]:
        had = self.pending is not None or self.busy
        self.pending = None
        self.teacher.cancel()
        if self.busy and self.running is not None:
            self.running.halt()
            self._reported = True
        return [Reply(ReplyKind.INFO,
                      self.phrases.say("nevermind" if had else "nothing_to_cancel"))]

    # --- new tasks -------------------------------------------------------------------------
    def _new_task(self, text: str, answered: set[tuple[str, str]] | None = None) -> list[Reply]:
        """The habits `text` switches on, then the replies of `routing.NEW_TASK` to the rest."""
        replies: list[Reply] = []
        rest, habits = self.merger.split_habits(text)
        for name in habits:
            replies += self._habit_on(name, say=not rest)
        if not rest:
            return replies
        return replies + routing.walk_task(rest, self, TaskContext(answered or set()))

    def _understood_task(self, rest: str, answered: set[tuple[str, str]]) -> list[Reply]:
        """What the language layer makes of `rest`: planned, asked about, or offered to learn."""
        understood = self._understand(rest)
        kind = understood.kind
        if kind == "tree" and understood.tree is not None:
            self._understood = (understood.tree, list(getattr(understood, "explain", []) or []))
            return self._plan(understood.tree, rest, answered)
        step = self._poorly_read(rest, understood) if kind == "question" else None
        if step is not None:  # "get ready for bed": a task to learn, not a thing to ask
            return self._offer_to_learn(rest, step)
        if kind == "question":
            here = self._put_down_here(rest, understood)
            return here if here is not None else self._ask_which(rest, understood)
        if kind == "unknown":
            return self._unknown(rest, understood)
        return [Reply(ReplyKind.ERROR, understood.text or self.phrases.say(
            "not_understood", text=rest))]

    def _plan(self, tree: Node, request: str, answered: set[tuple[str, str]]) -> list[Reply]:
        """Check, repair, guard and run `tree`; or ask about its first conflict."""
        if tree.type is not NodeType.SEQUENCE:
            tree = sequence(tree)
        result = self.disambiguator.check(tree, answered)
        if result.conflict is not None and result.conflict.kind is ConflictKind.WITH_USER:
            return self._without_users(result.conflict.subject, tree, request, answered)
        if result.conflict is not None:
            return self._ask_conflict(result.conflict, tree, request, answered)
        if result.tree is None:
            return [Reply(ReplyKind.INFO, self.phrases.say("nothing_left"))]
        notes = self._notes_said(result.notes)
        if notes and self._done_already(result.tree):  # "close the fridge", closed
            return [Reply(ReplyKind.INFO, n) for n in notes]
        planned = self._guard_all(result.tree)
        self._remember_objects(planned)
        was_busy = self.busy
        aside = self._answer_aside(planned) if was_busy else None
        if aside is not None:
            return [Reply(ReplyKind.INFO, aside)]
        started = self._start(planned)
        if started is not None:
            return [started]
        original, why = self._understood
        self.explain = explain_tree(original, why, planned, self._is_guard)
        self._request = request
        self._planned, self._again_from = self._unguarded(result.tree), None
        self._said = [n for _, n in iter_nodes(tree) if n.is_leaf]
        self.conversation.way_doors = self._doors_of(planned)
        left = self._left_room(planned, was_busy)
        self.conversation.came_from = left or self.conversation.came_from
        key = "busy_new_task" if was_busy else "will_do"
        text = self.phrases.say(key, plan=self.speaker.plan(result.tree))
        return ([Reply(ReplyKind.INFO, n) for n in notes]
                + [Reply(ReplyKind.TREE, text, tree=planned)])

    def _left_room(self, tree: Node, busy: bool) -> str | None:
        """The room the robot is in as a plan with a drive starts (where "go back" then
        takes it); None for a plan with no drive, or while another plan still moves it."""
        drive = self._understander.grammar.room_step()
        room = self.facts().get("robot_room")
        if busy or drive is None or not room or not any(
                leaf.name == drive[0] for leaf in tree.leaves()):
            return None
        return str(room)

    def _go_back(self, request: str) -> str:
        """"go back" (the phrase book's `go_back`) after a drive: a drive to the room the
        robot came from; `request` itself with no such room (then it is "go to you")."""
        back = self.conversation.came_from
        if (not self.phrases.is_word("go_back", request) or back is None
                or back == self.facts().get("robot_room")):
            return request
        return f"go to {self.speaker.the(back)}"

    def _without_users(self, thing: str, tree: Node, request: str,
                       answered: set[tuple[str, str]]) -> list[Reply]:
        """A plan about a thing the user has: said, and the rest of the plan ("bring me
        the cup and the keys" with the cup given) planned without the steps about it."""
        said = Reply(ReplyKind.INFO,
                     self.phrases.say("back_from_user", thing=self.speaker.the(thing)))
        ids = steps_about(tree, {thing}, (), self.meanings.drives())
        rest = removal(tree, ids) if ids else None  # no step names it: the same plan again
        if rest is None:
            return [said]
        return [said, *self._plan(rest.tree, request, answered)]

    def _done_already(self, tree: Node) -> bool:
        """Whether every step of `tree` sets (`sets:`) a state its thing is in now: the
        plan has nothing to do ("close the fridge" with the fridge closed)."""
        facts = self.facts()
        for _, leaf in iter_nodes(tree):
            if not leaf.is_leaf:
                continue
            means = self.meanings.of_step(leaf.name)
            if not means.sets or any(
                    resolve.not_meant(str(leaf.arg_map.get(p, "")), means, p, facts) is None
                    for p in means.sets):
                return False
        return True

    def _check_now(self, check: Node) -> Status:
        """A check ticked once in a tree of its own (it only reads the world)."""
        try:
            return self.engine.load(check).tick().status
        except DiagbtError:
            return Status.INVALID

    def _answer_aside(self, tree: Node) -> str | None:
        """"is the tv on?" while a task runs: the checks ticked once in a tree of their
        own (they only read the world), answered, and the task left running; None for a
        plan that does anything but check, or checks that do not finish in one tick."""
        if not only_checks(tree):
            return None
        try:
            snap = self.engine.load(tree).tick()
        except DiagbtError:
            return None
        return self.answers.yes_or_no(tree, snap) if snap.status is not Status.RUNNING else None

    def _start(self, tree: Node, done: Sequence[str] = ()) -> Reply | None:
        """Load and start `tree` (stopping any task in progress); an error reply if it fails.
        `done`: ids of steps that already succeeded (they show done and do not run)."""
        try:
            running = self.engine.load(tree, done=done)
        except DiagbtError as err:
            return Reply(ReplyKind.ERROR, self.phrases.say("cant_run", reason=self._callers(err)))
        if self.running is not None and self.busy:
            self.running.halt()
        self.running, self.tree = running, tree
        self._snapshot = running.snapshot()
        self._reported = False
        self.last_edit_ids = ()
        self._undo.clear()
        return None

    def _callers(self, err: DiagbtError) -> str:
        """`err`, and for a step nothing provides, the learned skills (and their files)
        that call it: a file edited by hand is found without a search."""
        if not isinstance(err, UnknownNodeError):
            return str(err)
        callers = sorted({user for name in err.names for user in self.store.users_of(name)
                          if not self.store.is_shipped(user)})
        if not callers:
            return str(err)
        where = join_words([f"{c} in {self.store.path_of(c)}" for c in callers])
        return f"{err} (called by {where})"

    def _guard_all(self, tree: Node, done: Sequence[str] = ()) -> Node:
        for name in self.habits:
            tree = self.merger.guard(tree, self.merger.habits[name], done).tree
        return tree

    def _example_of(self, name: str) -> str | None:
        skill = self.store.get(name)
        return you_form(skill.examples[0]) if skill is not None and skill.examples else None

    def _is_guard(self, node: Node) -> bool:
        return any(h.is_guard(node) for h in self.merger.habits.values())

    def _notes_said(self, notes: Sequence[str]) -> list[str]:
        """The check's notes said, one line per kind: "already_state:tv:off" and
        "already_state:lamp:off" -> "The tv and the lamp are already off."."""
        grouped: dict[tuple[str, str], dict[str, None]] = {}
        for note in notes:
            key, _, rest = note.partition(":")
            thing, _, state = rest.partition(":")
            grouped.setdefault((key, state), {})[self.speaker.the(thing)] = None
        said = []
        for (key, state), things in grouped.items():
            key = "already_states" if key == "already_state" and len(things) > 1 else key
            said.append(capitalised(self.phrases.say(key, thing=join_words(list(things)),
                                                     state=state)))
        return said

    # --- the memory and the world ---------------------------------------------------------------
    def _startup_report(self) -> list[Reply]:
        problems = list(getattr(self.store, "problems", []) or [])
        reach = getattr(self.world, "reach_problem", None)  # a place out of the robot's reach
        unreachable = reach() if callable(reach) else None
        out = [Reply(ReplyKind.ERROR, self.phrases.say("world_problem", details=unreachable))
               ] if unreachable else []
        if not problems:
            return out
        details = "; ".join(str(p) for p in problems)
        return out + [Reply(ReplyKind.ERROR, self.phrases.say(
            "startup_problems", count=len(problems), details=details))]

    def _doors_of(self, plan: Node) -> list[str]:
        """The doors `plan` names or drives through (from where the robot is now), in order:
        what "the door" means once it is done."""
        doors: list[str] = []
        kinds = {e.id: e.kind for e in self.entities}
        for _, node in iter_nodes(plan):
            for value in node.arg_map.values():
                if self.meanings.of_step(node.name).at is not None:
                    doors += self._doors_on_way(str(value))
                if kinds.get(str(value)) == "door":
                    doors.append(str(value))
        return list(dict.fromkeys(doors))

    def _doors_on_way(self, target: str) -> list[str]:
        return doors_on_way(self.world, target)

    def _name_of(self, entity_id: str) -> str:
        return f"the {self.names.get(entity_id, entity_id)}"

    # --- learned skills at run time -----------------------------------------------------------
    def _resolve_subtree(self, name: str, args: Mapping[str, ArgValue]) -> Node:
        """Expand a learned skill now: its tree, repairs for the world as it is, habits."""
        tree = self.store.expand(name, args)
        checked = self.disambiguator.check(tree, ALL_ANSWERED)
        if checked.tree is not None and checked.conflict is None:
            tree = checked.tree
        return self._guard_all(tree)

    def _rooms_in_order(self, said_in: str = "") -> list[str]:
        """Every room, nearest first; the rooms `said_in` names come first ("fetch my phone
        from the bedroom": look there before anywhere else)."""
        rooms = [e.id for e in self.entities if e.kind == "room"]
        ordered = resolve.rooms_in_order(rooms, self.facts().get("robot_room"), self.world)
        named = [e.id for _, _, e in mentions(said_in, self.entities) if e.kind == "room"]
        return [r for r in ordered if r in named] + [r for r in ordered if r not in named]
