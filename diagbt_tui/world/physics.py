"""The pymunk space of a layout: static walls, doors and furniture, heavy obstacles, the robot.

Top-down, so there is no gravity; floor friction on the robot and the obstacles is a
pivot + gear joint to a body with a bounded force (pymunk's tank example). The robot
is driven only through its kinematic control body, never by setting its velocity, so
it cannot pass through walls; its bounded drive force is smaller than the obstacles'
floor friction, so it cannot bulldoze the box either.

    bodies = build_space(layout, start)
    set_door(bodies, "kitchen_door", is_open=False)    # its segment now blocks the way
"""

from __future__ import annotations

from dataclasses import dataclass

import pymunk

from diagbt_tui.world.layout import Layout

#: Fixed physics step (seconds) and substeps per step.
DT = 1 / 60
SUBSTEPS = 2

# Shape categories (bit masks) for collisions and queries.
WALL = 0b00001
DOOR = 0b00010
FURNITURE = 0b00100
OBSTACLE = 0b01000
ROBOT = 0b10000

WALL_RADIUS = 0.05
ROBOT_MASS = 10.0
#: The robot's drive force (N): 30 m/s^2 on 10 kg, far below any obstacle's floor friction.
DRIVE_FORCE = 300.0
#: Floor friction of an obstacle per kg (N/kg): a 20 kg chair resists 600 N.
OBSTACLE_FRICTION = 30.0

#: What blocks a planned path (doors are handled by the planner), and what blocks sight.
STATIC_FILTER = pymunk.ShapeFilter(mask=WALL | FURNITURE)
SIGHT_FILTER = pymunk.ShapeFilter(mask=WALL | DOOR | OBSTACLE)
OBSTACLE_FILTER = pymunk.ShapeFilter(mask=OBSTACLE)
SOLID_FILTER = pymunk.ShapeFilter(mask=WALL | DOOR | FURNITURE)


@dataclass
class Bodies:
    """The pymunk objects the world keeps hold of."""

    space: pymunk.Space
    robot: pymunk.Body
    robot_shape: pymunk.Circle
    control: pymunk.Body
    doors: dict[str, pymunk.Segment]
    furniture: dict[str, pymunk.Poly]
    obstacles: dict[str, pymunk.Poly]


def build_space(layout: Layout, start: tuple[float, float]) -> Bodies:
    """A fresh space for `layout` with the robot at `start`; doors as the file says."""
    space = pymunk.Space()
    space.gravity = (0, 0)
    space.collision_slop = 0.005  # metres: pymunk's default (0.1) is meant for pixels
    static = space.static_body
    for x0, y0, x1, y1 in layout.walls:
        seg = pymunk.Segment(static, (x0, y0), (x1, y1), WALL_RADIUS)
        seg.filter = pymunk.ShapeFilter(categories=WALL)
        seg.friction = 0.3
        space.add(seg)
    furniture: dict[str, pymunk.Poly] = {}
    for f in layout.furniture:
        poly = pymunk.Poly(static, f.rect.corners())
        poly.filter = pymunk.ShapeFilter(categories=FURNITURE)
        poly.friction = 0.3
        space.add(poly)
        furniture[f.id] = poly
    doors: dict[str, pymunk.Segment] = {}
    for d in layout.doors:
        x0, y0, x1, y1 = d.segment
        seg = pymunk.Segment(static, (x0, y0), (x1, y1), WALL_RADIUS)
        seg.filter = pymunk.ShapeFilter(categories=DOOR)
        seg.friction = 0.3
        doors[d.id] = seg
        if not d.open:
            space.add(seg)
    obstacles = {ob.id: _obstacle(space, ob.centre, ob.size, ob.mass) for ob in layout.obstacles}
    robot, shape, control = _robot(space, start, layout.robot.radius)
    return Bodies(space, robot, shape, control, doors, furniture, obstacles)


def _obstacle(
    space: pymunk.Space, centre: tuple[float, float], size: tuple[float, float], mass: float
) -> pymunk.Poly:
    body = pymunk.Body(mass, pymunk.moment_for_box(mass, size))
    body.position = centre
    poly = pymunk.Poly.create_box(body, size)
    poly.filter = pymunk.ShapeFilter(categories=OBSTACLE)
    poly.friction = 0.8
    space.add(body, poly)
    _floor_friction(space, body, mass * OBSTACLE_FRICTION, mass * OBSTACLE_FRICTION)
    return poly


def _floor_friction(
    space: pymunk.Space, body: pymunk.Body, linear: float, angular: float
) -> None:
    pivot = pymunk.PivotJoint(space.static_body, body, (0, 0), (0, 0))
    pivot.max_bias = 0  # no position correction: only resist motion
    pivot.max_force = linear
    gear = pymunk.GearJoint(space.static_body, body, 0.0, 1.0)
    gear.max_bias = 0
    gear.max_force = angular
    space.add(pivot, gear)


def _robot(
    space: pymunk.Space, start: tuple[float, float], radius: float
) -> tuple[pymunk.Body, pymunk.Circle, pymunk.Body]:
    body = pymunk.Body(ROBOT_MASS, pymunk.moment_for_circle(ROBOT_MASS, 0, radius))
    body.position = start
    shape = pymunk.Circle(body, radius)
    shape.filter = pymunk.ShapeFilter(categories=ROBOT)
    shape.friction = 0.2
    control = pymunk.Body(body_type=pymunk.Body.KINEMATIC)
    control.position = start
    space.add(body, shape, control)
    pivot = pymunk.PivotJoint(control, body, (0, 0), (0, 0))
    pivot.max_bias = 0  # track the control body's velocity, not its position
    pivot.max_force = DRIVE_FORCE
    gear = pymunk.GearJoint(control, body, 0.0, 1.0)
    gear.error_bias = 0
    gear.max_bias = 3.0  # turn at most 3 rad/s towards the control body's angle
    gear.max_force = 200.0
    space.add(pivot, gear)
    return body, shape, control


def set_door(bodies: Bodies, door_id: str, is_open: bool) -> None:
    """Open (remove) or close (add) a door's static segment."""
    seg = bodies.doors[door_id]
    present = seg in bodies.space.shapes
    if is_open and present:
        bodies.space.remove(seg)
    elif not is_open and not present:
        bodies.space.add(seg)
