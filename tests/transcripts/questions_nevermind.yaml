# "never mind" / "cancel" drops the pending question, a lesson, or the running task.
diagbt_transcript: 1
world: apartment
seed: 0
skills: shipped
turns:
  - user: bring me the mug
  - expect: {asked: true}
  - user: never mind
  - expect:
      reply: {kind: info, contains: never mind}
      asked: false
      status: NONE
  - user: find my phone
  - user: go to each room and look for it
  - user: cancel
  - expect:
      asked: false
      skills: {lacks: [find]}
  - user: go to the kitchen
  - wait: 2
  - user: never mind
  - wait: 10
  - expect:
      status: INVALID
      world: {robot_room: hallway}
