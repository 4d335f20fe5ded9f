"""The Understander's contract: JSON shapes, explanations, learned skills, dialogue
context, skill packs without a world, and bad input of every kind."""

from __future__ import annotations

import json

import pytest
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from diagbt_tui.bt.spec import (
    NodeType,
    action,
    fallback,
    iter_nodes,
    parallel,
    sequence,
    subtree,
)
from diagbt_tui.language.encoder import MiniLMEncoder
from diagbt_tui.language.entities import Entity
from diagbt_tui.language.understand import KINDS, Context, Understander
from diagbt_tui.memory.skill import Skill


def _find_skill() -> Skill:
    return Skill.from_dict({
        "name": "find", "kind": "skill", "params": [{"name": "object", "type": "object"}],
        "description": "go to each room and look for something", "synonyms": ["find"],
        "examples": ["find my phone"],
        "tree": {"type": "sequence", "children": [
            {"type": "action", "name": "go_to", "args": {"target": "bedroom"}},
            {"type": "action", "name": "look_for", "args": {"object": "{object}"}}]},
        "provenance": {"source": "taught"},
    })


def test_a_tree_answer_has_the_contract_keys_and_explains_every_node(
        understander: Understander) -> None:
    result = understander.understand("go to the kitchen and get a bowl")
    doc = json.loads(json.dumps(result.to_json()))
    assert doc["kind"] == "tree"
    assert doc["text"] == "I'll go to the kitchen and pick up the bowl."
    assert doc["tree"] == {"type": "sequence", "children": [
        {"type": "action", "name": "go_to", "args": {"target": "kitchen"}},
        {"type": "action", "name": "pick", "args": {"object": "bowl"}}]}
    assert set(doc) == {"kind", "text", "tree", "parse_ms", "explain", "runner_up_margin"}
    by_node = {e["node"]: e for e in doc["explain"]}
    assert set(by_node) == {"0", "0.0", "0.1"}
    assert by_node["0.1"] == {"node": "0.1", "words": "get a bowl",
                              "by": "synonym 'get' of pick", "score": 1.0}


def test_an_ambiguous_reference_is_a_question_not_a_guess(understander: Understander) -> None:
    doc = understander.understand("bring me the mug").to_json()
    assert doc["kind"] == "question"
    assert doc["text"] == "Which mug do you mean: the red mug or the blue mug?"
    assert doc["options"] == ["red_mug", "blue_mug"]
    assert doc["about"] == "the mug"


def test_the_answer_to_a_question_comes_back_as_resolved(understander: Understander) -> None:
    result = understander.understand("bring me the mug", Context(resolved={"the mug": "red_mug"}))
    assert result.tree == action("give", object="red_mug")


def test_an_unknown_thing_is_asked_about(understander: Understander) -> None:
    result = understander.understand("bring me the unicorn")
    assert (result.kind, result.question_type, result.about) == (
        "question", "unknown_entity", "the unicorn")
    assert "unicorn" in result.text


def test_a_step_no_skill_covers_is_unknown_with_its_words(understander: Understander) -> None:
    doc = understander.understand("fly to the moon").to_json()
    assert doc == {"kind": "unknown", "text": "I don't know how to fly to the moon yet.",
                   "clause": "fly to the moon"}


def test_putting_next_to_a_thing_says_where_it_can_put_things(
        understander: Understander) -> None:
    """"put the cup next to the plate" is refused with where things can go ("on or in
    something"), never read as "on the plate"."""
    result = understander.understand("put the cup next to the plate")
    assert (result.kind, result.text) == (
        "error", "I can only put things on or in something, not next to the plate. "
        "Say where, like 'on the counter'.")


def test_it_refers_to_the_dialogue_s_last_object(understander: Understander) -> None:
    result = understander.understand("give it to me", Context(last_object="keys"))
    assert result.tree == action("give", object="keys")
    assert result.last_object == "keys"


def test_a_learned_skill_grounds_with_other_arguments(
        primitives: list[Skill], apartment_entities: list[Entity],
        encoder: MiniLMEncoder) -> None:
    u = Understander([*primitives, _find_skill()], apartment_entities, encoder)
    result = u.understand("find the keys")
    assert result.tree == subtree("find", object="keys")
    # only the learned skill says "find" (look_for searches the current room only)
    assert result.explain[0].by == "synonym 'find' of find"


def test_several_candidates_cost_one_encoder_batch(
        primitives: list[Skill], apartment_entities: list[Entity],
        encoder: MiniLMEncoder) -> None:
    # a learned skill saying a primitive's synonym ("fetch" is also pick's): two readings
    fetch = Skill.from_dict({
        "name": "fetch", "kind": "skill", "params": [{"name": "object", "type": "object"}],
        "description": "go to something and pick it up", "synonyms": ["fetch"],
        "examples": ["fetch the cup"],
        "tree": {"type": "sequence", "children": [
            {"type": "action", "name": "go_to", "args": {"target": "{object}"}},
            {"type": "action", "name": "pick", "args": {"object": "{object}"}}]},
        "provenance": {"source": "taught"},
    })
    u = Understander([*primitives, fetch], apartment_entities, encoder)
    result = u.understand("go to the kitchen, fetch the cup and give it to me")
    assert result.tree == sequence(action("go_to", target="kitchen"),
                                   subtree("fetch", object="cup"), action("give", object="cup"))
    assert len(result.candidates) == 2 and result.runner_up_margin is not None
    assert result.encoder_calls == 1


def test_a_paraphrase_no_synonym_covers_grounds_by_similarity(
        understander: Understander) -> None:
    result = understander.understand("drive over to the couch")
    assert result.tree == action("go_to", target="couch")
    assert result.explain[0].by.startswith("similar to")
    assert 0.62 <= result.explain[0].score <= 1.0


def test_a_domain_pack_without_a_world_uses_the_same_code(encoder: MiniLMEncoder) -> None:
    pack = [Skill.from_dict(d) for d in (
        {"name": "cooking_utensils", "kind": "action", "description": "position the utensils",
         "synonyms": ["position cooking utensils"]},
        {"name": "envs_safety", "kind": "condition", "description": "the environment is safe",
         "synonyms": ["environment is safe"]},
        {"name": "prepare_food", "kind": "action", "description": "prepare the food",
         "patterns": [r"prepar\w* (?:the )?food"]},
    )]
    u = Understander(pack, [], encoder)
    result = u.understand("Create a selector node and add child nodes cooking_utensils and "
                          "envs_safety.")
    assert [n.name for n in result.tree.children] == ["cooking_utensils", "envs_safety"]
    assert result.tree.type is NodeType.FALLBACK
    result = u.understand("if the environment is safe, prepare the food")
    assert [leaf.name for leaf in result.tree.leaves()] == ["envs_safety", "prepare_food"]


def test_a_node_described_inside_another_is_nested(encoder: MiniLMEncoder) -> None:
    pack = [Skill.from_dict({"name": n, "kind": "action"}) for n in ("grab_parts", "assemble",
                                                                      "check_parts", "help_me")]
    u = Understander(pack, [], encoder)
    result = u.understand("Create a sequence node with grab_parts and assemble as child nodes, "
                          "and a selector node with check_parts and help_me as the child nodes.")
    assert result.tree == sequence(action("grab_parts"), action("assemble"),
                                   fallback(action("check_parts"), action("help_me")))
    result = u.understand("Generate a parallel node. Add child nodes grab_parts and help_me.")
    assert result.tree == parallel(action("grab_parts"), action("help_me"))


def test_back_translation_is_plain_english(understander: Understander) -> None:
    result = understander.understand("if the bedroom door is closed, open it and go to the bedroom")
    assert result.text == ("If the bedroom door is not open, I'll open the bedroom door "
                           "and go to the bedroom.")
    assert all(node_id for node_id, _ in iter_nodes(result.tree))



@pytest.mark.parametrize(("text", "said"), [
    ("are the keys on the shoe rack?", "I'll check the keys are on the shoe rack."),
    ("if the keys are on the shoe rack, pick them up",
     "If the keys are on the shoe rack, I'll pick up the keys."),
    ("check whether the wardrobe is shut", "I'll check the wardrobe is not open."),
    ("is the tv on and is the fridge open?", "I'll check the tv is on and the fridge is open."),
])
def test_a_plural_thing_agrees_and_checks_are_said_as_checks(
        understander: Understander, text: str, said: str) -> None:
    assert understander.understand(text).text == said


def test_a_state_before_a_name_is_asked_for_not_read_as_a_name(
        understander: Understander) -> None:
    result = understander.understand("close the open door")
    assert result.kind == "question" and result.about == "the open door"
    assert result.problem is not None and result.problem.states == ("open",)
    result = understander.understand("switch off the switched-on tv")
    assert result.kind == "tree" and result.text == "I'll switch off the tv."


BAD = ["", "   ", "\n\t", "42", "3.14", "😀😀😀", "打开门", "Откройте дверь", "\x00\x07\x1b[2J",
       "{type: sequence, children: []}", "<root><Sequence/></root>", "- - -\n: :",
       "a" * 50_000, "go to the kitchen and " * 3000, "((((((((((", "if if if if then else",
       ", , , and and then then", "it", "the", "create a selector node",
       "Generate a parallel node.", "add a sequence with", "if", "unless, otherwise",
       "repeat 3 times", "keep until"]


@pytest.mark.parametrize("text", BAD, ids=range(len(BAD)))
def test_bad_input_gives_error_or_unknown(text: str, understander: Understander) -> None:
    result = understander.understand(text)
    assert result.kind in ("error", "unknown", "question"), result.text
    assert result.text and len(result.text) < 300
    json.dumps(result.to_json())


def test_too_long_input_says_so(understander: Understander) -> None:
    result = understander.understand("go to the kitchen " * 3000)
    assert result.kind == "error" and "2000 characters" in result.text


@pytest.mark.slow
@settings(max_examples=1000, deadline=None, suppress_health_check=list(HealthCheck),
          database=None, derandomize=True)
@given(st.text(max_size=200))
def test_any_text_gives_an_answer_never_an_exception(text: str) -> None:
    result = _LEXICAL.understand(text)
    assert result.kind in KINDS
    assert isinstance(result.text, str) and result.text
    json.dumps(result.to_json())


@pytest.fixture(autouse=True, scope="module")
def _lexical_understander(primitives: list[Skill], apartment_entities: list[Entity],
                          encoder: MiniLMEncoder) -> None:
    global _LEXICAL
    _LEXICAL = Understander(primitives, apartment_entities, encoder)


_LEXICAL: Understander


PARAPHRASES = {"stroll over to the bathroom": "go_to", "power down the stove": "switch_off",
               "snatch up the towel": "pick", "power up the telly": "switch_on",
               "grab hold of the remote": "pick", "shout hello": "say"}
NOT_SKILLS = ["clean the kitchen", "eat the apple", "paint the bedroom", "cook dinner",
              "break the cup", "fold the towel", "dry the dishes", "fly to the moon"]


@pytest.mark.parametrize("text", list(PARAPHRASES))
def test_a_paraphrase_grounds_to_its_skill(text: str, understander: Understander) -> None:
    result = understander.understand(text)
    assert result.kind == "tree" and result.tree is not None, result.text
    assert result.tree.name == PARAPHRASES[text]


@pytest.mark.parametrize("text", NOT_SKILLS)
def test_a_verb_no_skill_has_is_not_mapped_to_the_nearest(
        text: str, understander: Understander) -> None:
    # without masking the things named, "clean the kitchen" is 0.74 close to go_to
    assert understander.understand(text).kind == "unknown"


def test_answers_resolve_unknown_words_and_pronouns(understander: Understander) -> None:
    assert understander.understand(
        "bring me the unicorn", Context(resolved={"the unicorn": "keys"})).tree == action(
        "give", object="keys")
    assert understander.understand("pick it up", Context(resolved={"it": "book"})).tree == action(
        "pick", object="book")
