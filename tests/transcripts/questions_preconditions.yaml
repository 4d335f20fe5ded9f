# Preconditions that cannot hold: the gripper is full (put it down first? yes / no), and an
# object whose place the robot does not know (shall I look for it? yes).
diagbt_transcript: 1
world: apartment
seed: 0
skills: shipped
turns:
  - user: pick up the bowl
  - wait: idle
  - expect:
      status: SUCCESS
      world: {holding: bowl}
  - user: pick up the cup
  - expect:
      reply: {kind: question, contains: "I'm holding the bowl. Shall I put it down first?"}
  - user: yes
  - expect:
      tree: {has: ["place(object=bowl", "pick(object=cup)"]}
  - wait: idle
  - expect:
      status: SUCCESS
      world: {holding: cup, objects: {bowl: counter}}
  - user: pick up the spoon
  - expect:
      reply: {kind: question, contains: "I'm holding the cup"}
  - user: no, leave it
  - expect:
      reply: {contains: "won't pick up the spoon"}
      world: {holding: cup}
  - user: go to my phone
  - expect:
      reply: {kind: question, contains: "I don't know where the phone is"}
  - user: yes please
  - expect:
      reply: {kind: tree, contains: look for the phone in every room}
  - wait: idle
  - expect:
      status: SUCCESS
      world: {robot_room: bedroom, known: {phone: true}}
