"""Reading one step of a lesson into a tree, in the lesson's context.

A step is parsed as an ordinary instruction, with "it" the last thing an earlier step
named; its things become the lesson's parameters and "each room" a for_each over the
rooms the engine runs:

    reader.read("look for it in each room")   # in the lesson of "find my phone"
    # StepRead(for_each(sequence(go_to({room}), look_for({object})), over rooms,
    #          stop_on success))

A step that cannot be used comes back as the question to ask instead; an unknown task
starts a nested lesson for it (pushed on the lessons' stack).
"""

from __future__ import annotations

from dataclasses import dataclass

from diagbt_tui.bt.spec import Node, NodeType, StopOn, for_each, placeholder, sequence
from diagbt_tui.dialogue.abstraction import (
    abstract,
    abstract_node,
    inherit_it,
    keep_chosen,
    new_lesson,
)
from diagbt_tui.dialogue.lesson import (
    LessonContext,
    Lessons,
    Parsed,
    ParseKind,
    TeachReply,
)
from diagbt_tui.dialogue.phrases import normalise
from diagbt_tui.dialogue.step_words import PRONOUN_WORDS, quantifier
from diagbt_tui.memory.semantics import Meanings

#: The quantifier placeholder: one copy of its branch per room, expanded at run time.
#: "each room" in a lesson: a for_each over the world's rooms, the room named {room}.
ROOMS = "rooms"
ROOM_VAR = "room"
_TELL_ME = ("tell me", "let me know", "tell me so")


@dataclass(frozen=True)
class StepRead:
    """A step read: its tree (abstracted), or the question to ask instead."""

    node: Node | None
    problem: TeachReply | None = None
    said: str = ""  # the step to read back when not the words said ("3" -> "open the ...")


class StepReader:
    """Reads the steps of the lesson on top of `lessons`."""

    def __init__(self, context: LessonContext, lessons: Lessons) -> None:
        self.context = context
        self.lessons = lessons

    def read(self, text: str) -> StepRead:
        """The step `text` as a tree over the lesson's parameters, or why it cannot be."""
        lesson = self.lessons.top
        it = lesson.it or next(iter(lesson.binding), None)
        body_text, quantified = quantifier(text)
        parsed = self.context.parse(body_text, it) if body_text else Parsed(ParseKind.TREE)
        said = parsed.said if parsed.said and not quantified else ""
        problem = self._problem(text, body_text, parsed)
        if problem is not None:
            return StepRead(None, problem, said)
        steps = _steps(parsed.tree) if parsed.tree is not None else []
        things = {e.id for e in self.context.entities if e.kind == "object"}
        named = [v for s in steps for leaf in s.leaves() for v in leaf.arg_map.values()
                 if isinstance(v, str) and v in things]
        if named:  # "pick up the pillow", then "put it on the bed": the pillow
            lesson.it = named[-1]
        if quantified:
            steps = [self._each_room(steps)]
        keep_chosen(lesson, named, self.context.entities)
        abstracted = [abstract_node(s, lesson.binding) for s in steps]
        node = abstracted[0] if len(abstracted) == 1 else sequence(*abstracted)
        return StepRead(node, None, said)

    def read_otherwise(self, rest: str) -> StepRead:
        """The step of "if you don't see it, <rest>": "tell me" says it was not found."""
        if normalise(rest) in _TELL_ME:
            says = Meanings.of(self.context.skills()).says(
                self.context.phrases.say("tell_not_found", thing="it"))
            return StepRead(says)
        return self.read(rest)

    def _problem(self, text: str, body_text: str, parsed: Parsed) -> TeachReply | None:
        """The question back for a step that is no tree of this lesson's, else None."""
        reply = self.context.reply
        if parsed.kind == ParseKind.UNKNOWN:
            clause = parsed.text or body_text
            if self._is_own(clause, None):
                return reply("teach_self_step", text=text)
            if self.context.phrases.starts_with_word("yes_no_question", text):
                return reply("teach_step_unclear", text=text)
            return self._nested(text, clause)
        if parsed.kind == ParseKind.QUESTION:
            return reply("teach_step_ambiguous", text=text, question=parsed.text)
        if parsed.kind != ParseKind.TREE:
            return reply("teach_step_unclear", text=text)
        if parsed.tree is not None and self._is_own("", parsed.tree):
            return reply("teach_self_step", text=text)
        return None

    def _each_room(self, steps: list[Node]) -> Node:
        """The steps in each room: "look for it in each room" searches (stops at the room
        where it is found); "say hello in each room" visits every room."""
        means = Meanings.of(self.context.skills())
        searching = any(means.of_step(leaf.name).sees for s in steps for leaf in s.leaves())
        visit = sequence(means.drive_to(placeholder(ROOM_VAR)), *steps)
        stop = StopOn.SUCCESS if searching else StopOn.FAILURE
        return for_each(visit, ROOMS, var=ROOM_VAR, stop_on=stop)

    def _is_own(self, clause: str, tree: Node | None) -> bool:
        """Whether a step is a skill being taught (the lesson's own, or one it is a step
        of): an unknown `clause` with its name ("find it" in the lesson of "find my
        phone"), or a `tree` that calls it (relearning "find": "find it")."""
        entities = self.context.entities
        own = {lesson.name for lesson in self.lessons.stack}
        own |= {abstract(lesson.clause, entities)[0] for lesson in self.lessons.stack}
        if tree is None:
            name = abstract(clause, entities)[0]
            bare = "_".join(w for w in name.split("_") if w not in PRONOUN_WORDS)
            return name in own or bare in own
        return self._calls_any(tree, own)

    def _calls_any(self, tree: Node, own: set[str]) -> bool:
        """Whether `tree` calls a skill named in `own`, itself or through the skills it
        calls."""
        by_name = {s.name: s for s in self.context.skills()}
        calls = [leaf.name for leaf in tree.leaves() if leaf.type is NodeType.SUBTREE]
        seen: set[str] = set()
        while calls:
            name = calls.pop()
            if name in own:
                return True
            skill = by_name.get(name)
            if name in seen or skill is None or skill.tree is None:
                continue
            seen.add(name)
            calls += [leaf.name for leaf in skill.tree.leaves() if leaf.type is NodeType.SUBTREE]
        return False

    def _nested(self, step: str, clause: str) -> TeachReply:
        """A lesson for the unknown step `step` (its task `clause`), on top of this one."""
        lesson = self.lessons.top
        if lesson.depth + 1 > self.context.max_depth:
            return self.context.reply("teach_too_deep")
        child = new_lesson(step, clause, lesson.depth + 1, self.context.entities,
                           self.context.taken())
        child.waiting_step = step
        inherit_it(child, lesson)
        self.lessons.stack.append(child)
        return self.context.reply("teach_nested", what=child.what)


def _steps(node: Node) -> list[Node]:
    return list(node.children) if node.type is NodeType.SEQUENCE else [node]
