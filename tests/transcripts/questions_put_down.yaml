# "put down the keys" names no place: the robot puts what it holds down where it is (or
# where the steps before it take it), as it does before picking up something else. A
# thing it does not hold is said not held ("I'm not holding the bowl."), unless steps
# before take the robot somewhere.
diagbt_transcript: 1
world: apartment
seed: 0
skills: shipped
turns:
  - user: pick up the keys
  - wait: idle
  - expect:
      world: {holding: keys}
  - user: put down the bowl
  - expect:
      reply: {kind: info, contains: "I'm not holding the bowl."}
  - user: put down the keys
  - expect:
      reply: {kind: tree, contains: put the keys on the shoe rack}
  - wait: idle
  - expect:
      status: SUCCESS
      world: {holding: null, objects: {keys: shoe_rack}}
  - user: pick up the remote
  - wait: idle
  - user: put it down
  - expect:
      reply: {kind: tree, contains: put the remote on the couch}
  - wait: idle
  - expect:
      status: SUCCESS
      world: {holding: null, objects: {remote: couch}}
  # a step that names no place after steps that take the robot somewhere puts the thing
  # down there, without asking where, what the robot holds then included (the cup it
  # picks up first)
  - user: pick up the keys
  - wait: idle
  - user: go to the kitchen and put down the keys
  - expect:
      reply: {kind: tree, contains: put the keys in the kitchen}
  - wait: idle
  - expect:
      status: SUCCESS
      world: {holding: null, robot_room: kitchen, objects: {keys: kitchen}}
  - user: pick up the cup, go to the living room and put it down
  - expect:
      reply: {kind: tree, contains: put the cup in the living room}
  - wait: idle
  - expect:
      status: SUCCESS
      world: {holding: null, robot_room: living_room, objects: {cup: living_room}}
  # a thing the robot does not hold, after steps that take it somewhere, is put down
  # there too: it is fetched first; holding something else, it asks about that first
  - user: go to the bedroom and put down the book
  - expect:
      reply: {kind: tree, contains: put the book in the bedroom}
  - wait: idle
  - expect:
      status: SUCCESS
      world: {holding: null, robot_room: bedroom, objects: {book: bedroom}}
  - user: pick up the book
  - wait: idle
  - user: go to the kitchen and put down the keys
  - expect:
      reply: {kind: question, contains: holding the book}
