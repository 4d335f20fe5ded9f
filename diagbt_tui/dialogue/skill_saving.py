"""Saving a lesson's steps as a skill in the memory, and going on after it.

The lesson on top becomes a `Skill` with the parameters its steps use; once saved, a
nested lesson's step is added to the lesson it was for, and the outermost lesson's
request is run with the new skill:

    "find my phone": steps look_for({object}) -> Skill("find", params=(object,))
    # TeachReply("Thanks, now I know how to find your phone.", SAVED, run="find my phone")

A file of that name that cannot be read is left as it is: the skill is saved under the
next free name. A store that cannot be written keeps the lesson read back, so "yes" once
that is fixed saves it; nothing is lost.
"""

from __future__ import annotations

import dataclasses
import itertools

from diagbt_tui.bt.spec import Node, sequence
from diagbt_tui.dialogue.abstraction import describe_lesson, free_names
from diagbt_tui.dialogue.lesson import (
    Lesson,
    LessonContext,
    Lessons,
    LessonState,
    TeachReply,
    TeachStep,
)
from diagbt_tui.dialogue.lesson_edits import LessonEdits
from diagbt_tui.dialogue.wording import mentions
from diagbt_tui.errors import UnreadableSkillFileError
from diagbt_tui.memory.skill import Skill

#: How many free names a skill whose file cannot be read tries before giving up.
_OTHER_NAMES = 8


def lesson_tree(lesson: Lesson) -> Node:
    """The lesson's steps as one tree: the step itself, or a sequence of them."""
    return lesson.steps[0] if len(lesson.steps) == 1 else sequence(*lesson.steps)


class SkillSaver:
    """Saves the lesson on top of `lessons` and goes on with the one below."""

    def __init__(self, context: LessonContext, lessons: Lessons, edits: LessonEdits) -> None:
        self.context = context
        self.lessons = lessons
        self.edits = edits

    def save(self) -> TeachReply:
        """Save the lesson on top as a skill (its steps read back and confirmed)."""
        lesson = self.lessons.top
        verb = lesson.name.replace("_", " ")
        skill = Skill(
            name=lesson.name,
            kind="skill",
            params=tuple(lesson.used_params),
            description=describe_lesson(lesson),
            synonyms=(verb,),
            examples=(lesson.clause,),
            tree=lesson_tree(lesson),
            provenance=self.context.provenance(),
        )
        try:
            saved = self.context.save(skill)
        except UnreadableSkillFileError as err:  # a broken file of that name: keep the lesson
            return self._save_as_other(skill, str(err))
        except Exception as err:  # noqa: BLE001 - a store error is said, not raised
            return self._save_failed(str(err))
        return self.finish(saved, self.context.phrases.say("teach_saved", what=lesson.what))

    def _save_failed(self, reason: str) -> TeachReply:
        """The memory could not be written (a full disk, a folder that is a file): the
        lesson stays read back, so "yes" once that is fixed saves it; nothing is lost."""
        self.lessons.top.state = LessonState.CONFIRM
        return self.context.reply("teach_save_failed", reason=reason)

    def _save_as_other(self, skill: Skill, reason: str) -> TeachReply:
        """Save a lesson whose name's file cannot be read under the next free name (the
        broken file stays as it is; the words that called it still do: its synonyms)."""
        names = free_names(skill.name, self.context.taken())
        for name in itertools.islice(names, _OTHER_NAMES):
            try:
                saved = self.context.save(dataclasses.replace(skill, name=name))
            except UnreadableSkillFileError:
                continue
            except Exception as err:  # noqa: BLE001 - a store error is said, not raised
                reason = str(err)
                break
            said = self.context.phrases.say("teach_saved_as", what=self.lessons.top.what,
                                            reason=reason, name=name)
            return self.finish(saved, said)
        return self._save_failed(reason)

    def finish(self, skill: Skill | None, said: str, synonym_of: str | None = None) -> TeachReply:
        """The lesson on top is learned (`skill`, or a synonym of `synonym_of`): the run
        of its request, or back to the lesson it is a step of, that step added."""
        done = self.lessons.stack.pop()
        if not self.lessons.stack:
            return TeachReply(said, TeachStep.SAVED, skill, run=self._as_taught(done),
                              synonym_of=synonym_of)
        parent = self.lessons.top
        step = done.waiting_step or done.clause
        problem = self.edits.add_steps([step, *done.after])
        if problem is not None:
            return TeachReply(f"{said} {problem.text}", skill=skill)
        back = self.context.phrases.say("teach_back_in", what=done.what, parent=parent.what)
        return TeachReply(back, skill=skill)

    def _as_taught(self, lesson: Lesson) -> str:
        """The request to run once taught, with a parameter's thing named as the steps
        chose it among those its words fit: "clean the mug" taught with the blue mug runs
        "clean the blue mug". A thing that is no parameter stays as said ("set the
        table")."""
        entities = self.context.entities
        kept = {p.name for p in lesson.used_params}
        text = lesson.request
        for start, end, _ in reversed(mentions(text, entities)):
            words = text[start:end].lower()
            sharing = [e for e in entities if words in e.words()]
            meant = [e for e in sharing if lesson.binding.get(e.id) in kept]
            if len(sharing) > 1 and len(meant) == 1 and words != meant[0].name:
                text = text[:start] + meant[0].name + text[end:]
        return text
