# Correction ("I meant the bedroom", "no, the blue one"), insertion ("first open the
# bathroom door") and cancel ("stop": the robot stops where it is).
diagbt_transcript: 1
world: apartment
seed: 0
skills: shipped
turns:
  - user: go to the kitchen
  - wait: 1
  - user: I meant the bathroom
  - expect:
      reply: {kind: confirm, contains: the bathroom instead of the kitchen}
      tree:
        has: ["go_to(target=bathroom)", "open(target=bathroom_door)"]
        lacks: ["go_to(target=kitchen)"]
  - wait: idle
  - expect:
      status: SUCCESS
      world: {robot_room: bathroom}
  - user: go to the red mug
  - wait: 1
  - user: no, the blue one
  - expect:
      tree: {has: ["go_to(target=blue_mug)"], lacks: ["go_to(target=red_mug)"], edited: [blue_mug]}
  - wait: 3
  - user: first switch on the tv
  - expect:
      reply: {kind: confirm, contains: first}
      tree: {has: ["switch_on(target=tv)", "go_to(target=blue_mug)"], edited: [switch_on]}
  - wait: idle
  - expect:
      status: SUCCESS
      world: {robot_near: kitchen_table, devices: {tv: "on"}}
  - user: go to the bathroom
  - wait: 2
  - user: stop
  - expect:
      reply: {kind: confirm, contains: stopped}
  - wait: 20
  - expect:
      status: INVALID
      world: {robot_room: {not: bathroom}}
