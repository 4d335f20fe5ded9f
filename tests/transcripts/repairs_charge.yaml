# Charging needs the dock: asked to charge anywhere else, the robot drives there first,
# then charges.
diagbt_transcript: 1
world: apartment
seed: 0
skills: shipped
turns:
  - user: go to the kitchen
  - wait: idle
  - user: go charge yourself
  - expect:
      reply: {kind: tree, contains: "I'll go to the charging dock and charge my battery."}
      tree: {has: ["go_to(target=charging_dock)", "charge()"]}
  - wait: idle
  - expect:
      status: SUCCESS
      world: {robot_room: hallway}
  - user: charge
  - expect:
      reply: {kind: tree, contains: "I'll charge my battery."}
  - wait: idle
  - expect:
      status: SUCCESS
