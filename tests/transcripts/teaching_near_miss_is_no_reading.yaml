# A learned skill is read only from its own words: after teaching "tidy up", "clean the
# mug" is no reading of it (it is offered to be learned), while "tidy up" still is.
diagbt_transcript: 1
world: apartment
seed: 0
skills: shipped
turns:
  - user: let me teach you how to tidy up
  - user: pick up the book
  - user: put it on the shelf
  - user: done
  - user: "yes"
  - wait: idle
  - user: clean the mug
  - expect:
      reply: {kind: question, contains: "I don't know how to clean the mug yet."}
  - user: never mind
  - user: tidy up
  - expect:
      reply: {kind: tree, contains: "I'll tidy up."}
