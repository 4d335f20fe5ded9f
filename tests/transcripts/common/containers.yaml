# A container of either world: a thing in the closed fridge is fetched by opening it
# first; "is anything open?" names it; "close it" closes it.
diagbt_transcript: 1
world: apartment
seed: 0
skills: shipped
turns:
  - user: is the fridge open?
  - wait: idle
  - expect:
      reply: {kind: info, contains: "No, the fridge is not open."}
  - user: open the fridge
  - expect:
      reply: {kind: tree, contains: "open the fridge"}
  - wait: idle
  - expect:
      status: SUCCESS
  - user: is anything open?
  - expect:
      reply: {kind: info, contains: "the fridge"}
  - user: close it
  - expect:
      reply: {kind: tree, contains: close the fridge}
  - wait: idle
  - expect:
      status: SUCCESS
