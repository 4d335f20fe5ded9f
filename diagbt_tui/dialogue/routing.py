"""Where the user's words go: two ordered tables of handlers, tried until one answers.

`TURN` routes a whole message; its last entry, a new task, walks `NEW_TASK`. Each
handler's `handle(text, conversation, context)` returns the replies, or None to pass the
words on; a `Rewrite` instead returns the words the later entries read. The context is
frozen for the turn: the words, the world's facts as they arrived, and the session's
parts. The order is the priority: an earlier entry wins, so "never mind" is never taken
as a task and an answer to the robot's question is never taken as a new request.

    session.say("where is the cup?")   # TURN: ... QuestionToRobot answers it
    session.say("go back")             # NEW_TASK: ... GoBack rewrites it, Understood plans it
"""

from __future__ import annotations

from abc import ABC, abstractmethod
from collections.abc import Mapping, Sequence
from dataclasses import dataclass, field
from typing import TYPE_CHECKING, Any, Protocol

from diagbt_tui.dialogue.conversation import Conversation
from diagbt_tui.dialogue.gathering import everything_at
from diagbt_tui.dialogue.phrases import capitalised, normalise
from diagbt_tui.dialogue.questions_to_robot import ASIDE_TALK
from diagbt_tui.dialogue.reply import Reply, ReplyKind
from diagbt_tui.dialogue.task_words import DIALOGUE_WORDS, QUESTION_WORDS
from diagbt_tui.dialogue.telling import told
from diagbt_tui.dialogue.wording import you_form

if TYPE_CHECKING:
    from diagbt_tui.dialogue.parts import Parts
    from diagbt_tui.language.entities import Entity

#: The longest message read; a longer one is refused with its length.
MAX_TEXT = 2000


@dataclass(frozen=True)
class TurnContext:
    """What one message is read against: the words, stripped, the world's facts as the
    message arrives, and the parts of the session."""

    said: str
    facts: Mapping[str, Any]
    parts: Parts


@dataclass(frozen=True)
class TaskContext:
    """What a new task is planned with: the parts of the session, and the conflicts
    already answered for it."""

    parts: Parts
    answered: set[tuple[str, str]] = field(default_factory=set)


class Handler(Protocol):
    """One entry of `TURN`: the replies to `text`, or None to pass it on."""

    def handle(self, text: str, conversation: Conversation,
               context: TurnContext) -> list[Reply] | None:
        ...


class TaskHandler(Protocol):
    """One entry of `NEW_TASK`: the replies to the request, or None to pass it on."""

    def handle(self, text: str, conversation: Conversation,
               context: TaskContext) -> list[Reply] | None:
        ...


class Rewrite(ABC):
    """An entry of `NEW_TASK` that rewrites the request the later entries read."""

    @abstractmethod
    def rewrite(self, text: str, context: TaskContext) -> str:
        """`text` as the later entries should read it."""


# --- a whole message ------------------------------------------------------------------------
class EmptyWords:
    def handle(self, text: str, conversation: Conversation,
               context: TurnContext) -> list[Reply] | None:
        return [Reply(ReplyKind.ERROR, context.parts.phrases.say("empty"))] if not text else None


class NotePlaces:
    """Never answers: notes where each object lies now, before anything reads it."""

    def handle(self, text: str, conversation: Conversation,
               context: TurnContext) -> list[Reply] | None:
        context.parts.putting.note_places(context.facts)
        return None


class TooLong:
    def handle(self, text: str, conversation: Conversation,
               context: TurnContext) -> list[Reply] | None:
        if len(text) <= MAX_TEXT:
            return None
        return [Reply(ReplyKind.ERROR,
                      context.parts.phrases.say("too_long", count=len(text), limit=MAX_TEXT))]


class NeverMind:
    def handle(self, text: str, conversation: Conversation,
               context: TurnContext) -> list[Reply] | None:
        parts = context.parts
        return parts.answering.never_mind() if parts.phrases.is_word("nevermind", text) else None


class AnswerToQuestion:
    """While a question waits: "stop" and "undo" escape it, a question to the robot is
    answered aside (unless a lesson takes it as a step), anything else answers it."""

    def handle(self, text: str, conversation: Conversation,
               context: TurnContext) -> list[Reply] | None:
        if conversation.question is None:
            return None
        parts = context.parts
        escaped = parts.answering.escape(text)
        if escaped is not None:
            return escaped
        aside = None if parts.robot.a_step_told(text) else parts.robot.answer(
            text, context.facts, small_talk=ASIDE_TALK)
        if aside is not None:
            return [Reply(ReplyKind.INFO, aside)]
        return parts.answering.answer(text, context)


class NoQuestionAsked:
    """"yes", "skip", "that's it" with no question waiting."""

    def handle(self, text: str, conversation: Conversation,
               context: TurnContext) -> list[Reply] | None:
        phrases = context.parts.phrases
        if any(phrases.is_word(k, text) for k in DIALOGUE_WORDS):
            return [Reply(ReplyKind.INFO, phrases.say("no_question"))]
        return None


class QuestionToRobot:
    def handle(self, text: str, conversation: Conversation,
               context: TurnContext) -> list[Reply] | None:
        answer = context.parts.robot.answer(text, context.facts)
        return [Reply(ReplyKind.INFO, answer)] if answer is not None else None


class Statement:
    """"popcorn is preferred when watching movies": acknowledged, never taken for a task."""

    def handle(self, text: str, conversation: Conversation,
               context: TurnContext) -> list[Reply] | None:
        told_back = told(text, context.parts.phrases, list(context.parts.entities))
        return [Reply(ReplyKind.INFO, told_back)] if told_back is not None else None


class SkillTalk:
    def handle(self, text: str, conversation: Conversation,
               context: TurnContext) -> list[Reply] | None:
        return context.parts.taught.reply(text)


class LiveEdit:
    def handle(self, text: str, conversation: Conversation,
               context: TurnContext) -> list[Reply] | None:
        match = context.parts.merger.classify(text)
        return context.parts.edits.edit(match) if match is not None else None


class NewTask:
    def handle(self, text: str, conversation: Conversation,
               context: TurnContext) -> list[Reply] | None:
        return context.parts.turns.new_task(text)


TURN: tuple[Handler, ...] = (
    EmptyWords(),  # nothing said: nothing else can read it
    NotePlaces(),  # where things lie now, before any answer reads it
    TooLong(),  # refused before any parsing time is spent
    NeverMind(),  # always escapes: drops the question and the task
    AnswerToQuestion(),  # a waiting question takes the words before anything else
    NoQuestionAsked(),  # "yes" or "skip" with nothing asked is no task to learn
    QuestionToRobot(),  # "where is the cup?" asks, it does not instruct
    Statement(),  # "popcorn is preferred ...": a statement, not a task to learn
    SkillTalk(),  # "what have you learned?", "forget how to dance"
    LiveEdit(),  # the merge rules: an edit of the running plan ("then ...", "instead ...")
    NewTask(),  # anything else is a request: NEW_TASK below
)

#: The entries tried for the words a question's answer turned out to be (a new request).
EDIT_OR_TASK: tuple[Handler, ...] = TURN[TURN.index(next(
    h for h in TURN if isinstance(h, LiveEdit))):]


# --- a new task -----------------------------------------------------------------------------
class QuestionWords:
    """"what about the cup": starts like a question no answer covered."""

    def handle(self, text: str, conversation: Conversation,
               context: TaskContext) -> list[Reply] | None:
        if set(normalise(text).split()[:1]) & QUESTION_WORDS:
            return [Reply(ReplyKind.ERROR,
                          context.parts.phrases.say("not_understood", text=text))]
        return None


class PutBack:
    def handle(self, text: str, conversation: Conversation,
               context: TaskContext) -> list[Reply] | None:
        return context.parts.putting.put_back(text)


class NothingThere:
    """"tidy everything on the table" with nothing known to lie there."""

    def handle(self, text: str, conversation: Conversation,
               context: TaskContext) -> list[Reply] | None:
        gathered = _gathered(text, context.parts)
        if gathered is None or gathered[1] is None:
            return None
        place, speaker = gathered[1], context.parts.speaker
        return [Reply(ReplyKind.INFO, capitalised(context.parts.phrases.say(
            "nothing_there", where=speaker.preposition(place.id),
            place=speaker.the(place.id))))]


class Gather(Rewrite):
    """"everything on the table" said as the things known to lie there now."""

    def rewrite(self, text: str, context: TaskContext) -> str:
        gathered = _gathered(text, context.parts)
        return gathered[0] if gathered is not None else text


def _gathered(text: str, parts: Parts) -> tuple[str, Entity | None] | None:
    return everything_at(normalise(text), sorted(parts.phrases.words.get(
        "everything_at", ())), list(parts.entities), parts.facts(), parts.speaker)


class TeachWhat:
    """"let me teach you how to", and no more."""

    def handle(self, text: str, conversation: Conversation,
               context: TaskContext) -> list[Reply] | None:
        phrases = context.parts.phrases
        if phrases.is_word("teach_intro", text):
            return [Reply(ReplyKind.INFO, phrases.say("teach_what"))]
        return None


class LessonRequest:
    """"let me teach you how to make tea": a lesson, unless the robot already can."""

    def handle(self, text: str, conversation: Conversation,
               context: TaskContext) -> list[Reply] | None:
        parts = context.parts
        taught = parts.reader.lesson_said(text)
        if taught is None:
            return None
        if parts.reader.understand(taught).kind == "tree":
            return [Reply(ReplyKind.INFO,
                          parts.phrases.say("teach_known", what=you_form(taught)))]
        return parts.answering.start_lesson(taught, taught)


class GoBack(Rewrite):
    def rewrite(self, text: str, context: TaskContext) -> str:
        return context.parts.planner.go_back(text)


class LearnFirst:
    """A request whose step names a skill still to learn ("first learn ...")."""

    def handle(self, text: str, conversation: Conversation,
               context: TaskContext) -> list[Reply] | None:
        lesson = context.parts.reader.learn_first(text)
        if lesson is None:
            return None
        return context.parts.answering.start_lesson(text, lesson)


class Understood:
    """What the language layer makes of the request: a plan, a question, or unknown."""

    def handle(self, text: str, conversation: Conversation,
               context: TaskContext) -> list[Reply] | None:
        return context.parts.planner.understood_task(text, context.answered)


NEW_TASK: tuple[TaskHandler | Rewrite, ...] = (
    QuestionWords(),  # a question no answer covered is not a task to learn
    PutBack(),  # "put it back": where it was is known, no parse needed
    NothingThere(),  # "everything on the table" with nothing there is said, not asked
    Gather(),  # ... and otherwise read as the things there now
    TeachWhat(),  # "let me teach you how to" alone asks what
    LessonRequest(),  # "let me teach you how to make tea"
    GoBack(),  # "go back" as a drive to the room the robot came from
    LearnFirst(),  # a step that needs a lesson first
    Understood(),  # the parse: plan it, ask about it, or offer to learn it
)


def walk(table: Sequence[Handler], text: str, conversation: Conversation,
         context: TurnContext) -> list[Reply]:
    """The replies of the first entry of `table` that answers `text`."""
    for handler in table:
        replies = handler.handle(text, conversation, context)
        if replies is not None:
            return replies
    raise AssertionError("the last entry of a routing table always answers")


def walk_task(text: str, conversation: Conversation, context: TaskContext) -> list[Reply]:
    """The replies of the first entry of `NEW_TASK` that answers `text` (rewritten by the
    `Rewrite` entries before it)."""
    for entry in NEW_TASK:
        if isinstance(entry, Rewrite):
            text = entry.rewrite(text, context)
            continue
        replies = entry.handle(text, conversation, context)
        if replies is not None:
            return replies
    raise AssertionError("the last entry of NEW_TASK always answers")
