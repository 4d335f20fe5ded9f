"""Tasks a user asks, run in the apartment as `diagbt say --run` runs them: what the robot
did in the world, how long it took, and what it said (the real encoder, parser, dialogue,
py_trees and pymunk)."""

from __future__ import annotations

from pathlib import Path
from typing import Any

import pytest

from diagbt_tui.commands.replay import open_session
from diagbt_tui.dialogue.oneturn import one_turn
from diagbt_tui.language.encoder import shared_encoder


@pytest.fixture(scope="module")
def encoder():  # type: ignore[no-untyped-def]
    return shared_encoder()


def run(tmp_path: Path, encoder: Any, text: str) -> dict[str, Any]:
    """One instruction in a fresh apartment, run to its end."""
    return one_turn(open_session("apartment", 0, tmp_path / "skills", encoder), text, run=True)


def _leaves(tree: dict[str, Any]) -> list[str]:
    if "children" in tree:
        return [leaf for child in tree["children"] for leaf in _leaves(child)]
    if "child" in tree:
        return _leaves(tree["child"])
    target = next(iter(tree.get("args", {}).values()), "")
    return [f"{tree['name']}({target})"]


def test_closing_a_door_that_is_shut_already_does_not_drive_there(
    tmp_path: Path, encoder: Any
) -> None:
    """The bedroom door is closed and the box stands on the way to it: the robot drove
    there, was blocked and said "I couldn't finish: blocked by box". Alone, the step is
    said done already and nothing runs."""
    out = run(tmp_path, encoder, "close the bedroom door and say hello")
    assert _leaves(out["tree"]) == ["close(bedroom_door)", "say(hello)"]
    assert (out["status"], out["said"]) == ("SUCCESS", "Done.")
    assert out["world"]["doors"]["bedroom_door"] == "closed"
    alone = run(tmp_path, encoder, "close the bedroom door")
    assert (alone["kind"], alone["text"]) == ("info", "The bedroom door is already closed.")
    assert "tree" not in alone


def test_switching_off_what_is_off_already_takes_no_drive(tmp_path: Path, encoder: Any) -> None:
    """Every device is off at the start, so "switch off everything" needs no drive to the
    stove, the microwave (a device as well as a container) or the tv."""
    out = run(tmp_path, encoder, "switch off everything and say hello")
    assert not [leaf for leaf in _leaves(out["tree"]) if leaf.startswith("go_to")]
    assert out["status"] == "SUCCESS"
    alone = run(tmp_path, encoder, "switch off everything")
    assert alone["kind"] == "info" and alone["text"].endswith("are already off.")


@pytest.mark.parametrize(
    ("text", "steps", "ends"),
    [
        # the plan itself changes it first: the second step is not done already
        ("turn on the tv and turn off the tv",
         ["go_to(tv)", "switch_on(tv)", "switch_off(tv)"], ("devices", "tv", "off")),
        ("turn off the tv and turn on the tv",
         ["switch_off(tv)", "go_to(tv)", "switch_on(tv)"], ("devices", "tv", "on")),
        ("close the kitchen door and open the kitchen door",
         ["go_to(kitchen_door)", "close(kitchen_door)", "open(kitchen_door)"],
         ("doors", "kitchen_door", "open")),
        ("open the microwave and switch on the microwave",
         ["go_to(microwave)", "open(microwave)", "switch_on(microwave)"],
         ("devices", "microwave", "on")),
    ],
)
def test_a_step_the_plan_undoes_first_still_goes_there(
    tmp_path: Path, encoder: Any, text: str, steps: list[str], ends: tuple[str, str, str]
) -> None:
    out = run(tmp_path, encoder, text)
    assert _leaves(out["tree"]) == steps
    group, thing, state = ends
    assert out["status"] == "SUCCESS" and out["world"][group][thing] == state


def test_leave_the_room_at_a_door_leaves_the_room_the_robot_is_in(
    tmp_path: Path, encoder: Any
) -> None:
    """Inside the bathroom, at its door just closed: "the room" is the bathroom, where the
    robot is, not the door's first room (the hallway)."""
    session = open_session("apartment", 0, tmp_path / "skills", encoder)
    for said in ("go to the bathroom", "close the bathroom door"):
        session.say(said)
        assert session.run_until_idle() and session.status == "SUCCESS"
    assert session.facts()["robot_near"] == "bathroom_door"
    assert session.facts()["robot_room"] == "bathroom"
    (reply,) = session.say("leave the room")
    assert reply.text == "I'll open the bathroom door and leave the bathroom."
    assert session.run_until_idle() and session.status == "SUCCESS"
    assert session.facts()["robot_room"] == "hallway"


def test_go_check_on_two_things_goes_to_each_and_answers_for_each(
    tmp_path: Path, encoder: Any
) -> None:
    """It checked both from the dock ("check the stove is on and the tv is on", 0 s);
    and as two go-and-checks the first one off ended the plan at the stove."""
    session = open_session("apartment", 0, tmp_path / "skills", encoder)
    session.say("turn on the stove")
    assert session.run_until_idle() and session.facts()["devices"]["stove"] == "on"
    session.pop_events()
    session.say("go check on the stove and the tv")
    assert session.tree is not None
    steps = [f"{n.name}({next(iter(n.arg_map.values()))})" for n in session.tree.leaves()]
    assert steps == ["go_to(stove)", "is_on(stove)", "go_to(tv)", "is_on(tv)"]
    assert session.run_until_idle() and session.status == "SUCCESS"
    assert [r.text for r in session.pop_events()] == ["No, the stove is on and the tv is off."]
    assert session.facts()["robot_near"] == "tv"


def test_go_check_answers_for_each_only_if_it_got_to_each(tmp_path: Path, encoder: Any) -> None:
    """The box blocks the way to the bedroom door: the drive's failure is asked about
    (shall I go round the box?), not what the door would be found to be from the tv."""
    out = run(tmp_path, encoder, "go check on the tv and the bedroom door")
    assert out["status"] == "FAILURE" and out["failed"]["feedback"] == "blocked by box"
    assert out["said"] == "A box is in my way. Shall I go round it? (and from now on?)"


@pytest.mark.parametrize("text", [
    "repeat 3 times: go to the kitchen and come back to the dock",
    "do this 3 times: go to the kitchen and come back to the dock",
    "go to the kitchen and come back to the dock, repeat 3 times",
    "go to the kitchen and come back to the dock. Repeat this 3 times.",
])
def test_repeat_said_before_or_after_the_steps_repeats_them(
    tmp_path: Path, encoder: Any, text: str
) -> None:
    """Each asked to be taught ("I don't know how to repeat 3 times go to the kitchen")."""
    once = run(tmp_path, encoder, "go to the kitchen and come back to the dock")
    out = run(tmp_path, encoder, text)
    assert out["kind"] == "tree", out["text"]
    (repeat,) = out["tree"]["children"]  # the plan's one step
    assert repeat["type"] == "repeat" and repeat["times"] == 3
    assert _leaves(out["tree"]) == ["go_to(kitchen)", "go_to(charging_dock)"]
    assert out["status"] == "SUCCESS" and out["world"]["robot_near"] == "charging_dock"
    assert abs(out["sim_seconds"] - 3 * once["sim_seconds"]) < 1.0


def _session(tmp_path: Path, encoder: Any, *said: str) -> Any:
    """A session on the apartment with `said` run, each to its end."""
    session = open_session("apartment", 0, tmp_path / "skills", encoder)
    for text in said:
        session.say(text)
        assert session.run_until_idle() and session.status == "SUCCESS", session.pop_events()
    session.pop_events()
    return session


def test_put_it_on_the_floor_puts_it_down_where_the_robot_is(
    tmp_path: Path, encoder: Any
) -> None:
    """Holding the cup at the counter: "I'll put the cup on the cup", which failed."""
    session = _session(tmp_path, encoder, "pick up the cup")
    (reply,) = session.say("put it on the floor")
    assert reply.text == "I'll put the cup in the kitchen."
    assert session.run_until_idle() and session.status == "SUCCESS"
    assert session.facts()["objects"]["cup"] == "kitchen" and session.facts()["holding"] is None


def test_put_a_thing_on_the_floor_puts_it_down_in_its_room_now(
    tmp_path: Path, encoder: Any
) -> None:
    """Not held: "I'm not holding anything to put down"; the cup moved to the living room
    is put down there, not in the kitchen it started in. Picked up in the room it is to
    be put down in, it is put down there: no drive on to the room's centre (4.5 m)."""
    session = _session(tmp_path, encoder, "put the cup in the living room")
    start = session.sim_time
    (reply,) = session.say("put the cup on the floor")
    assert reply.text == "I'll pick up the cup and put the cup in the living room."
    assert [n.name for n in session.tree.leaves()] == ["pick", "place"]  # type: ignore[union-attr]
    assert session.run_until_idle() and session.status == "SUCCESS"
    assert session.facts()["objects"]["cup"] == "living_room"
    assert session.sim_time - start < 3.0  # it stands by the cup: pick and place, 2 s


def test_a_branch_after_one_that_changed_a_thing_still_goes_to_it(
    tmp_path: Path, encoder: Any
) -> None:
    """The first branch switches the tv on and is blocked by the box on the way to the
    bedroom; the second found the tv "off already" by the plan's start and did not drive
    back to it: "I am not at the tv"."""
    out = run(tmp_path, encoder,
              "switch on the tv and go to the bedroom, otherwise switch off the tv")
    assert out["status"] == "SUCCESS", out["said"]
    assert out["world"]["devices"]["tv"] == "off" and out["world"]["robot_near"] == "tv"
