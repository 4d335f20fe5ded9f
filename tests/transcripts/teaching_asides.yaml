# What is said in a lesson that is no step: "no" before any step ends the lesson, so the
# messages after it are tasks again; a question to the robot is answered and the lesson
# goes on; "thanks" and a yes/no question ("is it raining?") are no skills to learn and
# start no lesson. A yes/no question the robot does not understand is not offered as a
# lesson either.
diagbt_transcript: 1
world: apartment
seed: 0
skills: shipped
turns:
  - user: tidy up the living room
  - expect:
      reply: {kind: question, contains: "What should I do first?"}
  - user: "no"
  - expect:
      reply: {kind: info, contains: "OK, I won't learn that now."}
      asked: false
  - user: do you like music?
  - expect:
      reply: {kind: error, contains: "Sorry, I didn't understand"}
      asked: false
  - user: is it raining?
  - expect:
      reply: {kind: error, contains: "Sorry, I didn't understand"}
      asked: false
  - user: tidy up the living room
  - user: where are the keys?
  - expect:
      reply: {kind: info, contains: "The keys are on the shoe rack."}
  - user: thanks
  - expect:
      reply: {kind: question, contains: "I need at least one step."}
  - user: is it raining?
  - expect:
      reply: {kind: question, contains: "I didn't understand the step 'is it raining'"}
  - user: put the pillow on the couch
  - user: done
  - expect:
      reply: {kind: question, contains: "1. put the pillow on the couch. Is that right?"}
  - user: "yes"
  - expect:
      skills: {has: [tidy_up_the_living_room]}
