# "first open the door" (or "open that door first", "first close the door", "then close
# the door") while a plan runs means the door of the plan: the one a step still to run
# names, else the one the way passes, not any of the four. With no clue in the plan it
# still asks, about the doors still shut. "wait by the door" asks which door and drives
# to it, then waits there.
diagbt_transcript: 1
world: apartment
seed: 0
skills: shipped
turns:
  - user: go to the bedroom
  - wait: 1
  - user: first open the door
  - expect:
      reply: {kind: confirm, contains: "first I'll open the bedroom door"}
      tree: {edited: ["open(target=bedroom_door)"]}
  - user: undo
  - user: open that door first
  - expect:
      reply: {kind: confirm, contains: "first I'll open the bedroom door"}
  - user: undo
  - user: first close the door
  - expect:
      reply: {kind: confirm, contains: "first I'll close the bedroom door"}
  - user: stop
  - user: go to the living room
  - wait: 1
  - user: and then close the door
  - expect:
      reply: {kind: confirm, contains: "after that I'll close the living room door"}
  - user: stop
  - user: wait 20 seconds
  - user: first open the door
  - expect:
      reply: {kind: question, contains: "Which door"}
  - user: the bathroom door
  - expect:
      reply: {kind: confirm, contains: "first I'll open the bathroom door"}
  - user: stop
  - user: wait by the door for a minute
  - expect:
      reply: {kind: question, contains: "Which door"}
  - user: the bathroom door
  - expect:
      reply: {kind: tree, contains: "go to the bathroom door and wait 1 minute"}
      tree: {has: ["go_to(target=bathroom_door)", "wait(seconds=60)"]}
  - user: stop
  - user: bring me the red mug
  - wait: 1
  - user: also bring me the mug
  - expect:
      reply: {kind: question, contains: "the red mug or the blue mug"}
