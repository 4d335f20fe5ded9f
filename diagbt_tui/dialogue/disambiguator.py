"""Checks a tree before it runs, against the skills and the world; repairs or asks.

The walk follows the tree in execution order and keeps a small model of what the
plan changes (what the gripper holds, which doors and containers it opens, which
objects it will have seen). Standard repairs are made with no question: a closed
door on the way gets `go_to(door), open(door)` before the step, a closed container
holding the target gets `open(container)`, and so does one a thing is put into; a pick
of what is already held is dropped; a run of door closings ("close all the doors") is put
in an order, each from a side, that never needs a closed door again (`closing.py`).
Anything else that cannot hold becomes one `Conflict` at a time, which the session
turns into a question (templates in skills/dialogue.yaml) and repairs with the answer.
"""

from __future__ import annotations

from collections.abc import Callable, Iterable, Iterator, Mapping, Sequence
from dataclasses import dataclass, field
from enum import StrEnum
from typing import Any

from diagbt_tui.bt.loops import bind_item
from diagbt_tui.bt.spec import (
    SWITCH_CASES,
    Node,
    NodeType,
    action,
    fallback,
    placeholder,
    sequence,
    switch,
)
from diagbt_tui.dialogue.closing import Link, close_order, one_side_strands
from diagbt_tui.language.entities import Entity
from diagbt_tui.memory.semantics import CLOSED, OPEN, Check, Meanings, Semantics, roles_of
from diagbt_tui.memory.skill import Skill

# What each step needs and changes is read from the primitives' `means:` declarations
# (skills/primitives.yaml, memory/semantics.py), never from their names: a step with
# `at:` drives (a closed door on the way is a repair), `holds:` picks (the object within
# reach and seen), `puts:` puts the held thing down, `needs: {near: ...}` is done at its
# target or at the world's thing of a role (the robot goes there first), `sets:` leaves
# a thing in a state (one in it already is done at once: "the tv was already off"),
# `leaves:` takes the robot out of a room to one it picks when it runs, `looks:` says
# what is in sight (at a closed container it opens it first), `sees:` finds a thing.
#: The world's facts that are no thing's state (the rest map ids to states).
_NOT_STATES = frozenset({"objects", "known"})


class ConflictKind(StrEnum):
    """Why a step cannot run as planned."""

    HOLDING_OTHER = "holding_other"  #: the gripper holds something else ("put the cup down?")
    UNKNOWN_PLACE = "unknown_place"  #: nobody knows where the thing is ("shall I look for it?")
    WITH_USER = "with_user"  #: the user has the thing: said, never asked
    EMPTY_VESSEL = "empty_vessel"  #: a vessel to pour from is empty ("shall I fill it first?")


@dataclass(frozen=True)
class Conflict:
    """Something that cannot hold: `kind`, the node (its id in the checked tree), the thing."""

    kind: ConflictKind
    node_id: str
    subject: str  # the entity id the question is about
    held: str = ""  # holding_other: what the gripper holds


@dataclass
class CheckResult:
    """The tree with standard repairs, what to say about them, and the first conflict."""

    tree: Node | None
    notes: list[str] = field(default_factory=list)
    repairs: int = 0
    conflict: Conflict | None = None


@dataclass
class _State:
    holding: str | None
    opened: set[str]
    seen: set[str]
    at: str | None = None  # where the plan has brought the robot so far
    changed: set[str] = field(default_factory=set)  # opened, closed or switched by the plan
    liquid: dict[str, bool] = field(default_factory=dict)  # vessel -> holds a liquid, by then


#: `_State.at` after branches that end in different places: every later step goes there.
UNKNOWN_PLACE = "?"


def _copy(state: _State) -> _State:
    return _State(state.holding, set(state.opened), set(state.seen), state.at,
                  set(state.changed), dict(state.liquid))


def _restore(state: _State, saved: _State) -> None:
    """Back to `saved`, but `changed` stays as it is: a branch that ran may have changed
    a thing all the same (it only grows, so `saved`'s is part of it)."""
    state.holding, state.opened, state.seen, state.at = (
        saved.holding, set(saved.opened), set(saved.seen), saved.at)


class _Stop(Exception):
    def __init__(self, conflict: Conflict) -> None:
        self.conflict = conflict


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
    ) -> None:
        self.entities = {e.id: e for e in entities}
        self.roles = roles_of(self.entities.values())
        self._skills = skills
        self._facts = facts
        self._doors = closed_doors_on_way
        self._near = near
        self._links = links
        self._members = members
        self._notes: list[str] = []
        self._repair_only = False  # a walk that only follows what a plan does (see `after`)

    # --- checking --------------------------------------------------------------------
    def check(self, tree: Node, answered: Iterable[tuple[str, str]] = (),
              after: Node | None = None) -> CheckResult:
        """Repair what a standard step fixes; stop at the first conflict not yet answered.

        `after`: a plan that runs first (an appended step is checked against the state
        that plan leaves, not the world as it is now).
        """
        facts = self._facts()
        self._facts_now = facts
        self._means = Meanings.of(self._skills())
        state = _State(facts.get("holding") or None, set(), set())
        self._answered: set[tuple[str, str]] = _EVERYTHING
        if after is not None:
            self._follow(after, "0", state)
        self._answered = answered if isinstance(answered, set) else set(answered)
        self._notes = []
        self._repairs = 0
        try:
            out = self._walk(tree, "0", state)
        except _Stop as stop:
            return CheckResult(tree, self._notes, self._repairs, stop.conflict)
        new = _single(out, tree)
        return CheckResult(new, self._notes, self._repairs)

    def _follow(self, node: Node, node_id: str, state: _State) -> None:
        """The walk of a plan only to know the state it leaves: nothing stops it (a thing the
        user has is said when the plan itself is checked; here it leaked out as an error,
        "pick up the cup and put it down here" with the cup handed over)."""
        self._repair_only = True
        try:
            self._walk(node, node_id, state)
        finally:
            self._repair_only = False

    def _walk(self, node: Node, node_id: str, state: _State) -> list[Node]:
        if node.type in (NodeType.ACTION, NodeType.CONDITION):
            return self._leaf(node, node_id, state)
        if node.type is NodeType.FOR_EACH:
            return [self._loop(node, node_id, state)]
        if node.type is NodeType.SUBTREE:
            self._subtree_grip(node, node_id, state)
            self._subtree_reach(node, node_id, state.holding)
            self._subtree_effects(node, state)
            return [node]
        kids: list[Node] = []
        walked: list[Node] = []
        entry, ends = _copy(state), []
        steps = (self._in_order(node.children, state) if node.type is NodeType.SEQUENCE
                 else enumerate(node.children))
        for index, child in steps:
            walked.append(child)
            if node.type is NodeType.FALLBACK and index:
                _restore(state, entry)  # a later branch runs only when the ones before failed
            if node.type is NodeType.IF_THEN_ELSE and index == 1:
                entry = _copy(state)  # the else branch runs after the check, as the then
                _holds_after(node.children[0], state, self._means)
            if node.type is NodeType.IF_THEN_ELSE and index == 2:
                _restore(state, entry)
            out = self._walk(child, f"{node_id}.{index}", state)
            if index or node.type is not NodeType.IF_THEN_ELSE:
                ends.append(_copy(state))
            if node.type is NodeType.SEQUENCE:
                kids += out
                _holds_after(child, state, self._means)
            elif out:
                kids.append(_single(out, child) or child)
            else:
                kids.append(child)
        if node.type in (NodeType.FALLBACK, NodeType.IF_THEN_ELSE) and len(ends) > 1:
            # the plan goes on as the first branch leaves it; where the robot is depends
            # on which branch ran
            _restore(state, ends[0])
            if len({end.at for end in ends}) > 1:
                state.at = UNKNOWN_PLACE
        if kids == list(node.children) and walked == kids:
            return [node]
        if not kids:
            return []
        return [node.with_children(kids)]

    def _loop(self, node: Node, node_id: str, state: _State) -> Node:
        """A for_each with the repairs each item needs, in the tree: its child becomes a
        switch on the item, one case per item that needs steps added ("go to each room":
        case bedroom opens the closed bedroom door first), the child as it was the
        default. Items are walked in the loop's order, so a door opened for one is open
        for the next. A loop over a set the world cannot list now, or with more items to
        repair than a switch holds, is left as it is; a switch on the item from an
        earlier check is made anew from its default."""
        base = node.child
        ref = placeholder(node.var)
        if base.type is NodeType.SWITCH and base.variable == ref:
            base = base.children[-1]
        items = node.members if node.members is not None else tuple(self._members(node.over))
        cases: dict[str, Node] = {}
        for item in items:
            bound = bind_item(base, node.var, item)
            repairs = self._repairs
            out = _single(self._walk(bound, f"{node_id}.0", state), bound)
            if out is not None and self._repairs > repairs:
                cases[item] = _unbound(out, node.var, item)
        state.at = UNKNOWN_PLACE  # in the last item's place, or where one stopped it
        if not cases or len(cases) > max(SWITCH_CASES):
            return node if base is node.child else node.with_children([base])
        for item in items:  # a switch has 2 cases at least: the next item as it is
            if len(cases) >= min(SWITCH_CASES):
                break
            cases.setdefault(item, base)
        ordered = {item: cases[item] for item in items if item in cases}
        return node.with_children([switch(ref, ordered, base)])

    def _in_order(self, kids: Sequence[Node], state: _State) -> Iterator[tuple[int, Node]]:
        """A sequence's steps with their indices, but a run of door closings ("close all the
        doors") in an order that never needs a closed door again, from the state the steps
        before leave (read lazily, as the walk goes); a drive it adds has the index of the
        closing it leads to (ids stay those of the checked tree)."""
        index = 0
        while index < len(kids):
            end = index
            while end < len(kids) and self._closed_door(kids[end], state):
                end += 1
            if end - index < 2 and not (end > index and self._strands(kids, index, state)):
                yield index, kids[index]
                index += 1
                continue
            yield from self._closings(kids, index, end, state)
            index = end

    def _strands(self, kids: Sequence[Node], at: int, state: _State) -> bool:
        """Whether the one door `kids[at]` closes could shut the robot away from where the
        next step goes (then it is closed from the side that does not)."""
        goal = self._room_of(_first_target(kids[at + 1:])) if at + 1 < len(kids) else None
        return goal is not None and one_side_strands(
            self._closed_door(kids[at], state) or "", self._links(), self._opened(state), goal)

    def _opened(self, state: _State) -> dict[str, bool]:
        """Each door: open now, or opened by the plan so far."""
        return {d: v == OPEN or d in state.opened
                for d, v in (self._facts_now.get("doors") or {}).items()}

    def _closings(self, kids: Sequence[Node], start: int, end: int,
                  state: _State) -> list[tuple[int, Node]]:
        doors = [self._closed_door(kid, state) or "" for kid in kids[start:end]]
        opened = self._opened(state)
        goal = self._room_of(_first_target(kids[end:])) if end < len(kids) else None
        plan = close_order(doors, self._links(), self._room_of(state.at), opened, goal)
        if plan is None:
            return list(enumerate(kids[start:end], start))
        out: list[tuple[int, Node]] = []
        for closing in plan:
            at = start + doors.index(closing.door)
            drive = self._means.drive_to(closing.side).with_repair(
                f"to close {self._the(closing.door)} from the side that leaves the way open")
            if closing.drive and _is_when(kids[at]):  # only if open: then
                check, close, nothing = kids[at].children
                out.append((at, kids[at].with_children([check, sequence(drive, close),
                                                         nothing])))
                continue
            if closing.drive:
                out.append((at, drive))
            out.append((at, kids[at]))
        return out

    def _closed_door(self, node: Node, state: _State) -> str | None:
        """The door a step closes, when the step is just that, or that only if the door is
        open ("close the open doors", "make sure the doors are closed") and it is open now
        or by then (a closed one is skipped when it runs: it needs no side)."""
        if _is_when(node):
            check, close = node.children[0], node.children[1]
            door = self._closed_door(close, state)
            shut = (check.type is NodeType.CONDITION
                    and _tests_open(self._means.of_step(check.name))
                    and door in check.arg_map.values())
            return door if door and shut and self._opened(state).get(door) else None
        sets = self._means.of_step(node.name).sets
        if node.type is not NodeType.ACTION or len(sets) != 1:
            return None
        param, value = next(iter(sets.items()))
        target = str(node.arg_map.get(param, ""))
        entity = self.entities.get(target)
        if value == CLOSED and entity is not None and entity.kind == "door":
            return target
        return None

    def _room_now(self, place: str | None) -> str | None:
        """The room of a place the plan has brought the robot to, an object where it lies
        now (the entities' rooms are those of the start); None if it cannot say."""
        if place in (None, UNKNOWN_PLACE):
            return None
        entity = self.entities.get(str(place))
        if entity is not None and entity.kind == "object":
            lies = (self._facts_now.get("objects") or {}).get(str(place))
            return None if lies in (None, "robot", "user") else self._room_of(str(lies))
        return self._room_of(place)

    def _room_of(self, place: str | None) -> str | None:
        """The room the plan has the robot in at `place` (None: where it is now); None when
        it cannot say (at a door: which side?)."""
        if place is None:
            return str(self._facts_now.get("robot_room") or "") or None
        entity = self.entities.get(place)
        if entity is None or entity.kind == "door":
            return None
        return place if entity.kind == "room" else entity.room

    def _leaf(self, node: Node, node_id: str, state: _State) -> list[Node]:
        args = node.arg_map
        means = self._means.of_step(node.name)
        before: list[Node] = []
        if means.at is not None:
            target = means.at.resolve(args, self.roles)
            if target and target == state.holding:
                self._note("already_holding", target)
                return []
            self._need_place(target, node_id, state)
            before += self._open_doors(target, state)
            before += self._open_container_of(target, state)
            state.at = target
        elif means.holds:
            obj = str(args.get(means.holds, ""))
            if obj and obj == state.holding:
                self._note("already_holding", obj)
                return []
            before += self._take(obj, node_id, state)
        elif means.puts is not None:
            obj = str(args.get(means.puts[0], ""))
            if obj and state.holding != obj:
                before += self._fetch(obj, node_id, state)
            target = means.puts[1].resolve(args, self.roles)
            before += self._approach(target, state)
            if means.puts[1].param:  # into a container (a role, the user, is no container)
                before += self._open_to_put_in(target, state)
            state.holding = None
        elif self._beyond_nearness(node.name):
            before += self._by_meaning(node, node_id, state)
        elif means.near is not None:
            target = means.near.resolve(args, self.roles)
            if target and self._already(means, args, state):
                if node_id.count(".") == 1:  # a step of the plan, under no condition
                    param, value = next(iter(means.sets.items()))  # "The fridge is already closed."
                    self._note("already_state", f"{args.get(param, '')}:{value}")
            elif target:
                before += self._approach(target, state)
            for param, value in means.sets.items():
                state.changed.add(str(args.get(param, "")))
                if value == OPEN:
                    state.opened.add(str(args.get(param, "")))
        elif means.sees:
            state.seen.add(str(args.get(means.sees, "")))
        elif means.leaves:
            before += self._way_out(str(args.get(means.leaves, "")), state)
        elif means.looks and state.at:
            before += self._open_to_put_in(state.at, state)
        else:
            before += self._by_meaning(node, node_id, state)
        for param, value in means.sets.items():  # a heater switched on heats what it holds
            if value == "on":
                self._need_liquid(str(args.get(param, "")), node_id, state, heats=True)
        if before:
            self._repairs += 1
        return [*before, node]

    def _subtree_grip(self, node: Node, node_id: str, state: _State) -> None:
        """A learned skill that picks something up needs the gripper free, as a pick does:
        ask to put down what is held (else it fails inside the skill, "gripper is full")."""
        obj = self._first_pick(node)
        if (obj and state.holding and state.holding != obj
                and (ConflictKind.HOLDING_OTHER, obj) not in self._answered):
            raise _Stop(Conflict(ConflictKind.HOLDING_OTHER, node_id, obj, state.holding))

    def _subtree_reach(self, node: Node, node_id: str, holding: str | None,
                       depth: int = 0) -> str | None:
        """A learned skill that takes a thing the user has ("serve tea" as "bring me the
        cup", the cup handed over) is said before it runs, as a plan naming the thing is
        (else it fails inside the skill, "I am not holding the cup"). Returns what the
        gripper holds after the call."""
        for leaf in self._called_leaves(node, depth):
            if leaf.type is NodeType.SUBTREE:
                holding = self._subtree_reach(leaf, node_id, holding, depth + 1)
            elif (means := self._means.of_step(leaf.name)).holds or means.puts:
                obj = str(leaf.arg_map.get(means.holds or (means.puts or ("",))[0], ""))
                if obj and obj != holding:
                    self._reach(obj, node_id)
                holding = obj if means.holds else None
        return holding

    def _called_leaves(self, node: Node, depth: int) -> list[Node]:
        """The leaves of the learned skill `node` calls, its arguments bound ("{object}"
        -> "phone"); none for an unknown skill or past the nesting bound."""
        skill = next((s for s in self._skills() if s.name == node.name), None)
        if skill is None or skill.tree is None or depth > 8:
            return []
        args = node.arg_map
        return [leaf.with_args(**{k: args.get(v[1:-1], v)
                                  if isinstance(v, str) and v.startswith("{") else v
                                  for k, v in leaf.args})
                for leaf in skill.tree.leaves()]

    def _first_pick(self, node: Node, depth: int = 0) -> str | None:
        """The object a learned skill's call picks up first (through the skills it calls)."""
        for leaf in self._called_leaves(node, depth):
            values = leaf.arg_map
            if leaf.type is NodeType.SUBTREE:
                found = self._first_pick(leaf, depth + 1)
                if found:
                    return found
            elif self._means.of_step(leaf.name).puts is not None:
                return None  # it puts something down first: the gripper may well be free
            elif self._means.of_step(leaf.name).holds:
                return str(values.get(self._means.of_step(leaf.name).holds, "")) or None
        return None

    def _subtree_effects(self, node: Node, state: _State, depth: int = 0) -> None:
        """What a learned skill's call leaves behind: held thing, place, things seen."""
        for leaf in self._called_leaves(node, depth):
            values = leaf.arg_map
            means = self._means.of_step(leaf.name)
            if leaf.type is NodeType.SUBTREE:
                self._subtree_effects(leaf, state, depth + 1)
            elif means.holds:
                state.holding = str(values.get(means.holds, ""))
            elif means.puts is not None:
                state.holding = None
            elif means.sees:
                state.seen.add(str(values.get(means.sees, "")))
            elif means.at is not None:
                target = means.at.resolve(values, self.roles)
                state.at = target if not target.startswith("{") else None
            elif means.sets:
                state.opened |= {str(values.get(p, "")) for p, v in means.sets.items()
                                 if v == OPEN}
            elif means.leaves:
                state.at = UNKNOWN_PLACE

    # --- steps known by their declaration (skills/primitives.yaml `means:`) -------------
    def _beyond_nearness(self, name: str) -> bool:
        """Whether a primitive needs more than being near a thing: a thing held where it
        needs a place (wash the plate at the tap), or a liquid (`has_liquid`,
        `water_in_hand`); its repairs are `_by_meaning`'s."""
        skill = next((s for s in self._skills() if s.name == name), None)
        if skill is None or skill.kind == "skill" or skill.means.puts is not None:
            return False
        liquid = any(p.startswith("has_liquid(") or p == "water_in_hand"
                     for p in skill.preconditions)
        return liquid or (bool(skill.means.holding) and skill.means.near is not None)

    def _by_meaning(self, node: Node, node_id: str, state: _State) -> list[Node]:
        """The repairs a primitive's declaration asks for: what it needs held is fetched,
        the place it needs (a parameter, or the world's thing of a role: the tap) is
        driven to; a vessel it pours or boils must hold a liquid by then (else asked:
        "the kettle is empty: shall I fill it first?"), and water it needs in hand is
        fetched and filled at the tap (`water_in_hand`)."""
        skill = next((s for s in self._skills() if s.name == node.name), None)
        if skill is None or skill.kind == "skill":
            return []
        means, args = skill.means, node.arg_map
        steps: list[Node] = []
        if "water_in_hand" in skill.preconditions and not self._liquid(state.holding, state):
            steps += self._fetch_water(node_id, state)
        if means.holding:
            obj = str(args.get(means.holding, ""))
            if obj and state.holding != obj:
                steps += self._fetch(obj, node_id, state)
        for pre in skill.preconditions:
            if pre.startswith("has_liquid("):
                self._need_liquid(str(args.get(pre[11:-1], "")), node_id, state)
        if means.near is not None:
            target = (str(args.get(means.near.param, "")) if means.near.param
                      else self._role(means.near.role))
            if target != state.holding:
                steps += self._approach(target, state)
        for param, value in means.sets.items():
            thing = str(args.get(param, ""))
            state.changed.add(thing)
            if value in ("water", "empty"):
                state.liquid[thing] = value == "water"
        if means.puts is not None:
            state.holding = None
        elif means.holding and any(p.startswith("has_liquid(") for p in skill.preconditions):
            # pouring: the liquid goes from the held vessel into the place it needs
            state.liquid[str(args.get(means.near.param, "")) if means.near else ""] = True
            state.liquid[str(state.holding)] = False
        if "water_in_hand" in skill.preconditions and state.holding:
            state.liquid[state.holding] = False
        return steps

    def _role(self, role: str) -> str:
        """The world's thing of a category (the first in file order), "" if none."""
        return next((e.id for e in self.entities.values() if role in e.categories), "")

    def _liquid(self, vessel: str | None, state: _State) -> bool:
        """Whether `vessel` holds a liquid when the plan gets there."""
        if not vessel:
            return False
        if vessel in state.liquid:
            return state.liquid[vessel]
        return (self._facts_now.get("contents") or {}).get(vessel, "empty") != "empty"

    def _need_liquid(self, vessel: str, node_id: str, state: _State, heats: bool = False) -> None:
        """A vessel poured or boiled (or a vessel that heats, switched on) holds a liquid by
        then, or the user is asked whether to fill it first."""
        entity = self.entities.get(vessel)
        if entity is None or "vessel" not in entity.categories:
            return
        if heats and "heater" not in entity.categories:
            return
        if self._liquid(vessel, state) or self._repair_only:
            return
        if (ConflictKind.EMPTY_VESSEL, vessel) not in self._answered:
            raise _Stop(Conflict(ConflictKind.EMPTY_VESSEL, node_id, vessel))

    def _fetch_water(self, node_id: str, state: _State) -> list[Node]:
        """Water in hand: the held vessel of water, else the world's watering vessel
        (`categories: [watering]`) fetched and filled at the tap."""
        vessel, tap = self._role("watering"), self._role("tap")
        if not vessel or not tap:
            return []
        steps = [] if state.holding == vessel else self._fetch(vessel, node_id, state)
        if self._liquid(vessel, state):
            return steps
        steps += self._approach(tap, state)
        state.liquid[vessel] = True
        fill = self.fill_step(vessel)
        return [*steps, fill] if fill is not None else steps

    def fill_step(self, vessel: str) -> Node | None:
        """The step that fills `vessel` with water (the primitive that sets what it holds
        to water), None when no primitive declares one."""
        fill = next((s for s in self._skills() if s.kind != "skill"
                     and s.means.holding and s.means.sets.get(s.means.holding) == "water"), None)
        return None if fill is None else action(fill.name, **{fill.means.holding: vessel})

    # --- the checks themselves ---------------------------------------------------------
    def _reach(self, thing: str, node_id: str) -> None:
        """A thing the user has is out of reach: "again" after "bring me the cup" planned
        taking the cup back from them. No answer makes that possible, so it is said."""
        if not self._repair_only and (self._facts_now.get("objects") or {}).get(thing) == "user":
            raise _Stop(Conflict(ConflictKind.WITH_USER, node_id, thing))

    def _need_place(self, thing: str, node_id: str, state: _State) -> None:
        entity = self.entities.get(thing)
        if entity is None or entity.kind != "object":
            return
        if self._known(thing) or thing in state.seen:
            return
        if (ConflictKind.UNKNOWN_PLACE, thing) not in self._answered:
            raise _Stop(Conflict(ConflictKind.UNKNOWN_PLACE, node_id, thing))

    def _fetch(self, obj: str, node_id: str, state: _State) -> list[Node]:
        """Go and pick up `obj` first (giving or placing needs it in the gripper)."""
        pick = self._means.take(obj).with_repair(f"to have {self._the(obj)} in hand")
        return [*self._take(obj, node_id, state), pick]

    def _take(self, obj: str, node_id: str, state: _State) -> list[Node]:
        """The steps before picking up `obj` (it must be free to take, reachable and
        placed); afterwards the plan holds it."""
        if state.holding and (ConflictKind.HOLDING_OTHER, obj) not in self._answered:
            raise _Stop(Conflict(ConflictKind.HOLDING_OTHER, node_id, obj, state.holding))
        self._reach(obj, node_id)
        self._need_place(obj, node_id, state)
        steps = self._open_container_of(obj, state)
        steps += self._approach(obj, state)
        state.holding = obj
        return steps

    def _approach(self, target: str, state: _State) -> list[Node]:
        """`go_to(target)` (with its doors) unless the plan or the robot is there already."""
        if not target or state.at == target or (state.at is None and self._near(target)):
            return []
        entity = self.entities.get(target)
        if entity is not None and entity.kind == "room" and self._room_now(state.at) == target:
            return []  # in it already ("put the cup on the floor"): not on to its centre
        steps = self._open_doors(target, state)
        state.at = target
        return [*steps, self._means.drive_to(target).with_repair(f"to reach {self._the(target)}")]

    def _already(self, means: Semantics, args: Mapping[str, Any], state: _State) -> bool:
        """Whether every thing the step sets is in that state now, untouched by the plan
        so far: the step is done where the robot is ("close the bedroom door", shut
        already, drove to it and was blocked by the box on the way). A step that sets
        nothing is never done already."""
        if not means.sets:
            return False
        for param, wanted in means.sets.items():
            target = str(args.get(param, ""))
            if target in state.changed or target in state.opened:
                return False
            if not any(isinstance(states, Mapping) and states.get(target) == wanted
                       for key, states in self._facts_now.items() if key not in _NOT_STATES):
                return False  # the microwave opens and switches on: either fact may say
        return True

    def _way_out(self, room: str, state: _State) -> list[Node]:
        """Leaving `room` the plan has the robot in: every way out shut opens its first
        door (as a drive opens a closed door on its way; else it failed with "the bathroom
        door is closed"), and afterwards the robot is somewhere next to it ("go to the stove,
        leave the kitchen and switch on the stove" goes back to the stove): in the one room
        next to it, or where the run picks among several. Out of it already, the step does
        nothing and the robot stays."""
        inside = None if state.at == UNKNOWN_PLACE else self._room_of(state.at)
        if inside is not None and inside != room:
            return []
        steps: list[Node] = []
        opened = self._opened(state)
        links = [(a, b, door) for a, b, door in self._links() if room in (a, b)]
        doors = [door for _, _, door in links]
        if inside == room and doors and all(d is not None and not opened.get(d) for d in doors):
            door = str(doors[0])
            state.opened.add(door)
            why = f"{self._the(door)} is closed and is the way out"
            steps = [self._means.drive_to(door).with_repair(why),
                     self._means.setting(OPEN, door).with_repair(why)]
        nexts = {b if a == room else a for a, b, _ in links}
        state.at = nexts.pop() if len(nexts) == 1 else UNKNOWN_PLACE
        return steps

    def _open_doors(self, target: str, state: _State) -> list[Node]:
        steps: list[Node] = []
        for door in self._doors(target):
            if door in state.opened:
                continue
            state.opened.add(door)
            why = f"{self._the(door)} is closed on the way"
            steps += [self._means.drive_to(door).with_repair(why),
                      self._means.setting(OPEN, door).with_repair(why)]
            state.at = door
        return steps

    def _open_container_of(self, thing: str, state: _State) -> list[Node]:
        container = self._facts_now.get("objects", {}).get(thing)
        closed = self._facts_now.get("containers", {}).get(container)
        if container and closed == "closed" and container not in state.opened:
            state.opened.add(container)
            why = f"{self._the(thing)} is in {self._the(str(container))}, which is closed"
            steps = [*self._approach(str(container), state),
                     self._means.setting(OPEN, str(container)).with_repair(why)]
            state.at = thing  # at the container is at what is in it
            return steps
        return []

    def _open_to_put_in(self, container: str, state: _State) -> list[Node]:
        """`open(container)` before putting a thing into it or looking in it, while closed."""
        closed = self._facts_now.get("containers", {}).get(container) == "closed"
        if not closed or container in state.opened:
            return []
        state.opened.add(container)
        return [self._means.setting(OPEN, container).with_repair(
            f"{self._the(container)} is closed")]

    def _the(self, entity_id: str) -> str:
        """"the cup" for cup, "you" for the user: a thing named in a repair's reason."""
        if entity_id == "user":
            return "you"
        entity = self.entities.get(entity_id)
        return f"the {entity.name}" if entity is not None else entity_id.replace("_", " ")

    def _known(self, thing: str) -> bool:
        return bool(self._facts_now.get("known", {}).get(thing, True))

    def _note(self, key: str, thing: str) -> None:
        self._notes.append(f"{key}:{thing}")

    # --- repairs from answers -------------------------------------------------------------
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

    def search_plan(self, obj: str, rooms: Sequence[str]) -> Node:
        """How to find `obj`: the learned skill that finds things, or each room in turn."""
        locator = self._locator()
        if locator is not None:
            from diagbt_tui.bt.spec import subtree

            return subtree(locator.name, **{locator.params[0].name: obj})
        means = Meanings.of(self._skills())
        return fallback(*[sequence(means.drive_to(r), means.step(lambda s: bool(s.sees), obj))
                          for r in rooms])

    def put_down_spot(self) -> str:
        """Where to put the held thing down: what the robot is at, else its room. A door
        is no spot: it stands between two rooms ("leave the room" at the bathroom door,
        inside the bathroom, left the hallway -- a door's room is its first one)."""
        facts = self._facts()
        near = facts.get("robot_near")
        if near and getattr(self.entities.get(str(near)), "kind", "") == "door":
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

    def after(self, steps: Sequence[Node]) -> tuple[str | None, str]:
        """What the gripper holds and where the robot is once `steps` have run, by the walk
        `check` makes (its repairs included, no question asked): "go to the kitchen and put
        down the keys" puts them down in the kitchen. At a thing is at what it is on;
        with no step that moves it the robot is where it is now (`put_down_spot`)."""
        facts = self._facts()
        self._facts_now = facts
        self._means = Meanings.of(self._skills())
        state = _State(facts.get("holding") or None, set(), set())
        self._answered, self._notes, self._repairs = _EVERYTHING, [], 0
        for index, step in enumerate(steps):
            self._follow(step, str(index), state)
        where = state.at or self.put_down_spot()
        return state.holding, self._not_inside(str((facts.get("objects") or {}).get(where)
                                                   or where))


def unrepaired(tree: Node) -> Node:
    """`tree` as it was before `check` repaired it: the steps marked as repairs left out,
    a loop's switch on its item back to its default (the steps as taught), a sequence the
    repairs made around one step back to that step. Two lessons are the same skill when
    their trees are the same unrepaired."""
    if tree.type is NodeType.FOR_EACH and tree.child.type is NodeType.SWITCH \
            and tree.child.variable == placeholder(tree.var):
        return tree.with_children([unrepaired(tree.child.children[-1])])
    if not tree.children:
        return tree
    kids = [unrepaired(c) for c in tree.children if not c.repair]
    if tree.type is NodeType.SEQUENCE and len(kids) == 1 and len(tree.children) > 1:
        return kids[0]
    return tree.with_children(kids) if kids != list(tree.children) else tree


def _unbound(node: Node, var: str, item: str) -> Node:
    """A case of a loop's switch: the item's repaired steps with the item itself said as
    the loop's var again (`go_to(target={room})`), so the case reads as the loop's child."""
    ref = placeholder(var)
    if node.is_leaf:
        return node.with_args(**{k: ref for k, v in node.args if v == item})
    return node.with_children([_unbound(c, var, item) for c in node.children])


def _is_when(node: Node) -> bool:
    """when(C, X): an if_then_else whose else is nothing to do."""
    return (node.type is NodeType.IF_THEN_ELSE and len(node.children) == 3
            and node.children[2].type is NodeType.ALWAYS_SUCCESS)


def _holds_after(step: Node, state: _State, means: Meanings) -> None:
    """A check that is a step of a sequence holds for the steps after it (they run only
    if it does): after "if the bedroom door is open" no repair opens that door."""
    checks = means.of_step(step.name).checks
    if step.type is NodeType.CONDITION and checks is not None and _tests_open(
            means.of_step(step.name)):
        state.opened.add(str(step.arg_map.get(checks.param, "")))


def _tests_open(means: Semantics) -> bool:
    """Whether a condition tests that a thing is open (`checks: {state: {P: open}}`)."""
    return (means.checks is not None and means.checks.kind is Check.STATE
            and means.checks.value == OPEN)


class _Everything(set):  # type: ignore[type-arg]
    """An `answered` set holding every question: the walk only repairs, never stops."""

    def __contains__(self, item: object) -> bool:
        return True


_EVERYTHING = _Everything()
#: For `check`: every question counts as answered, so the walk only repairs.
EVERYTHING_ANSWERED: set[tuple[str, str]] = _EVERYTHING


def _single(out: list[Node], original: Node) -> Node | None:
    if not out:
        return None
    if len(out) == 1:
        return out[0]
    return sequence(*out)


def _first_target(steps: Sequence[Node]) -> str | None:
    """The first place or thing the steps name (where the plan goes after a closing run)."""
    for step in steps:
        for leaf in step.leaves():
            values = leaf.arg_map
            for key in ("target", "object"):
                if isinstance(values.get(key), str):
                    return str(values[key])
    return None
