# An action the robot does not have: it says what it can do; "no" drops it, "yes" teaches it.
diagbt_transcript: 1
world: apartment
seed: 0
skills: shipped
turns:
  - user: fly
  - expect:
      reply: {kind: question, contains: ["I can't fly", "I can go to places", "open and close doors"]}
  - user: "no"
  - expect:
      reply: {contains: "won't fly"}
      asked: false
  - user: dance
  - expect:
      reply: {kind: question, contains: "I can't dance"}
  - user: yes
  - expect:
      reply: {kind: question, contains: "how to dance"}
  - user: switch on the tv, then say la la la
  - user: that's it
  - expect:
      reply: {kind: question, contains: ["1. switch on the tv", "2. say la la la"]}
  - user: yes
  - expect:
      skills: {has: [dance]}
      reply: {kind: tree}
  - wait: idle
  - expect:
      status: SUCCESS
      world: {devices: {tv: "on"}}
  - user: dance
  - expect:
      asked: false
      tree: {has: ["dance()"]}
