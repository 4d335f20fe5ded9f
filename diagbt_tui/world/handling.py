"""What the robot does with things: pick, place, give, open, switch, charge and say,
each with the `can_...` check that says why it cannot (an action refused raises it).

A mixin of `World` (see `members.py` for what it uses of it)."""

from __future__ import annotations

import math

from diagbt_tui.errors import WorldError
from diagbt_tui.world import physics
from diagbt_tui.world.layout import Point, Rect
from diagbt_tui.world.members import WorldMembers

#: Metres within which the robot reaches an object from its centre.
REACH = 0.9
CHARGE_RATE = 10.0  # percent per second


class Handling(WorldMembers):
    """The robot's actions on objects, doors, containers and devices."""

    # --- manipulation -----------------------------------------------------------
    def can_pick(self, obj: str) -> str | None:
        """Why the robot cannot pick `obj` up now, or None."""
        if self.kind(obj) != "object":
            return f"{self.name(obj)} is not something I can pick up"
        held = self.state.holding
        if held == obj:
            return f"I am already holding {self.name(obj)}"
        if held is not None:
            return f"my gripper is full: I am holding {self.name(held)}"
        if self.state.location[obj] == "user":
            return f"you have {self.name(obj)}"
        if not self.is_visible(obj):
            return f"I can't see {self.name(obj)}"
        d = math.dist(self.robot_position, self.state.positions[obj])
        if d > REACH:
            return f"{self.name(obj)} is out of reach ({d:.1f} m away)"
        return None

    def pick(self, obj: str) -> None:
        _refuse_if(self.can_pick(obj))
        self.state.holding = obj
        self.state.location[obj] = "robot"
        self.state.inside[obj] = False
        self.state.positions[obj] = self.robot_position

    def can_place(self, obj: str, target: str) -> str | None:
        """Why the robot cannot put `obj` on/in `target` now, or None."""
        if self.state.holding != obj:
            return f"I am not holding {self.name(obj)}"
        kind = self.kind(target)
        if kind == "obstacle":
            return f"I can't put things on {self.name(target)}"
        if kind == "object":
            where = self.state.location[target]
            if where in ("robot", "user"):
                return f"I can't put {self.name(obj)} on {self.name(target)}"
            return self.can_place(obj, where)
        if kind == "user":
            return None if self.near(target) else "I am not near you"
        if kind == "furniture" and "container" in self._furniture[target].categories:
            if not self.state.containers[target]:
                return f"{self.name(target)} is closed"
        if not self.near(target):
            return f"I am not at {self.name(target)}"
        return None

    def place(self, obj: str, target: str) -> None:
        _refuse_if(self.can_place(obj, target))
        kind = self.kind(target)
        if kind == "object":
            target = self.state.location[target]
            kind = self.kind(target)
        self.state.holding = None
        if kind == "user":
            self.state.location[obj] = "user"
            self.state.positions[obj] = self.layout.user.pos
            return
        if kind == "furniture":
            f = self._furniture[target]
            inside = "container" in f.categories
            self.state.location[obj] = target
            self.state.inside[obj] = inside
            self.state.positions[obj] = f.rect.centre if inside else _edge_point(
                f.rect, self.robot_position)
            return
        room = target if kind == "room" else (self.robot_room or self.room_of(target) or "")
        self.state.location[obj] = room
        self.state.inside[obj] = False
        self.state.positions[obj] = self.robot_position

    def can_give(self, obj: str) -> str | None:
        return self.can_place(obj, self.layout.user.id)

    def give(self, obj: str) -> None:
        self.place(obj, self.layout.user.id)

    def can_open(self, target: str, want_open: bool = True) -> str | None:
        """Why the robot cannot open (or close) `target` now, or None."""
        verb = "open" if want_open else "close"
        if target not in self.state.doors and target not in self.state.containers:
            return f"{self.name(target)} is not something I can {verb}"
        refusal = self._already_or_far(target, self.is_open(target) == want_open,
                                       "open" if want_open else "closed")
        if refusal:
            return refusal
        if target in self.state.doors and not want_open:
            # a distance, not shapes_collide: pymunk 7 asserts on a pair that does not touch
            robot = self.bodies.robot_shape
            if self.bodies.doors[target].point_query(self.robot_position).distance < robot.radius:
                return f"I am in the way of {self.name(target)}"
        return None

    def set_open(self, target: str, want_open: bool) -> None:
        _refuse_if(self.can_open(target, want_open))
        if target in self.state.doors:
            self.state.doors[target] = want_open
            physics.set_door(self.bodies, target, want_open)
        else:
            self.state.containers[target] = want_open
        self._perceive()

    def can_switch(self, target: str, want_on: bool) -> str | None:
        if target not in self.state.devices:
            return f"{self.name(target)} is not something I can switch {'on' if want_on else 'off'}"
        return self._already_or_far(target, self.state.devices[target] == want_on,
                                    "on" if want_on else "off")

    def _already_or_far(self, target: str, already: bool, state: str) -> str | None:
        """Why a change of `target` to `state` is refused: it is so already, or it is far."""
        if already:
            return f"{self.name(target)} is already {state}"
        if not self.near(target):
            return f"I am not at {self.name(target)}"
        return None

    def switch(self, target: str, want_on: bool) -> None:
        _refuse_if(self.can_switch(target, want_on))
        self.state.devices[target] = want_on

    def dock(self) -> str | None:
        """The id of the world's dock (its thing with `categories: [dock]`), or None."""
        return next(iter(self.layout.with_category("dock")), None)

    def at_dock(self) -> bool:
        dock = self.dock()
        return dock is not None and self.near(dock)

    def not_at_dock(self) -> str:
        """Why the robot cannot charge where it is: "I am not at the charging dock"."""
        dock = self.dock()
        return f"I am not at {self.name(dock)}" if dock else "this world has no dock"

    def charge(self, seconds: float) -> None:
        self.state.battery = min(100.0, self.state.battery + CHARGE_RATE * seconds)

    def say(self, text: str) -> None:
        self.state.said.append(text)


def _edge_point(rect: Rect, near: Point) -> Point:
    """A spot on `rect`, 0.15 m inside the edge nearest to `near`."""
    x = min(max(near[0], rect.x0 + 0.15), rect.x1 - 0.15)
    y = min(max(near[1], rect.y0 + 0.15), rect.y1 - 0.15)
    return (x, y)


def _refuse_if(reason: str | None) -> None:
    """Act only when the matching `can_...` check passes; otherwise say why, as an error."""
    if reason:
        raise WorldError(reason)
