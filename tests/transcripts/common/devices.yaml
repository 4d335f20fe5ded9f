# A device of either world answers as any other: "is the tv on?" (the apartment's tv,
# the office's screen) is answered, switched, and answered again; "is anything on?".
diagbt_transcript: 1
world: apartment
seed: 0
skills: shipped
turns:
  - user: is the tv on?
  - wait: idle
  - expect:
      reply: {kind: info, contains: "No, the"}
  - user: is anything on?
  - expect:
      reply: {kind: info, contains: "Nothing is on."}
  - user: turn on the tv
  - expect:
      reply: {kind: tree, contains: "switch on the"}
  - wait: idle
  - expect:
      status: SUCCESS
  - user: is the tv on?
  - wait: idle
  - expect:
      reply: {kind: info, contains: "Yes, the"}
  - user: if the tv is on, turn it off
  - wait: idle
  - expect:
      status: SUCCESS
  - user: is the tv off?
  - wait: idle
  - expect:
      reply: {kind: info, contains: "Yes, the"}
