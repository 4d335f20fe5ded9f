"""What a check reads of the world and the skills, fixed for one walk.

The facts are read once when the check begins; where the plan has changed a thing the
walk's `PlanState` says so, and the questions here take both into account:

    world.room_of("kitchen_table")     # "kitchen": the room a place is in
    world.liquid("kettle", state)      # False while the kettle is empty and not filled
    world.the("red_mug")               # "the red mug", as a repair's reason names it
"""

from __future__ import annotations

from collections.abc import Callable, Mapping, Sequence
from dataclasses import dataclass
from typing import Any

from diagbt_tui.bt.spec import ArgValue
from diagbt_tui.dialogue.closing import Link
from diagbt_tui.dialogue.plan_state import UNKNOWN_PLACE, PlanState
from diagbt_tui.language.entities import Entity
from diagbt_tui.memory.semantics import OPEN, Meanings, Semantics
from diagbt_tui.memory.skill import Skill

#: The world's facts that are no thing's state (the rest map ids to states).
_NOT_STATES = frozenset({"objects", "known"})


@dataclass(frozen=True)
class CheckWorld:
    """The entities by id, the world's facts at the check's start, the skills' meanings,
    and the session's questions about the world (the doors on the way to a place, ...)."""

    entities: Mapping[str, Entity]
    roles: Mapping[str, str]
    facts: Mapping[str, Any]
    means: Meanings
    skills: Callable[[], Sequence[Skill]]
    doors_on_way: Callable[[str], list[str]]
    near: Callable[[str], bool]
    links: Callable[[], Sequence[Link]]
    members: Callable[[str], Sequence[str]]
    #: every door, open or closed, on the way from a place (None: the robot) to another
    doors_between: Callable[[str | None, str], list[str]] = lambda start, target: []

    def the(self, entity_id: str) -> str:
        """"the cup" for cup, "you" for the user: a thing named in a repair's reason."""
        if entity_id == "user":
            return "you"
        entity = self.entities.get(entity_id)
        return f"the {entity.name}" if entity is not None else entity_id.replace("_", " ")

    def skill(self, name: str) -> Skill | None:
        """The skill or primitive called `name`, None if there is none."""
        return next((s for s in self.skills() if s.name == name), None)

    def known(self, thing: str) -> bool:
        """Whether anybody knows where `thing` is."""
        return bool(self.facts.get("known", {}).get(thing, True))

    def lies_in(self, thing: str) -> object:
        """What `thing` lies in or on now (a place, a container, "robot", "user")."""
        return (self.facts.get("objects") or {}).get(thing)

    def closed(self, container: str) -> bool:
        """Whether `container` is a closed container now."""
        return bool(self.facts.get("containers", {}).get(container) == "closed")

    def role(self, role: str) -> str:
        """The world's thing of a category (the first in file order), "" if none."""
        return next((e.id for e in self.entities.values() if role in e.categories), "")

    def room_of(self, place: str | None) -> str | None:
        """The room the plan has the robot in at `place` (None: where it is now); None when
        it cannot say (at a door: which side?)."""
        if place is None:
            return str(self.facts.get("robot_room") or "") or None
        entity = self.entities.get(place)
        if entity is None or entity.kind == "door":
            return None
        return place if entity.kind == "room" else entity.room

    def room_now(self, place: str | None) -> str | None:
        """The room of a place the plan has brought the robot to, an object where it lies
        now (the entities' rooms are those of the start); None if it cannot say."""
        if place in (None, UNKNOWN_PLACE):
            return None
        entity = self.entities.get(str(place))
        if entity is not None and entity.kind == "object":
            lies = self.lies_in(str(place))
            return None if lies in (None, "robot", "user") else self.room_of(str(lies))
        return self.room_of(place)

    def opened(self, state: PlanState) -> dict[str, bool]:
        """Each door: open now, or opened by the plan so far."""
        return {d: v == OPEN or d in state.opened
                for d, v in (self.facts.get("doors") or {}).items()}

    def liquid(self, vessel: str | None, state: PlanState) -> bool:
        """Whether `vessel` holds a liquid when the plan gets there."""
        if not vessel:
            return False
        if vessel in state.liquid:
            return state.liquid[vessel]
        return bool((self.facts.get("contents") or {}).get(vessel, "empty") != "empty")

    def already(self, means: Semantics, args: Mapping[str, ArgValue], state: PlanState) -> bool:
        """Whether every thing the step sets is in that state now, untouched by the plan
        so far: the step is done where the robot is ("close the bedroom door", shut
        already). A step that sets nothing is never done already."""
        if not means.sets:
            return False
        for param, wanted in means.sets.items():
            target = str(args.get(param, ""))
            if target in state.changed or target in state.opened:
                return False
            if not any(isinstance(states, Mapping) and states.get(target) == wanted
                       for key, states in self.facts.items() if key not in _NOT_STATES):
                return False  # the microwave opens and switches on: either fact may say
        return True
