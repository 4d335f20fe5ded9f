# "never mind the cup" under "avoid obstacles": the cup's steps go with their guards
# (no fallback is left holding only obstacle_ahead() and avoid_obstacle()), and so does
# the guarded drive to you that only led to giving it; the drive to the bathroom finishes.
diagbt_transcript: 1
world: apartment
seed: 0
skills: shipped
turns:
  - user: avoid obstacles
  - user: go to the bathroom
  - wait: 2
  - user: then bring me the cup
  - user: never mind the cup
  - expect:
      reply: {kind: confirm, contains: "OK, I won't go to the cup, pick up the cup, go to you and give you the cup."}
      tree: {has: ["go_to(target=bathroom)", "obstacle_ahead()"], lacks: ["go_to(target=cup)", "pick(object=cup)", "go_to(target=user)"]}
  - wait: idle
  - expect:
      status: SUCCESS
      world: {robot_room: bathroom, objects: {cup: counter}}
