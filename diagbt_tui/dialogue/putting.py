"""Requests to put a thing somewhere the words leave unsaid: `PutRequests`.

- "put down the keys", "go to the kitchen and put it down": where the robot is when that
  step runs (the spot a full gripper is emptied at, or where the steps before take it).
- "put the keys back", "put it back where it was": where the thing lay before it was
  last moved (the session notes where each object lies at every turn).

Each becomes the plain request ("put the keys in the kitchen") and is read as a new task:

    putting.put_back("put the keys back")   # "put the keys on the shoe rack", planned
"""

from __future__ import annotations

import re
from collections.abc import Callable, Mapping, Sequence
from typing import TYPE_CHECKING, Any

from diagbt_tui.bt.spec import Node
from diagbt_tui.dialogue import resolve
from diagbt_tui.dialogue.conversation import Conversation
from diagbt_tui.dialogue.gathering import room_now, room_of
from diagbt_tui.dialogue.phrases import Phrases, capitalised, join_words, name_of, normalise
from diagbt_tui.dialogue.reply import Reply, ReplyKind
from diagbt_tui.dialogue.speech import PlanSpeaker
from diagbt_tui.dialogue.turns import Turns
from diagbt_tui.dialogue.wording import mentions
from diagbt_tui.language.entities import Entity
from diagbt_tui.memory.semantics import Meanings

if TYPE_CHECKING:
    from diagbt_tui.dialogue.disambiguator import Disambiguator
    from diagbt_tui.language.understand import Understanding

#: "put the keys back", "put it back where it was", "put the cup away", "put away the
#: cup", "return the keys": back where the thing was before it was last moved (things,
#: not a plan that ends in "back": "take the keys to the couch and come back")
PUT_BACK = re.compile(
    r"^(?:put|place|bring|take|set) (?P<thing>(?:(?! then | to | into | onto | on | in ).)+?)"
    r" (?:back|away)"
    r"(?: where (?:it|they) (?:was|were|belongs?)| where you found (?:it|them)| in its place)?$"
    r"|^return (?!to )(?P<other>.+?)$"
    r"|^(?:put|place|set) (?:back|away) (?P<after>(?:the|my|your|this|that|these|those) "
    r"(?:(?! then | to | into | onto | on | in ).)+?)$")
#: where the things of "put the keys and the remote back" are cut apart
_THINGS = re.compile(r",? and |, ")


class PutRequests:
    """Put-down and put-back requests said as the plain request they stand for."""

    def __init__(self, conversation: Conversation, entities: Sequence[Entity], *,
                 disambiguator: Disambiguator, phrases: Phrases, speaker: PlanSpeaker,
                 meanings: Meanings, facts: Callable[[], dict[str, Any]],
                 turns: Turns) -> None:
        self.conversation = conversation
        self.entities = list(entities)
        self.names = {e.id: e.name for e in self.entities}
        self.disambiguator, self.phrases, self.speaker = disambiguator, phrases, speaker
        self.meanings, self.facts, self.turns = meanings, facts, turns

    def _the(self, entity_id: str) -> str:
        return name_of(self.names, entity_id)

    def note_places(self, facts: Mapping[str, Any]) -> None:
        """Where each object lies now and where it lay before it was last moved, for "put
        it back": after "take the keys to the kitchen", back is the shoe rack. A thing
        moved back where it was keeps that place, so "put it away" again says it is there."""
        for obj, where in facts["objects"].items():
            obj, where = str(obj), str(where or "")
            if not where or where == "robot":
                continue
            before = self.conversation.lies_at.get(obj)
            if before is None:
                self.conversation.was_at[obj] = where
            elif where != before and where != self.conversation.was_at.get(obj):
                self.conversation.was_at[obj] = before
            self.conversation.lies_at[obj] = where

    def _them(self, parts: list[str]) -> list[str]:
        """"put them back" after a plan that moved several things: each of them; [] for
        any other words, or a plan that moved one thing."""
        tree = self.conversation.plan.tree
        if [p.strip() for p in parts] != ["them"] or tree is None:
            return []
        moved = [str(leaf.arg(self.meanings.of_step(leaf.name).holds, "")) for leaf
                 in tree.leaves() if self.meanings.of_step(leaf.name).holds]
        moved = list(dict.fromkeys(m for m in moved if m))
        return moved if len(moved) > 1 else []

    def put_back(self, request: str) -> list[Reply] | None:
        """"put the keys (and the remote) back": each where it lay before it was last moved
        (said so when it is there already, or handed over); None when the request is no such thing
        ("bring me the cup and come right back": not each part names a thing), or a thing
        never moved."""
        m = PUT_BACK.match(normalise(request))
        if m is None:
            return None
        parts = _THINGS.split(m.group("thing") or m.group("other") or m.group("after"))
        named = [[e.id for _, _, e in mentions(p, self.entities) if e.kind == "object"][:1]
                 for p in parts]
        if len(parts) > 1 and not all(named):
            return None
        facts = self.facts()
        things = [n[0] for n in named if n] or self._them(parts) or [
            str(facts.get("holding") or self.conversation.last_object or "")]
        steps: list[str] = []
        there: list[Reply] = []
        handed: list[str] = []  # "take them back" after giving two: one line for both
        for thing in things:
            place = self.conversation.was_at.get(thing)
            if not thing or not place:
                return None
            where = self.speaker.preposition(place)
            if facts["objects"].get(thing) == "user":  # handed over: out of the robot's reach
                handed.append(self._the(thing))
            elif facts["objects"].get(thing) == place:  # "put it away" once it is back
                there.append(Reply(ReplyKind.INFO, capitalised(self.phrases.say(
                    "already_back", thing=self._the(thing), where=where,
                    place=self._the(place)))))
            else:
                steps.append(f"put the {self.names.get(thing, thing)} {where} "
                             f"{self._the(place)}")
        if handed:
            there.insert(0, Reply(ReplyKind.INFO, self.phrases.say("back_from_user",
                                                           thing=join_words(handed))))
        return there + (self.turns.new_task(" and ".join(steps)) if steps else [])

    def put_down_here(self, request: str, understood: Understanding) -> list[Reply] | None:
        """"put down the keys", "put it down": a step that names no place, for the thing
        the robot holds then, puts it down where the robot is then (the spot a full
        gripper is emptied at, or where the steps before it take the robot: "go to the
        kitchen and put down the keys"; after such steps a thing it does not hold is
        fetched first); None for anything else, and when a step said after it runs before
        it ("... after going to the kitchen": not grounded yet)."""
        problem = understood.problem
        if problem is None:
            return None
        param = problem.param
        puts = self.meanings.of_step(problem.skill).puts
        if puts is None or not puts[1].param or param not in (puts[0], puts[1].param):
            return None  # only a put onto a place the words name
        before = steps_before(understood)
        if before is None:
            return None
        held, spot = self.disambiguator.after(before)
        about = problem.about
        if param == "target" and self.phrases.is_word("floor", about):
            return self._on_the_floor(request, about, held, spot)
        if problem.kind == "unknown_entity":
            return None  # "put the movie into the xbox": the thing unknown is named
        found = [e for _, _, e in mentions(about, self.entities)]
        named = [e.id for e in found]
        unnamed = _unnamed(about, self.phrases)
        if not held and not named and unnamed:  # "toss the paper in the trash"
            return [Reply(ReplyKind.QUESTION,
                          self.phrases.say("unknown_entity_none", word=unnamed))]
        if not held and not named:  # "put it down" with the gripper empty
            return [Reply(ReplyKind.INFO, self.phrases.say("nothing_to_put_down"))]
        if param != "target":
            return None
        objects = [e.id for e in found if e.kind == "object"]
        if not before and len(named) == len(objects) == 1 and held != objects[0]:
            # "put down the cup" with no cup in the gripper: said, nothing asked
            return [Reply(ReplyKind.INFO, self.phrases.say("not_holding_it",
                                                   thing=self.speaker.the(objects[0])))]
        if before and len(named) == len(objects) == 1:
            held = objects[0]
        if not held or (named and named != [held]):
            return None
        entity = next((e for e in self.entities if e.id == spot), None)
        if entity is not None and entity.kind not in ("furniture", "room"):
            room = entity.room or (None if before else self.facts().get("robot_room"))
            entity = next((e for e in self.entities if e.id == room), None)
        if entity is None:
            return None
        # in plain words ("drop the keys in the kitchen" would read as the check "in the
        # kitchen"), with the user's "it" (a step after an if that says it is guarded too)
        thing = self._the(held) if named else next(
            (w for w in ("them", "it") if re.search(rf"\b{w}\b", about)), self._the(held))
        where = "in" if entity.kind == "room" else "on"
        said = resolve.substitute(request, about, f"put {thing} {where} {self._the(entity.id)}")
        return None if said == request else self.turns.new_task(said)

    def _on_the_floor(self, request: str, about: str, held: str | None,
                      spot: str) -> list[Reply] | None:
        """"put the cup on the floor" (`floor` words): down in a room -- the one the robot
        is in then (`spot`'s) for the thing it holds, else the one the thing named is in
        ("I'm not holding anything to put down"; holding it: "I'll put the cup on the
        cup"); None when no room is known."""
        named = [e for _, _, e in mentions(request, self.entities) if e.kind == "object"]
        thing = named[0] if len(named) == 1 else None
        room = room_of(spot, self.entities)
        if thing is not None and thing.id != held:
            room = room_now(thing.id, self.entities, self.facts())
        if room is None:
            return None
        place = f"in {self._the(room)}"
        said, count = re.subn(rf"\b(?:on|onto|on to|to|in|into|down on) {re.escape(about)}\b",
                              place, request, count=1)
        return self.turns.new_task(said) if count else None


def _unnamed(about: str, phrases: Phrases) -> str:
    """The words of `about` that name something the world does not know ("trash" in
    "in the trash"), "" when it only points ("it", "them", "down")."""
    pointing = phrases.words.get("it", frozenset()) | {
        "it", "them", "that", "this", "these", "those", "down", "the", "a", "an", "my", "your",
        "some", "in", "on", "into", "onto", "put", "place", "set", "drop", "here", "there"}
    words = [w for w in normalise(about).split() if w not in pointing]
    return " ".join(words[-2:])


def steps_before(understood: Understanding) -> list[Node] | None:
    """The steps that run before the step `understood` stopped at, as leaves in the order
    they run (the structure's order; grounded, so said before it too); None when one of
    them was said after it ("put down the keys after going to the kitchen")."""
    parsed, groundings = understood.parsed, understood.groundings
    if parsed is None or parsed.structure is None or not groundings:
        return None
    stopped = len(groundings) - 1  # the clause index of the step with the problem
    order = [c.index for c in parsed.structure.clauses()]
    if stopped not in order or sorted(order[:order.index(stopped)]) != list(range(stopped)):
        return None
    steps: list[Node] = []
    for index in order[:order.index(stopped)]:
        g = groundings[index][0]
        if g.skill is None:
            return None
        steps += [Node(g.skill.node_type, name=g.skill.name, args=args)
                  for args in (g.each or (g.args,))]
    return steps
