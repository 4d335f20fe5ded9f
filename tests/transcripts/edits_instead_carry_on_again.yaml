# Follow-ups a person says to a running plan: "actually, X instead" corrects the step of
# that kind ("OK, the stove instead of the tv."), "don't do that" takes the edit back,
# "carry on" after a stop runs on from the halted step with a habit said meanwhile, and
# "try again" plans the last request anew, never a task to learn.
diagbt_transcript: 1
world: apartment
seed: 0
skills: shipped
turns:
  - user: go to the living room
  - wait: 2
  - user: and then turn on the tv
  - user: actually, turn on the stove instead
  - expect:
      reply: {kind: confirm, contains: "OK, the stove instead of the tv."}
      tree: {has: ["switch_on(target=stove)"], lacks: ["switch_on(target=tv)"]}
  - user: wait, don't do that
  - expect:
      reply: {kind: confirm, contains: "Undone (it was: the stove instead of the tv)."}
      tree: {has: ["switch_on(target=tv)"]}
  - user: stop
  - user: continue
  - expect:
      reply: {kind: confirm, contains: "OK, carrying on: I'll go to the living room and switch on the tv."}
  - wait: idle
  - expect:
      status: SUCCESS
      world: {devices: {tv: "on"}}
  - user: carry on
  - expect:
      reply: {kind: info, contains: "I haven't stopped anything to carry on with."}
  - user: go to the bedroom
  - wait: idle
  - expect:
      status: FAILURE
      reply: {kind: question, contains: "A box is in my way"}
  - user: avoid obstacles
  - user: try again
  - expect:
      reply: {kind: tree, contains: "go to the bedroom"}
  - wait: idle
  - expect:
      status: SUCCESS
      world: {robot_room: bedroom}
  - user: go to the kitchen
  - wait: 2
  - user: instead, switch off the tv
  - expect:
      reply: {kind: tree, contains: "I stopped what I was doing. I'll switch off the tv."}
  - wait: idle
  - expect:
      status: SUCCESS
      world: {robot_room: living_room, devices: {tv: "off"}}
