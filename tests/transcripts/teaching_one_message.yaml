# Steps in one message with a contrast ("if you don't see it, tell me"), the instruction's
# things as parameters, "each room" as a visit of every room, and the novelty check:
# a lesson that means an existing skill is offered as a synonym instead.
diagbt_transcript: 1
world: apartment
seed: 0
skills: shipped
turns:
  - user: inspect the bathroom
  - expect:
      reply: {kind: question, contains: "how to inspect the bathroom"}
  - user: go to the bathroom and look for the towel; if you don't see it, tell me
  - user: done
  - expect:
      reply: {kind: question, contains: ["1. go to the bathroom and look for the towel; if you don't see it, tell you"]}
  - user: yes
  - expect:
      skills: {has: [inspect]}
      tree: {has: ["inspect(room=bathroom)", "say(text=I couldn't find it)"]}
  - wait: idle
  - expect:
      status: SUCCESS
      world: {robot_room: bathroom}
  - user: inspect the kitchen
  - expect:
      asked: false
      tree: {has: ["inspect(room=kitchen)", "go_to(target=kitchen)"]}
  - wait: idle
  - expect:
      status: SUCCESS
      world: {robot_room: kitchen}
  - user: avoid obstacles if you encounter them
  - expect:
      reply: {kind: confirm, contains: avoid obstacles from now on}
  - user: patrol the apartment
  - user: yes
  - user: go to each room and say all clear
  - user: done
  - user: yes
  - expect:
      skills: {has: [patrol_apartment]}
      # one loop over the rooms: its say, and one in each case that first opens a door on
      # the way if it is closed (the hallway's, the bedroom's, the bathroom's)
      tree: {count: {name: say, is: 4}}
  - wait: idle
  - expect:
      status: SUCCESS
  - user: make the rounds
  - user: yes
  - user: go to each room and say all clear
  - user: done
  - user: yes
  - expect:
      reply: {kind: question, contains: ["sounds like patrol apartment", "make the rounds"]}
  - user: yes
  - expect:
      reply: {contains: "'make the rounds' now means patrol apartment"}
      skills: {has: [patrol_apartment], lacks: [make_rounds], synonyms: {patrol_apartment: [make the rounds]}}
      tree: {has: ["patrol_apartment()"]}
