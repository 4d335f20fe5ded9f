"""The user's answer to the question the robot asked (the session's half for it).

`_answer` hands the words to the question waiting (dialogue/questions.py). Any answer
may instead be a new instruction ("go to the kitchen"): the question is dropped and that
is done; `is_instruction` and `is_whole_task` tell which.
"""

from __future__ import annotations

from collections.abc import Mapping, Sequence
from typing import TYPE_CHECKING, Any

from diagbt_tui.bt.spec import Node
from diagbt_tui.dialogue.asking_the_user import NOT_A_VERB
from diagbt_tui.dialogue.disambiguator import Disambiguator
from diagbt_tui.dialogue.editing import left_to_do
from diagbt_tui.dialogue.phrases import Phrases, normalise
from diagbt_tui.dialogue.questions import LessonUnderWay, Question, option_word
from diagbt_tui.dialogue.reply import Reply, ReplyKind
from diagbt_tui.dialogue.speech import PlanSpeaker
from diagbt_tui.dialogue.teacher import Teacher
from diagbt_tui.language.entities import Entity


class UserAnswers:
    """Answers to the robot's questions; `Session` provides the state and the helpers
    declared here (declared for the type checker only, so no stand-in shadows the real one)."""

    disambiguator: Disambiguator
    entities: list[Entity]
    pending: Question | None
    phrases: Phrases
    speaker: PlanSpeaker
    teacher: Teacher

    if TYPE_CHECKING:
        def facts(self) -> dict[str, Any]:
            raise NotImplementedError

        def _say(self, text: str) -> list[Reply]:
            raise NotImplementedError

        def _dispatch(self, said: str) -> list[Reply]:
            raise NotImplementedError

        def _new_task(self, text: str,
                      answered: set[tuple[str, str]] | None = None) -> list[Reply]:
            raise NotImplementedError

        def _plan(self, tree: Node, request: str,
                  answered: set[tuple[str, str]]) -> list[Reply]:
            raise NotImplementedError

        def _start(self, tree: Node, done: Sequence[str] = ()) -> Reply | None:
            raise NotImplementedError

        def _name_of(self, entity_id: str) -> str:
            raise NotImplementedError

        def _understand(self, text: str, resolved: Mapping[str, str] | None = None,
                        context: Any = None) -> Any:
            raise NotImplementedError

        def _build_understander(self) -> None:
            raise NotImplementedError

        def _verbs(self) -> set[str]:
            raise NotImplementedError

        def _offer_to_learn(self, request: str, clause: str) -> list[Reply]:
            raise NotImplementedError

        def _ask_unknown_entity(self, request: str, about: str, options: Sequence[str],
                                arg_type: str = "") -> list[Reply]:
            raise NotImplementedError

        def _rooms_in_order(self, said_in: str = "") -> list[str]:
            raise NotImplementedError

    def is_instruction(self, text: str) -> bool:
        """Whether an answer is rather a new instruction (it reads as a whole tree)."""
        words = normalise(text).split()
        if not words or words[0] in NOT_A_VERB:
            return False
        if len(words) < 3:  # "charge", "say hello": only if it starts with a skill's verb
            return words[0] in self._verbs() and self._understand(text).kind == "tree"
        return bool(self._understand(text).kind in ("tree", "question", "unknown"))

    def is_whole_task(self, text: str) -> bool:
        """An answer that starts with a verb and is understood on its own as a task: the
        user moved on ("pick the red one" still answers: alone it asks which one)."""
        words = normalise(text).split()
        return (len(words) >= 3 and words[0] in self._verbs()
                and self._understand(text).kind == "tree")

    def take_as_new_task(self, text: str) -> list[Reply]:
        """Not an answer but a new instruction: drop the question and do that instead."""
        self.pending = None
        return self._dispatch(text)

    def _answer(self, text: str) -> list[Reply]:
        """The user's words to the question waiting (a yes-or-no one reads "1" and "2")."""
        question = self.pending
        assert question is not None
        if question.yes_or_no:
            text = option_word(text)
        return question.answer(text, self)  # type: ignore[arg-type]

    def start_lesson(self, lesson: LessonUnderWay, clause: str,
                     replace: str | None = None) -> list[Reply]:
        """Ask for the first step of `lesson` (how to `clause`; `replace`: the learned
        skill it is a new version of)."""
        self.pending = lesson
        return [Reply(ReplyKind.QUESTION,
                      self.teacher.start(lesson.request, clause, replace=replace).text)]

    def carry_on(self, tree: Node, done: tuple[str, ...], request: str) -> list[Reply]:
        """Run the plan a relearned skill failed in again, from that skill's step (the
        steps before it stay done; the skill is expanded anew, so its new version runs);
        if that plan no longer loads, the relearned `request` alone."""
        if self._start(tree, done) is not None:
            return self._new_task(request)
        rest = left_to_do(tree, done)
        return [Reply(ReplyKind.TREE, self.phrases.say("will_do", plan=self.speaker.plan(rest)),
                      tree=tree)]

