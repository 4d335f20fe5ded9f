# A condition said as a follow-up while the task runs ("but only if the tv is on"): the
# check goes in before the step running now, like "first check if the tv is on", never a
# new task to learn. The tv is off: the robot stops.
diagbt_transcript: 1
world: apartment
seed: 0
skills: shipped
turns:
  - user: go to the kitchen
  - wait: 1
  - user: but only if the tv is on
  - expect:
      reply: {kind: confirm, contains: "the tv is on"}
      asked: false
      tree: {has: ["is_on(target=tv)", "go_to(target=kitchen)"], edited: [is_on]}
  - wait: idle
  - expect:
      status: FAILURE
      world: {robot_room: {not: kitchen}}
  - user: switch on the tv
  - wait: idle
  - user: go to the kitchen
  - wait: 1
  - user: only if the tv is on
  - expect:
      tree: {has: ["is_on(target=tv)"]}
  - wait: idle
  - expect:
      status: SUCCESS
      world: {robot_room: kitchen}
