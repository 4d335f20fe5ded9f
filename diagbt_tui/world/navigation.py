"""Global paths: a networkx graph of waypoints, A*, and string pulling.

Waypoints are a grid over every room (kept where the robot fits), the two sides and the
middle of every doorway, the approach point of every piece of furniture and every room
centre. An edge joins two waypoints up to `MAX_EDGE` apart when the robot, swept along
it, touches no wall or furniture; it remembers the doors it crosses, so opening or
closing a door changes a cost, not the graph. Obstacles the robot has bumped into
(`known_obstacles`) hide the edges they lie across.

    nav = Navigator(layout, bodies.space, layout.robot.radius).build()
    plan = nav.plan(start, goal, closed=lambda door: False, allow_closed=False)
    plan.length, plan.doors             # (11.7, ("kitchen_door",)); None: no way
"""

from __future__ import annotations

import math
from collections.abc import Callable, Iterable
from dataclasses import dataclass, field

import networkx as nx
import pymunk

from diagbt_tui.world.layout import Layout, Point
from diagbt_tui.world.physics import STATIC_FILTER

GRID = 0.7
MAX_EDGE = 3.0
#: Swept clearance added to the robot's radius for planned segments.
MARGIN = 0.04
#: A waypoint must have this much room beyond the robot's radius.
NODE_MARGIN = 0.1
DOOR_SIDE = 0.5


@dataclass(frozen=True)
class Plan:
    """A path: smoothed points to drive through, and the doors it passes."""

    points: tuple[Point, ...]
    doors: tuple[str, ...]
    length: float


@dataclass
class Navigator:
    """The waypoint graph of one layout, and planning over it."""

    layout: Layout
    space: pymunk.Space
    radius: float
    graph: nx.Graph = field(default_factory=nx.Graph)
    #: door id -> the waypoints on each side of it and in its middle
    door_nodes: dict[str, tuple[Point, Point, Point]] = field(default_factory=dict)
    known_obstacles: dict[str, pymunk.Shape] = field(default_factory=dict)
    _blocked_cache: tuple[tuple, set[frozenset[Point]]] | None = None  # type: ignore[type-arg]

    def build(self) -> Navigator:
        points = list(self._waypoints())
        for p in points:
            self.graph.add_node(p)
        for i, a in enumerate(points):
            for b in points[i + 1:]:
                if math.dist(a, b) <= MAX_EDGE and self.clear(a, b, obstacles=False):
                    self._add_edge(a, b)
        return self

    def _add_edge(self, a: Point, b: Point) -> None:
        self.graph.add_edge(a, b, length=math.dist(a, b), doors=self._doors_crossed(a, b))

    # --- waypoints -------------------------------------------------------------
    def _waypoints(self) -> Iterable[Point]:
        seen: set[Point] = set()
        for p in self._candidates():
            p = (round(p[0], 3), round(p[1], 3))
            if p not in seen and self.fits(p):
                seen.add(p)
                yield p

    def _candidates(self) -> Iterable[Point]:
        lay = self.layout
        for room in lay.rooms:
            yield room.centre
            r = room.rect
            nx_ = max(1, round(r.width / GRID))
            ny = max(1, round(r.height / GRID))
            for i in range(nx_):
                for j in range(ny):
                    yield (r.x0 + (i + 0.5) * r.width / nx_, r.y0 + (j + 0.5) * r.height / ny)
        for f in lay.furniture:
            yield f.approach
        for gap_id, seg in [(d.id, d.segment) for d in lay.doors] + [
            (o.id, o.segment) for o in lay.openings
        ]:
            sides = doorway_points(seg)
            self.door_nodes[gap_id] = sides
            yield from sides

    def fits(self, p: Point) -> bool:
        """Whether the robot fits at `p` with a margin, clear of walls and furniture."""
        hits = self.space.point_query(p, self.radius + NODE_MARGIN, STATIC_FILTER)
        return not hits and self.layout.room_at(*p) is not None

    # --- sweeping --------------------------------------------------------------
    def clear(self, a: Point, b: Point, obstacles: bool = True) -> bool:
        """Whether the robot swept from a to b touches no wall, furniture (or known obstacle)."""
        r = self.radius + MARGIN
        if self.space.segment_query_first(a, b, r, STATIC_FILTER) is not None:
            return False
        if obstacles:
            for shape in self.known_obstacles.values():
                if shape.segment_query(a, b, r + 0.05) is not None:
                    return False
        return True

    def _doors_crossed(self, a: Point, b: Point) -> tuple[str, ...]:
        return tuple(
            d.id for d in self.layout.doors if _segments_cross(a, b, d.segment)
        )

    # --- planning --------------------------------------------------------------
    def plan(
        self, start: Point, goal: Point, closed: Callable[[str], bool], allow_closed: bool
    ) -> Plan | None:
        """The shortest path from start to goal avoiding known obstacles.

        Closed doors are impassable unless `allow_closed`, when they only cost a lot
        (so the plan says which closed doors are in the way).
        """
        g = self.graph
        added = [p for p in (start, goal) if p not in g]
        try:
            for p in added:
                self._connect(p)
            blocked = self._blocked_edges()
            for p in added:
                for q in g.neighbors(p):
                    if self.known_obstacles and self._crosses_obstacle(p, q):
                        blocked.add(frozenset((p, q)))

            def weight(u: Point, v: Point, data: dict) -> float | None:  # type: ignore[type-arg]
                if frozenset((u, v)) in blocked:
                    return None
                cost = float(data["length"])
                for door in data["doors"]:
                    if closed(door):
                        if not allow_closed:
                            return None
                        cost += 1000.0
                return cost

            try:
                nodes = nx.astar_path(g, start, goal, heuristic=math.dist, weight=weight)
            except (nx.NetworkXNoPath, nx.NodeNotFound):
                return None
        finally:
            for p in added:
                if p in g:
                    g.remove_node(p)
        doors: list[str] = []
        for u, v in zip(nodes, nodes[1:], strict=False):
            for door in self.graph_doors(u, v):
                if door not in doors:
                    doors.append(door)
        points = self._smooth(nodes)
        length = sum(math.dist(p, q) for p, q in zip(points, points[1:], strict=False))
        return Plan(tuple(points), tuple(doors), length)

    def graph_doors(self, u: Point, v: Point) -> tuple[str, ...]:
        return self._doors_crossed(u, v)

    def _connect(self, p: Point) -> None:
        """Join a temporary point (the robot, a goal) to the waypoints it can reach."""
        self.graph.add_node(p)
        near = sorted((math.dist(p, q), q) for q in self.graph.nodes if q != p)
        linked = 0
        for dist, q in near:
            if dist > MAX_EDGE and linked:
                break
            if dist > 2 * MAX_EDGE:
                break
            if self.clear(p, q, obstacles=False):
                self._add_edge(p, q)
                linked += 1

    def _blocked_edges(self) -> set[frozenset[Point]]:
        """Graph edges across a known obstacle (cached until an obstacle moves)."""
        if not self.known_obstacles:
            return set()
        key = tuple(
            (oid, round(s.body.position.x, 2), round(s.body.position.y, 2),
             round(s.body.angle, 2))
            for oid, s in sorted(self.known_obstacles.items())
            if s.body is not None
        )
        if self._blocked_cache is not None and self._blocked_cache[0] == key:
            cached = self._blocked_cache[1]
        else:
            cached = set()
            for u, v in self.graph.edges:
                if self._crosses_obstacle(u, v):
                    cached.add(frozenset((u, v)))
            self._blocked_cache = (key, cached)
        out = set(cached)
        return out

    def _crosses_obstacle(self, u: Point, v: Point) -> bool:
        r = self.radius + MARGIN + 0.05
        return any(s.segment_query(u, v, r) is not None for s in self.known_obstacles.values())

    def _smooth(self, nodes: list[Point]) -> list[Point]:
        """String pulling: skip waypoints while the straight way stays clear."""
        if len(nodes) <= 2:
            return list(nodes)
        out = [nodes[0]]
        i = 0
        while i < len(nodes) - 1:
            j = len(nodes) - 1
            while j > i + 1 and not (
                self.clear(nodes[i], nodes[j])
                and set(self._doors_crossed(nodes[i], nodes[j]))
                <= set(self._doors_between(nodes, i, j))
            ):
                j -= 1
            out.append(nodes[j])
            i = j
        return out

    def _doors_between(self, nodes: list[Point], i: int, j: int) -> list[str]:
        found: list[str] = []
        for k in range(i, j):
            found.extend(self._doors_crossed(nodes[k], nodes[k + 1]))
        return found


def doorway_points(seg: tuple[float, float, float, float]) -> tuple[Point, Point, Point]:
    """The waypoints of a doorway: one side, the middle, the other side."""
    x0, y0, x1, y1 = seg
    mx, my = (x0 + x1) / 2, (y0 + y1) / 2
    length = math.hypot(x1 - x0, y1 - y0) or 1.0
    nx_, ny = -(y1 - y0) / length, (x1 - x0) / length
    return (
        (mx + nx_ * DOOR_SIDE, my + ny * DOOR_SIDE),
        (mx, my),
        (mx - nx_ * DOOR_SIDE, my - ny * DOOR_SIDE),
    )


def _segments_cross(a: Point, b: Point, seg: tuple[float, float, float, float]) -> bool:
    c, d = (seg[0], seg[1]), (seg[2], seg[3])

    def orient(p: Point, q: Point, r: Point) -> float:
        return (q[0] - p[0]) * (r[1] - p[1]) - (q[1] - p[1]) * (r[0] - p[0])

    o1, o2 = orient(a, b, c), orient(a, b, d)
    o3, o4 = orient(c, d, a), orient(c, d, b)
    return (o1 * o2 < 0) and (o3 * o4 <= 0) or (o3 * o4 < 0) and (o1 * o2 <= 0)
