"""The questions the robot asks the user, one class each, with how each reads its answer.

The conversation keeps at most one question (`Conversation.question`). The user's next
words go to its `answer(text, conversation, context)`, which returns the replies and
leaves the next question (or none) on the conversation. Any question may instead be
moved past by a new instruction:

    session.say("close the door")  # Which door: the bedroom door or the front door?
    session.pending                # WhichOne(request="close the door", about="the door", ...)
    session.say("the bedroom one") # WhichOne.answer -> "close the bedroom door" is planned
"""

from __future__ import annotations

from abc import ABC, abstractmethod
from dataclasses import dataclass, field
from enum import StrEnum
from typing import TYPE_CHECKING, ClassVar

from diagbt_tui.bt.edit import prune
from diagbt_tui.bt.spec import Node, NodeType, get_node, sequence
from diagbt_tui.dialogue import resolve
from diagbt_tui.dialogue.disambiguator import Conflict, ConflictKind
from diagbt_tui.dialogue.lesson import LessonState, TeachStep
from diagbt_tui.dialogue.phrases import join_words, name_of, normalise
from diagbt_tui.dialogue.reply import Reply, ReplyKind
from diagbt_tui.dialogue.teacher import Teacher
from diagbt_tui.dialogue.wording import mentions, you_form
from diagbt_tui.errors import DiagbtError
from diagbt_tui.language.merger import EditOp, apply_op

if TYPE_CHECKING:
    from diagbt_tui.dialogue.conversation import Conversation
    from diagbt_tui.dialogue.parts import Parts
    from diagbt_tui.dialogue.routing import TurnContext


class QuestionKind(StrEnum):
    """Which question waits for an answer (the value is what tests and tools read)."""

    WHICH = "which"  #: which of several things is meant
    UNKNOWN_NAME = "unknown_entity"  #: what an unknown word names
    CONFLICT = "conflict"  #: put down what the gripper holds, or search for a thing
    OFFER_TO_TEACH = "offer_teach"  #: shall I learn a step no skill covers?
    LESSON = "teach"  #: a lesson is under way: its next step
    RELEARN = "relearn"  #: a taught skill failed: teach it anew?
    RESPELL = "respell"  #: did you mean the known verb spelled like that?
    FORGET = "forget"  #: shall I forget a taught skill?
    HABIT_OFFER = "habit_offer"  #: shall I go round it (and from now on)?


def yes_no(text: str) -> Reply:
    """A question answered yes or no (the chat offers both; "1" and "2" are read too)."""
    return Reply(ReplyKind.QUESTION, text, ("yes", "no"), ("yes", "no"))


#: The answers "Shall I go round it? (and from now on?)" offers, as the chat numbers them.
ONCE_OR_FROM_NOW_ON = ("yes", "yes, from now on", "no")


def once_or_from_now_on(text: str) -> Reply:
    """A habit offered for one step: yes, yes from now on, or no (the chat offers all
    three; "1", "2" and "3" are read too)."""
    return Reply(ReplyKind.QUESTION, text, ONCE_OR_FROM_NOW_ON, ONCE_OR_FROM_NOW_ON)


def option_word(text: str, options: tuple[str, ...] = ("yes", "no")) -> str:
    """The answer to a question of `options`, as the chat numbers them: for a `yes_no`
    question "1" is yes and "2" is no; any other text as it is."""
    numbered = {str(n): option for n, option in enumerate(options, 1)}
    return numbered.get(normalise(text), text)


@dataclass
class Question(ABC):
    """A question waiting for an answer about `request`, the instruction it came from."""

    kind: ClassVar[QuestionKind]
    yes_or_no: ClassVar[bool] = False  # "1" and "2" read as yes and no

    request: str
    about: str = ""  # the words (or skill) the question is about: "the door"

    @abstractmethod
    def answer(self, text: str, conversation: Conversation,
               context: TurnContext) -> list[Reply]:
        """The replies to the user's `text`; the conversation's next question is left set."""


@dataclass
class WhichOne(Question):
    """"Which door: the bedroom door or the front door?": an option, or a new task."""

    kind = QuestionKind.WHICH
    options: tuple[str, ...] = ()

    def answer(self, text: str, conversation: Conversation,
               context: TurnContext) -> list[Reply]:
        parts = context.parts
        if parts.answering.is_whole_task(text):  # "go to the kitchen", not "the kitchen one"
            return parts.answering.take_as_new_task(text)
        choice = resolve.choose(text, self.options, parts.entities, parts.facts(),
                                parts.phrases)
        if choice is None and parts.answering.is_instruction(text):
            return parts.answering.take_as_new_task(text)
        if choice is None:
            labels = [parts.speaker.the(o) for o in self.options]
            return [Reply(ReplyKind.QUESTION, parts.phrases.say(
                "which_again", choices=join_words(labels, "or")), tuple(labels), self.options)]
        conversation.question = None
        return parts.turns.dispatch(resolve.substitute(self.request, self.about,
                                                    name_of(parts.names, choice)))


@dataclass
class UnknownName(Question):
    """"I don't know 'the mug thing': the red mug or the blue mug?": a thing, "no" (the
    step is left out), or a new task."""

    kind = QuestionKind.UNKNOWN_NAME
    options: tuple[str, ...] = ()

    def answer(self, text: str, conversation: Conversation,
               context: TurnContext) -> list[Reply]:
        parts = context.parts
        phrases = parts.phrases
        if phrases.starts_with_word("no", text) and not resolve.choose(
                text, self.options, parts.entities, parts.facts(), phrases, strict=True):
            conversation.question = None
            rest = resolve.drop_clause(self.request, self.about)
            if not rest:
                return [Reply(ReplyKind.INFO, phrases.say("nothing_left"))]
            return [Reply(ReplyKind.INFO, phrases.say("dropped_step"))] + parts.turns.new_task(rest)
        if phrases.is_word("yes", text) and self.options:
            choice: str | None = self.options[0]
        else:
            choice = resolve.choose(text, self.options, parts.entities, parts.facts(),
                                    phrases)
            if choice is None and parts.answering.is_instruction(text):
                return parts.answering.take_as_new_task(text)
            if choice is None:
                found = mentions(text, parts.entities)
                choice = found[0][2].id if found else None
        if choice is None:
            return parts.asker.ask_unknown_entity(self.request, self.about, self.options)
        conversation.question = None
        return parts.turns.dispatch(resolve.substitute(self.request, self.about,
                                                    name_of(parts.names, choice)))


@dataclass
class ConflictQuestion(Question):
    """"Shall I put the cup down first?" or "Shall I look for the keys?": yes repairs the
    plan, no leaves the step out, a new instruction is done instead."""

    kind = QuestionKind.CONFLICT
    yes_or_no = True
    conflict: Conflict | None = None
    tree: Node | None = None
    answered: set[tuple[str, str]] = field(default_factory=set)

    def answer(self, text: str, conversation: Conversation,
               context: TurnContext) -> list[Reply]:
        parts = context.parts
        conflict, tree = self.conflict, self.tree
        assert conflict is not None and tree is not None
        yes = parts.phrases.starts_with_word("yes", text)
        no = parts.phrases.starts_with_word("no", text)
        if not (yes or no) and parts.answering.is_instruction(text):
            return parts.answering.take_as_new_task(text)
        if not (yes or no):
            return [yes_no(parts.phrases.say("yes_no"))]
        conversation.question = None
        answered = self.answered | {(conflict.kind, conflict.subject)}
        node = get_node(tree, conflict.node_id)
        if no:
            what = parts.speaker.step(node)
            new = prune(tree, conflict.node_id)
            said = [Reply(ReplyKind.INFO, parts.phrases.say("wont_then", what=what))]
            if new is None:
                return said
            return said + parts.turns.plan(new, self.request, answered)
        fill = (parts.disambiguator.fill_step(conflict.subject)
                if conflict.kind is ConflictKind.EMPTY_VESSEL else None)
        if conflict.kind is ConflictKind.HOLDING_OTHER:
            spot = _spot_at(parts, tree, conflict.node_id)
            before = [parts.meanings.putting(conflict.held, spot)]
        elif fill is not None:
            before = [fill]
        else:
            before = [parts.disambiguator.search_plan(
                conflict.subject, parts.planner.rooms_in_order(said_in=self.request))]
        new_tree = apply_op(tree, EditOp("replace", conflict.node_id, sequence(*before, node)))
        return parts.turns.plan(new_tree, self.request, answered)


def _spot_at(parts: Parts, tree: Node, node_id: str) -> str:
    """Where the robot is when the plan reaches `node_id`: after the top steps before it
    ("get the keys and the remote" puts the keys down where it picked them up)."""
    top = node_id.split(".")[1:2]
    if tree.type is NodeType.SEQUENCE and top and top[0].isdigit():
        return parts.disambiguator.after(tree.children[:int(top[0])])[1]
    return parts.disambiguator.put_down_spot()


@dataclass
class OfferToTeach(Question):
    """"I can't dance yet. Shall I learn it?": yes starts a lesson, no leaves that step
    out (the rest of the request is done), a new instruction is done instead; anything
    else ("maybe") asks again."""

    kind = QuestionKind.OFFER_TO_TEACH
    yes_or_no = True

    def answer(self, text: str, conversation: Conversation,
               context: TurnContext) -> list[Reply]:
        parts = context.parts
        if parts.phrases.starts_with_word("yes", text):
            return parts.answering.start_lesson(self.request, self.about)
        if parts.phrases.starts_with_word("no", text):
            conversation.question = None
            said = [Reply(ReplyKind.INFO,
                          parts.phrases.say("wont_then", what=you_form(self.about)))]
            rest = resolve.drop_clause(self.request, self.about)
            return said + parts.turns.new_task(rest) if rest else said
        if parts.answering.is_instruction(text):
            return parts.answering.take_as_new_task(text)
        return [yes_no(parts.phrases.say("yes_no"))]


@dataclass
class LessonUnderWay(Question):
    """A lesson under way, its steps held by `teacher`: the next step, "that's it", or
    yes or no to the read-back. `tree` and `done`: a plan a failed taught skill stopped,
    carried on once the skill is taught anew."""

    kind = QuestionKind.LESSON
    tree: Node | None = None
    done: tuple[str, ...] = ()
    teacher: Teacher = field(kw_only=True, repr=False, compare=False)

    def answer(self, text: str, conversation: Conversation,
               context: TurnContext) -> list[Reply]:
        parts, teacher = context.parts, self.teacher
        if self.asks_yes_no:  # "Is that right?" 1. yes 2. no
            text = option_word(text)
        reply = teacher.answer(text)
        if reply.kind is TeachStep.QUESTION:
            return [yes_no(reply.text) if self.asks_yes_no
                    else Reply(ReplyKind.QUESTION, reply.text)]
        conversation.question = None
        if reply.kind is TeachStep.CANCELLED or reply.run is None:
            return [Reply(ReplyKind.INFO, reply.text)]
        parts.reader.rebuild()
        if self.tree is not None:  # taught anew after it failed
            return [Reply(ReplyKind.CONFIRM, reply.text)] + parts.answering.carry_on(
                self.tree, self.done, reply.run)
        return [Reply(ReplyKind.CONFIRM, reply.text)] + parts.turns.new_task(reply.run)


    @property
    def asks_yes_no(self) -> bool:
        """Whether the lesson waits for a yes or no (the read-back, "sounds like ...")."""
        teacher = self.teacher
        return teacher.active and teacher.lesson.state in (LessonState.CONFIRM,
                                                            LessonState.SIMILAR)


@dataclass
class Relearn(Question):
    """"find failed. Shall I learn find anew?": yes teaches a new version of the skill
    `about`, no leaves it, anything else is the next instruction."""

    kind = QuestionKind.RELEARN
    yes_or_no = True
    tree: Node | None = None
    done: tuple[str, ...] = ()  # the ids of the steps of `tree` that ran before it failed

    def answer(self, text: str, conversation: Conversation,
               context: TurnContext) -> list[Reply]:
        parts = context.parts
        if parts.phrases.starts_with_word("yes", text):
            return parts.answering.start_lesson(self.request, self.request, replace=self.about,
                                                tree=self.tree, done=self.done)
        conversation.question = None
        if parts.phrases.starts_with_word("no", text):
            return [Reply(ReplyKind.INFO, parts.phrases.say("relearn_declined"))]
        return parts.turns.reread(text)


@dataclass
class Respell(Question):
    """"Did you mean 'switch on the tv'?" (`about`): yes does that, no offers to learn
    the words as said (`options[0]`), a new instruction is done instead."""

    kind = QuestionKind.RESPELL
    yes_or_no = True
    options: tuple[str, ...] = ()

    def answer(self, text: str, conversation: Conversation,
               context: TurnContext) -> list[Reply]:
        parts = context.parts
        if parts.phrases.starts_with_word("yes", text):
            return parts.answering.take_as_new_task(self.about)
        if parts.phrases.starts_with_word("no", text):
            return parts.asker.offer_to_learn(self.request, self.options[0])
        if parts.answering.is_instruction(text):
            return parts.answering.take_as_new_task(text)
        return [yes_no(parts.phrases.say("yes_no"))]


@dataclass
class Forget(Question):
    """"Shall I forget how to make coffee?" (`about` is the skill): yes deletes it, no
    keeps it, a new instruction keeps it and is done."""

    kind = QuestionKind.FORGET
    yes_or_no = True

    def answer(self, text: str, conversation: Conversation,
               context: TurnContext) -> list[Reply]:
        parts = context.parts
        phrases = parts.phrases
        skill = parts.taught.said_skill(self.about)
        if phrases.starts_with_word("yes", text):
            conversation.question = None
            try:
                parts.store.remove(self.about)
            except DiagbtError as err:
                from diagbt_tui.memory.store import SkillInUseError

                users = err.users if isinstance(err, SkillInUseError) else ()
                if users:
                    return [Reply(ReplyKind.ERROR, phrases.say(
                        "forget_in_use", skill=skill, users=join_words(
                            [parts.taught.said_skill(u) for u in users])))]
                return [Reply(ReplyKind.ERROR, phrases.say("forget_failed", skill=skill,
                                                           reason=str(err)))]
            parts.reader.rebuild()
            return [Reply(ReplyKind.CONFIRM, phrases.say("forgot", skill=skill))]
        if phrases.starts_with_word("no", text):
            conversation.question = None
            return [Reply(ReplyKind.INFO, phrases.say("forget_kept", skill=skill))]
        if parts.answering.is_instruction(text):  # moved on, as from any yes-or-no question
            return parts.answering.take_as_new_task(text)
        return [yes_no(phrases.say("yes_no"))]


@dataclass
class HabitOffer(Question):
    """"A box is in my way. Shall I go round it? (and from now on?)": the plan failed at
    `step` (a node id of the plan), a call the habit `about` would have guarded. Yes (or
    the habit's offer, "go round it") guards that call and the plan goes on from it, the
    habit left off; "from now on" (or "always") switches the habit on and the plan goes
    on guarded; no leaves the plan failed; a new instruction is done instead; anything
    else asks again.

        session.say("go to the bedroom"); session.run_until_idle()  # the box: asked
        session.say("yes")   # "OK, I'll go round it.": the drive guarded, going on
    """

    kind = QuestionKind.HABIT_OFFER
    step: str = ""

    def answer(self, text: str, conversation: Conversation,
               context: TurnContext) -> list[Reply]:
        parts = context.parts
        phrases = parts.phrases
        said = option_word(text, ONCE_OR_FROM_NOW_ON)
        if phrases.starts_with_word("no", said):
            conversation.question = None
            return [Reply(ReplyKind.INFO, phrases.say("habit_offer_declined"))]
        once = phrases.has_word("just_once", said)
        if phrases.has_word("from_now_on", said) and not once:
            conversation.question = None
            return parts.habit_talk.take_up(self.about, self.step)
        if once or phrases.starts_with_word("yes", said) or self._takes_offer(said, parts):
            conversation.question = None
            return parts.habit_talk.guard_once(self.about, self.step)
        if parts.answering.is_instruction(said) or parts.merger.classify(said) is not None:
            return parts.answering.take_as_new_task(said)
        return [once_or_from_now_on(phrases.say("habit_offer_again"))]

    def _takes_offer(self, said: str, parts: Parts) -> bool:
        """Whether `said` starts with the habit's offer or another way to say it ("go
        round it", "go around it please")."""
        words = normalise(said)
        return any(words == w or words.startswith(w + " ")
                   for w in map(normalise, parts.merger.habits[self.about].offer_words))
