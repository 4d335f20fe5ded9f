diagbt_transcript: 1
world: apartment
seed: 0
skills: shipped
# The robot sees the remote on the couch; someone moves it while the robot is in the
# kitchen; the search for it starts where the robot last saw it, then the other rooms.
turns:
  - user: go to the coffee table
  - wait: idle
  - expect:
      world: {robot_room: living_room, known: {remote: true},
              last_seen: {remote: {place: couch, room: living_room}}}
  - user: go to the kitchen
  - wait: idle
  - move: {thing: remote, to: coffee_table}
  - expect:
      world: {known: {remote: false}, last_seen: {remote: {place: couch, room: living_room}}}
  - user: bring me the remote
  - expect:
      reply: {kind: question, contains: "I don't know where the remote is"}
  - user: yes
  - expect:
      reply: {kind: tree, contains: "look first where I last saw the remote, on the couch, then in every other room"}
      tree: {has: ["go_to(target=couch)", "look_for(object=remote)", "go_to(target=bedroom)"],
             lacks: ["go_to(target=living_room)"]}
  - wait: idle
  - expect:
      status: SUCCESS
      world: {objects: {remote: user}, known: {remote: true}}
      tree: {succeeded: ["go_to(target=couch)", "look_for(object=remote)"],
             lacks: []}
