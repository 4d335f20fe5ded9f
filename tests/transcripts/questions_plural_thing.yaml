# What the robot says of a plural thing agrees with it: the keys "are", and "them".
diagbt_transcript: 1
world: apartment
seed: 0
skills: shipped
turns:
  - user: pick up the keys
  - wait: idle
  - user: put the keys back
  - wait: idle
  - user: put the keys back
  - expect:
      reply: {kind: info, contains: "The keys are already on the shoe rack."}
  - user: pick up the keys
  - wait: idle
  - user: pick up the remote
  - expect:
      reply: {kind: question, contains: "I'm holding the keys. Shall I put them down first?"}
  - user: "yes"
  - wait: idle
  - expect:
      status: SUCCESS
      world: {holding: remote, objects: {keys: shoe_rack}}
