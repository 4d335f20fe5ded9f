# How trees are said back in English (diagbt_tui/language/templates.py), and what the
# robot says about an instruction. Extend this file, not the code.
#
# {param} in a leaf template is the argument's display name ("the red mug", "you").
# A skill without a leaf template is said as its name's words and its arguments.

leaves:
  go_to: "go to {target}"
  leave_room: "leave {room}"
  pick: "pick up {object}"
  place: "put {object} on {target}"
  give: "give {object} to you"
  open: "open {target}"
  close: "close {target}"
  switch_on: "switch on {target}"
  switch_off: "switch off {target}"
  look_for: "look for {object}"
  say: "say \"{text}\""
  wait: "wait {duration}"
  charge: "charge my battery"
  avoid_obstacle: "avoid the obstacle"
  report_seen: "tell you what I see"
  fill: "fill {object} with water"
  pour: "pour {object} into {target}"
  empty: "empty {object}"
  boil: "boil {object}"
  throw_away: "throw {object} away"
  water: "water {target}"
  wipe: "wipe {target}"
  wash: "wash {object}"

# Conditions: [as it holds, as it does not hold]
conditions:
  in_room: ["I am in {room}", "I am not in {room}"]
  near: ["I am near {target}", "I am not near {target}"]
  holding: ["I am holding {object}", "I am not holding {object}"]
  is_visible: ["I can see {object}", "I cannot see {object}"]
  knows_location: ["I know where {object} is", "I do not know where {object} is"]
  is_open: ["{target} is open", "{target} is not open"]
  is_on: ["{target} is on", "{target} is off"]
  object_on: ["{object} is on {target}", "{object} is not on {target}"]
  battery_low: ["my battery is low", "my battery is not low"]
  obstacle_ahead: ["something is in my way", "nothing is in my way"]
  is_full: ["{object} holds something", "{object} is empty"]
  is_hot: ["{object} is hot", "{object} is not hot"]
  is_clean: ["{target} is clean", "{target} is dirty"]

defaults:
  action: "{words} {args}"
  condition: ["{words} {args}", "not {words} {args}"]
  args_join: " and "
  entity: "the {name}"
  item: "it"   # a for_each's current item ({item}) in a step of its loop

shapes:
  sequence_join: ", "
  sequence_last: " and "
  sequence_last_long: ", and then "
  guard: "if {cond}, {then}"   # also when(C, X): if_then_else(C, X, always_success)
  guard_else: "if {cond}, {then}, otherwise {else}"
  nothing: "nothing"   # always_success
  fail: "fail"   # the missing else of a 2-child if_then_else (a guard)
  branch_label: "if {cond}: {then}; otherwise {else}"   # an if_then_else in the plan pane
  for_each: "for each of {set}: {child}"   # for_each, stop_on failure: every item
  for_each_until: "{child}, trying each of {set} until one succeeds"   # stop_on success
  fallback_join: ", otherwise "
  unless: "{then} unless {cond}"
  if_step: "{then} if {cond}"   # fallback(not X, Y): Y is done only if X, else skipped
  parallel: "{first} and at the same time {rest}"
  parallel_long: "at the same time {all}"
  repeat: "{child} {times} times"
  repeat_once: "{child} once"
  retry: "try to {child} up to {attempts} times"
  until: "keep trying to {child} until {cond}"
  wait_until: "wait until {cond}"
  # while_do_else(C, keep_running_until_failure(X), always_success): X again and again
  # while C holds; with X only the loop's pause (a wait): "wait while the tv is off"
  while_loop: "while {cond}, {child} again and again"
  wait_while: "wait while {cond}"
  while_else: "while {cond}, {then}, otherwise {else}"   # any other while_do_else
  keep_running: "{child} again and again"   # keep_running_until_failure
  timeout: "{child} within {duration}"
  force_success: "try to {child}"
  inverter: "make sure not to {child}"
  cond_join: " and "
  cond_or: " or "

# What the robot says. {plan} is the back-translated tree.
phrases:
  tree: "I'll {plan}."
  tree_guarded: "{cond}, I'll {plan}."
  tree_checks: "I'll check {plan}."   # a plan of checks only: "I'll check the tv is on."
  ambiguous: "Which {noun} do you mean: {options}?"
  unknown_entity: "I don't know anything called '{word}'."
  unknown_entity_near: "I don't know anything called '{word}'. Did you mean {options}?"
  missing_argument: "What should I use for '{words}'? I need a {type}."
  not_understood: "I don't know how to {clause} yet."
  # a condition no check reads ("turn off the tv when you leave"): what it can check instead
  unknown_check: "I can't check '{clause}'. I can check where I am, what I hold or see, whether a door or container is open, whether a device is on, and where things are."
  # a thing named after "next to", "under" (grammar words not_on): place puts on or in
  not_on: "I can only put things on or in something, not {where}. Say where, like 'on the counter'."
  prohibition: "I can only do things, not leave them undone: '{clause}'. Tell me what to do instead."
  empty: "I can only follow instructions; that was empty."
  no_tree: "I could not make a plan out of that; please say it another way."
  too_long: "That is too long for me: I read at most {limit} characters at a time."
  no_words: "I can only follow instructions in English words; I found none in that."
  too_many_clauses: "That has too many steps for one instruction (at most {limit}); please split it."
  negative_number: "I can't use a negative number: a count or a time is 0 or more."
  too_large_number: "That number is too large for me: counts and times go up to {limit}."
  options_or: " or "
  options_join: ", "

# Said back from the user's words: "find my phone" -> "find your phone".
perspective: {my: your, me: you, i: you, mine: yours, myself: yourself, our: your, am: are}

# Number agreement: a verb right after {a placeholder} that names a plural thing takes
# the plural form ("the keys are on the shoe rack"). A name is plural when its last word
# ends in one of `plural_endings` and in none of `singular_endings` ("keys", not "glass").
agreement:
  verbs: {is: are, was: were}
  plural_endings: [s]
  singular_endings: [ss, us, is]
