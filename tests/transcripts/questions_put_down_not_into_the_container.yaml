# Holding the remote, "open the fridge and grab an apple", "yes" (put it down first): the
# remote goes on a surface near the robot (the counter), never into the fridge being
# opened.
diagbt_transcript: 1
world: apartment
seed: 0
skills: shipped
turns:
  - user: pick up the remote
  - wait: idle
  - user: open the fridge and grab an apple
  - expect:
      reply: {kind: question, contains: "Shall I put it down first?"}
  - user: "yes"
  - expect:
      reply: {kind: tree, contains: "put the remote on the counter"}
      tree: {has: ["place(object=remote, target=counter)"], lacks: ["place(object=remote, target=fridge)"]}
  - wait: idle
  - expect:
      status: SUCCESS
      world: {holding: apple, objects: {remote: counter}}
