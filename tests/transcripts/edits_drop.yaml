# "never mind the cup" while the plan runs: the steps still to run about the cup go, with
# the drive to you that only led to giving it, and no lesson starts; undo brings them
# back (marked as changed); a plan that was only about it stops.
diagbt_transcript: 1
world: apartment
seed: 0
skills: shipped
turns:
  - user: go to the kitchen
  - wait: 2
  - user: also bring me the cup
  - user: never mind the cup
  - expect:
      reply: {kind: confirm, contains: "OK, I won't pick up the cup and give you the cup."}
      tree: {has: ["go_to(target=kitchen)"], lacks: ["pick(object=cup)", "go_to(target=user)"]}
  - user: undo
  - expect:
      tree: {has: ["pick(object=cup)", "give(object=cup)"], edited: ["pick(object=cup)"]}
  - user: forget about the cup
  - user: never mind the remote
  - expect:
      reply: {kind: info, contains: "My plan has nothing about the remote."}
  - wait: idle
  - expect:
      status: SUCCESS
      world: {robot_room: kitchen, objects: {cup: counter}}
  - user: bring me the book
  - wait: 1
  - user: never mind the book
  - expect:
      reply: {kind: confirm, contains: "That leaves nothing to do, so I stopped."}
      asked: false
  - user: never mind the book
  - expect:
      reply: {kind: info, contains: "I'm not doing anything"}
