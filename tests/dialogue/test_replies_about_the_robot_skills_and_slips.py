"""Replies about the robot, its taught skills, slips of spelling, and "them", one test each."""

from __future__ import annotations

import pytest

from diagbt_tui.bt.spec import iter_nodes
from diagbt_tui.dialogue.session import Session


def leaves(session: Session) -> list[str]:
    assert session.tree is not None
    return [f"{n.name}({','.join(str(v) for v in n.arg_map.values())})"
            for _, n in iter_nodes(session.tree) if n.is_leaf]


@pytest.mark.parametrize("said", ["but not the stove", "not the stove",
                                  "no, not the stove please"])
def test_but_not_a_thing_while_running_leaves_its_steps_out(session: Session,
                                                            said: str) -> None:
    """"but not the stove" while "switch on the tv and the stove" runs leaves the stove's
    step out: "OK, I won't switch on the stove."."""
    session.say("switch on the tv and the stove")
    session.step(1.0)
    replies = session.say(said)
    assert [r.kind for r in replies] == ["confirm"], replies
    assert "won't switch on the stove" in replies[0].text
    assert "switch_on(stove)" not in leaves(session)
    assert session.run_until_idle() and session.status == "SUCCESS"
    assert session.facts()["devices"] == {**session.facts()["devices"], "tv": "on",
                                          "stove": "off"}


@pytest.mark.parametrize("asked", ["are you holding anything?", "are you carrying anything?",
                                   "do you have anything?"])
def test_are_you_holding_anything_is_about_the_gripper(session: Session, asked: str) -> None:
    """"are you holding anything?", "are you carrying anything?" and "do you have
    anything?" say what the gripper holds: "I'm holding the cup."."""
    session.say("pick up the cup")
    assert session.run_until_idle() and session.status == "SUCCESS"
    replies = session.say(asked)
    assert [(r.kind, r.text) for r in replies] == [("info", "I'm holding the cup.")]


def test_are_you_holding_the_cup_while_busy_is_a_yes_or_no(session: Session) -> None:
    session.say("go to the kitchen")
    session.step(1.0)
    replies = session.say("are you holding the cup?")
    assert [(r.kind, r.text) for r in replies] == [("info", "No, I'm not holding the cup.")]
    assert session.busy


@pytest.mark.parametrize(("text", "answer"), [
    ("where is the box?", "The box is in the hallway."),
    ("where's the chair?", "The chair is in the living room."),
    ("where is the bedroom door?", "The bedroom door is between the hallway and the bedroom."),
    ("where is the bathroom?", "The bathroom is next to the hallway (through the bathroom "
                               "door)."),
])
def test_where_an_obstacle_a_door_or_a_room_is_is_answered(session: Session, text: str,
                                                           answer: str) -> None:
    """"where is the bathroom?" is answered from the map: "The bathroom is next to the
    hallway (through the bathroom door).", and so for an obstacle or a door."""
    replies = session.say(text)
    assert [(r.kind, r.text) for r in replies] == [("info", answer)]
    assert session.pending is None and not session.busy


def teach_make_coffee(session: Session) -> None:
    for text in ("make coffee", "yes", "go to the kitchen", "switch on the microwave", "done"):
        session.say(text)
    assert [r.kind for r in session.say("yes")] == ["confirm", "tree"]
    assert session.run_until_idle() and session.status == "SUCCESS"


def test_what_have_you_learned_lists_the_skills_taught(session: Session) -> None:
    """"what have you learned?", "what skills do you know?" and "list your skills" list
    the taught skills: "You taught me to make coffee."."""
    (reply,) = session.say("what have you learned?")
    assert reply.kind == "info" and "haven't taught me anything" in reply.text
    teach_make_coffee(session)
    for asked in ("what skills do you know?", "list your skills"):
        (reply,) = session.say(asked)
        assert (reply.kind, reply.text.split(".")[0]) == ("info", "You taught me to make coffee")
    assert session.pending is None


@pytest.mark.parametrize("said", ["forget how to make coffee", "forget make coffee",
                                  "unlearn make coffee", "forget about make coffee"])
def test_forget_how_to_a_taught_skill_asks_then_deletes_it(session: Session, said: str) -> None:
    """"forget make coffee" asks "Shall I forget how to make coffee?" and "yes" deletes
    the skill and its file."""
    teach_make_coffee(session)
    path = session.store.path_of("make_coffee")
    assert path is not None and path.is_file()
    (reply,) = session.say(said)
    assert (reply.kind, reply.text) == ("question", "Shall I forget how to make coffee? "
                                                    "(yes or no)")
    (reply,) = session.say("yes")
    assert (reply.kind, reply.text) == ("confirm", "OK, I've forgotten how to make coffee.")
    assert "make_coffee" not in session.store and not path.exists()
    (reply,) = session.say("make coffee")  # not known any more: offered to learn
    assert reply.kind == "question" and "Shall I learn it?" in reply.text


def test_no_keeps_the_skill_and_forget_a_thing_still_drops_it_from_the_plan(
        session: Session) -> None:
    teach_make_coffee(session)
    session.say("forget how to make coffee")
    (reply,) = session.say("no")
    assert (reply.kind, reply.text) == ("info", "OK, I still know how to make coffee.")
    assert "make_coffee" in session.store
    (reply,) = session.say("forget how to go to the kitchen")  # built in: nothing to forget
    assert reply.kind == "info" and "nothing to forget" in reply.text
    session.say("go to the kitchen and pick up the cup")
    session.step(1.0)
    (reply,) = session.say("forget the cup")
    assert reply.kind == "confirm" and "won't pick up the cup" in reply.text


def test_a_taught_skill_is_listed_as_it_was_said(session: Session) -> None:
    for text in ("tidy the room", "yes", "switch off the tv", "done", "yes"):
        session.say(text)
    (reply,) = session.say("what have you learned?")
    assert reply.text.startswith("You taught me to tidy the room."), reply.text  # not "tidy room"


def test_leave_the_room_in_a_lesson_is_the_room_the_robot_is_in_when_it_runs(
        session: Session) -> None:
    """"leave the room" taught in a lesson is kept as a step on the room the robot is in
    when the skill runs, not asked about: run from the bathroom, it leaves the bathroom."""
    for text in ("tidy the room", "yes", "switch on the tv"):
        session.say(text)
    (reply,) = session.say("leave the room")
    assert (reply.kind, reply.text) == ("question", "OK. What next? (say 'done' when that's all)")
    (reply,) = session.say("done")
    assert "1. switch on the tv 2. leave the room" in reply.text
    session.say("yes")
    assert session.run_until_idle() and session.status == "SUCCESS", session.pop_events()
    assert session.facts()["robot_room"] != "living_room"  # the tv's room, left
    session.say("avoid obstacles")
    session.say("go to the bathroom and tidy the room")  # the tv is on: out of the bathroom
    assert session.run_until_idle() and session.status == "SUCCESS", session.pop_events()
    assert session.facts()["robot_room"] == "hallway"
    (reply,) = session.say("leave the room")  # outside a lesson: the room it is in now
    assert reply.kind == "tree" and "leave_room(here)" not in leaves(session)
    assert "{" not in reply.text


@pytest.mark.parametrize("answer", ["3", "the bedroom one", "the bedroom door"])
def test_the_answer_to_which_door_in_a_lesson_completes_that_step(session: Session,
                                                                  answer: str) -> None:
    """"3", "the bedroom one" or "the bedroom door" after "Which door" in a lesson makes
    the step "open the bedroom door", read back "1. open the bedroom door"."""
    for text in ("air the room", "yes"):
        session.say(text)
    (reply,) = session.say("open the door")
    assert reply.kind == "question" and "Which door" in reply.text
    (reply,) = session.say(answer)
    assert reply.text == "OK. What next? (say 'done' when that's all)"
    (reply,) = session.say("done")
    assert "I'll: 1. open the bedroom door. Is that right?" in reply.text
    session.say("yes")
    skill = session.store.get("air_room")
    assert skill is not None and skill.tree is not None
    assert [(n.name, dict(n.arg_map), bool(n.repair)) for n in skill.tree.leaves()] == [
        ("go_to", {"target": "bedroom_door"}, True), ("open", {"target": "bedroom_door"}, False)]


def test_a_step_with_a_verb_after_which_door_is_a_step_of_its_own(session: Session) -> None:
    for text in ("air the room", "yes", "open the door"):
        session.say(text)
    session.say("switch on the tv")
    (reply,) = session.say("done")
    assert "I'll: 1. switch on the tv. Is that right?" in reply.text


@pytest.mark.parametrize(("said", "meant"), [("pick up the bwol", "the bowl"),
                                             ("pick up the kyes", "the keys")])
def test_two_letters_swapped_in_a_short_name_is_offered_as_a_slip(session: Session, said: str,
                                                                  meant: str) -> None:
    """"pick up the bwol" asks "Did you mean the bowl?" (two letters swapped in a name of
    four score below the slip floor, yet are a slip)."""
    (reply,) = session.say(said)
    assert reply.kind == "question" and reply.text.endswith(f"Did you mean {meant}?")
    assert [r.kind for r in session.say("yes")] == ["tree"]


def test_a_slip_in_where_is_still_a_question(session: Session) -> None:
    """"hwere is the red mug?" is answered as "where is": "The red mug is on the counter."."""
    replies = session.say("hwere is the red mug?")
    assert [(r.kind, r.text) for r in replies] == [("info", "The red mug is on the counter.")]


@pytest.mark.parametrize("said", ["Go to the kitchen. Thanks!", "go to the kitchen? thank you",
                                  "Thank you. Go to the kitchen."])
def test_a_sentence_of_thanks_beside_a_task_is_no_step(session: Session, said: str) -> None:
    """"Go to the kitchen. Thanks!" plans the drive alone: "I'll go to the kitchen."."""
    replies = session.say(said)
    assert [(r.kind, r.text) for r in replies] == [("tree", "I'll go to the kitchen.")]


def test_them_next_turn_is_every_thing_the_last_plan_named(session: Session) -> None:
    """"open them" after closing two doors opens both: "I'll open the kitchen door and
    open the living room door."."""
    session.say("close the kitchen door and the living room door")
    assert session.run_until_idle() and session.status == "SUCCESS"
    (reply,) = session.say("open them")
    assert reply.text == "I'll open the kitchen door and open the living room door."
    assert session.run_until_idle() and session.status == "SUCCESS"
    assert {d: session.facts()["doors"][d] for d in ("kitchen_door", "living_room_door")} == {
        "kitchen_door": "open", "living_room_door": "open"}
    (reply,) = session.say("close it")  # one thing still means the last one
    assert reply.text == "I'll close the living room door."


def test_take_them_back_after_handing_over_two_says_so_once(session: Session) -> None:
    """"take them back" after handing over two things says so once, naming both: "You
    have the remote and the book: I can't take things from a person."."""
    session.say("bring me the remote and the book")
    assert session.run_until_idle() and session.status == "SUCCESS"
    replies = session.say("take them back")
    assert [(r.kind, r.text) for r in replies] == [
        ("info", "You have the remote and the book: I can't take things from a person.")]


@pytest.mark.parametrize(("said", "plan"), [
    ("hi, can you switch on the tv?", "I'll switch on the tv."),
    ("Hello robot! Could you bring me the remote?",
     "I'll pick up the remote and give you the remote."),
    ("Good morning. Go to the kitchen, please.", "I'll go to the kitchen."),
])
def test_a_greeting_before_a_task_is_no_step(session: Session, said: str, plan: str) -> None:
    """"Hello robot! Could you bring me the remote?" plans the task alone: "I'll pick up
    the remote and give you the remote."."""
    replies = session.say(said)
    assert [(r.kind, r.text) for r in replies] == [("tree", plan)]


def test_what_do_you_know_how_to_do_is_what_the_robot_can_do(session: Session) -> None:
    """"what do you know how to do?" lists what the robot can do: "I can go to places"..."""
    (reply,) = session.say("what do you know how to do?")
    assert reply.kind == "info" and reply.text.startswith("I can go to places")


def test_a_task_just_taught_runs_with_the_thing_its_steps_used(session: Session) -> None:
    """"set the table" taught with the kitchen table runs right after "Thanks, now I know
    how to set the table." with the kitchen table, without asking which table."""
    for text in ("let me teach you how to set the table", "put the plate on the kitchen table",
                 "done"):
        session.say(text)
    replies = session.say("yes")
    assert [(r.kind, r.text) for r in replies] == [
        ("confirm", "Thanks, now I know how to set the table."),
        ("tree", "I'll set the table.")]
    assert session.run_until_idle() and session.status == "SUCCESS"
    assert session.facts()["objects"]["plate"] == "kitchen_table"
