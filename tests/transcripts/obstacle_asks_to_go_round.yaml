# The box blocks the first drive to the bedroom: the robot asks whether to go round it
# (and from now on) instead of failing with a hint. "no" leaves the plan failed, said
# with no error; asked again, "yes" guards the blocked drive as "avoid obstacles" would
# (the guard a node of the plan) and the plan goes on from it, the habit left off.
diagbt_transcript: 1
world: apartment
seed: 0
skills: shipped
turns:
  - user: go to the bedroom
  - wait: idle
  - expect:
      reply: {kind: question, contains: "A box is in my way. Shall I go round it? (and from now on?)"}
      status: FAILURE
      asked: true
  - user: "no"
  - expect:
      reply: {kind: info, contains: "OK, I'll stop here."}
      status: FAILURE
      asked: false
      tree: {lacks: [avoid_obstacle]}
  - user: go to the bedroom
  - wait: idle
  - expect:
      reply: {kind: question, contains: "Shall I go round it?"}
  # neither yes nor no: asked again
  - user: maybe
  - expect:
      reply: {kind: question, contains: "Please say yes, 'from now on' or no"}
      asked: true
  - user: "yes"
  - expect:
      reply: {kind: confirm, contains: "OK, I'll go round it."}
      asked: false
      tree: {has: [obstacle_ahead, avoid_obstacle], edited: [avoid_obstacle]}
  - wait: idle
  - expect:
      status: SUCCESS
      world: {robot_room: bedroom}
  # the habit was not switched on: the next drive has no guard
  - user: go to the kitchen
  - expect:
      tree: {lacks: [avoid_obstacle]}
  - wait: idle
  - expect:
      status: SUCCESS
      world: {robot_room: kitchen}
