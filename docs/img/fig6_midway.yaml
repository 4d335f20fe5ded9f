# The README screenshot: the paper's Fig. 6 story, stopped while the robot brings the
# phone to the user. Regenerate with:
#   diagbt tui --headless --transcript docs/img/fig6_midway.yaml --screenshot docs/img/diagbt.svg
diagbt_transcript: 1
world: apartment
seed: 0
skills: shipped
turns:
  - user: go to the bedroom and avoid obstacles if you encounter them
  - wait: idle
  - user: find my phone
  - user: go to each room and look for it
  - user: then pick it up
  - user: done
  - user: yes
  - wait: idle
  - user: bring it to me
  - wait: 9
