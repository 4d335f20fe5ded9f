"""What the TUI draws: a plain, immutable snapshot of the world (no pymunk inside).

    view = snapshot(world)              # what world.view() returns
    view.robot.x, view.robot.y          # where the robot is, in metres
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import TYPE_CHECKING

from diagbt_tui.world.layout import Point, Rect

if TYPE_CHECKING:
    from diagbt_tui.world.world import World


@dataclass(frozen=True)
class RobotView:
    x: float
    y: float
    heading: float
    radius: float
    holding: str | None
    battery: float


@dataclass(frozen=True)
class WorldView:
    """A plain snapshot for drawing; no pymunk objects inside."""

    bounds: tuple[float, float]
    time: float
    rooms: tuple[tuple[str, str, Rect], ...]  # id, name, rect
    walls: tuple[tuple[float, float, float, float], ...]
    doors: tuple[tuple[str, tuple[float, float, float, float], bool], ...]  # id, seg, open
    furniture: tuple[tuple[str, str, Rect, str], ...]  # id, label, rect, state ("", open, on)
    objects: tuple[tuple[str, str, Point, str], ...]  # id, name, position, where
    obstacles: tuple[tuple[str, tuple[Point, ...]], ...]  # id, polygon
    user: Point
    robot: RobotView
    path: tuple[Point, ...]
    visible: frozenset[str]
    said: str | None
    spoken: int = 0  # how many times it has spoken: the same words said again are new


def snapshot(world: World) -> WorldView:
    """The world as it is now, for drawing."""
    s = world.state
    x, y = world.robot_position
    furniture = []
    for f in world.layout.furniture:
        status = ""
        if f.id in s.containers:
            status = "open" if s.containers[f.id] else "closed"
        if s.devices.get(f.id):
            status = "on"
        furniture.append((f.id, f.label, f.rect, status))
    names = {o.id: o.name for o in world.layout.objects}
    obstacles = []
    for oid, poly in world.bodies.obstacles.items():
        assert poly.body is not None
        pts = tuple((float(v.x), float(v.y)) for v in
                    (poly.body.local_to_world(p) for p in poly.get_vertices()))
        obstacles.append((oid, pts))
    return WorldView(
        bounds=world.layout.size,
        time=world.time,
        rooms=tuple((r.id, r.name, r.rect) for r in world.layout.rooms),
        walls=world.layout.walls,
        doors=tuple((d.id, d.segment, s.doors[d.id]) for d in world.layout.doors),
        furniture=tuple(furniture),
        objects=tuple((o, names[o], s.positions[o], s.location[o]) for o in s.location),
        obstacles=tuple(obstacles),
        user=world.layout.user.pos,
        robot=RobotView(x, y, world.robot_heading, world.layout.robot.radius,
                        s.holding, s.battery),
        path=world.driving.planned_path(),
        visible=s.visible,
        said=s.said[-1] if s.said else None,
        spoken=len(s.said),
    )
