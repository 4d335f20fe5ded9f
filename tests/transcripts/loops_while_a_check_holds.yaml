# "while C, X" with C a check is a loop: X again and again while C holds (one round, then
# a pause), done with SUCCESS once C no longer holds. Closing the fridge, said beside the
# running loop, ends "while the fridge is open say hello"; switching the tv on ends
# "while the tv is off, wait".
diagbt_transcript: 1
world: apartment
seed: 0
skills: shipped
turns:
  - user: open the fridge
  - wait: idle
  - user: while the fridge is open say hello
  - expect:
      reply: {kind: tree, contains: "again and again while the fridge is open"}
      tree: {has: [while_do_else, keep_running_until_failure, "is_open(target=fridge)",
                   "say(text=hello)"], lacks: [parallel]}
  - wait: 8
  - expect:
      status: RUNNING
      world: {containers: {fridge: open}}
  - user: close the fridge at the same time
  - wait: idle
  - expect:
      status: SUCCESS
      world: {containers: {fridge: closed}}
  - user: while the tv is off, wait
  - expect:
      reply: {kind: tree, contains: "wait while the tv is off"}
      tree: {has: [while_do_else, "is_on(target=tv)", wait]}
  - wait: 10
  - expect:
      status: RUNNING
      world: {devices: {tv: "off"}}
  - user: switch on the tv at the same time
  - wait: idle
  - expect:
      status: SUCCESS
      world: {devices: {tv: "on"}}
