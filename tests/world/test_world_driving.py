"""Driving in the default apartment: every place reachable, doors and the box in the way."""

from __future__ import annotations

import math

import pytest

from diagbt_tui.bt.snapshot import Snapshot, Status
from diagbt_tui.bt.spec import Node, action, condition, fallback, sequence
from diagbt_tui.world.behaviours import BLOCKED_GIVE_UP
from diagbt_tui.world.layout import load_layout
from diagbt_tui.world.runner import run_tree
from diagbt_tui.world.world import World

LAYOUT = load_layout("apartment")
ROOMS = [r.id for r in LAYOUT.rooms]
FURNITURE = [f.id for f in LAYOUT.furniture]


def go(target: str) -> Node:
    """go_to, driving around an obstacle when it meets one."""
    return fallback(action("go_to", target=target),
                    sequence(action("avoid_obstacle"), action("go_to", target=target)))


def open_all_doors(world: World) -> None:
    for door in world.state.doors:
        world.force_door(door, True)


@pytest.mark.parametrize("target", ROOMS + FURNITURE)
def test_the_robot_drives_from_the_dock_to_every_room_and_piece_of_furniture(
    world: World, target: str
) -> None:
    open_all_doors(world)
    result = run_tree(world, go(target), max_sim_seconds=90)
    assert result.status is Status.SUCCESS, result.failed
    assert world.near(target)
    if target in ROOMS:
        assert world.robot_room == target
    else:
        assert world.robot_near() == target
        assert world.robot_room == LAYOUT.furniture_by_id()[target].room
    assert world.overlaps_solid() == []


def test_a_closed_door_blocks_the_way_until_it_is_opened(world: World) -> None:
    assert world.path_doors("bathroom") == ["bathroom_door"]
    first = run_tree(world, action("go_to", target="bathroom"), max_sim_seconds=30)
    assert first.status is Status.FAILURE
    assert first.failed is not None and first.failed.feedback == "the bathroom door is closed"
    assert world.robot_room == "hallway"
    opened = run_tree(world, sequence(action("go_to", target="bathroom_door"),
                                      action("open", target="bathroom_door")), 30)
    assert opened.status is Status.SUCCESS
    assert world.path_doors("bathroom") == []
    then = run_tree(world, action("go_to", target="bathroom"), max_sim_seconds=30)
    assert then.status is Status.SUCCESS and world.robot_room == "bathroom"


def test_the_doors_on_the_way_include_the_open_ones(world: World) -> None:
    """"first close the door" on the way asks about the door the drive passes, open or not."""
    assert world.doors_on_way("bathroom") == ["bathroom_door"]
    run_tree(world, sequence(action("go_to", target="bathroom_door"),
                             action("open", target="bathroom_door")), 30)
    assert world.doors_on_way("bathroom") == ["bathroom_door"]
    assert world.path_doors("bathroom") == []


def test_a_closed_door_is_solid_even_when_the_robot_is_pushed_at_it(world: World) -> None:
    world.teleport((5.5, 4.5))  # in front of the closed bedroom door
    world.bodies.control.velocity = (0, -1.0)  # drive straight at it, no planner
    for _ in range(180):
        world.bodies.control.position = world.bodies.robot.position
        world.bodies.control.velocity = (0, -1.0)
        world.bodies.space.step(1 / 120)
    assert world.robot_room == "hallway" and world.robot_position[1] > 4.2


def test_the_box_blocks_the_way_to_the_bedroom_until_avoid_obstacle(world: World) -> None:
    box_at = world.obstacle_position("box")
    seen_ahead: list[bool] = []
    ticks: list[tuple[float, Status, str]] = []

    def watch(snap: Snapshot) -> None:
        seen_ahead.append(world.obstacle_ahead())
        ticks.append((world.time, snap.status, snap.nodes[0].feedback))

    blocked = run_tree(world, action("go_to", target="bedroom_door"), 60, on_tick=watch)
    assert blocked.status is Status.FAILURE
    assert blocked.failed is not None and blocked.failed.feedback == "blocked by box"
    assert any(seen_ahead) and not seen_ahead[0]
    # RUNNING all along, "blocked by box, waiting" for a bounded time, then FAILURE
    assert all(status is Status.RUNNING for _, status, _ in ticks[:-1])
    waiting = [when for when, _, feedback in ticks if feedback.startswith("blocked by box,")]
    assert waiting and ticks[-1][0] - waiting[0] <= BLOCKED_GIVE_UP + 0.2
    assert ticks[-1][0] - waiting[0] >= BLOCKED_GIVE_UP - 0.2
    assert all(ahead for ahead, (_, _, feedback) in zip(seen_ahead, ticks, strict=True)
               if feedback.startswith("blocked by box,"))
    ahead = run_tree(world, condition("obstacle_ahead"), 1)
    assert ahead.status is Status.SUCCESS
    assert ahead.snapshot.nodes[0].feedback == "a box is in my way"  # what it says it saw
    # the robot cannot simply bulldoze the heavy box
    assert math.dist(world.obstacle_position("box"), box_at) < 0.05
    again = run_tree(world, sequence(action("avoid_obstacle"),
                                     action("go_to", target="bedroom_door")), 60)
    assert again.status is Status.SUCCESS
    assert world.near("bedroom_door") and not world.obstacle_ahead()


def test_the_paper_pattern_retries_around_the_box_and_fetches_the_lost_phone(
    world: World,
) -> None:
    tree = sequence(
        fallback(action("go_to", target="bedroom_door"),
                 sequence(condition("obstacle_ahead"), action("avoid_obstacle"),
                          action("go_to", target="bedroom_door"))),
        action("open", target="bedroom_door"),
        action("go_to", target="bedroom"),
        action("look_for", object="phone"),
        action("go_to", target="phone"),
        action("pick", object="phone"),
        go("me"),
        action("give", object="phone"),
    )
    result = run_tree(world, tree, max_sim_seconds=200)
    assert result.status is Status.SUCCESS, result.failed
    facts = world.facts()
    assert facts["objects"]["phone"] == "user" and facts["known"]["phone"] is True
    assert facts["doors"]["bedroom_door"] == "open"
    assert facts["robot_near"] == "couch" and facts["battery"] < 100


def test_going_to_the_phone_before_seeing_it_fails_with_the_teaching_opening(
    world: World,
) -> None:
    result = run_tree(world, action("go_to", target="phone"), 10)
    assert result.status is Status.FAILURE
    assert result.failed is not None
    assert result.failed.feedback == "I don't know where the phone is"
    assert run_tree(world, condition("knows_location", object="phone"), 1).status \
        is Status.FAILURE


def test_the_phone_becomes_known_once_the_robot_sees_it(world: World) -> None:
    open_all_doors(world)
    assert not world.knows("phone")
    run_tree(world, go("bedroom_door"), 60)
    assert not world.knows("phone")  # the hallway does not see into the bedroom
    result = run_tree(world, action("go_to", target="bedroom"), 30)
    assert result.status is Status.SUCCESS
    assert world.knows("phone") and world.is_visible("phone")
    assert run_tree(world, action("go_to", target="phone"), 30).status is Status.SUCCESS


def test_driving_drains_the_battery_and_charging_restores_it(world: World) -> None:
    open_all_doors(world)
    run_tree(world, sequence(go("kitchen"), go("charging_dock")), 120)
    used = 100 - world.battery
    assert 1 < used < 20
    assert run_tree(world, condition("battery_low"), 1).status is Status.FAILURE
    world.state.battery = 15.0
    assert run_tree(world, condition("battery_low"), 1).status is Status.SUCCESS
    charged = run_tree(world, action("charge"), 30)
    assert charged.status is Status.SUCCESS and world.battery == 100.0


def test_a_drive_the_battery_cannot_finish_is_not_started(world: World) -> None:
    """With 1.5 % the robot drove 7.6 s towards the kitchen (11.5 m, 2.3 %) and stopped
    flat in the hallway: "my battery is empty", stranded half-way."""
    world.state.battery = 1.5
    start = world.robot_position
    result = run_tree(world, go("kitchen"), 60)
    assert result.failed is not None and result.failed.feedback == (
        "my battery is too low to get to the kitchen: the way needs 2.3 %, I have 1.5 %")
    assert world.robot_position == start and world.battery == 1.5
    assert run_tree(world, go("charging_dock"), 5).status is Status.SUCCESS  # 0 m: it can
    world.state.battery = 2.5
    assert run_tree(world, go("kitchen"), 60).status is Status.SUCCESS


def test_runs_are_deterministic(apartment: World) -> None:
    ends = []
    for _ in range(2):
        w = apartment.copy()
        run_tree(w, sequence(go("bedroom_door"), action("open", target="bedroom_door"),
                             go("bed")), 120)
        ends.append((w.robot_position, w.time, w.battery))
    assert ends[0] == ends[1]
    fresh = World.load("apartment", seed=0)
    run_tree(fresh, sequence(go("bedroom_door"), action("open", target="bedroom_door"),
                             go("bed")), 120)
    assert (fresh.robot_position, fresh.time, fresh.battery) == ends[0]


def test_a_copy_is_independent_of_the_original(apartment: World) -> None:
    a = apartment.copy()
    b = a.copy()
    run_tree(a, go("kitchen"), 60)
    assert a.robot_room == "kitchen" and b.robot_room == "hallway"
    assert b.time == 0 and b.robot_near() == "charging_dock"


def test_leaving_a_room_the_battery_cannot_finish_is_not_started(world: World) -> None:
    """leave_room drove on with 0.3 % (0.9 % needed) and stopped flat, "my battery is
    empty": the check every other drive makes held for it too."""
    world.state.battery = 0.3
    start = world.robot_position
    result = run_tree(world, action("leave_room", room="hallway"), 60)
    assert result.failed is not None
    assert result.failed.feedback.startswith("my battery is too low to get to the living room")
    assert world.robot_position == start and world.battery == 0.3
