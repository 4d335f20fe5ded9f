"""The parts a session is made of, held together so a turn's handlers can reach them.

Each part is a class of its own module, built with what it needs (dialogue/building.py);
`Parts` only holds them. A handler of dialogue/routing.py or a question of
dialogue/questions.py gets them in its context:

    context.parts.robot.answer("where is the cup?", context.facts)
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import TYPE_CHECKING, Any

from diagbt_tui.dialogue.world_access import DialogueWorld, facts_of

if TYPE_CHECKING:
    from diagbt_tui.dialogue.asking_the_user import Asker
    from diagbt_tui.dialogue.disambiguator import Disambiguator
    from diagbt_tui.dialogue.editing import LiveEdits
    from diagbt_tui.dialogue.forgetting import TaughtSkills
    from diagbt_tui.dialogue.habits import Guards, HabitTalk
    from diagbt_tui.dialogue.phrases import Phrases
    from diagbt_tui.dialogue.planning import Planner
    from diagbt_tui.dialogue.putting import PutRequests
    from diagbt_tui.dialogue.questions_to_robot import RobotAnswers
    from diagbt_tui.dialogue.running import PlanRunner
    from diagbt_tui.dialogue.skill_memory import SkillMemory
    from diagbt_tui.dialogue.skill_words import SkillReader
    from diagbt_tui.dialogue.speech import PlanSpeaker
    from diagbt_tui.dialogue.teacher import Teacher
    from diagbt_tui.dialogue.turns import Turns
    from diagbt_tui.dialogue.undoing import Stops
    from diagbt_tui.dialogue.user_answers import UserAnswers
    from diagbt_tui.language.entities import Entity
    from diagbt_tui.language.merger import Merger
    from diagbt_tui.memory.semantics import Meanings


@dataclass(frozen=True)
class Parts:
    """The world, the skill memory, the words, and every part of one session."""

    world: DialogueWorld
    store: SkillMemory
    phrases: Phrases
    merger: Merger
    entities: tuple[Entity, ...]
    names: dict[str, str]  # entity id -> its name ("red_mug" -> "red mug")
    meanings: Meanings
    speaker: PlanSpeaker
    disambiguator: Disambiguator
    teacher: Teacher
    reader: SkillReader  # words against the skill memory
    runner: PlanRunner  # the clock, the running tree, how a task ended
    robot: RobotAnswers  # questions to the robot
    asker: Asker  # the robot's questions to the user
    answering: UserAnswers  # the user's answers to them
    taught: TaughtSkills  # the skills taught, listed and forgotten
    edits: LiveEdits  # edits of the running plan
    stops: Stops  # stop, carry on, undo
    habit_talk: HabitTalk  # habits switched on and off
    guards: Guards  # the habits in force over plans and learned skills
    putting: PutRequests  # put down, put back
    planner: Planner  # a new request planned
    turns: Turns  # the session's routing, for words an answer turns out to be

    def facts(self) -> dict[str, Any]:
        """The world's facts now."""
        return facts_of(self.world)
