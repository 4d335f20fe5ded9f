"""The simulated apartment (pymunk), the robot, and its primitive behaviours.

- `layout`: the world file read into plain dataclasses (no pymunk), and `entities()`.
- `physics`: the pymunk space: walls, doors, furniture, heavy obstacles, the driven robot.
- `navigation`: the waypoint graph, A* and string pulling, obstacles the robot learnt.
- `world`: `World`, the one object callers hold: time, facts, preconditions; it holds
  its parts `places`, `driving`, `handling` and `chores`, and asks `sight` what is seen.
- `places`: what each thing is and where it is, nearness, the robot's pose.
- `driving`: the way to a goal and the motion the robot follows; `handling`: pick,
  place, open, switch, charge, say; `chores`: liquids, heat, rubbish, plants, cleaning.
- `sight`: what the robot sees from where it is.
- `state`: what changes apart from the physics (`State`) and what the drive does (`Motion`).
- `view`: `WorldView`, the plain snapshot the TUI draws.
- `preconditions`: what the preconditions of skills/primitives.yaml mean.
- `behaviours`: the primitives as py_trees behaviours; `register_primitives`.
- `runner`: run a tree spec headless (tree at 10 Hz, physics at 60 Hz).
- `sets`: the named sets a for_each goes over; `check`: can the robot get everywhere.

    from diagbt_tui.world.world import World
    World.load("apartment").facts()["robot_room"]     # "hallway"
"""
