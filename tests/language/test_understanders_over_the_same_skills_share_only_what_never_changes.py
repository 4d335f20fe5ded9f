"""Understanders built one after another over the same skills share one index of them
(skill_index.py), and nothing that changes: a changed skill list gets an index of its
own, and a pattern switched off in one grounder is still searched by the next."""

from __future__ import annotations

from diagbt_tui.bt.spec import iter_nodes
from diagbt_tui.language.encoder import MiniLMEncoder
from diagbt_tui.language.entities import Entity
from diagbt_tui.language.grammar import load_grammar
from diagbt_tui.language.grounding import EMBEDDED_PER_SKILL
from diagbt_tui.language.skill_index import SkillIndex
from diagbt_tui.language.understand import Understander
from diagbt_tui.memory.skill import Skill

WAVE = Skill(name="wave_hello", kind="action", description="wave a hand at someone",
             synonyms=("wave hello",), patterns=(r"^greet (?:them|everyone) by hand$",))


def _leaves(understanding: object) -> list[str]:
    tree = getattr(understanding, "tree", None)
    return [] if tree is None else [n.name for _, n in iter_nodes(tree) if n.is_leaf]


def test_the_same_skills_give_the_same_index_and_another_list_its_own(
        primitives: list[Skill]) -> None:
    grammar = load_grammar()
    index = SkillIndex.shared(primitives, grammar, EMBEDDED_PER_SKILL)
    assert SkillIndex.shared(list(primitives), grammar, EMBEDDED_PER_SKILL) is index
    taught = SkillIndex.shared([*primitives, WAVE], grammar, EMBEDDED_PER_SKILL)
    assert taught is not index
    assert "wave" in taught.by_first and "wave" not in index.by_first


def test_a_skill_added_to_the_list_is_understood_by_the_next_understander(
        primitives: list[Skill], apartment_entities: list[Entity],
        encoder: MiniLMEncoder) -> None:
    before = Understander(primitives, apartment_entities, encoder)
    assert "wave_hello" not in _leaves(before.understand("wave hello"))
    after = Understander([*primitives, WAVE], apartment_entities, encoder)
    assert _leaves(after.understand("wave hello")) == ["wave_hello"]
    again = Understander(primitives, apartment_entities, encoder)
    assert "wave_hello" not in _leaves(again.understand("wave hello"))


def test_a_pattern_switched_off_for_one_grounder_is_searched_by_the_next(
        primitives: list[Skill]) -> None:
    index = SkillIndex.shared([*primitives, WAVE], load_grammar(), EMBEDDED_PER_SKILL)
    (first,) = [p for s, p in index.fresh_patterns() if s is WAVE]
    first.off = True  # what a search that timed out does to its pattern
    assert first.search("greet everyone by hand") is None
    (second,) = [p for s, p in index.fresh_patterns() if s is WAVE]
    assert second.search("greet everyone by hand") is not None
