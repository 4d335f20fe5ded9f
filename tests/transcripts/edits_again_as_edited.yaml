# "try again" (and "do it again", "retry") after the plan was edited while it ran plans
# the last plan as edited, "also bring me the keys" included, not the first request
# alone. A plan that fails after an edit ("then switch on the tv" on a way the box
# blocks) is tried again with both steps, and the habit said since guards the drive.
# "I meant the living room" once the edited plan is done corrects that plan, not the
# first request alone, so the tv step is kept; the tv is off by then, which is said
# instead of listing the step.
diagbt_transcript: 1
world: apartment
seed: 0
skills: shipped
turns:
  - user: bring me the cup
  - wait: 2
  - user: also bring me the keys
  - wait: 1
  - user: stop
  - user: try again
  - expect:
      reply: {kind: tree, contains: "give you the cup, pick up the keys and give you the keys"}
      tree: {has: ["pick(object=cup)", "pick(object=keys)"]}
  - wait: 2
  - user: stop
  - user: do it again
  - expect:
      reply: {kind: tree, contains: "pick up the keys and give you the keys"}
      tree: {has: ["pick(object=cup)", "pick(object=keys)"]}
  - wait: idle
  - expect:
      status: SUCCESS
      world: {objects: {cup: user, keys: user}}
  - user: go to the bedroom
  - wait: 1
  - user: then switch on the tv
  - wait: idle
  - expect:
      status: FAILURE
      reply: {kind: question, contains: "A box is in my way"}
  - user: avoid obstacles
  - user: retry
  - expect:
      reply: {kind: tree, contains: "go to the bedroom and switch on the tv"}
      tree: {has: ["go_to(target=bedroom)", "switch_on(target=tv)", "avoid_obstacle"]}
  - wait: idle
  - expect:
      status: SUCCESS
      world: {devices: {tv: "on"}}
  - user: go to the kitchen
  - wait: 1
  - user: then switch off the tv
  - wait: idle
  - expect:
      status: SUCCESS
      world: {devices: {tv: "off"}}
  - user: no, I meant the living room
  - expect:
      reply: {kind: info, contains: "The tv is already off."}
      tree: {has: ["go_to(target=living_room)", "switch_off(target=tv)"]}
