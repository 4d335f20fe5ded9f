# "say hello while you drive" when the drive is over: there is nothing to do it alongside,
# so the robot just says hello ("drive" is no step of its own here); a whole instruction
# said in parallel is still one.
diagbt_transcript: 1
world: apartment
seed: 0
skills: shipped
turns:
  - user: go to the kitchen
  - wait: idle
  - user: say hello while you drive
  - expect:
      reply: {kind: tree, contains: "say 'hello'"}
      tree: {has: ["say(text=hello)"], lacks: [drive]}
  - wait: idle
  - expect:
      status: SUCCESS
  - user: go to the living room and say hi at the same time
  - expect:
      reply: {kind: tree}
      tree: {has: [parallel, "say(text=hi)", "go_to(target=living_room)"]}
