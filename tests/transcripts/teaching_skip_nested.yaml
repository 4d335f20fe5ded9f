# "skip" is a way out of a nested lesson: said in one that has no steps yet, the step it
# was for is left out and the lesson above goes on ("... leave out 'buff the counter'
# ... Back to clean the counter"). After "too many new things at once", "skip" leaves out
# just that step.
diagbt_transcript: 1
world: apartment
seed: 0
skills: shipped
turns:
  - user: tidy up the kitchen
  - user: go to the kitchen
  - user: clean the counter
  - expect:
      reply: {kind: question, contains: "how to clean the counter either"}
  - user: buff the counter
  - expect:
      reply: {kind: question, contains: "how to buff the counter either"}
  - user: polish the shine
  - expect:
      reply: {kind: question, contains: "too many new things"}
  - user: skip
  - expect:
      reply: {kind: question, contains: "What next"}
  - user: skip
  - expect:
      reply: {kind: question, contains: ["leave out 'buff the counter'", "Back to clean the counter"]}
  - user: skip
  - expect:
      reply: {kind: question, contains: ["leave out 'clean the counter'", "Back to tidy up the kitchen"]}
  - user: switch on the stove
  - user: done
  - expect:
      reply: {kind: question, contains: ["1. go to the kitchen", "2. switch on the stove. Is that right?"]}
  - user: yes
  - expect:
      skills: {has: [tidy_up], lacks: [clean, buff]}
      reply: {kind: tree}
  - wait: idle
  - expect:
      status: SUCCESS
      world: {robot_room: kitchen, devices: {stove: "on"}}
