# "which one?" is asked only about the things that can be meant. "pick up the mug": a mug
# handed to you is no choice (the other is picked up, not asked about); with both handed
# over it says so, and asks nothing. "open the door": doors already open are no choice;
# with every door open it says so.
diagbt_transcript: 1
world: apartment
seed: 0
skills: shipped
turns:
  - user: bring me the red mug
  - wait: idle
  - user: pick up the mug
  - expect:
      reply: {kind: tree, contains: "I'll pick up the blue mug."}
      asked: false
  - wait: idle
  - user: give it to me
  - wait: idle
  - expect:
      world: {objects: {red_mug: user, blue_mug: user}}
  - user: pick up the mug
  - expect:
      reply: {kind: info, contains: "You have the red mug and the blue mug: I can't take things from a person."}
      asked: false
  - user: avoid obstacles
  - user: open the door
  - expect:
      reply: {kind: question, contains: "Which door do you mean: the bedroom door or the bathroom door?"}
  - user: open the bathroom door and the bedroom door
  - wait: idle
  - user: open the door
  - expect:
      reply: {kind: info, contains: "the bedroom door and the bathroom door are already open."}
      asked: false
