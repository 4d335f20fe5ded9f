"""Building a session's parts: each part gets what it needs, nothing reaches for more.

`Session.create` (dialogue/session.py) is the one way the app, `diagbt replay`,
`diagbt say` and the tests open a session; it calls `build_parts` here:

    parts = build_parts(world, registry, store, encoder, conversation, turns=session)
    parts.robot.answer("what are you doing?", parts.facts())   # "I'm not doing anything."
"""

from __future__ import annotations

from collections.abc import Mapping
from dataclasses import dataclass
from typing import Any

from diagbt_tui.bt.registry import Registry
from diagbt_tui.dialogue.again import Again
from diagbt_tui.dialogue.asking_the_user import Asker
from diagbt_tui.dialogue.conversation import Conversation
from diagbt_tui.dialogue.disambiguator import Disambiguator, last_seen
from diagbt_tui.dialogue.editing import LiveEdits
from diagbt_tui.dialogue.forgetting import TaughtSkills
from diagbt_tui.dialogue.habits import Guards, HabitTalk
from diagbt_tui.dialogue.parts import Parts
from diagbt_tui.dialogue.phrases import Phrases, load_phrases
from diagbt_tui.dialogue.plan_changes import PlanChanges
from diagbt_tui.dialogue.planning import Planner
from diagbt_tui.dialogue.putting import PutRequests
from diagbt_tui.dialogue.questions_to_robot import RobotAnswers
from diagbt_tui.dialogue.reply import Reply, ReplyKind
from diagbt_tui.dialogue.running import PlanRunner
from diagbt_tui.dialogue.skill_memory import SkillMemory
from diagbt_tui.dialogue.skill_words import SkillReader
from diagbt_tui.dialogue.speech import PlanSpeaker
from diagbt_tui.dialogue.teacher import Teacher
from diagbt_tui.dialogue.turns import Turns
from diagbt_tui.dialogue.undoing import Stops
from diagbt_tui.dialogue.user_answers import UserAnswers
from diagbt_tui.dialogue.wording import you_form
from diagbt_tui.dialogue.world_access import (
    DialogueWorld,
    closed_doors_on_way,
    doors_between,
    facts_of,
    members_of,
    near_now,
    room_links,
)
from diagbt_tui.dialogue.world_answers import Answers
from diagbt_tui.language.encoder import Encoder
from diagbt_tui.language.grammar import load_grammar
from diagbt_tui.language.merger import Merger
from diagbt_tui.memory.semantics import Meanings, roles_of


@dataclass(frozen=True)
class Words:
    """The phrase book and the merge rules a session speaks with (loaded once by a
    caller that opens many sessions, as `diagbt say --file` does)."""

    phrases: Phrases
    merger: Merger

    @classmethod
    def load(cls, phrases: Phrases | None = None, merger: Merger | None = None) -> Words:
        return cls(phrases or load_phrases(), merger or Merger.load())


def build_parts(world: DialogueWorld, registry: Registry, store: SkillMemory,
                encoder: Encoder, conversation: Conversation, turns: Turns, words: Words,
                transcript_name: str | None = None) -> Parts:
    """Every part of a session over `world` and `store`, `turns` being its routing."""
    phrases, merger = words.phrases, words.merger
    entities = tuple(world.entities())
    names = {e.id: e.name for e in entities}
    meanings = Meanings.of(store.all(), roles_of(list(entities)))

    def facts() -> dict[str, object]:
        return facts_of(world)

    disambiguator = Disambiguator(
        entities, lambda: list(store.all()), facts,
        lambda target: closed_doors_on_way(world, target),
        near=lambda target: near_now(world, target), links=lambda: room_links(world),
        members=lambda set_name: members_of(world, set_name),
        doors_between=lambda start, target: doors_between(world, start, target))
    guards = Guards(merger, conversation, store, disambiguator)
    into = frozenset(e.id for e in entities if e.kind == "room" or "container" in e.categories)
    speaker = PlanSpeaker(phrases, names, guards.is_guard, lambda name: _example_of(store, name),
                          into, meanings, lambda obj: _last_seen_at(facts(), obj))
    answers = Answers(phrases, speaker, load_grammar().word_set("not_plurals"),
                      links=lambda: room_links(world), meanings=meanings)
    runner = PlanRunner(world, registry, guards.expand, conversation, phrases, speaker,
                        answers, merger, store)
    reader = SkillReader(store, entities, encoder, phrases, merger, disambiguator,
                         conversation, facts, transcript_name)
    teacher = Teacher(phrases, entities, reader.parse_step, reader.skills, encoder,
                      save=reader.save_skill, add_synonym=reader.add_synonym,
                      provenance=reader.provenance, contrast=reader.contrast_rest)
    changes = PlanChanges(conversation, runner, phrases, meanings)
    stops = Stops(conversation, runner, changes, guards, phrases, speaker)
    habit_talk = HabitTalk(merger, phrases, conversation, runner, changes)
    answering = UserAnswers(conversation, reader=reader, runner=runner, teacher=teacher,
                            merger=merger, phrases=phrases, speaker=speaker, turns=turns)
    asker = Asker(conversation, world, entities, reader=reader, answering=answering,
                  disambiguator=disambiguator, encoder=encoder, phrases=phrases,
                  speaker=speaker, meanings=meanings, facts=facts, turns=turns)
    putting = PutRequests(conversation, entities, disambiguator=disambiguator,
                          phrases=phrases, speaker=speaker, meanings=meanings, facts=facts,
                          turns=turns)
    edits = LiveEdits(conversation, world, entities, runner=runner, changes=changes,
                      stops=stops, again=Again(conversation, runner, guards, phrases, turns),
                      habit_talk=habit_talk, guards=guards, reader=reader, asker=asker,
                      turns=turns, merger=merger, phrases=phrases, speaker=speaker,
                      disambiguator=disambiguator, meanings=meanings)
    planner = Planner(conversation, world, entities, reader=reader, asker=asker,
                      putting=putting, disambiguator=disambiguator, guards=guards,
                      runner=runner, answers=answers, phrases=phrases, speaker=speaker,
                      meanings=meanings, facts=facts)
    robot = RobotAnswers(conversation, world, entities, runner=runner, reader=reader,
                         store=store, phrases=phrases, speaker=speaker, answers=answers)
    return Parts(world=world, store=store, phrases=phrases, merger=merger, entities=entities,
                 names=names, meanings=meanings, speaker=speaker, disambiguator=disambiguator,
                 teacher=teacher, reader=reader, runner=runner, robot=robot, asker=asker,
                 answering=answering, taught=TaughtSkills(conversation, store, reader, phrases),
                 edits=edits, stops=stops, habit_talk=habit_talk, guards=guards,
                 putting=putting, planner=planner, turns=turns)


def _example_of(store: SkillMemory, name: str) -> str | None:
    skill = store.get(name)
    return you_form(skill.examples[0]) if skill is not None and skill.examples else None


def _last_seen_at(facts: Mapping[str, Any], obj: str) -> str | None:
    """The place the robot last saw `obj` at (the facts' `last_seen`), None if never."""
    seen = last_seen(facts, obj)
    return seen[0] if seen else None


def startup_report(world: DialogueWorld, store: SkillMemory, phrases: Phrases) -> list[Reply]:
    """What the robot says as the session opens: a place out of its reach, and every
    skill file it could not read (path and line)."""
    problems = list(store.problems)
    unreachable = world.reach_problem()
    out = [Reply(ReplyKind.ERROR, phrases.say("world_problem", details=unreachable))
           ] if unreachable else []
    if not problems:
        return out
    details = "; ".join(str(p) for p in problems)
    return out + [Reply(ReplyKind.ERROR, phrases.say(
        "startup_problems", count=len(problems), details=details))]
