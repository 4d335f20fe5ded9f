# Small talk is answered, never taught: a greeting gets a greeting ("hi" is no task to
# learn), and a question to the robot is not a skill to learn: "what are you doing?"
# starts no lesson, so the instructions after it are tasks, and "how do you open the
# fridge" runs no check.
diagbt_transcript: 1
world: apartment
seed: 0
skills: shipped
turns:
  - user: hi
  - expect:
      reply: {kind: info, contains: Hello}
      asked: false
  - user: hello robot
  - expect:
      reply: {kind: info, contains: Hello}
      asked: false
  - user: what are you doing?
  - expect:
      reply: {kind: info, contains: "Nothing: I'm waiting"}
      asked: false
  - user: where are you
  - expect:
      asked: false
      status: NONE
  - user: how do you open the fridge
  - expect:
      reply: {kind: error}
      asked: false
      status: NONE
  - user: turn the tv on
  - expect:
      reply: {kind: tree, contains: switch on the tv}
  - wait: idle
  - expect:
      status: SUCCESS
      world: {devices: {tv: "on"}}
