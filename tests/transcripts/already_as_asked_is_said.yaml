# A step whose thing is already as asked is said so ("The fridge is already closed."),
# not "I'll close the fridge." then "Done.": a plan with nothing else to do starts
# nothing; "switch off everything" says the ones already off in one line; "close all the
# doors" says the shut ones and closes the rest, naming only those in its plan.
diagbt_transcript: 1
world: apartment
seed: 0
skills: shipped
turns:
  - user: close the fridge
  - expect:
      reply: {kind: info, contains: "The fridge is already closed."}
      status: NONE
  - user: open the kitchen door
  - expect:
      reply: {kind: info, contains: "The kitchen door is already open."}
  - user: switch off the tv
  - expect:
      reply: {kind: info, contains: "The tv is already off."}
  - user: switch off everything
  - expect:
      reply: {kind: info, contains: "the lamp, the game console and the kettle are already off."}
      status: NONE
  - user: switch on the tv
  - wait: idle
  - user: turn on the tv
  - expect:
      reply: {kind: info, contains: "The tv is already on."}
  - user: close all the doors
  - expect:
      reply: {kind: tree, contains: "close the kitchen door and close the living room door."}
  - wait: idle
  - expect:
      status: SUCCESS
      world: {doors: {kitchen_door: closed, bathroom_door: closed}}
