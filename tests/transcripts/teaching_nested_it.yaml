# A nested lesson for a step that says "it" ("find my phone": "search the whole house
# for it"): its "it" is the thing the outer lesson is about, so the nested skill takes it
# as a parameter and its own steps can say "it" too ("look for it" is a step on that
# parameter, not asked about). Both skills are then reused for the keys.
diagbt_transcript: 1
world: apartment
seed: 0
skills: shipped
turns:
  - user: go to the bedroom and avoid obstacles if you encounter them
  - wait: idle
  - user: find my phone
  - user: search the whole house for it
  - expect:
      reply: {kind: question, contains: "how to search the whole house for it either"}
  - user: go to each room and look for it
  - expect:
      reply: {kind: question, contains: "What next"}
  - user: done
  - expect:
      reply: {kind: question, contains: ["search the whole house for something", "1. go to each room and look for it"]}
  - user: yes
  - expect:
      reply: {kind: question, contains: "Back to find your phone"}
  - user: pick it up
  - user: done
  - expect:
      reply: {kind: question, contains: ["1. search the whole house for it", "2. pick it up"]}
  - user: yes
  - expect:
      skills: {has: [find, search_whole_house_for]}
      reply: {kind: tree, contains: find the phone}
  - wait: idle
  - expect:
      status: SUCCESS
      world: {holding: phone}
  - user: give it to me
  - wait: idle
  - user: find the keys
  - expect:
      reply: {kind: tree, contains: find the keys}
      asked: false
  - wait: idle
  - expect:
      status: SUCCESS
      world: {holding: keys}
