"""The list of a lesson's steps and its edits: add, fix, take back, skip, read back.

Steps are added in order as they are told; "step N is ..." replaces one (and reads
again each later step that says "it", which may now be another thing); "undo" takes
the last one back; "skip" leaves out the step just refused, or in a nested lesson the
step that lesson is for. "done" reads the list back:

    "pick up the book", "put it on the shelf", "step 1 is pick up the remote"
    # "Step 1 is now: pick up the remote. Step 2 is now: put the remote on the shelf."
"""

from __future__ import annotations

from diagbt_tui.bt.spec import fallback
from diagbt_tui.dialogue.abstraction import in_words, settle
from diagbt_tui.dialogue.lesson import (
    Lesson,
    LessonContext,
    Lessons,
    LessonState,
    TeachReply,
    TeachStep,
    it_after,
)
from diagbt_tui.dialogue.phrases import numbered
from diagbt_tui.dialogue.step_reader import StepReader
from diagbt_tui.dialogue.step_words import IT
from diagbt_tui.dialogue.wording import you_form


class LessonEdits:
    """Changes the steps of the lesson on top of `lessons`."""

    def __init__(self, context: LessonContext, lessons: Lessons, reader: StepReader) -> None:
        self.context = context
        self.lessons = lessons
        self.reader = reader

    # --- adding ------------------------------------------------------------------------
    def add_steps(self, steps: list[str]) -> TeachReply | None:
        """Add steps in order; stop at the first that needs a question (a nested lesson
        keeps the rest to add once it is learned). "ok" between steps is no step, and a
        list that ends in "done" ("..., then pick it up, done") is read back."""
        steps, finished = self._finished(
            [s for s in steps if not self.context.phrases.is_word("yes", s)])
        for index, step in enumerate(steps):
            depth = len(self.lessons.stack)
            problem = self.add_step(step)
            self.lessons.top.refused = problem is not None and len(self.lessons.stack) == depth
            if problem is not None:
                if len(self.lessons.stack) > depth:
                    self.lessons.top.after = steps[index + 1:] + (["done"] if finished else [])
                return problem
        return self.done() if finished else None

    def _finished(self, steps: list[str]) -> tuple[list[str], bool]:
        """The steps without a "done" they end in, and whether they did."""
        if steps and self.context.phrases.is_word("done", steps[-1]):
            return steps[:-1], True
        if steps and (head := self._without_done(steps[-1])) is not None:
            return [*steps[:-1], head], True
        return steps, False

    def _without_done(self, step: str) -> str | None:
        """"pick it up, done" -> "pick it up"; None if `step` does not end in a done word."""
        said = step.strip().rstrip(".!")
        for sep in (",", " and "):
            head, found, tail = said.rpartition(sep)
            if found and head.strip(" ,") and self.context.phrases.is_word("done", tail):
                return head.strip(" ,")
        return None

    def add_step(self, text: str, at: int | None = None) -> TeachReply | None:
        """Read one step into the lesson (at the end, or in place of step `at`, 0-based);
        a question back if it cannot be used."""
        lesson = self.lessons.top
        otherwise = self.context.contrast(text)
        if otherwise is not None and lesson.steps and at is None:
            return self._add_otherwise(text, otherwise)
        read = self.reader.read(text)
        if read.node is None:
            return read.problem
        text = read.said or text  # "the bedroom one" after "which door?": the step
        if at is None:
            lesson.steps.append(read.node)
            lesson.texts.append(text)
        else:
            lesson.steps[at] = read.node
            lesson.texts[at] = text
        return None

    def _add_otherwise(self, text: str, rest: str) -> TeachReply | None:
        """"if you don't see it, tell me": a fallback round the step before."""
        lesson = self.lessons.top
        read = self.reader.read_otherwise(rest)
        if read.node is None:
            return read.problem
        lesson.steps[-1] = fallback(lesson.steps[-1], read.node)
        lesson.texts[-1] = f"{lesson.texts[-1]}; {text}"
        return None

    # --- fixing ------------------------------------------------------------------------
    def fix_step(self, number: int, text: str, read_back: bool) -> TeachReply:
        """Replace step `number` (1-based) with `text`, read again every later step that
        says "it" (it may now be another thing), and say the changed steps; then read the
        list back or ask for more: "pick up the book", "put it on the shelf", "step 1 is
        pick up the remote" -> step 2 puts the remote on the shelf."""
        lesson = self.lessons.top
        count = len(lesson.steps)
        if not 1 <= number <= count:
            return self.context.reply("teach_no_such_step", number=number, count=count)
        lesson.it = it_after(lesson, number - 1, self.context.entities)
        problem = self.add_step(text, at=number - 1)
        if problem is not None:
            return problem
        changed = [(number, self._with_it(lesson.texts[number - 1], lesson))]
        for index in range(number, count):
            problem = self._read_again(index, changed)
            if problem is not None:
                return problem
        lesson.state = LessonState.CONFIRM if read_back else LessonState.STEPS
        say = self.context.phrases.say
        fixed = " ".join(say("teach_step_now", number=n, step=you_form(t)) for n, t in changed)
        rest = self.read_back() if read_back else say("teach_more")
        return TeachReply(f"{fixed} {rest}")

    def _read_again(self, index: int, changed: list[tuple[int, str]]) -> TeachReply | None:
        """Read step `index` again if it says "it" (adding it to `changed` if its tree is
        now another), else move "it" past it."""
        lesson = self.lessons.top
        said = lesson.texts[index]
        if not IT.search(said.lower()) or ";" in said:
            lesson.it = it_after(lesson, index + 1, self.context.entities)
            return None
        before = lesson.steps[index]
        problem = self.add_step(said, at=index)
        if problem is None and lesson.steps[index] != before:
            changed.append((index + 1, self._with_it(said, lesson)))
        return problem

    def _with_it(self, said: str, lesson: Lesson) -> str:
        """A step's words with "it" named: "put it on the shelf" -> "put the remote on
        the shelf" (when the remote is what "it" is now)."""
        thing = next((e for e in self.context.entities if e.id == lesson.it), None)
        return said if thing is None else IT.sub(f"the {thing.name}", said, count=1)

    # --- taking back -------------------------------------------------------------------
    def take_back(self) -> TeachReply | None:
        """"undo" in a lesson: the last step told is taken back (at the read-back too),
        and a nested lesson with no step yet goes with the step it was for; None when
        there is nothing to take back."""
        lesson = self.lessons.top
        if lesson.steps:
            lesson.steps.pop()
            step = lesson.texts.pop()
        elif lesson.depth > 0:
            self.lessons.stack.pop()
            step = lesson.waiting_step or lesson.clause
        else:
            return None
        top = self.lessons.top
        top.state, top.refused = LessonState.STEPS, False
        top.it = it_after(top, len(top.steps), self.context.entities)
        return self.context.reply("teach_took_back", step=you_form(step))

    def skip(self) -> TeachReply:
        """"skip" leaves out the step just refused; in a nested lesson with none refused
        and no steps yet, it leaves out the step that lesson is for, so the lesson above
        goes on (the way out of a nested lesson the docs promise)."""
        lesson = self.lessons.top
        if lesson.refused or lesson.depth == 0 or lesson.steps:
            lesson.refused = False
            return self.context.reply("teach_more")
        self.lessons.stack.pop()
        problem = self.add_steps(lesson.after)
        if problem is not None:
            return problem
        return self.context.reply("teach_skipped", step=you_form(lesson.clause),
                                  parent=self.lessons.top.what)

    def dont_know(self) -> TeachReply:
        """"I don't know": with no step yet there is nothing to learn (a nested lesson
        leaves out the step it is for, as "skip" does); after some, they are kept."""
        lesson = self.lessons.top
        if lesson.steps:
            return self.context.reply("teach_dont_know")
        if lesson.depth > 0:
            lesson.refused = False
            return self.skip()
        self.lessons.stack.clear()
        return TeachReply(self.context.phrases.say("teach_cancelled"), TeachStep.CANCELLED)

    # --- reading back ------------------------------------------------------------------
    def done(self) -> TeachReply:
        """The list is complete: read it back (or ask for a first step)."""
        lesson = self.lessons.top
        if not lesson.steps:
            return self.context.reply("teach_need_step")
        lesson.state = LessonState.CONFIRM
        return TeachReply(self.read_back())

    def read_back(self) -> str:
        """The steps numbered, under the skill's settled name and parameters."""
        lesson = self.lessons.top
        settle(lesson, self.context.entities, self.context.taken())
        said = [you_form(t) for t in lesson.texts]
        return self.context.phrases.say("teach_readback",
                                        what=in_words(lesson, self.context.entities),
                                        steps=numbered(said))
