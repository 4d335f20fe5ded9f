"""Property: whatever the goals and the start, the robot never overlaps a wall, a closed
door or a piece of furniture (checked with a shape query after every physics step)."""

from __future__ import annotations

import pytest
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from diagbt_tui.world.layout import load_layout
from diagbt_tui.world.physics import DT
from diagbt_tui.world.world import World

LAYOUT = load_layout("apartment")
TARGETS = sorted(
    [r.id for r in LAYOUT.rooms] + [f.id for f in LAYOUT.furniture]
    + [d.id for d in LAYOUT.doors] + [o.id for o in LAYOUT.objects if o.known] + ["user"]
)
GOALS_PER_EXAMPLE = 10
EXAMPLES = 30  # 300 goals in all
BASE = World.load("apartment", seed=0)
STARTS = sorted(BASE.nav.graph.nodes)


def drive_checked(world: World, target: str, limit: float = 30.0) -> str:
    """Drive to `target` step by step, asserting no overlap; how the drive ended."""
    reason = world.start_go_to(target)
    if reason:
        return "refused"
    end = world.time + limit
    while world.time < end:
        world.step(DT)
        overlaps = world.overlaps_solid()
        assert overlaps == [], f"overlaps {overlaps} at {world.robot_position} going to {target}"
        m = world.motion
        assert m is not None
        if m.state == "arrived":
            return "arrived"
        if m.state == "blocked" and m.blocked_since is not None and \
                world.time - m.blocked_since > 3.0:
            blocker = world.blocked_by
            if blocker in world.bodies.obstacles:  # what avoid_obstacle does
                world.driving.learn_obstacle(blocker)
            world.driving.start_back_off(0.5)
            world.advance(1.0)
            return "blocked"
    world.stop()
    return "timeout"


@pytest.mark.slow
@settings(max_examples=EXAMPLES, derandomize=True, deadline=None, database=None,
          suppress_health_check=[HealthCheck.too_slow])
@given(
    start=st.sampled_from(STARTS),
    goals=st.lists(st.sampled_from(TARGETS), min_size=GOALS_PER_EXAMPLE,
                   max_size=GOALS_PER_EXAMPLE),
    doors=st.lists(st.sampled_from([True, True, True, False]), min_size=len(LAYOUT.doors),
                   max_size=len(LAYOUT.doors)),
)
def test_the_robot_never_overlaps_walls_closed_doors_or_furniture(
    start: tuple[float, float], goals: list[str], doors: list[bool]
) -> None:
    world = BASE.copy()
    for door, is_open in zip(LAYOUT.doors, doors, strict=True):
        world.force_door(door.id, is_open)
    world.teleport(start)
    outcomes = [drive_checked(world, goal) for goal in goals]
    assert "timeout" not in outcomes, list(zip(goals, outcomes, strict=True))
    assert world.overlaps_solid() == []


def test_the_overlap_check_sees_furniture_walls_and_closed_doors() -> None:
    world = BASE.copy()
    world.teleport((2.7, 8.0))  # on the kitchen table
    assert world.overlaps_solid() == ["kitchen_table"]
    world.teleport((5.5, 4.05))  # in the closed bedroom doorway
    assert world.overlaps_solid() == ["bedroom_door"]
    world.teleport((3.0, 4.0))  # across the hallway/bedroom wall
    assert world.overlaps_solid() == ["wall"]
    world.teleport((3.0, 5.0))
    assert world.overlaps_solid() == []
