# What the robot says in a conversation: every line is a template, filled with display
# names ("the red mug"), never ids. Edit freely; {placeholders} must stay.
diagbt_dialogue: 1

phrases:
  # --- tasks ---------------------------------------------------------------------------
  will_do: "I'll {plan}."
  repaired: "I'll {plan}."
  done: "Done."
  failed: "I couldn't finish: {reason}."
  # "if the tv is on, turn it off" with the tv off: done as asked, nothing failed
  condition_unmet: "Nothing to do: {state}."
  # a step with a time limit ("look for the keys for 10 seconds") still running at the end
  timed_out: "the time was up: I couldn't {step} within {duration}"
  habit_hint: "You can say '{habit}', then 'try again'."
  # a step a habit that is off would have guarded failed, and the habit's check holds now
  # ({seen}: what the check says, "a box is in my way"; {offer}: the habit's, "go round it")
  habit_offer: "{seen}. Shall I {offer}? (and from now on?)"
  habit_offer_again: "Please say yes, 'from now on' or no (or 'never mind')."
  habit_once: "OK, I'll {offer}."
  habit_offer_declined: "OK, I'll stop here."
  stopped: "Stopped."
  staying: "OK, I'll stay here."
  paused: "OK, I've stopped. Say 'continue' when I should go on."
  nothing_to_stop: "I'm not doing anything."
  nevermind: "OK, never mind."
  nothing_to_cancel: "There is nothing to cancel."
  busy_new_task: "I stopped what I was doing. I'll {plan}."
  startup_problems: "I skipped {count} skill file(s) I could not use: {details}"
  world_problem: "I can't get everywhere in this world: {details} (diagbt world check FILE shows its plan)"
  empty: "I can only follow instructions; that was empty."
  not_understood: "Sorry, I didn't understand '{text}'."
  no_question: "I haven't asked anything. Tell me what to do."
  too_long: "That is too long for me ({count} characters; at most {limit})."
  cant_run: "I can't run that: {reason}"
  cant_edit: "I can't change the plan that way: {reason}"
  cant_undo: "I can't undo that: {reason}"
  internal: "Something went wrong inside me ({what}); the details are in the log."
  tell_not_found: "I couldn't find {thing}"
  # a plan of checks only is a question ("is the tv on?"): its answer, a state from `states`
  answer_yes: "Yes, {state}."
  answer_no: "No, {state}."
  # "where are the keys?" ({state} from `states`: "the keys are on the shoe rack")
  where: "{state}."
  where_user: "you have {thing}"
  # "where is the kitchen?": the rooms it joins ({rooms}: where_room_door or a room)
  where_room: "{room} is next to {rooms}"
  where_room_door: "{room} (through {door})"
  where_door: "{door} is between {rooms}"
  # the room a taught "leave the room" leaves: the robot's room when the step runs
  here_room: "the room I'm in"
  where_what: "I can tell you where a thing is: name one, like 'where are the keys?'"
  already_back: "{thing} is already {where} {place}."
  back_from_user: "You have {thing}: I can't take things from a person."
  holding_nothing: "Nothing: my gripper is empty."
  nothing_to_put_down: "I'm not holding anything to put down."
  not_holding_it: "I'm not holding {thing}."
  # questions about the robot itself ("where are you?", "why did you stop?")
  where_robot: "I'm in {room}."
  where_robot_at: "I'm in {room}, at {place}."
  where_robot_unknown: "I'm not sure where I am: I'm between rooms."
  battery: "My battery is at {percent}%."
  sees: "I can see {things}."
  sees_nothing: "I can't see anything I know from here."
  why_done: "I didn't stop: I finished what you asked ({plan})."
  why_stopped: "You asked me to stop. Say 'undo' to carry on, or tell me what to do."
  # "did you do it?", "are you done?" once a task ended
  done_yes: "Yes, I finished what you asked ({plan})."
  done_no: "No, I couldn't finish: {reason}."
  # "did you pick up the cup?" with no task yet, or about steps the last task did not have
  did_nothing_yet: "No: I haven't done anything yet."
  not_in_last_task: "No, I didn't {plan} in my last task."
  # "what did you do?" once a task ended
  what_done: "I did what you asked: {plan}."
  things_there: "{things} {be} {where} {place}."
  devices_on: "{things} {be} on."
  nothing_on: "Nothing is on."
  things_open: "{things} {be} open."
  nothing_open: "Nothing is open."
  nothing_there: "I don't know of anything {where} {place}."

  # --- questions (Q&A templates) ---------------------------------------------------------
  which: "Which {about} do you mean: {choices}?"
  which_again: "I still don't know which one. Say {choices}, or a number."
  unknown_entity: "I don't know anything called '{word}'. Did you mean {choices}?"
  unknown_entity_none: "I don't know anything called '{word}'. Say another name, or 'no' to skip that step."
  dropped_step: "OK, I'll leave that step out."
  question_dropped: "OK, forget my question."
  abilities: "I can {abilities}. Tell me what to do, or teach me something new."
  # after `abilities`, the skills taught so far (their first example, as the robot says it)
  abilities_taught: "You taught me to {skills}."
  thanks: "You're welcome."
  joke: "I'm better at fetching things than at jokes. Tell me what to do."
  doing: "I'm working on this: {plan}."
  doing_nothing: "Nothing: I'm waiting for you to tell me what to do."
  greeting: "Hello! Tell me what to do, or ask 'what can you do'."
  wellbeing: "I'm fine, thank you, and ready to help. Tell me what to do."
  farewell: "Goodbye! To close the app, press ctrl+q (or type /quit)."
  # "what time is it?": the robot lives in the simulation, whose clock starts at 00:00
  time_now: "I only have the simulation's clock: {clock} since it started."
  identity: "I'm the robot of this home: you teach me by talking to me. Ask 'what can you do', or tell me what to do."
  needs_thing: "{verb} what? Say it again with the {kind} you mean."
  needs_number: "How long should I {verb}? Say it again with a time, like '{verb} 5 seconds'."
  what_to_do_with: "What should I do with {thing}? Say it again with what to do, like 'go to {thing}'."
  wrong_thing: "I can't {what}: that needs {need}. Say it again with the one you mean."
  nothing_left: "OK. That leaves nothing to do."
  cant_do: "I can't {what}. I can {abilities}. Shall I learn it? (say yes and teach me, or no)"
  holding_other: "I'm holding {held}. Shall I put {held:it} down first?"
  # the plan's own earlier step will have it in the gripper ("get the keys and the remote")
  holding_other_then: "I can hold one thing at a time, and I'll be holding {held} by then. Shall I put {held:it} down first?"
  unknown_place: "I don't know where {thing} is. Shall I look for {thing:it}?"
  statement_noted: "Thanks, I'll keep that in mind. I only act on a request, though: tell me what to do when you want something done."
  cannot_move_furniture: "I can't move {thing}: furniture is too heavy for me. I can go to it, or carry smaller things to and from it."
  empty_vessel: "I see {thing} is empty: shall I fill {thing:it} first?"
  yes_no: "Please say yes or no (or 'never mind')."
  # the skills taught, and forgetting one ({skill}: its description, "tidy up an object")
  skills_taught: "You taught me to {skills}. Say 'forget how to ...' and I'll forget one."
  skills_none: "You haven't taught me anything yet: ask me to do something I can't, and I'll ask you how."
  forget_ask: "Shall I forget how to {skill}? (yes or no)"
  forgot: "OK, I've forgotten how to {skill}."
  forget_kept: "OK, I still know how to {skill}."
  forget_unknown: "Nobody taught me to {what}, so there is nothing to forget."
  forget_in_use: "I can't forget how to {skill}: I need it to {users}. Make me forget that first."
  forget_failed: "I couldn't forget how to {skill}: {reason}"
  wont_then: "OK, I won't {what}."
  did_you_mean_verb: "Did you mean '{text}'? (yes or no)"

  # --- repairs said with no question ----------------------------------------------------
  already_holding: "I already have {thing}."
  # a step that sets a state (`sets:` in skills/primitives.yaml) the thing shows already
  already_state: "{thing} is already {state}."
  already_states: "{thing} are already {state}."

  # --- teaching (Algorithm 2) -------------------------------------------------------------
  teach_again: "OK. How should I {what}? Tell me the steps; say 'done' when finished."
  relearn_offer: "That was part of '{skill}', which you taught me. Shall I learn another way to {what}? (yes or no)"
  relearn_declined: "OK, I'll keep it as it is."
  teach_start: "I don't know how to {what} yet. What should I do first? (tell me the steps; say 'done' when finished)"
  teach_nested: "I don't know how to {what} either. What are its steps? (say 'done' when finished)"
  teach_more: "OK. What next? (say 'done' when that's all)"
  teach_known: "I already know how to {what}: just ask me."
  teach_what: "What should I learn? Say it with the task, like 'let me teach you how to make tea'."
  teach_need_step: "I need at least one step. Tell me what to do first, or say 'never mind'."
  teach_too_deep: "That's too many new things at once. Say that step another way, 'skip' it, or 'never mind'."
  teach_step_unclear: "I didn't understand the step '{text}'. Say it another way, or 'skip'."
  teach_took_back: "OK, I took back '{step}'. What next? (say 'done' when that's all)"
  teach_self_step: "'{text}' is what you are teaching me, so it can't be one of its own steps. Tell me what to do instead, or 'skip' it."
  teach_step_ambiguous: "In '{text}': {question} Say the step again with the one you mean."
  teach_readback: "To {what}, I'll: {steps}. Is that right?"
  teach_which_step: "Which step is wrong? Say its number, or 'step N is ...', or 'never mind'."
  teach_step_again: "What should step {number} be instead?"
  teach_step_now: "Step {number} is now: {step}."
  teach_no_such_step: "There is no step {number}; I have {count}."
  teach_skipped: "OK, I'll leave out '{step}'. Back to {parent}: what next? (say 'done' when that's all)"
  teach_back_in: "Now I know how to {what}. Back to {parent}: what next? (say 'done' when that's all)"
  teach_similar: "That sounds like {other}, which I already know. Shall I remember '{phrase}' as another way to say it?"
  teach_synonym_saved: "OK, '{phrase}' now means {other}."
  teach_saved: "Thanks, now I know how to {what}."
  teach_cancelled: "OK, I won't learn that now."
  teach_dont_know: "That's all right. Say 'done' if the steps so far are all, tell me another one, or say 'never mind'."
  teach_abilities: "I can {abilities}. Tell me the steps with those; say 'done' when that's all."
  teach_save_failed: "I couldn't save that skill: {reason}. Fix that and say yes to try again, or 'never mind' to forget it."
  teach_saved_as: "Thanks, now I know how to {what}. I kept it as '{name}': {reason}. I left that file as it is."

  # --- live edits (the merger) ----------------------------------------------------------
  edit_append: "OK, after that I'll {plan}."
  edit_insert: "OK, first I'll {plan}."
  edit_contrast: "OK, if that fails I'll {plan}."
  edit_parallel: "OK, I'll {plan} at the same time."
  edit_correct: "OK, {new} instead of {old}."
  edit_drop: "OK, I won't {plan}."
  drop_none: "My plan has nothing about {thing}."
  drop_all: "OK, I won't {plan}. That leaves nothing to do, so I stopped."
  drop_idle: "I'm not doing anything, so there is nothing to leave out."
  edit_correct_none: "I don't see what to change to {new}."
  habit_on: "OK, I'll {habit} from now on."
  habit_on_running: "OK, I'll {habit} from now on, starting with this trip."
  habit_off: "OK, I'll stop {habit_ing}."
  habit_in_skill: "I {habit} from now on"
  habit_not_on: "I wasn't {habit_ing}."
  undo: "Undone (it was: {what})."
  edit_nothing_running: "There's nothing running for that to change. Tell me the whole task, like 'look for the keys; if you can't find them, tell me'."
  nothing_to_undo: "There is nothing to undo."
  resumed: "OK, carrying on: I'll {plan}."
  still_going: "I haven't stopped: I'm working on this: {plan}."
  nothing_to_resume: "I haven't stopped anything to carry on with. Tell me what to do."
  nothing_to_repeat: "There is nothing to try again yet. Tell me what to do."

# How the robot lists what it can do (for "I can't fly. I can ...").
abilities:
  - go to places and leave rooms
  - pick up and put down things
  - open and close doors
  - switch things on and off
  - look for things
  - tell you what I see
  - say things
  - charge myself

words:
  yes: [yes, y, yeah, yep, sure, ok, okay, please, please do, right, correct, "that's right", do it, go ahead, yes please]
  no: [no, n, nope, "no thanks", "don't", wrong, "not that"]
  done: [done, "that's it", "thats it", "that is it", "that's all", "that is all", no, nothing, "no more", finished, "i'm done", end, "nothing else", "no, that's it"]
  skip: [skip, skip it, skip that, leave it out]
  # in an answer to "Shall I go round it? (and from now on?)": the habit too, or this once
  # ("yes, from now on", "always"; "just this once"), found anywhere in the answer
  from_now_on: ["from now on", always, "every time", "each time", "all the time",
                "in future", "in the future", "from now"]
  just_once: [once, "this once", "just this once", "only this time", "just this time",
              "this time", "not from now on", "not always", "only now", "just now"]
  # while teaching: no step, and no skill to learn either
  dont_know: ["i don't know", "i do not know", "don't know", "dont know", "i dont know", "no idea",
              "i have no idea", "not sure", "i'm not sure", "im not sure", "i am not sure", dunno,
              "i dunno", "no clue", "i have no clue"]
  nevermind: ["never mind", nevermind, cancel, "forget it", "forget about it", abort, "cancel that"]
  abilities: ["what can you do", "what do you know", "what can you do for me", help, "help me",
              "what are you able to do", "what do you do", "what do you know how to do"]
  # a question about where a thing is: answered from what the robot knows, not a task
  where: ["where is", "where are", "where's", "wheres", "where did you put", "where can i find",
          "where did i leave", "where did i put", "tell me where", "can you tell me where",
          "could you tell me where", "do you know where", "any idea where", "have you seen",
          "where did you see", "where have you seen", "where did you last see",
          # slips of the keys in the question word: "hwere is my phone" asks where, teaches nothing
          "hwere is", "hwere are", "wehre is", "wehre are", "whre is", "whre are", "wher is",
          "wher are", "whee is", "whers", "where si", "wheres is"]
  # what the robot holds, and what lies on or in a place (answered, not tasks)
  holding_question: ["what are you holding", "what do you have", "what have you got",
                     "are you holding anything", "what's in your hand", "what is in your hand",
                     "what are you holding now", "what are you holding right now",
                     "what do you have now", "what have you got now",
                     "what are you carrying", "what's in your gripper", "what is in your gripper",
                     "are you carrying anything", "are you holding something",
                     "are you carrying something", "do you have anything",
                     "do you have something", "have you got anything", "is your gripper empty",
                     "what are you carrying now", "is your hand empty"]
  what_is_on: ["what is on", "what's on", "what is in", "what's in", "what is inside",
               "what's inside", "what lies on", "what is there on", "what do you see on",
               "is anything on", "is there anything on", "is anything in",
               "is there anything in", "anything on", "what do we have in",
               "tell me what is on", "tell me what's on", "tell me what is in",
               "tell me what's in", "can you tell me what is on", "can you tell me what is in"]
  # whether any device is on: "is anything on?" is answered from the devices
  anything_on: ["is anything on", "is anything still on", "is anything switched on",
                "is something on", "is there anything on", "are any devices on",
                "did i leave anything on", "is everything off", "is everything switched off",
                "what is on", "what's on", "what is switched on", "which devices are on"]
  # whether any door or container is open: "is anything open?" is answered from them
  anything_open: ["is anything open", "is anything still open", "is something open",
                  "is there anything open", "did i leave anything open", "is everything closed",
                  "is everything shut", "what is open", "what's open", "which doors are open",
                  "are any doors open", "is any door open"]
  greeting: [hi, hello, hey, "hi there", "hello there", "hey there", "hi robot", "hello robot",
             "hey robot", "good morning", "good afternoon", "good evening", "are you there",
             "you there", "anybody there", "anyone there"]
  # a joke is told ("tell me a joke"), not said as words: elsewhere "tell me X" says X
  joke: ["tell me a joke", "tell a joke", "say something funny", "make me laugh",
         "do you know any jokes", "know any jokes", "can you tell me a joke",
         "could you tell me a joke", "would you tell me a joke", "please tell me a joke",
         "tell me a joke please", "tell me another joke", "tell me another one",
         "tell us a joke", "tell me a funny joke", "tell me something funny",
         "do you know a joke", "say a joke", "got any jokes", "another joke"]
  wellbeing: ["how are you", "how are you doing", "how's it going", "how is it going",
              "are you ok", "are you okay", "are you alright", "are you all right", "you ok",
              "how do you feel"]
  farewell: [bye, goodbye, "good bye", "bye bye", "see you", "see you later", "see ya",
             "good night", "goodnight", "that's all for now", "that is all for now", quit,
             exit, "i'm leaving", "i am leaving"]
  time_question: ["what time is it", "what's the time", "what is the time", "whats the time",
                  "do you know the time", "do you know what time it is", "have you got the time",
                  "what's the time now", "what time is it now", "how late is it"]
  identity: ["who are you", "what are you", "what is your name", "what's your name",
             "whats your name", "do you have a name", "what should i call you"]
  thanks: [thanks, "thank you", "thanks a lot", "thank you very much", great, "good job",
           "well done", nice, cool, perfect]
  # questions about the robot itself (answered, not tasks)
  where_robot: ["where are you", "where are you now", "where are you right now", "where're you",
                "where r u", "where are you at", "which room are you in", "what room are you in"]
  battery_question: ["how is your battery", "how's your battery", "what is your battery",
                     "what's your battery", "how much battery", "battery level", "your battery",
                     "how much charge", "how charged are you", "is your battery low",
                     "do you need charging", "do you need to charge", "check the battery",
                     "check your battery"]
  see_question: ["what do you see", "what can you see", "what do you see now",
                 "what can you see now", "what is in sight", "what's in sight",
                 "what are you looking at", "do you see anything", "can you see anything",
                 "tell me what you see", "tell me what you can see", "describe what you see"]
  # of those, the ones that are a step (report_seen) when said in a lesson: a step of
  # the lesson, not a question answered at once
  see_step: ["tell me what you see", "tell me what you can see", "describe what you see"]
  why_question: ["why did you stop", "why did you fail", "why did that fail", "why did it fail",
                 "what happened", "what went wrong", "why didn't you finish",
                 "why did you not finish", "why couldn't you finish", "why couldn't you do it",
                 "why did you give up", "why are you not moving", "why aren't you moving",
                 "why did you stop moving", "why", "what's wrong", "what is wrong"]
  # how a yes/no question starts: one not understood is not a task to learn ("is it
  # raining?", "do you like music?")
  yes_no_question: [is, are, am, was, were, does, did, "do you", "do i", "do we", "do they",
                    "don't you", "have you", "has", "is there", "are there"]
  # whether the last task got done (answered from how it ended)
  done_question: ["did you do it", "did you do that", "did it work", "did that work",
                  "are you done", "are you finished", "have you finished", "did you finish",
                  "is it done", "is that done", "did you manage", "did you manage it",
                  "have you done it", "are you done yet", "did it go well"]
  # "close the door behind you": the last door on the way there, never a question
  behind: ["behind you", "behind yourself", "after you"]
  # a thing named this way that nobody knows ("get some air", "take a nap") is no thing
  # to ask about: with no near name the step is offered to be learned ("get the unicorn"
  # still asks what the unicorn is)
  indefinite: [a, an, some, any]
  # "where is it?": the last thing talked about (a plan's, or one a question was about)
  it: [it]
  # after a drive, the room the robot came from (without one: "go to you", like "come back")
  go_back: ["go back", "go back there", "head back", "drive back", "go back where you were",
            "go back to where you were", "go back where you came from",
            "go back to where you came from"]
  # steps whose "the room" in a lesson is the room the robot is in when the step runs
  # (their world behaviour reads the argument "{here:room}"), not a question
  here_room_steps: [leave_room]
  # "leave the room": among rooms, the one the plan has the robot in then, not a choice
  # among the rooms whose names end in "room"; "go to the room" is still asked
  # A place no world names that is the floor of a room: "put the cup on the floor" puts it
  # down in the room ("I'll put the cup down in the kitchen"), never on a thing
  floor: ["the floor", "floor", "the ground", "ground", "the carpet", "the rug"]
  # "bring me everything on the kitchen table": these words and a place are the things
  # the robot knows to be there, not every thing in the home
  everything_at: ["everything", "all the things", "all things", "all of the things",
                  "every thing", "all the stuff", "the stuff", "all the objects",
                  "the things", "whatever is", "whatever's"]
  this_room: ["the room", "this room", "the current room", "the room you are in",
              "the room you're in"]
  # "let me teach you how to make tea": a lesson of what follows ("make tea"), begun at
  # once
  teach_intro: ["let me teach you how to", "let me teach you to", "let me show you how to",
                "i want to teach you how to", "i want to teach you to", "i will teach you how to",
                "i will teach you to", "i'll teach you how to", "i'll teach you to",
                "i am going to teach you how to", "i'm going to teach you how to",
                "teach you how to", "learn how to", "learn to", "here is how to",
                "here's how to", "this is how to"]
  # "did you close them?": a question about the last task when the rest is one of its
  # steps, never that step done again; answered as "did you do it?"
  did_you: ["did you", "have you", "were you able to"]
  what_done_question: ["what did you do", "what did you just do", "what have you done",
                       "what did you do just now", "tell me what you did"]
  # "are you charging?": these and a word in -ing ask what it is doing (a question,
  # never the task "charge")
  # what the robot was taught (answered, not a task), and forgetting a taught skill
  skills_question: ["what have you learned", "what have you learnt", "what did i teach you",
                    "what have i taught you", "what skills do you know", "what skills do you have",
                    "which skills do you know", "which skills do you have", "list your skills",
                    "list the skills", "list skills", "show me your skills", "show your skills",
                    "what are your skills", "what skills have you learned",
                    "what have you learned so far", "what did you learn",
                    "what did i teach you so far"]
  # "forget how to make coffee" is always about a skill; "forget make coffee" only when
  # the rest is a taught skill (else "forget the cup" drops the cup from the plan)
  forget_skill: ["forget how to", "unlearn", "unlearn how to", "forget the skill",
                 "forget your skill", "delete the skill", "remove the skill",
                 "please forget how to", "you can forget how to", "stop knowing how to"]
  forget: [forget, "forget about", "please forget"]
  doing_asked: ["are you", "were you"]
  # -ing words after `doing_asked` that are states, not what the robot is doing: "are you
  # holding the cup?" is a yes/no question about the gripper
  doing_states: [holding, carrying, having]
  doing: ["what are you doing", "what are you up to", "what are you working on",
          "what's going on", "what is going on", "status", "are you busy", "what's happening"]

# How a plan is said back ("I'll open the bedroom door and go to the bedroom."). One
# template per leaf; {arg} is the display name of the argument's entity (or its text).
steps:
  go_to: "go to {target}"
  leave_room: "leave {room}"
  pick: "pick up {object}"
  place: "put {object} on {target}"
  place_into: "put {object} in {target}"  # a container or a room (the fridge, the kitchen)
  give: "give you {object}"
  open: "open {target}"
  close: "close {target}"
  switch_on: "switch on {target}"
  switch_off: "switch off {target}"
  look_for: "look for {object}"
  say: "say '{text}'"
  wait: "wait {duration}"
  charge: "charge my battery"
  avoid_obstacle: "get round the obstacle"
  report_seen: "tell you what I see"
  fill: "fill {object} with water"
  pour: "pour {object} into {target}"
  empty: "empty {object}"
  boil: "boil {object}"
  throw_away: "throw away {object}"
  water: "water {target}"
  wipe: "wipe {target}"
  wash: "wash {object}"
  is_full: "check {object} holds something"
  is_hot: "check {object} is hot"
  is_clean: "check {target} is clean"
  in_room: "check I'm in {room}"
  near: "check I'm at {target}"
  holding: "check I'm holding {object}"
  is_visible: "check I can see {object}"
  knows_location: "check I know where {object} is"
  is_open: "check {target} is open"
  is_on: "check {target} is on"
  object_on: "check {object} is on {target}"
  object_on_into: "check {object} is in {target}"  # "check the apple is in the fridge"
  battery_low: "check the battery"
  obstacle_ahead: "check for an obstacle"
  _skill: "{name} {args}"
  _guarded: "{step} (avoiding obstacles)"
  _fallback: "{first}, or else {rest}"
  _parallel: "{first} and at the same time {rest}"
  _while: "{first} while {rest}"
  _each_room: "go to each room"
  _search: "look for {object} in every room"
  _for_each: "{step}, for each of {set}"   # a for_each over another set
  _item: "it"   # a loop's current item ({room}) in a step of its loop
  _when: "{then} if {state}"   # when(C, X): X if C holds, otherwise nothing to do
  _if_else: "{then} if {state}, otherwise {otherwise}"   # if_then_else(C, X, Y)
  _check_step: "I {step}"   # a condition with no state phrase, in "X if I ..."
  _repeat: "{step} {times} times"
  _retry: "{step} (up to {attempts} tries)"
  _until: "{step} until {state} (up to {attempts} tries)"
  _while_loop: "{step}, again and again while {state}"   # while_do_else: a loop
  _wait_while: "wait while {state}"   # a while loop of a wait only
  _wait_until: "wait until {state}"  # retry(sequence(wait, check)): {seconds}, {attempts}
  _timeout: "{step} within {duration}"  # {seconds}: the number alone

# A check said as a state, [when it holds, when it does not]: a plan that starts with
# checks is said "open the fridge if the fridge is not open", a parallel one "look for
# the keys while my battery is not low".
states:
  in_room: ["I'm in {room}", "I'm not in {room}"]
  near: ["I'm at {target}", "I'm not at {target}"]
  holding: ["I'm holding {object}", "I'm not holding {object}"]
  is_visible: ["I can see {object}", "I can't see {object}"]
  knows_location: ["I know where {object} is", "I don't know where {object} is"]
  is_open: ["{target} is open", "{target} is not open"]
  is_on: ["{target} is on", "{target} is off"]
  object_on: ["{object} is on {target}", "{object} is not on {target}"]
  object_on_into: ["{object} is in {target}", "{object} is not in {target}"]
  battery_low: ["my battery is low", "my battery is not low"]
  obstacle_ahead: ["something is in my way", "nothing is in my way"]
  is_full: ["{object} holds something", "{object} is empty"]
  is_hot: ["{object} is hot", "{object} is not hot"]
  is_clean: ["{target} is clean", "{target} is dirty"]

# Verbs the robot must be taught before it acts on them, even when a primitive's texts
# are near them in meaning (e.g. [find]). None today: "find" is not a synonym of
# `look_for` (skills/primitives.yaml), so the language layer already calls it type B.
learn_first: []

# Number agreement in `phrases`, `steps` and `states` (as in templates.yaml): a verb right
# after {a placeholder} that names a plural thing takes the plural form ("the keys are on
# the shoe rack", "I know where the keys are"); {a placeholder:it} is the pronoun for it
# ("Shall I put them down first?").
agreement:
  verbs: {is: are, was: were}
  pronouns: {it: them}
  plural_endings: [s]
  singular_endings: [ss, us, is]

# Regular expressions over a message (lower case, punctuation dropped), by what they find.
patterns:
  # something told, not asked for: acknowledged, never planned
  statement:
    - '^(?:i|we) (?:like|love|prefer|enjoy|hate|usually|always|never|often|sometimes)\b'
    - '^(?:my|our) (?:favou?rite|usual)\b'
    - '^[a-z ]+ (?:is|are) (?:preferred|my favou?rite|our favou?rite|the best|great|nice|lovely|delicious)\b'
    - '^(?:the|a|an|my|our) [a-z ]+ (?:needs|need|gets|get|likes|like) [a-z ]+ (?:every|on|each|twice|once|at)\b'
    - '^(?:the|a|an|my|our) [a-z]+ is in the [a-z ]+$'
    - '^(?:good (?:morning|afternoon|evening|night)|hello|hi|hey)(?: robot| there)?$'
    - '^i love (?:this|you|my)\b'
  # a request even so ("i like it when you ..." is told; "can you" asks)
  request:
    - '\b(?:can|could|would|will) you\b'
    - '\bplease\b'
  # verbs that would carry their object: furniture named right after is refused
  moves_furniture:
    - '^(?:move|push|pull|drag|shift|carry|lift|pick up|throw|throw out|toss|bring me|bring|put|place|slide) (?:the |my |that |this |your |our )?'
