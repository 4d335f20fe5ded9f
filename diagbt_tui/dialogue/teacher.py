"""Teaching a new skill by dialogue (the paper's Algorithm 2): the lesson's coordinator.

A lesson starts from an instruction that grounds to no skill ("find my phone"). The
robot asks for the steps; each answer is split into steps and each step parsed as an
ordinary instruction (`step_reader.py`). A step that is itself unknown starts a nested
lesson (up to `max_depth` deep). "done" ends the list (`lesson_edits.py`); the robot
reads the steps back, numbered, and the user confirms or fixes one ("no, step 2 is go
to the bedroom", `readback.py`). Before saving, the new skill is compared by meaning
with the learned ones: a near-duplicate is offered as a synonym instead. The things the
instruction named become parameters (`abstraction.py`: "my phone" -> `{object}`), and
"each room" becomes a for_each over the rooms that the engine runs:

    teacher.start("find my phone", "find my phone")   # "I don't know how to find your
                                                      #  phone yet. What should I do first?"
    teacher.answer("look for it in each room")        # for_each(sequence(go_to({room}),
                                                      #   look_for({object})), over rooms)
    teacher.answer("done"); teacher.answer("yes")     # TeachReply(kind=SAVED, skill=find)

The names the session imports stay importable from here.
"""

from __future__ import annotations

from collections.abc import Callable, Sequence

from diagbt_tui.dialogue.abstraction import (
    NAME_CHARS,
    abstract,
    abstract_node,
    describe_lesson,
    in_words,
    new_lesson,
    settle,
    skill_name,
    skill_text,
)
from diagbt_tui.dialogue.lesson import (
    Lesson,
    LessonContext,
    Lessons,
    LessonState,
    Parsed,
    ParseFn,
    ParseKind,
    TeachReply,
    TeachStep,
    no_contrast,
    taught,
)
from diagbt_tui.dialogue.lesson_edits import LessonEdits
from diagbt_tui.dialogue.phrases import Phrases, join_words
from diagbt_tui.dialogue.readback import SIMILAR, ReadBackAnswers
from diagbt_tui.dialogue.skill_saving import SkillSaver
from diagbt_tui.dialogue.step_reader import ROOM_VAR, ROOMS, StepReader
from diagbt_tui.dialogue.step_words import quantifier, split_steps, step_fix
from diagbt_tui.dialogue.wording import mentions, you_form
from diagbt_tui.language.encoder import Encoder
from diagbt_tui.language.entities import Entity
from diagbt_tui.memory.skill import Skill

__all__ = [
    "NAME_CHARS", "ROOMS", "ROOM_VAR", "SIMILAR", "Lesson", "LessonState", "ParseFn",
    "ParseKind", "Parsed", "TeachReply", "TeachStep", "Teacher", "abstract",
    "abstract_node", "describe_lesson", "in_words", "mentions", "quantifier", "settle",
    "skill_name", "skill_text", "split_steps", "you_form",
]


class Teacher:
    """The lessons under way; routes each answer to the part for what the lesson waits for."""

    def __init__(
        self,
        phrases: Phrases,
        entities: Sequence[Entity],
        parse: ParseFn,
        skills: Callable[[], Sequence[Skill]],
        encoder: Encoder,
        save: Callable[[Skill], Skill],
        add_synonym: Callable[[str, str], Skill],
        max_depth: int = 2,
        provenance: Callable[[], dict[str, str]] | None = None,
        contrast: Callable[[str], str | None] | None = None,
    ) -> None:
        context = LessonContext(phrases, list(entities), parse, skills, encoder, save,
                                add_synonym, max_depth, provenance or taught,
                                contrast or no_contrast)
        self.context = context
        self.lessons = Lessons()
        self.edits = LessonEdits(context, self.lessons, StepReader(context, self.lessons))
        self.saver = SkillSaver(context, self.lessons, self.edits)
        self.readback = ReadBackAnswers(context, self.lessons, self.edits, self.saver)

    @property
    def stack(self) -> list[Lesson]:
        """The lessons under way, the one being taught last."""
        return self.lessons.stack

    @property
    def active(self) -> bool:
        return bool(self.lessons.stack)

    @property
    def lesson(self) -> Lesson:
        return self.lessons.top

    def cancel(self) -> None:
        self.lessons.stack.clear()

    def start(self, request: str, clause: str, replace: str | None = None) -> TeachReply:
        """Begin a lesson for `clause` (the part of `request` no skill covers); with
        `replace`, the lesson is a new version of that learned skill (it failed)."""
        lesson = new_lesson(request, clause, 0, self.context.entities, self.context.taken(),
                            replace)
        self.lessons.stack[:] = [lesson]
        key = "teach_again" if replace else "teach_start"
        return self.context.reply(key, what=lesson.what)

    def answer(self, text: str) -> TeachReply:
        """Move the lesson on with the user's answer."""
        state = self.lessons.top.state
        if state is LessonState.CONFIRM:
            return self.readback.confirm(text)
        if state is LessonState.SIMILAR:
            return self.readback.similar(text)
        if state is LessonState.WHICH_STEP:
            return self.readback.which_step(text)
        return self._steps(text)

    def take_back(self) -> TeachReply | None:
        """"undo" in a lesson: the last step told is taken back (at the read-back too),
        and a nested lesson with no step yet goes with the step it was for; None when
        there is nothing to take back."""
        return self.edits.take_back()

    def _steps(self, text: str) -> TeachReply:
        """An answer while the lesson waits for steps: a word about the list, or steps."""
        lesson, is_word = self.lessons.top, self.context.phrases.is_word
        if not lesson.steps and is_word("no", text):  # "What first?" "No."
            return self.edits.dont_know()
        if is_word("done", text):
            return self.edits.done()
        if is_word("skip", text):
            return self.edits.skip()
        if is_word("dont_know", text):
            return self.edits.dont_know()
        if is_word("abilities", text):  # "what can you do": what steps can be
            abilities = join_words(list(self.context.phrases.abilities))
            return self.context.reply("teach_abilities", abilities=abilities)
        if is_word("yes", text) or is_word("thanks", text):  # no steps to learn
            return self.context.reply("teach_more" if lesson.steps else "teach_need_step")
        fix = step_fix(text)
        if fix:  # "no, step 2 is ..." before the list is read back
            return self.edits.fix_step(fix.number, fix.text, False)
        return (self.edits.add_steps(split_steps(text))
                or self.context.reply("teach_more"))

