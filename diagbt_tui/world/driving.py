"""How the robot drives: plans to a goal, the motions it starts (drive, spin, back off),
and the controller that follows them each physics step and notices when it is blocked.

`Driving` owns the robot's current `Motion`; `World` calls `control()` before each
physics step and reads the motion's state, as the behaviours do. A drive that cannot be
done is never started: the `start_...` methods return the reason instead.

    driving = Driving(layout, places, state, nav, bodies)
    driving.start_go_to("kitchen")      # None, or "the kitchen door is closed"
    driving.motion.state                # MotionState.DRIVING, ARRIVED once there
"""

from __future__ import annotations

import math
from typing import Any

from diagbt_tui.errors import WorldError
from diagbt_tui.world import physics
from diagbt_tui.world.layout import Layout, Point, front_point
from diagbt_tui.world.navigation import Navigator, Plan
from diagbt_tui.world.physics import DT, Bodies
from diagbt_tui.world.places import Places
from diagbt_tui.world.state import Motion, MotionState, State

#: Battery percent used per metre driven.
DRAIN_PER_METRE = 0.2
#: Seconds without progress before a drive counts as blocked.
BLOCKED_AFTER = 1.5
ARRIVED = 0.08
#: How many ways `doors_on_way` remembers before it forgets them all.
WAYS_KEPT = 64


class Driving:
    """The robot's motions: where to go, the way there, and driving it."""

    def __init__(self, layout: Layout, places: Places, state: State, nav: Navigator,
                 bodies: Bodies) -> None:
        self.layout = layout
        self.places = places
        self.state = state
        self.nav = nav
        self.bodies = bodies
        self.motion: Motion | None = None
        self._ways: dict[Any, list[str]] = {}  # doors_on_way's answers, by where and how

    def path_doors(self, target: str) -> list[str]:
        """The closed doors on the robot's way to `target` ([] when the way is open)."""
        return [d for d in self.doors_on_way(target) if not self.state.doors[d]]

    def doors_on_way(self, target: str) -> list[str]:
        """Every door, open or closed, the robot's way to `target` passes, in order."""
        goal = self.goal_point(self.places.resolve(target))[0]
        key = (self.places.robot_position, goal, tuple(self.state.doors.items()),
               tuple((k, tuple(shape.body.position), shape.body.angle)
                     for k, shape in self.nav.known_obstacles.items() if shape.body))
        ways = self._ways
        if key not in ways:  # asked twice per instruction (its checks, then its plan)
            if len(ways) > WAYS_KEPT:
                ways.clear()
            plan = self.nav.plan(self.places.robot_position, goal, self._closed, allow_closed=True)
            ways[key] = [] if plan is None else list(plan.doors)
        return list(ways[key])

    def doors_between(self, start: str | None, target: str) -> list[str]:
        """Every door on the shortest way from `start` (a place; None: where the robot is)
        to `target` with every door open, in order: the doors a drive there may find
        closed, whatever they are now. doors_between("bedroom", "kitchen") ->
        [bedroom_door, kitchen_door]."""
        begin = self.places.robot_position if start is None else self.goal_point(start)[0]
        goal = self.goal_point(self.places.resolve(target))[0]
        plan = self.nav.plan(begin, goal, lambda door: False, allow_closed=True)
        return [] if plan is None else list(plan.doors)

    def path_length(self, target: str) -> float:
        """Metres of the way to `target` (through closed doors if there is no other way)."""
        goal = self.goal_point(target)[0]
        for allow_closed in (False, True):
            plan = self.nav.plan(self.places.robot_position, goal, self._closed, allow_closed)
            if plan is not None:
                return plan.length
        raise WorldError(f"I can't find a way to {self.places.name(self.places.resolve(target))}")

    def _closed(self, door: str) -> bool:
        return not self.state.doors[door]

    def obstacle_ahead(self) -> bool:
        """Whether something blocks the robot's way now."""
        return self.state.blocked_by is not None

    # --- motion -----------------------------------------------------------------
    def goal_point(self, eid: str) -> tuple[Point, Point | None, str]:
        """Where to drive for `eid`: (point, what to face, its name); WorldError if none."""
        eid = self.places.resolve(eid)
        kind = self.places.kind(eid)
        if kind == "room":
            return self.places.rooms[eid].centre, None, self.places.name(eid)
        if kind == "furniture":
            f = self.places.furniture[eid]
            return f.approach, f.rect.centre, self.places.name(eid)
        if kind == "user":
            f = self.places.furniture[self.layout.user.on]
            return f.approach, self.layout.user.pos, "you"
        if kind == "door":
            return self._door_side(eid), self.places.doors[eid].centre, self.places.name(eid)
        if kind == "obstacle":
            raise WorldError(f"{self.places.name(eid)} is an obstacle, not a place to go to")
        if not self.places.knows(eid):
            raise WorldError(f"I don't know where {self.places.name(eid)} is")
        return self._object_goal(eid)

    def _object_goal(self, obj: str) -> tuple[Point, Point | None, str]:
        where = self.state.location[obj]
        pos = self.state.positions[obj]
        if where == "robot":
            return self.places.robot_position, None, self.places.name(obj)
        if where == "user":
            return self.goal_point(self.layout.user.id)[0], None, "you"
        if where in self.places.furniture:
            f = self.places.furniture[where]
            along = pos[0] if f.front in ("north", "south") else pos[1]
            point = front_point(f.rect, f.front, along)
            if not self.nav.fits(point):
                point = f.approach
            return point, pos, self.places.name(obj)
        point = pos
        centre = self.places.rooms[where].centre
        for _ in range(10):
            if self.nav.fits(point):
                break
            point = (point[0] + (centre[0] - point[0]) * 0.2,
                     point[1] + (centre[1] - point[1]) * 0.2)
        return point, pos, self.places.name(obj)

    def _door_side(self, door: str) -> Point:
        """The side of a doorway the robot can reach soonest (through open doors if it can)."""
        side_a, _, side_b = self.nav.door_nodes[door]
        here = self.places.robot_position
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
        eid = self.places.resolve(target)
        point, _, name = self.goal_point(eid)
        if self.state.battery <= 0:
            return "my battery is empty"
        start = self.places.robot_position
        plan = self.nav.plan(start, point, self._closed, allow_closed=False)
        if plan is not None:
            return self._battery_for(plan, name) or plan
        blocked = self.nav.plan(start, point, self._closed, allow_closed=True)
        if blocked is not None:
            closed = [d for d in blocked.doors if not self.state.doors[d]]
            if closed:
                return f"{self.places.name(closed[0])} is closed"
        if self.nav.known_obstacles:
            names = " or ".join(self.places.name(o) for o in self.nav.known_obstacles)
            return f"I can't find a way to {name} around {names}"
        return f"I can't find a way to {name}"

    def _battery_for(self, plan: Plan, name: str) -> str | None:
        """Why the battery cannot take the robot along `plan`, or None: a drive it cannot
        finish is never started, so the robot does not stop flat half-way."""
        need = plan.length * DRAIN_PER_METRE
        if need <= self.state.battery:
            return None
        return (f"my battery is too low to get to {name}: the way needs {need:.1f} %, "
                f"I have {self.state.battery:.1f} %")

    def way_out(self, room: str) -> tuple[str, Plan] | str:
        """The room next to `room` (through a door or an opening) nearest by an open way,
        with the way to just past its doorway -- or why no way out is open ("the bedroom
        door is closed")."""
        links = [(a, b) for a, b, _ in self.places.room_links()]
        rooms = sorted({b if a == room else a for a, b in links if room in (a, b)})
        if not rooms:
            return f"{self.places.name(room)} has no way out"
        ways = [(plan.length, r, plan) for r in rooms for point in self.exit_points(room, r)
                if (plan := self.nav.plan(self.places.robot_position, point, self._closed,
                                          allow_closed=False)) is not None]
        if not ways:
            why = self._plan_to(rooms[0])
            name = self.places.name(room)
            return why if isinstance(why, str) else f"I can't find a way out of {name}"
        _, target, plan = min(ways, key=lambda way: (way[0], way[1]))
        return target, plan

    def exit_points(self, room: str, next_room: str) -> list[Point]:
        """Just past each doorway from `room` into `next_room`: its waypoint on that side.
        Leaving a room ends there, not at the next room's centre: leaving the bathroom
        ends just inside the hallway."""
        gaps = [d.id for d in self.layout.doors if set(d.between) == {room, next_room}]
        gaps += [o.id for o in self.layout.openings if set(o.between) == {room, next_room}]
        sides = [side for gap in gaps for side in self.nav.door_nodes[gap][::2]]
        return [p for p in sides if self.layout.room_at(*p) == next_room]

    def start_leave(self, room: str) -> str | None:
        """Start driving out of `room`, just through the doorway nearest by an open way
        into the room next to it; the reason when it cannot (nothing starts: a battery
        that cannot take it there, as for any drive)."""
        way = self.way_out(room)
        if isinstance(way, str):
            return way
        target, plan = way
        if self.state.battery <= 0:
            return "my battery is empty"
        low = self._battery_for(plan, self.places.name(target))
        if low is not None:
            return low
        self._drive_along(plan, self.places.name(target))
        return None

    def start_go_to(self, target: str) -> str | None:
        """Start driving to `target`; returns the reason when it cannot (nothing starts)."""
        try:
            plan = self._plan_to(target)
        except WorldError as err:
            return str(err)
        if isinstance(plan, str):
            return plan
        _, face, name = self.goal_point(self.places.resolve(target))
        self._drive_along(plan, name, face)
        return None

    def _drive_along(self, plan: Plan, name: str, face: Point | None = None) -> None:
        """Start the motion along `plan` to the place called `name` (at least two points:
        a plan of one means the robot is there already)."""
        self.state.blocked_by = None
        points = list(plan.points)
        if len(points) < 2:  # already there
            here = self.places.robot_position
            points = [here, points[-1] if points else here]
        self.motion = Motion(name, points, face=face, last_progress=self.state.time)

    def start_spin(self, radians: float = 2 * math.pi) -> None:
        """Turn on the spot (look around)."""
        here = self.places.robot_position
        self.motion = Motion("around", [here, here], spin=radians, last_progress=self.state.time)

    def start_back_off(self, distance: float = 0.4) -> None:
        """Back away from whatever blocks the way, along the way it came."""
        here = self.places.robot_position
        h = self.places.robot_heading
        target = (here[0] - math.cos(h) * distance, here[1] - math.sin(h) * distance)
        if not self.nav.clear(here, target, obstacles=False):
            target = here
        self.motion = Motion("back", [here, target], last_progress=self.state.time, speed_scale=0.5)

    def stop(self) -> None:
        """Cancel any motion; the robot brakes."""
        self.motion = None
        self.bodies.control.velocity = (0, 0)
        self.bodies.control.angular_velocity = 0

    def remaining(self) -> float:
        """Metres left on the current drive (0 without one)."""
        m = self.motion
        if m is None or m.state is MotionState.ARRIVED:
            return 0.0
        pts = m.points
        total = math.dist(self.places.robot_position, pts[m.index]) if m.index < len(pts) else 0.0
        for a, b in zip(pts[m.index:], pts[m.index + 1:], strict=False):
            total += math.dist(a, b)
        return total

    def planned_path(self) -> tuple[Point, ...]:
        m = self.motion
        if m is None or m.state is MotionState.ARRIVED:
            return ()
        return (self.places.robot_position, *m.points[m.index:])

    def learn_obstacle(self, oid: str) -> None:
        """Remember an obstacle on the map, so that plans go around it."""
        self.nav.known_obstacles[oid] = self.bodies.obstacles[oid]
        self.state.blocked_by = None

    def control(self) -> None:
        """Before each physics step: set the control body the robot's joints follow."""
        m = self.motion
        body, control = self.bodies.robot, self.bodies.control
        control.position = body.position
        if m is None or m.state in (MotionState.ARRIVED, MotionState.FLAT):
            control.velocity = (0, 0)
            return
        if self.state.battery <= 0:
            m.state = MotionState.FLAT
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
            m.state = MotionState.ARRIVED

    def _follow(self, m: Motion) -> None:
        """Head for the next point of the path at cruising speed, slowing at the last."""
        control = self.bodies.control
        here = self.places.robot_position
        while m.index < len(m.points) - 1 and math.dist(here, m.points[m.index]) < 0.15:
            m.index += 1
        target = m.points[m.index]
        dist = math.dist(here, target)
        last = m.index == len(m.points) - 1
        if last and dist < ARRIVED:
            m.state = MotionState.ARRIVED
            control.velocity = (0, 0)
            if m.face is not None:
                self.face(m.face)
            self.state.blocked_by = None
            return
        speed = self.layout.robot.speed * m.speed_scale
        if last:
            speed = min(speed, 1.5 * dist + 0.05)
        dx, dy = (target[0] - here[0]) / dist, (target[1] - here[1]) / dist
        control.velocity = (dx * speed, dy * speed)
        if m.speed_scale >= 1.0:
            self.face((here[0] + dx, here[1] + dy))
        self._track_progress(m)

    def _track_progress(self, m: Motion) -> None:
        left = self.remaining()
        if left < m.best - 0.05:
            m.best = left
            m.last_progress = self.state.time
            if m.state is MotionState.BLOCKED:
                m.state, m.blocked_since, m.blocker = MotionState.DRIVING, None, None
                self.state.blocked_by = None
            return
        if m.state is MotionState.DRIVING and self.state.time - m.last_progress > BLOCKED_AFTER:
            m.state = MotionState.BLOCKED
            m.blocked_since = self.state.time
            m.blocker = self._blocker()
            self.state.blocked_by = m.blocker

    def _blocker(self) -> str:
        here = self.places.robot_position
        hits = self.bodies.space.point_query(
            here, self.layout.robot.radius + 0.2, physics.OBSTACLE_FILTER
        )
        for oid, shape in self.bodies.obstacles.items():
            if any(h.shape is shape for h in hits):
                return oid
        return "something"

    def face(self, point: Point, instant: bool = False) -> None:
        here = self.places.robot_position
        if math.dist(here, point) < 1e-6:
            return
        want = math.atan2(point[1] - here[1], point[0] - here[0])
        current = self.bodies.robot.angle
        diff = (want - current + math.pi) % (2 * math.pi) - math.pi
        self.bodies.control.angle = current + diff
        if instant:
            self.bodies.robot.angle = current + diff
