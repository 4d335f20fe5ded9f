"""What the robot sees: the objects in its room, in range and in a clear line of sight.

`look` sets `State.visible` to what is in sight now, marks each of those things as
known (the robot knows where it is) and keeps where it lay, and in which room
(`State.last_seen`): a thing moved out of sight since is looked for there first. A
thing in a closed container, with the user, or behind a wall, a closed door or an
obstacle is not in sight; what the robot holds always is.

    look(places, state, bodies)
    state.visible                       # frozenset({"remote"}) at the coffee table
    state.last_seen["remote"]           # ("coffee_table", "living_room")
"""

from __future__ import annotations

import math

from diagbt_tui.world import physics
from diagbt_tui.world.physics import Bodies
from diagbt_tui.world.places import Places
from diagbt_tui.world.state import State

#: Metres the robot sees across its room.
SIGHT_RANGE = 8.0


def look(places: Places, state: State, bodies: Bodies) -> None:
    """Update what is in sight (`state.visible`) and what is known (`state.known`)."""
    room = places.robot_room
    here = places.robot_position
    seen = set()
    for oid, where in state.location.items():
        if where == "robot":
            seen.add(oid)
            continue
        if where == "user" or room is None or places.room_of(oid) != room:
            continue
        container = places.container_of(oid)
        if container is not None and not state.containers[container]:
            continue
        pos = state.positions[oid]
        if math.dist(here, pos) > SIGHT_RANGE:
            continue
        if bodies.space.segment_query_first(here, pos, 0, physics.SIGHT_FILTER) is None:
            seen.add(oid)
    state.visible = frozenset(seen)
    for oid in seen:
        state.known[oid] = True
        where = state.location[oid]
        if where not in ("robot", "user"):
            state.last_seen[oid] = (where, places.room_of(oid) or where)
