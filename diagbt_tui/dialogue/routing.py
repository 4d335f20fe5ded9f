"""Where the user's words go: two ordered tables of handlers, tried until one answers.

`TURN` routes a whole message; its last entry, a new task, walks `NEW_TASK`. Each
handler's `handle(text, session, context)` returns the replies, or None to pass the
words on; a `Rewrite` instead returns the words the later entries read. The order is
the priority: an earlier entry wins, so "never mind" is never taken as a task and an
answer to the robot's question is never taken as a new request.

    session.say("where is the cup?")   # TURN: ... QuestionToRobot answers it
    session.say("go back")             # NEW_TASK: ... GoBack rewrites it, Understood plans it
"""

from __future__ import annotations

from abc import ABC, abstractmethod
from collections.abc import Mapping, Sequence
from dataclasses import dataclass, field
from typing import TYPE_CHECKING, Any, Protocol

from diagbt_tui.dialogue.gathering import everything_at
from diagbt_tui.dialogue.phrases import capitalised, normalise
from diagbt_tui.dialogue.questions import LessonUnderWay
from diagbt_tui.dialogue.questions_to_robot import ASIDE_TALK
from diagbt_tui.dialogue.reply import Reply, ReplyKind
from diagbt_tui.dialogue.teacher import you_form

if TYPE_CHECKING:
    from diagbt_tui.dialogue.session import Session

#: The longest message read; a longer one is refused with its length.
MAX_TEXT = 2000


@dataclass(frozen=True)
class TurnContext:
    """What one message is read against: the words, stripped, and the world's facts as
    the message arrives."""

    said: str
    facts: Mapping[str, Any]


@dataclass(frozen=True)
class TaskContext:
    """What a new task is planned with: the conflicts already answered for it."""

    answered: set[tuple[str, str]] = field(default_factory=set)


class Handler(Protocol):
    """One entry of `TURN`: the replies to `text`, or None to pass it on."""

    def handle(self, text: str, session: Session, context: TurnContext) -> list[Reply] | None:
        ...


class TaskHandler(Protocol):
    """One entry of `NEW_TASK`: the replies to the request, or None to pass it on."""

    def handle(self, text: str, session: Session, context: TaskContext) -> list[Reply] | None:
        ...


class Rewrite(ABC):
    """An entry of `NEW_TASK` that rewrites the request the later entries read."""

    @abstractmethod
    def rewrite(self, text: str, session: Session) -> str:
        """`text` as the later entries should read it."""


# --- a whole message ------------------------------------------------------------------------
class EmptyWords:
    def handle(self, text: str, session: Session, context: TurnContext) -> list[Reply] | None:
        return [Reply(ReplyKind.ERROR, session.phrases.say("empty"))] if not text else None


class NotePlaces:
    """Never answers: notes where each object lies now, before anything reads it."""

    def handle(self, text: str, session: Session, context: TurnContext) -> list[Reply] | None:
        session._note_places(context.facts)
        return None


class TooLong:
    def handle(self, text: str, session: Session, context: TurnContext) -> list[Reply] | None:
        if len(text) <= MAX_TEXT:
            return None
        return [Reply(ReplyKind.ERROR,
                      session.phrases.say("too_long", count=len(text), limit=MAX_TEXT))]


class NeverMind:
    def handle(self, text: str, session: Session, context: TurnContext) -> list[Reply] | None:
        return session._never_mind() if session.phrases.is_word("nevermind", text) else None


class AnswerToQuestion:
    """While a question waits: "stop" and "undo" escape it, a question to the robot is
    answered aside (unless a lesson takes it as a step), anything else answers it."""

    def handle(self, text: str, session: Session, context: TurnContext) -> list[Reply] | None:
        if session.pending is None:
            return None
        escaped = session._escape(text)
        if escaped is not None:
            return escaped
        aside = None if session._a_step_told(text) else session._answer_question(
            text, context.facts, small_talk=ASIDE_TALK)
        return [Reply(ReplyKind.INFO, aside)] if aside is not None else session._answer(text)


class NoQuestionAsked:
    """"yes", "skip", "that's it" with no question waiting."""

    def handle(self, text: str, session: Session, context: TurnContext) -> list[Reply] | None:
        from diagbt_tui.dialogue.asking_the_user import DIALOGUE_WORDS

        if any(session.phrases.is_word(k, text) for k in DIALOGUE_WORDS):
            return [Reply(ReplyKind.INFO, session.phrases.say("no_question"))]
        return None


class QuestionToRobot:
    def handle(self, text: str, session: Session, context: TurnContext) -> list[Reply] | None:
        answer = session._answer_question(text, context.facts)
        return [Reply(ReplyKind.INFO, answer)] if answer is not None else None


class SkillTalk:
    def handle(self, text: str, session: Session, context: TurnContext) -> list[Reply] | None:
        return session._skill_talk(text)


class LiveEdit:
    def handle(self, text: str, session: Session, context: TurnContext) -> list[Reply] | None:
        match = session.merger.classify(text)
        return session._edit(match) if match is not None else None


class NewTask:
    def handle(self, text: str, session: Session, context: TurnContext) -> list[Reply] | None:
        return session._new_task(text)


TURN: tuple[Handler, ...] = (
    EmptyWords(),  # nothing said: nothing else can read it
    NotePlaces(),  # where things lie now, before any answer reads it
    TooLong(),  # refused before any parsing time is spent
    NeverMind(),  # always escapes: drops the question and the task
    AnswerToQuestion(),  # a waiting question takes the words before anything else
    NoQuestionAsked(),  # "yes" or "skip" with nothing asked is no task to learn
    QuestionToRobot(),  # "where is the cup?" asks, it does not instruct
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

    def handle(self, text: str, session: Session, context: TaskContext) -> list[Reply] | None:
        from diagbt_tui.dialogue.asking_the_user import QUESTION_WORDS

        if set(normalise(text).split()[:1]) & QUESTION_WORDS:
            return [Reply(ReplyKind.ERROR, session.phrases.say("not_understood", text=text))]
        return None


class PutBack:
    def handle(self, text: str, session: Session, context: TaskContext) -> list[Reply] | None:
        return session._put_back(text)


class NothingThere:
    """"tidy everything on the table" with nothing known to lie there."""

    def handle(self, text: str, session: Session, context: TaskContext) -> list[Reply] | None:
        gathered = _gathered(text, session)
        if gathered is None or gathered[1] is None:
            return None
        place = gathered[1]
        return [Reply(ReplyKind.INFO, capitalised(session.phrases.say(
            "nothing_there", where=session.speaker.preposition(place.id),
            place=session.speaker.the(place.id))))]


class Gather(Rewrite):
    """"everything on the table" said as the things known to lie there now."""

    def rewrite(self, text: str, session: Session) -> str:
        gathered = _gathered(text, session)
        return gathered[0] if gathered is not None else text


def _gathered(text: str, session: Session) -> Any:
    return everything_at(normalise(text), sorted(session.phrases.words.get(
        "everything_at", ())), session.entities, session.facts(), session.speaker)


class TeachWhat:
    """"let me teach you how to", and no more."""

    def handle(self, text: str, session: Session, context: TaskContext) -> list[Reply] | None:
        if session.phrases.is_word("teach_intro", text):
            return [Reply(ReplyKind.INFO, session.phrases.say("teach_what"))]
        return None


class LessonRequest:
    """"let me teach you how to make tea": a lesson, unless the robot already can."""

    def handle(self, text: str, session: Session, context: TaskContext) -> list[Reply] | None:
        taught = session._lesson_said(text)
        if taught is None:
            return None
        if session._understand(taught).kind == "tree":
            return [Reply(ReplyKind.INFO,
                          session.phrases.say("teach_known", what=you_form(taught)))]
        return session.start_lesson(LessonUnderWay(taught), taught)


class GoBack(Rewrite):
    def rewrite(self, text: str, session: Session) -> str:
        return session._go_back(text)


class LearnFirst:
    """A request whose step names a skill still to learn ("first learn ...")."""

    def handle(self, text: str, session: Session, context: TaskContext) -> list[Reply] | None:
        lesson = session._learn_first(text)
        return session.start_lesson(LessonUnderWay(text), lesson) if lesson is not None else None


class Understood:
    """What the language layer makes of the request: a plan, a question, or unknown."""

    def handle(self, text: str, session: Session, context: TaskContext) -> list[Reply] | None:
        return session._understood_task(text, context.answered)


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


def walk(table: Sequence[Handler], text: str, session: Session,
         context: TurnContext) -> list[Reply]:
    """The replies of the first entry of `table` that answers `text`."""
    for handler in table:
        replies = handler.handle(text, session, context)
        if replies is not None:
            return replies
    raise AssertionError("the last entry of a routing table always answers")


def walk_task(text: str, session: Session, context: TaskContext) -> list[Reply]:
    """The replies of the first entry of `NEW_TASK` that answers `text` (rewritten by the
    `Rewrite` entries before it)."""
    for entry in NEW_TASK:
        if isinstance(entry, Rewrite):
            text = entry.rewrite(text, session)
            continue
        replies = entry.handle(text, session, context)
        if replies is not None:
            return replies
    raise AssertionError("the last entry of NEW_TASK always answers")
