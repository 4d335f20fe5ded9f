# An ambiguous reference, answered every way: "the red one", "the one on the table",
# "blue", "red"; "pick up the mug" with the red mug handed to you picks up the blue one.
diagbt_transcript: 1
world: apartment
seed: 0
skills: shipped
turns:
  - user: bring me the mug
  - expect:
      reply: {kind: question, contains: ["which mug", "the red mug", "the blue mug"]}
      asked: true
  - user: the red one
  - expect:
      reply: {kind: tree, contains: red mug}
      tree: {has: ["pick(object=red_mug)", "give(object=red_mug)"]}
  - wait: idle
  - expect:
      status: SUCCESS
      world: {objects: {red_mug: user}}
  - user: go to the mug
  - user: the one on the table
  - expect:
      tree: {has: ["go_to(target=blue_mug)"]}
  - wait: idle
  - expect:
      status: SUCCESS
      world: {robot_near: kitchen_table}
  - user: pick up the mug
  - expect:
      tree: {has: ["pick(object=blue_mug)"]}
      asked: false
  - wait: idle
  - expect:
      status: SUCCESS
      world: {holding: blue_mug}
  - user: put the blue mug on the counter
  - wait: idle
  - expect:
      world: {objects: {blue_mug: counter}}
  - user: go to the mug
  - user: blue
  - expect:
      tree: {has: ["go_to(target=blue_mug)"], lacks: ["go_to(target=red_mug)"]}
  - user: go to the mug
  - user: red
  - expect:
      reply: {kind: tree}
      tree: {has: ["go_to(target=red_mug)"], lacks: ["go_to(target=blue_mug)"]}
