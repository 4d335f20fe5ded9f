"""The order of "close all the doors" on the apartment's rooms, from every room: each door
is reached through doors still open, and the robot drives to the side it closes from."""

from __future__ import annotations

from collections import deque

import pytest

from diagbt_tui.dialogue.closing import Closing, Link, close_order, one_side_strands
from diagbt_tui.world.world import World

WORLD = World.load("apartment")
LINKS = WORLD.room_links()
DOORS = [d for _, _, d in LINKS if d is not None]
ROOMS = sorted({r for a, b, _ in LINKS for r in (a, b)})


def reachable(links: list[Link], shut: set[str], start: str) -> set[str]:
    seen, todo = {start}, deque([start])
    while todo:
        room = todo.popleft()
        for a, b, door in links:
            if room in (a, b) and door not in shut:
                other = b if room == a else a
                if other not in seen:
                    seen.add(other)
                    todo.append(other)
    return seen


def walk(plan: list[Closing], start: str) -> str:
    """Follow the plan as the robot would; fails if a door is out of reach when its turn
    comes; the room it ends in."""
    here, shut = start, set()
    for closing in plan:
        assert closing.side in reachable(LINKS, shut, here), (closing, shut, here)
        sides = next((a, b) for a, b, d in LINKS if d == closing.door)
        other = sides[1] if closing.side == sides[0] else sides[0]
        if not closing.drive and here != closing.side:  # nearest side is the one meant
            assert other not in reachable(LINKS, shut | {closing.door}, here)
        here = closing.side
        shut.add(closing.door)
    return here


@pytest.mark.parametrize("start", ROOMS)
@pytest.mark.parametrize("open_now", [{d: True for d in DOORS},
                                      {d: v == "open" for d, v in WORLD.facts()["doors"].items()}])
def test_every_door_is_reached_through_open_doors_from_every_room(
        start: str, open_now: dict[str, bool]) -> None:
    plan = close_order(DOORS, LINKS, start, open_now)
    assert plan is not None and sorted(c.door for c in plan) == sorted(DOORS)
    walk(plan, start)


def test_from_the_living_room_it_goes_out_to_the_hallway_before_the_first_door() -> None:
    """From the living room, with every door open, the first closing is done from the
    hallway side, so the rest stay within reach."""
    plan = close_order(DOORS, LINKS, "living_room", {d: True for d in DOORS})
    assert plan is not None and plan[0] == Closing(plan[0].door, "hallway", True)


@pytest.mark.parametrize("start", ROOMS)
def test_it_ends_where_the_next_step_goes_when_it_can(start: str) -> None:
    plan = close_order(DOORS, LINKS, start, {d: True for d in DOORS}, goal="kitchen")
    assert plan is not None
    assert walk(plan, start) in {"kitchen", "living_room"}  # the archway joins them


def test_a_door_with_no_way_to_it_comes_last_as_given() -> None:
    links: list[Link] = [("hall", "a", "door_a"), ("hall", "b", "door_b"), ("b", "c", "door_c")]
    plan = close_order(["door_c", "door_a"], links, "hall", {"door_b": False})
    assert plan == [Closing("door_a", "hall"), Closing("door_c", "", False)]


def test_a_world_that_cannot_say_keeps_the_order() -> None:
    assert close_order(["door_x"], [], "hall", {}) is None


def test_the_order_given_is_kept_when_a_side_makes_it_work() -> None:
    """"close the kitchen door and the living room door" from the living room: the kitchen
    door from the hallway, then the living room door from inside."""
    doors = ["kitchen_door", "living_room_door"]
    plan = close_order(doors, LINKS, "living_room", {d: True for d in DOORS})
    assert plan is not None and [c.door for c in plan] == doors
    walk(plan, "living_room")


def test_a_door_between_two_parts_waits_for_the_doors_of_one_of_them() -> None:
    """Given first, the middle door would shut the robot away from the doors on one side
    of it or the other: the given order changes only as much as it must."""
    links: list[Link] = [("p2", "p", "e2"), ("p", "q", "d1"), ("q", "q2", "e3")]
    plan = close_order(["d1", "e2", "e3"], links, "p", {})
    assert plan is not None and [c.door for c in plan] == ["e2", "d1", "e3"]
    assert walk_in(links, plan, "p")


def walk_in(links: list[Link], plan: list[Closing], start: str) -> bool:
    here, shut = start, set()
    for closing in plan:
        if closing.side not in reachable(links, shut, here):
            return False
        here = closing.side
        shut.add(closing.door)
    return True


def test_one_door_matters_only_when_a_side_leaves_no_way_to_the_next_place() -> None:
    assert one_side_strands("bathroom_door", LINKS, {d: True for d in DOORS}, "kitchen")
    assert not one_side_strands("kitchen_door", LINKS, {d: True for d in DOORS}, "living_room")
