# A thing the request names that no step uses is no parameter: "air the bedroom" taught
# as opening the bathroom door is air_the_bedroom(), and "get ready for bed" is
# get_ready_for_bed().
diagbt_transcript: 1
world: apartment
seed: 0
skills: shipped
turns:
  - user: let me teach you how to air the bedroom
  - user: open the bathroom door
  - user: done
  - expect:
      reply: {kind: question, contains: "To air the bedroom, I'll: 1. open the bathroom door"}
  - user: "yes"
  - expect:
      skills: {has: [air_the_bedroom], lacks: [air], params: {air_the_bedroom: []}}
  - wait: idle
  - user: let me teach you how to get ready for bed
  - user: switch off the tv
  - user: done
  - user: "yes"
  - expect:
      skills: {has: [get_ready_for_bed], params: {get_ready_for_bed: []}}
