"""What the robot does with things: pick, place, give, open, switch, charge and say,
each with the `can_...` check that says why it cannot; an action refused raises that
reason as a `WorldError` and changes nothing.

    handling = Handling(layout, places, state, bodies)
    handling.can_pick("red_mug")        # "I can't see the red mug" (None: it can)
    handling.pick("red_mug")            # raises WorldError("I can't see the red mug")
"""

from __future__ import annotations

import math

from diagbt_tui.errors import WorldError
from diagbt_tui.world import physics
from diagbt_tui.world.layout import Layout, Point, Rect
from diagbt_tui.world.physics import Bodies
from diagbt_tui.world.places import REACH, Places
from diagbt_tui.world.sight import look
from diagbt_tui.world.state import State

CHARGE_RATE = 10.0  # percent per second


class Handling:
    """The robot's actions on objects, doors, containers and devices."""

    def __init__(self, layout: Layout, places: Places, state: State, bodies: Bodies) -> None:
        self.layout = layout
        self.places = places
        self.state = state
        self.bodies = bodies

    # --- manipulation -----------------------------------------------------------
    def can_pick(self, obj: str) -> str | None:
        """Why the robot cannot pick `obj` up now, or None."""
        if self.places.kind(obj) != "object":
            return f"{self.places.name(obj)} is not something I can pick up"
        held = self.state.holding
        if held == obj:
            return f"I am already holding {self.places.name(obj)}"
        if held is not None:
            return f"my gripper is full: I am holding {self.places.name(held)}"
        if self.state.location[obj] == "user":
            return f"you have {self.places.name(obj)}"
        if not self.places.is_visible(obj):
            return f"I can't see {self.places.name(obj)}"
        d = math.dist(self.places.robot_position, self.state.positions[obj])
        if d > REACH:
            return f"{self.places.name(obj)} is out of reach ({d:.1f} m away)"
        return None

    def pick(self, obj: str) -> None:
        refuse_if(self.can_pick(obj))
        self.state.holding = obj
        self.state.location[obj] = "robot"
        self.state.inside[obj] = False
        self.state.positions[obj] = self.places.robot_position

    def can_place(self, obj: str, target: str) -> str | None:
        """Why the robot cannot put `obj` on/in `target` now, or None."""
        refusal = self.places.why_not_holding(obj)
        if refusal:
            return refusal
        kind = self.places.kind(target)
        if kind == "obstacle":
            return f"I can't put things on {self.places.name(target)}"
        if kind == "object":
            where = self.state.location[target]
            if where in ("robot", "user"):
                return f"I can't put {self.places.name(obj)} on {self.places.name(target)}"
            return self.can_place(obj, where)
        if kind == "user":
            return None if self.places.near(target) else "I am not near you"
        if kind == "furniture" and "container" in self.places.furniture[target].categories:
            if not self.state.containers[target]:
                return f"{self.places.name(target)} is closed"
        return self.places.why_not_at(target)

    def place(self, obj: str, target: str) -> None:
        refuse_if(self.can_place(obj, target))
        kind = self.places.kind(target)
        if kind == "object":
            target = self.state.location[target]
            kind = self.places.kind(target)
        self.state.holding = None
        if kind == "user":
            self.state.location[obj] = "user"
            self.state.positions[obj] = self.layout.user.pos
            return
        if kind == "furniture":
            f = self.places.furniture[target]
            inside = "container" in f.categories
            self.state.location[obj] = target
            self.state.inside[obj] = inside
            self.state.positions[obj] = f.rect.centre if inside else edge_point(
                f.rect, self.places.robot_position)
            self.state.last_seen[obj] = (target, f.room)  # it saw where it put it
            return
        room = target if kind == "room" else (
            self.places.robot_room or self.places.room_of(target) or "")
        self.state.location[obj] = room
        self.state.inside[obj] = False
        self.state.positions[obj] = self.places.robot_position
        self.state.last_seen[obj] = (room, room)

    def can_give(self, obj: str) -> str | None:
        return self.can_place(obj, self.layout.user.id)

    def give(self, obj: str) -> None:
        self.place(obj, self.layout.user.id)

    def can_open(self, target: str, want_open: bool = True) -> str | None:
        """Why the robot cannot open (or close) `target` now, or None."""
        verb = "open" if want_open else "close"
        if target not in self.state.doors and target not in self.state.containers:
            return f"{self.places.name(target)} is not something I can {verb}"
        refusal = self._already_or_far(target, self.places.is_open(target) == want_open,
                                       "open" if want_open else "closed")
        if refusal:
            return refusal
        if target in self.state.doors and not want_open:
            # a distance, not shapes_collide: pymunk 7 asserts on a pair that does not touch
            robot = self.bodies.robot_shape
            gap = self.bodies.doors[target].point_query(self.places.robot_position).distance
            if gap < robot.radius:
                return f"I am in the way of {self.places.name(target)}"
        return None

    def set_open(self, target: str, want_open: bool) -> None:
        refuse_if(self.can_open(target, want_open))
        if target in self.state.doors:
            self.state.doors[target] = want_open
            physics.set_door(self.bodies, target, want_open)
        else:
            self.state.containers[target] = want_open
        look(self.places, self.state, self.bodies)

    def can_switch(self, target: str, want_on: bool) -> str | None:
        if target not in self.state.devices:
            word = "on" if want_on else "off"
            return f"{self.places.name(target)} is not something I can switch {word}"
        if want_on and target in self.state.contents and self.state.contents[target] is None:
            return f"{self.places.name(target)} is empty"  # a kettle boils water, not air
        return self._already_or_far(target, self.state.devices[target] == want_on,
                                    "on" if want_on else "off")

    def _already_or_far(self, target: str, already: bool, state: str) -> str | None:
        """Why a change of `target` to `state` is refused: it is so already, or it is far."""
        if already:
            return f"{self.places.name(target)} is already {state}"
        return self.places.why_not_at(target)

    def switch(self, target: str, want_on: bool) -> None:
        refuse_if(self.can_switch(target, want_on))
        self.state.devices[target] = want_on

    def dock(self) -> str | None:
        """The id of the world's dock (its thing with `categories: [dock]`), or None."""
        return next(iter(self.layout.with_category("dock")), None)

    def at_dock(self) -> bool:
        dock = self.dock()
        return dock is not None and self.places.near(dock)

    def not_at_dock(self) -> str:
        """Why the robot cannot charge where it is: "I am not at the charging dock"."""
        dock = self.dock()
        return f"I am not at {self.places.name(dock)}" if dock else "this world has no dock"

    def charge(self, seconds: float) -> None:
        self.state.battery = min(100.0, self.state.battery + CHARGE_RATE * seconds)

    def say(self, text: str) -> None:
        self.state.said.append(text)


def edge_point(rect: Rect, near: Point) -> Point:
    """A spot on `rect`, 0.15 m inside the edge nearest to `near`."""
    x = min(max(near[0], rect.x0 + 0.15), rect.x1 - 0.15)
    y = min(max(near[1], rect.y0 + 0.15), rect.y1 - 0.15)
    return (x, y)


def refuse_if(reason: str | None) -> None:
    """Act only when the matching `can_...` check passes; otherwise say why, as an error."""
    if reason:
        raise WorldError(reason)
