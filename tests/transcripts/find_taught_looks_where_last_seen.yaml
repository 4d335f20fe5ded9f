diagbt_transcript: 1
world: apartment
seed: 0
skills: shipped
# With a taught search (find), "find the remote" after the remote was moved out of the
# robot's sight looks first where the robot last saw it (and sees it there), then would
# run the taught search.
turns:
  - user: find my phone
  - expect:
      reply: {kind: question, contains: "how to find your phone"}
  - user: go to each room and look for it
  - user: then pick it up
  - user: done
  - user: yes
  - expect:
      skills: {has: [find]}
  - wait: idle
  - expect:
      status: SUCCESS
      world: {holding: phone}
  - user: put it down
  - wait: idle
  - user: go to the kitchen
  - wait: idle
  - expect:
      world: {known: {remote: true}, last_seen: {remote: {place: couch, room: living_room}}}
  - move: {thing: remote, to: coffee_table}
  - user: find the remote
  - expect:
      reply: {kind: tree, contains: "look first where I last saw the remote, on the couch, then find the remote"}
      tree: {has: ["go_to(target=couch)", "look_for(object=remote)", "find(object=remote)"]}
  - wait: idle
  - expect:
      status: SUCCESS
      world: {known: {remote: true},
              last_seen: {remote: {place: coffee_table, room: living_room}}}
      tree: {succeeded: ["go_to(target=couch)", "look_for(object=remote)"]}
