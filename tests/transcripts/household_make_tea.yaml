# A composite chore is taught, not built in: "make tea" is three household steps (fill
# the kettle, boil it, pour it into the mug), and once taught it runs to hot water in the
# red mug.
diagbt_transcript: 1
world: apartment
seed: 0
skills: shipped
turns:
  - user: make tea
  - expect:
      reply: {kind: question, contains: "make tea"}
  - user: "yes"
  - user: fill the kettle
  - user: boil it
  - user: pour it into the red mug
  - user: done
  - expect:
      reply: {kind: question, contains: ["1. fill the kettle", "2. boil it", "3. pour it into the red mug"]}
  - user: "yes"
  - expect:
      skills: {has: [make_tea]}
      reply: {kind: tree}
  - wait: idle
  - expect:
      status: SUCCESS
