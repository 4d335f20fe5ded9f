"""Requests to put a thing somewhere the words leave unsaid (the session's half for them).

- "put down the keys", "go to the kitchen and put it down": where the robot is when that
  step runs (the spot a full gripper is emptied at, or where the steps before take it).
- "put the keys back", "put it back where it was": where the thing lay before the robot
  picked it up (the session notes where each object lies at every turn).

Each becomes the plain request ("put the keys in the kitchen") and is read as a new task.
"""

from __future__ import annotations

import re
from collections.abc import Mapping
from typing import TYPE_CHECKING, Any

from diagbt_tui.bt.spec import Node
from diagbt_tui.dialogue import resolve
from diagbt_tui.dialogue.phrases import Phrases, capitalised, normalise
from diagbt_tui.dialogue.reply import Reply
from diagbt_tui.dialogue.speech import PlanSpeaker
from diagbt_tui.dialogue.teacher import mentions
from diagbt_tui.language.entities import Entity

if TYPE_CHECKING:
    from diagbt_tui.dialogue.disambiguator import Disambiguator

#: "put the keys back", "put it back where it was", "put the cup away", "return the keys":
#: back where the thing was before the robot picked it up
PUT_BACK = re.compile(
    r"^(?:put|place|bring|take|set) (?P<thing>.+?) (?:back|away)"
    r"(?: where (?:it|they) (?:was|were|belongs?)| where you found (?:it|them)| in its place)?$"
    r"|^return (?!to )(?P<other>.+?)$")


class PutRequests:
    """Put-down and put-back requests; `Session` provides the state declared here."""

    disambiguator: Disambiguator
    phrases: Phrases
    speaker: PlanSpeaker
    entities: list[Entity]
    names: dict[str, str]
    _last_object: str | None
    _was_at: dict[str, str]

    def facts(self) -> dict[str, Any]:
        raise NotImplementedError

    def _new_task(self, text: str, answered: set[tuple[str, str]] | None = None) -> list[Reply]:
        raise NotImplementedError

    def _name_of(self, entity_id: str) -> str:
        raise NotImplementedError

    def _note_places(self, facts: Mapping[str, Any]) -> None:
        """Where each object lies now, remembered for "put it back" once it is picked up."""
        for obj, where in facts["objects"].items():
            if where and where != "robot":
                self._was_at[str(obj)] = str(where)

    def _put_back(self, request: str) -> list[Reply] | None:
        """"put the keys back": where the keys lay before the robot picked them up (said
        so when they are there already); None when the request is no such thing, or the
        thing never moved."""
        m = PUT_BACK.match(normalise(request))
        if m is None:
            return None
        named = [e.id for _, _, e in mentions(request, self.entities) if e.kind == "object"]
        facts = self.facts()
        thing = named[0] if named else (facts.get("holding") or self._last_object)
        place = self._was_at.get(str(thing or ""))
        if not thing or not place:
            return None
        where = self.speaker.preposition(place)
        if facts["objects"].get(thing) == place:  # "put it away" once it is back
            said = self.phrases.say("already_back", thing=self._name_of(thing), where=where,
                                    place=self._name_of(place))
            return [Reply("info", capitalised(said))]
        return self._new_task(f"put the {self.names.get(thing, thing)} {where} "
                              f"{self._name_of(place)}")

    def _put_down_here(self, request: str, understood: Any) -> list[Reply] | None:
        """"put down the keys", "put it down": a step that names no place, for the thing
        the robot holds then, puts it down where the robot is then (the spot a full
        gripper is emptied at, or where the steps before it take the robot: "go to the
        kitchen and put down the keys"); None for anything else, and when a step said
        after it runs before it ("... after going to the kitchen": not grounded yet)."""
        problem = getattr(understood, "problem", None)
        param = getattr(problem, "param", "")
        if getattr(problem, "skill", "") != "place" or param not in ("target", "object"):
            return None
        before = _steps_before(understood)
        if before is None:
            return None
        held, spot = self.disambiguator.after(before)
        about = str(getattr(problem, "about", ""))
        named = [e.id for _, _, e in mentions(about, self.entities)]
        if not held and not named:  # "put it down" with the gripper empty
            return [Reply("info", self.phrases.say("nothing_to_put_down"))]
        if param != "target":
            return None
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
        thing = self._name_of(held) if named else next(
            (w for w in ("them", "it") if re.search(rf"\b{w}\b", about)), self._name_of(held))
        where = "in" if entity.kind == "room" else "on"
        said = resolve.substitute(request, about, f"put {thing} {where} {self._name_of(entity.id)}")
        return None if said == request else self._new_task(said)


def _steps_before(understood: Any) -> list[Node] | None:
    """The steps that run before the step `understood` stopped at, as leaves in the order
    they run (the structure's order; grounded, so said before it too); None when one of
    them was said after it ("put down the keys after going to the kitchen")."""
    parsed, groundings = getattr(understood, "parsed", None), getattr(understood, "groundings", [])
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
