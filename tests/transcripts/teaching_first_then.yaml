# A lesson given in one message ("first ..., then ..., if you don't see it ..."), started by
# one clause of a longer request; once learned, the whole request runs, the new skill
# used like any primitive inside it.
diagbt_transcript: 1
world: apartment
seed: 0
skills: shipped
turns:
  - user: find the remote and bring it to me
  - expect:
      reply: {kind: question, contains: "how to find the remote"}
  - user: first go to each room and look for it, then pick it up, if you don't see it tell me
  - user: that's it
  - expect:
      reply: {kind: question, contains: ["1. go to each room and look for it", "2. pick it up; if you don't see it tell you"]}
  - user: yes
  - expect:
      skills: {has: [find]}
      reply: {kind: tree, contains: ["find the remote", "give you the remote"]}
      tree: {has: ["find(object=remote)", "give(object=remote)", "say(text=I couldn't find it)"]}
  - wait: idle
  - expect:
      status: SUCCESS
      world: {objects: {remote: user}}
