# An unknown name: the robot offers the nearest names; "yes" takes the first, "no" drops the step.
diagbt_transcript: 1
world: apartment
seed: 0
skills: shipped
turns:
  - user: go to the beddroom
  - expect:
      reply: {kind: question, contains: ["don't know anything called 'beddroom'", "the bedroom"]}
  - user: yes
  - expect:
      reply: {kind: tree, contains: go to the bedroom}
      tree: {has: ["go_to(target=bedroom)", "open(target=bedroom_door)"]}
  - user: go to the kitchen and pick up the unicorn
  - expect:
      reply: {kind: question, contains: "anything called 'unicorn'"}
  - user: "no"
  - expect:
      reply: {kind: info, contains: leave that step out}
      tree: {has: ["go_to(target=kitchen)"], lacks: [pick]}
  - wait: idle
  - expect:
      status: SUCCESS
      world: {robot_room: kitchen}
