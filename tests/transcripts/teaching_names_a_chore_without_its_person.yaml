# "make me a coffee" taught with steps that name no thing of the request: the skill is
# make_coffee with no parameter, said back as "make coffee", and "make coffee" and "make a
# coffee" both call it (each said while it runs starts it again).
diagbt_transcript: 1
world: apartment
seed: 0
skills: shipped
turns:
  - user: make me a coffee
  - user: go to the kitchen
  - user: switch the microwave on
  - user: wait 3 seconds
  - user: switch the microwave off
  - user: bring me the cup
  - user: done
  - expect:
      reply: {kind: question, contains: "To make you a coffee, I'll: 1. go to the kitchen"}
  - user: "yes"
  - expect:
      skills: {has: [make_coffee], params: {make_coffee: []}}
      reply: {kind: tree, contains: "I'll make you a coffee."}
  - user: make coffee
  - expect:
      reply: {kind: tree, contains: "make you a coffee"}
      tree: {has: ["make_coffee()"]}
  - user: make a coffee
  - expect:
      reply: {kind: tree, contains: "make you a coffee"}
      tree: {has: ["make_coffee()"]}
  - wait: idle
  - expect:
      status: SUCCESS
      world: {objects: {cup: user}}
