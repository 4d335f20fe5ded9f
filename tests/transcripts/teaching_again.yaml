# A taught skill that fails at run time is taught anew: find(object) looks around every
# room, but the apple is in the closed fridge. The robot says the failure was inside a
# skill the user taught and offers a new lesson; the answer is version 2 of `find`.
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
      status: SUCCESS
      world: {holding: phone}
  - user: put it on the bed
  - wait: idle
  - user: find the apple
  - wait: idle
  - expect:
      status: FAILURE
      reply: {kind: question, contains: ["That was part of 'find', which you taught me.",
                                         "Shall I learn another way to find the apple?"]}
  - user: "yes"
  - expect:
      reply: {kind: question, contains: "How should I find the apple?"}
  - user: go to the kitchen, open the fridge, look for it and pick it up
  - user: done
  - expect:
      reply: {kind: question, contains: "1. go to the kitchen, open the fridge, look for it and pick it up"}
  - user: "yes"
  - expect:
      reply: {kind: tree}
      skills: {has: [find]}
      tree: {has: ["find(object=apple)", "open(target=fridge)"]}
  - wait: idle
  - expect:
      status: SUCCESS
      world: {holding: apple, containers: {fridge: open}}
