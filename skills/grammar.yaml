# How instructions are split into clauses and connectives (diagbt_tui/language/parser.py).
#
# Extend this file, not the code: every rule is a regular expression over the normalised
# instruction (lower case, contractions expanded, one space after each , ; : . ! ?) with
# named groups. Rules are tried IN ORDER on a span; the first one that matches builds its
# `op` from its groups, and each group is parsed again with the same rules.
#
#   groups: a, b = steps; cond = a check (parsed in the "check" role); n = a count or
#           seconds; unit = the time word after n (minutes and hours become seconds, see
#           the words lists `seconds`, `minutes`, `hours`); type = a node type (explicit
#           descriptions); rest = children text.
#           In an if or unless rule, b is the rest of the plan after the guarded step.
#           each_thing: things = a list of things, steps = the steps said before them, each
#           done to each thing ("switch on and off the tv and the stove"), tail = words of
#           the last step said after them ("take the keys and the remote to the couch"),
#           them = a step after them said of them ("... and take them to the couch"),
#           particles = particles after them, each with the verb of steps ("switch the tv
#           and the stove on and off"); c = the rest of the plan after them.
#   parts:  the order of the steps in the tree (default: a, b).
#   roles:  the roles a rule applies in ("do" = a step, "check" = inside a condition).
#   ops:    same (strip words), sequence, fallback, parallel, if, unless, if_else,
#           until, wait_until, while (a, then cond: a loop when cond is a check, else
#           parallel), wait_while, repeat, retry, timeout, check, explicit, ensure,
#           shared_state, for_time, after_time, each_thing, join (groups a and b read
#           as one step), go_first (go to the `thing` group, then a) (see understand.py
#           docstring).

limits:
  max_chars: 2000          # longer input is refused with a message saying so
  max_clauses: 12          # more steps than this in one instruction are refused
  max_elements: 8          # candidate enumeration only on trees with at most 8 leaves
  max_candidates: 24       # cap on the trees the combiner compares
  until_attempts: 10       # "keep X until Y" = retry(sequence(X, Y), attempts=10)
  until_wait_seconds: 3    # "wait until Y" = retry(sequence(wait 3 s, Y), attempts=10)
  # "while Y, X" = while_do_else(Y, keep_running_until_failure(sequence(X, wait 2 s)),
  # always_success): X again and again, a pause between (one "hello" per 2 s, not per tick)
  while_pause_seconds: 2

grounding:
  similarity_threshold: 0.62   # below this a clause is "not understood" (type B)
  alternative_margin: 0.04     # embedding runners-up within this margin become candidates
  # a reading by similarity below `sure_similarity` must beat the best other skill by
  # `lookalike_margin`, else the verb is unknown ("clean the plate" is 0.799 like is_clean
  # and 0.796 like wash: a lookalike); measured in docs/benchmarks.md
  lookalike_margin: 0.03
  sure_similarity: 0.8

# A first step that only names a thing of one of these kinds means this skill:
# "kitchen" alone is "go to the kitchen" (a name has no verb to compare by similarity).
bare_names: {room: go_to}

# Sentences are split here; each sentence is a step of the top sequence.
sentence_split: '(?<=[.!?;])\s+'
# A sentence starting with one of these continues the previous one (". Otherwise, ...").
sentence_joiners: ['otherwise', 'or else', 'else', 'if not', 'if that fails', 'if it fails',
                    'repeat this', 'repeat that', 'repeat it', 'repeat all that', 'repeat these steps']
# A sentence starting with one of these that is only a check waits for its step: the next
# sentence continues it ("If the door is closed. Open it." reads "if the door is closed, open it").
sentence_conditions: ['if', 'when', 'whenever', 'in case', 'as soon as', 'unless', 'only if']
# A sentence that is only one of these is no step: "Go to the kitchen. Thanks!" is
# go_to(kitchen), and "Hello robot! Bring me the remote." only brings the remote
sentence_fillers: [thanks, thank you, thanks a lot, thank you very much, many thanks, cheers,
                   please, thx, ty, ta, thanks robot, thank you robot, ok, okay, great,
                   hello, hi, hey, hello robot, hi robot, hey robot, hello there, hi there,
                   hey there, good morning, good evening, good afternoon, robot]

# Words replaced before parsing (whole words, in order).
rewrites:
  "can't": "can not"
  "cannot": "can not"
  "won't": "will not"
  "n't": " not"
  "'re": " are"
  "'m": " am"
  "'ll": " will"
  "'ve": " have"
  "'d like": " would like"
  # "the door's closed" is "the door is closed" (before the possessive 's goes)
  "'s closed": " is closed"
  "'s open": " is open"
  "'s shut": " is shut"
  "'s on": " is on"
  "'s off": " is off"
  "'s low": " is low"
  "'s": ""
  "&": " and "
  "afterwards": "after that"
  # halves of a time unit, before numbers are read ("within half a minute")
  "half a minute": "30 seconds"
  "half an hour": "30 minutes"
  # "..., and tell me when you are done": a last step that says so
  "tell me when you are done": "say i am done"
  "tell me when you are finished": "say i am done"
  "tell me when you have finished": "say i am done"
  "let me know when you are done": "say i am done"
  "let me know when you are finished": "say i am done"
  "let me know when you have finished": "say i am done"
  # "tell me if the tv is on" asks a question: a check the session answers once it ran
  # ("No, the tv is off."); "let me know when the tv is on" waits for it (then "Done.")
  "tell me if": "check if"
  "tell me whether": "check whether"
  "let me know if": "check if"
  "let me know whether": "check whether"
  # "check on the stove" is checking the stove, not a check at a place
  "check on": "check"
  "tell me when the": "wait until the"
  "let me know when the": "wait until the"
  # "switch on the stove and tell me when it is on" waits for the stove, then says so
  "tell me when it": "wait until it"
  "let me know when it": "wait until it"
  "tell me when they": "wait until they"
  "let me know when they": "wait until they"
  # common slips that are words themselves (a misspelled verb gets "Did you mean"):
  # "turn of the tv" and "switch of the tv" switch it off
  "goto": "go to"
  "turn of": "turn off"
  "switch of": "switch off"
  "shut of": "shut off"
  "power of": "power off"
  # "until you find them": until it sees them
  "until you find": "until you see"
  "until you have found": "until you see"
  "till you find": "until you see"
  # stopping at a place on the way is going there ("stop at the couch" = go_to(couch))
  "stop at": "go to"
  "stop by": "go to"
  # leaving "here" is leaving the room the robot is in ("get out of here")
  "get out of here": "get out of this room"
  "go out of here": "go out of this room"
  # going next to a place is going there ("go near the couch" = go_to(couch))
  "go near": "go to"
  "go close to": "go to"
  "go next to": "go to"
  "get close to": "go to"
  # a robot rests at its dock ("go to sleep" = charge)
  "go to sleep": "charge"
  "go and rest": "charge"
  # a length of time said without a number ("pause for a moment", "wait a bit")
  "a moment": "2 seconds"
  "a few seconds": "5 seconds"
  "a few minutes": "3 minutes"
  # "a bit" is a time only after a step that waits: "move a bit" is no wait of 5 seconds
  "for a bit": "for 5 seconds"
  "wait a bit": "wait 5 seconds"
  "pause a bit": "pause 5 seconds"
  "stay a bit": "stay 5 seconds"
  "hold on a bit": "hold on 5 seconds"
  "hang on a bit": "hang on 5 seconds"
  "stand by a bit": "stand by 5 seconds"
  "wait here a bit": "wait here 5 seconds"
  "wait there a bit": "wait there 5 seconds"
  "stay here a bit": "stay here 5 seconds"
  "a little while": "10 seconds"
  "a while": "30 seconds"

numbers: {one: 1, once: 1, two: 2, twice: 2, three: 3, thrice: 3, four: 4, five: 5, six: 6,
          seven: 7, eight: 8, nine: 9, ten: 10, eleven: 11, twelve: 12, fifteen: 15,
          twenty: 20, thirty: 30, sixty: 60, a: 1, an: 1}

# Negation inside a check: removed, and the condition is inverted.
negations: ['not', 'no longer', 'never']
# A step that starts with these is a prohibition: never turned into its opposite.
prohibitions: ['do not', 'not', 'never', 'dont']
# Words that mean the opposite of a condition's word: "the door is closed" = not open.
antonyms: {closed: open, shut: open, 'off': 'on', invisible: visible, unknown: known}

# A state said before a name ("the open door", "the switched-on tv"): never part of the
# thing's name; the state it asks for (as the world reports it: a door or container is
# open or closed, a device on or off) lets the dialogue pick among several that fit.
state_words: {open: open, opened: open, closed: closed, shut: closed, switched on: 'on',
              turned on: 'on', running: 'on', switched off: 'off', turned off: 'off'}

# The check a state word stands for when it picks among several things: "close the open
# doors" closes each door only if it is open. [condition, its parameter, holds when true]
state_checks:
  open: [is_open, target, true]
  closed: [is_open, target, false]
  'on': [is_on, target, true]
  'off': [is_on, target, false]

# What "check the stove" checks, by the kinds a thing has (the first listed that it has):
# a state of `state_checks`, never a guess by meaning: "check the bedroom door and the
# fridge" checks that each is closed.
thing_states: {device: 'on', door: open, container: open}

# The state a change ends in: "wait for the fridge to close" waits until it is closed.
changes: {open: open, be opened: open, close: closed, be closed: closed, shut: closed,
          be shut: closed}

# "make sure the fridge is closed": closed already, or close it -- fallback(check, step).
# The state after "is"/"are" picks the step ({thing}: the words before it); a state not
# listed here stays a plain check ("make sure the battery is ok").
ensure_steps: {open: 'open {thing}', opened: 'open {thing}', closed: 'close {thing}',
               shut: 'close {thing}', 'on': 'switch on {thing}', 'off': 'switch off {thing}',
               switched on: 'switch on {thing}', turned on: 'switch on {thing}',
               switched off: 'switch off {thing}', turned off: 'switch off {thing}'}

# The step that undoes one, for "X for 10 seconds" (a regex over the step, its
# replacement): the first that matches is used; a step none matches has no undo.
undo_steps:
  - ['^(switch|turn|put) on\b', '\1 off']
  - ['^(switch|turn|put) off\b', '\1 on']
  - ['^(switch|turn) (.+) on$', '\1 \2 off']
  - ['^(switch|turn) (.+) off$', '\1 \2 on']
  - ['^open\b', 'close']
  - ['^close\b', 'open']

# Words the grounding treats specially when it looks for the things a clause names.
words:
  determiners: [the, a, an, my, your, our, his, her, their, this, that, these, those, some, any]
  pronouns: [it, them, this, that, this one, that one, one]
  # Before a name these mean all that fit ("close all the doors", "every door"), as a
  # plural does ("the doors"): one step for each ("every room": each room of the world).
  quantifiers: [all, every, each, both]
  # Words spelled as the plural of a name that name something else: "my glasses" are
  # spectacles, not every drinking glass (the cup's alias); unknown unless a world names them.
  not_plurals: [glasses, spectacles, clothes, pants, trousers, shorts, scissors, papers]
  # All the things a step can take: "switch everything off" is each device.
  everything: [everything]
  # A pronoun that takes all the things the step before was about ("close them").
  plural_pronouns: [them]
  # After a guarded step, the steps that say one of these are about what it handled and
  # are guarded with it: "if you see the remote pick it up, then give it to me" gives it
  # only if it saw it ("..., then go to the kitchen" goes on either way).
  back_references: [it, them, this one, that one]
  particles: ['on', 'off', 'up', 'down', 'out', 'in', 'over', 'away', 'back', 'around']
  minutes: [minute, minutes, min, mins]
  seconds: [second, seconds, sec, secs]
  hours: [hour, hours, hr, hrs]
  # A place no thing fills is the user's when the step says one of these ("come back",
  # "come here"); a parameter that cannot take the user stays a question ("put it back").
  user_place: [back, here]
  # The robot itself, as the user calls it: never an entity of the world.
  robot: [you, yourself, your, robot]
  # A name's head noun comes before these: "door to the living room" is a door.
  prepositions: [to, of, in, on, for, with, from, at, by]
  # Not content: left-over words that never make a thing unknown.
  stop: [to, 'on', in, into, onto, at, of, for, from, with, by, up, down, 'off', over, under, and,
         please, now, again, then, there, here, yourself, you, is, are, be, am, was, can, do,
         does, will, should, would, could, if, when, back, out, around, away, all, way,
         somewhere, thing, something, room, seconds, second, minute, minutes, moment, times,
         time, more, some, very, just, also, too, its, it, top, inside, front, next, near]
  # A step naming one of these reaches beyond the room the robot is in ("look everywhere
  # for the keys", "search the whole house for the remote"): it never grounds to a skill
  # with `scope: room` (one that acts in the current room only, like look_for); with no
  # other reading it is not understood, so the robot asks to be taught.
  beyond_room: [everywhere, all over, throughout the house, whole house, whole home,
                whole apartment, whole flat, whole place, entire house, entire home,
                entire apartment, entire flat, every room, each room, all rooms,
                all the rooms, other rooms, every corner, all around the house]
  # Verbs that carry a thing to a place, and the words that place starts with: "take
  # the keys and the remote to the couch" takes each of them there (things_to_one_place).
  carry_verbs: [take, bring, carry, put, place, set, move, leave, drop, lay, get, fetch]
  destinations: [to, into, onto, 'on', in, inside, over to, on top of]
  # A word and the same word with one of these before it are opposites, however near
  # their meanings embed: "lock" never grounds to open by its synonym "unlock".
  negating_prefixes: [un, dis]
  # Words before a thing that say near it, not on or in it: a parameter that takes the
  # thing itself (place's target, not go_to's place) is never filled after them: "put the
  # cup next to the plate" is said to be no placement, and the cup stays where it is.
  not_on: [next to, beside, near, close to, alongside, behind, under, underneath, beneath,
           below, in front of, to the left of, to the right of, left of, right of]
  # Words a step starts with (rules use them as {words:verbs}).
  verbs: [go, come, head, drive, move, walk, return, pick, take, grab, get, fetch, bring,
          carry, put, place, set, leave, drop, give, hand, open, close, shut, switch, turn,
          look, search, scan, say, tell, announce, wait, charge, avoid, stop, find, clean,
          check, make, keep, try, sit, park]
  # Steps a time said after them belongs to: "wait for 10 seconds" is how long to wait,
  # "say hello for 10 seconds" what to say (for_a_time leaves them as they are).
  timed_steps: [wait, pause, hold on, hang on, stand by, stay, sit tight, sleep, idle, remain,
                say, tell, speak, announce, shout, report, notify, inform]
  # Steps that end by themselves (a search): a time said after them is how long they may
  # take, "look for the keys for 10 seconds" is timeout(look_for(keys), 10), not a look
  # followed by a wait
  bounded_steps: [look for, look around, search, scan, hunt for, seek, check for]
  # A step of a skill that acts where the robot is (`scope` room or here) naming a place
  # besides its arguments ("look for the keys in the kitchen", "wait on the couch for a
  # minute") goes there first with this skill and parameter: go_to(target: kitchen).
  room_step: [go_to, target]
  # "wait until the tv is on" waits with this skill and parameter, `until_wait_seconds` at
  # a time, and checks again: retry(sequence(wait(seconds: 3), is_on(tv)), attempts=10).
  wait_step: [wait, seconds]

# Words that say "this is a check", stripped when a check starts with them.
check_fillers: ['you can', 'you are', 'you', 'there is', 'there are', 'it is']

# Where a list of things or of steps is cut into items (each_thing): "the keys, the book
# and the remote", "switch on and off".
list_split: '\s*(?:,\s*and then|,\s*then|\band then\b|\bthen\b|,\s*and also|\band also\b|,\s*as well as|\bas well as\b|,\s*and|\band\b|,)\s*'

# Explicit tree descriptions: words removed from the children text before splitting it.
explicit_fillers:
  - '^\s*(?:controller )?node\b'
  - '\bthe choose\b'
  - '\bas (?:its |the )?(?:child(?:ren)?|child nodes|nodes|sub ?nodes)\b'
  - '\b(?:that|which) (?:contains|has|holds|includes)\b'
  - '\b(?:with|containing|including|contains)\b'
  - '\b(?:add|insert|put|attach|append)(?: the| its)?\b'
  - '\b(?:two|three|four|five|\d+) (?:children|child nodes|nodes|steps)\b'
  - '\b(?:child nodes|children|child node|child|nodes)\b'
  - '\b(?:actions?|conditions?)(?: nodes?)?\b'
  - '\ba (?:condition|action) node\b'
  - '\bin (?:this |that )?order\b'
  - '\bat the same time\b'
  - '\bunder it\b'
  - '\b(?:simultaneously|in parallel|concurrently)\b'
  - '\b(?:called|named)\b'
  - '\b(?:an?|the|both|of)\b'
  - '\bnodes?\b'
  - '^(?:\s*(?:then|and|,|:))+'
explicit_split: '\s*(?:,\s*and then|,\s*then|,\s*and|,\s*or|,|\band then\b|\band\b|\bthen\b|\bor\b)\s*'
# A node described inside another's children: "..., and a sequence node with A and B".
explicit_nested: '(?:,\s*|\b)(?:and |then |, )*(?:add |create |with |containing )?(?:a |an |the |one )?(?P<type>sequence|selector|fallback|parallel) node\b'
# Words at the end that only say where the children go: "... to the selector node".
explicit_tail: '\s*\b(?:to|under|into|in|of) (?:the |a |an )?(?:existing |new |same )?(?:sequence|selector|fallback|parallel|controller|root)(?: node)?\s*$'
explicit_types: {sequence: sequence, selector: fallback, fallback: fallback, parallel: parallel}

rules:
  # --- words around the instruction ---------------------------------------------------
  # "go check the stove", "go and see if the tv is on": go to the thing, then check it
  # (a check is made from where the robot is: it only checked, and "go and" is a lead word)
  - name: go_and_check
    match: '^(?:go|run|pop)(?: and)? (?P<a>(?:check|see|verify)(?: if| whether| that)? (?P<thing>(?:the|my|your) (?:(?! (?:is|are|and|or)\b)[^,])+?)(?: (?:is|are) (?:not )?(?:open|closed|shut|on|off|switched on|switched off|turned on|turned off))?)\s*\??$'
    op: go_first
  # "go check on the stove and the tv": to each of them, checking it there, whatever the
  # one before was found to be (check_each_thing checks from where the robot stands)
  - name: go_check_each_thing
    match: '^(?:go|run|pop)(?: and)? (?P<steps>check|verify) (?P<things>{words:determiners} (?:(?!,| and | or | as well as | is | are ).)+?(?:(?:,? and(?: also)?|,? as well as|,) {words:determiners} (?:(?!,| and | or | as well as | is | are ).)+?)+)(?:(?:,? and then|,? then|,? after that|,) (?P<c>.+))?\s*\??$'
    op: go_check_each
  - name: lead_words
    match: '^(?:please|ok|okay|alright|all right|actually|well|oh|um|uh|now|robot|hey robot|hey|hi robot|hi there|hi|hello robot|hello there|hello|good morning|good evening|so|also|and|just|then|next|finally|after that|and then|first of all|to start|go and|come and|go ahead and|kindly|quickly|quick|carefully|gently|hurry up and|hurry and|do me a favou?r and|be a dear and|be so kind as to)[,:]? (?P<a>.+)$'
    op: same
    roles: [do, check]
  # "go open the fridge", "come get the cup", "run and fetch the keys": going there is
  # part of the step (a step starts with a verb: "go to ..." and "come back" stay as they are)
  - name: go_and_do
    match: '^(?:go|come|run|pop)(?: and)? (?P<a>(?!(?:go|come|head|drive|move|walk|return) )(?:{words:verbs}) .+)$'
    op: same
  - name: you_do
    match: '^you (?P<a>.+)$'
    op: same
  # ("fetch it for me" keeps its "for me": it hands the thing over, a give synonym)
  # ("get the remote for me" too: with no place said, getting a thing for someone is
  # handing it over; "bring the book to the desk for me" still drops "for me")
  - name: trailing_words
    match: '^(?!.*\b(?:fetch|get|grab|bring) (?:(?! (?:to|into|onto|and|then) |,).)+ for me$)(?P<a>.+?),? (?:please|pls|plz|now|for me|after that|then|right now|thanks|thank you|cheers|real quick|quickly|asap|as soon as possible|when you can|when you get a chance|if you can|if you could|if possible|if you do not mind|too|as well|when you are done|once you are done|when you are finished|when you have finished)$'
    op: same
    roles: [do, check]
  # "go to the couch and stay there" (or "sit there", "wait there"): with no time, staying
  # where the plan ends is what the robot does once it is done; the last step is the plan
  # ("stay there for 10 seconds" keeps its time; in the middle of a plan it asks how long)
  - name: stay_there_at_end
    match: '^(?P<a>.+?)(?:,|,? and)(?: then)? (?:stay|sit|sit down|wait|remain|rest|stay put|keep still|stand)(?: for (?:me|us))?(?: right)? (?:there|here)(?: for (?:me|us))?$'
    op: same
  # "look in the bedroom and tell me what you see": looking somewhere is telling what it
  # sees there (report_seen), said once
  - name: look_and_tell
    match: '^(?P<a>(?:look|have a look|take a look)(?: around| round| in| inside| into) [^,]+?),?(?: and)?(?: then)? (?:tell me|describe|say|report|let me know)(?: back)? what you (?:can )?see$'
    op: same
  # A yes/no question about what the robot sees or knows is a check (the session answers
  # it once it ran): "can you see the keys?", "do you know where the phone is?"; before
  # the polite request below, which would read "can you" as "please".
  - name: question_see
    match: '^(?:can|could|do) (?P<cond>you (?:see|know where|remember where) [^,]+?)\s*\??$'
    op: check
  # "announce that dinner is ready", "say hello to me": the words to say, without the
  # "that" or the listener: say("dinner is ready"), say("hello")
  - name: say_that
    match: '^(?P<a>say|announce|shout|tell (?:me|us|everyone)) that (?P<b>[^,]+)$'
    op: join
  - name: say_to_me
    match: '^(?P<a>say) (?P<b>(?:(?! (?:and|then|if|when|while|until) )[^,])+?) to (?:me|us)$'
    op: join
  # ("are you able to open the fridge?" is a request too: it opens the fridge)
  - name: polite_request
    match: '^(?:would you mind|do you mind|can you|could you|would you|will you|are you able to|would you be able to|i want you to|i would like you to|i need you to|you should|you must|go ahead and|make sure to|remember to)[,]? (?P<a>.+)$'
    op: same
  # --- explicit tree descriptions (the paper's level 1) --------------------------------
  - name: explicit_node
    match: '^(?:(?:create|generate|make|build) and (?:execute|run) |)(?:create|generate|make|build|add|construct|insert|execute|use|start with|set up|design|perform|initiate|start|begin|establish|define|run|implement|form)(?: a| an| the| one)?(?: controller| control| composite)?(?: node)?(?: called| named)? (?P<type>sequence|selector|fallback|parallel)(?P<rest>\b.*)$'
    op: explicit
  - name: explicit_add_to
    match: '^(?:add|put|attach|insert|place)(?: the)?(?: child)?(?: nodes?)? (?P<rest>.+?) (?:to|under|into|in|as children of)(?: a| an| the)?(?: existing| new)? (?P<type>sequence|selector|fallback|parallel)(?: node)?(?: in order)?$'
    op: explicit
  # --- frames anchored at the start -----------------------------------------------------
  - name: if_then_else
    match: '^(?:if|when|in case) (?P<cond>.+?),? then (?P<a>.+?),? (?:else|otherwise|or else|if not,)(?:,)? (?P<b>.+)$'
    op: if_else
  - name: if_comma_else
    match: '^(?:if|when|in case) (?P<cond>[^,]+?), (?P<a>.+?),? (?:else|otherwise|or else|if not,)(?:,)? (?P<b>.+)$'
    op: if_else
  # Without a comma ("if the fridge is closed open it", "when the battery is low charge
  # yourself") the check ends at its state word, when a step follows: not at "is on"
  # in "is on the table", nor before "then" or "and" (the rules below take those).
  # The guarded step ends at a comma or before another conditional ("..., then go to the
  # kitchen", "... and if the kitchen door is closed open it"): the plan goes on after it,
  # from the first step that is not about what the guarded step handled (back_references).
  - name: if_state
    match: '^(?!.*\b(?:otherwise|else)\b)(?:if|when|whenever|in case|as soon as) (?P<cond>[^,]+? (?:is|are)(?: not| no longer)? (?:open|closed|shut|on|off|low|full|empty|charged|visible|invisible|known|unknown|blocked|dirty|clean|ready|free|running))(?! (?:the|a|an|my|your|this|that|of|in|on|at|to|and|or|then|top|and then)\b) (?P<a>[^,]+?)(?:(?:,|(?= (?:and|then|and then) (?:if|when|whenever|unless|in case|as soon as) )) (?P<b>.+))?$'
    op: if
  - name: unless_state
    match: '^(?!.*\b(?:otherwise|else)\b)unless (?P<cond>[^,]+? (?:is|are)(?: not| no longer)? (?:open|closed|shut|on|off|low|full|empty|charged|visible|invisible|known|unknown|blocked|dirty|clean|ready|free|running))(?! (?:the|a|an|my|your|this|that|of|in|on|at|to|and|or|then|top|and then)\b) (?P<a>[^,]+?)(?:(?:,|(?= (?:and|then|and then) (?:if|when|whenever|unless|in case|as soon as) )) (?P<b>.+))?$'
    op: unless
  # "while the tv is off, wait", "wait while the tv is off": wait until it no longer holds
  # (no time of its own: the loop ends when the check fails)
  - name: wait_while_front
    match: '^while (?P<cond>[^,]+?),? (?:just )?(?:wait|keep waiting|stand by|stay|stay here|wait here|sit tight)$'
    op: wait_while
  - name: wait_while
    match: '^(?:wait|keep waiting|stand by|stay|stay here|wait here|sit tight),? (?:for as long as|as long as|while) (?P<cond>.+)$'
    op: wait_while
  # "while the fridge is open say hello": a check makes a loop (the step again and again
  # while it holds, done when it stops); "while you drive, say hello" (a step) is parallel
  - name: while_state
    match: '^(?!.*\b(?:otherwise|else)\b)while (?P<cond>[^,]+? (?:is|are)(?: not| no longer)? (?:open|closed|shut|on|off|low|full|empty|charged|visible|invisible|known|unknown|blocked|dirty|clean|ready|free|running))(?! (?:the|a|an|my|your|this|that|of|in|on|at|to|and|or|then|top|and then)\b) (?P<a>[^,].*)$'
    op: while
    parts: [a, cond]
  # Still no comma ("if you see the phone pick it up", "if the mug is on the table take
  # it"): the check is what comes before the first step, and a step starts with a verb.
  # None of these takes an 'otherwise' ("if the fridge is closed open it otherwise close
  # it"): the contrast rule below splits there first.
  - name: if_verb
    match: '^(?!.*\b(?:otherwise|else)\b)(?:if|when|whenever|in case|as soon as) (?P<cond>[^,]+? (?:is|are|can|have|has|see|hold|know) [^,]+?)(?<! the)(?<! a)(?<! an)(?<! my)(?<! your)(?<! then)(?<! and)(?<! to)(?<! not)(?<! no)(?<! is)(?<! are) (?P<a>{words:verbs} [^,]+?)(?:(?:,|(?= (?:and|then|and then) (?:if|when|whenever|unless|in case|as soon as) )) (?P<b>.+))?$'
    op: if
  # "if X, Y and Z" guards both steps; ", then Z" after them goes on whatever X is (unless
  # Z says "it" of what they handled: back_references)
  - name: if_then
    match: '^(?!.*\b(?:otherwise|else)\b)(?:if|when|whenever|in case|as soon as) (?P<cond>.+?)(?:,? then,?|,) (?P<a>.+?)(?:,(?: and)? then,? (?P<b>.+))?$'
    op: if
  - name: only_if_front
    match: '^only if (?P<cond>.+?)(?:,? then,?|,) (?P<a>.+)$'
    op: if
  - name: unless_front
    match: '^unless (?P<cond>[^,]+), (?P<a>.+)$'
    op: unless
  - name: after_front
    match: '^after (?P<a>[^,]+), (?P<b>.+)$'
    op: sequence
  - name: before_front
    match: '^before (?P<b>[^,]+), (?P<a>.+)$'
    op: sequence
  - name: while_front
    match: '^while (?P<cond>[^,]+), (?P<a>.+)$'
    op: while
    parts: [a, cond]
  - name: either_or
    match: '^either (?P<a>.+?),? or (?P<b>.+)$'
    op: fallback
  - name: but_first
    match: '^(?P<b>.+?),? (?:but|and|though) first,? (?P<a>.+)$'
    op: sequence
  - name: first_then
    match: '^first,? (?P<a>.+?),?(?: and)? then,? (?P<b>.+)$'
    op: sequence
  - name: repeat_times
    match: '^repeat (?P<a>.+?) (?P<n>\w+) times$'
    op: repeat
  # "repeat 3 times: go to the kitchen and come back", "do this twice: ...": the count
  # first, then the steps it repeats
  - name: repeat_times_first
    match: '^(?:repeat|do (?:this|that|it|the following))(?: (?:this|that|it))? (?P<n>\w+) times[:,]? (?P<a>.+)$'
    op: repeat
  - name: repeat_twice_first
    match: '^(?:repeat|do (?:this|that|it|the following))(?: (?:this|that|it))? (?P<n>once|twice|thrice)[:,]? (?P<a>.+)$'
    op: repeat
  # "go to the kitchen and come back, repeat 3 times" (or a sentence of its own after it,
  # "... Repeat this 3 times.": `sentence_joiners`): the steps before it, that often
  - name: repeat_times_after
    match: '^(?P<a>.+?),? (?:and )?(?:then )?repeat(?: (?:this|that|it|them|all that|everything|these steps))? (?P<n>\w+) times$'
    op: repeat
  - name: repeat_twice_after
    match: '^(?P<a>.+?),? (?:and )?(?:then )?repeat(?: (?:this|that|it|them|all that|everything|these steps))? (?P<n>once|twice|thrice)$'
    op: repeat
  - name: repeat_twice
    match: '^repeat (?P<a>.+?) (?P<n>once|twice|thrice)$'
    op: repeat
  # "open and close the fridge 3 times", "switch the tv on and off twice": steps that share
  # one thing are repeated together, each step with that thing; "go to the kitchen and
  # knock 3 times" repeats only the knock
  - name: shared_thing_times
    match: '^(?P<a>(?:{words:verbs})(?: {words:particles})?(?:(?:,? and then|,? then|,? and|,) (?:(?:{words:verbs})(?: {words:particles})?|{words:particles}))+ (?:{words:determiners}) (?:(?!,| and (?!(?:{words:determiners}) )| then ).)+?) (?P<n>\w+(?= times$)|twice|thrice)(?: times)?$'
    op: repeat
  - name: shared_thing_particles_times
    match: '^(?P<a>(?:{words:verbs}) (?:{words:determiners}) (?:(?!,| and | then ).)+? (?:{words:particles})(?:(?:,? and then|,? then|,? and|,) (?:{words:particles}))+) (?P<n>\w+(?= times$)|twice|thrice)(?: times)?$'
    op: repeat
  # "keep waiting until the tv is on" is "wait until ..." (below), not a wait step
  # with no seconds kept until
  - name: keep_waiting_until
    match: '^(?:keep|keep on) waiting,? (?:until|till) (?P<cond>.+)$'
    op: wait_until
  - name: repeat_until
    match: '^(?:keep|keep on|repeat|continue) (?P<a>.+?) until (?P<cond>.+)$'
    op: until
  - name: try_up_to
    match: '^try(?: to)? (?P<a>.+?),? (?:up to|at most|no more than) (?P<n>\w+) times$'
    op: retry
  - name: try_times
    match: '^try(?: to)? (?P<a>.+?) (?P<n>\w+) times$'
    op: retry
  # "try to find the phone" asks for the same step as "find the phone" (after the retry
  # frames above, so "try to open it up to 3 times" stays a retry).
  - name: within_front
    match: '^(?:within|in at most|in under|in less than|in no more than) (?P<n>\d+|\w+) ?(?P<unit>s|{words:seconds}|{words:minutes}|{words:hours})\b,? (?P<a>.+)$'
    op: timeout
  - name: after_a_time_front
    match: '^in (?P<n>\d+|\w+) ?(?P<unit>s|{words:seconds}|{words:minutes}|{words:hours})(?: time| from now)?,? (?P<a>.+)$'
    op: after_time
  - name: attempt_prefix
    match: '^(?:try to|try and|attempt to|do try to)[,]? (?P<a>.+)$'
    op: same
  - name: at_same_time_front
    match: '^(?:at the same time|simultaneously|in parallel),? (?P<a>.+?),? and (?P<b>.+)$'
    op: parallel
  # --- contrast: lowest precedence inside a sentence ------------------------------------
  - name: otherwise
    match: '^(?P<a>.+?),? (?:otherwise|or else|else|if (?:that|it|this) fails|and if (?:that|it|this) fails|if not,)(?:,)? (?P<b>.+)$'
    op: fallback
  # --- parallel spelled out --------------------------------------------------------------
  - name: and_at_same_time
    match: '^(?P<a>.+?),? and (?:at the same time,? )?(?P<b>.+?),? (?:at the same time|simultaneously|in parallel)$'
    op: parallel
  # the way plans are said back: "look for the phone and at the same time say 'searching'"
  - name: and_at_same_time_middle
    match: '^(?P<a>.+?),? and (?:at the same time|simultaneously|in parallel),? (?P<b>.+)$'
    op: parallel
  # --- sequence --------------------------------------------------------------------------
  # "X but only if Y", "X, and only if Y": the condition guards all that comes before it
  # (before the sequence rule, which would split at "but" and leave "only" as a step)
  - name: but_only_if
    match: '^(?P<a>.+?),? (?:but|and) only if (?P<cond>.+)$'
    op: if
  # "the tv and the stove are off": each of them is (the state is said once, after the
  # last one)
  # asked: "are the kitchen door and the bedroom door open?"
  - name: shared_state_asked
    match: '^are (?P<a>(?:(?! (?:is|are|and|or) )[^,])+?)(?:,| and)(?: and)? (?P<b>(?:(?! (?:is|are) ).)+?) (?P<state>open|closed|shut|on|off|switched on|switched off|turned on|turned off|(?:on|in|at|inside|under) .+)$'
    op: shared_state
    roles: [check]
  - name: shared_state
    match: '^(?P<a>(?:(?! (?:is|are|and|or) )[^,])+?)(?:,| and)(?: and)? (?P<b>(?:(?! (?:is|are) ).)+?) are (?P<state>.+)$'
    op: shared_state
    roles: [check]
  # "are the tv and the stove off?", "is the tv on and the fridge closed?": one question
  # (before the sequence rule, which would split it at "and")
  - name: question_and
    match: '^(?P<cond>(?:is|are) (?:the|a|an|my|your|this|that|these|those|all|both|each|every) [^,]+? and [^,]+?)\s*\??$'
    op: check
  # "check that the tv and the stove are off" is one check (before the sequence rule)
  - name: check_shared_state
    match: '^(?:check|see|verify|test)(?: if| whether| that)? (?P<cond>[^,]+?(?:,| and) [^,]+? are [^,]+)$'
    op: check
  # "check the stove and the tv": each of them is checked, and "the tv" is no step of
  # its own
  - name: check_each_thing
    match: '^(?P<steps>check|verify) (?P<things>{words:determiners} (?:(?!,| and | or | as well as | is | are ).)+?(?:(?:,? and(?: also)?|,? as well as|,) {words:determiners} (?:(?!,| and | or | as well as | is | are ).)+?)+)(?:(?:,? and then|,? then|,? after that|,) (?P<c>.+))?$'
    op: each_thing
  - name: check_or
    match: '^(?P<a>.+?),? or (?P<b>.+)$'
    op: fallback
    roles: [check]
  # "make sure the fridge is closed", "ensure that the tv and the stove are off, then
  # ...": ensure_steps above (before the sequence rule, which would split at "and"); b is
  # the rest of the plan
  # "leave the fridge open", "keep the tv on": make sure it is (opened if it is not)
  - name: kept_in_a_state
    match: '^(?:leave|keep)(?P<cond>(?P<thing> (?:{words:determiners}) (?:(?! (?:is|are) ).)+?) (?P<state>open|opened|closed|shut|on|off|switched on|switched off|turned on|turned off))$'
    op: ensure
  - name: ensure
    match: '^(?:make sure|ensure|be sure|see to it)(?: that)? (?P<cond>(?P<thing>(?:(?! (?:is|are) ).)+?) (?:is|are)(?: still)? (?P<state>\w+(?: on| off)?))(?:(?:,? and then|,? then|,? and|,) (?P<b>.+))?$'
    op: ensure
  # Steps done to each of several things, thing by thing (each_thing: one gripper, so
  # each thing is handled before the next); before the sequence rule, which would leave
  # "take the keys" a step of its own. The plan may go on after them (c).
  # "take (both) the keys and the remote to the couch", "put the cup and the plate on the
  # table": the verb and the place go with each thing, not only the last
  - name: things_to_one_place
    match: '^(?P<steps>{words:carry_verbs}(?: (?:up|down|away|back|over))?) (?:both )?(?P<things>{words:determiners} (?:(?!,| and | as well as | {words:destinations} ).)+?(?:(?:,? and(?: also)?|,? as well as|,) {words:determiners} (?:(?!,| and | as well as | {words:destinations} ).)+?)+) (?P<tail>{words:destinations} (?:(?!,| (?:and|then|before|after|while|when|whenever|if|unless|until|otherwise|else|or|but|within) ).)+?)(?:(?:,? and then|,? then|,? after that|,? and|,) (?P<c>.+))?$'
    op: each_thing
  # "switch on and off the tv and the stove": on and off the tv, then the stove; "pick up
  # and bring me the keys and the remote" (a step that is only particles has the verb
  # before it: "off" is "switch off"; a place after the things goes with the last step)
  - name: verbs_for_each_thing
    match: '^(?P<steps>{words:verbs}(?: (?:{words:particles}|me|us))*(?:(?:,? and then|,? then|,? and|,) (?:{words:verbs}|{words:particles})(?: (?:{words:particles}|me|us))*)+) (?:both )?(?P<things>{words:determiners} (?:(?!,| and | as well as | {words:destinations} ).)+?(?:(?:,? and(?: also)?|,? as well as|,) {words:determiners} (?:(?!,| and | as well as | {words:destinations} ).)+?)+)(?: (?P<tail>{words:destinations} (?:(?!,| (?:and|then|before|after|while|when|whenever|if|unless|until|otherwise|else|or|but|within) ).)+?))?(?:(?:,? and then|,? then|,? after that|,? and|,) (?P<c>.+))?$'
    op: each_thing
  # "turn the tv and the stove off" (both off), "switch the tv and the stove
  # on and off": the particles after the things, each with the verb before them
  - name: things_then_particles
    match: '^(?P<steps>{words:verbs}) (?:both )?(?P<things>{words:determiners} (?:(?!,| and | as well as | {words:destinations} | {words:particles}\b).)+?(?:(?:,? and(?: also)?|,? as well as|,) {words:determiners} (?:(?!,| and | as well as | {words:destinations} | {words:particles}\b).)+?)+) (?P<particles>{words:particles}(?:(?:,? and then|,? then|,? and|,) {words:particles})*)(?:(?:,? and then|,? then|,? after that|,? and|,) (?P<c>.+))?$'
    op: each_thing
  # "pick up the keys and the remote and take them to the couch": the step that says them
  # is done for each, after the steps before it
  - name: things_then_them
    match: '^(?P<steps>{words:verbs}(?: {words:particles})*) (?:both )?(?P<things>{words:determiners} (?:(?!,| and | as well as | {words:destinations} ).)+?(?:(?:,? and(?: also)?|,? as well as|,) {words:determiners} (?:(?!,| and | as well as | {words:destinations} ).)+?)+)(?:,? and then|,? then|,? and|,) (?P<them>{words:verbs}(?: (?!them\b)[a-z]+)*? them\b(?:(?!,| and | then ).)*)(?:(?:,? and then|,? then|,? after that|,? and|,) (?P<c>.+))?$'
    op: each_thing
  # "turn on the tv and the stove for 10 seconds": one step over several things for a
  # time (for_a_time below) is the step for each, the wait, and the undoing for each
  - name: things_for_a_time
    match: '^(?P<a>(?:(?!,| and ).)+? {words:determiners} (?:(?!,| and | as well as ).)+?(?:(?:,? and(?: also)?|,? as well as|,) {words:determiners} (?:(?!,| and | as well as ).)+?)+),? for (?P<n>\d+|\w+) ?(?P<unit>s|{words:seconds}|{words:minutes}|{words:hours})\b$'
    op: for_time
  - name: sequence
    match: '^(?P<a>.+?)(?:,? and then|,? then|,? after that|,? and finally|, finally|, next|,? and also|,? but| and|,)(?:,)? (?P<b>.+)$'
    op: sequence
    roles: [do, check]
  # "bring the remote from the couch", "take the apple out of the fridge": where a thing
  # is taken from is not where it goes (bring and take also put things somewhere)
  # "take the cup from the counter to the sink": where it goes (the sink), not where it
  # is; the words a and b are read as one step
  - name: taken_from_to
    match: '^(?P<a>(?:bring|take|get|fetch|grab|carry|move|put) (?:(?! (?:from|off|out of|to|into|onto|over to) ).)+?) (?:from|off|off of|out of) (?:(?! (?:to|into|onto|over to) ).)+? (?P<b>(?:to|into|onto|over to) .+)$'
    op: join
  - name: taken_from
    match: '^(?P<a>(?:bring|take|get|fetch|grab|carry|collect) (?:(?! (?:to|into|onto|over to) ).)+?) (?:from|off|off of|out of) (?:(?! (?:to|into|onto|over to) ).)+$'
    op: same
  # "bring the book on the shelf" is the book that is on the shelf: bring puts a thing
  # somewhere only with "to" ("bring the book to the shelf"), else it hands it over
  - name: brought_from_where_it_is
    match: '^(?P<a>(?:bring|carry) (?:(?! (?:to|into|onto|over to) ).)+?) (?:on|in|at|inside) (?:(?! (?:to|into|onto|over to) ).)+$'
    op: same
  # --- frames that end a step (a check prefix only takes one step) ---------------------
  # "is the fridge closed?", "are the keys on the shoe rack?": a question is a check (the
  # session answers it once it ran), so its state word keeps its meaning ("closed" = not open)
  # "is the fridge open or closed?": the first state asked; "closed" is no step
  - name: question_either_state
    match: '^(?P<cond>(?:is|are) (?:the|a|an|my|your|this|that|these|those|all|both|each|every) [^,]+? (?:open|closed|shut|on|off)) or (?:open|closed|shut|on|off|not)\s*\??$'
    op: check
  - name: question_state
    match: '^(?P<cond>(?:is|are) (?:the|a|an|my|your|this|that|these|those|all|both|each|every) [^,]+?)\s*\??$'
    op: check
  - name: check_prefix
    match: '^(?:check|see|verify|make sure|test)(?: if| whether| that)? (?P<cond>.+)$'
    op: check
  - name: only_if
    match: '^(?P<a>.+?),? only if (?P<cond>.+)$'
    op: if
  - name: unless
    match: '^(?P<a>.+?),? unless (?P<cond>.+)$'
    op: unless
  - name: if_after
    match: '^(?!only if )(?P<a>.+?),? (?:if|when|whenever|in case|as soon as) (?P<cond>.+)$'
    op: if
  - name: before
    match: '^(?P<a>.+?),? before (?P<b>.+)$'
    op: sequence
  - name: after
    match: '^(?P<b>.+?),? after (?P<a>.+)$'
    op: sequence
  # "say hello while the fridge is open": a loop, as "while the fridge is open, say hello"
  - name: while_after_state
    match: '^(?P<a>.+?),? (?:while|as long as|for as long as) (?P<cond>[^,]+? (?:is|are)(?: not| no longer)? (?:open|closed|shut|on|off|low|full|empty|charged|visible|invisible|known|unknown|blocked|dirty|clean|ready|free|running))$'
    op: while
    parts: [a, cond]
  - name: while
    match: '^(?P<a>.+?),? while (?P<b>.+)$'
    op: parallel
  # "wait until the tv is on", "wait for the tv to be on": no step of its own, the robot
  # waits and checks again, bounded like the other until forms (`wait_step` above);
  # after the step lists, so "wait until the tv is on, then say hello" is two steps
  - name: wait_until
    match: '^(?:wait|hold on|hang on|stand by|stay|stay here|wait here|pause|sit tight),? (?:until|till) (?P<cond>.+)$'
    op: wait_until
  - name: wait_for_state
    match: '^(?:wait|hold on|hang on|stand by|stay|pause),? for (?P<cond>.+? to be .+)$'
    op: wait_until
  # "wait for the tv to turn on", "wait for the fridge to close": the state it ends in
  # (`words: changes`), waited for like "wait until the tv is on", where the robot is
  - name: wait_for_change
    match: '^(?:wait|hold on|hang on|stand by|stay|pause),? for (?P<thing>.+?) to (?:(?:turn|come|switch|go|get|be turned|be switched) (?P<state>on|off)|(?P<change>open|close|shut|be opened|be closed|be shut))$'
    op: wait_until
  - name: until
    match: '^(?P<a>.+?) until (?P<cond>.+)$'
    op: until
  - name: up_to_times
    match: '^(?P<a>.+?),? (?:and )?(?:try|retry|attempt)?(?: again)? up to (?P<n>\w+) times$'
    op: retry
  # not the count of a message ("tell me the website has been visited 5000 times": a
  # sentence with its own verb is what is said, count and all)
  - name: times
    match: '^(?!(?:tell (?:me|us)|say|announce|let (?:me|us) know|report)(?: that)? .*\b(?:has|have|had|is|are|was|were|been|will|did)\b)(?P<a>.+?) (?P<n>\w+) times$'
    op: repeat
  - name: twice
    match: '^(?P<a>.+?) (?P<n>twice|thrice)$'
    op: repeat
  # "turn on the tv for 10 seconds", "open the fridge for a minute": do it, wait, undo it
  # (`undo_steps` above); "go to the couch for 5 minutes", nothing to undo: go there and
  # wait there; a step the time belongs to keeps its words ("wait for 10 s", `timed_steps`)
  # "leave the tv on for 10 minutes", "keep the fridge open for a minute": the step that
  # brings the state about (`ensure_steps`), for that time
  - name: kept_for_a_time
    match: '^(?:keep|leave) (?P<thing>.+?) (?P<state>open|opened|on|switched on|turned on),? for (?P<n>\d+|\w+) ?(?P<unit>s|{words:seconds}|{words:minutes}|{words:hours})\b$'
    op: for_time
  - name: for_a_time
    match: '^(?P<a>.+?),? for (?P<n>\d+|\w+) ?(?P<unit>s|{words:seconds}|{words:minutes}|{words:hours})\b$'
    op: for_time
  # "switch off the tv in 10 minutes", "in 5 minutes, turn off the stove": that long from
  # now, not at once; "in at most 10 seconds" is a time limit (within)
  - name: after_a_time
    match: '^(?P<a>.+?),? in (?P<n>\d+|\w+) ?(?P<unit>s|{words:seconds}|{words:minutes}|{words:hours})(?: time| from now)?$'
    op: after_time
  - name: within
    match: '^(?P<a>.+?),? (?:within|in at most|for at most|for up to|in under|in less than) (?P<n>\d+|\w+) ?(?P<unit>s|{words:seconds}|{words:minutes}|{words:hours})\b$'
    op: timeout
  # A condition with no step ("if the door is closed", a sentence of its own) is a check:
  # read as a step it would be matched by similarity, its negation ("closed") lost.
  - name: bare_condition
    match: '^(?:if|when|whenever|in case|as soon as|only if) (?P<cond>.+)$'
    op: check
