"""Questions to the robot, answered and never run or learned: `RobotAnswers`.

Small talk ("hi", "what can you do"), what it does now ("what are you doing", "are you
charging?"), how the last task ended ("did you do it?", "why did you stop?", "did you
close them?") and what it knows of the home (where a thing is, what it holds or sees):

    robot.answer("where is the cup?", facts)    # "The cup is on the kitchen table."
"""

from __future__ import annotations

from collections.abc import Mapping, Sequence
from typing import Any

from diagbt_tui.bt.snapshot import Status
from diagbt_tui.dialogue.conversation import Conversation
from diagbt_tui.dialogue.phrases import Phrases, join_words, normalise
from diagbt_tui.dialogue.questions import LessonUnderWay
from diagbt_tui.dialogue.running import PlanRunner
from diagbt_tui.dialogue.skill_memory import SkillMemory
from diagbt_tui.dialogue.skill_words import SkillReader
from diagbt_tui.dialogue.speech import PlanSpeaker
from diagbt_tui.dialogue.wording import you_form
from diagbt_tui.dialogue.world_access import DialogueWorld
from diagbt_tui.dialogue.world_answers import Answers
from diagbt_tui.language.entities import Entity

#: Word lists of skills/dialogue.yaml answered with the phrase of the same name
SMALL_TALK = ("abilities", "thanks", "greeting", "wellbeing", "identity", "farewell", "joke")
#: The small talk answered while a question waits ("what can you do" in a lesson is
#: the lesson's own answer, "ok" / "thanks" may answer the question)
ASIDE_TALK = ("greeting", "wellbeing", "identity", "farewell")


class RobotAnswers:
    """Answers to questions about the robot, its last task and the home."""

    def __init__(self, conversation: Conversation, world: DialogueWorld,
                 entities: Sequence[Entity], *, runner: PlanRunner, reader: SkillReader,
                 store: SkillMemory, phrases: Phrases, speaker: PlanSpeaker,
                 answers: Answers) -> None:
        self.conversation = conversation
        self.world = world
        self.entities = list(entities)
        self.runner, self.reader, self.store = runner, reader, store
        self.phrases, self.speaker, self.answers = phrases, speaker, answers

    def _taught(self) -> str:
        """The skills taught to it, said after what it can do: " You taught me to dance
        and find the keys."; "" before any lesson."""
        taught = [you_form(s.examples[0]) if s.examples else s.name.replace("_", " ")
                  for s in self.store.learned()]
        if not taught:
            return ""
        return " " + self.phrases.say("abilities_taught", skills=join_words(taught))

    def a_step_told(self, said: str) -> bool:
        """Words a lesson takes as a step, not a question to answer aside ("tell me what
        you see" is report_seen while teaching "patrol the kitchen")."""
        return (isinstance(self.conversation.question, LessonUnderWay)
                and self.phrases.is_word("see_step", said))

    def answer(self, said: str, facts: Mapping[str, Any],
                         small_talk: Sequence[str] = SMALL_TALK) -> str | None:
        """The answer to small talk or a question about the robot or the home (they are
        never tasks to learn); None for anything else."""
        for kind in small_talk:
            if self.phrases.is_word(kind, said):
                said_back = self.phrases.say(kind,
                                             abilities=join_words(list(self.phrases.abilities)))
                return said_back + self._taught() if kind == "abilities" else said_back
        if self.phrases.is_word("time_question", said):
            minutes, seconds = divmod(int(self.runner.sim_time), 60)
            return self.phrases.say("time_now", clock=f"{minutes:02d}:{seconds:02d}")
        if self.phrases.is_word("doing", said) or self._asks_doing(said):
            return self._doing()
        if self.phrases.is_word("why_question", said):
            return self._why()
        if self.phrases.is_word("done_question", said):
            return self._did_it()
        if self.phrases.is_word("what_done_question", said):
            return self._how_it_ended("what_done", "failed")
        for answer in (self.answers.about_me(said, facts, self._in_sight(facts)),
                       self.answers.where(said, self.entities, facts,
                                          self.conversation.last_object),
                       self.answers.holding(said, facts),
                       self.answers.on_place(said, self.entities, facts),
                       self.answers.devices_on(said, facts),
                       self.answers.open_things(said, facts)):
            if answer is not None:
                return answer
        return self._about_a_past_step(said)

    def _about_a_past_step(self, said: str) -> str | None:
        """"did you close them?" after "close all the doors": a question whose rest is made
        of the last task's steps is answered by how it ended; one about other steps is
        "not in the last task", and with no task yet "nothing yet". None when the rest is
        no task."""
        if not self.phrases.starts_with_word("did_you", said):
            return None
        text = normalise(said)
        start = next(w for w in self.phrases.words.get("did_you", ())
                     if text == w or text.startswith(w + " "))
        understood = self.reader.understand(text[len(start):].strip(" ?"))
        tree = understood.tree if understood.kind == "tree" else None
        asked = {leaf.name for leaf in tree.leaves()} if tree is not None else set()
        a_step = understood.problem.skill if understood.problem is not None else ""
        if self.runner.running is None and (asked or a_step):  # "close them": of nothing yet
            return self.phrases.say("did_nothing_yet")
        if tree is None or not asked or self.runner.running is None:
            return None
        if asked <= {leaf.name for leaf in self.runner.running.spec.leaves()}:
            return self._did_it()
        return self.phrases.say("not_in_last_task", plan=self.speaker.plan(tree))

    def _asks_doing(self, said: str) -> bool:
        """"are you charging?", "are you going to the kitchen?": a question about what the
        robot does now (the phrase book's `doing_asked` and a verb in -ing), not a task."""
        text = normalise(said)
        states = set(self.phrases.words.get("doing_states", ()))
        return any(text.startswith(w + " ") and text[len(w):].split()[0].endswith("ing")
                   and text[len(w):].split()[0] not in states
                   for w in self.phrases.words.get("doing_asked", ()))

    def _doing(self) -> str:
        """"what are you doing?": the plan running, or that there is none."""
        if self.runner.busy and self.runner.running is not None:
            return self.phrases.say("doing", plan=self.speaker.plan(self.runner.running.spec))
        return self.phrases.say("doing_nothing")

    def _why(self) -> str:
        """"why did you stop?": how the last task ended (its failure said again)."""
        return self._how_it_ended("why_done", "failed")

    def _did_it(self) -> str:
        """"did you do it?": yes with the plan, or no with why."""
        return self._how_it_ended("done_yes", "done_no")

    def _how_it_ended(self, succeeded: str, failed: str) -> str:
        """The last task's end in the phrases `succeeded` / `failed`; what runs, if it
        still does, and that it was stopped, if it was."""
        runner = self.runner
        if runner.busy or runner.running is None:
            return self._doing()
        snap = runner.last_snapshot or runner.running.snapshot()
        tree = runner.tree
        answer = None if tree is None else self.answers.yes_or_no(tree, snap)
        if answer is not None:
            return answer
        idle = None if tree is None else self.answers.nothing_to_do(tree, snap)
        if snap.status is Status.SUCCESS and idle is not None:
            return self.phrases.say("condition_unmet", state=idle)
        if snap.status is Status.SUCCESS:
            return self.phrases.say(succeeded, plan=self.speaker.plan(runner.running.spec))
        unmet = None if tree is None else self.answers.unmet_condition(tree, snap)
        if unmet is not None:
            return self.phrases.say("condition_unmet", state=unmet)
        if snap.status is Status.FAILURE:
            return self.phrases.say(failed,
                                    reason=runner.failure_reason(snap, runner.failed_step(snap)))
        return self.phrases.say("why_stopped")

    def _in_sight(self, facts: Mapping[str, Any]) -> list[str]:
        """The things the robot sees now, not counting what it holds."""
        return [e.id for e in self.entities if e.kind == "object"
                and e.id != facts.get("holding") and self.world.is_visible(e.id)]
