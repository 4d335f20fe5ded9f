"""The World: one facade over the apartment's physics, state, perception and queries.

Everyone else talks to this class only: the behaviours start and watch motions and
actions through it, the dialogue checks preconditions with `check`, the TUI draws
`view()`, `diagbt run` prints `facts()`. Time advances only through `step`/`advance`
(fixed 1/60 s physics steps with substeps), so a run is deterministic.

    world = World.load("apartment", seed=0)
    world.start_go_to("kitchen")      # or None + a reason via can_go_to
    world.advance(5.0)
    world.facts()["robot_room"]
"""

from __future__ import annotations

import copy
import math
import random
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

from diagbt_tui.errors import WorldError
from diagbt_tui.language.entities import Entity
from diagbt_tui.world import physics
from diagbt_tui.world.layout import Layout, Point, Rect, Thing, entities, front_point, load_layout

__all__ = ["World", "WorldView", "RobotView", "Motion", "State"]
from diagbt_tui.world.navigation import Navigator, Plan
from diagbt_tui.world.physics import DT, SUBSTEPS, Bodies
from diagbt_tui.world.preconditions import evaluate
from diagbt_tui.world.view import RobotView, WorldView, snapshot

#: Metres within which the robot reaches an object from its centre.
REACH = 0.9
#: Metres from a piece of furniture's edge (or a door's middle) that count as "near".
NEAR_FURNITURE = 0.62
NEAR_DOOR = 1.0
SIGHT_RANGE = 8.0
#: Battery percent used per metre driven; below LOW the battery is low.
DRAIN_PER_METRE = 0.2
BATTERY_LOW = 20.0
CHARGE_RATE = 10.0  # percent per second
#: Seconds without progress before a drive counts as blocked.
BLOCKED_AFTER = 1.5
ARRIVED = 0.08
PERCEIVE_EVERY = 0.1
USER_WORDS = ("user", "me", "to me", "you")


@dataclass
class Motion:
    """What the robot's drive is doing: following points, or turning on the spot."""

    goal: str  # a person's name for where it goes ("the kitchen")
    points: list[Point]
    face: Point | None = None
    spin: float = 0.0  # radians still to turn on the spot (look_for)
    index: int = 1
    state: str = "driving"  # driving | arrived | blocked | flat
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


class World:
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
        places = [(f"the centre of room {r.id!r}", r.centre) for r in self.layout.rooms]
        places += [(f"the front of {f.id!r}", f.approach) for f in self.layout.furniture]
        for what, point in places:
            if not self.nav.fits(point):
                raise WorldError(f"{self.layout.path}: the robot does not fit at {what} "
                                 f"({point[0]:g}, {point[1]:g})")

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

    def obstacle_ahead(self) -> bool:
        """Whether something blocks the robot's way now."""
        return self.state.blocked_by is not None

    @property
    def blocked_by(self) -> str | None:
        return self.state.blocked_by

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

    def path_doors(self, target: str) -> list[str]:
        """The closed doors on the robot's way to `target` ([] when the way is open)."""
        goal = self.goal_point(self.resolve(target))
        plan = self.nav.plan(self.robot_position, goal[0], self._closed, allow_closed=True)
        if plan is None:
            return []
        return [d for d in plan.doors if not self.state.doors[d]]

    def path_length(self, target: str) -> float:
        """Metres of the way to `target` (through closed doors if there is no other way)."""
        goal = self.goal_point(target)[0]
        for allow_closed in (False, True):
            plan = self.nav.plan(self.robot_position, goal, self._closed, allow_closed)
            if plan is not None:
                return plan.length
        raise WorldError(f"I can't find a way to {self.name(self.resolve(target))}")

    def registry(self) -> Any:
        """A fresh `diagbt_tui.bt.registry.Registry` with every primitive bound to this world."""
        from diagbt_tui.bt.registry import Registry
        from diagbt_tui.world.behaviours import register_primitives

        return register_primitives(self, Registry())

    def _closed(self, door: str) -> bool:
        return not self.state.doors[door]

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

    # --- motion -----------------------------------------------------------------
    def goal_point(self, eid: str) -> tuple[Point, Point | None, str]:
        """Where to drive for `eid`: (point, what to face, its name); WorldError if none."""
        eid = self.resolve(eid)
        kind = self.kind(eid)
        if kind == "room":
            return self._rooms[eid].centre, None, self.name(eid)
        if kind == "furniture":
            f = self._furniture[eid]
            return f.approach, f.rect.centre, self.name(eid)
        if kind == "user":
            f = self._furniture[self.layout.user.on]
            return f.approach, self.layout.user.pos, "you"
        if kind == "door":
            return self._door_side(eid), self._doors[eid].centre, self.name(eid)
        if kind == "obstacle":
            raise WorldError(f"{self.name(eid)} is an obstacle, not a place to go to")
        if not self.knows(eid):
            raise WorldError(f"I don't know where {self.name(eid)} is")
        return self._object_goal(eid)

    def _object_goal(self, obj: str) -> tuple[Point, Point | None, str]:
        where = self.state.location[obj]
        pos = self.state.positions[obj]
        if where == "robot":
            return self.robot_position, None, self.name(obj)
        if where == "user":
            return self.goal_point(self.layout.user.id)[0], None, "you"
        if where in self._furniture:
            f = self._furniture[where]
            along = pos[0] if f.front in ("north", "south") else pos[1]
            point = front_point(f.rect, f.front, along)
            if not self.nav.fits(point):
                point = f.approach
            return point, pos, self.name(obj)
        point = pos
        centre = self._rooms[where].centre
        for _ in range(10):
            if self.nav.fits(point):
                break
            point = (point[0] + (centre[0] - point[0]) * 0.2,
                     point[1] + (centre[1] - point[1]) * 0.2)
        return point, pos, self.name(obj)

    def _door_side(self, door: str) -> Point:
        """The side of a doorway the robot can reach soonest (through open doors if it can)."""
        side_a, _, side_b = self.nav.door_nodes[door]
        here = self.robot_position
        best: tuple[float, Point] | None = None
        for allow_closed in (False, True):
            for side in (side_a, side_b):
                plan = self.nav.plan(here, side, self._closed, allow_closed=allow_closed)
                if plan is not None and (best is None or plan.length < best[0]):
                    best = (plan.length, side)
            if best is not None:
                return best[1]
        return min((side_a, side_b), key=lambda s: math.dist(here, s))

    def can_go_to(self, target: str) -> str | None:
        """Why the robot cannot drive to `target` now, or None when it can."""
        try:
            plan = self._plan_to(target)
        except WorldError as err:
            return str(err)
        return None if isinstance(plan, Plan) else plan

    def _plan_to(self, target: str) -> Plan | str:
        eid = self.resolve(target)
        point, _, name = self.goal_point(eid)
        if self.state.battery <= 0:
            return "my battery is empty"
        start = self.robot_position
        plan = self.nav.plan(start, point, self._closed, allow_closed=False)
        if plan is not None:
            return plan
        blocked = self.nav.plan(start, point, self._closed, allow_closed=True)
        if blocked is not None:
            closed = [d for d in blocked.doors if not self.state.doors[d]]
            if closed:
                return f"{self.name(closed[0])} is closed"
        if self.nav.known_obstacles:
            names = " or ".join(self.name(o) for o in self.nav.known_obstacles)
            return f"I can't find a way to {name} around {names}"
        return f"I can't find a way to {name}"

    def start_go_to(self, target: str) -> str | None:
        """Start driving to `target`; returns the reason when it cannot (nothing starts)."""
        try:
            plan = self._plan_to(target)
        except WorldError as err:
            return str(err)
        if isinstance(plan, str):
            return plan
        _, face, name = self.goal_point(self.resolve(target))
        self.state.blocked_by = None
        points = list(plan.points)
        if len(points) < 2:  # already there
            points = [self.robot_position, points[-1] if points else self.robot_position]
        self.motion = Motion(name, points, face=face, last_progress=self.time)
        return None

    def start_spin(self, radians: float = 2 * math.pi) -> None:
        """Turn on the spot (look around)."""
        here = self.robot_position
        self.motion = Motion("around", [here, here], spin=radians, last_progress=self.time)

    def start_back_off(self, distance: float = 0.4) -> None:
        """Back away from whatever blocks the way, along the way it came."""
        here = self.robot_position
        h = self.robot_heading
        target = (here[0] - math.cos(h) * distance, here[1] - math.sin(h) * distance)
        if not self.nav.clear(here, target, obstacles=False):
            target = here
        self.motion = Motion("back", [here, target], last_progress=self.time, speed_scale=0.5)

    def stop(self) -> None:
        """Cancel any motion; the robot brakes."""
        self.motion = None
        self.bodies.control.velocity = (0, 0)
        self.bodies.control.angular_velocity = 0

    def remaining(self) -> float:
        """Metres left on the current drive (0 without one)."""
        m = self.motion
        if m is None or m.state == "arrived":
            return 0.0
        pts = m.points
        total = math.dist(self.robot_position, pts[m.index]) if m.index < len(pts) else 0.0
        for a, b in zip(pts[m.index:], pts[m.index + 1:], strict=False):
            total += math.dist(a, b)
        return total

    def planned_path(self) -> tuple[Point, ...]:
        m = self.motion
        if m is None or m.state == "arrived":
            return ()
        return (self.robot_position, *m.points[m.index:])

    def learn_obstacle(self, oid: str) -> None:
        """Remember an obstacle on the map, so that plans go around it."""
        self.nav.known_obstacles[oid] = self.bodies.obstacles[oid]
        self.state.blocked_by = None

    def _control(self) -> None:
        """Before each physics step: set the control body the robot's joints follow."""
        m = self.motion
        body, control = self.bodies.robot, self.bodies.control
        control.position = body.position
        if m is None or m.state in ("arrived", "flat"):
            control.velocity = (0, 0)
            return
        if self.state.battery <= 0:
            m.state = "flat"
            control.velocity = (0, 0)
            return
        if m.spin > 0:
            self._spin(m)
            return
        self._follow(m)

    def _spin(self, m: Motion) -> None:
        control = self.bodies.control
        control.velocity = (0, 0)
        turn = min(m.spin, 2.0 * DT)
        m.spin -= turn
        control.angle = self.bodies.robot.angle + turn * 1.5
        if m.spin <= 0:
            m.state = "arrived"

    def _follow(self, m: Motion) -> None:
        """Head for the next point of the path at cruising speed, slowing at the last."""
        control = self.bodies.control
        here = self.robot_position
        while m.index < len(m.points) - 1 and math.dist(here, m.points[m.index]) < 0.15:
            m.index += 1
        target = m.points[m.index]
        dist = math.dist(here, target)
        last = m.index == len(m.points) - 1
        if last and dist < ARRIVED:
            m.state = "arrived"
            control.velocity = (0, 0)
            if m.face is not None:
                self._face(m.face)
            self.state.blocked_by = None
            return
        speed = self.layout.robot.speed * m.speed_scale
        if last:
            speed = min(speed, 1.5 * dist + 0.05)
        dx, dy = (target[0] - here[0]) / dist, (target[1] - here[1]) / dist
        control.velocity = (dx * speed, dy * speed)
        if m.speed_scale >= 1.0:
            self._face((here[0] + dx, here[1] + dy))
        self._track_progress(m)

    def _track_progress(self, m: Motion) -> None:
        left = self.remaining()
        if left < m.best - 0.05:
            m.best = left
            m.last_progress = self.time
            if m.state == "blocked":
                m.state, m.blocked_since, m.blocker = "driving", None, None
                self.state.blocked_by = None
            return
        if m.state == "driving" and self.time - m.last_progress > BLOCKED_AFTER:
            m.state = "blocked"
            m.blocked_since = self.time
            m.blocker = self._blocker()
            self.state.blocked_by = m.blocker

    def _blocker(self) -> str:
        here = self.robot_position
        hits = self.bodies.space.point_query(
            here, self.layout.robot.radius + 0.2, physics.OBSTACLE_FILTER
        )
        for oid, shape in self.bodies.obstacles.items():
            if any(h.shape is shape for h in hits):
                return oid
        return "something"

    def _face(self, point: Point, instant: bool = False) -> None:
        here = self.robot_position
        if math.dist(here, point) < 1e-6:
            return
        want = math.atan2(point[1] - here[1], point[0] - here[0])
        current = self.bodies.robot.angle
        diff = (want - current + math.pi) % (2 * math.pi) - math.pi
        self.bodies.control.angle = current + diff
        if instant:
            self.bodies.robot.angle = current + diff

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
            seg = self.bodies.doors[target]
            if seg.shapes_collide(self.bodies.robot_shape).points:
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

    def at_dock(self) -> bool:
        return self.near("charging_dock") if "charging_dock" in self._furniture else False

    def charge(self, seconds: float) -> None:
        self.state.battery = min(100.0, self.state.battery + CHARGE_RATE * seconds)

    def say(self, text: str) -> None:
        self.state.said.append(text)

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


def _edge_point(rect: Rect, near: Point) -> Point:
    """A spot on `rect`, 0.15 m inside the edge nearest to `near`."""
    x = min(max(near[0], rect.x0 + 0.15), rect.x1 - 0.15)
    y = min(max(near[1], rect.y0 + 0.15), rect.y1 - 0.15)
    return (x, y)


def _refuse_if(reason: str | None) -> None:
    """Act only when the matching `can_...` check passes; otherwise say why, as an error."""
    if reason:
        raise WorldError(reason)
