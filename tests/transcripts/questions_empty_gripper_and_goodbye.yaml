# "put it down" with nothing in the gripper says so ("I'm not holding anything", never
# "Put it down what?"); "bye" and "quit" say how to close the app, never read as steps.
diagbt_transcript: 1
world: apartment
seed: 0
skills: shipped
turns:
  - user: put it down
  - expect:
      reply: {kind: info, contains: "I'm not holding anything to put down."}
      asked: false
  - user: pick up the cup
  - wait: idle
  - user: drop it
  - wait: idle
  - expect:
      world: {holding: null}
  - user: put it down
  - expect:
      reply: {kind: info, contains: "I'm not holding anything to put down."}
  - user: bye
  - expect:
      reply: {kind: info, contains: "press ctrl+q"}
      asked: false
  - user: quit
  - expect:
      reply: {kind: info, contains: "press ctrl+q"}
