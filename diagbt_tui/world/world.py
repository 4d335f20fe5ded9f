"""The World: one facade over the apartment's physics, state, perception and queries.

Everyone else talks to this class only: the behaviours start and watch motions and
actions through it, the dialogue checks preconditions with `check`, the TUI draws
`view()`, `diagbt run` prints `facts()`. Time advances only through `step`/`advance`
(fixed 1/60 s physics steps with substeps), so a run is deterministic. Driving lives in
`driving.py` and actions on things in `handling.py` (mixins of `World`); the state it
keeps is in `state.py`.

    world = World.load("apartment", seed=0)
    world.start_go_to("kitchen")      # or None + a reason via can_go_to
    world.advance(5.0)
    world.facts()["robot_room"]
"""

from __future__ import annotations

import copy
import math
import random
from pathlib import Path
from typing import Any

from diagbt_tui.errors import FileFormatError, WorldError
from diagbt_tui.language.entities import Entity
from diagbt_tui.world import physics, sets
from diagbt_tui.world.driving import DRAIN_PER_METRE, Driving
from diagbt_tui.world.handling import REACH, Handling
from diagbt_tui.world.layout import Layout, Point, Thing, entities, load_layout, source_line

__all__ = ["World", "WorldView", "RobotView", "Motion", "State"]
from diagbt_tui.world.navigation import Navigator
from diagbt_tui.world.physics import DT, SUBSTEPS, Bodies
from diagbt_tui.world.preconditions import evaluate
from diagbt_tui.world.state import Motion, State, _initial_state
from diagbt_tui.world.view import RobotView, WorldView, snapshot

#: Metres from a piece of furniture's edge (or a door's middle) that count as "near".
NEAR_FURNITURE = 0.62
NEAR_DOOR = 1.0
SIGHT_RANGE = 8.0
#: Below this battery percent the battery is low (the drain per metre is driving's).
BATTERY_LOW = 20.0
PERCEIVE_EVERY = 0.1
USER_WORDS = ("user", "me", "to me", "you")


class World(Driving, Handling):
    """The apartment, the robot in it, and what the robot knows."""

    def __init__(self, layout: Layout, seed: int = 0) -> None:
        self.layout = layout
        self.seed = seed
        self.rng = random.Random(seed)  # for callers that need a seeded choice (random goals)
        self.time = 0.0
        self._furniture = layout.furniture_by_id()
        self._objects: dict[str, Thing] = {o.id: o for o in layout.objects}
        self._doors = {d.id: d for d in layout.doors}
        self._rooms = {r.id: r for r in layout.rooms}
        self._obstacles = {o.id: o for o in layout.obstacles}
        start = self._furniture[layout.robot.start].approach
        self.bodies: Bodies = physics.build_space(layout, start)
        self.nav = Navigator(layout, self.bodies.space, layout.robot.radius).build()
        self._check_fit()
        self.state = _initial_state(layout)
        self.motion: Motion | None = None
        self._last_pos: Point = start
        self._next_perceive = 0.0
        self._accumulator = 0.0
        self._face(self._furniture[layout.robot.start].rect.centre, instant=True)
        self._perceive()

    # --- construction -----------------------------------------------------------
    def _check_fit(self) -> None:
        """Every room centre and furniture approach must have room for the robot."""
        lay = self.layout
        places = [(f"the centre of room {r.id!r}", r.centre, source_line(lay, "rooms", r.id))
                  for r in lay.rooms]
        places += [(f"the front of {f.id!r}", f.approach, source_line(lay, "furniture", f.id))
                   for f in lay.furniture]
        for what, point, line in places:
            if not self.nav.fits(point):
                raise FileFormatError(lay.path, f"the robot does not fit at {what} "
                                      f"({point[0]:g}, {point[1]:g}); diagbt world check "
                                      "FILE says what is in the way", line)

    def reach_problem(self) -> str | None:
        """The first place the robot cannot reach with the doors open ("the oven blocks
        the kitchen side of kitchen_door", with the file and line), or None: what
        `diagbt world check` reports, said when a session starts (`world/check.py`)."""
        from diagbt_tui.world.check import check_layout

        error = check_layout(self.layout, self.nav, self.bodies).error
        return None if error is None else str(error)

    @classmethod
    def load(cls, name_or_path: str | Path = "apartment", seed: int = 0) -> World:
        """The world of a world file (by name or path), at time 0."""
        return cls(load_layout(name_or_path), seed)

    def copy(self) -> World:
        """An independent copy (physics included) for resets and test fixtures."""
        memo: dict[int, Any] = {id(self.layout): self.layout, id(self.nav.graph): self.nav.graph}
        clone = copy.deepcopy(self, memo)
        return clone

    # --- time -------------------------------------------------------------------
    def step(self, dt: float = DT) -> None:
        """Advance by `dt` seconds in fixed physics steps (remainders carry over)."""
        self._accumulator += dt
        while self._accumulator >= DT - 1e-9:
            self._accumulator -= DT
            self._physics_step()

    def clock(self) -> float:
        """The simulated time in seconds: the engine's clock for timeouts."""
        return self.time

    def advance(self, sim_seconds: float) -> None:
        """Advance the simulation by `sim_seconds`."""
        self.step(sim_seconds)

    def _physics_step(self) -> None:
        self._control()
        for _ in range(SUBSTEPS):
            self.bodies.space.step(DT / SUBSTEPS)
        self.time += DT
        pos = self.robot_position
        moved = math.dist(pos, self._last_pos)
        self._last_pos = pos
        self.state.battery = max(0.0, self.state.battery - moved * DRAIN_PER_METRE)
        if self.state.holding:
            self.state.positions[self.state.holding] = pos
        if self.time >= self._next_perceive:
            self._next_perceive = self.time + PERCEIVE_EVERY
            self._perceive()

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

    @property
    def battery(self) -> float:
        return self.state.battery

    @property
    def holding(self) -> str | None:
        return self.state.holding

    def teleport(self, point: Point) -> None:
        """Put the robot somewhere (tests and scenario set-up only)."""
        self.stop()
        self.bodies.robot.position = point
        self.bodies.robot.velocity = (0, 0)
        self.bodies.control.position = point
        self._last_pos = point
        self.bodies.space.reindex_shapes_for_body(self.bodies.robot)
        self._perceive()

    def force_door(self, door: str, is_open: bool) -> None:
        """Open or close a door without the robot (scenario set-up and tests only)."""
        if door not in self.state.doors:
            raise WorldError(f"{self.name(door)} is not a door")
        self.state.doors[door] = is_open
        physics.set_door(self.bodies, door, is_open)
        self._perceive()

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
        return {*self._rooms, *self._doors, *self._furniture, *self._objects,
                *self._obstacles, self.layout.user.id}

    def kind(self, eid: str) -> str:
        """room, door, furniture, object, obstacle or user."""
        for kind, group in (("room", self._rooms), ("door", self._doors),
                            ("furniture", self._furniture), ("object", self._objects),
                            ("obstacle", self._obstacles)):
            if eid in group:
                return kind
        if eid == self.layout.user.id:
            return "user"
        raise WorldError(f"there is no {eid!r} in this world")

    def name(self, eid: str) -> str:
        """How a person calls it: "the red mug", "you"."""
        if eid == self.layout.user.id:
            return "you"
        for group in (self._rooms, self._doors, self._furniture, self._objects, self._obstacles):
            if eid in group:
                return f"the {group[eid].name}"  # type: ignore[attr-defined]
        return eid

    # --- queries ----------------------------------------------------------------
    def room_of(self, eid: str) -> str | None:
        """The room a thing is in (an object held: the robot's room; given: the user's)."""
        kind = self.kind(eid)
        if kind == "room":
            return eid
        if kind == "door":
            return self._doors[eid].between[0]
        if kind == "furniture":
            return self._furniture[eid].room
        if kind == "user":
            return self._furniture[self.layout.user.on].room
        if kind == "obstacle":
            return self.layout.room_at(*self.obstacle_position(eid))
        where = self.state.location[eid]
        if where == "robot":
            return self.robot_room
        if where == "user":
            return self.room_of(self.layout.user.id)
        if where in self._rooms:
            return where
        return self._furniture[where].room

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


    def near(self, eid: str) -> bool:
        """Whether the robot is at `eid`: in the room, next to furniture, within reach..."""
        x, y = self.robot_position
        kind = self.kind(eid)
        if kind == "room":
            return self.robot_room == eid
        if kind == "furniture":
            return self._furniture[eid].rect.distance(x, y) <= NEAR_FURNITURE
        if kind == "door":
            return math.dist((x, y), self._doors[eid].centre) <= NEAR_DOOR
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

    def registry(self) -> Any:
        """A fresh `diagbt_tui.bt.registry.Registry` with every primitive bound to this world."""
        from diagbt_tui.bt.registry import Registry
        from diagbt_tui.world.behaviours import register_primitives

        return register_primitives(self, Registry())


    # --- perception -------------------------------------------------------------
    def _perceive(self) -> None:
        room = self.robot_room
        here = self.robot_position
        seen = set()
        for oid, where in self.state.location.items():
            if where == "robot":
                seen.add(oid)
                continue
            if where == "user" or room is None or self.room_of(oid) != room:
                continue
            container = self.container_of(oid)
            if container is not None and not self.state.containers[container]:
                continue
            pos = self.state.positions[oid]
            if math.dist(here, pos) > SIGHT_RANGE:
                continue
            if self.bodies.space.segment_query_first(here, pos, 0, physics.SIGHT_FILTER) is None:
                seen.add(oid)
        self.state.visible = frozenset(seen)
        for oid in seen:
            self.state.known[oid] = True

    # --- preconditions (for the dialogue) ---------------------------------------
    def check(self, expression: str, args: dict[str, Any]) -> tuple[bool, str]:
        """Evaluate a precondition of skills/primitives.yaml: (holds, why not)."""
        name, _, rest = expression.partition("(")
        name = name.strip()
        param = rest.rstrip(")").strip()
        value = args.get(param) if param else None
        try:
            target = self.resolve(str(value)) if value is not None else None
            return evaluate(self, name, target)
        except WorldError as err:
            return False, str(err)

    # --- reports ----------------------------------------------------------------
    def facts(self) -> dict[str, Any]:
        """The world as `diagbt run --json` reports it."""
        s = self.state
        return {
            "robot_room": self.robot_room,
            "robot_near": self.robot_near(),
            "holding": s.holding,
            "battery": round(s.battery, 1),
            "objects": dict(s.location),
            "doors": {d: "open" if v else "closed" for d, v in s.doors.items()},
            "devices": {d: "on" if v else "off" for d, v in s.devices.items()},
            "containers": {c: "open" if v else "closed" for c, v in s.containers.items()},
            "known": dict(s.known),
        }

    def spoken(self) -> list[str]:
        """What the robot said aloud so far (say, report_seen), in order."""
        return list(self.state.said)

    def view(self) -> WorldView:
        """A plain snapshot for drawing (see `view.WorldView`)."""
        return snapshot(self)

    def overlaps_solid(self, tolerance: float = 0.02) -> list[str]:
        """What the robot's body overlaps, deeper than `tolerance` metres, among walls,
        closed doors and furniture: ids ("wall" for a wall). Empty when it is clear."""
        shape = self.bodies.robot_shape
        here = self.robot_position
        names = {id(s): fid for fid, s in self.bodies.furniture.items()}
        names.update({id(s): did for did, s in self.bodies.doors.items()})
        out = []
        for hit in self.bodies.space.bb_query(shape.bb, physics.SOLID_FILTER):
            if hit.point_query(here).distance < shape.radius - tolerance:
                out.append(names.get(id(hit), "wall"))
        return out
