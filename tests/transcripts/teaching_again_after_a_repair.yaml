# A taught skill fails inside a plan the robot repaired first (it put the phone down
# before looking for the apple). Taught anew, the plan carries on from the skill: the
# phone, already put down, is not put down again.
diagbt_transcript: 1
world: apartment
seed: 0
skills: shipped
turns:
  - user: find my phone
  - user: go to each room and look for it, then pick it up
  - user: done
  - user: "yes"
  - wait: idle
  - expect:
      world: {holding: phone}
  - user: find the apple
  - expect:
      reply: {kind: question, contains: "I'm holding the phone. Shall I put it down first?"}
  - user: "yes"
  - wait: idle
  - expect:
      status: FAILURE
      reply: {kind: question, contains: "Shall I learn another way to find the apple?"}
  - user: "yes"
  - user: go to the kitchen, open the fridge, look for it and pick it up
  - user: done
  - user: "yes"
  - expect:
      reply: {kind: tree, contains: "I'll find the apple."}
  - wait: idle
  - expect:
      status: SUCCESS
      world: {holding: apple, containers: {fridge: open}}
