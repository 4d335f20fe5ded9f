# "no" at the read-back asks which step is wrong, as an open question: "1" then names
# step 1 (it does not mean yes), the new step 1 is asked for, and the list read back again.
diagbt_transcript: 1
world: apartment
seed: 0
skills: shipped
turns:
  - user: let me teach you how to tidy up
  - user: pick up the book
  - user: put it on the shelf
  - user: done
  - user: "no"
  - expect:
      reply: {kind: question, contains: "Which step is wrong?", options: []}
  - user: "1"
  - expect:
      reply: {kind: question, contains: "What should step 1 be instead?"}
      skills: {lacks: [tidy_up]}
  - user: pick up the remote
  - expect:
      reply: {kind: question, contains: ["Step 1 is now: pick up the remote.",
                                         "Step 2 is now: put the remote on the shelf.",
                                         "Is that right?"]}
  - user: "yes"
  - expect:
      skills: {has: [tidy_up],
               leaves: {tidy_up: ["pick(object=remote)", "place(object=remote, target=shelf)"]}}
