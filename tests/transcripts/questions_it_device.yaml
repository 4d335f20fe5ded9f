# "it" in the next turn is the last thing named that fits the step, not only an object:
# "turn the tv on", then "turn it off" turns the tv off; "open the fridge", then "close
# it". An object named before still is "it" for a step that needs an object.
diagbt_transcript: 1
world: apartment
seed: 0
skills: shipped
turns:
  - user: pick up the apple
  - user: turn the tv on
  - wait: idle
  - expect:
      world: {devices: {tv: "on"}}
  - user: turn it off
  - expect:
      reply: {kind: tree, contains: switch off the tv}
  - wait: idle
  - expect:
      status: SUCCESS
      world: {devices: {tv: "off"}}
  - user: open the fridge
  - wait: idle
  - user: close it
  - expect:
      reply: {kind: tree, contains: close the fridge}
  - wait: idle
  - expect:
      status: SUCCESS
      world: {containers: {fridge: closed}}
  - user: pick up the cup
  - wait: idle
  - user: switch on the stove
  - wait: idle
  - user: put it on the kitchen table
  - expect:
      reply: {kind: tree, contains: put the cup on the kitchen table}
