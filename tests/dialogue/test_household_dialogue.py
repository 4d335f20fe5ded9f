"""The household in conversation: repairs from the primitives' declarations, the state
the disambiguator checks, and honest answers to what no plan can do."""

from __future__ import annotations

import pytest

from diagbt_tui.dialogue.session import Session


def _leaves(session: Session) -> list[str]:
    assert session.tree is not None
    return [f"{leaf.name}({','.join(str(v) for _, v in leaf.args)})"
            for leaf in session.tree.leaves()]


def test_an_empty_kettle_to_boil_is_asked_about_and_filled_first(session: Session) -> None:
    (question,) = session.say("boil the kettle")
    assert question.text == "I see the kettle is empty: shall I fill it first?"
    replies = session.say("yes")
    assert replies[-1].kind == "tree"
    assert _leaves(session)[-2:] == ["fill(kettle)", "boil(kettle)"]
    assert session.run_until_idle() and session.status == "SUCCESS"
    assert session.facts()["temperature"]["kettle"] == "hot"


def test_watering_a_plant_fetches_and_fills_the_watering_jug(session: Session) -> None:
    (reply,) = session.say("water the plant")
    assert reply.kind == "tree"
    assert _leaves(session) == ["go_to(jug)", "pick(jug)", "go_to(sink)", "fill(jug)",
                                "go_to(plant)", "water(plant)"]
    assert session.run_until_idle() and session.facts()["plants"]["plant"] == "watered"


def test_a_chore_on_a_thing_fetches_it_and_goes_to_the_tap(session: Session) -> None:
    session.say("wash the plate")
    assert _leaves(session) == ["go_to(plate)", "pick(plate)", "go_to(sink)", "wash(plate)"]
    session.say("throw away the newspaper")
    assert _leaves(session)[-2:] == ["go_to(bin)", "throw_away(newspaper)"]


@pytest.mark.parametrize("said", ["popcorn is preferred when watching movies",
                                  "I like my tea with milk", "my favourite snack is chips"])
def test_a_statement_is_acknowledged_not_taken_for_a_task(session: Session, said: str) -> None:
    (reply,) = session.say(said)
    assert reply.kind == "info" and "keep that in mind" in reply.text
    assert session.tree is None and session.pending is None


@pytest.mark.parametrize(("said", "thing"), [
    ("move the couch in front of the television", "the couch"),
    ("push the kitchen table against the wall", "the kitchen table"),
    ("bring me the lamp", "the lamp")])
def test_moving_furniture_is_refused_with_the_reason(session: Session, said: str,
                                                     thing: str) -> None:
    (reply,) = session.say(said)
    assert reply.kind == "info" and reply.text.startswith(f"I can't move {thing}: furniture")
    assert session.tree is None


@pytest.mark.parametrize(("said", "word"), [("put the movie into the xbox", "movie"),
                                            ("put the chips in the xbox", "xbox"),
                                            ("put the cd on the shelf", "cd")])
def test_put_with_an_unknown_thing_names_it(session: Session, said: str, word: str) -> None:
    (reply,) = session.say(said)
    assert f"I don't know anything called '{word}'" in reply.text
    assert "put down" not in reply.text


def test_no_plan_puts_a_thing_on_itself(session: Session) -> None:
    session.say("pick up the pot and put it under the faucet")
    assert session.tree is None or not any(
        leaf.name == "place" and leaf.arg("object") == leaf.arg("target")
        for leaf in session.tree.leaves())


def test_a_verb_only_like_two_skills_is_not_guessed(session: Session) -> None:
    """"clean" is 0.799 like is_clean and 0.796 like wash: no reading is clearly above."""
    (reply,) = session.say("clean the plate")
    assert "I don't know how to clean the plate" in reply.text
