# The office world: every device and container answers and is handled as the
# apartment's are (the lamp and the printer as the tv, the supply cabinet as the
# fridge), the copy room door is opened on the way, and charging goes to the power
# station, the office's dock.
diagbt_transcript: 1
world: office
seed: 0
skills: shipped
turns:
  - user: is the lamp on?
  - wait: idle
  - expect:
      reply: {kind: info, contains: "No, the lamp is off."}
  - user: turn on the printer
  - expect:
      reply: {kind: tree, contains: "I'll open the copy room door and switch on the printer."}
  - wait: idle
  - expect:
      status: SUCCESS
      world: {devices: {printer: "on"}, doors: {copy_room_door: open}}
  - user: is anything on?
  - expect:
      reply: {kind: info, contains: "The printer is on."}
  - user: is the supply cabinet open?
  - wait: idle
  - expect:
      reply: {kind: info, contains: "No, the supply cabinet is not open."}
  - user: put the paper on the shelf
  - expect:
      reply: {kind: tree, contains: "open the supply cabinet, pick up the paper and put the paper on the shelf"}
  - wait: idle
  - expect:
      status: SUCCESS
      world: {objects: {paper: paper_shelf}}
  - user: get me the milk
  - expect:
      reply: {kind: tree, contains: "open the fridge, pick up the milk and give you the milk"}
  - wait: idle
  - expect:
      status: SUCCESS
      world: {objects: {milk: user}}
  - user: charge
  - expect:
      reply: {kind: tree, contains: "I'll go to the power station and charge my battery."}
  - wait: idle
  - expect:
      status: SUCCESS
      world: {robot_near: power_station}
