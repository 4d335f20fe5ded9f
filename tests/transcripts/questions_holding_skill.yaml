# A learned skill that picks something up, called with the gripper full: the robot asks
# to put down what it holds first, as it does for a plain pick, before the skill runs.
diagbt_transcript: 1
world: apartment
seed: 0
skills: shipped
turns:
  - user: avoid obstacles
  - user: pick up the bowl
  - wait: idle
  - expect:
      world: {holding: bowl}
  - user: find my phone
  - user: go to each room and look for it
  - user: then pick it up
  - user: done
  - user: "yes"
  - expect:
      skills: {has: [find]}
      reply: {kind: question, contains: "I'm holding the bowl. Shall I put it down first?"}
  - user: "yes"
  - expect:
      reply: {kind: tree, contains: [put the bowl, find the phone]}
      tree: {has: ["place(object=bowl", "find(object=phone)"]}
  - wait: idle
  - expect:
      status: SUCCESS
      world: {holding: phone, objects: {bowl: counter}}
