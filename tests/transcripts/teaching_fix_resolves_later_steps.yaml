# Fixing step 1 of a lesson changes what "it" is in step 2: the robot says the changed
# steps, and the skill saved is the one read back (the remote picked up and put down).
diagbt_transcript: 1
world: apartment
seed: 0
skills: shipped
turns:
  - user: let me teach you how to tidy up
  - user: pick up the book
  - user: put it on the shelf
  - user: no, step 1 is pick up the remote
  - expect:
      reply: {kind: question, contains: ["Step 1 is now: pick up the remote.",
                                         "Step 2 is now: put the remote on the shelf."]}
  - user: done
  - expect:
      reply: {kind: question, contains: "1. pick up the remote 2. put it on the shelf"}
  - user: "yes"
  - expect:
      skills: {has: [tidy_up],
               leaves: {tidy_up: ["pick(object=remote)", "place(object=remote, target=shelf)"]}}
  - wait: idle
  - expect:
      status: SUCCESS
      world: {objects: {remote: shelf}}
