"""What the dialogue uses of the world, as a complete Protocol (the core never imports
the world package).

The caller (the replay command, the TUI, tests) hands the session a real world
(`diagbt_tui.world.World`); the dialogue steps it, reads its facts and entities, and asks
it the questions below, nothing else. The helpers turn a question the world cannot
answer for a target (an unknown place, no way there) into "none":

    doors_on_way(world, "bedroom")       # ["bedroom_door"]: every door the way passes
    closed_doors_on_way(world, "pantry")  # [] when the way is open or there is none
"""

from __future__ import annotations

from collections.abc import Mapping, Sequence
from typing import Any, Protocol

from diagbt_tui.bt.registry import Registry
from diagbt_tui.language.entities import Entity


class DialogueWorld(Protocol):
    """The part of `diagbt_tui.world.World` the dialogue uses."""

    def step(self, dt: float) -> None:
        """Advance the simulation by `dt` seconds."""
        ...

    def facts(self) -> Mapping[str, Any]:
        """What holds now: objects, doors, devices, containers, robot_room, holding..."""
        ...

    def entities(self) -> Sequence[Entity]:
        """Every thing, place and person, with names and categories."""
        ...

    def registry(self) -> Registry:
        """A fresh registry with every primitive bound to this world."""
        ...

    def members(self, set_name: str) -> tuple[str, ...]:
        """The ids of a named set, for `for_each` loops (`bt.loops.SetResolver`)."""
        ...

    def path_doors(self, target: str) -> list[str]:
        """The closed doors on the robot's way to `target`."""
        ...

    def doors_on_way(self, target: str) -> list[str]:
        """Every door, open or closed, on the robot's way to `target`, in order."""
        ...

    def doors_between(self, start: str | None, target: str) -> list[str]:
        """Every door on the way from `start` (None: the robot) to `target` with every
        door open, in order; an error for an unknown place."""
        ...

    def path_length(self, target: str) -> float:
        """Metres of the way to `target`; an error when there is no way."""
        ...

    def near(self, eid: str) -> bool:
        """Whether the robot is at `eid` now."""
        ...

    def is_visible(self, obj: str) -> bool:
        """Whether the robot sees `obj` now."""
        ...

    def room_links(self) -> list[tuple[str, str, str | None]]:
        """How the rooms join: (room, room, door or None for an opening)."""
        ...

    def spoken(self) -> list[str]:
        """What the robot said aloud so far, in order."""
        ...

    def reach_problem(self) -> str | None:
        """The first place the robot cannot reach, or None."""
        ...


def facts_of(world: DialogueWorld) -> dict[str, Any]:
    """The world facts as a plain dict (empty sections when the world lacks one)."""
    facts = dict(world.facts())
    for key in ("objects", "doors", "devices", "containers", "known"):
        facts.setdefault(key, {})
    return facts


def closed_doors_on_way(world: DialogueWorld, target: str) -> list[str]:
    """Closed doors on the way to `target`, nearest first (none for an unknown target)."""
    try:
        doors = list(world.path_doors(target))
    except Exception:  # noqa: BLE001 - an unknown target: the engine reports it
        return []
    state = facts_of(world)["doors"]
    return [d for d in doors if state.get(d) == "closed"]


def members_of(world: DialogueWorld, set_name: str) -> tuple[str, ...]:
    """A named set's ids as the world lists them for a for_each ("rooms"); none for a
    set the world does not know."""
    try:
        return tuple(world.members(set_name))
    except LookupError:
        return ()


def doors_on_way(world: DialogueWorld, target: str) -> list[str]:
    """Every door on the way to `target`, open or closed, nearest first."""
    try:
        return list(world.doors_on_way(target))
    except Exception:  # noqa: BLE001 - an unknown target: no doors
        return []


def doors_between(world: DialogueWorld, start: str | None, target: str) -> list[str]:
    """Every door, open or closed, on the way from `start` (None: where the robot is) to
    `target` with every door open; none when either is no place."""
    try:
        return list(world.doors_between(start, target))
    except Exception:  # noqa: BLE001 - "{room}", an unknown place: no doors
        return []


def distance_to(world: DialogueWorld, target: str) -> float | None:
    """Path length from the robot to `target`; None when there is no way there."""
    try:
        return float(world.path_length(target))
    except Exception:  # noqa: BLE001 - no way there: order it last
        return None


def near_now(world: DialogueWorld, target: str) -> bool:
    """Whether the robot is at `target` now (an unknown target is not near)."""
    try:
        return bool(world.near(target))
    except Exception:  # noqa: BLE001 - an unknown target is not near
        return False


def spoken_of(world: DialogueWorld) -> list[str]:
    """What the robot said aloud so far, in order."""
    return [str(t) for t in world.spoken()]


def room_links(world: DialogueWorld) -> list[tuple[str, str, str | None]]:
    """How the rooms join: (room, room, door or None for an opening)."""
    return [(str(a), str(b), None if d is None else str(d)) for a, b, d in world.room_links()]
