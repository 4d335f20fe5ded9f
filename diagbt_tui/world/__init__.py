"""The simulated apartment (pymunk), the robot, and its primitive behaviours.

- `layout`: the world file read into plain dataclasses (no pymunk), and `entities()`.
- `physics`: the pymunk space: walls, doors, furniture, heavy obstacles, the driven robot.
- `navigation`: the waypoint graph, A* and string pulling, obstacles the robot learnt.
- `world`: `World`, the one facade: time, perception, queries, facts; it inherits
  motion from `driving` and actions from `handling` (their shared view of it: `members`).
- `state`: what changes apart from the physics (`State`) and what the drive does (`Motion`).
- `view`: `WorldView`, the plain snapshot the TUI draws.
- `preconditions`: what the preconditions of skills/primitives.yaml mean.
- `behaviours`: the primitives as py_trees behaviours; `register_primitives`.
- `runner`: run a tree spec headless (tree at 10 Hz, physics at 60 Hz).
"""
