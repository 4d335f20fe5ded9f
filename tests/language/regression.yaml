# Apartment instructions and the trees they must give (conventions: the docstring of
# diagbt_tui/language/understand.py). Shipped primitives, worlds/apartment.yaml entities.
#
# Tree notation: composites `sequence(...)`, `fallback(...)`, `parallel(...)`,
# `inverter(x)`, `repeat[3](x)`, `retry[3](x)`, `timeout[30](x)`, `if_then_else(c, x, y)`,
# `when(c, x)` (= if_then_else(c, x, always_success()): nothing to do unless c),
# `for_each[rooms](x)`, `for_each[rooms until success](x)`; a leaf is
# `name(param=value, ...)` (action, condition or subtree by the skill's kind).
# `runs:` (optional) runs the tree in the apartment from each start state given
# (`start: {containers: {fridge: open}}`, doors, devices) and checks the end (`status`,
# `world` facts): a conditional is run with its check holding and not holding.
# `question: [type, option, ...]`; `unknown: clause words`; `error: true`.

# --- single steps, synonyms, aliases, articles, possessives, colours -------------------
- say: go to the kitchen
  tree: go_to(target=kitchen)
- say: head to the couch
  tree: go_to(target=couch)
- say: drive over to the fridge
  tree: go_to(target=fridge)
- say: Go into the lounge please.
  tree: go_to(target=living_room)
- say: come to me
  tree: go_to(target=user)
- say: pick up the red mug
  tree: pick(object=red_mug)
- say: grab the blue mug
  tree: pick(object=blue_mug)
- say: take my keys
  tree: pick(object=keys)
- say: get the remote control
  tree: pick(object=remote)
- say: put the red mug on the coffee table
  tree: place(object=red_mug, target=coffee_table)
- say: place the apple in the fridge
  tree: place(object=apple, target=fridge)
- say: turn on the telly
  tree: switch_on(target=tv)
- say: switch the television off
  tree: switch_off(target=tv)
- say: turn the stove on
  tree: switch_on(target=stove)
- say: open the bedroom door
  tree: open(target=bedroom_door)
- say: shut the fridge
  tree: close(target=fridge)
- say: open the wardrobe
  tree: open(target=wardrobe)
- say: give me the remote
  tree: give(object=remote)
- say: hand me the keys
  tree: give(object=keys)
- say: look for my phone
  tree: look_for(object=phone)
- say: search for the remote
  tree: look_for(object=remote)
- say: say hello
  tree: say(text=hello)
- say: say héllo to José
  tree: say(text=hello to jose)
- say: go to the kitchen ☕ and say bonjour ça va
  tree: sequence(go_to(target=kitchen), say(text=bonjour ca va))
- say: wait 5 seconds
  tree: wait(seconds=5)
- say: wait for ten seconds
  tree: wait(seconds=10)
- say: wait a minute
  tree: wait(seconds=60)
# a place to wait at that fits several is asked about, never dropped
- say: wait by the door for a minute
  question: [ambiguous, kitchen_door, living_room_door, bedroom_door, bathroom_door]
- say: wait by the bedroom door for 5 seconds
  tree: sequence(go_to(target=bedroom_door), wait(seconds=5))
# ... but "the room" a step acts in is the robot's own
- say: wait in this room for 5 seconds
  tree: wait(seconds=5)
- say: look for the keys in the room
  tree: look_for(object=keys)
- say: charge yourself
  tree: charge()
- say: recharge your battery
  tree: charge()
- say: avoid the obstacle
  tree: avoid_obstacle()
- say: Could you please open the microwave?
  tree: open(target=microwave)
- say: check if the fridge is open
  tree: is_open(target=fridge)

- say: stroll over to the bathroom
  tree: go_to(target=bathroom)
- say: power up the telly
  tree: switch_on(target=tv)

# bring: to a place it is put there, to you (or to no one said) it is handed over
- say: bring the blue mug to the kitchen table
  tree: place(object=blue_mug, target=kitchen_table)
- say: carry the book to the desk
  tree: place(object=book, target=desk)
- say: bring the remote to me
  tree: give(object=remote)
- say: bring the blue mug
  tree: give(object=blue_mug)
- say: fetch me the remote
  tree: give(object=remote)
- say: get me the keys
  tree: give(object=keys)
- say: look for the remote and fetch it for me
  tree: sequence(look_for(object=remote), give(object=remote))
- say: bring the remote from the couch
  tree: give(object=remote)
- say: bring the book on the shelf
  tree: give(object=book)
- say: take the keys from the shoe rack
  tree: pick(object=keys)
- say: fetch the apple out of the fridge and put it on the couch
  tree: sequence(pick(object=apple), place(object=apple, target=couch))
# take: alone it picks up, to a place it puts there, to you it hands over
- say: take the book to the bedroom
  tree: place(object=book, target=bedroom)
- say: take the blue mug to the kitchen table
  tree: place(object=blue_mug, target=kitchen_table)
- say: take the red mug to me
  tree: give(object=red_mug)
- say: carry the book to me
  tree: give(object=book)
# several things to one place: the place goes with each of them
- say: take the keys and the remote to the couch
  tree: sequence(place(object=keys, target=couch), place(object=remote, target=couch))
- say: put the cup and the plate on the kitchen table
  tree: sequence(place(object=cup, target=kitchen_table), place(object=plate, target=kitchen_table))
- say: take the keys, the book and the remote to the couch and then come back
  tree: sequence(place(object=keys, target=couch), place(object=book, target=couch), place(object=remote, target=couch), go_to(target=user))
- say: bring the keys and the remote to me
  tree: sequence(give(object=keys), give(object=remote))
- say: take both the keys and the remote to the couch
  tree: sequence(place(object=keys, target=couch), place(object=remote, target=couch))
- say: take the keys and the remote and go to the couch
  tree: sequence(pick(object=keys), pick(object=remote), go_to(target=couch))
- say: take the keys as well as the remote to the couch
  tree: sequence(place(object=keys, target=couch), place(object=remote, target=couch))
- say: take the keys and also the remote to the couch
  tree: sequence(place(object=keys, target=couch), place(object=remote, target=couch))
# a determiner said once for several names is said for each (not for a word a step starts
# with: "go to the kitchen and dock" docks)
- say: take the keys, remote and book to the couch
  tree: sequence(place(object=keys, target=couch), place(object=remote, target=couch), place(object=book, target=couch))
- say: take my keys and phone to the couch, then come back
  tree: sequence(place(object=keys, target=couch), place(object=phone, target=couch), go_to(target=user))
- say: go to the kitchen and dock
  tree: sequence(go_to(target=kitchen), charge())
# the steps said of them are done for each, thing by thing (one gripper)
- say: pick up the keys and the remote and take them to the couch
  tree: sequence(pick(object=keys), place(object=keys, target=couch), pick(object=remote), place(object=remote, target=couch))
- say: take the cup and the plate and put them on the kitchen table
  tree: sequence(pick(object=cup), place(object=cup, target=kitchen_table), pick(object=plate), place(object=plate, target=kitchen_table))
# several verbs for several things: each verb for each thing, thing by thing
- say: switch on and off the tv and the stove
  tree: sequence(switch_on(target=tv), switch_off(target=tv), switch_on(target=stove), switch_off(target=stove))
- say: open and close the fridge and the bedroom door, then go to the couch
  tree: sequence(open(target=fridge), close(target=fridge), open(target=bedroom_door), close(target=bedroom_door), go_to(target=couch))
- say: pick up and bring me the keys and the remote
  tree: sequence(pick(object=keys), give(object=keys), pick(object=remote), give(object=remote))
- say: pick up and take the keys and the remote to the couch
  tree: sequence(pick(object=keys), place(object=keys, target=couch), pick(object=remote), place(object=remote, target=couch))
# a particle after several things goes with the verb for each
- say: turn the tv and the stove off
  tree: sequence(switch_off(target=tv), switch_off(target=stove))
- say: switch the tv and the stove on and off
  tree: sequence(switch_on(target=tv), switch_off(target=tv), switch_on(target=stove), switch_off(target=stove))
# one step over several things for a time: each, the wait, each undone
- say: turn on the tv and the stove for 10 seconds
  tree: sequence(switch_on(target=tv), switch_on(target=stove), wait(seconds=10), switch_off(target=tv), switch_off(target=stove))
- say: go to the kitchen and turn on the tv for 10 seconds
  tree: sequence(go_to(target=kitchen), switch_on(target=tv), wait(seconds=10), switch_off(target=tv))
# a person is not carried: "take me to X" goes to X
- say: take me to the kitchen
  tree: go_to(target=kitchen)
- say: lead me to the bathroom
  tree: go_to(target=bathroom)
# a word that only leads in ("actually", "well", "alright") is no step: the step after it
- say: go to sleep
  tree: charge()
- say: actually, go to the bathroom
  tree: go_to(target=bathroom)
- say: well, switch on the tv
  tree: switch_on(target=tv)
- say: alright, lead me to the bathroom
  tree: go_to(target=bathroom)
- say: show me the way to the kitchen
  tree: go_to(target=kitchen)
# coming back, coming here: to the user
- say: come back
  tree: go_to(target=user)
- say: come here
  tree: go_to(target=user)
- say: go to the kitchen and come back
  tree: sequence(go_to(target=kitchen), go_to(target=user))
- say: come back to the kitchen
  tree: go_to(target=kitchen)

# --- sequence connectives ---------------------------------------------------------------
- say: go to the kitchen and get a bowl
  tree: sequence(go_to(target=kitchen), pick(object=bowl))
- say: open the bedroom door, then go to the bedroom
  tree: sequence(open(target=bedroom_door), go_to(target=bedroom))
- say: go to the shelf and then pick up the book
  tree: sequence(go_to(target=shelf), pick(object=book))
- say: go to the counter, pick up the cup, after that come to me
  tree: sequence(go_to(target=counter), pick(object=cup), go_to(target=user))
- say: first go to the hallway, then open the bathroom door
  tree: sequence(go_to(target=hallway), open(target=bathroom_door))
- say: open the fridge before you pick up the apple
  tree: sequence(open(target=fridge), pick(object=apple))
- say: after going to the couch, pick up the pillow
  tree: sequence(go_to(target=couch), pick(object=pillow))
- say: pick up the towel after going to the bathroom
  tree: sequence(go_to(target=bathroom), pick(object=towel))
- say: Go to the kitchen. Pick up the spoon. Bring it to me.
  tree: sequence(go_to(target=kitchen), pick(object=spoon), give(object=spoon))
- say: go to the kitchen table, grab the plate, go to the sink and put it on the sink
  tree: sequence(go_to(target=kitchen_table), pick(object=plate), go_to(target=sink), place(object=plate, target=sink))
- say: go to the shoe rack and take the keys and then give them to me
  tree: sequence(go_to(target=shoe_rack), pick(object=keys), give(object=keys))
- say: open the bathroom door and the bedroom door
  tree: sequence(open(target=bathroom_door), open(target=bedroom_door))
# ... and what it does not name: "and the plate" goes on the kitchen table too
- say: put the cup on the kitchen table and the plate
  tree: sequence(place(object=cup, target=kitchen_table), place(object=plate, target=kitchen_table))
- say: take the keys to the couch, the remote and the book
  tree: sequence(place(object=keys, target=couch), place(object=remote, target=couch), place(object=book, target=couch))
- say: pick up the towel, then the book
  tree: sequence(pick(object=towel), pick(object=book))
- say: go to the kitchen but first open the kitchen door
  tree: sequence(open(target=kitchen_door), go_to(target=kitchen))
- say: walk over to the desk; afterwards say done
  tree: sequence(go_to(target=desk), say(text=done))

# a step that only names things takes the verb before it, with its own particle
- say: switch the stove off and the tv on
  tree: sequence(switch_off(target=stove), switch_on(target=tv))
- say: turn the tv on and the stove off
  tree: sequence(switch_on(target=tv), switch_off(target=stove))
- say: switch the tv on and then off again
  tree: sequence(switch_on(target=tv), switch_off(target=tv))
# a step that is only its verb takes the thing the next step names, if that thing fits it
- say: open and close the fridge
  tree: sequence(open(target=fridge), close(target=fridge))
- say: open and then close the fridge
  tree: sequence(open(target=fridge), close(target=fridge))
- say: pick up and bring me the keys
  tree: sequence(pick(object=keys), give(object=keys))
- say: switch on and off the tv
  tree: sequence(switch_on(target=tv), switch_off(target=tv))
- say: first open, then shut the wardrobe
  tree: sequence(open(target=wardrobe), close(target=wardrobe))
- say: open, close and open the fridge
  tree: sequence(open(target=fridge), close(target=fridge), open(target=fridge))
- say: open and put the apple in the fridge
  tree: sequence(open(target=fridge), place(object=apple, target=fridge))
- say: pick up and bring me the mug
  question: [ambiguous, red_mug, blue_mug]
# ... and nothing when no thing there fits: the kitchen is no door or container
- say: open and go to the kitchen
  question: [missing_argument]

# --- conditions, negation ---------------------------------------------------------------
- say: if the tv is on, switch it off
  tree: when(is_on(target=tv), switch_off(target=tv))
  runs:
    - {start: {devices: {tv: on}}, status: SUCCESS, world: {devices: {tv: off}}}
    - {start: {devices: {tv: off}}, status: SUCCESS, world: {devices: {tv: off}}}
- say: when the fridge is open, close it
  tree: when(is_open(target=fridge), close(target=fridge))
- say: if the bedroom door is not open, open it
  tree: when(inverter(is_open(target=bedroom_door)), open(target=bedroom_door))
- say: if the bathroom door is closed then open it
  tree: when(inverter(is_open(target=bathroom_door)), open(target=bathroom_door))
- say: switch off the stove if it is on
  tree: when(is_on(target=stove), switch_off(target=stove))
  runs:
    - {start: {devices: {stove: on}}, status: SUCCESS, world: {devices: {stove: off}}}
    - {start: {devices: {stove: off}}, status: SUCCESS, world: {devices: {stove: off}}}
- say: charge yourself if your battery is low
  tree: when(battery_low(), charge())
- say: pick up the remote only if you can see it
  tree: when(is_visible(object=remote), pick(object=remote))
- say: pick up the remote but only if you can see it
  tree: when(is_visible(object=remote), pick(object=remote))
- say: switch on the tv, but only if the stove is off
  tree: when(inverter(is_on(target=stove)), switch_on(target=tv))
  runs:
    - {start: {devices: {stove: off, tv: off}}, status: SUCCESS, world: {devices: {tv: on}}}
    - {start: {devices: {stove: on, tv: off}}, status: SUCCESS, world: {devices: {tv: off}}}
- say: go to the kitchen and pick up the cup but only if the tv is on
  tree: when(is_on(target=tv), sequence(go_to(target=kitchen), pick(object=cup)))
- say: go to the bedroom unless the bedroom door is closed
  tree: when(is_open(target=bedroom_door), go_to(target=bedroom))
- say: open the fridge unless it is open
  tree: when(inverter(is_open(target=fridge)), open(target=fridge))
  runs:
    - {start: {containers: {fridge: open}}, status: SUCCESS, world: {containers: {fridge: open}}}
    - {start: {containers: {fridge: closed}}, status: SUCCESS, world: {containers: {fridge: open}}}
- say: unless you are holding the cup, pick it up
  tree: when(inverter(holding(object=cup)), pick(object=cup))
- say: if you don't see the phone, say I can't find it
  tree: when(inverter(is_visible(object=phone)), say(text=i can not find it))
- say: if you are in the kitchen, open the fridge and take the apple
  tree: when(in_room(room=kitchen), sequence(open(target=fridge), pick(object=apple)))
- say: if the book is on the shelf, go to the shelf and pick it up
  tree: when(object_on(object=book, target=shelf), sequence(go_to(target=shelf), pick(object=book)))
- say: if the tv is on and the remote is on the couch, turn the tv off
  tree: when(sequence(is_on(target=tv), object_on(object=remote, target=couch)), switch_off(target=tv))
- say: if you are holding the bowl or you are near the counter, say ready
  tree: when(fallback(holding(object=bowl), near(target=counter)), say(text=ready))
# a conditional step of a longer plan is skipped when its check fails, as a lone one is
- say: go to the kitchen, then if the fridge is open, close it
  tree: sequence(go_to(target=kitchen), when(is_open(target=fridge), close(target=fridge)))
  runs:
    - {start: {containers: {fridge: open}}, status: SUCCESS, world: {containers: {fridge: closed}, robot_room: kitchen}}
    - {start: {containers: {fridge: closed}}, status: SUCCESS, world: {containers: {fridge: closed}, robot_room: kitchen}}
- say: go to the bedroom and avoid obstacles if you encounter them
  tree: sequence(go_to(target=bedroom), when(obstacle_ahead(), avoid_obstacle()))
- say: when something is in the way, avoid the obstacle
  tree: when(obstacle_ahead(), avoid_obstacle())

- say: if the tv is off, turn it on
  tree: when(inverter(is_on(target=tv)), switch_on(target=tv))
- say: turn off the stove unless it is off
  tree: when(is_on(target=stove), switch_off(target=stove))
- say: check whether the wardrobe is shut
  tree: inverter(is_open(target=wardrobe))
- say: if you know where the phone is, go to it
  tree: when(knows_location(object=phone), go_to(target=phone))

# without a comma: the check ends at its state word when a step follows
- say: if the bedroom door is closed open it
  tree: when(inverter(is_open(target=bedroom_door)), open(target=bedroom_door))
- say: go to the kitchen and if the fridge is closed open it
  tree: sequence(go_to(target=kitchen), when(inverter(is_open(target=fridge)), open(target=fridge)))
- say: if the tv is on switch it off and then go to the bedroom
  tree: when(is_on(target=tv), sequence(switch_off(target=tv), go_to(target=bedroom)))
- say: when the battery is low charge yourself
  tree: when(battery_low(), charge())
- say: unless the fridge is open open it
  tree: when(inverter(is_open(target=fridge)), open(target=fridge))
  runs:
    - {start: {containers: {fridge: open}}, status: SUCCESS, world: {containers: {fridge: open}}}
    - {start: {containers: {fridge: closed}}, status: SUCCESS, world: {containers: {fridge: open}}}
- say: while the battery is not low look for the keys
  tree: while_do_else(inverter(battery_low()), keep_running_until_failure(sequence(look_for(object=keys), wait(seconds=2))), always_success())
- say: if the tv is on then switch it off
  tree: when(is_on(target=tv), switch_off(target=tv))
- say: if the bedroom door's closed open it
  tree: when(inverter(is_open(target=bedroom_door)), open(target=bedroom_door))
- say: when the battery's low charge yourself
  tree: when(battery_low(), charge())
- say: while the battery is not low, look for the keys
  tree: while_do_else(inverter(battery_low()), keep_running_until_failure(sequence(look_for(object=keys), wait(seconds=2))), always_success())
- say: if you see the remote pick it up
  tree: when(is_visible(object=remote), pick(object=remote))
- say: if you are in the kitchen open the fridge
  tree: when(in_room(room=kitchen), open(target=fridge))
- say: if the keys are on the shoe rack bring them to me
  tree: when(object_on(object=keys, target=shoe_rack), give(object=keys))
- say: if the red mug is on the kitchen table pick it up and then go to the couch
  tree: when(object_on(object=red_mug, target=kitchen_table), sequence(pick(object=red_mug), go_to(target=couch)))
# a comma ends the step of a comma-less conditional: the plan goes on after it
- say: if the tv is on turn it off, then go to the kitchen
  tree: sequence(when(is_on(target=tv), switch_off(target=tv)), go_to(target=kitchen))
- say: if the tv is on, turn it off, then go to the kitchen
  tree: sequence(when(is_on(target=tv), switch_off(target=tv)), go_to(target=kitchen))
# ... unless the step after it is about what the guarded step handled: it is guarded too
- say: if you see the remote pick it up, then give it to me
  tree: when(is_visible(object=remote), sequence(pick(object=remote), give(object=remote)))
- say: if you see the remote, pick it up, then give it to me
  tree: when(is_visible(object=remote), sequence(pick(object=remote), give(object=remote)))
- say: If you see the remote, pick it up. Then give it to me.
  tree: when(is_visible(object=remote), sequence(pick(object=remote), give(object=remote)))
- say: pick up the remote if you see it, then give it to me
  tree: when(is_visible(object=remote), sequence(pick(object=remote), give(object=remote)))
- say: if you see the remote pick it up, then give it to me and go to the kitchen
  tree: sequence(when(is_visible(object=remote), sequence(pick(object=remote), give(object=remote))), go_to(target=kitchen))
- say: if the bedroom door is closed open it and if the kitchen door is closed open it
  tree: sequence(when(inverter(is_open(target=bedroom_door)), open(target=bedroom_door)), when(inverter(is_open(target=kitchen_door)), open(target=kitchen_door)))
- say: if the bedroom door is closed open it, and if the kitchen door is closed, open it
  tree: sequence(when(inverter(is_open(target=bedroom_door)), open(target=bedroom_door)), when(inverter(is_open(target=kitchen_door)), open(target=kitchen_door)))
- say: open the fridge and if the apple is in the fridge pick it up
  tree: sequence(open(target=fridge), when(object_on(object=apple, target=fridge), pick(object=apple)))
- say: go to the kitchen and open the fridge unless it is open
  tree: sequence(go_to(target=kitchen), when(inverter(is_open(target=fridge)), open(target=fridge)))
# a sentence that is only a condition waits for its step: "if X. Y" reads "if X, Y"
- say: if the bedroom door is closed. open it
  tree: when(inverter(is_open(target=bedroom_door)), open(target=bedroom_door))
- say: If the bedroom door is closed; open it.
  tree: when(inverter(is_open(target=bedroom_door)), open(target=bedroom_door))
- say: When the tv is on. Turn it off. Then go to the kitchen.
  tree: sequence(when(is_on(target=tv), switch_off(target=tv)), go_to(target=kitchen))
- say: if the bedroom door is closed
  tree: inverter(is_open(target=bedroom_door))
- say: only if the bedroom door is closed
  tree: inverter(is_open(target=bedroom_door))

# --- contrast --------------------------------------------------------------------------
- say: look for the phone, otherwise say I can't find it
  tree: fallback(look_for(object=phone), say(text=i can not find it))
- say: open the bathroom door, if that fails say help
  tree: fallback(open(target=bathroom_door), say(text=help))
- say: if the fridge is open then take the apple else open the fridge
  tree: if_then_else(is_open(target=fridge), pick(object=apple), open(target=fridge))
- say: if the tv is on, turn it off, otherwise turn it on
  tree: if_then_else(is_on(target=tv), switch_off(target=tv), switch_on(target=tv))
  runs:
    - {start: {devices: {tv: on}}, status: SUCCESS, world: {devices: {tv: off}}}
    - {start: {devices: {tv: off}}, status: SUCCESS, world: {devices: {tv: on}}}
- say: Go to the bedroom. Otherwise, say the way is blocked.
  tree: fallback(go_to(target=bedroom), say(text=the way is blocked))
- say: if the fridge is closed open it otherwise close it
  tree: if_then_else(inverter(is_open(target=fridge)), open(target=fridge), close(target=fridge))
- say: if the fridge is closed open it, otherwise close it
  tree: if_then_else(inverter(is_open(target=fridge)), open(target=fridge), close(target=fridge))
  runs:
    - {start: {containers: {fridge: open}}, status: SUCCESS, world: {containers: {fridge: closed}}}
    - {start: {containers: {fridge: closed}}, status: SUCCESS, world: {containers: {fridge: open}}}
- say: if you see the remote pick it up otherwise say not found
  tree: if_then_else(is_visible(object=remote), pick(object=remote), say(text=not found))

- say: either open the fridge or say it is stuck
  tree: fallback(open(target=fridge), say(text=it is stuck))

# --- parallel --------------------------------------------------------------------------
- say: look for the keys and at the same time say searching
  tree: parallel(look_for(object=keys), say(text=searching))
- say: look for the phone while saying searching
  tree: parallel(look_for(object=phone), say(text=searching))
- say: go to the kitchen while you say hello
  tree: parallel(go_to(target=kitchen), say(text=hello))
- say: turn on the tv and open the fridge at the same time
  tree: parallel(switch_on(target=tv), open(target=fridge))
- say: at the same time, say hello and go to the couch
  tree: parallel(say(text=hello), go_to(target=couch))
- say: while you go to the bedroom, say coming
  tree: parallel(say(text=coming), go_to(target=bedroom))

# --- loops -----------------------------------------------------------------------------
- say: repeat say hello 3 times
  tree: repeat[3](say(text=hello))
- say: say hello twice
  tree: repeat[2](say(text=hello))
# gerunds are the steps they name, coordinated like any others
- say: repeat opening and closing the fridge 2 times
  tree: repeat[2](sequence(open(target=fridge), close(target=fridge)))
# steps that share one thing repeat together ("3 times" went with the last step alone)
- say: open and close the fridge 3 times
  tree: repeat[3](sequence(open(target=fridge), close(target=fridge)))
- say: switch the tv on and off twice
  tree: repeat[2](sequence(switch_on(target=tv), switch_off(target=tv)))
- say: switch on and off the tv 2 times
  tree: repeat[2](sequence(switch_on(target=tv), switch_off(target=tv)))
- say: go to the kitchen and open the fridge 2 times
  tree: sequence(go_to(target=kitchen), repeat[2](open(target=fridge)))
- say: keep switching on and off the tv until the battery is low
  tree: retry[10](sequence(switch_on(target=tv), switch_off(target=tv), battery_low()))
- say: try to open the fridge up to 3 times
  tree: retry[3](open(target=fridge))
- say: keep looking for the phone until you see it
  tree: retry[10](sequence(look_for(object=phone), is_visible(object=phone)))
- say: keep waiting 2 seconds until the tv is on
  tree: retry[10](sequence(wait(seconds=2), is_on(target=tv)))
# waiting until: wait a few seconds and check again, as bounded as "keep X until Y"
- say: wait until the tv is on
  tree: retry[10](sequence(wait(seconds=3), is_on(target=tv)))
- say: wait for the tv to be on
  tree: retry[10](sequence(wait(seconds=3), is_on(target=tv)))
- say: keep waiting until the fridge is open
  tree: retry[10](sequence(wait(seconds=3), is_open(target=fridge)))
- say: wait until the tv is on, then say hello
  tree: sequence(retry[10](sequence(wait(seconds=3), is_on(target=tv))), say(text=hello))
- say: go to the couch within 60 seconds
  tree: timeout[60](go_to(target=couch))
- say: within 20 seconds go to the couch
  tree: timeout[20](go_to(target=couch))
- say: within 30s go to the couch
  tree: timeout[30](go_to(target=couch))
- say: go to the couch within 1 second
  tree: timeout[1](go_to(target=couch))
# minutes and hours are said in seconds
- say: within a minute go to the couch
  tree: timeout[60](go_to(target=couch))
- say: go to the couch within 2 minutes
  tree: timeout[120](go_to(target=couch))
- say: within half a minute go to the couch
  tree: timeout[30](go_to(target=couch))
- say: go to the bedroom in less than an hour
  tree: timeout[3600](go_to(target=bedroom))
- say: wait half a minute
  tree: wait(seconds=30)
- say: pause for a moment
  tree: wait(seconds=2)
- say: wait a bit, then turn on the tv
  tree: sequence(wait(seconds=5), switch_on(target=tv))
- say: wait for a while
  tree: wait(seconds=30)
- say: try to pick up the cup up to five times
  tree: retry[5](pick(object=cup))

# --- explicit tree descriptions (level 1) -----------------------------------------------
- say: create a parallel node with two children, look for the phone and say searching
  tree: parallel(look_for(object=phone), say(text=searching))
- say: add a selector with is_open bedroom_door and open bedroom_door
  tree: fallback(is_open(target=bedroom_door), open(target=bedroom_door))
- say: create a sequence node and add child nodes go_to kitchen and pick bowl
  tree: sequence(go_to(target=kitchen), pick(object=bowl))
- say: Create a fallback node with children is_on tv and switch_on tv.
  tree: fallback(is_on(target=tv), switch_on(target=tv))
- say: make a sequence with open fridge, pick apple, close fridge
  tree: sequence(open(target=fridge), pick(object=apple), close(target=fridge))

- say: add child nodes go_to kitchen and pick bowl to a sequence node
  tree: sequence(go_to(target=kitchen), pick(object=bowl))

# --- pronouns and references --------------------------------------------------------------
- say: pick up the bowl and bring it to me
  tree: sequence(pick(object=bowl), give(object=bowl))
- say: go to the wardrobe, open it and close it again
  tree: sequence(go_to(target=wardrobe), open(target=wardrobe), close(target=wardrobe))
- say: take the red one
  tree: pick(object=red_mug)
- say: go to the couch and grab the pillow, then put it on the bed
  tree: sequence(go_to(target=couch), pick(object=pillow), place(object=pillow, target=bed))
- say: bring me the mug
  context: {resolved: {the mug: blue_mug}}
  tree: give(object=blue_mug)
- say: pick it up
  context: {last_object: book}
  tree: pick(object=book)
- say: put the apple in it
  context: {last_object: apple, earlier: [microwave, apple]}
  tree: place(object=apple, target=microwave)
- say: put the cup in it
  context: {last_object: apple, earlier: [fridge, apple]}
  tree: place(object=cup, target=fridge)

# --- questions ---------------------------------------------------------------------------
- say: bring me the mug
  question: [ambiguous, red_mug, blue_mug]
- say: pick up the mug
  question: [ambiguous, red_mug, blue_mug]
- say: go to the table
  question: [ambiguous, kitchen_table, coffee_table]
- say: go to the room
  question: [ambiguous, living_room, bedroom, bathroom]
- say: put the cup on the table
  question: [ambiguous, kitchen_table, coffee_table]
- say: bring me the unicorn
  question: [unknown_entity]
- say: go to the garage
  question: [unknown_entity]
# "glasses" are spectacles, not every drinking glass (the cup's alias "glass"): it looked
# for the cup
- say: look for my glasses
  question: [unknown_entity]
- say: bring me my glasses
  question: [unknown_entity]
- say: look for the glass
  tree: look_for(object=cup)
- say: pick it up
  question: [missing_argument]
# "set" is a verb here, not the head noun of the tv's alias "tv set"
- say: set down the cup
  question: [missing_argument]
- say: set the cup on the desk
  tree: place(object=cup, target=desk)
# a step that starts as an action is that action: "in the kitchen" is where, not a check
- say: drop the keys in the kitchen
  tree: place(object=keys, target=kitchen)
- say: put them down in the kitchen
  question: [missing_argument]
- say: switch on the tv set
  tree: switch_on(target=tv)
- say: go to the kitchen and pick up the dish
  question: [ambiguous, bowl, plate]
# a state said before a name is no name of its own: "the open door" is a door (the
# dialogue then asks among the doors that are open now)
- say: close the open door
  question: [ambiguous, kitchen_door, living_room_door, bedroom_door, bathroom_door]
- say: if you see the open door close it
  question: [ambiguous, kitchen_door, living_room_door, bedroom_door, bathroom_door]
- say: open the closed fridge
  tree: open(target=fridge)
- say: switch off the switched-on tv
  tree: switch_off(target=tv)

# --- plurals and quantifiers: one step for each thing that fits --------------------------
- say: close all the doors
  tree: sequence(close(target=kitchen_door), close(target=living_room_door), close(target=bedroom_door), close(target=bathroom_door))
- say: close every door
  tree: sequence(close(target=kitchen_door), close(target=living_room_door), close(target=bedroom_door), close(target=bathroom_door))
- say: open the doors
  tree: sequence(open(target=kitchen_door), open(target=living_room_door), open(target=bedroom_door), open(target=bathroom_door))
- say: turn off all the devices
  tree: sequence(switch_off(target=stove), switch_off(target=microwave), switch_off(target=tv), switch_off(target=lamp), switch_off(target=console), switch_off(target=kettle))
- say: go to every room
  tree: sequence(go_to(target=kitchen), go_to(target=living_room), go_to(target=hallway), go_to(target=bedroom), go_to(target=bathroom))
- say: switch off the tv and the stove
  tree: sequence(switch_off(target=tv), switch_off(target=stove))
- say: open the fridge and the wardrobe
  tree: sequence(open(target=fridge), open(target=wardrobe))
- say: if all the doors are closed say hello
  tree: when(sequence(inverter(is_open(target=kitchen_door)), inverter(is_open(target=living_room_door)), inverter(is_open(target=bedroom_door)), inverter(is_open(target=bathroom_door))), say(text=hello))
# a state picks among several at run time: each step only for a thing in that state
- say: close the open doors
  tree: sequence(when(is_open(target=kitchen_door), close(target=kitchen_door)), when(is_open(target=living_room_door), close(target=living_room_door)), when(is_open(target=bedroom_door), close(target=bedroom_door)), when(is_open(target=bathroom_door), close(target=bathroom_door)))
  runs:
    - {start: {doors: {bedroom_door: open}}, status: SUCCESS, world: {doors: {kitchen_door: closed, living_room_door: closed, bedroom_door: closed, bathroom_door: closed}}}
    - {start: {doors: {kitchen_door: closed, living_room_door: closed}}, status: SUCCESS, world: {doors: {kitchen_door: closed, living_room_door: closed, bedroom_door: closed, bathroom_door: closed}}}
- say: switch off the switched-on devices
  tree: sequence(when(is_on(target=stove), switch_off(target=stove)), when(is_on(target=microwave), switch_off(target=microwave)), when(is_on(target=tv), switch_off(target=tv)), when(is_on(target=lamp), switch_off(target=lamp)), when(is_on(target=console), switch_off(target=console)), when(is_on(target=kettle), switch_off(target=kettle)))
- say: if the doors are open close them
  tree: when(sequence(is_open(target=kitchen_door), is_open(target=living_room_door), is_open(target=bedroom_door), is_open(target=bathroom_door)), sequence(close(target=kitchen_door), close(target=living_room_door), close(target=bedroom_door), close(target=bathroom_door)))
- say: open the doors, take the keys and put them on the coffee table
  tree: sequence(sequence(open(target=kitchen_door), open(target=living_room_door), open(target=bedroom_door), open(target=bathroom_door)), pick(object=keys), place(object=keys, target=coffee_table))
- say: pick up the keys and put them on the coffee table
  tree: sequence(pick(object=keys), place(object=keys, target=coffee_table))
- say: bring me the keys
  tree: give(object=keys)

# --- yes/no questions are checks (the session answers them once they ran) ---------------
- say: is the tv on?
  tree: is_on(target=tv)
- say: is the fridge closed?
  tree: inverter(is_open(target=fridge))
- say: are the keys on the shoe rack?
  tree: object_on(object=keys, target=shoe_rack)
- say: can you see the keys?
  tree: is_visible(object=keys)
- say: are all the doors closed?
  tree: sequence(inverter(is_open(target=kitchen_door)), inverter(is_open(target=living_room_door)), inverter(is_open(target=bedroom_door)), inverter(is_open(target=bathroom_door)))

# --- not understood (type B) --------------------------------------------------------------
- say: fly to the moon
  unknown: fly to the moon
- say: go to the kitchen and cook dinner
  unknown: cook dinner
- say: do a backflip
  unknown: do a backflip
# "lock" embeds next to open's synonym "unlock", yet is not read as open
- say: lock the bedroom door
  unknown: lock the bedroom door
- say: close the doors and lock them
  unknown: lock them
- say: unlock the bedroom door
  tree: open(target=bedroom_door)
- say: don't go to the kitchen
  unknown: do not go to the kitchen
# a known verb of another skill is no call of this one by similarity: "turn around" is
# not avoid_obstacle (though near "steer around"), "move a bit" no wait of 5 seconds
- say: turn around
  unknown: turn around
- say: move a bit
  unknown: move a bit
- say: wait a bit
  tree: wait(seconds=5)
- say: stay here for a bit
  tree: wait(seconds=5)
- say: wait here a bit
  tree: wait(seconds=5)
- say: stay here a bit
  tree: wait(seconds=5)
# "next to", "beside": place puts on or in a thing, so "next to" is refused
- say: put the cup next to the plate
  error: true
- say: put the cup beside the plate
  error: true
- say: put the cup on the plate
  tree: place(object=cup, target=plate)
- say: pick up the cup next to the plate
  tree: pick(object=cup)
- say: sit next to the couch
  tree: go_to(target=couch)

# --- bad input ---------------------------------------------------------------------------
- say: ""
  error: true
- say: "   "
  error: true
- say: "42"
  error: true
- say: "\U0001F600\U0001F600"
  error: true
- say: "{type: sequence, children: []}"
  unknown: true

# --- "make sure X is <state>": the check, else the step that brings it about ------------
- say: make sure the fridge is closed
  tree: when(is_open(target=fridge), close(target=fridge))
  runs:
    - {start: {containers: {fridge: open}}, status: SUCCESS, world: {containers: {fridge: closed}}}
    - {start: {containers: {fridge: closed}}, status: SUCCESS, world: {containers: {fridge: closed}}}
- say: ensure that the kitchen door is open
  tree: when(inverter(is_open(target=kitchen_door)), open(target=kitchen_door))
- say: make sure the tv and the stove are off, then go to the couch
  tree: sequence(when(is_on(target=tv), switch_off(target=tv)), when(is_on(target=stove), switch_off(target=stove)), go_to(target=couch))
  runs:
    - {start: {devices: {tv: on, stove: off}}, status: SUCCESS, world: {devices: {tv: off, stove: off}, robot_near: couch}}
    - {start: {devices: {tv: off, stove: off}}, status: SUCCESS, world: {devices: {tv: off, stove: off}, robot_near: couch}}
- say: make sure to close the fridge
  tree: close(target=fridge)
# a state said once for several things holds for each of them
- say: check that the tv and the stove are off
  tree: sequence(inverter(is_on(target=tv)), inverter(is_on(target=stove)))
- say: if the tv and the stove are off, go to the couch
  tree: when(sequence(inverter(is_on(target=tv)), inverter(is_on(target=stove))), go_to(target=couch))
# "everything" is each thing the step can take
- say: switch everything off
  tree: sequence(switch_off(target=stove), switch_off(target=microwave), switch_off(target=tv), switch_off(target=lamp), switch_off(target=console), switch_off(target=kettle))
# "tell me when you are done" is a last step that says so
- say: go to the couch and let me know when you're finished
  tree: sequence(go_to(target=couch), say(text=i am done))

# --- household phrasing (QA as a user talks): a thing the user asks to have is handed
# over; slips, fillers, colloquial verbs ----------------------------------------------
- say: i want the remote
  tree: give(object=remote)
- say: can i have the keys please
  tree: give(object=keys)
- say: could i get a cup
  tree: give(object=cup)
- say: I'd like the book
  tree: give(object=book)
- say: i want you to open the fridge
  tree: open(target=fridge)
# "get X for me" hands it over; with a place said, it goes there
- say: get the remote for me please
  tree: give(object=remote)
- say: go and get the book for me
  tree: give(object=book)
- say: get the book on the shelf for me
  tree: give(object=book)
- say: bring the book to the desk for me
  tree: place(object=book, target=desk)
# slips that are words themselves ("switch of the tv" switched it on)
- say: goto the couch
  tree: go_to(target=couch)
- say: turn of the tv
  tree: switch_off(target=tv)
- say: switch of the tv
  tree: switch_off(target=tv)
# putting things somewhere, casually
- say: pop the apple in the fridge
  tree: place(object=apple, target=fridge)
- say: chuck the keys on the couch
  tree: place(object=keys, target=couch)
- say: toss the remote on the couch
  tree: place(object=remote, target=couch)
- say: move the remote to the coffee table
  tree: place(object=remote, target=coffee_table)
- say: move the keys to me
  tree: give(object=keys)
- say: move to the coffee table
  tree: go_to(target=coffee_table)
# words around a step: "go open" is not the check "is open"
- say: go open the fridge
  tree: open(target=fridge)
- say: kindly open the fridge
  tree: open(target=fridge)
- say: would you mind opening the fridge
  tree: open(target=fridge)
- say: do me a favour and close the fridge
  tree: close(target=fridge)
- say: quickly go to the kitchen
  tree: go_to(target=kitchen)
- say: open the fridge if you can
  tree: open(target=fridge)
- say: go sit on the couch
  tree: go_to(target=couch)
# "are you able to" asks for the step
- say: are you able to open the fridge?
  tree: open(target=fridge)
# "go check" goes there first: a check is made from where the robot is; "check on" the
# stove is checking it
- say: go check on the stove
  tree: sequence(go_to(target=stove), is_on(target=stove))
- say: go and see if the fridge is open
  tree: sequence(go_to(target=fridge), is_open(target=fridge))
- say: check on the fridge
  tree: is_open(target=fridge)
# a check that only names things checks each for the state its kind has ("the tv" is
# no step of its own; "check the microwave" checks it)
- say: check the stove and the tv
  tree: sequence(is_on(target=stove), is_on(target=tv))
- say: check the fridge and the bedroom door
  tree: sequence(is_open(target=fridge), is_open(target=bedroom_door))
- say: check the microwave
  tree: is_on(target=microwave)
# "tell me when it is on" waits for it
- say: switch on the stove and tell me when it is on
  tree: sequence(switch_on(target=stove), retry[10](sequence(wait(seconds=3), is_on(target=stove))))
- say: go to the living room, turn on the tv and sit by the couch
  tree: sequence(go_to(target=living_room), switch_on(target=tv), go_to(target=couch))
# "tell me if X" asks; "let me know when X" waits for it
- say: tell me if the tv is on
  tree: is_on(target=tv)
- say: tell me if you see the keys
  tree: is_visible(object=keys)
- say: let me know when the tv is on
  tree: retry[10](sequence(wait(seconds=3), is_on(target=tv)))
# "X for a time": do it, wait, undo it (the grammar's undo_steps); nothing to undo: do it
# and wait there; a step the time belongs to keeps it (timed_steps)
- say: turn on the tv for 10 seconds
  tree: sequence(switch_on(target=tv), wait(seconds=10), switch_off(target=tv))
- say: open the fridge for a minute, then go to the couch
  tree: sequence(open(target=fridge), wait(seconds=60), close(target=fridge), go_to(target=couch))
- say: wait for 10 seconds
  tree: wait(seconds=10)
- say: go to the couch for 5 minutes
  tree: sequence(go_to(target=couch), wait(seconds=300))
- say: go to the kitchen for a minute, then come back
  tree: sequence(go_to(target=kitchen), wait(seconds=60), go_to(target=user))
- say: sit on the couch for a while
  tree: sequence(go_to(target=couch), wait(seconds=30))
- say: say hello for 10 seconds
  tree: say(text=hello for 10 seconds)
- say: leave the tv on for 10 minutes
  tree: sequence(switch_on(target=tv), wait(seconds=600), switch_off(target=tv))
- say: keep the fridge open for 10 seconds
  tree: sequence(open(target=fridge), wait(seconds=10), close(target=fridge))
# waiting is where the robot is: a place the step names is gone to first (scope: here)
- say: stay in the kitchen for 10 seconds
  tree: sequence(go_to(target=kitchen), wait(seconds=10))
- say: wait on the couch for 2 minutes
  tree: sequence(go_to(target=couch), wait(seconds=120))
# a head noun said once for two names: "the kitchen and bedroom doors" is both doors
- say: close the kitchen and bedroom doors
  tree: sequence(close(target=kitchen_door), close(target=bedroom_door))
- say: close the kitchen and the bedroom door
  tree: sequence(close(target=kitchen_door), close(target=bedroom_door))
# a question about two things is one question
- say: are the kitchen and living room doors open?
  tree: sequence(is_open(target=kitchen_door), is_open(target=living_room_door))
- say: are the tv and the stove off?
  tree: sequence(inverter(is_on(target=tv)), inverter(is_on(target=stove)))
- say: is the tv on and the fridge closed?
  tree: sequence(is_on(target=tv), inverter(is_open(target=fridge)))
# --- staying where the plan went, waiting by a place, searching for a time -------------
# "there" is the place just named; staying there once the plan is done is what the robot
# does anyway ("sit there" too: it cannot sit, it stays), with no question how long
- say: go to the couch and stay there
  tree: go_to(target=couch)
- say: go to the couch and sit there
  tree: go_to(target=couch)
- say: go to the kitchen and wait there
  tree: go_to(target=kitchen)
- say: go to the couch and stay there for 10 seconds
  tree: sequence(go_to(target=couch), wait(seconds=10))
# a wait with no time by a place: go there and stay
- say: wait by the couch
  tree: go_to(target=couch)
# the couch in the living room is the couch
- say: wait by the couch in the living room
  tree: go_to(target=couch)
- say: wait by the couch in the living room for 10 seconds
  tree: sequence(go_to(target=couch), wait(seconds=10))
# a search ends by itself: a time bounds it, not a wait after it
- say: look for the keys for 10 seconds
  tree: timeout[10](look_for(object=keys))
- say: look around for the remote for a minute
  tree: timeout[60](look_for(object=remote))
- say: go to the kitchen and wait for me there
  tree: go_to(target=kitchen)
# "in 10 minutes" is that long from now
- say: switch off the tv in 10 minutes
  tree: sequence(wait(seconds=600), switch_off(target=tv))
- say: in 5 seconds, turn on the stove
  tree: sequence(wait(seconds=5), switch_on(target=stove))
- say: go to the couch in at most 30 seconds
  tree: timeout[30](go_to(target=couch))
# "leave the fridge open" makes sure it is, opening it if not
- say: leave the fridge open
  tree: when(inverter(is_open(target=fridge)), open(target=fridge))
- say: keep the tv on
  tree: when(inverter(is_on(target=tv)), switch_on(target=tv))
  runs:
    - {start: {devices: {tv: on}}, status: SUCCESS, world: {devices: {tv: on}}}
    - {start: {devices: {tv: off}}, status: SUCCESS, world: {devices: {tv: on}}}
- say: leave the bedroom door closed
  tree: when(is_open(target=bedroom_door), close(target=bedroom_door))
# a step that starts with a verb is no check named in its middle
- say: look in the bedroom for the book
  tree: sequence(go_to(target=bedroom), look_for(object=book))
# a condition no check reads is said so, with what it can check ("leave" is not read as
# putting something down)
- say: turn off the tv when you leave
  error: true
- say: say hello if the moon is up
  error: true
# "wait for the tv to turn on" waits for it where the robot is
- say: wait for the tv to turn on
  tree: retry[10](sequence(wait(seconds=3), is_on(target=tv)))
- say: wait for the fridge to close
  tree: retry[10](sequence(wait(seconds=3), inverter(is_open(target=fridge))))
# the robot's home is its dock
- say: go home
  tree: go_to(target=charging_dock)
- say: go near the couch
  tree: go_to(target=couch)
- say: go next to the fridge
  tree: go_to(target=fridge)
# where a thing is taken from is not where it goes
- say: take the cup from the counter to the sink
  tree: place(object=cup, target=sink)
- say: look for the keys until you find them
  tree: retry[10](sequence(look_for(object=keys), is_visible(object=keys)))
- say: stop at the couch
  tree: go_to(target=couch)
- say: come back when you are done
  tree: go_to(target=user)
- say: is the fridge open or closed?
  tree: is_open(target=fridge)
# a search on a piece of furniture goes there first
- say: look for the remote on the couch
  tree: sequence(go_to(target=couch), look_for(object=remote))
- say: announce that dinner is ready
  tree: say(text=dinner is ready)
- say: say hello to me
  tree: say(text=hello)

# --- looking and leaving ("tell me what you see" tells what it sees, "look around the
# kitchen" and "leave the kitchen" need no object)
- say: go to the kitchen and tell me what you see
  tree: sequence(go_to(target=kitchen), report_seen())
- say: describe what you see
  tree: report_seen()
- say: look around the kitchen
  tree: sequence(go_to(target=kitchen), report_seen())
- say: have a look in the bedroom
  tree: sequence(go_to(target=bedroom), report_seen())
- say: look around the kitchen and tell me what you see
  tree: sequence(go_to(target=kitchen), report_seen())
- say: look around the kitchen for the keys
  tree: sequence(go_to(target=kitchen), look_for(object=keys))
- say: look in the bedroom for the book
  tree: sequence(go_to(target=bedroom), look_for(object=book))
- say: leave the kitchen
  tree: leave_room(room=kitchen)
- say: get out of the bedroom and go to the kitchen
  tree: sequence(leave_room(room=bedroom), go_to(target=kitchen))
- say: leave the cup on the coffee table
  tree: place(object=cup, target=coffee_table)
# a room name of two words that does not end in "room" (an alias here, "master bedroom"
# in another world): "leave" is leaving it, not putting something down
- say: leave my bedroom
  tree: leave_room(room=bedroom)
- say: get out of the hallway area
  tree: leave_room(room=hallway)
- say: leave the tv switched on
  tree: when(inverter(is_on(target=tv)), switch_on(target=tv))

# "while" and a check: a loop, the step again and again (a pause between) while it holds
- say: while the fridge is open, say hello
  tree: while_do_else(is_open(target=fridge), keep_running_until_failure(sequence(say(text=hello), wait(seconds=2))), always_success())
- say: while the tv is on, wait
  tree: while_do_else(is_on(target=tv), keep_running_until_failure(wait(seconds=2)), always_success())
- say: while the tv is off, wait
  tree: while_do_else(inverter(is_on(target=tv)), keep_running_until_failure(wait(seconds=2)), always_success())
- say: wait while the tv is off
  tree: while_do_else(inverter(is_on(target=tv)), keep_running_until_failure(wait(seconds=2)), always_success())
- say: say hello while the fridge is open
  tree: while_do_else(is_open(target=fridge), keep_running_until_failure(sequence(say(text=hello), wait(seconds=2))), always_success())
- say: while the fridge is open say hello
  tree: while_do_else(is_open(target=fridge), keep_running_until_failure(sequence(say(text=hello), wait(seconds=2))), always_success())
- say: keep waiting while the tv is off
  tree: while_do_else(inverter(is_on(target=tv)), keep_running_until_failure(wait(seconds=2)), always_success())
- say: say hello as long as the fridge is open
  tree: while_do_else(is_open(target=fridge), keep_running_until_failure(sequence(say(text=hello), wait(seconds=2))), always_success())
- say: while the stove is on, say it is hot
  tree: while_do_else(is_on(target=stove), keep_running_until_failure(sequence(say(text=it is hot), wait(seconds=2))), always_success())
# "while" and a step: both at the same time, as before (no loop)
- say: say hello while you drive to the kitchen
  tree: parallel(say(text=hello), go_to(target=kitchen))
- say: while you drive to the kitchen, say hello
  tree: parallel(say(text=hello), go_to(target=kitchen))
- say: say hello while going to the kitchen
  tree: parallel(say(text=hello), go_to(target=kitchen))
