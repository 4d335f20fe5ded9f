"""Checks a tree before it runs, against the skills and the world; repairs or asks.

The walk (`plan_walk.py`) follows the tree in execution order and keeps a small model
of what the plan changes (`plan_state.py`: what the gripper holds, which doors and
containers it opens, which objects it will have seen). Standard repairs are made with
no question (`repairs.py`, by what each step needs: `step_needs.py`): a closed door on
the way gets `go_to(door), open(door)` before the step, a closed container holding the
target gets `open(container)`, and so does one a thing is put into; a pick of what is
already held is dropped; a run of door closings ("close all the doors") is put in an
order, each from a side, that never needs a closed door again (`door_closings.py`).
Anything else that cannot hold becomes one `Conflict` at a time (`conflicts.py`), which
the session turns into a question (templates in skills/dialogue.yaml) and repairs with
the answer:

    result = disambiguator.check(sequence(go_to("bedroom"), pick("keys")))
    result.tree       # sequence(go_to(bedroom_door), open(bedroom_door), go_to(bedroom),
                      #          go_to(keys), pick(keys))   the bedroom door closed
    result.conflict   # None; Conflict(UNKNOWN_PLACE, "0.1", "keys") if nobody knew where
"""

from __future__ import annotations

from collections.abc import Callable, Iterable, Mapping, Sequence
from typing import Any

from diagbt_tui.bt.spec import Node, NodeType, fallback, sequence, subtree
from diagbt_tui.dialogue.check_world import CheckWorld
from diagbt_tui.dialogue.closing import Link
from diagbt_tui.dialogue.conflicts import (
    CheckResult,
    Conflict,
    ConflictChecks,
    ConflictFound,
    ConflictKind,
)
from diagbt_tui.dialogue.plan_state import DoorGuards, PlanState, WalkRecord
from diagbt_tui.dialogue.plan_walk import PlanWalk, single
from diagbt_tui.dialogue.repairs import fill_step, unrepaired
from diagbt_tui.language.entities import Entity
from diagbt_tui.memory.semantics import Meanings, roles_of
from diagbt_tui.memory.skill import Param, Skill

__all__ = ["CheckResult", "Conflict", "ConflictKind", "Disambiguator", "DoorGuards", "last_seen",
           "unrepaired"]

#: The kinds of things that never move: a drive to one has the same doors on its way.
_FIXED = frozenset({"room", "door"})


class Disambiguator:
    """Runs the checks; knows the entities by id and the skills by name."""

    def __init__(
        self,
        entities: Iterable[Entity],
        skills: Callable[[], Sequence[Skill]],
        facts: Callable[[], Mapping[str, Any]],
        closed_doors_on_way: Callable[[str], list[str]],
        near: Callable[[str], bool] = lambda target: False,
        links: Callable[[], Sequence[Link]] = lambda: (),
        members: Callable[[str], Sequence[str]] = lambda set_name: (),
        doors_between: Callable[[str | None, str], list[str]] = lambda start, target: [],
    ) -> None:
        self.entities = {e.id: e for e in entities}
        self.roles = roles_of(self.entities.values())
        self._skills = skills
        self._facts = facts
        self._doors = closed_doors_on_way
        self._near = near
        self._links = links
        self._members = members
        self._doors_between = doors_between

    def check(self, tree: Node, answered: Iterable[tuple[str, str]] = (),
              after: Node | None = None, guards: DoorGuards | None = None) -> CheckResult:
        """Repair what a standard step fixes; stop at the first conflict not yet answered.

        `after`: a plan that runs first (an appended step is checked against the state
        that plan leaves, not the world as it is now). `guards`: the tree may run at any
        time (a skill): each door on a drive's way gets a guard, open or closed now.
        """
        world = self._world()
        if guards is None:
            tree = self._looks_first(tree, world.facts)
        state = PlanState(world.facts.get("holding") or None)
        if after is not None:
            PlanWalk(world, ConflictChecks.none(world), WalkRecord()).walk(after, "0", state)
        checks = ConflictChecks(world, answered if isinstance(answered, set) else set(answered))
        record = WalkRecord()
        try:
            out = PlanWalk(world, checks, record, guards).walk(tree, "0", state)
        except ConflictFound as found:
            return CheckResult(tree, record.notes, record.repairs, found.conflict)
        return CheckResult(single(out), record.notes, record.repairs)

    def guards_for(self, params: Sequence[Param]) -> DoorGuards:
        """The guards of a skill with `params`, which starts wherever it is called: a
        parameter that takes a room or a door, which stay where they are, may be each of
        the world's (in the world's order), so a drive to it gets the doors on the way to
        each; things that move do not."""
        kinds = {p.name: p.type for p in params if p.type in _FIXED}
        return DoorGuards({name: tuple(e.id for e in self.entities.values() if e.kind == kind)
                           for name, kind in kinds.items()}, starts_anywhere=True)

    def after(self, steps: Sequence[Node]) -> tuple[str | None, str]:
        """What the gripper holds and where the robot is once `steps` have run, by the walk
        `check` makes (its repairs included, no question asked): "go to the kitchen and put
        down the keys" puts them down in the kitchen. At a thing is at what it is on;
        with no step that moves it the robot is where it is now (`put_down_spot`)."""
        world = self._world()
        state = PlanState(world.facts.get("holding") or None)
        walk = PlanWalk(world, ConflictChecks.none(world), WalkRecord())
        for index, step in enumerate(steps):
            walk.walk(step, str(index), state)
        where = state.at or self.put_down_spot()
        return state.holding, self._not_inside(
            str((world.facts.get("objects") or {}).get(where) or where))

    def _world(self) -> CheckWorld:
        """The world as a check reads it, its facts as they are now."""
        return CheckWorld(self.entities, self.roles, self._facts(), Meanings.of(self._skills()),
                          self._skills, self._doors, self._near, self._links, self._members,
                          self._doors_between)

    # --- repairs from answers -------------------------------------------------------------
    def fill_step(self, vessel: str) -> Node | None:
        """The step that fills `vessel` with water (the primitive that sets what it holds
        to water), None when no primitive declares one."""
        return fill_step(self._skills(), vessel)

    def search_plan(self, obj: str, rooms: Sequence[str]) -> Node:
        """How to find `obj`: first where the robot last saw it, when it did (`last_seen`
        in the facts), then the learned skill that finds things, or each room in turn (the
        room it was seen in left out: looking there was the first branch).

            search_plan("remote", ["kitchen", "living_room"])
            # fallback(sequence(go_to(coffee_table), look_for(remote)),
            #          sequence(go_to(kitchen), look_for(remote)))
        """
        means = Meanings.of(self._skills())
        place, room = last_seen(self._facts(), obj) or (None, None)
        first = [] if place is None else [self._look_at(means, place, obj)]
        locator = self._locator()
        if locator is not None:
            found = subtree(locator.name, **{locator.params[0].name: obj})
            return fallback(*first, found) if first else found
        return fallback(*first, *[self._look_at(means, r, obj) for r in rooms if r != room])

    def _looks_first(self, tree: Node, facts: Mapping[str, Any]) -> Node:
        """`tree` with each call of the learned locator for a thing whose place the robot
        does not know but where it last saw it (`last_seen`) tried after a look there:
        find(remote) -> fallback(sequence(go_to(couch), look_for(remote)), find(remote)).
        A locator call that is already a search's last branch stays as it is."""
        if not any(_moved_since_seen(facts, obj) for obj in facts.get("last_seen") or {}):
            return tree
        locator = self._locator()
        if locator is None:
            return tree
        return self._look_before(tree, locator, Meanings.of(self._skills()), facts)

    def _look_before(self, node: Node, locator: Skill, means: Meanings,
                     facts: Mapping[str, Any]) -> Node:
        def calls(child: Node) -> bool:
            return child.type is NodeType.SUBTREE and child.name == locator.name

        if calls(node):
            obj = str(node.arg(locator.params[0].name))
            seen = last_seen(facts, obj)
            if seen is None or not _moved_since_seen(facts, obj):
                return node
            return fallback(self._look_at(means, seen[0], obj), node)
        if not node.children or (node.type is NodeType.FALLBACK and calls(node.children[-1])):
            return node
        return node.with_children([self._look_before(c, locator, means, facts)
                                   for c in node.children])

    @staticmethod
    def _look_at(means: Meanings, place: str, obj: str) -> Node:
        """Drive to `place` and look for `obj` there."""
        return sequence(means.drive_to(place), means.step(lambda s: bool(s.sees), obj))

    def _locator(self) -> Skill | None:
        """A learned skill that finds an object (its tree looks for "{param}")."""
        for skill in self._skills():
            if skill.tree is None or len(skill.params) != 1 or skill.params[0].type != "object":
                continue
            placeholder = "{" + skill.params[0].name + "}"
            means = Meanings.of(self._skills())
            if any(means.of_step(leaf.name).sees and placeholder in leaf.arg_map.values()
                   for leaf in skill.tree.leaves()):
                return skill
        return None

    def put_down_spot(self) -> str:
        """Where to put the held thing down: what the robot is at, else its room. A door
        is no spot: it stands between two rooms (a door's room is its first one)."""
        facts = self._facts()
        near = facts.get("robot_near")
        entity = self.entities.get(str(near)) if near else None
        if entity is not None and entity.kind == "door":
            near = None
        return self._not_inside(str(near or facts.get("robot_room") or ""))

    def _not_inside(self, spot: str) -> str:
        """Where putting down at `spot` puts the thing: a container's room's first surface
        (the world's order), else that room; any other spot is itself. Holding the remote
        at the fridge, it goes on the counter, never into the fridge."""
        entity = self.entities.get(spot)
        if entity is None or "container" not in entity.categories:
            return spot
        surfaces = [e.id for e in self.entities.values()
                    if "surface" in e.categories and e.room == entity.room]
        return surfaces[0] if surfaces else entity.room or spot


def last_seen(facts: Mapping[str, Any], obj: str) -> tuple[str, str] | None:
    """Where the robot last saw `obj`, by the facts' `last_seen`: (place, room), None if
    it never did. last_seen(facts, "remote")  # ("couch", "living_room")"""
    entry = (facts.get("last_seen") or {}).get(obj)
    return (str(entry["place"]), str(entry["room"])) if entry else None


def _moved_since_seen(facts: Mapping[str, Any], obj: str) -> bool:
    """Whether the robot saw `obj` once but does not know where it is now."""
    return last_seen(facts, obj) is not None and not (facts.get("known") or {}).get(obj, True)
