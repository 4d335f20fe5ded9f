# "what can you do?" says what the robot can do and, once it has been taught, the skills
# it was taught (before any lesson it says no more).
diagbt_transcript: 1
world: apartment
seed: 0
skills: shipped
turns:
  - user: what can you do?
  - expect:
      reply: {kind: info, contains: "teach me something new."}
      asked: false
  - user: dance
  - user: "yes"
  - user: say la la la
  - user: done
  - user: "yes"
  - expect:
      skills: {has: [dance]}
  - user: stop
  - user: what can you do?
  - expect:
      reply: {kind: info, contains: ["I can go to places", "You taught me to dance."]}
      asked: false
