"""The World: the apartment's physics, state and parts, behind one object.

Everyone else talks to a `World`: the behaviours start and watch motions and actions
through it, the dialogue checks preconditions with `check`, the TUI draws `view()`,
`diagbt run` prints `facts()`. Time advances only through `step`/`advance` (fixed 1/60 s
physics steps with substeps), so the same seed and the same calls give the same run.

A world holds its parts, each built with what it reads and changes:

- `places` (`places.py`): what each thing is and where it is, nearness, the robot's pose;
- `driving` (`driving.py`): the way to a goal and the motion the robot follows;
- `handling` (`handling.py`): pick, place, give, open, switch, charge, say;
- `chores` (`chores.py`): liquids, heat, rubbish, plants and cleaning.

They share the one `State` (`state.py`), the pymunk `Bodies` and the `Navigator`; World
advances time, perceives (`sight.py`), and keeps the questions its callers ask.

    world = World.load("apartment", seed=0)
    world.start_go_to("kitchen")        # None, or the reason it cannot
    world.advance(20.0)
    world.facts()["robot_room"]         # "kitchen"
"""

from __future__ import annotations

import copy
import math
import random
from pathlib import Path
from typing import Any

from diagbt_tui.errors import FileFormatError, WorldError
from diagbt_tui.language.entities import Entity
from diagbt_tui.world import physics
from diagbt_tui.world.chores import Chores
from diagbt_tui.world.driving import DRAIN_PER_METRE, Driving
from diagbt_tui.world.handling import Handling
from diagbt_tui.world.layout import Layout, Point, load_layout, source_line
from diagbt_tui.world.navigation import Navigator
from diagbt_tui.world.physics import DT, SUBSTEPS, Bodies
from diagbt_tui.world.places import Places
from diagbt_tui.world.preconditions import evaluate, evaluate_category
from diagbt_tui.world.sight import look
from diagbt_tui.world.state import Motion, State, initial_state
from diagbt_tui.world.view import RobotView, WorldView, snapshot

__all__ = ["World", "WorldView", "RobotView", "Motion", "State"]

#: Below this battery percent the battery is low (the drain per metre is driving's).
BATTERY_LOW = 20.0
PERCEIVE_EVERY = 0.1


class World:
    """The apartment, the robot in it, and what the robot knows."""

    def __init__(self, layout: Layout, seed: int = 0) -> None:
        self.layout = layout
        self.seed = seed
        self.rng = random.Random(seed)  # for callers that need a seeded choice (random goals)
        start = layout.furniture_by_id()[layout.robot.start]
        self.bodies: Bodies = physics.build_space(layout, start.approach)
        self.nav = Navigator(layout, self.bodies.space, layout.robot.radius).build()
        self._check_fit()
        self.state = initial_state(layout)
        self.places = Places(layout, self.state, self.bodies)
        self.driving = Driving(layout, self.places, self.state, self.nav, self.bodies)
        self.handling = Handling(layout, self.places, self.state, self.bodies)
        self.chores = Chores(self.places, self.state)
        self._last_pos: Point = start.approach
        self._next_perceive = 0.0
        self._accumulator = 0.0
        self._reach: tuple[str | None] | None = None  # reach_problem's answer, once asked
        self.driving.face(start.rect.centre, instant=True)
        self._look()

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
        `diagbt world check` reports, said when a session starts (`world/check.py`).
        It reads only the walls, the furniture and the waypoint graph, which never change
        in a world's life, so it is worked out once (and a copy keeps the answer)."""
        from diagbt_tui.world.check import check_layout

        if self._reach is None:
            error = check_layout(self.layout, self.nav, self.bodies).error
            self._reach = (None if error is None else str(error),)
        return self._reach[0]

    @classmethod
    def load(cls, name_or_path: str | Path = "apartment", seed: int = 0) -> World:
        """The world of a world file (by name or path), at time 0."""
        return cls(load_layout(name_or_path), seed)

    def copy(self) -> World:
        """An independent copy (physics and parts included) for resets and test fixtures."""
        memo: dict[int, Any] = {id(self.layout): self.layout, id(self.nav.graph): self.nav.graph}
        return copy.deepcopy(self, memo)

    # --- time -------------------------------------------------------------------
    @property
    def time(self) -> float:
        """Simulated seconds since the world was made."""
        return self.state.time

    def step(self, dt: float = DT) -> None:
        """Advance by `dt` seconds in fixed physics steps (remainders carry over)."""
        self._accumulator += dt
        while self._accumulator >= DT - 1e-9:
            self._accumulator -= DT
            self._physics_step()

    def clock(self) -> float:
        """The simulated time in seconds: the engine's clock for timeouts."""
        return self.state.time

    def advance(self, sim_seconds: float) -> None:
        """Advance the simulation by `sim_seconds`."""
        self.step(sim_seconds)

    def _physics_step(self) -> None:
        self.driving.control()
        for _ in range(SUBSTEPS):
            self.bodies.space.step(DT / SUBSTEPS)
        self.state.time += DT
        pos = self.places.robot_position
        moved = math.dist(pos, self._last_pos)
        self._last_pos = pos
        self.state.battery = max(0.0, self.state.battery - moved * DRAIN_PER_METRE)
        if self.state.holding:
            self.state.positions[self.state.holding] = pos
        if self.state.time >= self._next_perceive:
            self._next_perceive = self.state.time + PERCEIVE_EVERY
            self._look()
            self.chores.warm(PERCEIVE_EVERY)

    def _look(self) -> None:
        look(self.places, self.state, self.bodies)

    # --- scenario set-up (tests and scenarios only) -----------------------------
    def teleport(self, point: Point) -> None:
        """Put the robot somewhere (tests and scenario set-up only)."""
        self.driving.stop()
        self.bodies.robot.position = point
        self.bodies.robot.velocity = (0, 0)
        self.bodies.control.position = point
        self._last_pos = point
        self.bodies.space.reindex_shapes_for_body(self.bodies.robot)
        self._look()

    def force_door(self, door: str, is_open: bool) -> None:
        """Open or close a door without the robot (scenario set-up and tests only)."""
        if door not in self.state.doors:
            raise WorldError(f"{self.places.name(door)} is not a door")
        self.state.doors[door] = is_open
        physics.set_door(self.bodies, door, is_open)
        self._look()

    # --- what callers ask -------------------------------------------------------
    def check(self, expression: str, args: dict[str, Any]) -> tuple[bool, str]:
        """Evaluate a precondition of skills/primitives.yaml: (holds, why not)."""
        name, _, rest = expression.partition("(")
        name = name.strip()
        param = rest.rstrip(")").strip()
        if name == "at_a":
            return evaluate_category(self, name, param)
        value = args.get(param) if param else None
        try:
            target = self.places.resolve(str(value)) if value is not None else None
            return evaluate(self, name, target)
        except WorldError as err:
            return False, str(err)

    def facts(self) -> dict[str, Any]:
        """The world as `diagbt run --json` reports it."""
        s = self.state
        return {
            "robot_room": self.places.robot_room,
            "robot_near": self.places.robot_near(),
            "holding": s.holding,
            "battery": round(s.battery, 1),
            "objects": dict(s.location),
            "doors": {d: "open" if v else "closed" for d, v in s.doors.items()},
            "devices": {d: "on" if v else "off" for d, v in s.devices.items()},
            "containers": {c: "open" if v else "closed" for c, v in s.containers.items()},
            "known": dict(s.known),
            "contents": {v: liquid or "empty" for v, liquid in s.contents.items()},
            "temperature": {o: self.chores.temperature(o) for o in s.hot},
            "clean": {t: "dirty" if v else "clean" for t, v in s.dirty.items()},
            "plants": {p: "watered" if v else "dry" for p, v in s.watered.items()},
        }

    def spoken(self) -> list[str]:
        """What the robot said aloud so far (say, report_seen), in order."""
        return list(self.state.said)

    def view(self) -> WorldView:
        """A plain snapshot for drawing (see `view.WorldView`)."""
        return snapshot(self)

    def registry(self) -> Any:
        """A fresh `diagbt_tui.bt.registry.Registry` with every primitive bound to this world."""
        from diagbt_tui.bt.registry import Registry
        from diagbt_tui.world.behaviours import register_primitives

        return register_primitives(self, Registry())

    def overlaps_solid(self, tolerance: float = 0.02) -> list[str]:
        """What the robot's body overlaps, deeper than `tolerance` metres, among walls,
        closed doors and furniture: ids ("wall" for a wall). Empty when it is clear."""
        shape = self.bodies.robot_shape
        here = self.places.robot_position
        names = {id(s): fid for fid, s in self.bodies.furniture.items()}
        names.update({id(s): did for did, s in self.bodies.doors.items()})
        out = []
        for hit in self.bodies.space.bb_query(shape.bb, physics.SOLID_FILTER):
            if hit.point_query(here).distance < shape.radius - tolerance:
                out.append(names.get(id(hit), "wall"))
        return out

    # --- the parts' answers, for callers that hold only the world ---------------
    @property
    def motion(self) -> Motion | None:
        """The motion the robot follows now (driving's), None when it stands."""
        return self.driving.motion

    @property
    def robot_position(self) -> Point:
        return self.places.robot_position

    @property
    def robot_heading(self) -> float:
        return self.places.robot_heading

    @property
    def robot_room(self) -> str | None:
        return self.places.robot_room

    @property
    def battery(self) -> float:
        return self.state.battery

    @property
    def holding(self) -> str | None:
        return self.state.holding

    @property
    def blocked_by(self) -> str | None:
        return self.state.blocked_by

    def entities(self) -> list[Entity]:
        return self.places.entities()

    def resolve(self, word: str) -> str:
        return self.places.resolve(word)

    def members(self, set_name: str) -> tuple[str, ...]:
        return self.places.members(set_name)

    def kind(self, eid: str) -> str:
        return self.places.kind(eid)

    def name(self, eid: str) -> str:
        return self.places.name(eid)

    def room_links(self) -> list[tuple[str, str, str | None]]:
        return self.places.room_links()

    def knows(self, obj: str) -> bool:
        return self.places.knows(obj)

    def is_open(self, eid: str) -> bool:
        return self.places.is_open(eid)

    def is_on(self, eid: str) -> bool:
        return self.places.is_on(eid)

    def is_visible(self, obj: str) -> bool:
        return self.places.is_visible(obj)

    def container_of(self, obj: str) -> str | None:
        return self.places.container_of(obj)

    def location(self, obj: str) -> str:
        return self.places.location(obj)

    def obstacle_position(self, oid: str) -> Point:
        return self.places.obstacle_position(oid)

    def object_on(self, obj: str, target: str) -> bool:
        return self.places.object_on(obj, target)

    def near(self, eid: str) -> bool:
        return self.places.near(eid)

    def robot_near(self) -> str | None:
        return self.places.robot_near()

    def goal_point(self, eid: str) -> tuple[Point, Point | None, str]:
        return self.driving.goal_point(eid)

    def path_doors(self, target: str) -> list[str]:
        return self.driving.path_doors(target)

    def doors_on_way(self, target: str) -> list[str]:
        return self.driving.doors_on_way(target)

    def doors_between(self, start: str | None, target: str) -> list[str]:
        return self.driving.doors_between(start, target)

    def path_length(self, target: str) -> float:
        return self.driving.path_length(target)

    def can_go_to(self, target: str) -> str | None:
        return self.driving.can_go_to(target)

    def start_go_to(self, target: str) -> str | None:
        return self.driving.start_go_to(target)

    def obstacle_ahead(self) -> bool:
        return self.driving.obstacle_ahead()

    def stop(self) -> None:
        self.driving.stop()
