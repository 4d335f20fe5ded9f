"""Saying a plan back in a few words: "open the bedroom door and go to the bedroom".

Leaf phrases come from the `steps` section of skills/dialogue.yaml and name things by
their display names. A `go_to` a door straight before opening it is left unsaid, and a
habit's guard is said as its call, so the line stays short.
"""

from __future__ import annotations

from collections.abc import Callable, Iterable, Mapping, Sequence

from diagbt_tui.bt.spec import HERE_ROOM, Node, NodeType, StopOn, negated, placeholder
from diagbt_tui.dialogue.phrases import Phrases, capitalised, join_words
from diagbt_tui.language.templates import duration, set_words
from diagbt_tui.memory.semantics import OPEN, Meanings, Semantics

#: The check's note of a step whose thing is in that state already.
_ALREADY = "already_state:"


class PlanSpeaker:
    """Turns trees into short English using the phrase book and the entities' names."""

    def __init__(
        self,
        phrases: Phrases,
        names: Mapping[str, str],
        is_guard: Callable[[Node], bool] = lambda node: False,
        example_of: Callable[[str], str | None] = lambda name: None,
        into: frozenset[str] = frozenset(),
        meanings: Meanings | None = None,
    ) -> None:
        self.phrases = phrases
        self.names = names
        self.meanings = meanings or Meanings({}, {})
        self.into = into  # what one puts things *in*: containers and rooms
        self.is_guard = is_guard
        self.example_of = example_of

    def preposition(self, place: str) -> str:
        """"in" for what one puts things in (containers, rooms), else "on"."""
        return "in" if place in self.into else "on"

    def the(self, value: object) -> str:
        """"the red mug" for red_mug, "you" for the user, the value itself otherwise."""
        text = str(value)
        if text in ("user", "me"):
            return "you"
        if text.startswith("{") and text.endswith("}") and text != HERE_ROOM:
            return self.phrases.steps.get("_item", "it")  # a loop's current item
        if text == HERE_ROOM:
            return self.phrases.say("here_room")
        name = self.names.get(text)
        if name is None:
            return text.replace("_", " ")
        return f"the {name}"

    def notes(self, notes: Iterable[tuple[str, str, str]]) -> list[str]:
        """Notes of (phrase key, thing, state) said one line per key and state, the things
        joined: ("already_state", "tv", "off") and ("already_state", "lamp", "off") ->
        ["The tv and the lamp are already off."] (`already_states` for more than one).
        """
        grouped: dict[tuple[str, str], dict[str, None]] = {}
        for key, thing, state in notes:
            grouped.setdefault((key, state), {})[self.the(thing)] = None
        said = []
        for (key, state), things in grouped.items():
            key = "already_states" if key == "already_state" and len(things) > 1 else key
            said.append(capitalised(self.phrases.say(key, thing=join_words(list(things)),
                                                     state=state)))
        return said

    def plan(self, node: Node, notes: Sequence[str] = ()) -> str:
        """The whole plan as one clause list. A step of the plan whose thing a check's
        `notes` say is in that state already ("already_state:bedroom_door:closed") is
        left out, the notice says it: "close all the doors" with the bedroom door shut ->
        "close the kitchen door, close the living room door and ..." without it."""
        return _join(self._parts(_without_done(node, notes, self.meanings)))

    def step(self, node: Node) -> str:
        return _join(self._parts(node))

    def _parts(self, node: Node) -> list[str]:
        if node.is_leaf:
            return [self._leaf(node)]
        if node.type is NodeType.ALWAYS_SUCCESS:
            return []  # nothing to do
        if node.type is NodeType.IF_THEN_ELSE:
            return [self._conditional(node)]
        if node.type is NodeType.FOR_EACH:
            return [self._loop(node)]
        if node.type is NodeType.WHILE_DO_ELSE:
            return [self._while(node)]
        if self.is_guard(node):
            return self._parts(node.children[0])
        if node.type is NodeType.SEQUENCE:
            return self._sequence(list(node.children))
        if node.type is NodeType.FALLBACK:
            searched = _room_search(node, self.meanings)
            if searched is not None:
                return [self._fmt("_search", "look for {object} in every room",
                                  object=self.the(searched))]
            skipped = self._skippable(node)
            if skipped is not None:
                return skipped
            first = self.step(node.children[0])
            rest = join_words([self.step(c) for c in node.children[1:]], "or")
            if len(node.children) == 1:
                return [first]
            return [self._fmt("_fallback", "{first}, or else {rest}", first=first, rest=rest)]
        if node.type is NodeType.PARALLEL:
            first = self.step(node.children[0])
            states = [self.state(c) for c in node.children[1:]]
            if all(states):  # "look for the keys while my battery is not low"
                return [self._fmt("_while", "{first} while {rest}", first=first,
                                  rest=join_words([s for s in states if s]))]
            rest = join_words([self.step(c) for c in node.children[1:]])
            return [self._fmt("_parallel", "{first} and at the same time {rest}", first=first,
                              rest=rest)]
        if node.type is NodeType.REPEAT:
            return [self._fmt("_repeat", "{step} {times} times", step=self.step(node.child),
                              times=node.times)]
        if node.type is NodeType.RETRY:
            kids = list(node.child.children) if node.child.type is NodeType.SEQUENCE else []
            state = self.state(kids[-1]) if len(kids) > 1 else None
            if state and len(kids) == 2 and self.meanings.is_wait(kids[0]):  # "wait until Y"
                return [self._fmt("_wait_until", "wait until {state}", state=state,
                                  attempts=node.attempts, seconds=kids[0].arg("seconds"))]
            if state:  # "keep X until Y": retry(sequence(X, Y))
                return [self._fmt("_until", "{step} until {state}",
                                  step=join_words(self._sequence(kids[:-1])), state=state,
                                  attempts=node.attempts)]
            return [self._fmt("_retry", "{step}", step=self.step(node.child),
                              attempts=node.attempts)]
        if node.type is NodeType.TIMEOUT:
            seconds = f"{node.seconds or 0:g}"
            return [self._fmt("_timeout", "{step} within {duration}", step=self.step(node.child),
                              seconds=seconds, duration=duration(seconds))]
        if node.type is NodeType.INVERTER and node.child.type is NodeType.CONDITION:
            state = self.state(node)
            return [f"check {state}" if state else f"unless I {self.step(node.child)}"]
        return self._parts(node.children[0])

    def _conditional(self, node: Node) -> str:
        """"close the fridge if the fridge is open", "..., otherwise switch on the tv"."""
        cond, then, *rest = node.children
        state = self.state(cond) or self._fmt("_check_step", "I {step}", step=self.step(cond))
        body = self._sequence(list(then.children)) if then.type is NodeType.SEQUENCE \
            else self._parts(then)
        said = self._fmt("_when", "{then} if {state}", then=join_words(body), state=state)
        if rest and rest[0].type is not NodeType.ALWAYS_SUCCESS:
            said = self._fmt("_if_else", "{then} if {state}, otherwise {otherwise}",
                             then=join_words(body), state=state, otherwise=self.step(rest[0]))
        return said

    def _while(self, node: Node) -> str:
        """A while loop: "say 'hello' and wait 2 seconds, again and again while the fridge
        is open", "wait while the tv is off" (a loop of a wait only)."""
        cond, do = node.children[:2]
        state = self.state(cond) or self._fmt("_check_step", "I {step}", step=self.step(cond))
        body = do.child if do.type is NodeType.KEEP_RUNNING_UNTIL_FAILURE else do
        if self.meanings.is_wait(body):
            return self._fmt("_wait_while", "wait while {state}", state=state)
        return self._fmt("_while_loop", "{step}, again and again while {state}",
                         step=self.step(body), state=state)

    def _loop(self, node: Node) -> str:
        """A for_each: "look for the phone in every room", "go to each room and say all
        clear", "switch off each of the devices"."""
        kids = list(node.child.children) if node.child.type is NodeType.SEQUENCE else [node.child]
        item = placeholder(node.var)
        goes = bool(kids) and kids[0].name == "go_to" and kids[0].arg("target") == item
        looks = [k for k in kids if k.name == "look_for"]
        if node.over == "rooms" and goes and looks and node.stop_on is StopOn.SUCCESS:
            return self._fmt("_search", "look for {object} in every room",
                             object=self.the(looks[0].arg("object")))
        if node.over == "rooms" and goes:
            head = self.phrases.steps.get("_each_room", "go to each room")
            return join_words([head, *self._sequence(kids[1:])])
        return self._fmt("_for_each", "{step}, for each of {set}", step=self.step(node.child),
                         set=set_words(node.over))

    def _skippable(self, node: Node) -> list[str] | None:
        """fallback(not X, Y), a step done only if X, said the way sequence(X, Y) is:
        "open the fridge if the fridge is not open"."""
        check, *steps = node.children
        if len(steps) != 1 or self.state(check) is None or self.state(steps[0]) is not None:
            return None
        holds = negated(check)
        body = list(steps[0].children) if steps[0].type is NodeType.SEQUENCE else steps
        return self._sequence([holds, *body]) if self.state(holds) else None

    def state(self, node: Node) -> str | None:
        """A check as a state ("the fridge is not open"), None if it is no check or the
        phrase book has no state for it. Checks joined by a sequence or a fallback are
        said joined: "the tv is on and the remote is on the couch"."""
        if node.type in (NodeType.SEQUENCE, NodeType.FALLBACK) and len(node.children) > 1:
            states = [self.state(c) for c in node.children]
            if not all(states):
                return None
            return join_words([s for s in states if s],
                              "and" if node.type is NodeType.SEQUENCE else "or")
        negated = node.type is NodeType.INVERTER
        leaf = node.child if negated else node
        if leaf.type is not NodeType.CONDITION or leaf.name not in self.phrases.states:
            return None
        values = {k: self.the(v) for k, v in leaf.args}
        forms = self.phrases.states[leaf.name]
        if leaf.arg("target") in self.into:  # "the apple is in the fridge"
            forms = self.phrases.states.get(f"{leaf.name}_into", forms)
        try:
            return self.phrases.agreement.apply(forms[1 if negated else 0], values).format(
                **values)
        except (KeyError, IndexError):
            return None

    def _sequence(self, kids: list[Node]) -> list[str]:
        states = [self.state(k) for k in kids]
        if len(kids) > 1 and all(states):  # checks only: "check X and Y", not "check Y if X"
            return [f"check {join_words([s for s in states if s])}"]
        conds: list[str] = []
        while len(kids) - len(conds) > 1 and (state := self.state(kids[len(conds)])):
            conds.append(state)  # checks in front of steps are what the steps wait on
        if conds:
            rest = self._sequence(kids[len(conds):])
            return [f"{join_words(rest)} if {join_words(conds)}"]
        out: list[str] = []
        for index, kid in enumerate(kids):
            after = kids[index + 1] if index + 1 < len(kids) else None
            drive = self.meanings.of_step(kid.name).at
            if (drive is not None and after is not None and drive.param
                    and self.meanings.acts_at(after) == kid.arg(drive.param)):
                continue  # "go to the door, open the door" is said "open the door"
            out += self._parts(kid)
        return out

    def _leaf(self, node: Node) -> str:
        if node.type is NodeType.SUBTREE and not node.args:
            example = self.example_of(node.name)
            if example:
                return example  # a learned skill with no parameters: the words that taught it
        template = self.phrases.steps.get(node.name)
        if node.arg("target") in self.into:  # "put the apple in the fridge"
            template = self.phrases.steps.get(f"{node.name}_into", template)
        values = {k: (v if k in ("text", "seconds") else self.the(v)) for k, v in node.args}
        if "seconds" in values:
            values["duration"] = duration(values["seconds"])
        if template is not None:
            try:
                return self.phrases.agreement.apply(template, values).format(**values)
            except (KeyError, IndexError):
                pass
        args = " ".join(str(v) for v in values.values())
        return f"{node.name.replace('_', ' ')} {args}".strip()

    def _fmt(self, key: str, default: str, **values: object) -> str:
        try:
            return self.phrases.steps.get(key, default).format(**values)
        except (KeyError, IndexError):
            return default.format(**values)


def _join(parts: list[str]) -> str:
    """"a, b and c"; after a step said with its condition a comma keeps the condition its
    own: "open the fridge if it is closed, and go to the kitchen"."""
    if len(parts) > 1 and " if " in f" {parts[-2]} ":
        return f"{', '.join(parts[:-1])}, and {parts[-1]}"
    return join_words(parts)


def _room_search(node: Node, meanings: Meanings) -> object | None:
    """The object a fallback of "go to a room, look for X" branches searches for (each
    branch drives, opens what is on the way and ends in a search)."""
    found: set[object] = set()
    for branch in node.children:
        leaves = list(branch.leaves())
        if not leaves or len(node.children) < 2:
            return None
        last = meanings.of_step(leaves[-1].name)
        if not last.sees or any(not _searches(meanings.of_step(leaf.name)) for leaf in leaves):
            return None
        found.add(leaves[-1].arg(last.sees))
    return found.pop() if len(found) == 1 else None


def _searches(means: Semantics) -> bool:
    """A step of a room search: a drive, an opening, the search itself."""
    return means.at is not None or bool(means.sees) or OPEN in means.sets.values()


def _without_done(node: Node, notes: Sequence[str], meanings: Meanings) -> Node:
    """`node` without its top steps that set a thing to the state `notes` say it is in
    already; `node` itself when that would leave nothing."""
    done = {tuple(n.split(":")[1:3]) for n in notes if n.startswith(_ALREADY)}
    if not done or node.type is not NodeType.SEQUENCE:
        return node
    kids = [c for c in node.children if not (c.is_leaf and any(
        (str(c.arg_map.get(p, "")), v) in done for p, v in meanings.of_step(c.name).sets.items()))]
    return node.with_children(kids) if kids and len(kids) < len(node.children) else node
