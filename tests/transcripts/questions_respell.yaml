# A misspelled verb ("swich", "opne", "pik") is asked about, not offered as a lesson:
# "Did you mean 'switch on the tv'?" yes does it, no goes on to the lesson as before.
# A verb no skill is near ("wash") is still offered as a lesson, and so is a real word a
# letter away from a verb ("lock" is neither "unlock" nor "dock": "dock the bedroom door"
# would drop the door).
diagbt_transcript: 1
world: apartment
seed: 0
skills: shipped
turns:
  - user: swich on the tv
  - expect:
      reply: {kind: question, contains: "Did you mean 'switch on the tv'?"}
  - user: yes
  - expect:
      reply: {kind: tree, contains: "I'll switch on the tv."}
  - wait: idle
  - expect:
      status: SUCCESS
  - user: go to the kitchen and pik up the bowl
  - expect:
      reply: {kind: question, contains: "Did you mean 'go to the kitchen and pick up the bowl'?"}
  - user: "1"
  - expect:
      reply: {kind: tree, contains: "pick up the bowl"}
  - wait: idle
  - expect:
      status: SUCCESS
      world: {holding: bowl}
  - user: opne the fridge
  - user: no
  - expect:
      reply: {kind: question, contains: "I don't know how to opne the fridge yet"}
  - user: never mind
  - user: dry the dishes
  - expect:
      reply: {kind: question, contains: "I can't dry the dishes"}
  - user: never mind
  - user: lock the bedroom door
  - expect:
      reply: {kind: question, contains: "I don't know how to lock the bedroom door yet"}
