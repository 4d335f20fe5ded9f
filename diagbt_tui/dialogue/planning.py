"""A new request planned: understood, checked and repaired, guarded by the habits, run.

`Planner.understood_task` reads a request (a plan, a question to ask about it, or words
to offer to learn); `Planner.plan` checks a tree against the world (disambiguator),
asks about its first conflict or runs it, and says so:

    planner.plan(tree, "go to the bedroom", set())   # [Reply(TREE, "I'll open the ...")]
"""

from __future__ import annotations

from collections.abc import Callable, Sequence
from typing import Any

from diagbt_tui.bt.snapshot import Status
from diagbt_tui.bt.spec import Node, NodeType, iter_nodes, sequence
from diagbt_tui.dialogue import resolve
from diagbt_tui.dialogue.asking_the_user import Asker
from diagbt_tui.dialogue.conversation import Conversation
from diagbt_tui.dialogue.disambiguator import ConflictKind, Disambiguator
from diagbt_tui.dialogue.dropping import removal, steps_about
from diagbt_tui.dialogue.explain import explain_tree
from diagbt_tui.dialogue.habits import Guards
from diagbt_tui.dialogue.phrases import Phrases
from diagbt_tui.dialogue.putting import PutRequests
from diagbt_tui.dialogue.reply import Reply, ReplyKind
from diagbt_tui.dialogue.running import PlanRunner
from diagbt_tui.dialogue.skill_words import SkillReader
from diagbt_tui.dialogue.speech import PlanSpeaker
from diagbt_tui.dialogue.wording import mentions
from diagbt_tui.dialogue.world_access import DialogueWorld, doors_on_way
from diagbt_tui.dialogue.world_answers import Answers, only_checks
from diagbt_tui.errors import DiagbtError
from diagbt_tui.language.entities import Entity
from diagbt_tui.memory.semantics import Meanings


class Planner:
    """Requests of `conversation` made plans, asked about, or offered to be learned."""

    def __init__(self, conversation: Conversation, world: DialogueWorld,
                 entities: Sequence[Entity], *, reader: SkillReader, asker: Asker,
                 putting: PutRequests, disambiguator: Disambiguator, guards: Guards,
                 runner: PlanRunner, answers: Answers, phrases: Phrases,
                 speaker: PlanSpeaker, meanings: Meanings,
                 facts: Callable[[], dict[str, Any]]) -> None:
        self.conversation = conversation
        self.world = world
        self.entities = list(entities)
        self.reader, self.asker, self.putting = reader, asker, putting
        self.disambiguator, self.guards, self.runner = disambiguator, guards, runner
        self.answers, self.phrases, self.speaker = answers, phrases, speaker
        self.meanings, self.facts = meanings, facts

    def understood_task(self, rest: str, answered: set[tuple[str, str]]) -> list[Reply]:
        """What the language layer makes of `rest`: planned, asked about, or offered to learn."""
        understood = self.reader.understand(rest)
        kind = understood.kind
        if kind == "tree" and understood.tree is not None:
            self.conversation.plan.understood = (understood.tree, list(understood.explain))
            return self.plan(understood.tree, rest, answered)
        step = self.asker.poorly_read(rest, understood) if kind == "question" else None
        if step is not None:  # "get ready for bed": a task to learn, not a thing to ask
            return self.asker.offer_to_learn(rest, step)
        if kind == "question":
            here = self.putting.put_down_here(rest, understood)
            return here if here is not None else self.asker.ask_which(rest, understood)
        if kind == "unknown":
            return self.asker.unknown(rest, understood)
        return [Reply(ReplyKind.ERROR, understood.text or self.phrases.say(
            "not_understood", text=rest))]

    def plan(self, tree: Node, request: str, answered: set[tuple[str, str]]) -> list[Reply]:
        """Check, repair, guard and run `tree`; or ask about its first conflict."""
        if tree.type is not NodeType.SEQUENCE:
            tree = sequence(tree)
        result = self.disambiguator.check(tree, answered)
        if result.conflict is not None and result.conflict.kind is ConflictKind.WITH_USER:
            return self._without_users(result.conflict.subject, tree, request, answered)
        if result.conflict is not None:
            return self.asker.ask_conflict(result.conflict, tree, request, answered)
        if result.tree is None:
            return [Reply(ReplyKind.INFO, self.phrases.say("nothing_left"))]
        notes = self._notes_said(result.notes)
        if notes and self._done_already(result.tree):  # "close the fridge", closed
            return [Reply(ReplyKind.INFO, n) for n in notes]
        planned = self.guards.guard_all(result.tree)
        self.reader.remember_objects(planned)
        was_busy = self.runner.busy
        aside = self._answer_aside(planned) if was_busy else None
        if aside is not None:
            return [Reply(ReplyKind.INFO, aside)]
        started = self.runner.start(planned)
        if started is not None:
            return [started]
        plan, talk = self.conversation.plan, self.conversation
        original, why = plan.understood
        plan.explain = explain_tree(original, why, planned, self.guards.is_guard)
        plan.request = request
        plan.planned, plan.again_from = self.guards.unguarded(result.tree), None
        plan.said = [n for _, n in iter_nodes(tree) if n.is_leaf]
        talk.way_doors = self._doors_of(planned)
        left = self._left_room(planned, was_busy)
        talk.came_from = left or talk.came_from
        key = "busy_new_task" if was_busy else "will_do"
        text = self.phrases.say(key, plan=self.speaker.plan(result.tree, result.notes))
        return ([Reply(ReplyKind.INFO, n) for n in notes]
                + [Reply(ReplyKind.TREE, text, tree=planned)])

    def _left_room(self, tree: Node, busy: bool) -> str | None:
        """The room the robot is in as a plan with a drive starts (where "go back" then
        takes it); None for a plan with no drive, or while another plan still moves it."""
        drive = self.reader.understander.grammar.room_step()
        room = self.facts().get("robot_room")
        if busy or drive is None or not room or not any(
                leaf.name == drive[0] for leaf in tree.leaves()):
            return None
        return str(room)

    def go_back(self, request: str) -> str:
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
        return [said, *self.plan(rest.tree, request, answered)]

    def _answer_aside(self, tree: Node) -> str | None:
        """"is the tv on?" while a task runs: the checks ticked once in a tree of their
        own (they only read the world), answered, and the task left running; None for a
        plan that does anything but check, or checks that do not finish in one tick."""
        if not only_checks(tree):
            return None
        try:
            snap = self.runner.engine.load(tree).tick()
        except DiagbtError:
            return None
        return self.answers.yes_or_no(tree, snap) if snap.status is not Status.RUNNING else None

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

    def _notes_said(self, notes: Sequence[str]) -> list[str]:
        """The check's notes said, one line per kind: "already_state:tv:off" and
        "already_state:lamp:off" -> "The tv and the lamp are already off."."""
        split = []
        for note in notes:
            key, _, rest = note.partition(":")
            thing, _, state = rest.partition(":")
            split.append((key, thing, state))
        return self.speaker.notes(split)

    def _doors_of(self, plan: Node) -> list[str]:
        """The doors `plan` names or drives through (from where the robot is now), in order:
        what "the door" means once it is done."""
        doors: list[str] = []
        kinds = {e.id: e.kind for e in self.entities}
        for _, node in iter_nodes(plan):
            for value in node.arg_map.values():
                if self.meanings.of_step(node.name).at is not None:
                    doors += doors_on_way(self.world, str(value))
                if kinds.get(str(value)) == "door":
                    doors.append(str(value))
        return list(dict.fromkeys(doors))

    def rooms_in_order(self, said_in: str = "") -> list[str]:
        """Every room, nearest first; the rooms `said_in` names come first ("fetch my phone
        from the bedroom": look there before anywhere else)."""
        rooms = [e.id for e in self.entities if e.kind == "room"]
        ordered = resolve.rooms_in_order(rooms, self.facts().get("robot_room"), self.world)
        named = [e.id for _, _, e in mentions(said_in, self.entities) if e.kind == "room"]
        return [r for r in ordered if r in named] + [r for r in ordered if r not in named]
