# A condition said as a habit while running guards the running go_to and every later one,
# stays in force for later tasks, and ends when revoked.
diagbt_transcript: 1
world: apartment
seed: 0
skills: shipped
turns:
  - user: go to the bedroom
  - expect:
      tree: {lacks: [avoid_obstacle]}
  - wait: 1
  - user: avoid obstacles if you encounter them
  - expect:
      reply: {kind: confirm, contains: avoid obstacles from now on}
      tree: {has: [obstacle_ahead, avoid_obstacle], edited: [avoid_obstacle]}
  - wait: idle
  - expect:
      status: SUCCESS
      world: {robot_room: bedroom}
  - user: go to the hallway
  - expect:
      tree: {has: [avoid_obstacle]}
  - wait: idle
  - user: stop avoiding obstacles
  - expect:
      reply: {contains: stop avoiding obstacles}
  - user: go to the kitchen
  - expect:
      tree: {lacks: [avoid_obstacle]}
  - wait: idle
  - expect:
      status: SUCCESS
      world: {robot_room: kitchen}
