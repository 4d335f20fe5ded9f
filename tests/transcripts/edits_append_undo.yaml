# Progression / juxtaposition while running ("then ...", "also ..."), and "undo".
diagbt_transcript: 1
world: apartment
seed: 0
skills: shipped
turns:
  - user: go to the living room
  - wait: 2
  - user: then switch on the tv
  - expect:
      reply: {kind: confirm, contains: after that}
      tree: {has: ["go_to(target=living_room)", "switch_on(target=tv)"], edited: [switch_on]}
  - user: also turn on the stove
  - expect:
      tree: {has: ["switch_on(target=stove)"], edited: ["switch_on(target=stove)"]}
  - user: undo
  - expect:
      reply: {kind: confirm, contains: undone}
      tree: {has: ["switch_on(target=tv)"], lacks: ["switch_on(target=stove)"]}
  - wait: idle
  - expect:
      status: SUCCESS
      world: {robot_room: living_room, devices: {tv: "on", stove: "off"}}
