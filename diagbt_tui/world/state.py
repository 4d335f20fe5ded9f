"""What changes in the world apart from the physics: the `State` of doors, devices,
containers and objects (and the clock), and the `Motion` the robot's drive is following.

Plain dataclasses, shared by `World` and the parts it holds; `initial_state(layout)` is
the state a world file describes, at time 0.

    state = initial_state(layout)
    state.doors["bedroom_door"]         # False: closed
"""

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
    #: object -> (the place it lay at or in, its room) when the robot last saw it there
    #: (at time 0: where the world file says a known thing lies)
    last_seen: dict[str, tuple[str, str]] = field(default_factory=dict)
    holding: str | None = None
    battery: float = 100.0
    visible: frozenset[str] = frozenset()
    said: list[str] = field(default_factory=list)
    blocked_by: str | None = None
    contents: dict[str, str | None] = field(default_factory=dict)  # vessel -> liquid or None
    hot: dict[str, bool] = field(default_factory=dict)  # object -> hot (else cold)
    dirty: dict[str, bool] = field(default_factory=dict)  # dish or surface -> dirty
    watered: dict[str, bool] = field(default_factory=dict)  # plant -> watered
    warming: dict[str, float] = field(default_factory=dict)  # object -> seconds heated so far
    time: float = 0.0  # simulated seconds since the world was made


def initial_state(layout: Layout) -> State:
    """The state the world file describes, at time 0."""
    return State(
        doors={d.id: d.open for d in layout.doors},
        containers={f.id: bool(f.open) for f in layout.furniture if "container" in f.categories},
        devices={**{f.id: bool(f.on) for f in layout.furniture if "device" in f.categories},
                 **{o.id: False for o in layout.objects if "device" in o.categories}},
        location={o.id: o.on if o.on is not None else o.room for o in layout.objects},
        inside={o.id: o.inside for o in layout.objects},
        positions={o.id: o.pos for o in layout.objects},
        known={o.id: o.known for o in layout.objects},
        last_seen={o.id: (o.on if o.on is not None else o.room, o.room)
                   for o in layout.objects if o.known},
        battery=layout.robot.battery,
        contents={o.id: o.holds for o in layout.objects if "vessel" in o.categories},
        hot={o.id: o.hot for o in layout.objects},
        dirty={**{o.id: o.dirty for o in layout.objects if _cleanable(o.categories)},
               **{f.id: f.dirty for f in layout.furniture if "surface" in f.categories}},
        watered={f.id: bool(f.watered) for f in layout.furniture if "plant" in f.categories},
    )


def _cleanable(categories: tuple[str, ...]) -> bool:
    return "dish" in categories
