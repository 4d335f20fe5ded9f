"""What a user says about a plan once it ran, and plans over doors checked one by one:
"first open the door" after it, "try again" after an edit, "close the open doors"."""

from __future__ import annotations

import pytest

from diagbt_tui.bt.spec import iter_nodes
from diagbt_tui.dialogue.session import Session


def leaves(session: Session) -> list[str]:
    assert session.tree is not None
    return [f"{n.name}({','.join(str(v) for v in n.arg_map.values())})"
            for _, n in iter_nodes(session.tree) if n.is_leaf]


@pytest.mark.parametrize("room", ["living room", "kitchen", "bedroom"])
def test_closing_the_open_doors_from_a_room_never_needs_a_closed_one_again(
        session: Session, room: str) -> None:
    """Closings checked first ("only if it is open") are ordered so no closed door is
    needed again: from the living room every door ends closed, the robot not shut in."""
    session.say("avoid obstacles")  # the hallway box is in the way of the bedroom
    session.say("open all the doors")
    assert session.run_until_idle() and session.status == "SUCCESS", session.pop_events()
    session.say(f"go to the {room}")
    assert session.run_until_idle() and session.status == "SUCCESS"
    session.say("close the open doors")
    assert session.run_until_idle() and session.status == "SUCCESS", session.pop_events()
    assert set(session.facts()["doors"].values()) == {"closed"}


def test_first_open_the_door_after_the_plan_means_the_door_of_its_way(
        session: Session) -> None:
    """After "go to the living room", "first close the door" is the living room door."""
    session.say("go to the living room")  # from the hallway, through the living room door
    assert session.run_until_idle() and session.status == "SUCCESS"
    replies = session.say("first close the door")
    assert [r.kind for r in replies] == ["tree"], replies
    assert "close(living_room_door)" in leaves(session)
    assert session.run_until_idle() and session.status == "SUCCESS"
    assert session.facts()["doors"]["living_room_door"] == "closed"


def test_first_open_the_door_after_a_plan_with_no_door_still_asks(session: Session) -> None:
    session.say("wait 1 second")
    assert session.run_until_idle()
    replies = session.say("first open the door")
    assert [r.kind for r in replies] == ["question"] and "Which door" in replies[0].text


def test_try_again_after_an_edit_plans_the_users_steps_not_the_old_repairs(
        session: Session) -> None:
    """"try again" plans the steps the user asked for, not the repairs of the first run:
    with the bedroom door opened by then, no "open(bedroom_door)" is planned."""
    session.say("avoid obstacles")
    session.say("go to the bedroom")
    assert "open(bedroom_door)" in leaves(session)
    session.step(1.0)
    session.say("then say hello")
    for _ in range(400):  # until the repair has opened the door, then stop
        session.step(0.5)
        if session.facts()["doors"]["bedroom_door"] == "open":
            break
    assert session.facts()["doors"]["bedroom_door"] == "open"
    session.say("stop")
    replies = session.say("try again")
    assert replies[-1].kind == "tree", replies
    assert "bedroom door" not in replies[-1].text, replies[-1].text
    assert "open(bedroom_door)" not in leaves(session)
    assert {"go_to(bedroom)", "say(hello)"} <= set(leaves(session))
    assert session.run_until_idle() and session.status == "SUCCESS"
    assert session.facts()["robot_room"] == "bedroom"


def test_a_search_cut_short_by_its_time_says_so(session: Session) -> None:
    """A search out of time says the time was up: "I couldn't finish: the time was up"."""
    (reply,) = session.say("look for the keys for 1 second")
    assert reply.text == "I'll look for the keys within 1 second."
    assert session.run_until_idle() and session.status == "FAILURE"
    (event,) = [r for r in session.pop_events() if r.kind == "error"]
    assert event.text == ("I couldn't finish: the time was up: I couldn't look for the keys "
                          "within 1 second.")


def test_stay_there_stops_a_drive_and_is_a_plain_yes_when_idle(session: Session) -> None:
    """"stay there" stops a drive ("OK, I'll stay here.") and, idle, is only an answer."""
    session.say("go to the bedroom")
    session.step(2.0)
    (reply,) = session.say("stay there")
    assert (reply.kind, reply.text) == ("confirm", "OK, I'll stay here.")
    assert not session.busy
    (reply,) = session.say("stay here")
    assert (reply.kind, reply.text) == ("info", "OK, I'll stay here.")


@pytest.mark.parametrize(("request_", "door"), [
    ("go to the bedroom and close the door behind you", "bedroom_door"),
    ("open the door and go to the bathroom", "bathroom_door"),
])
def test_the_door_of_a_request_is_the_one_on_the_way_to_the_place_it_names(
        session: Session, request_: str, door: str) -> None:
    """"open the door and go to the bathroom" opens the bathroom door, without asking."""
    replies = session.say(request_)
    assert [r.kind for r in replies] == ["tree"], replies
    assert f"close({door})" in leaves(session) or f"open({door})" in leaves(session)


def test_a_door_the_way_does_not_settle_is_still_asked_about(session: Session) -> None:
    session.say("go to the bedroom")
    session.say("yes")
    assert session.run_until_idle() and session.status != "RUNNING"
    replies = session.say("wait by the door for a minute")  # no place named: no clue
    assert [r.kind for r in replies] == ["question"] and "Which door" in replies[0].text


@pytest.mark.parametrize(("request_", "check"), [
    ("turn off the tv when you leave", "you leave"),
    ("say hello if the moon is up", "the moon is up")])
def test_a_condition_the_robot_cannot_check_is_named_with_what_it_can(
        session: Session, request_: str, check: str) -> None:
    """"say hello if the moon is up" is refused with "I can't check 'the moon is up'. I
    can ..." and the checks the robot has."""
    (reply,) = session.say(request_)
    assert reply.kind == "error" and reply.text.startswith(f"I can't check '{check}'. I can")
    assert session.pending is None and not session.teacher.active


def test_putting_down_a_thing_not_held_says_so(session: Session) -> None:
    """"put down the cup" with the cup not held is "I'm not holding the cup."."""
    (reply,) = session.say("put down the cup")
    assert (reply.kind, reply.text) == ("info", "I'm not holding the cup.")
    session.say("pick up the keys")
    assert session.run_until_idle() and session.status == "SUCCESS"
    (reply,) = session.say("put down the cup")
    assert (reply.kind, reply.text) == ("info", "I'm not holding the cup.")
    (reply,) = session.say("put down the keys")
    assert reply.kind == "tree"


@pytest.mark.parametrize("text", ["sit down", "stay", "don't move", "stay where you are"])
def test_sit_down_and_stay_are_staying(session: Session, text: str) -> None:
    (reply,) = session.say(text)
    assert (reply.kind, reply.text) == ("info", "OK, I'll stay here.")


def test_and_the_keys_too_is_the_last_request_for_the_keys(session: Session) -> None:
    """"and the keys too" during "bring me the remote" adds giving the user the keys."""
    session.say("bring me the remote")
    session.step(2.0)
    (reply,) = session.say("and the keys too")
    assert reply.kind == "confirm" and "give you the keys" in reply.text, reply.text
    assert session.run_until_idle() and session.status == "SUCCESS"
    assert session.facts()["objects"]["keys"] == "user"
    (reply,) = session.say("and the book as well")  # once it is done: a new task
    assert reply.kind == "tree" and "give you the book" in reply.text, reply.text
    assert "pick up the book" in session.say("bring me the book too")[0].text


@pytest.mark.parametrize("text", ["wait", "pause", "hold on"])
def test_wait_while_it_drives_pauses_and_continue_goes_on(session: Session, text: str) -> None:
    """"wait" during a drive stops it until "continue": "OK, I've stopped. ..."."""
    session.say("go to the kitchen")
    session.step(1.0)
    (reply,) = session.say(text)
    assert (reply.kind, reply.text) == ("confirm", "OK, I've stopped. Say 'continue' when I "
                                                   "should go on.")
    assert not session.busy
    assert "carrying on" in session.say("continue")[0].text
    assert session.run_until_idle() and session.status == "SUCCESS"
    assert session.facts()["robot_room"] == "kitchen"


@pytest.mark.parametrize(("text", "answer"), [
    ("tell me where the keys are", "The keys are on the shoe rack."),
    ("do you know where the remote is?", "The remote is on the couch."),
    ("is anything on the couch?", "The remote and the pillow are on the couch."),
    ("check the battery", "My battery is at 100%.")])
def test_a_question_put_as_a_request_is_answered(session: Session, text: str,
                                                  answer: str) -> None:
    """"tell me where the keys are" is answered: "The keys are on the shoe rack."."""
    (reply,) = session.say(text)
    assert (reply.kind, reply.text) == ("info", answer)


def test_come_back_when_you_are_done_comes_back_after_the_plan(session: Session) -> None:
    session.say("go to the kitchen")
    session.step(1.0)
    (reply,) = session.say("come back when you're done")
    assert reply.kind == "confirm" and reply.text == "OK, after that I'll go to you."


def test_did_you_do_it_is_answered_from_how_the_task_ended(session: Session) -> None:
    """"did you do it?" says how the last task ended: "Yes, I finished what you asked"."""
    session.say("switch on the tv")
    assert session.run_until_idle() and session.status == "SUCCESS"
    (reply,) = session.say("did you do it?")
    assert reply.text == "Yes, I finished what you asked (switch on the tv)."
    session.say("go to the bedroom")  # the box blocks the way
    assert session.run_until_idle() and session.status == "FAILURE"
    (reply,) = session.say("did it work?")
    assert reply.text.startswith("No, I couldn't finish: blocked by box")


def test_actually_and_a_place_corrects_the_running_plan(session: Session) -> None:
    """"actually, the living room" during "go to the kitchen" drives to the living room."""
    session.say("go to the kitchen")
    session.step(1.0)
    (reply,) = session.say("actually, the living room")
    assert (reply.kind, reply.text) == ("confirm", "OK, the living room instead of the kitchen.")
    assert session.run_until_idle() and session.facts()["robot_room"] == "living_room"


def test_a_room_alone_means_going_there(session: Session) -> None:
    """"the bathroom" alone is a drive there (the grammar's `bare_names` skill): "I'll
    open the bathroom door and go to the bathroom."."""
    replies = session.say("the bathroom")
    assert replies[-1].text == "I'll open the bathroom door and go to the bathroom."


def test_words_with_no_step_are_not_understood_not_asked_what(session: Session) -> None:
    """"it's dark in here" names no step: "Sorry, I didn't understand ...", no question."""
    (reply,) = session.say("it's dark in here")
    assert reply.text == "Sorry, I didn't understand 'it's dark in here'."


def test_again_after_handing_a_thing_over_does_not_take_it_back(session: Session) -> None:
    """"again" after "bring me the cup" says the user has the cup and plans nothing."""
    session.say("bring me the cup")
    assert session.run_until_idle() and session.status == "SUCCESS"
    assert session.facts()["objects"]["cup"] == "user"
    (reply,) = session.say("again")
    assert reply.text == "You have the cup: I can't take things from a person."
    assert not session.busy and session.facts()["objects"]["cup"] == "user"


def test_a_plan_about_a_thing_the_user_has_and_another_does_the_other(session: Session) -> None:
    """"bring me the cup and the keys" with the cup given says so and brings the keys."""
    session.say("bring me the cup")
    assert session.run_until_idle() and session.status == "SUCCESS"
    said, planned = session.say("bring me the cup and the keys")
    assert said.text == "You have the cup: I can't take things from a person."
    assert planned.kind == "tree" and "keys" in planned.text and "cup" not in planned.text
    assert session.run_until_idle() and session.status == "SUCCESS"
    assert session.facts()["objects"]["keys"] == "user"


def test_a_learned_skill_taking_a_thing_the_user_has_says_so_before_it_runs(
        session: Session) -> None:
    """"serve tea" (taught as "bring me the cup") with the cup handed over says "You have
    the cup: ..." and does not run, nor offer to learn another way."""
    for text in ("serve tea", "yes", "bring me the cup", "done", "yes"):
        session.say(text)
    assert session.run_until_idle() and session.status == "SUCCESS"
    (reply,) = session.say("serve tea")
    assert reply.text == "You have the cup: I can't take things from a person."
    assert not session.busy and session.pending is None


def test_no_the_other_one_corrects_to_the_thing_of_the_same_name(session: Session) -> None:
    """"no, the other one" after the red mug is the blue mug: "OK, the blue mug instead of
    the red mug."."""
    session.say("pick up the mug")
    session.say("the red one")
    assert session.run_until_idle() and session.facts()["holding"] == "red_mug"
    confirm, *_ = session.say("no, the other one")
    assert (confirm.kind, confirm.text) == ("confirm", "OK, the blue mug instead of the red mug.")


def test_the_other_one_while_it_runs_edits_the_running_plan(session: Session) -> None:
    session.say("bring me the red mug")
    (reply,) = session.say("no, the other one")
    assert reply.text == "OK, the blue mug instead of the red mug."
    assert session.run_until_idle() and session.status == "SUCCESS"
    assert session.facts()["objects"]["blue_mug"] == "user"


def test_the_door_behind_you_is_the_last_of_two_on_the_way(session: Session) -> None:
    """From the bathroom the way to the bedroom passes two doors; "the door behind you"
    is the last one passed, the bedroom door."""
    session.say("go to the bathroom")
    assert session.run_until_idle() and session.facts()["robot_room"] == "bathroom"
    (reply,) = session.say("go to the bedroom and close the door behind you")
    assert reply.kind == "tree" and "close(bedroom_door)" in leaves(session)


def test_a_door_of_two_on_the_way_is_asked_among_those_two(session: Session) -> None:
    session.say("go to the bathroom")
    assert session.run_until_idle()
    (reply,) = session.say("go to the bedroom and close the door")
    assert reply.kind == "question"
    assert set(reply.option_ids) == {"bathroom_door", "bedroom_door"}


def test_putting_down_a_thing_the_user_has_says_so_not_an_internal_error(
        session: Session) -> None:
    """"pick up the cup and put it down here" with the cup given says "You have the cup:
    I can't take things from a person."."""
    session.say("bring me the cup")
    assert session.run_until_idle() and session.status == "SUCCESS"
    (reply,) = session.say("pick up the cup and put it down here")
    assert reply.text == "You have the cup: I can't take things from a person."


def test_then_a_thing_the_user_has_is_said_and_not_added_to_fail(session: Session) -> None:
    """"then bring me the cup" with the cup given says so and leaves the plan as it is."""
    session.say("bring me the cup")
    assert session.run_until_idle()
    session.say("bring me the keys")
    before = session.tree
    (reply,) = session.say("then bring me the cup")
    assert reply.text == "You have the cup: I can't take things from a person."
    assert session.tree == before
    assert session.run_until_idle() and session.status == "SUCCESS"


def test_leaving_a_room_whose_door_is_closed_opens_it(session: Session) -> None:
    """"leave the bathroom" behind its closed door plans going to the door and opening it."""
    session.say("go to the bathroom")
    assert session.run_until_idle()
    session.say("close the bathroom door")
    assert session.run_until_idle() and session.facts()["doors"]["bathroom_door"] == "closed"
    session.say("leave the bathroom")
    assert leaves(session)[-3:] == ["go_to(bathroom_door)", "open(bathroom_door)",
                                    "leave_room(bathroom)"]
    assert session.run_until_idle() and session.status == "SUCCESS", session.pop_events()
    assert session.facts()["robot_room"] == "hallway"


def test_a_step_after_leaving_a_room_goes_back_to_its_thing(session: Session) -> None:
    """After leave_room the plan drives back to the thing of the next step: "go to the
    stove, leave the kitchen and switch on the stove" switches the stove on."""
    session.say("go to the stove, leave the kitchen and switch on the stove")
    assert session.run_until_idle() and session.status == "SUCCESS", session.pop_events()
    assert session.facts()["devices"]["stove"] == "on"


def test_put_it_down_after_leaving_a_room_is_in_the_room_next_to_it(session: Session) -> None:
    """"pick up the towel, leave the bathroom and put it down" leaves it in the hallway."""
    session.say("go to the bathroom")
    assert session.run_until_idle()
    session.say("pick up the towel, leave the bathroom and put it down")
    assert session.run_until_idle() and session.status == "SUCCESS", session.pop_events()
    assert session.facts()["objects"]["towel"] == "hallway"


@pytest.mark.parametrize(("said", "room"), [
    ("leave the room", "hallway"),
    ("get out of this room", "hallway"),
    ("go to the kitchen and leave the room", "kitchen"),
])
def test_leave_the_room_is_the_room_the_robot_is_in_then(
        session: Session, said: str, room: str) -> None:
    """"leave the room" is the room the robot is in then: from the hallway, the hallway."""
    (reply,) = session.say(said)
    assert reply.kind == "tree", reply.text
    assert leaves(session)[-1] == f"leave_room({room})"


def test_go_to_the_room_is_still_asked(session: Session) -> None:
    (reply,) = session.say("go to the room")
    assert reply.kind == "question"


def test_look_in_the_fridge_opens_it_and_says_what_is_inside(session: Session) -> None:
    """"look in the fridge" opens it and says what is inside: the apple."""
    session.say("look in the fridge")
    assert leaves(session)[-2:] == ["open(fridge)", "report_seen()"]
    assert session.run_until_idle() and session.status == "SUCCESS"
    assert "the apple" in session.world.spoken()[-1]
