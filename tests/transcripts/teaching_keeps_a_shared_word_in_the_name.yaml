# "set the table" taught with the kitchen table: "the table" fits two tables, so it is
# part of the chore's name (set_the_table), not a parameter; a later "set the table" runs
# it without asking which table.
diagbt_transcript: 1
world: apartment
seed: 0
skills: shipped
turns:
  - user: set the table
  - user: put the plate on the kitchen table
  - user: done
  - expect:
      reply: {kind: question, contains: "To set the table, I'll: 1. put the plate on the kitchen table"}
  - user: "yes"
  - expect:
      skills: {has: [set_the_table], lacks: [set], params: {set_the_table: []}}
      reply: {kind: tree, contains: "I'll set the table."}
  - wait: idle
  - expect:
      status: SUCCESS
      world: {objects: {plate: kitchen_table}}
  - user: set the table
  - expect:
      reply: {kind: tree, contains: "I'll set the table."}
      asked: false
