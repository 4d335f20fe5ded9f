# Contrast ("if you can't find it, tell me") puts a fallback round the search; parallel
# ("say hello while you drive") runs beside the current step.
diagbt_transcript: 1
world: apartment
seed: 0
skills: shipped
turns:
  - user: go to the bathroom and look for the remote
  - wait: 1
  - user: if you can't find it, tell me
  - expect:
      reply: {kind: confirm, contains: if that fails}
      tree: {has: [fallback, "say(text=I couldn't find the remote)"], edited: [say]}
  - wait: idle
  - expect:
      status: SUCCESS
      world: {robot_room: bathroom}
  - user: go to the kitchen
  - wait: 1
  - user: say hello while you drive
  - expect:
      reply: {kind: confirm, contains: at the same time}
      tree: {has: [parallel, "say(text=hello)", "go_to(target=kitchen)"], edited: [parallel]}
  - wait: idle
  - expect:
      status: SUCCESS
      world: {robot_room: kitchen}
