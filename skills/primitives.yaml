# The robot's primitive skills: what the world's behaviours can do (diagbt_tui/world/behaviours.py).
# Format: a `skills:` key holding a list of skills in the memory/skill.py form.
#
# Preconditions are small expressions the disambiguator checks against the world
# (World.check(expression, args) in diagbt_tui/world/world.py), each naming a parameter:
#   known(x)            the robot knows where x is (rooms, furniture, doors, the user always)
#   reachable(x)        a way to x exists with every door on it open
#   near(x)             the robot is at x (in the room, for a room)
#   visible(x)          the robot can see object x now
#   holding(x)          x is in the gripper
#   gripper_empty       nothing is in the gripper
#   openable(x)         x is a door or a container
#   closed(x) / open(x) x (a door or container) is closed / open
#   device(x)           x can be switched on and off
#   at_dock             the robot is at the charging dock
#   battery_ok          the battery is not empty
#
# `means:` says what a primitive needs and what it changes, in words the dialogue reads
# (its repairs, answers and speech name no primitive): the format is documented in
# diagbt_tui/memory/semantics.py and docs/architecture.md ("Primitive semantics").
# A value names a parameter, or `{role: CATEGORY}`: the world's thing with that category
# (`categories: [dock]` in the world file), never an id.
skills:
  # --- actions -------------------------------------------------------------------
  - name: go_to
    kind: action
    params: [{name: target, type: place}]
    description: drive to a room, a piece of furniture, an object it knows, a door or the user
    synonyms: [go to, head to, move to, walk over to, walk to, drive to, navigate to, get to,
               go over to, come to, go into, enter, travel to, make your way to, proceed to,
               return to, go back to, run to, roll to, approach, visit, head over to,
               come back, come here, come over here, come back here, lead the way to,
               pop over to, pop into, pop round to, nip to, nip over to, swing by,
               sit by, sit next to, sit on, sit at, park by, park next to, park at]
    examples: [go to the kitchen, head to the couch, drive over to the fridge,
               come to me, go into the bedroom, walk over to the table]
    # the robot cannot carry a person: "take me to the kitchen" is going there
    patterns: ['^(?:take|lead|guide|walk|show|escort) (?:me|us)(?: the way)? (?:to|into|over to)\b']
    preconditions: ["known(target)", "reachable(target)", battery_ok]
    means: {needs: {found: target}, at: target}
  - name: leave_room
    kind: action
    params: [{name: room, type: room}]
    description: leave a room for the room next to it
    synonyms: [get out of, go out of, step out of, walk out of, move out of, exit,
               head out of]
    # "leave the kitchen", "leave my bedroom" (a name of up to three words and nothing
    # more); "leave the cup on the table" puts it, "leave the tv on" keeps it on
    patterns: ['^(?:leave|exit)(?= (?:the |this |that |my |your |our )?(?!(?:it|them|that|this|everything|all)$)[a-z]+(?: [a-z]+){0,2}$)(?!.* (?:on|off|open|opened|closed|shut|here|there|alone|behind|down|up|out|away|outside|inside|running|switched on|switched off)$)(?!.* (?:on|in|at|by|with|for|to|into|onto|near|next|under|beside|from|and|or|then)\b)']
    examples: [leave the kitchen, get out of the bedroom, leave the room]
    preconditions: [battery_ok]
    means: {leaves: room}
  - name: pick
    kind: action
    params: [{name: object, type: object}]
    description: pick up an object within reach with the gripper
    synonyms: [pick up, pick, grab, take, get, fetch, grasp, lift, collect, seize, hold,
               pick it up, take hold of, snatch]
    examples: [pick up the red mug, grab the keys, take the book, get the apple]
    preconditions: [gripper_empty, "visible(object)", "near(object)"]
    means: {needs: {free_hand: true, found: object, near: object}, holds: object}
  - name: place
    kind: action
    # a thing is put on furniture, in a room or on another thing; never "on you" (that
    # is give: "bring the remote to me")
    params: [{name: object, type: object}, {name: target, type: room|furniture|object}]
    description: put the held object on or in something, or down in a room
    synonyms: [put, place, put down, set down, put on, put in, leave, drop, drop off, lay,
               put it on, put it in, set on, store, stow, deposit, bring, carry,
               pop, stick, chuck, toss, throw, plonk, shove]
    examples: [put the mug on the counter, place the apple in the fridge,
               leave the book on the desk, put the cup down in the kitchen]
    # "take the book to the bedroom" puts it there ("take the book" alone is pick; to me
    # or to us it is give)
    # "move the remote to the coffee table" moves the thing there ("move to the table",
    # "move over to it" are go_to)
    patterns: ['^take(?! (?:me|us)\b)(?= .+ (?:to|into|onto|over to) (?!(?:me|us)$))',
               '^move(?! (?:to|into|onto|over|towards|back|forward|away|on|along)\b)(?= .+ (?:to|into|onto|over to) (?!(?:me|us)$))']
    preconditions: ["holding(object)", "near(target)"]
    means: {needs: {holding: object, near: target}, puts: {object: target}}
  - name: give
    kind: action
    params: [{name: object, type: object}]
    description: hand the held object to the user
    synonyms: [give, hand, hand over, give me, bring me, pass, deliver, hand it to me,
               give it to me, bring it to me, bring, fetch me, get me, grab me, fetch it for me,
               get it for me]
    examples: [give me the remote, hand me the keys, pass me the cup]
    # "take (carry) the mug to me": to the user a thing is handed over, never put down
    # "get the remote for me" (no place said: "for me" is kept by the grammar's
    # trailing_words only then); "i want the remote", "can i have the keys": a thing the
    # user asks to have is handed over ("i want you to ..." is a polite request)
    patterns: ['^(?:take|carry|move)(?= .+ (?:to|over to) (?:me|us)$)',
               '^(?:get|fetch|grab|bring)(?= (?:(?! (?:to|into|onto) ).)+ for (?:me|us)$)',
               '^(?:i want|i need|i would like|i would love|can i have|could i have|may i have|can i get|could i get|may i get|can i please have|could i please have|may i please have)\b(?! (?:you|to)\b)']
    preconditions: ["holding(object)", "near(user)"]
    means: {needs: {holding: object, near: {role: user}}, puts: {object: {role: user}}}
  - name: open
    kind: action
    params: [{name: target, type: door|container}]
    description: open a door or a container such as the fridge
    synonyms: [open, open up, unlock, pull open, swing open]
    examples: [open the fridge, open the bedroom door, open the wardrobe]
    preconditions: ["openable(target)", "near(target)"]  # one open already: done at once
    means: {needs: {near: target}, sets: {target: open}}
  - name: close
    kind: action
    params: [{name: target, type: door|container}]
    description: close a door or a container
    synonyms: [close, shut, close up, push shut, slam]
    examples: [close the fridge, shut the bathroom door, close the microwave]
    preconditions: ["openable(target)", "near(target)"]  # one closed already: done at once
    means: {needs: {near: target}, sets: {target: closed}}
  - name: switch_on
    kind: action
    params: [{name: target, type: device}]
    description: switch a device on
    synonyms: [turn on, switch on, power on, start, activate, put on, fire up, boot up,
               light, enable]
    examples: [turn on the tv, switch on the stove, start the microwave]
    preconditions: ["device(target)", "near(target)"]
    means: {needs: {near: target}, sets: {target: "on"}}
  - name: switch_off
    kind: action
    params: [{name: target, type: device}]
    description: switch a device off
    synonyms: [turn off, switch off, power off, stop, deactivate, shut off, shut down,
               kill, disable]
    examples: [turn off the tv, switch off the stove, shut off the microwave]
    preconditions: ["device(target)", "near(target)"]
    means: {needs: {near: target}, sets: {target: "off"}}
  - name: look_for
    kind: action
    params: [{name: object, type: object}]
    # Searching only the room the robot is in: "find X" (searching the home) is not a
    # synonym; it is taught as a skill of its own (issue 5), so the language layer says
    # it does not know how yet instead of mapping it here ("search for" is left out too:
    # "find" is 0.63 similar to it, over the grounding threshold; "search the room for"
    # would draw "search the house for" at 0.64).
    description: turn around in the current room until the object is in sight
    synonyms: [look for, look around for, look around the room for, scan the room for, seek,
               hunt for, spot, check for, scan for]
    examples: [look for the phone, look around the room for the remote,
               look for my keys here]
    preconditions: []
    means: {sees: object}
    scope: room
  - name: say
    kind: action
    params: [{name: text, type: text}]
    description: say something out loud
    synonyms: [say, tell, speak, announce, report, tell me, let me know, notify, inform, shout]
    examples: [say hello, tell me when you are done, announce dinner is ready]
    preconditions: []
    means: {says: text}
  - name: wait
    kind: action
    params: [{name: seconds, type: number}]
    description: wait for a number of seconds
    synonyms: [wait, pause, hold on, stay, sleep, wait for, hang on, stand by, idle]
    examples: [wait 5 seconds, pause for a moment, wait for ten seconds]
    preconditions: []
    means: {waits: seconds}
    # it waits where it is: "stay in the kitchen for 10 seconds" goes there first
    scope: here
  - name: charge
    kind: action
    params: []
    description: charge the battery at the charging dock until full
    synonyms: [charge, recharge, charge up, charge yourself, top up the battery, refuel,
               plug in, dock]
    examples: [charge your battery, go and recharge, charge up at the dock]
    preconditions: [at_dock]
    means: {needs: {near: {role: dock}}}
  - name: avoid_obstacle
    kind: action
    params: []
    description: back away from what blocks the way and plan a way around it
    synonyms: [avoid obstacle, avoid the obstacle, go around, drive around, steer around,
               avoid obstacles, get around, work around, detour, bypass, avoid it,
               avoid obstacles if you encounter them]
    examples: [avoid obstacles, go around the box, drive around it]
    preconditions: []
  - name: report_seen
    kind: action
    params: []
    # a step of a plan ("go to the kitchen and tell me what you see"); the question
    # "what do you see?" is answered at once, without a plan
    description: say what it can see from where it is
    synonyms: [tell me what you see, say what you see, report what you see,
               describe what you see, tell me what you can see, tell me what is there,
               tell me what's there, let me know what you see, report back what you see]
    # "look around the kitchen", "have a look in the bedroom": looking there (not "look
    # around the kitchen for the keys", a search)
    patterns: ['^(?:look|have a look|take a look|peek)(?: (?:a)?round| in| inside| into)\b(?!.* for )']
    examples: [go to the kitchen and tell me what you see, look around the kitchen,
               have a look in the bedroom]
    preconditions: []
    means: {looks: true}
    # "look around the kitchen" goes there first
    scope: room
  # --- conditions ----------------------------------------------------------------
  - name: in_room
    kind: condition
    params: [{name: room, type: room}]
    description: whether the robot is in a room
    synonyms: [in, is in, are in, you are in, inside, if you are in, while in, already in,
               when in, is in the room]
    examples: [if you are in the kitchen, when you are in the bedroom]
    preconditions: []
    means: {checks: {in_room: room}}
  - name: near
    kind: condition
    params: [{name: target, type: place}]
    description: whether the robot is at a place, next to furniture, an object or the user
    synonyms: [near, next to, close to, at, beside, by, is near, are near, you are at,
               in front of]
    examples: [if you are near the fridge, when you are next to me, if you are at the couch]
    preconditions: []
    means: {checks: {at: target}}
  - name: holding
    kind: condition
    params: [{name: object, type: object}]
    description: whether the robot holds an object in its gripper
    synonyms: [holding, hold, have, carrying, has, got, are holding, you have, you hold,
               in your gripper]
    examples: [if you are holding the cup, when you have the keys]
    preconditions: []
    means: {checks: {holds: object}}
  - name: is_visible
    kind: condition
    params: [{name: object, type: object}]
    description: whether the robot can see an object right now
    synonyms: [see, can see, visible, is visible, in sight, spot, you see, you can see]
    examples: [if you can see the phone, when the remote is in sight]
    preconditions: []
    means: {checks: {sees: object}}
  - name: knows_location
    kind: condition
    params: [{name: object, type: object}]
    description: whether the robot knows where an object is
    synonyms: [know where, knows where, you know where, location is known, is known,
               remember where, you know the location of]
    examples: [if you know where the phone is, unless you know where the keys are]
    preconditions: []
    means: {checks: {knows: object}}
  - name: is_open
    kind: condition
    params: [{name: target, type: door|container}]
    description: whether a door or a container is open
    synonyms: [is open, are open, open, the X is open, opened, is not closed, left open]
    examples: [if the fridge is open, when the bedroom door is open]
    preconditions: ["openable(target)"]
    means: {checks: {state: {target: open}}}
  - name: is_on
    kind: condition
    params: [{name: target, type: device}]
    description: whether a device is switched on
    synonyms: [is on, are on, switched on, turned on, running, the X is on, powered on,
               be on]
    examples: [if the tv is on, when the stove is on]
    preconditions: ["device(target)"]
    means: {checks: {state: {target: "on"}}}
  - name: object_on
    kind: condition
    params: [{name: object, type: object}, {name: target, type: place}]
    description: whether an object is on or in something, in a room, or with the user
    synonyms: [is on, lies on, is in, sits on, is inside, on top of, is at, is lying on,
               are on, lie on, are in, sit on, are inside, are at, are lying on, be on, be in]
    examples: [if the book is on the shelf, when the apple is in the fridge]
    preconditions: []
    means: {checks: {lies: {object: target}}}
  - name: battery_low
    kind: condition
    params: []
    description: whether the battery is below 20 percent
    synonyms: [battery low, battery is low, low battery, running low, battery is running out,
               need charging, low on power, battery is weak]
    examples: [if your battery is low, when the battery runs low]
    preconditions: []
    means: {checks: {battery: low}}
  - name: obstacle_ahead
    kind: condition
    params: []
    description: whether something blocks the robot's way right now
    synonyms: [obstacle ahead, blocked, something in the way, way is blocked,
               path is blocked, you are blocked, there is an obstacle, encounter an obstacle,
               you encounter them, stuck]
    examples: [if something is in the way, when you encounter an obstacle, if you are blocked]
    preconditions: []
    means: {checks: {blocked: true}}
