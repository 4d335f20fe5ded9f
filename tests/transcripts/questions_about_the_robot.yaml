# Questions about the robot itself are answered from what it knows, never taught: where
# it is, its battery, what it sees, why its last task ended, and small talk ("where are
# you?" said "I can tell you where a thing is"; "why did you stop?", "how are you" and
# "what do you see?" were not understood; "are you there?" said "I can't are you there").
diagbt_transcript: 1
world: apartment
seed: 0
skills: shipped
turns:
  - user: where are you?
  - expect:
      reply: {kind: info, contains: "I'm in the hallway, at the charging dock."}
      asked: false
  - user: why did you stop?
  - expect:
      reply: {kind: info, contains: "Nothing: I'm waiting"}
  - user: how is your battery?
  - expect:
      reply: {kind: info, contains: "My battery is at 100%."}
  - user: go to the couch
  - wait: idle
  - user: what do you see?
  - expect:
      reply: {kind: info, contains: "I can see the book, the remote and the pillow."}
  - user: why did you stop?
  - expect:
      reply: {kind: info, contains: "I didn't stop: I finished what you asked (go to the couch)."}
  - user: go to the bedroom
  - wait: idle
  - expect:
      status: FAILURE
      reply: {kind: question, contains: "A box is in my way. Shall I go round it?"}
  - user: what happened?
  - expect:
      reply: {kind: info, contains: "I couldn't finish: blocked by box."}
  - user: go to the kitchen
  - user: stop
  - user: why did you stop
  - expect:
      reply: {kind: info, contains: "You asked me to stop."}
  - user: is the tv on?
  - wait: idle
  - user: why
  - expect:
      reply: {kind: info, contains: "No, the tv is off."}
  - user: how are you
  - expect:
      reply: {kind: info, contains: "I'm fine"}
  - user: who are you?
  - expect:
      reply: {kind: info, contains: "I'm the robot of this home"}
  - user: are you there?
  - expect:
      reply: {kind: info, contains: Hello}
      asked: false
