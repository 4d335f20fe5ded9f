"""A world lists the named sets a for_each goes over, in world-file order."""

from __future__ import annotations

import pytest

from diagbt_tui.bt import spec as s
from diagbt_tui.world.layout import load_layout
from diagbt_tui.world.runner import run_tree
from diagbt_tui.world.world import World


def test_rooms_doors_and_devices_come_in_file_order() -> None:
    world = World.load("apartment")
    layout = load_layout("apartment")
    assert world.members("rooms") == tuple(r.id for r in layout.rooms)
    assert world.members("doors") == tuple(d.id for d in layout.doors)
    devices = world.members("devices")
    assert devices and all("device" in world.places.furniture[d].categories for d in devices)


def test_things_at_a_place_are_the_objects_there_now() -> None:
    world = World.load("apartment")
    layout = load_layout("apartment")
    thing = layout.objects[0]
    assert thing.id in world.members(f"things_at:{world.location(thing.id)}")
    assert thing.id in world.members(f"things_at:{thing.room}")


@pytest.mark.parametrize("name", ["planets", "things_at:mars", "category:"])
def test_an_unknown_set_is_named(name: str) -> None:
    with pytest.raises(LookupError, match="there is no"):
        World.load("apartment").members(name)


def test_a_for_each_over_the_rooms_visits_them_in_order_in_the_world() -> None:
    world = World.load("apartment")
    rooms = world.members("rooms")[:2]
    tree = s.for_each(s.action("go_to", target="{item}"), ";".join(rooms))
    result = run_tree(world, tree)
    assert result.status.value == "SUCCESS"
    assert world.robot_room == rooms[-1]
