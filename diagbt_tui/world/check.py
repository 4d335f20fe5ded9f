"""A world file checked the way a user needs: can the robot get everywhere it must?

`load_layout` already refuses a file that is malformed or has things where they cannot
be. `check_world` goes further, with every door open: from the robot's start, every
doorway side, every furniture front and every room centre must be reachable on the
navigator's own waypoint graph (the one `go_to` plans on). The first place that is not
gives one error naming what blocks it, at the line of that thing in the file:

    worlds/flat.yaml:88: the oven blocks the kitchen side of kitchen_door

`plan_text` draws the world as ASCII (walls `#`, doors `/`, furniture by letter, the
robot's start `R`, an unreachable place `!`) with a legend. Obstacles are left out of
the reachability, as the navigator leaves them out of its graph: the robot drives round
them when it meets them.
"""

from __future__ import annotations

import dataclasses
import math
from collections.abc import Iterator
from dataclasses import dataclass
from pathlib import Path

import networkx as nx
import pymunk

from diagbt_tui.errors import FileFormatError
from diagbt_tui.world import physics
from diagbt_tui.world.layout import Furniture, Layout, Point, load_layout, source_line
from diagbt_tui.world.navigation import MARGIN, NODE_MARGIN, Navigator


@dataclass(frozen=True)
class Place:
    """A place the robot must reach: how a person calls it, where it is, and the line of
    the file that makes it (the door, the furniture, the room)."""

    what: str
    point: Point
    line: int | None


@dataclass(frozen=True)
class WorldCheck:
    """What `check_world` found: the layout, the places checked, and the one problem
    (`error`, None when every place is reachable) with the place it is about."""

    layout: Layout
    places: tuple[Place, ...]
    error: FileFormatError | None = None
    unreachable: Place | None = None

    @property
    def ok(self) -> bool:
        return self.error is None


def check_world(name_or_path: str | Path) -> WorldCheck:
    """Load a world file and check that the robot can reach every place it must.

    A file that does not load raises FileFormatError as `load_layout` does; a place out of
    reach is the result's `error`. check_world("apartment").ok -> True."""
    layout = load_layout(name_or_path)
    opened = dataclasses.replace(
        layout, doors=tuple(dataclasses.replace(d, open=True) for d in layout.doors))
    start = layout.furniture_by_id()[layout.robot.start]
    bodies = physics.build_space(opened, start.approach)
    nav = Navigator(opened, bodies.space, layout.robot.radius).build()
    return check_layout(layout, nav, bodies)


def check_layout(layout: Layout, nav: Navigator, bodies: physics.Bodies) -> WorldCheck:
    """The check on a world already built: its navigator's graph ignores doors (they
    change costs, not the graph), so it is the graph with every door open."""
    start = layout.furniture_by_id()[layout.robot.start]
    places = tuple(_places(layout, nav))
    if not nav.fits(start.approach):
        here = Place(f"the robot's start in front of {start.id}", start.approach,
                     source_line(layout, "furniture", start.id))
        return _blocked(layout, places, here, nav, bodies, set())
    reach = nx.node_connected_component(nav.graph, _node(nav, start.approach))
    for place in places:
        if not nav.fits(place.point) or _node(nav, place.point) not in reach:
            return _blocked(layout, places, place, nav, bodies, reach)
    return WorldCheck(layout, places)


def _node(nav: Navigator, point: Point) -> Point:
    return (round(point[0], 3), round(point[1], 3))


def _places(layout: Layout, nav: Navigator) -> Iterator[Place]:
    """Doorway sides first (a blocked doorway cuts off all behind it), then furniture
    fronts, then room centres."""
    rooms = {r.id: r for r in layout.rooms}
    gaps = [("doors", d.id) for d in layout.doors] + [("openings", o.id)
                                                      for o in layout.openings]
    for key, gap in gaps:
        side_a, _, side_b = nav.door_nodes[gap]
        for side in (side_a, side_b):
            room = layout.room_at(*side)
            name = rooms[room].name if room else "outer"
            yield Place(f"the {name} side of {gap}", side, source_line(layout, key, gap))
    for f in layout.furniture:
        yield Place(f"the front of {f.id}", f.approach, source_line(layout, "furniture", f.id))
    for r in layout.rooms:
        yield Place(f"the centre of room {r.id}", r.centre, source_line(layout, "rooms", r.id))


def _blocked(layout: Layout, places: tuple[Place, ...], place: Place, nav: Navigator,
             bodies: physics.Bodies, reach: set[Point]) -> WorldCheck:
    """The error for an unreachable `place`: the furniture that stands on it or in the
    way to the nearest reachable waypoint, else the walls that close it off."""
    blocker = _standing_on(place.point, nav, bodies) or _in_the_way(place.point, nav, bodies,
                                                                    reach)
    if blocker is not None:
        message = f"the {blocker.name} blocks {place.what}"
        line = source_line(layout, "furniture", blocker.id)
    elif not nav.fits(place.point):
        message = f"the robot does not fit at {place.what}: a wall is too close"
        line = place.line
    else:
        message = f"no way leads to {place.what} from the robot's start: walls close it off"
        line = place.line
    return WorldCheck(layout, places, FileFormatError(layout.path, message, line), place)


def _furniture_of(shape: pymunk.Shape, bodies: physics.Bodies,
                  layout: Layout) -> Furniture | None:
    by_shape = {id(s): fid for fid, s in bodies.furniture.items()}
    fid = by_shape.get(id(shape))
    return layout.furniture_by_id()[fid] if fid else None


def _standing_on(point: Point, nav: Navigator, bodies: physics.Bodies) -> Furniture | None:
    """The furniture the robot would overlap at `point`."""
    hits = nav.space.point_query(point, nav.radius + NODE_MARGIN, physics.STATIC_FILTER)
    found = [f for hit in sorted(hits, key=lambda h: h.distance)
             if (f := _furniture_of(hit.shape, bodies, nav.layout)) is not None]
    return found[0] if found else None


def _in_the_way(point: Point, nav: Navigator, bodies: physics.Bodies,
                reach: set[Point]) -> Furniture | None:
    """The furniture nearest `point` on the straight way to the nearest reachable
    waypoint (none when only walls are in the way)."""
    if not reach:
        return None
    target = min(reach, key=lambda q: math.dist(q, point))
    hits = nav.space.segment_query(point, target, nav.radius + MARGIN, physics.STATIC_FILTER)
    found = [f for hit in sorted(hits, key=lambda h: h.alpha)
             if (f := _furniture_of(hit.shape, bodies, nav.layout)) is not None]
    return found[0] if found else None


# --- the plan ----------------------------------------------------------------------

#: Metres per character across and down (a terminal cell is about twice as tall as wide).
CELL_X, CELL_Y = 0.25, 0.5


def plan_text(check: WorldCheck) -> str:
    """The world from above as ASCII, north up, with a legend of the furniture letters."""
    layout = check.layout
    w, h = layout.size
    cols, rows = math.ceil(w / CELL_X) + 1, math.ceil(h / CELL_Y) + 1
    grid = [[" "] * cols for _ in range(rows)]

    def put(x: float, y: float, char: str) -> None:
        col, row = math.floor(x / CELL_X + 0.5), rows - 1 - math.floor(y / CELL_Y + 0.5)
        if 0 <= row < rows and 0 <= col < cols:
            grid[row][col] = char

    for x0, y0, x1, y1 in layout.walls:
        _line(put, (x0, y0), (x1, y1), "#")
    for door in layout.doors:
        _line(put, door.segment[:2], door.segment[2:], "/" if door.open else "+")
    legend = []
    letters = _letters(layout)
    for f in layout.furniture:
        r = f.rect
        for y in _steps(r.y0, r.y1, CELL_Y):
            for x in _steps(r.x0, r.x1, CELL_X):
                put(x, y, letters[f.id])
        legend.append(f"{letters[f.id]} {f.id}")
    for room in layout.rooms:
        label = room.name[: max(1, int(room.rect.width / CELL_X) - 2)]
        cx, cy = room.centre
        for i, char in enumerate(label):
            put(cx + (i - len(label) / 2) * CELL_X, cy, char)
    put(*layout.furniture_by_id()[layout.robot.start].approach, "R")
    if check.unreachable is not None:
        put(*check.unreachable.point, "!")
    lines = ["".join(row).rstrip() for row in grid]
    key = "R the robot's start, / an open door, + a closed door"
    if check.unreachable is not None:
        key += f", ! {check.unreachable.what}"
    return "\n".join([*lines, "", key, *_columns(legend)])


def _letters(layout: Layout) -> dict[str, str]:
    """A letter for each piece of furniture: its initial if free, else the next free one."""
    out: dict[str, str] = {}
    pool = [chr(c) for c in range(ord("a"), ord("z") + 1)]
    pool += [c.upper() for c in pool] + list("0123456789")
    for f in layout.furniture:
        first = f.id[0].lower()
        char = first if first in pool else (pool[0] if pool else "?")
        if char in pool:
            pool.remove(char)
        out[f.id] = char
    return out


def _steps(lo: float, hi: float, step: float) -> Iterator[float]:
    value = lo
    while value <= hi + 1e-9:
        yield value
        value += step


def _line(put: object, a: tuple[float, ...], b: tuple[float, ...], char: str) -> None:
    length = math.dist(a, b)
    count = max(1, math.ceil(length / (CELL_X / 2)))
    for i in range(count + 1):
        t = i / count
        put(a[0] + (b[0] - a[0]) * t, a[1] + (b[1] - a[1]) * t, char)  # type: ignore[operator]


def _columns(items: list[str], width: int = 4) -> list[str]:
    size = max((len(i) for i in items), default=0) + 2
    return ["".join(i.ljust(size) for i in items[n:n + width]).rstrip()
            for n in range(0, len(items), width)]
