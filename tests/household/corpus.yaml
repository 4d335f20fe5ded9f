# The household corpus: everyday instructions to a home robot, written the way different
# people say them (politeness, typos, pronouns, several steps), each with what must come
# of it in the default apartment (worlds/apartment.yaml). Written before any tuning;
# `diagbt bench household` runs it all, tests/household/test_household_sample.py a sample.
#
# Each entry:
#   say:      the instruction
#   kind:     the reply kind expected: tree | question | unknown | info
#   state:    world facts after the run (`diagbt run --json` paths: objects.X, devices.X,
#             containers.X, contents.X, temperature.X, clean.X, plants.X, holding, ...);
#             an entry with a state is one the world and primitives can serve
#   answers:  replies to the robot's questions, in order (a second turn), optional
#   contains: words the reply text must hold (an unknown thing named, a reason), optional
#
# Held out of tuning: every 4th entry (the 4th, 8th, 12th, ...: index % 4 == 3), fixed
# when the corpus was written; the bench reports it apart.

# --- lights and devices ------------------------------------------------------------
- {say: "turn on the lamp", kind: tree, state: {devices.lamp: "on"}}
- {say: "can you switch the light on please", kind: tree, state: {devices.lamp: "on"}}
- {say: "Could you turn on the lamp in the living room?", kind: tree, state: {devices.lamp: "on"}}
- {say: "lamp on pls", kind: tree, state: {devices.lamp: "on"}}
- {say: "switch on the game console", kind: tree, state: {devices.console: "on"}}
- {say: "turn on the playstation", kind: tree, state: {devices.console: "on"}}
- {say: "please power on the console", kind: tree, state: {devices.console: "on"}}
- {say: "turn the tv on and then the console", kind: tree, state: {devices.tv: "on", devices.console: "on"}}
- {say: "switch on the tv and the lamp", kind: tree, state: {devices.tv: "on", devices.lamp: "on"}}
- {say: "i want to play a game, turn on the console", kind: tree, state: {devices.console: "on"}}
- {say: "turn the telly on", kind: tree, state: {devices.tv: "on"}}
- {say: "switch the stove on", kind: tree, state: {devices.stove: "on"}}
- {say: "turn on the cooker please", kind: tree, state: {devices.stove: "on"}}
- {say: "start the microwave", kind: tree, state: {devices.microwave: "on"}}
- {say: "turn on teh lamp", kind: tree, state: {devices.lamp: "on"}}
- {say: "swich on the tv", kind: tree, state: {devices.tv: "on"}}
- {say: "turn off the lamp", kind: tree, state: {devices.lamp: "off"}}
- {say: "switch off the console", kind: tree, state: {devices.console: "off"}}
- {say: "could you please turn everything off in the living room", kind: tree, state: {devices.tv: "off", devices.lamp: "off"}}
- {say: "turn on the lamp and the tv, then bring me the remote", kind: tree, state: {devices.lamp: "on", devices.tv: "on", objects.remote: user}}
- {say: "go to the living room and turn on the light", kind: tree, state: {devices.lamp: "on", robot_room: living_room}}
- {say: "turn on the console and give me the controller", kind: tree, state: {devices.console: "on", objects.remote: user}}
- {say: "lights on", kind: tree, state: {devices.lamp: "on"}}
- {say: "power up the ps5", kind: tree, state: {devices.console: "on"}}
- {say: "Switch on the kettle", kind: question}
- {say: "turn the microwave on and then off again", kind: tree, state: {devices.microwave: "off"}}
- {say: "switch the light on in the lounge", kind: tree, state: {devices.lamp: "on"}}
- {say: "please turn off the tv and the console", kind: tree, state: {devices.tv: "off", devices.console: "off"}}
- {say: "make sure the lamp is on", kind: tree, state: {devices.lamp: "on"}}
- {say: "if the lamp is off, turn it on", kind: tree, state: {devices.lamp: "on"}}
- {say: "turn on the stove and wait 5 seconds", kind: tree, state: {devices.stove: "on"}}
- {say: "can u turn the lamp on", kind: tree, state: {devices.lamp: "on"}}

# --- snacks and food ----------------------------------------------------------------
- {say: "bring me the chips", kind: tree, state: {objects.chips: user}}
- {say: "can you get me some crisps please", kind: tree, state: {objects.chips: user}}
- {say: "I'd like the chips", kind: tree, state: {objects.chips: user}}
- {say: "fetch me a bag of chips from the pantry", kind: tree, state: {objects.chips: user}}
- {say: "get the instant noodles", kind: tree, state: {holding: noodles}}
- {say: "bring me the noodles", kind: tree, state: {objects.noodles: user}}
- {say: "grab me some ramen", kind: tree, state: {objects.noodles: user}}
- {say: "could you bring the ice cream to me", kind: tree, state: {objects.ice_cream: user}}
- {say: "i want ice cream", kind: tree, state: {objects.ice_cream: user}}
- {say: "bring me the icecream from the fridge", kind: tree, state: {objects.ice_cream: user}}
- {say: "get the syrup out of the pantry", kind: tree, state: {holding: syrup}}
- {say: "bring me the maple syrup please", kind: tree, state: {objects.syrup: user}}
- {say: "put the syrup on the kitchen table", kind: tree, state: {objects.syrup: kitchen_table}}
- {say: "bring me a banana", kind: tree, state: {objects.banana: user}}
- {say: "can I have the banana", kind: tree, state: {objects.banana: user}}
- {say: "give me an apple", kind: tree, state: {objects.apple: user}}
- {say: "i'm hungry, bring me the apple", kind: tree, state: {objects.apple: user}}
- {say: "get me the popcorn", kind: tree, state: {objects.popcorn: user}}
- {say: "bring the popcorn to the couch", kind: tree, state: {objects.popcorn: couch}}
- {say: "put the chips on the coffee table", kind: tree, state: {objects.chips: coffee_table}}
- {say: "take the crisps to the living room", kind: tree, state: {objects.chips: living_room}}
- {say: "could you put the banana in the fridge", kind: tree, state: {objects.banana: fridge}}
- {say: "put the ice cream back in the fridge", kind: tree, state: {objects.ice_cream: fridge}}
- {say: "bring me the chips and the soda", kind: tree, state: {objects.chips: user, objects.soda_can: user}}
- {say: "get the noodles and put them in the microwave", kind: tree, state: {objects.noodles: microwave}}
- {say: "take the popcorn and put it in the microwave", kind: tree, state: {objects.popcorn: microwave}}
- {say: "bring me my snack", kind: tree, state: {objects.apple: user}}
- {say: "fetch the banana and put it on the counter", kind: tree, state: {objects.banana: counter}}
- {say: "pls bring me teh chips", kind: tree, state: {objects.chips: user}}
- {say: "can you grab the crisps and bring them to me", kind: tree, state: {objects.chips: user}}
- {say: "go to the kitchen, get the ice cream and bring it to me", kind: tree, state: {objects.ice_cream: user}}
- {say: "put the popcorn on the coffee table please", kind: tree, state: {objects.popcorn: coffee_table}}
- {say: "I need the syrup", kind: tree, state: {objects.syrup: user}}
- {say: "open the pantry", kind: tree, state: {containers.pantry: open}}
- {say: "open the pantry and take out the chips", kind: tree, state: {holding: chips}}
- {say: "close the pantry", kind: tree, state: {containers.pantry: closed}}
- {say: "look in the pantry", kind: tree, state: {containers.pantry: open}}
- {say: "move the banana to the coffee table", kind: tree, state: {objects.banana: coffee_table}}
- {say: "bring the apple and the banana to me", kind: tree, state: {objects.apple: user, objects.banana: user}}
- {say: "put the noodles on the counter", kind: tree, state: {objects.noodles: counter}}
- {say: "could you fetch the ramen for me", kind: tree, state: {objects.noodles: user}}

# --- drinks -------------------------------------------------------------------------
- {say: "bring me a can of soda", kind: tree, state: {objects.soda_can: user}}
- {say: "get me a coke from the fridge", kind: tree, state: {objects.soda_can: user}}
- {say: "could i have some orange juice", kind: tree, state: {objects.juice: user}}
- {say: "bring me the juice please", kind: tree, state: {objects.juice: user}}
- {say: "bring me the milk", kind: tree, state: {objects.milk: user}}
- {say: "i'm thirsty, bring me the water bottle", kind: tree, state: {objects.water_bottle: user}}
- {say: "bring me a bottle of water", kind: tree, state: {objects.water_bottle: user}}
- {say: "get me some water", kind: tree, state: {objects.water_bottle: user}}
- {say: "put the milk on the kitchen table", kind: tree, state: {objects.milk: kitchen_table}}
- {say: "take the soda to the couch", kind: tree, state: {objects.soda_can: couch}}
- {say: "put the juice back in the fridge", kind: tree, state: {objects.juice: fridge}}
- {say: "bring me a cold drink", kind: question}
- {say: "fetch me a fizzy drink", kind: tree, state: {objects.soda_can: user}}
- {say: "bring the cola to me", kind: tree, state: {objects.soda_can: user}}
- {say: "pour the juice into the cup", kind: tree, state: {contents.cup: juice}}
- {say: "pour the orange juice in the cup", kind: tree, state: {contents.cup: juice}}
- {say: "pour some milk into the bowl", kind: tree, state: {contents.bowl: milk}}
- {say: "pour the milk into the bowl please", kind: tree, state: {contents.bowl: milk}}
- {say: "pour the water bottle into the jug", kind: tree, state: {contents.jug: water}}
- {say: "pour the soda into the cup", kind: tree, state: {contents.cup: soda}}
- {say: "pour the juice into the red mug", kind: tree, state: {contents.red_mug: juice}}
- {say: "pour the milk into the blue mug", kind: tree, state: {contents.blue_mug: milk}}
- {say: "fill the cup with juice", kind: question}
- {say: "pour me a glass of juice", kind: question}

# --- water: fill, pour, empty -------------------------------------------------------
- {say: "fill the kettle", kind: tree, state: {contents.kettle: water}}
- {say: "fill the kettle with water", kind: tree, state: {contents.kettle: water}}
- {say: "can you fill up the kettle please", kind: tree, state: {contents.kettle: water}}
- {say: "fill the jug", kind: tree, state: {contents.jug: water}}
- {say: "fill the jug with water at the sink", kind: tree, state: {contents.jug: water}}
- {say: "fill up the water jug", kind: tree, state: {contents.jug: water}}
- {say: "fill the cup with water", kind: tree, state: {contents.cup: water}}
- {say: "fill the glass with water", kind: tree, state: {contents.cup: water}}
- {say: "fil the kettle", kind: tree, state: {contents.kettle: water}}
- {say: "fill the pot with water", kind: tree, state: {contents.pot: water}}
- {say: "fill the red mug", kind: tree, state: {contents.red_mug: water}}
- {say: "refill the jug", kind: tree, state: {contents.jug: water}}
- {say: "fill the bowl with water", kind: tree, state: {contents.bowl: water}}
- {say: "fill the kettle and put it back on the counter", kind: tree, state: {contents.kettle: water, objects.kettle: counter}}
- {say: "fill the jug and bring it to me", kind: tree, state: {contents.jug: water, objects.jug: user}}
- {say: "fill the cup with water and give it to me", kind: tree, state: {contents.cup: water, objects.cup: user}}
- {say: "get me a glass of water", kind: question}
- {say: "fill the jug with water and pour it into the cup", kind: tree, state: {contents.cup: water}}
- {say: "fill the jug and pour it into the red mug", kind: tree, state: {contents.red_mug: water}}
- {say: "pour the water from the bottle into the cup", kind: tree, state: {contents.cup: water}}
- {say: "empty the water bottle", kind: tree, state: {contents.water_bottle: empty}}
- {say: "empty the juice", kind: tree, state: {contents.juice: empty}}
- {say: "pour the milk down the sink", kind: tree, state: {contents.milk: empty}}
- {say: "empty the can of soda into the sink", kind: tree, state: {contents.soda_can: empty}}
- {say: "pour out the soda", kind: tree, state: {contents.soda_can: empty}}
- {say: "empty the bottle of water", kind: tree, state: {contents.water_bottle: empty}}
- {say: "fill the jug, then empty it", kind: tree, state: {contents.jug: empty}}
- {say: "fill the mug", kind: question}
- {say: "fill the fridge", kind: question}
- {say: "fill the kettle, please and thank you", kind: tree, state: {contents.kettle: water}}
- {say: "Could you please fill the pot with some water?", kind: tree, state: {contents.pot: water}}
- {say: "go to the sink", kind: tree, state: {robot_near: sink}}
- {say: "go to the tap", kind: tree, state: {robot_near: sink}}
- {say: "fill the blue mug with water and put it on the kitchen table", kind: tree, state: {contents.blue_mug: water, objects.blue_mug: kitchen_table}}

# --- the kettle and tea ----------------------------------------------------------------
- {say: "boil the kettle", kind: question, answers: ["yes"], state: {temperature.kettle: hot}}
- {say: "fill the kettle and boil it", kind: tree, state: {temperature.kettle: hot}}
- {say: "fill the kettle with water and then boil it", kind: tree, state: {temperature.kettle: hot}}
- {say: "can you fill the kettle and boil the water", kind: tree, state: {temperature.kettle: hot}}
- {say: "fill up the kettle, boil it and pour it into the red mug", kind: tree, state: {contents.red_mug: water, temperature.red_mug: hot}}
- {say: "fill the kettle, boil it, then pour the water into the blue mug", kind: tree, state: {contents.blue_mug: water, temperature.blue_mug: hot}}
- {say: "put the kettle on", kind: question, answers: ["yes"], state: {temperature.kettle: hot}}
- {say: "fill the kettle, boil it and pour it into the cup", kind: tree, state: {contents.cup: water, temperature.cup: hot}}
- {say: "boil some water in the kettle", kind: question, answers: ["yes"], state: {temperature.kettle: hot}}
- {say: "fill the kettle then switch it on", kind: tree, state: {temperature.kettle: hot}}
- {say: "boil the jug", kind: question}
- {say: "make me a cup of tea", kind: unknown}
- {say: "make tea", kind: unknown}
- {say: "make some coffee please", kind: unknown}
- {say: "boil the kettle and bring it to me", kind: question, answers: ["yes"], state: {objects.kettle: user, temperature.kettle: hot}}
- {say: "fill the kettle, boil it, and bring it to the kitchen table", kind: tree, state: {objects.kettle: kitchen_table, temperature.kettle: hot}}
- {say: "please fill kettle and boil", kind: tree, state: {temperature.kettle: hot}}
- {say: "fill the kettle and turn it on", kind: tree, state: {temperature.kettle: hot}}
- {say: "is the kettle full?", kind: info}
- {say: "bring me the kettle", kind: tree, state: {objects.kettle: user}}

# --- heating food ----------------------------------------------------------------------
- {say: "put the noodles in the microwave and turn it on", kind: tree, state: {objects.noodles: microwave, temperature.noodles: hot}}
- {say: "put the popcorn in the microwave, close it and switch it on", kind: tree, state: {objects.popcorn: microwave, devices.microwave: "on"}}
- {say: "heat up the noodles in the microwave", kind: unknown}
- {say: "microwave the popcorn", kind: unknown}
- {say: "put the pot on the stove and turn the stove on", kind: tree, state: {devices.stove: "on", temperature.pot: hot}}
- {say: "fill the pot with water, put it on the stove and switch the stove on", kind: tree, state: {contents.pot: water, objects.pot: stove, temperature.pot: hot}}
- {say: "turn on the stove, wait 5 seconds and turn it off", kind: tree, state: {devices.stove: "off", temperature.pot: hot}}
- {say: "put the noodles in the microwave, switch it on and wait 10 seconds", kind: tree, state: {temperature.noodles: hot}}
- {say: "open the microwave and put the popcorn inside", kind: tree, state: {objects.popcorn: microwave}}
- {say: "take the noodles out of the microwave", kind: question}
- {say: "cook the noodles", kind: unknown}
- {say: "fry an egg", kind: unknown}
- {say: "bake a cake", kind: unknown}
- {say: "heat the pot", kind: unknown}
- {say: "turn the stove off", kind: tree, state: {devices.stove: "off"}}
- {say: "put the bowl in the microwave", kind: tree, state: {objects.bowl: microwave}}

# --- rubbish ------------------------------------------------------------------------
- {say: "throw away the newspaper", kind: tree, state: {objects.newspaper: bin}}
- {say: "throw the old newspaper in the bin", kind: tree, state: {objects.newspaper: bin}}
- {say: "please get rid of the newspaper", kind: tree, state: {objects.newspaper: bin}}
- {say: "bin the newspaper", kind: tree, state: {objects.newspaper: bin}}
- {say: "throw out the can of soda", kind: tree, state: {objects.soda_can: bin}}
- {say: "chuck the coke can in the bin", kind: tree, state: {objects.soda_can: bin}}
- {say: "put the newspaper in the bin", kind: tree, state: {objects.newspaper: bin}}
- {say: "dispose of the banana", kind: tree, state: {objects.banana: bin}}
- {say: "throw away the chips", kind: tree, state: {objects.chips: bin}}
- {say: "toss the paper in the trash", kind: tree, state: {objects.newspaper: bin}}
- {say: "drink's finished, throw away the soda can", kind: tree, state: {objects.soda_can: bin}}
- {say: "throw away the apple", kind: tree, state: {objects.apple: bin}}
- {say: "go to the hallway, pick up the newspaper and throw it away", kind: tree, state: {objects.newspaper: bin}}
- {say: "throw the newspaper away please", kind: tree, state: {objects.newspaper: bin}}
- {say: "take the newspaper to the bin", kind: tree, state: {objects.newspaper: bin}}
- {say: "throw the couch away", kind: info, contains: "couch"}
- {say: "get rid of the box", kind: question}
- {say: "empty the bin", kind: question}
- {say: "take out the rubbish", kind: question}
- {say: "thow away the newspaper", kind: tree, state: {objects.newspaper: bin}}

# --- plants -------------------------------------------------------------------------
- {say: "water the plant", kind: tree, state: {plants.plant: watered}}
- {say: "please water the plants", kind: tree, state: {plants.plant: watered}}
- {say: "can you water the flowers", kind: tree, state: {plants.plant: watered}}
- {say: "give the plant some water", kind: tree, state: {plants.plant: watered}}
- {say: "water the houseplant in the living room", kind: tree, state: {plants.plant: watered}}
- {say: "fill the jug and water the plant", kind: tree, state: {plants.plant: watered}}
- {say: "fill the watering can and water the fern", kind: tree, state: {plants.plant: watered}}
- {say: "pour the water bottle into the plant", kind: tree, state: {plants.plant: watered}}
- {say: "wtaer the plant", kind: tree, state: {plants.plant: watered}}
- {say: "the plant looks dry, can you water it?", kind: tree, state: {plants.plant: watered}}
- {say: "water the plant and then turn on the lamp", kind: tree, state: {plants.plant: watered, devices.lamp: "on"}}
- {say: "water the garden", kind: question, contains: garden}
- {say: "water the tv", kind: question}
- {say: "go to the plant", kind: tree, state: {robot_near: plant}}
- {say: "fill the jug with water, go to the plant and water it", kind: tree, state: {plants.plant: watered}}

# --- cleaning -----------------------------------------------------------------------
- {say: "wipe the kitchen table", kind: tree, state: {clean.kitchen_table: clean}}
- {say: "please wipe down the kitchen table", kind: tree, state: {clean.kitchen_table: clean}}
- {say: "clean the kitchen table", kind: tree, state: {clean.kitchen_table: clean}}
- {say: "wipe the counter", kind: tree, state: {clean.counter: clean}}
- {say: "could you wipe the coffee table", kind: tree, state: {clean.coffee_table: clean}}
- {say: "wipe the table", kind: question}
- {say: "wash the plate", kind: tree, state: {clean.plate: clean}}
- {say: "wash the dinner plate at the sink", kind: tree, state: {clean.plate: clean}}
- {say: "rinse the cup", kind: tree, state: {clean.cup: clean}}
- {say: "can you wash up the plate please", kind: tree, state: {clean.plate: clean}}
- {say: "wash the plate and put it on the counter", kind: tree, state: {clean.plate: clean, objects.plate: counter}}
- {say: "wash the pot", kind: tree, state: {clean.pot: clean}}
- {say: "clean the plate", kind: tree, state: {clean.plate: clean}}
- {say: "wash the bowl and put it back", kind: tree, state: {clean.bowl: clean}}
- {say: "wipe the kitchen table and then the counter", kind: tree, state: {clean.kitchen_table: clean, clean.counter: clean}}
- {say: "wash teh plate", kind: tree, state: {clean.plate: clean}}
- {say: "do the dishes", kind: question}
- {say: "wash the dishes", kind: question}
- {say: "vacuum the living room", kind: unknown}
- {say: "mop the kitchen floor", kind: unknown}
- {say: "clean the bathroom", kind: question}
- {say: "wipe the tv", kind: question}
- {say: "wash the car", kind: question, contains: car}
- {say: "iron my shirt", kind: question}
- {say: "dust the shelf", kind: question}
- {say: "wipe the counter and wash the plate", kind: tree, state: {clean.counter: clean, clean.plate: clean}}
- {say: "is the plate clean?", kind: info}
- {say: "rinse out the blue mug", kind: tree, state: {clean.blue_mug: clean}}

# --- games and the evening ----------------------------------------------------------
- {say: "bring me the video game", kind: tree, state: {objects.game: user}}
- {say: "get the game out of the drawer", kind: tree, state: {holding: game}}
- {say: "put the game in the drawer", kind: tree, state: {objects.game: drawer}}
- {say: "open the drawer", kind: tree, state: {containers.drawer: open}}
- {say: "bring me the game and turn on the console", kind: tree, state: {objects.game: user, devices.console: "on"}}
- {say: "put the game on the coffee table", kind: tree, state: {objects.game: coffee_table}}
- {say: "get me the remote and the popcorn", kind: tree, state: {objects.remote: user, objects.popcorn: user}}
- {say: "movie night! turn off the lamp and turn on the tv", kind: tree, state: {devices.lamp: "off", devices.tv: "on"}}
- {say: "bring me the chips, then turn on the tv", kind: tree, state: {objects.chips: user, devices.tv: "on"}}
- {say: "turn on the tv and bring me a soda", kind: tree, state: {devices.tv: "on", objects.soda_can: user}}
- {say: "bring me my book and turn on the lamp", kind: tree, state: {objects.book: user, devices.lamp: "on"}}
- {say: "put the pillow on the couch and switch on the lamp", kind: tree, state: {objects.pillow: couch, devices.lamp: "on"}}
- {say: "get the game and put it in the console", kind: tree, state: {holding: game}}
- {say: "close the drawer", kind: tree, state: {containers.drawer: closed}}

# --- putting things away, several steps -----------------------------------------------
- {say: "put the red mug in the sink", kind: tree, state: {objects.red_mug: sink}}
- {say: "put the plate in the sink please", kind: tree, state: {objects.plate: sink}}
- {say: "take the kettle to the kitchen table", kind: tree, state: {objects.kettle: kitchen_table}}
- {say: "pick up the jug and put it on the counter", kind: tree, state: {objects.jug: counter}}
- {say: "put the bowl on the kitchen table", kind: tree, state: {objects.bowl: kitchen_table}}
- {say: "bring the sponge to the kitchen table", kind: tree, state: {objects.sponge: kitchen_table}}
- {say: "bring me the sponge", kind: tree, state: {objects.sponge: user}}
- {say: "put the milk in the fridge", kind: tree, state: {objects.milk: fridge}}
- {say: "take the newspaper to the living room", kind: tree, state: {objects.newspaper: living_room}}
- {say: "bring the newspaper to me", kind: tree, state: {objects.newspaper: user}}
- {say: "put the book on the nightstand", kind: tree, state: {objects.book: nightstand}}
- {say: "bring all books to the table", kind: question}
- {say: "bring all books to the kitchen table", kind: tree, state: {objects.book: kitchen_table}}
- {say: "put all the books on the desk", kind: tree, state: {objects.book: desk}}
- {say: "pick up the pot and put it in the sink", kind: tree, state: {objects.pot: sink}}
- {say: "pick up the pot and put it on the counter", kind: tree, state: {objects.pot: counter}}
- {say: "grab the pot and put it on the kitchen table", kind: tree, state: {objects.pot: kitchen_table}}
- {say: "take the kettle and put it on the stove", kind: tree, state: {objects.kettle: stove}}
- {say: "put the plate in the pantry", kind: tree, state: {objects.plate: pantry}}
- {say: "pick up the spoon and put it in the bowl", kind: tree, state: {objects.spoon: counter}}
- {say: "put the jug in the fridge", kind: tree, state: {objects.jug: fridge}}
- {say: "put the remote on the coffee table, then bring me the popcorn", kind: tree, state: {objects.remote: coffee_table, objects.popcorn: user}}
- {say: "Pick up the towel and put it on the bed", kind: tree, state: {objects.towel: bed}}
- {say: "get the keys and put them on the desk", kind: tree, state: {objects.keys: desk}}
- {say: "bring me my phone", kind: question}
- {say: "put the banana in the bowl", kind: tree, state: {objects.banana: counter}}
- {say: "put the cup on itself", kind: question}
- {say: "pick up the pot and put it under the faucet", kind: tree, state: {objects.pot: sink}}
- {say: "put the mug on the mug", kind: question}

# --- things the robot does not know -------------------------------------------------
- {say: "put the movie into the xbox", kind: question, contains: xbox}
- {say: "turn on the xbox", kind: question, contains: xbox}
- {say: "hook the xbox up to the tv", kind: question, contains: xbox}
- {say: "put the cd on the shelf", kind: question, contains: cd}
- {say: "bring me a blanket", kind: question, contains: blanket}
- {say: "feed the dog", kind: question, contains: dog}
- {say: "put the dvd in the drawer", kind: question, contains: dvd}
- {say: "get me a beer", kind: question, contains: beer}
- {say: "bring me the wine", kind: question, contains: wine}
- {say: "put the pizza in the oven", kind: question, contains: pizza}
- {say: "turn on the dishwasher", kind: question, contains: dishwasher}
- {say: "put the laundry in the washing machine", kind: question, contains: laundry}
- {say: "get the vacuum cleaner", kind: question, contains: vacuum}
- {say: "put the sandwich on the plate", kind: question, contains: sandwich}
- {say: "turn on the radio", kind: question, contains: radio}
- {say: "switch on the fan in the bedroom", kind: question, contains: fan}
- {say: "bring me my glasses", kind: question, contains: glasses}
- {say: "put the milk in the coffee", kind: question, contains: coffee}
- {say: "put the eggs in the fridge", kind: question, contains: eggs}
- {say: "put the chips in the xbox", kind: question, contains: xbox}
- {say: "put the xbox on the shelf", kind: question, contains: xbox}
- {say: "put the movie in the dvd player", kind: question, contains: movie}
- {say: "open the garage door", kind: question, contains: garage}
- {say: "bring me some popcorn and a blanket", kind: question, contains: blanket}
- {say: "take the cat outside", kind: question, contains: cat}
- {say: "turn on the heating", kind: question, contains: heating}
- {say: "give me the charger cable", kind: question}
- {say: "put the bread in the toaster", kind: question, contains: bread}

# --- things the robot cannot do ----------------------------------------------------
- {say: "dance for me", kind: unknown}
- {say: "sing a song", kind: unknown}
- {say: "order a pizza", kind: unknown}
- {say: "make the bed", kind: unknown}
- {say: "fold the towel", kind: unknown}
- {say: "walk the dog", kind: question, contains: dog}
- {say: "play some music", kind: unknown}
- {say: "cut the apple", kind: unknown}
- {say: "peel the banana", kind: unknown}
- {say: "mix the syrup into the milk", kind: unknown}
- {say: "using a spoon add two cups of water to the pot", kind: unknown}
- {say: "stir the pot", kind: unknown}
- {say: "serve the ice cream with syrup", kind: unknown}
- {say: "prepare dinner", kind: unknown}
- {say: "sweep the floor", kind: unknown}
- {say: "tidy up the living room", kind: unknown}
- {say: "feed me", kind: unknown}
- {say: "eat the apple", kind: unknown}
- {say: "drink the juice", kind: unknown}
- {say: "charge my phone", kind: question}

# --- statements, preferences, wishes ------------------------------------------------
- {say: "popcorn is preferred when watching movies", kind: info}
- {say: "I like my tea with milk", kind: info}
- {say: "we usually eat dinner at seven", kind: info}
- {say: "the plant needs water every day", kind: info}
- {say: "my favourite snack is chips", kind: info}
- {say: "thanks, that was great", kind: info}
- {say: "I prefer the lamp on in the evening", kind: info}
- {say: "the bin gets emptied on mondays", kind: info}
- {say: "ice cream is my favourite dessert", kind: info}
- {say: "I love this robot", kind: info}
- {say: "the kettle is in the kitchen", kind: info}
- {say: "good morning", kind: info}

# --- furniture is too heavy to move ----------------------------------------------------
- {say: "move the couch in front of the television", kind: info, contains: couch}
- {say: "push the kitchen table against the wall", kind: info, contains: kitchen table}
- {say: "move the fridge to the living room", kind: info, contains: fridge}
- {say: "carry the bed into the living room", kind: info, contains: bed}
- {say: "pick up the couch", kind: info, contains: couch}
- {say: "put the tv on the desk", kind: info, contains: tv}
- {say: "move the desk closer to the window", kind: info, contains: desk}
- {say: "bring me the lamp", kind: info, contains: lamp}

# --- messages with numbers, repeats ---------------------------------------------------
- {say: "tell me the website has been visited 5000 times", kind: tree, state: {spoken: "the website has been visited 5000 times"}}
- {say: "say that the oven was on for 3 times as long", kind: tree}
- {say: "tell me I have 2 new messages", kind: tree, state: {spoken: "i have 2 new messages"}}
- {say: "say hello 3 times", kind: tree}
- {say: "remind me that the plant needs water twice a week", kind: tree}
- {say: "announce dinner is ready", kind: tree, state: {spoken: "dinner is ready"}}

# --- questions about the household ----------------------------------------------------
- {say: "is the lamp on?", kind: info}
- {say: "where is the kettle?", kind: info}
- {say: "where are the chips?", kind: info}
- {say: "what's in the fridge?", kind: info}
- {say: "is the tv on?", kind: info}
- {say: "where is the ice cream?", kind: info}

# --- more everyday variety -------------------------------------------------------------
- {say: "hey robot, could you be a dear and bring me the chips?", kind: tree, state: {objects.chips: user}}
- {say: "yo get me a soda", kind: tree, state: {objects.soda_can: user}}
- {say: "I would love some ice cream right now", kind: tree, state: {objects.ice_cream: user}}
- {say: "would you mind turning the lamp on", kind: tree, state: {devices.lamp: "on"}}
- {say: "be a pal and fill the kettle", kind: tree, state: {contents.kettle: water}}
- {say: "the plant is thirsty, water it please", kind: tree, state: {plants.plant: watered}}
- {say: "when you get a chance, wipe the coffee table", kind: tree, state: {clean.coffee_table: clean}}
- {say: "Go to the kitchen. Fill the kettle. Boil it.", kind: tree, state: {temperature.kettle: hot}}
- {say: "first fill the jug, then water the plant", kind: tree, state: {plants.plant: watered}}
- {say: "get the milk from the fridge and put it on the counter", kind: tree, state: {objects.milk: counter}}
- {say: "bring the orange juice and the cup to the kitchen table", kind: tree, state: {objects.juice: kitchen_table, objects.cup: kitchen_table}}
- {say: "take the plate to the sink and wash it", kind: tree, state: {clean.plate: clean}}
- {say: "pick up the newspaper from the shoe rack and put it in the bin", kind: tree, state: {objects.newspaper: bin}}
- {say: "grab a coke and put it on the coffee table", kind: tree, state: {objects.soda_can: coffee_table}}
- {say: "bring me the chips and the remote", kind: tree, state: {objects.chips: user, objects.remote: user}}
- {say: "fetch the juice", kind: tree, state: {holding: juice}}
- {say: "fetch the game for me", kind: tree, state: {objects.game: user}}
- {say: "I want the remote", kind: tree, state: {objects.remote: user}}
- {say: "can you turn the game console off", kind: tree, state: {devices.console: "off"}}
- {say: "pls water plant", kind: tree, state: {plants.plant: watered}}
- {say: "wash the red mug", kind: tree, state: {clean.red_mug: clean}}
- {say: "put the red mug in the microwave", kind: tree, state: {objects.red_mug: microwave}}
- {say: "fill the red mug with water and put it in the microwave", kind: tree, state: {contents.red_mug: water, objects.red_mug: microwave}}
- {say: "throw away the sponge", kind: tree, state: {objects.sponge: bin}}
- {say: "open the fridge and get me the milk", kind: tree, state: {objects.milk: user}}
- {say: "close the fridge", kind: tree, state: {containers.fridge: closed}}
- {say: "wipe the desk", kind: question}
- {say: "empty the cup", kind: tree, state: {contents.cup: empty}}
- {say: "fill the kettle, boil it and then tell me it's ready", kind: tree, state: {temperature.kettle: hot}}
- {say: "get the banana and throw it away", kind: tree, state: {objects.banana: bin}}
- {say: "put the chips in the pantry", kind: tree, state: {objects.chips: pantry}}
- {say: "put the soda can in the fridge", kind: tree, state: {objects.soda_can: fridge}}
