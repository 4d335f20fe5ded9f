diagbt_transcript: 1
world: apartment
seed: 0
skills: shipped
turns:
  - user: go to the bedroom and avoid obstacles if you encounter them
  - expect:
      reply: {kind: tree, contains: open the bedroom door}
      tree: {has: [obstacle_ahead, avoid_obstacle, open(target=bedroom_door)]}
  - wait: idle
  - expect:
      status: SUCCESS
      world: {robot_room: bedroom, doors: {bedroom_door: open}}
      tree: {succeeded: [obstacle_ahead, avoid_obstacle, "go_to(target=bedroom)"]}
  - user: find my phone
  - expect:
      reply: {kind: question, contains: "how to find your phone"}
  - user: go to each room and look for it
  - user: then pick it up
  - user: done
  - expect:
      reply: {kind: question, contains: ["1. go to each room and look for it", "2. pick it up"]}
  - user: yes
  - expect:
      reply: {kind: tree}
      skills: {has: [find]}
  - wait: idle
  - expect:
      status: SUCCESS
      world: {robot_room: bedroom, robot_near: bed, holding: phone, known: {phone: true}}
      tree: {succeeded: ["look_for(object=phone)", "pick(object=phone)"]}
  - user: bring it to me
  - wait: idle
  - expect:
      status: SUCCESS
      world: {objects: {phone: user}}
