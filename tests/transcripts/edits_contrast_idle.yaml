# "if you can't find it, tell me" with nothing running has nothing to change: the robot
# says so and starts no lesson. Said while a search runs it is an edit; a whole
# conditional instruction is still one task.
diagbt_transcript: 1
world: apartment
seed: 0
skills: shipped
turns:
  - user: if you can't find it, tell me
  - expect:
      reply: {kind: info, contains: "nothing running"}
      asked: false
  - user: look for the apple
  - user: if you can't find it, tell me
  - expect:
      reply: {kind: confirm, contains: "if that fails"}
  - wait: idle
  - user: if you can't find it, tell me
  - expect:
      reply: {kind: info, contains: "nothing running"}
      asked: false
  - user: if you can't see the remote, say where is it
  - expect:
      reply: {kind: tree}
      asked: false
