"""Tasks starting with a known verb, "go back", "it" after a dropped question: one test each."""

from __future__ import annotations

import pytest

from diagbt_tui.dialogue.session import Session


@pytest.mark.parametrize(("said", "offer"), [
    ("get ready for bed", "I don't know how to get ready for bed yet."),
    ("set the table", "I don't know how to set the table yet."),
    ("get some air", "I can't get some air."),
    ("get dressed", "I can't get dressed."),
    ("go to the kitchen and take a nap", "I can't take a nap."),
])
def test_a_task_that_starts_with_a_known_verb_is_offered_to_be_learned(
        session: Session, said: str, offer: str) -> None:
    """A task that starts with a known verb but is no step of it is offered to be learned:
    "set the table" gets "I don't know how to set the table yet."."""
    replies = session.say(said)
    assert [r.kind for r in replies] == ["question"], replies
    assert replies[0].text.startswith(offer), replies
    assert session.pending is not None and session.pending.kind in ("teach", "offer_teach")


@pytest.mark.parametrize(("said", "reply"), [
    ("get the cup", "I'll pick up the cup."),
    ("switch on the bed", "I can't switch on the bed: that needs a device."),
    ("get the bed", "I can't get the bed: that needs an object."),
    ("get the unicorn", "I don't know anything called 'unicorn'."),
])
def test_a_step_read_as_a_whole_is_still_done_or_asked_about(session: Session, said: str,
                                                             reply: str) -> None:
    replies = session.say(said)
    assert replies and replies[-1].text.startswith(reply), replies


def test_go_back_after_a_drive_is_to_the_room_the_robot_came_from(session: Session) -> None:
    """"go back" after "go to the kitchen" drives to the room the robot came from."""
    start = session.facts()["robot_room"]
    session.say("go to the kitchen")
    assert session.run_until_idle() and session.facts()["robot_room"] == "kitchen"
    replies = session.say("go back")
    assert [r.kind for r in replies] == ["tree"], replies
    assert session.tree is not None
    assert [leaf.arg_map.get("target") for leaf in session.tree.leaves()
            if leaf.name == "go_to"][-1:] == [start]
    assert session.run_until_idle() and session.facts()["robot_room"] == start


def test_go_back_with_no_drive_before_is_still_to_the_user(session: Session) -> None:
    replies = session.say("go back")
    assert [(r.kind, r.text) for r in replies] == [("tree", "I'll go to you.")]


def dropped_search(session: Session) -> None:
    (asked,) = session.say("bring me the phone")
    assert asked.text == "I don't know where the phone is. Shall I look for it?"
    session.say("no")


def test_it_after_a_dropped_search_question_is_the_thing_asked_about(session: Session) -> None:
    """"ok, look for it" after "no" to "Shall I look for it?" looks for the phone."""
    dropped_search(session)
    replies = session.say("ok, look for it")
    assert [r.kind for r in replies] == ["tree"], replies
    assert session.tree is not None
    assert [(leaf.name, dict(leaf.arg_map)) for leaf in session.tree.leaves()][-1:] == [
        ("look_for", {"object": "phone"})]


def test_where_is_it_after_a_dropped_question_is_about_that_thing(session: Session) -> None:
    dropped_search(session)
    assert [r.text for r in session.say("where is it?")] == ["I don't know where the phone is."]


def test_a_task_to_learn_about_it_names_the_thing_asked_about(session: Session) -> None:
    dropped_search(session)
    replies = session.say("ok, find it")
    assert [r.kind for r in replies] == ["question"], replies
    assert replies[0].text.startswith("I don't know how to find the phone yet.")


def test_a_lesson_keeps_the_thing_chosen_as_its_parameter(session: Session) -> None:
    """Taught "clean the mug" with the blue mug picked, the skill's parameter is the mug
    chosen: its steps take "{object}" (never pick(blue_mug)), so "clean the red mug"
    picks up the red one."""
    session.say("clean the mug")
    session.say("pick up the blue mug")
    session.say("done")
    replies = session.say("yes")
    assert [r.kind for r in replies] == ["confirm", "tree"], replies
    assert replies[-1].text == "I'll clean the blue mug."
    skill = session.store.get("clean")
    assert skill is not None and skill.tree is not None
    # the drive to it is stored too, as a repair (the file holds what runs)
    assert [(dict(leaf.arg_map), bool(leaf.repair)) for leaf in skill.tree.leaves()] == [
        ({"target": "{object}"}, True), ({"object": "{object}"}, False)]
    assert session.run_until_idle() and session.facts()["holding"] == "blue_mug"
    session.say("put it on the kitchen table")
    assert session.run_until_idle() and session.status == "SUCCESS"
    session.say("clean the red mug")
    assert session.run_until_idle() and session.status == "SUCCESS"
    assert session.facts()["holding"] == "red_mug"
