"""What the dialogue needs from the world, as a Protocol (the core never imports the world).

The caller (the replay command, the TUI, tests) hands the session a real world; the
session only steps it, reads its facts and entities, and asks a few questions of it.
Optional queries (`path_doors`, `doors_on_way`, `distance`) are used when the world has them.
"""

from __future__ import annotations

from collections.abc import Mapping, Sequence
from typing import Any, Protocol

from diagbt_tui.language.entities import Entity


class DialogueWorld(Protocol):
    """The part of `diagbt_tui.world.World` the dialogue uses."""

    def step(self, dt: float) -> None: ...

    def facts(self) -> Mapping[str, Any]: ...

    def entities(self) -> Sequence[Entity]: ...

    def members(self, set_name: str) -> tuple[str, ...]:
        """The ids of a named set, for `for_each` loops (`bt.loops.SetResolver`)."""
        ...


def facts_of(world: DialogueWorld) -> dict[str, Any]:
    """The world facts as a plain dict (empty sections when the world lacks one)."""
    facts = dict(world.facts())
    for key in ("objects", "doors", "devices", "containers", "known"):
        facts.setdefault(key, {})
    return facts


def closed_doors_on_way(world: DialogueWorld, target: str) -> list[str]:
    """Closed doors on the way to `target`, nearest first (empty if the world cannot say)."""
    query = getattr(world, "path_doors", None)
    if query is None:
        return []
    try:
        doors = list(query(target))
    except Exception:  # noqa: BLE001 - an unknown target: the engine reports it
        return []
    state = facts_of(world)["doors"]
    return [d for d in doors if state.get(d) == "closed"]


def members_of(world: DialogueWorld, set_name: str) -> tuple[str, ...]:
    """A named set's ids as the world lists them for a for_each ("rooms"); none when the
    world cannot list it."""
    query = getattr(world, "members", None)
    if query is None:
        return ()
    try:
        return tuple(query(set_name))
    except LookupError:
        return ()


def doors_on_way(world: DialogueWorld, target: str) -> list[str]:
    """Every door on the way to `target`, open or closed, nearest first (the closed ones
    when the world cannot say more)."""
    query = getattr(world, "doors_on_way", None)
    if query is None:
        return closed_doors_on_way(world, target)
    try:
        return list(query(target))
    except Exception:  # noqa: BLE001 - an unknown target: no doors
        return []


def doors_between(world: DialogueWorld, start: str | None, target: str) -> list[str]:
    """Every door, open or closed, on the way from `start` (None: where the robot is) to
    `target` with every door open; none when the world cannot say or either is no place."""
    query = getattr(world, "doors_between", None)
    if query is None:
        return []
    try:
        return list(query(start, target))
    except Exception:  # noqa: BLE001 - "{room}", an unknown place: no doors
        return []


def distance_to(world: DialogueWorld, target: str) -> float | None:
    """Path length from the robot to `target`, when the world offers a way to ask."""
    for name in ("path_length", "distance_to", "distance"):
        query = getattr(world, name, None)
        if query is None:
            continue
        try:
            value = query(target)
        except Exception:  # noqa: BLE001 - no way there: order it last
            return None
        if isinstance(value, (int, float)):
            return float(value)
    return _straight_line(world, target)


def _straight_line(world: DialogueWorld, target: str) -> float | None:
    """Distance as the crow flies, from the robot to where it would go for `target`."""
    here = getattr(world, "robot_position", None)
    goal = getattr(world, "goal_point", None)
    if here is None or goal is None:
        return None
    try:
        start = here() if callable(here) else here
        point = goal(target)[0]
        return float(((point[0] - start[0]) ** 2 + (point[1] - start[1]) ** 2) ** 0.5)
    except Exception:  # noqa: BLE001 - no way to say: order it last
        return None


def near_now(world: DialogueWorld, target: str) -> bool:
    """Whether the robot is at `target` now (False when the world cannot say)."""
    query = getattr(world, "near", None)
    if query is None:
        return bool(facts_of(world).get("robot_near") == target)
    try:
        return bool(query(target))
    except Exception:  # noqa: BLE001 - an unknown target is not near
        return False


def spoken_of(world: DialogueWorld) -> list[str]:
    """What the robot said aloud so far, in order (empty if the world cannot say)."""
    query = getattr(world, "spoken", None)
    return [str(t) for t in query()] if query is not None else []


def room_links(world: DialogueWorld) -> list[tuple[str, str, str | None]]:
    """How the rooms join: (room, room, door or None for an opening); empty if the world
    cannot say (then the plan keeps the order the user gave)."""
    query = getattr(world, "room_links", None)
    if query is None:
        return []
    return [(str(a), str(b), None if d is None else str(d)) for a, b, d in query()]
