# A lesson whose skill name is that of a hand-broken file in the memory folder
# (memory_corrupt/tidy_up.yaml): the broken file is left byte-identical (checked by
# tests/dialogue/test_transcripts.py), the lesson is not lost but kept as tidy_up_2, the
# robot says why, and "tidy up" calls it the next time.
diagbt_transcript: 1
world: apartment
seed: 0
skills: memory_corrupt
turns:
  - expect:
      startup: {kind: error, contains: ["skipped 1 skill file", "tidy_up.yaml"]}
  - user: tidy up
  - expect:
      reply: {kind: question, contains: "Shall I learn it?"}
  - user: yes
  - user: say tidying
  - user: done
  - user: yes
  - expect:
      reply: {contains: ["I kept it as 'tidy_up_2'", "tidy_up.yaml", "I left that file as it is"]}
      skills: {has: [tidy_up_2], lacks: [tidy_up], problems: 1}
  - wait: idle
  - user: tidy up
  - expect:
      reply: {kind: tree, contains: "tidy up"}
      asked: false
