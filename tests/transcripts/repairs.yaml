# Standard repairs made with no question, visibly, and said: a closed container holding
# the target, a closed door on the way, fetching what is to be given.
diagbt_transcript: 1
world: apartment
seed: 0
skills: shipped
turns:
  - user: pick up the apple
  - expect:
      reply: {kind: tree, contains: ["open the fridge", "pick up the apple"]}
      asked: false
      tree: {has: ["open(target=fridge)", "pick(object=apple)"]}
  - wait: idle
  - expect:
      status: SUCCESS
      world: {holding: apple, containers: {fridge: open}}
  - user: put the apple on the counter
  - wait: idle
  - user: go to the bathroom
  - expect:
      reply: {kind: tree, contains: "open the bathroom door and go to the bathroom"}
  - wait: idle
  - expect:
      status: SUCCESS
      world: {robot_room: bathroom, doors: {bathroom_door: open}}
  - user: bring me the book
  - expect:
      reply: {kind: tree, contains: ["pick up the book", "give you the book"]}
      tree: {has: ["go_to(target=book)", "pick(object=book)", "go_to(target=user)", "give(object=book)"]}
  - wait: idle
  - expect:
      status: SUCCESS
      world: {objects: {book: user, apple: counter}}
