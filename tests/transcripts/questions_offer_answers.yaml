# "Shall I learn it?" takes yes or no: something else short ("maybe", "hmm") asks again
# instead of being taken as a task to learn ("I can't maybe"); a new instruction is
# still done instead, and "2" is no.
diagbt_transcript: 1
world: apartment
seed: 0
skills: shipped
turns:
  - user: fly to the moon
  - expect:
      reply: {kind: question, contains: "I can't fly to the moon"}
  - user: maybe
  - expect:
      reply: {kind: question, contains: "Please say yes or no"}
      asked: true
  - user: "2"
  - expect:
      reply: {kind: info, contains: "won't fly to the moon"}
      asked: false
  - user: fly
  - user: go to the kitchen
  - expect:
      reply: {kind: tree, contains: go to the kitchen}
      asked: false
  - wait: idle
  - expect:
      status: SUCCESS
      world: {robot_room: kitchen}
