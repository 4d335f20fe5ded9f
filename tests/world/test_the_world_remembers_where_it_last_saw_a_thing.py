"""The world keeps where the robot last saw each thing (the place and its room), in its
state: a thing moved out of sight is no longer known, and where it was seen stays; a
copy keeps the memory and is independent of the original."""

from __future__ import annotations

import pytest

from diagbt_tui.errors import WorldError
from diagbt_tui.world.world import World


def _drive(world: World, target: str) -> None:
    assert world.start_go_to(target) is None
    world.advance(40.0)


def test_seeing_a_thing_keeps_its_place_and_room(world: World) -> None:
    _drive(world, "coffee_table")
    assert "remote" in world.state.visible
    assert world.facts()["last_seen"]["remote"] == {"place": "couch", "room": "living_room"}


def test_a_thing_moved_out_of_sight_is_unknown_and_its_last_sight_stays(world: World) -> None:
    _drive(world, "coffee_table")
    _drive(world, "kitchen")
    world.move_thing("remote", "coffee_table")
    facts = world.facts()
    assert facts["objects"]["remote"] == "coffee_table"
    assert facts["known"]["remote"] is False
    assert facts["last_seen"]["remote"] == {"place": "couch", "room": "living_room"}


def test_a_thing_moved_in_sight_is_seen_at_its_new_place(world: World) -> None:
    _drive(world, "coffee_table")
    world.move_thing("remote", "coffee_table")
    assert world.facts()["known"]["remote"] is True
    assert world.facts()["last_seen"]["remote"] == {"place": "coffee_table",
                                                   "room": "living_room"}


def test_a_thing_never_seen_has_no_last_sight(world: World) -> None:
    assert world.facts()["known"]["phone"] is False
    assert "phone" not in world.facts()["last_seen"]


def test_a_copy_keeps_the_memory_and_is_independent(world: World) -> None:
    _drive(world, "coffee_table")
    _drive(world, "kitchen")
    copy = world.copy()
    world.move_thing("remote", "coffee_table")
    _drive(world, "coffee_table")
    assert world.state.last_seen["remote"] == ("coffee_table", "living_room")
    assert copy.state.last_seen["remote"] == ("couch", "living_room")
    assert copy.facts()["known"]["remote"] is True


def test_moving_what_is_no_thing_or_to_no_place_is_refused(world: World) -> None:
    with pytest.raises(WorldError):
        world.move_thing("couch", "bed")
    with pytest.raises(WorldError):
        world.move_thing("remote", "keys")
