"""Questions the robot answers from what it knows, with no task to run or learn.

- `yes_or_no`: a plan made of checks only ("is the tv on?", "are the keys on the shoe
  rack?"), or ending in them ("go check the stove"), is answered with the state found
  ("No, the tv is off."), not "Done".
- `where`: "where are the keys?" is answered from the world's facts.
- `holding`, `on_place`: "what are you holding?", "what is on the kitchen table?".
- `devices_on`: "is anything on?" from the devices' states.
- `about_me`: "where are you?", "how is your battery?", "what do you see?".

Every word comes from the phrase book (skills/dialogue.yaml) through the plan speaker.
"""

from __future__ import annotations

from collections.abc import Callable, Mapping, Sequence
from dataclasses import dataclass, field
from typing import Any

from diagbt_tui.bt.snapshot import Snapshot, Status
from diagbt_tui.bt.spec import Node, NodeType, inverter, negated
from diagbt_tui.dialogue.gathering import PLACE_KINDS, things_at
from diagbt_tui.dialogue.phrases import Phrases, capitalised, join_words, normalise
from diagbt_tui.dialogue.speech import PlanSpeaker
from diagbt_tui.dialogue.wording import mentions
from diagbt_tui.language.entities import Entity
from diagbt_tui.language.references import plural_of
from diagbt_tui.memory.semantics import OPEN, Check, Meanings


@dataclass
class Answers:
    """Answers in the phrase book's words; the session asks them before anything else."""

    phrases: Phrases
    speaker: PlanSpeaker
    not_plurals: frozenset[str] = frozenset()  # "where are my glasses?" asks for no glass
    #: how the rooms join, (room, room, door or None), for "where is the kitchen?"
    links: Callable[[], Sequence[tuple[str, str, str | None]]] = tuple
    #: what the primitives mean: which check says a thing is held, where it lies
    meanings: Meanings = field(default_factory=lambda: Meanings({}, {}))

    def yes_or_no(self, tree: Node, snap: Snapshot,
                  ask: Callable[[Node], Status] | None = None) -> str | None:
        """The answer to a plan of checks only, or of steps that end in checks ("go check
        the stove": "No, the stove is off.", not "I couldn't finish"), from the statuses in
        `snap`; None for any other plan, one still running, or one whose steps failed.
        `ask` reads a check the plan never reached once one had failed ("check the stove
        and the tv": "No, the stove is off and the tv is off.", not the stove alone)."""
        checks = _checks(tree, "0") or _last_checks(tree)
        if not checks:
            return self._found_on_the_way(tree, snap)
        if any(self.speaker.state(c) is None for c, _ in checks):
            return None
        by_id = snap.by_id()
        found: list[str] = []
        for check, node_id in checks:
            state = by_id.get(node_id)
            status = state.status if state is not None else Status.INVALID
            if status is Status.INVALID and found and ask is not None:
                status = ask(check)
            if status is Status.FAILURE:
                other = negated(check)
                found.append(self.speaker.state(other) or "")
        if found:
            return self.phrases.say("answer_no", state=join_words(found))
        if snap.status is not Status.SUCCESS:
            return None
        said = join_words([self.speaker.state(c) or "" for c, _ in checks])
        return self.phrases.say("answer_yes", state=said)

    def _found_on_the_way(self, tree: Node, snap: Snapshot) -> str | None:
        """"go check the stove and the tv", checked at each (`_checks_on_the_way`): what
        it found of each, once the plan ran to its end ("No, the stove is off and the tv is
        on."); None for any other plan, or one a step of stopped (a drive blocked)."""
        checks = _checks_on_the_way(tree)
        if not checks or snap.status is not Status.SUCCESS or any(
                self.speaker.state(c) is None for c, _ in checks):
            return None
        by_id = snap.by_id()
        held = [node_id in by_id and by_id[node_id].status is Status.SUCCESS
                for _, node_id in checks]
        found = [self.speaker.state(check if ok else negated(check)) or ""
                 for (check, _), ok in zip(checks, held, strict=True)]
        return self.phrases.say("answer_yes" if all(held) else "answer_no",
                                state=join_words(found))

    def where(self, said: str, entities: Sequence[Entity],
              facts: Mapping[str, Any], it: str | None = None) -> str | None:
        """Where the robot knows the thing named to be ("the mug": each mug; "it": `it`,
        the last thing talked about); None if `said` is no "where" question."""
        if not self.phrases.starts_with_word("where", said):
            return None
        text = normalise(said)
        # "where did you put the keys?": "you" is the robot here, not the user
        found = [m for m in mentions(text, entities) if m[2].kind != "user"]
        thing = next((e for e in entities if e.id == it), None)
        if not found and thing is not None and set(text.split()) & set(
                self.phrases.words.get("it", ())):
            text = f"{text} {thing.name.lower()}"  # "where is it?": where the phone is
            found = [m for m in mentions(text, entities) if m[2] is thing]
        if len(found) > 1:
            return self.phrases.say("where_what")
        said_words = set(text.split())  # "where are the mugs?": each mug
        words = text[found[0][0]:found[0][1]] if found else ""
        things = [e for e in entities
                  if (words in e.words() if found else
                      any(plural_of(w) in said_words - self.not_plurals
                          for w in e.words() if " " not in w))
                  and (e.kind in ("object", "room", "door")
                       or (e.kind in ("furniture", "obstacle") and e.room))]
        states = [self._where_one(e, facts) for e in things]
        if not states or not all(states):  # "where is the kitchen?", "where are they?"
            return self.phrases.say("where_what")
        return capitalised(self.phrases.say("where", state=join_words([s for s in states if s])))

    def holding(self, said: str, facts: Mapping[str, Any]) -> str | None:
        """"what are you holding?": what is in the gripper; None for any other words."""
        if not self.phrases.is_word("holding_question", said):
            return None
        held = facts.get("holding")
        if not held:
            return self.phrases.say("holding_nothing")
        held_check = self.meanings.condition(Check.HOLDS, str(held))
        return capitalised(str(self.speaker.state(held_check))) + "."

    def about_me(self, said: str, facts: Mapping[str, Any],
                 seen: Sequence[str]) -> str | None:
        """Questions about the robot itself, from its facts and what it sees now (`seen`,
        entity ids); None for any other words."""
        if self.phrases.is_word("where_robot", said):
            room, near = facts.get("robot_room"), facts.get("robot_near")
            if not room:
                return self.phrases.say("where_robot_unknown")
            if near and near != room:
                return self.phrases.say("where_robot_at", room=self.speaker.the(room),
                                        place=self.speaker.the(near))
            return self.phrases.say("where_robot", room=self.speaker.the(room))
        if self.phrases.starts_with_word("battery_question", said):
            return self.phrases.say("battery", percent=round(float(facts.get("battery", 0))))
        if self.phrases.is_word("see_question", said):
            if not seen:
                return self.phrases.say("sees_nothing")
            return self.phrases.say("sees", things=join_words([self.speaker.the(e)
                                                               for e in seen]))
        return None

    def on_place(self, said: str, entities: Sequence[Entity],
                 facts: Mapping[str, Any]) -> str | None:
        """"what is on the kitchen table?", "what's in the fridge?": the objects the robot
        knows to be there; None if `said` is no such question or names no one place."""
        if not self.phrases.starts_with_word("what_is_on", said):
            return None
        places = [e for _, _, e in mentions(normalise(said), entities)
                  if e.kind in PLACE_KINDS]
        if len(places) != 1:
            return None
        place = places[0]
        there = things_at(place, entities, facts)
        where = self.speaker.preposition(place.id)
        if not there:
            return self.phrases.say("nothing_there", where=where, place=self.speaker.the(place.id))
        things = join_words([self.speaker.the(e) for e in there])
        return capitalised(self.phrases.say("things_there", things=things, where=where,
                                            place=self.speaker.the(place.id),
                                            be="is" if len(there) == 1 else "are"))

    def devices_on(self, said: str, facts: Mapping[str, Any]) -> str | None:
        """"is anything on?": the devices that are on, or that none is; None for any other
        words."""
        if not self.phrases.is_word("anything_on", said):
            return None
        on = [d for d, state in (facts.get("devices") or {}).items() if state == "on"]
        if not on:
            return self.phrases.say("nothing_on")
        return capitalised(self.phrases.say("devices_on", things=join_words(
            [self.speaker.the(d) for d in on]), be="is" if len(on) == 1 else "are"))

    def open_things(self, said: str, facts: Mapping[str, Any]) -> str | None:
        """"is anything open?": the doors and containers that are open, or that none is;
        None for any other words."""
        if not self.phrases.is_word("anything_open", said):
            return None
        opened = [t for group in ("doors", "containers")
                  for t, state in (facts.get(group) or {}).items() if state == OPEN]
        if not opened:
            return self.phrases.say("nothing_open")
        return capitalised(self.phrases.say("things_open", things=join_words(
            [self.speaker.the(t) for t in opened]), be="is" if len(opened) == 1 else "are"))

    def _where_one(self, entity: Entity, facts: Mapping[str, Any]) -> str | None:
        """"the keys are on the shoe rack", "I'm holding the keys", "I don't know where the
        phone is"."""
        if entity.kind in ("room", "door"):
            return self._where_room(entity.id)
        place = facts["objects"].get(entity.id) if entity.kind == "object" else entity.room
        if not facts["known"].get(entity.id, True) or place is None:
            return self.speaker.state(inverter(self.meanings.condition(Check.KNOWS, entity.id)))
        if place == "robot":
            return self.speaker.state(self.meanings.condition(Check.HOLDS, entity.id))
        if place == "user":
            return self.phrases.say("where_user", thing=self.speaker.the(entity.id))
        return self.speaker.state(self.meanings.condition(Check.LIES, entity.id, str(place)))

    def _where_room(self, room: str) -> str | None:  # a room or a door
        """"the kitchen is next to the hallway (through the kitchen door) and the living
        room": the rooms it joins; a door, the rooms it is between; None when the world
        cannot say."""
        nexts = []
        for a, b, door in self.links():
            if door == room:
                return self.phrases.say("where_door", door=self.speaker.the(door),
                                        rooms=join_words([self.speaker.the(a),
                                                          self.speaker.the(b)]))
            if room in (a, b):
                other = self.speaker.the(b if a == room else a)
                nexts.append(other if door is None else self.phrases.say(
                    "where_room_door", room=other, door=self.speaker.the(door)))
        if not nexts:
            return None
        return self.phrases.say("where_room", room=self.speaker.the(room), rooms=join_words(nexts))

    def unmet_condition(self, tree: Node, snap: Snapshot) -> str | None:
        """What was found when a plan's first checks, the condition of its steps ("if the
        tv is on, turn it off"), did not hold: "the tv is off"; None when they held, or
        the plan does not start with checks."""
        if tree.type is not NodeType.SEQUENCE:
            return None
        by_id = snap.by_id()
        for index, step in enumerate(tree.children):
            found = _checks(step, f"0.{index}")
            if not found:
                return None
            for check, node_id in found:
                state = by_id.get(node_id)
                if state is not None and state.status is Status.FAILURE:
                    other = negated(check)
                    return self.speaker.state(other)
        return None


    def nothing_to_do(self, tree: Node, snap: Snapshot) -> str | None:
        """What was found when every step of a plan is a conditional whose check did not
        hold ("close the fridge if it is open", the fridge closed): "the fridge is not
        open"; None when a step did something (or was no conditional). A while loop
        counts when it ended on the plan's first tick, its check false from the start
        ("while the tv is off, wait", the tv on: "the tv is on")."""
        steps = tree.children if tree.type is NodeType.SEQUENCE else (tree,)
        prefix = "0." if tree.type is NodeType.SEQUENCE else ""
        by_id = snap.by_id()
        found: list[str] = []
        for index, step in enumerate(steps):
            node_id = f"{prefix}{index}" if prefix else "0"
            if not (is_when(step) or (is_while_loop(step) and snap.tick <= 1)):
                return None
            check = by_id.get(f"{node_id}.0")
            said = self.speaker.state(negated(step.children[0]))
            if check is None or check.status is not Status.FAILURE or said is None:
                return None
            found.append(said)
        return join_words(found) if found else None


def is_when(node: Node) -> bool:
    """when(C, X): an if_then_else whose else is nothing to do."""
    return (node.type is NodeType.IF_THEN_ELSE and len(node.children) == 3
            and node.children[2].type is NodeType.ALWAYS_SUCCESS)


def is_while_loop(node: Node) -> bool:
    """while_do_else(C, X, always_success): X again and again while C holds."""
    return (node.type is NodeType.WHILE_DO_ELSE and len(node.children) == 3
            and node.children[2].type is NodeType.ALWAYS_SUCCESS)


def only_checks(tree: Node) -> bool:
    """Whether `tree` only checks (reads the world, changes nothing)."""
    return bool(_checks(tree, "0"))


def _last_checks(tree: Node) -> list[tuple[Node, str]]:
    """The checks a plan's top sequence ends in, after the steps that do something (none
    if it ends in a step)."""
    if tree.type is not NodeType.SEQUENCE:
        return []
    out: list[tuple[Node, str]] = []
    for index in range(len(tree.children) - 1, 0, -1):
        found = _checks(tree.children[index], f"0.{index}")
        if not found:
            break
        out = found + out
    return out


def _checks_on_the_way(tree: Node) -> list[tuple[Node, str]]:
    """The checks a plan makes between its steps, each a step of its top sequence under
    force_success (what it found does not stop the plan: "go check the stove and the
    tv"); none if it has no such step, or one that does more than check."""
    if tree.type is not NodeType.SEQUENCE:
        return []
    out: list[tuple[Node, str]] = []
    for index, step in enumerate(tree.children):
        if step.type is NodeType.FORCE_SUCCESS:
            found = _checks(step.child, f"0.{index}.0")
            if not found:
                return []
            out += found
    return out


def _checks(node: Node, node_id: str) -> list[tuple[Node, str]]:
    """The checks a plan of checks only is made of, with their node ids: a condition or
    its negation, through sequences ("the tv is on and the remote is on the couch");
    empty when the plan does anything else."""
    if node.type is NodeType.CONDITION or (
            node.type is NodeType.INVERTER and node.child.type is NodeType.CONDITION):
        return [(node, node_id)]
    if node.type is not NodeType.SEQUENCE or not node.children:
        return []
    out: list[tuple[Node, str]] = []
    for i, child in enumerate(node.children):
        found = _checks(child, f"{node_id}.{i}")
        if not found:
            return []
        out += found
    return out
