# The box blocks the first drive to the bedroom and the robot asks whether to go round
# it (and from now on): "yes, from now on" switches "avoid obstacles" on, as saying it
# would, and the plan goes on guarded; the next drive is guarded with no question.
diagbt_transcript: 1
world: apartment
seed: 0
skills: shipped
turns:
  - user: go to the bedroom
  - wait: idle
  - expect:
      reply: {kind: question, contains: "A box is in my way. Shall I go round it? (and from now on?)"}
      asked: true
  - user: yes, from now on
  - expect:
      reply: {kind: confirm, contains: "OK, I'll avoid obstacles from now on, starting with this trip."}
      asked: false
      tree: {has: [obstacle_ahead, avoid_obstacle], edited: [avoid_obstacle]}
  - wait: idle
  - expect:
      status: SUCCESS
      world: {robot_room: bedroom}
  - user: go to the kitchen
  - expect:
      reply: {kind: tree}
      tree: {has: [obstacle_ahead, avoid_obstacle]}
  - wait: idle
  - expect:
      status: SUCCESS
      asked: false
      world: {robot_room: kitchen}
  - user: stop avoiding obstacles
  - expect:
      reply: {contains: "OK, I'll stop avoiding obstacles."}
