"""The user's answer to the question the robot asked: `UserAnswers`.

`answer` hands the words to the question waiting (dialogue/questions.py). Any answer may
instead be a new instruction ("go to the kitchen"): the question is dropped and that is
done; `is_instruction` and `is_whole_task` tell which:

    answering.is_instruction("the bedroom one")     # False: it answers "which door?"
    answering.is_instruction("go to the kitchen")   # True: a request of its own
"""

from __future__ import annotations

from typing import TYPE_CHECKING

from diagbt_tui.bt.spec import Node
from diagbt_tui.dialogue.conversation import Conversation
from diagbt_tui.dialogue.phrases import Phrases, normalise
from diagbt_tui.dialogue.plan_steps import left_to_do
from diagbt_tui.dialogue.questions import LessonUnderWay, option_word
from diagbt_tui.dialogue.reply import Reply, ReplyKind
from diagbt_tui.dialogue.running import PlanRunner
from diagbt_tui.dialogue.skill_words import SkillReader
from diagbt_tui.dialogue.speech import PlanSpeaker
from diagbt_tui.dialogue.task_words import NOT_A_VERB
from diagbt_tui.dialogue.teacher import Teacher
from diagbt_tui.dialogue.turns import Turns
from diagbt_tui.language.merger import Merger

if TYPE_CHECKING:
    from diagbt_tui.dialogue.routing import TurnContext


class UserAnswers:
    """Reads the user's words as the answer to the question of `conversation`."""

    def __init__(self, conversation: Conversation, *, reader: SkillReader, runner: PlanRunner,
                 teacher: Teacher, merger: Merger, phrases: Phrases, speaker: PlanSpeaker,
                 turns: Turns) -> None:
        self.conversation = conversation
        self.reader, self.runner, self.teacher = reader, runner, teacher
        self.merger, self.phrases, self.speaker, self.turns = merger, phrases, speaker, turns

    def is_instruction(self, text: str) -> bool:
        """Whether an answer is rather a new instruction (it reads as a whole tree)."""
        words = normalise(text).split()
        if not words or words[0] in NOT_A_VERB:
            return False
        if len(words) < 3:  # "charge", "say hello": only if it starts with a skill's verb
            return words[0] in self.reader.verbs() and self.reader.understand(text).kind == "tree"
        return bool(self.reader.understand(text).kind in ("tree", "question", "unknown"))

    def is_whole_task(self, text: str) -> bool:
        """An answer that starts with a verb and is understood on its own as a task: the
        user moved on ("pick the red one" still answers: alone it asks which one)."""
        words = normalise(text).split()
        return (len(words) >= 3 and words[0] in self.reader.verbs()
                and self.reader.understand(text).kind == "tree")

    def take_as_new_task(self, text: str) -> list[Reply]:
        """Not an answer but a new instruction: drop the question and do that instead."""
        self.conversation.question = None
        return self.turns.dispatch(text)

    def answer(self, text: str, context: TurnContext) -> list[Reply]:
        """The user's words to the question waiting (a yes-or-no one reads "1" and "2")."""
        question = self.conversation.question
        assert question is not None
        if question.yes_or_no:
            text = option_word(text)
        return question.answer(text, self.conversation, context)

    def start_lesson(self, request: str, clause: str, replace: str | None = None,
                     tree: Node | None = None, done: tuple[str, ...] = ()) -> list[Reply]:
        """Ask for the first step of a lesson for `request` (how to `clause`; `replace`:
        the learned skill it is a new version of; `tree` and `done`: the plan that skill
        failed in, carried on once it is taught)."""
        self.conversation.question = LessonUnderWay(request, tree=tree, done=done,
                                                    teacher=self.teacher)
        return [Reply(ReplyKind.QUESTION,
                      self.teacher.start(request, clause, replace=replace).text)]

    def carry_on(self, tree: Node, done: tuple[str, ...], request: str) -> list[Reply]:
        """Run the plan a relearned skill failed in again, from that skill's step (the
        steps before it stay done; the skill is expanded anew, so its new version runs);
        if that plan no longer loads, the relearned `request` alone."""
        if self.runner.start(tree, done) is not None:
            return self.turns.new_task(request)
        rest = left_to_do(tree, done)
        return [Reply(ReplyKind.TREE, self.phrases.say("will_do", plan=self.speaker.plan(rest)),
                      tree=tree)]

    def escape(self, said: str) -> list[Reply] | None:
        """"stop" or "undo" while a question waits: drop the question (stop also halts)."""
        match = self.merger.classify(said)
        if match is None or match.kind not in ("cancel", "undo"):
            return None
        if match.kind == "cancel":
            return self.never_mind()
        return self.undo_answer()

    def undo_answer(self) -> list[Reply]:
        """"undo" while a question waits: in a lesson the last step told is taken back;
        otherwise (or with no step yet) the question is dropped."""
        lesson = self.conversation.question
        if isinstance(lesson, LessonUnderWay) and lesson.teacher.active:
            took = lesson.teacher.take_back()
            if took is not None:
                return [Reply(ReplyKind.QUESTION, took.text)]
        self.drop_question()
        return [Reply(ReplyKind.INFO, self.phrases.say("question_dropped"))]

    def never_mind(self) -> list[Reply]:
        """"never mind": the question dropped and the task halted, whichever there is."""
        runner = self.runner
        had = self.conversation.question is not None or runner.busy
        self.drop_question()
        if runner.busy and runner.running is not None:
            runner.running.halt()
            runner.reported = True
        return [Reply(ReplyKind.INFO,
                      self.phrases.say("nevermind" if had else "nothing_to_cancel"))]

    def drop_question(self) -> None:
        """No question waits any more (a lesson under way is given up)."""
        self.conversation.question = None
        self.teacher.cancel()
