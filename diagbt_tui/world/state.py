"""What changes in the world apart from the physics: the `State` of doors, devices,
containers and objects, and the `Motion` the robot's drive is following.

Plain dataclasses, out of `world.py` so that its mixins can import them."""

from __future__ import annotations

import math
from dataclasses import dataclass, field
from enum import StrEnum

from diagbt_tui.world.layout import Layout, Point


class MotionState(StrEnum):
    """Where the robot's drive is."""

    DRIVING = "driving"  #: following its points (or turning on the spot)
    ARRIVED = "arrived"  #: at the last point, facing where it should
    BLOCKED = "blocked"  #: no progress for a while (a closed door, a person in the way)
    FLAT = "flat"  #: the battery ran out on the way


@dataclass
class Motion:
    """What the robot's drive is doing: following points, or turning on the spot."""

    goal: str  # a person's name for where it goes ("the kitchen")
    points: list[Point]
    face: Point | None = None
    spin: float = 0.0  # radians still to turn on the spot (look_for)
    index: int = 1
    state: MotionState = MotionState.DRIVING
    best: float = math.inf
    last_progress: float = 0.0
    blocked_since: float | None = None
    blocker: str | None = None
    speed_scale: float = 1.0


@dataclass
class State:
    """Everything that changes apart from the physics."""

    doors: dict[str, bool]  # open?
    containers: dict[str, bool]  # open?
    devices: dict[str, bool]  # on?
    location: dict[str, str]  # object -> furniture id, room id, "robot" or "user"
    inside: dict[str, bool]  # object -> in (a container) rather than on
    positions: dict[str, Point]
    known: dict[str, bool]
    holding: str | None = None
    battery: float = 100.0
    visible: frozenset[str] = frozenset()
    said: list[str] = field(default_factory=list)
    blocked_by: str | None = None


def _initial_state(layout: Layout) -> State:
    return State(
        doors={d.id: d.open for d in layout.doors},
        containers={f.id: bool(f.open) for f in layout.furniture if "container" in f.categories},
        devices={f.id: bool(f.on) for f in layout.furniture if "device" in f.categories},
        location={o.id: o.on if o.on is not None else o.room for o in layout.objects},
        inside={o.id: o.inside for o in layout.objects},
        positions={o.id: o.pos for o in layout.objects},
        known={o.id: o.known for o in layout.objects},
        battery=layout.robot.battery,
    )
