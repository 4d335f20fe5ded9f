# How a follow-up said while a tree runs edits it (the merger). Rules are tried in order;
# the first whose pattern matches the whole (lower-cased, trimmed) sentence wins. A pattern's
# named group `rest` is the new instruction the edit brings, parsed like any instruction.
# Kinds: cancel, stay (cancel, said as staying), pause (a cancel while busy), undo, resume (after a stop), again (the last request once more), habit_off,
# habit, contrast, parallel, correct, instead (a correction, else a new task), drop (the
# steps about a thing), insert, append.
diagbt_merge_rules: 1

rules:
  - name: cancel
    kind: cancel
    patterns:
      - "^(?:stop|halt|freeze|stop it|stop moving|stop now|stop that|wait stop)$"
  # "stay there" while driving stops where the robot is; with nothing running it is
  # where it stays anyway: no question of how long
  - name: stay
    kind: stay
    patterns:
      - "^(?:ok,? |okay,? |now,? |just )?(?:stay|wait|sit|stop|remain|stand)(?: right)? (?:there|here|put|where you are)(?: please| for me| for now)?$"
      - "^(?:ok,? |okay,? |now,? |just |please )?(?:sit down|sit|stay|stay still|keep still|hold still|stand still|don't move|do not move)(?: please| for now)?$"
  # "wait!" while driving is a pause ("continue" carries on); with nothing running it is a
  # wait that needs its time ("wait!" never asks how long while the robot drives)
  - name: pause
    kind: pause
    patterns:
      - "^(?:wait|pause|hold on|hang on|hold it|one moment|just a moment|one sec|one second|wait a sec|wait a second|wait a moment|hang on a sec)(?: please)?[.!]*$"
  - name: undo
    kind: undo
    patterns:
      - "^(?:undo|undo that|undo it|undo the last (?:change|edit)|revert that|take that back)$"
      - "^(?:no,? |wait,? )?(?:don't|do not) do that$"
  - name: resume
    kind: resume
    patterns:
      - "^(?:ok,? |okay,? |now,? |you can )?(?:continue|resume|carry on|go on|keep going|keep at it|get going again|start again)(?: please| now| what you were doing| with what you were doing| where you stopped| where you left off)?$"
  - name: again
    kind: again
    patterns:
      - "^(?:ok,? |okay,? |now,? |please )?(?:(?:can|could|would|will) you (?:please )?)?(?:try again|try it again|try that again|again|retry|retry it|retry that|do it again|do that again|redo it|redo that|do it over|one more time|have another go|give it another go|give it another try|try once more|try it once more|do it once more|do that once more)(?: please| now| for me)?$"
  # "never mind the cup": the steps still to run about the cup go
  - name: drop
    kind: drop
    patterns:
      - "^(?:oh,? |ok,? |actually,? )?(?:never mind|forget(?: about)?|skip|no need for|don't bother with|do not bother with) (?P<rest>(?:the |my |your |a |an )?[a-z].*?)(?: then| after all| please)?$"
      # "but not the stove": the contrast said as a thing left out of the plan
      - "^(?:oh,? |ok,? |no,? |actually,? )?(?:but |and )?not (?P<rest>(?:the |my |your |that |this )[a-z].*?)(?: though| then| after all| please)?$"
  - name: revoke_avoid_obstacles
    kind: habit_off
    habit: avoid_obstacles
    patterns:
      - "^(?:stop|quit|no longer|don't bother|do not bother) (?:avoiding|avoid) (?:the )?obstacles?$"
      - "^(?:don't|do not) avoid (?:the )?obstacles?(?: any ?more)?$"
  - name: avoid_obstacles
    kind: habit
    habit: avoid_obstacles
    patterns:
      - "^(?:and |also |please )?avoid (?:the |any )?obstacles?(?: if you (?:encounter|meet|see|hit|find) (?:them|any|one))?$"
      - "^(?:if you (?:encounter|meet|see|hit) (?:an |any )?obstacles?),? (?:avoid|go round|go around) (?:it|them)$"
  - name: contrast
    kind: contrast
    patterns:
      - "^(?:and )?if you (?:can't|cannot|can not|don't|do not|couldn't) (?:find|see|reach|get|do) (?:it|that|them|the \\w+)?,? ?(?:then )?(?P<rest>.+)$"
      - "^(?:and )?if (?:it's|it is|they are|they're) not there,? ?(?:then )?(?P<rest>.+)$"
      - "^(?:otherwise|or else|if that fails|if it fails),? (?P<rest>.+)$"
  - name: parallel
    kind: parallel
    patterns:
      - "^(?:and )?(?:also )?(?P<rest>.+?) while you (?:drive|go|move|walk|work|search|look|do (?:it|that)|are (?:driving|going|moving|walking|working|at it))$"
      - "^(?:and )?(?P<rest>.+?) at the same time$"
  - name: correct
    kind: correct
    patterns:
      - "^(?:no,? |sorry,? |oops,? )?i (?:meant|mean) (?P<rest>.+)$"
      - "^(?:no,? |not that,? )(?:i want |i said )?(?P<rest>(?:the |my |a )?.+)$"
      - "^(?:make it|change it to) (?P<rest>.+)$"
      # "actually, the bathroom": a thing alone after "actually" corrects the plan's
      - "^actually,? (?P<rest>(?:the|my|a|an) [a-z ]+)$"
  # "actually, turn on the stove instead": a correction when the plan has a thing of the
  # same kind (the tv), else the new instruction instead of the plan
  - name: instead
    kind: instead
    patterns:
      - "^(?:actually,? |no,? |sorry,? )?(?P<rest>.+?),? instead(?: of that)?$"
      - "^(?:actually,? |no,? )?instead,? (?P<rest>.+)$"
  # "but only if the tv is on" while a task runs: that check before the step running now
  # (the same as "first check if the tv is on"); `rest` keeps the "if" so it reads as a check
  - name: condition
    kind: insert
    patterns:
      - "^(?:but |and )?only (?P<rest>(?:if|when) .+)$"
  - name: insert
    kind: insert
    patterns:
      - "^(?:but |and )?first,? (?P<rest>.+)$"
      - "^before (?:that|you do that|going),? (?P<rest>.+)$"
      # "open that door first": the same with "first" said last
      - "^(?:but |and )?(?P<rest>[a-z].*?),? first(?: please)?$"
  - name: append
    kind: append
    patterns:
      - "^(?:and )?then,? (?P<rest>.+)$"
      - "^(?:and )?after (?:that|this|you're done|you are done),? (?P<rest>.+)$"
      - "^(?:also|and also|next|afterwards|when you're done|when you are done),? (?P<rest>.+)$"
      - "^and (?P<rest>.+)$"
      # "tell me when you're done": the grammar reads it as a step that says so, at the end
      - "^(?P<rest>(?:and )?(?:tell me|let me know) when you(?:'re| are| have) (?:done|finished))$"
      # "come back when you're done": after the plan
      - "^(?:and )?(?P<rest>.+?),? (?:when|once|after) you(?:'re| are| have) (?:done|finished)$"

# Habits: conditions said once that stay in force for the session until revoked. `guards`
# names the action every one of whose calls still to run gets wrapped in `tree`, where
# "{target}" stands for that call's argument. `within` finds the habit inside a longer
# instruction ("go to the bedroom and avoid obstacles if you encounter them"). `offer` is
# what the guard does for one call: when a call it would have guarded fails while the
# habit is off and its check holds, the robot asks "Shall I go round it? (and from now
# on?)"; `offer_words` are other ways to say yes to it.
habits:
  avoid_obstacles:
    says: avoid obstacles
    says_ing: avoiding obstacles
    guards: go_to
    offer: go round it
    offer_words: [go around it, get round it, get around it, drive round it,
                  drive around it, go round, go around, avoid it]
    within:
      - ",? ?(?:and |but |also )?(?:please )?avoid (?:the |any )?obstacles?(?: if you (?:encounter|meet|see|hit|find) (?:them|any|one))?"
    tree:
      type: fallback
      children:
        - {type: action, name: go_to, args: {target: "{target}"}}
        - type: sequence
          children:
            - {type: condition, name: obstacle_ahead}
            - {type: action, name: avoid_obstacle}
            - {type: action, name: go_to, args: {target: "{target}"}}
