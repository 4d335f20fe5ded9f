"""The answers to a lesson's read-back: yes saves, a fix replaces a step, no asks which.

Before saving, the new skill is compared by meaning with the learned ones: a learned
skill with the same tree (as taught) or a description above `SIMILAR` is offered, and
"yes" records the request's words as a synonym of it instead:

    "To find something, I'll: 1. look for it. Is that right?"  "yes"
    # "That sounds like locate, which I already know. Shall I remember 'find' as another
    #  way to say it?"
"""

from __future__ import annotations

import re

import numpy as np

from diagbt_tui.dialogue.abstraction import describe_lesson, skill_text, synonym_phrase
from diagbt_tui.dialogue.disambiguator import unrepaired
from diagbt_tui.dialogue.lesson import Lesson, LessonContext, Lessons, LessonState, TeachReply
from diagbt_tui.dialogue.lesson_edits import LessonEdits
from diagbt_tui.dialogue.phrases import normalise
from diagbt_tui.dialogue.skill_saving import SkillSaver, lesson_tree
from diagbt_tui.dialogue.step_words import step_fix

#: How close by meaning a learned skill's description must be to be offered.
SIMILAR = 0.86
_STEP_NUMBER = re.compile(r"(?:step\s+)?(?:number\s+)?(\d+)")


class ReadBackAnswers:
    """Answers to the read-back of the lesson on top of `lessons`."""

    def __init__(self, context: LessonContext, lessons: Lessons, edits: LessonEdits,
                 saver: SkillSaver) -> None:
        self.context = context
        self.lessons = lessons
        self.edits = edits
        self.saver = saver

    def confirm(self, text: str) -> TeachReply:
        """"Is that right?": "yes" saves, "step 2 is ..." fixes, "no" asks which step."""
        fix = step_fix(text)
        if fix:
            return self.edits.fix_step(fix.number, fix.text, True)
        if self.context.phrases.is_word("yes", text):
            return self._check_novelty()
        if self.context.phrases.starts_with_word("no", text):
            self.lessons.top.state = LessonState.WHICH_STEP
            return self.context.reply("teach_which_step")
        return self.context.reply("yes_no")

    def which_step(self, text: str) -> TeachReply:
        """After "no" at the read-back: "step 2 is ..." fixes that step; "2" asks what
        step 2 should be, and the next answer is that step; "yes" (it was right after all)
        saves, as at the read-back."""
        lesson = self.lessons.top
        fix = step_fix(text)
        if fix:
            return self.edits.fix_step(fix.number, fix.text, True)
        number = _STEP_NUMBER.fullmatch(normalise(text))
        if number and lesson.fixing is None:
            return self._ask_step_again(int(number.group(1)))
        if lesson.fixing is not None:
            at, lesson.fixing = lesson.fixing, None
            return self.edits.fix_step(at, text.strip(), True)
        if self.context.phrases.is_word("yes", text):
            lesson.state = LessonState.CONFIRM
            return self._check_novelty()
        return self.context.reply("teach_which_step")

    def _ask_step_again(self, number: int) -> TeachReply:
        """"2": ask what step 2 should be (the next answer is that step)."""
        lesson = self.lessons.top
        count = len(lesson.steps)
        if not 1 <= number <= count:
            return self.context.reply("teach_no_such_step", number=number, count=count)
        lesson.fixing = number
        return self.context.reply("teach_step_again", number=lesson.fixing)

    def similar(self, text: str) -> TeachReply:
        """"That sounds like <a known skill>": "yes" records the words as a synonym of
        it, "no" saves the lesson as a skill of its own."""
        lesson = self.lessons.top
        other = lesson.similar_to or ""
        if self.context.phrases.is_word("yes", text):
            phrase = synonym_phrase(lesson)
            self.context.add_synonym(other, phrase)
            said = self.context.phrases.say("teach_synonym_saved", phrase=phrase,
                                            other=other.replace("_", " "))
            return self.saver.finish(None, said, synonym_of=other)
        if self.context.phrases.starts_with_word("no", text):
            return self.saver.save()
        return self.context.reply("yes_no")

    def _check_novelty(self) -> TeachReply:
        lesson = self.lessons.top
        if lesson.replaces:  # it is meant to be that skill, better
            return self.saver.save()
        other = self._nearest(lesson)
        if other is not None:
            lesson.state, lesson.similar_to = LessonState.SIMILAR, other
            return self.context.reply("teach_similar", other=other.replace("_", " "),
                                      phrase=synonym_phrase(lesson))
        return self.saver.save()

    def _nearest(self, lesson: Lesson) -> str | None:
        """A learned skill that means the same (same tree, or words above SIMILAR)."""
        tree = lesson_tree(lesson)
        learned = [s for s in self.context.skills() if s.kind == "skill" and s.tree is not None]
        for skill in learned:
            if skill.tree is not None and unrepaired(skill.tree) == tree:  # as taught
                return skill.name
        if not learned:
            return None
        texts = [describe_lesson(lesson)] + [skill_text(s) for s in learned]
        vectors = np.asarray(self.context.encoder.encode(texts))
        scores = vectors[1:] @ vectors[0]
        best = int(np.argmax(scores))
        return learned[best].name if float(scores[best]) >= SIMILAR else None
