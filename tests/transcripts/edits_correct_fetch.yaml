# A correction of a fetch while it runs ("bring me the red mug", "no, the blue mug"):
# every step about the red mug now names the blue mug, and each is repaired against the
# plan before it (the robot already drives to the mug it picks), not on its own: no
# second trip to pick up a mug it already holds.
diagbt_transcript: 1
world: apartment
seed: 0
skills: shipped
turns:
  - user: bring me the red mug
  - wait: 3
  - user: no, the blue mug
  - expect:
      reply: {kind: confirm, contains: the blue mug instead of the red mug}
      tree:
        lacks: ["pick(object=red_mug)"]
        count: {name: pick, is: 1}
  - wait: idle
  - expect:
      status: SUCCESS
      world: {objects: {blue_mug: user, red_mug: counter}}
  - user: pick up the bowl
  - wait: 2
  - user: no, the cup
  - expect:
      tree: {has: ["pick(object=cup)"], count: {name: go_to, is: 1}}
  - wait: idle
  - expect:
      status: SUCCESS
      world: {objects: {cup: robot, bowl: counter}}
