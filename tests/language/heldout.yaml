# Held-out instructions: written after the algorithm was frozen for them, expected trees
# by hand before the first run, never used to tune anything. Same notation as
# regression.yaml. test_heldout.py reports the accuracy and requires >= 80 %.
- say: hurry over to the nightstand
  tree: go_to(target=nightstand)
- say: grab the soup bowl from the counter
  tree: pick(object=bowl)
- say: could you switch the cooker on
  tree: switch_on(target=stove)
- say: go into the washroom and take the hand towel
  tree: sequence(go_to(target=bathroom), pick(object=towel))
- say: pick up the cushion and put it on the sofa
  tree: sequence(pick(object=pillow), place(object=pillow, target=couch))
- say: if the refrigerator is open, shut it
  tree: when(is_open(target=fridge), close(target=fridge))
- say: open the closet unless it is open already
  tree: when(inverter(is_open(target=wardrobe)), open(target=wardrobe))
- say: turn the television on while you say hello
  tree: parallel(switch_on(target=tv), say(text=hello))
- say: say ready three times
  tree: repeat[3](say(text=ready))
- say: try to grab the paperback up to 2 times
  tree: retry[2](pick(object=book))
- say: keep searching for the clicker until you can see it
  tree: retry[10](sequence(look_for(object=remote), is_visible(object=remote)))
- say: walk to the kitchen sink, then wait 4 seconds
  tree: sequence(go_to(target=sink), wait(seconds=4))
- say: Head to the hall. Take the house keys. Bring them to me.
  tree: sequence(go_to(target=hallway), pick(object=keys), give(object=keys))
- say: if your battery is low, recharge, otherwise go to the couch
  tree: if_then_else(battery_low(), charge(), go_to(target=couch))
- say: open the medicine cabinet, otherwise say it is locked
  tree: fallback(open(target=bathroom_cabinet), say(text=it is locked))
- say: when you are in the bedroom, look for my phone
  tree: when(in_room(room=bedroom), look_for(object=phone))
- say: after picking up the plate, go to the dining table
  tree: sequence(pick(object=plate), go_to(target=kitchen_table))
- say: close the microwave before you switch it on
  tree: sequence(close(target=microwave), switch_on(target=microwave))
- say: create a sequence node with go_to bathroom and pick towel
  tree: sequence(go_to(target=bathroom), pick(object=towel))
- say: add a fallback with is_visible remote and look_for remote
  tree: fallback(is_visible(object=remote), look_for(object=remote))
- say: give me the cup
  tree: give(object=cup)
- say: bring me the dish
  question: [ambiguous, bowl, plate]
- say: go to the basin
  question: [ambiguous, sink, bathroom_sink]
- say: put the spoon in the dishwasher
  question: [unknown_entity]
- say: vacuum the living room
  unknown: vacuum the living room
- say: go to the bathroom and brush your teeth
  unknown: brush your teeth
- say: if the cup is on the counter, pick it up
  tree: when(object_on(object=cup, target=counter), pick(object=cup))
- say: open the fridge and the microwave
  tree: sequence(open(target=fridge), open(target=microwave))
- say: stop the telly
  tree: switch_off(target=tv)
- say: go to the front room within 45 seconds
  tree: timeout[45](go_to(target=living_room))
# --- second batch, harder (written 05:05, before any run) ---------------------------------
- say: please make your way to the bathroom and then grab the bath towel
  tree: sequence(go_to(target=bathroom), pick(object=towel))
- say: if the oven is on, turn it off and tell me it was on
  tree: when(is_on(target=stove), sequence(switch_off(target=stove), say(text=it was on)))
- say: return to the charging station and charge up
  tree: sequence(go_to(target=charging_dock), charge())
- say: set the saucepan down on the hob
  tree: place(object=pot, target=stove)
- say: unless the lounge door is open, open it
  tree: when(inverter(is_open(target=living_room_door)), open(target=living_room_door))
- say: look for the cellphone, and if that fails say I lost it
  tree: fallback(look_for(object=phone), say(text=i lost it))
- say: while saying on my way, go to the bedroom
  tree: parallel(go_to(target=bedroom), say(text=on my way))
- say: repeat go to the hallway 2 times
  tree: repeat[2](go_to(target=hallway))
- say: try to open the toilet door up to three times
  tree: retry[3](open(target=bathroom_door))
- say: keep waiting 5 seconds until you are near the couch
  tree: retry[10](sequence(wait(seconds=5), near(target=couch)))
- say: grab the tea mug
  tree: pick(object=blue_mug)
- say: move to the bookcase, take the novel, and put it on the nightstand
  tree: sequence(go_to(target=shelf), pick(object=book), place(object=book, target=nightstand))
- say: if you are holding the pillow, put it on the bed, otherwise pick it up
  tree: if_then_else(holding(object=pillow), place(object=pillow, target=bed), pick(object=pillow))
- say: create a selector node with children is_open fridge and open fridge
  tree: fallback(is_open(target=fridge), open(target=fridge))
- say: go to the cupboard
  question: [ambiguous, wardrobe, bathroom_cabinet]
- say: pick up the glass of water
  question: [unknown_entity]
- say: take out the trash
  question: [unknown_entity]
- say: teleport to the kitchen
  unknown: teleport to the kitchen
- say: go to the kitchen and fry an egg
  unknown: fry an egg
- say: Go to the bedroom! Look for my keys!
  tree: sequence(go_to(target=bedroom), look_for(object=keys))
