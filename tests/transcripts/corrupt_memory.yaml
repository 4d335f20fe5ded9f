# A hand-broken skill file in the memory folder: the session starts, says which file and
# line it skipped, still learns and saves new skills, and never rewrites the broken file
# (tests/dialogue/test_transcripts.py checks it is byte-identical afterwards).
diagbt_transcript: 1
world: apartment
seed: 0
skills: memory_corrupt
turns:
  - expect:
      startup: {kind: error, contains: ["skipped 1 skill file", "tidy_up.yaml"]}
      skills: {problems: 1, lacks: [tidy_up]}
  - user: go to the kitchen
  - wait: idle
  - expect:
      status: SUCCESS
      world: {robot_room: kitchen}
  - user: dance
  - user: yes
  - user: say la la la
  - user: done
  - user: yes
  - expect:
      skills: {has: [dance], problems: 1}
