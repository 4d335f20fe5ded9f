"""What each thing of a world is and where it is now: kinds, names, rooms, nearness.

`Places` answers every question about the world's things that changes nothing: what an
id is ("door"), what a person calls it ("the kitchen door"), which room it is in, whether
the robot is at it, where the robot is. It reads the world's `State` and the robot's
pymunk body, both of which `World` owns and changes; the driving, handling and chores
parts ask it before they act.

    places = Places(layout, state, bodies)
    places.kind("kitchen_door")         # "door"
    places.why_not_at("sink")           # "I am not at the sink", or None when it is
"""

from __future__ import annotations

import math

from diagbt_tui.errors import WorldError
from diagbt_tui.language.entities import Entity
from diagbt_tui.world import sets
from diagbt_tui.world.layout import Layout, Point, entities
from diagbt_tui.world.physics import Bodies
from diagbt_tui.world.state import State

#: Metres from a piece of furniture's edge (or a door's middle) that count as "near".
NEAR_FURNITURE = 0.62
NEAR_DOOR = 1.0
#: Metres within which the robot reaches an object from its centre.
REACH = 0.9
USER_WORDS = ("user", "me", "to me", "you")


class Places:
    """The world's things by id (`rooms`, `doors`, `furniture`, `objects`, `obstacles`)
    and the questions about them that change nothing."""

    def __init__(self, layout: Layout, state: State, bodies: Bodies) -> None:
        self.layout = layout
        self.state = state
        self.bodies = bodies
        self.furniture = layout.furniture_by_id()
        self.objects = {o.id: o for o in layout.objects}
        self.doors = {d.id: d for d in layout.doors}
        self.rooms = {r.id: r for r in layout.rooms}
        self.obstacles = {o.id: o for o in layout.obstacles}

    # --- the robot --------------------------------------------------------------
    @property
    def robot_position(self) -> Point:
        p = self.bodies.robot.position
        return (float(p.x), float(p.y))

    @property
    def robot_heading(self) -> float:
        return float(self.bodies.robot.angle)

    @property
    def robot_room(self) -> str | None:
        return self.layout.room_at(*self.robot_position)

    # --- entities and names -----------------------------------------------------
    def entities(self) -> list[Entity]:
        """Every nameable thing, as the language layer grounds words against."""
        known = self.state.known
        out = []
        for e in entities(self.layout):
            if e.kind == "object":
                room = self.room_of(e.id) if known.get(e.id, True) else None
                e = Entity(e.id, e.name, e.kind, e.aliases, e.categories, room)
            out.append(e)
        return out

    def resolve(self, word: str) -> str:
        """The entity id a tree argument names: an id, "me", or a unique display name."""
        w = str(word).strip().lower()
        if w in USER_WORDS:
            return self.layout.user.id
        ids = self._all_ids()
        if w in ids:
            return w
        under = w.replace(" ", "_")
        if under in ids:
            return under
        matches = [e.id for e in entities(self.layout) if e.name.lower() == w]
        if len(matches) == 1:
            return matches[0]
        raise WorldError(f"there is no {word!r} in this world")

    def members(self, set_name: str) -> tuple[str, ...]:
        """A named set's ids for a for_each (`rooms`, `things_at:kitchen_table`, ...), in
        the order world/sets.py documents; LookupError for an unknown set."""
        return sets.members(self.layout, self.location, set_name)

    def _all_ids(self) -> set[str]:
        return {*self.rooms, *self.doors, *self.furniture, *self.objects,
                *self.obstacles, self.layout.user.id}

    def kind(self, eid: str) -> str:
        """room, door, furniture, object, obstacle or user."""
        for kind, group in (("room", self.rooms), ("door", self.doors),
                            ("furniture", self.furniture), ("object", self.objects),
                            ("obstacle", self.obstacles)):
            if eid in group:
                return kind
        if eid == self.layout.user.id:
            return "user"
        raise WorldError(f"there is no {eid!r} in this world")

    def name(self, eid: str) -> str:
        """How a person calls it: "the red mug", "you"."""
        if eid == self.layout.user.id:
            return "you"
        for group in (self.rooms, self.doors, self.furniture, self.objects, self.obstacles):
            if eid in group:
                return f"the {group[eid].name}"  # type: ignore[attr-defined]
        return eid

    def categories(self, eid: str) -> tuple[str, ...]:
        """The world file's categories of a thing (none for rooms, doors, the user)."""
        thing = self.furniture.get(eid) or self.objects.get(eid)
        return thing.categories if thing is not None else ()

    def with_category(self, category: str) -> list[str]:
        """The ids of the furniture and objects of a category, in file order."""
        return list(self.layout.with_category(category))

    # --- where things are -------------------------------------------------------
    def room_of(self, eid: str) -> str | None:
        """The room a thing is in (an object held: the robot's room; given: the user's)."""
        kind = self.kind(eid)
        if kind == "room":
            return eid
        if kind == "door":
            return self.doors[eid].between[0]
        if kind == "furniture":
            return self.furniture[eid].room
        if kind == "user":
            return self.furniture[self.layout.user.on].room
        if kind == "obstacle":
            return self.layout.room_at(*self.obstacle_position(eid))
        where = self.state.location[eid]
        if where == "robot":
            return self.robot_room
        if where == "user":
            return self.room_of(self.layout.user.id)
        if where in self.rooms:
            return where
        return self.furniture[where].room

    def room_links(self) -> list[tuple[str, str, str | None]]:
        """How rooms join: (room, room, door id), the door None for a doorless opening; the
        dialogue orders "close all the doors" by it (no closed door to pass again)."""
        links: list[tuple[str, str, str | None]] = [
            (*d.between, d.id) for d in self.layout.doors]
        return links + [(*o.between, None) for o in self.layout.openings]

    def knows(self, obj: str) -> bool:
        """Whether the robot knows where `obj` is (everything but objects it has not seen)."""
        return self.kind(obj) != "object" or self.state.known[obj]

    def is_open(self, eid: str) -> bool:
        if eid in self.state.doors:
            return self.state.doors[eid]
        if eid in self.state.containers:
            return self.state.containers[eid]
        raise WorldError(f"{self.name(eid)} is not a door or a container")

    def is_on(self, eid: str) -> bool:
        if eid in self.state.devices:
            return self.state.devices[eid]
        raise WorldError(f"{self.name(eid)} is not something that switches on")

    def is_visible(self, obj: str) -> bool:
        return obj in self.state.visible

    def container_of(self, obj: str) -> str | None:
        """The container an object is in, if it is inside one."""
        if self.state.inside.get(obj):
            return self.state.location[obj]
        return None

    def location(self, obj: str) -> str:
        """Where an object is: furniture id, room id, "robot" or "user"."""
        return self.state.location[obj]

    def obstacle_position(self, oid: str) -> Point:
        body = self.bodies.obstacles[oid].body
        assert body is not None
        p = body.position
        return (float(p.x), float(p.y))

    def object_position(self, obj: str) -> Point:
        return self.state.positions[obj]

    def object_on(self, obj: str, target: str) -> bool:
        """Whether `obj` is on or in `target` (furniture), in a room, held, or with the user."""
        target = self.resolve(target)
        where = self.state.location[obj]
        kind = self.kind(target)
        if kind == "room":
            return self.room_of(obj) == target
        if kind == "user":
            return where == "user"
        if kind == "object":
            return where == self.state.location[target] and where not in ("robot", "user")
        return where == target

    # --- the robot and the things near it ---------------------------------------
    def near(self, eid: str) -> bool:
        """Whether the robot is at `eid`: in the room, next to furniture, within reach..."""
        x, y = self.robot_position
        kind = self.kind(eid)
        if kind == "room":
            return self.robot_room == eid
        if kind == "furniture":
            return self.furniture[eid].rect.distance(x, y) <= NEAR_FURNITURE
        if kind == "door":
            return math.dist((x, y), self.doors[eid].centre) <= NEAR_DOOR
        if kind == "user":
            return self.near(self.layout.user.on)
        if kind == "obstacle":
            return self.bodies.obstacles[eid].point_query((x, y)).distance <= 0.6
        where = self.state.location[eid]
        if where == "robot":
            return True
        if where == "user":
            return self.near(self.layout.user.id)
        return math.dist((x, y), self.state.positions[eid]) <= REACH

    def robot_near(self) -> str | None:
        """The furniture (else door) the robot is at: the one whose approach point is nearest."""
        x, y = self.robot_position
        best: tuple[float, str] | None = None
        for f in self.layout.furniture:
            if f.rect.distance(x, y) <= NEAR_FURNITURE:
                d = math.dist((x, y), f.approach)
                if best is None or d < best[0]:
                    best = (d, f.id)
        if best is not None:
            return best[1]
        for door in self.layout.doors:
            d = math.dist((x, y), door.centre)
            if d <= NEAR_DOOR and (best is None or d < best[0]):
                best = (d, door.id)
        return best[1] if best else None

    def why_not_at(self, eid: str) -> str | None:
        """Why an action at `eid` must wait: "I am not at the sink"; None when it is near."""
        return None if self.near(eid) else f"I am not at {self.name(eid)}"

    def why_not_holding(self, obj: str) -> str | None:
        """Why an action on `obj` in hand cannot be done: "I am not holding the cup", or None."""
        return None if self.state.holding == obj else f"I am not holding {self.name(obj)}"
