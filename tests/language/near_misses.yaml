# Each skill a transcript of tests/transcripts teaches, read from its own words and
# from none other. `transcript`: the one that teaches it (its replay is the memory the
# cases are read against). `is`: the skill's verb phrase, and any synonym the user
# taught, give a call of it. `not`: requests that look like it but are not it: each is
# read as what it is, in regression.yaml's notation (`tree:` a primitive, `question:`
# [type, option, ...], `unknown:` the words no skill covers), never as the skill.
- transcript: teaching_near_miss_is_no_reading
  skill: tidy_up
  is:
    - {say: tidy up, tree: tidy_up()}
    - {say: tidy up in the kitchen, tree: tidy_up()}  # a place said is no object
  not:
    - {say: clean the mug, unknown: clean the mug}
    - {say: tidy the mug, unknown: tidy the mug}  # the skill takes no thing
    - {say: tidy up the kitchen, unknown: tidy up the kitchen}
    - {say: tidy up the book, unknown: tidy up the book}
    - {say: wash the mug, question: [ambiguous, red_mug, blue_mug]}

- transcript: fig6_part1
  skill: find
  is:
    - {say: find my phone, tree: find(object=phone)}
    - {say: find the keys, tree: find(object=keys)}
  not:
    - {say: look for my phone, tree: look_for(object=phone)}
    - {say: search for the remote, tree: look_for(object=remote)}
    - {say: fetch my phone, tree: pick(object=phone)}
    - {say: bring me my phone, tree: give(object=phone)}
    - {say: mind the phone, unknown: mind the phone}

- transcript: teaching_names_a_chore_without_its_person
  skill: make_coffee
  is:
    - {say: make coffee, tree: make_coffee()}
    - {say: make me a coffee, tree: make_coffee()}
    - {say: make a coffee, tree: make_coffee()}
  not:
    - {say: make tea, unknown: make tea}
    - {say: make the bed, unknown: make the bed}
    - {say: make me a sandwich, unknown: make me a sandwich}
    - {say: bake a cake, unknown: bake a cake}

- transcript: teaching_keeps_a_shared_word_in_the_name
  skill: set_the_table
  is:
    - {say: set the table, tree: set_the_table()}
  not:
    - {say: set an alarm, unknown: set an alarm}
    - {say: clear the table, unknown: clear the table}
    - {say: set the timer, unknown: set the timer}
    - {say: wipe the table, question: [ambiguous, kitchen_table, coffee_table]}

- transcript: household_make_tea
  skill: make_tea
  is:
    - {say: make tea, tree: make_tea()}
    - {say: make some tea, tree: make_tea()}
  not:
    - {say: make coffee, unknown: make coffee}
    - {say: boil the kettle, tree: boil(object=kettle)}
    - {say: fill the kettle, tree: fill(object=kettle)}

- transcript: teaching_unused_thing_is_no_parameter
  skill: air_the_bedroom
  is:
    - {say: air the bedroom, tree: air_the_bedroom()}
  not:
    - {say: air the kitchen, unknown: air the kitchen}
    - {say: repair the bedroom, unknown: repair the bedroom}
    - {say: open the bedroom door, tree: open(target=bedroom_door)}

- transcript: teaching_unused_thing_is_no_parameter
  skill: get_ready_for_bed
  is:
    - {say: get ready for bed, tree: get_ready_for_bed()}
  not:
    - {say: go to bed, tree: go_to(target=bed)}
    - {say: get ready for work, question: [missing_argument]}

- transcript: corrupt_memory
  skill: dance
  is:
    - {say: dance, tree: dance()}
    - {say: do a dance, tree: dance()}
  not:
    - {say: sing, unknown: sing}
    - {say: advance, unknown: advance}
    - {say: prance, unknown: prance}

- transcript: teaching_one_message
  skill: inspect
  is:
    - {say: inspect the kitchen, tree: inspect(room=kitchen)}
  not:
    - {say: clean the bathroom, unknown: clean the bathroom}
    - {say: respect the bathroom, unknown: respect the bathroom}
    - {say: look for the towel, tree: look_for(object=towel)}

- transcript: teaching_one_message
  skill: patrol_apartment
  is:
    - {say: patrol the apartment, tree: patrol_apartment()}
    - {say: make the rounds, tree: patrol_apartment()}  # the synonym the user taught
  not:
    - {say: make the bed, unknown: make the bed}
    - {say: patrol the garden, unknown: patrol the garden}
    - {say: control the apartment, unknown: control the apartment}

- transcript: teaching_nested
  skill: serve_breakfast
  is:
    - {say: serve breakfast, tree: serve_breakfast()}
  not:
    - {say: serve dinner, unknown: serve dinner}
    - {say: make breakfast, unknown: make breakfast}
    - {say: serve the toast, unknown: serve the toast}

- transcript: teaching_nested
  skill: make_toast
  is:
    - {say: make toast, tree: make_toast()}
  not:
    - {say: bake bread, unknown: bake bread}
    - {say: make tea, unknown: make tea}

- transcript: teaching_nested_it
  skill: search_whole_house_for
  is:
    - {say: search the whole house for my keys, tree: search_whole_house_for(object=keys)}
  not:
    - {say: search for the remote, tree: look_for(object=remote)}
    - {say: clean the whole house, unknown: clean the whole house}

- transcript: teaching_asides
  skill: tidy_up_the_living_room
  is:
    - {say: tidy up the living room, tree: tidy_up_the_living_room()}
  not:
    - {say: tidy up the kitchen, unknown: tidy up the kitchen}
    - {say: clean the living room, unknown: clean the living room}
    - {say: go to the living room, tree: go_to(target=living_room)}

- transcript: teaching_skip_nested
  skill: tidy_up
  is:
    - {say: tidy up the kitchen, tree: tidy_up(room=kitchen)}
  not:
    - {say: clean the kitchen, unknown: clean the kitchen}
