"""A lesson's state: the skill being taught, its steps so far, what it waits for.

A lesson (the paper's Algorithm 2) teaches one skill; a step that is itself unknown
starts a nested lesson on top of it, so the lessons under way are a stack
(`Lessons`). Each `Lesson` holds the steps told so far as trees and as said, the
parameters its request named and what it waits for:

    Lesson("find my phone", "find my phone", "find", [Param("object", "object")],
           {"phone": "object"})   # waits for STEPS; its skill will be find({object})

`LessonContext` is what a lesson uses of the session (phrase book, entities, the step
parser, the skill memory); the parts of the teacher share it and the stack.
"""

from __future__ import annotations

from collections.abc import Callable, Sequence
from dataclasses import dataclass, field
from enum import StrEnum

from diagbt_tui.bt.spec import Node
from diagbt_tui.dialogue.phrases import Phrases
from diagbt_tui.dialogue.wording import you_form
from diagbt_tui.language.encoder import Encoder
from diagbt_tui.language.entities import Entity
from diagbt_tui.memory.skill import Param, Skill


class ParseKind(StrEnum):
    """What the language layer made of a step."""

    TREE = "tree"  #: a tree to run
    QUESTION = "question"  #: it needs to ask ("which door?")
    UNKNOWN = "unknown"  #: a task no skill covers: a nested lesson
    ERROR = "error"  #: no step at all


@dataclass(frozen=True)
class Parsed:
    """A step as the language layer read it."""

    kind: str  # a ParseKind
    tree: Node | None = None
    text: str = ""
    said: str = ""  # the step to read back when not the words said ("3" -> "open the ...")


#: Parses one instruction; the second argument is the entity "it" refers to.
ParseFn = Callable[[str, "str | None"], Parsed]


class LessonState(StrEnum):
    """What a lesson waits for."""

    STEPS = "steps"  #: the next step, or "that's it"
    CONFIRM = "confirm"  #: yes or no to the read-back of the steps
    WHICH_STEP = "which_step"  #: which step of the read-back is wrong ("2")
    SIMILAR = "similar"  #: yes or no to "that sounds like <a known skill>"


class TeachStep(StrEnum):
    """Where a lesson is after the user's words."""

    QUESTION = "question"  #: it asks for more (the next step, or "is that right?")
    SAVED = "saved"  #: the skill is saved
    CANCELLED = "cancelled"  #: the lesson was given up


@dataclass
class Lesson:
    """One skill being taught (a stack of them when a step needs its own lesson)."""

    request: str
    clause: str
    name: str
    params: list[Param]
    binding: dict[str, str]  # entity id -> parameter name
    depth: int = 0
    steps: list[Node] = field(default_factory=list)
    texts: list[str] = field(default_factory=list)
    state: LessonState = LessonState.STEPS
    fixing: int | None = None  # "which step is wrong?" "2": the step to say again
    similar_to: str | None = None
    waiting_step: str | None = None  # the parent step a nested lesson is for
    after: list[str] = field(default_factory=list)  # the parent's steps said after that one
    replaces: bool = False  # a new version of the learned skill `name` (the old one failed)
    refused: bool = False  # the last step said was not taken ("skip" leaves just it out)
    it: str | None = None  # the last thing a step named: what "it" is in the next one

    @property
    def what(self) -> str:
        return you_form(self.clause)

    @property
    def used_params(self) -> list[Param]:
        """The parameters the steps use: only these are the saved skill's."""
        used = used_values(self)
        return [p for p in self.params if "{" + p.name + "}" in used]


@dataclass(frozen=True)
class TeachReply:
    """What the teacher says, and what the session should do next."""

    text: str
    kind: TeachStep = TeachStep.QUESTION
    skill: Skill | None = None
    run: str | None = None  # the request to run now that the skill exists
    synonym_of: str | None = None


def taught() -> dict[str, str]:
    """Where a taught skill comes from, when the session says nothing more."""
    return {"source": "taught"}


def no_contrast(text: str) -> str | None:
    """No step is said as a fallback of the one before."""
    return None


@dataclass(frozen=True)
class LessonContext:
    """What a lesson uses of the session: words, world, step parser, skill memory."""

    phrases: Phrases
    entities: list[Entity]
    parse: ParseFn
    skills: Callable[[], Sequence[Skill]]
    encoder: Encoder
    save: Callable[[Skill], Skill]
    add_synonym: Callable[[str, str], Skill]
    max_depth: int = 2
    provenance: Callable[[], dict[str, str]] = taught
    #: "if you don't see it, tell me" -> "tell me": the rest of a step said as a fallback
    contrast: Callable[[str], str | None] = no_contrast

    def taken(self) -> set[str]:
        """The names the skill memory has now."""
        return {s.name for s in self.skills()}

    def reply(self, key: str, **values: object) -> TeachReply:
        """A question back: the phrase book's `key`, filled in."""
        return TeachReply(self.phrases.say(key, **values))


@dataclass
class Lessons:
    """The lessons under way: the skill being taught on top, those it is a step of below."""

    stack: list[Lesson] = field(default_factory=list)

    @property
    def top(self) -> Lesson:
        return self.stack[-1]


def used_values(lesson: Lesson) -> set[str]:
    """Every argument the lesson's steps so far give, as text ("{object}" for a parameter)."""
    return {str(v) for step in lesson.steps for leaf in step.leaves()
            for v in leaf.arg_map.values()}


def it_after(lesson: Lesson, count: int, entities: Sequence[Entity]) -> str | None:
    """What "it" is after the lesson's first `count` steps: the last thing they name
    (a parameter stands for its bound thing); None when they name none."""
    things = {e.id for e in entities if e.kind == "object"}
    bound = {"{" + name + "}": entity for entity, name in lesson.binding.items()}
    it: str | None = None
    for step in lesson.steps[:count]:
        for leaf in step.leaves():
            for value in leaf.arg_map.values():
                value = bound.get(str(value), value)
                if isinstance(value, str) and value in things:
                    it = value
    return it
