# Charging needs the world's dock, whatever the world calls it (the charging dock, the
# power station): asked to charge anywhere else, the robot drives there first.
diagbt_transcript: 1
world: apartment
seed: 0
skills: shipped
turns:
  - user: go to the kitchen
  - wait: idle
  - user: charge your battery
  - expect:
      reply: {kind: tree, contains: "and charge my battery."}
  - wait: idle
  - expect:
      status: SUCCESS
  - user: charge
  - expect:
      reply: {kind: tree, contains: "I'll charge my battery."}
  - wait: idle
  - expect:
      status: SUCCESS
  - user: go to the dock
  - wait: idle
  - expect:
      status: SUCCESS
