# A follow-up while running that needs a question ("put it on the table": which table?):
# the answer completes the edit, checked against the state the plan leaves (the bowl held).
diagbt_transcript: 1
world: apartment
seed: 0
skills: shipped
turns:
  - user: pick up the bowl
  - wait: 1
  - user: then put it on the table
  - expect:
      reply: {kind: question, contains: ["which table", "the kitchen table", "the coffee table"]}
      status: RUNNING
  - user: the kitchen table
  - expect:
      reply: {kind: confirm, contains: "put the bowl on the kitchen table"}
      tree: {has: ["place(object=bowl, target=kitchen_table)"], count: {name: pick, is: 1}}
  - wait: idle
  - expect:
      status: SUCCESS
      world: {holding: null, objects: {bowl: kitchen_table}}
