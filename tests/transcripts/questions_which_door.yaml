# Answering "which door?" with a door's name: the answer fills the question, it is not a
# new task ("the bedroom door" is the door, though a check's synonym "the X is open"
# starts with "the"). A plan that goes on only if a door is open does not open it on the
# way: "go to the bedroom if the bedroom door is open" plans no "open the bedroom door".
# "The door" of a request that names a place is the one door on the way there.
diagbt_transcript: 1
world: apartment
seed: 0
skills: shipped
turns:
  - user: go to the door
  - expect:
      reply: {kind: question, contains: Which door}
  - user: the bedroom door
  - expect:
      reply: {kind: tree, contains: go to the bedroom door}
      tree: {has: ["go_to(target=bedroom_door)"], lacks: ["open(target=bedroom_door)"]}
  - user: stop
  - user: go to the bedroom but only if the door is open
  - expect:
      reply: {kind: tree, contains: "I'll go to the bedroom if the bedroom door is open"}
      tree: {has: ["is_open(target=bedroom_door)", "go_to(target=bedroom)"],
             count: {name: open, is: 0}}
  - wait: idle
  - expect:
      status: SUCCESS
      reply: {contains: "Nothing to do: the bedroom door is not open"}
      world: {robot_room: {not: bedroom}}
