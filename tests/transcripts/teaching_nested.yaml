# Teaching with all its turns: steps in one message, a step that is itself unknown (a
# nested lesson), the numbered read-back, fixing a step, and running the new skill.
diagbt_transcript: 1
world: apartment
seed: 0
skills: shipped
turns:
  - user: serve breakfast
  - expect:
      reply: {kind: question, contains: "I can't serve breakfast"}
  - user: yes
  - expect:
      reply: {kind: question, contains: "how to serve breakfast"}
  - user: first make toast, then bring me the plate
  - expect:
      reply: {kind: question, contains: "how to make toast either"}
  - user: switch on the stove
  - user: done
  - expect:
      reply: {kind: question, contains: ["To make toast", "1. switch on the stove"]}
  - user: yes
  - expect:
      reply: {kind: question, contains: ["Now I know how to make toast", "Back to serve breakfast"]}
      skills: {has: [make_toast], lacks: [serve_breakfast]}
  - user: done
  - expect:
      reply: {kind: question, contains: ["1. make toast", "2. bring you the plate"]}
  - user: no, step 2 is bring me the bowl
  - expect:
      reply: {kind: question, contains: ["1. make toast", "2. bring you the bowl"]}
  - user: yes
  - expect:
      skills: {has: [serve_breakfast, make_toast]}
      reply: {kind: tree, contains: serve breakfast}
  - wait: idle
  - expect:
      status: SUCCESS
      world: {devices: {stove: "on"}, objects: {bowl: user}}
