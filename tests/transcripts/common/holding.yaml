# The gripper in either world: "what are you holding?" before and after a pick, "put it
# down" with nothing held, "bring me the keys" handed over to the user.
diagbt_transcript: 1
world: apartment
seed: 0
skills: shipped
turns:
  - user: what are you holding?
  - expect:
      reply: {kind: info, contains: "Nothing: my gripper is empty."}
  - user: put it down
  - expect:
      reply: {kind: info, contains: "I'm not holding anything to put down."}
  - user: pick up the keys
  - wait: idle
  - expect:
      status: SUCCESS
  - user: what are you holding?
  - expect:
      reply: {kind: info, contains: "the keys"}
  - user: bring them to me
  - wait: idle
  - expect:
      status: SUCCESS
      world: {holding: null}
  - user: where are the keys?
  - expect:
      reply: {kind: info, contains: "keys"}
