"""A learned skill is read from its own words and from none other: every case of
near_misses.yaml, read against the memory the transcript that teaches the skill leaves
(the skills as taught, with the shipped primitives), gives the answer written there, and
a near miss is never a call of the skill nor a question about it."""

from __future__ import annotations

import functools
from pathlib import Path
from typing import Any

import pytest
import yaml

from diagbt_tui.bt.spec import iter_nodes
from diagbt_tui.language.encoder import MiniLMEncoder
from diagbt_tui.language.entities import Entity
from diagbt_tui.language.understand import Context, Understander
from diagbt_tui.memory.skill import Skill
from diagbt_tui.memory.store import SkillStore
from tests.taught import taught_memories, taught_skills

# every transcript is replayed first (tests/taught.py): seconds of CPU
pytestmark = pytest.mark.slow

TABLE = yaml.safe_load((Path(__file__).parent / "near_misses.yaml").read_text(encoding="utf-8"))


def _cases() -> list[Any]:
    return [pytest.param(entry, case, reads_as_it,
                         id=f"{entry['skill']}-{'is' if reads_as_it else 'not'}-{case['say']}")
            for entry in TABLE
            for reads_as_it, key in ((True, "is"), (False, "not"))
            for case in entry[key]]


@functools.cache
def _memory(transcript: str) -> list[Skill]:
    return SkillStore(user_dir=taught_memories()[transcript]).all()


@pytest.mark.parametrize(("entry", "case", "reads_as_it"), _cases())
def test_the_request_is_read_as_the_skill_only_from_its_own_words(
        entry: dict[str, Any], case: dict[str, Any], reads_as_it: bool,
        apartment_entities: list[Entity], encoder: MiniLMEncoder, check_case: Any) -> None:
    skills = _memory(entry["transcript"])
    assert entry["skill"] in {s.name for s in skills if s.is_learned}
    understander = Understander(skills, apartment_entities, encoder)
    ok, why = check_case(case, understander, skills)  # conftest.check_case
    assert ok, why
    if reads_as_it:
        return
    result = understander.understand(case["say"], Context())
    called = {n.name for _, n in iter_nodes(result.tree)} if result.tree is not None else set()
    assert entry["skill"] not in called, result.text
    assert result.problem is None or result.problem.skill != entry["skill"], result.text


def test_every_skill_a_transcript_teaches_has_near_misses() -> None:
    taught = {s.name for skills in taught_skills().values() for s in skills}
    assert taught <= {entry["skill"] for entry in TABLE}
    assert all(entry["is"] and entry["not"] for entry in TABLE)
