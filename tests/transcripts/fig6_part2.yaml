# The second half of the paper's Fig. 6 story, in a NEW process that shares the memory
# folder of fig6_part1.yaml (tests/dialogue/test_transcripts.py runs them in turn):
# the learned `find` runs for the keys with no question.
diagbt_transcript: 1
world: apartment
seed: 0
skills: shipped
turns:
  - expect:
      skills: {has: [find]}
  - user: find the keys
  - expect:
      reply: {kind: tree, contains: find the keys}
      asked: false
      tree: {has: ["find(object=keys)", "look_for(object=keys)"]}
  - wait: idle
  - expect:
      status: SUCCESS
      world: {holding: keys, objects: {keys: robot}}
