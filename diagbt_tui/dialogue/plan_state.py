"""What a plan has changed by a point of the check's walk, and what the walk records.

The walk follows the tree in execution order; `PlanState` is its model of the world by
then: what the gripper holds, the doors and containers the plan opened, the things it
will have seen, where it has brought the robot:

    state = PlanState(holding=None)
    # after go_to(kitchen_table), pick(red_mug): holding "red_mug", at "red_mug"
"""

from __future__ import annotations

from collections.abc import Mapping
from dataclasses import dataclass, field

from diagbt_tui.bt.spec import Node, NodeType
from diagbt_tui.memory.semantics import OPEN, Check, Meanings, Semantics

#: `PlanState.at` after branches that end in different places: every later step goes there.
UNKNOWN_PLACE = "?"


@dataclass
class PlanState:
    """The world as the plan leaves it so far (what the facts say, unless changed here)."""

    holding: str | None
    opened: set[str] = field(default_factory=set)
    seen: set[str] = field(default_factory=set)
    at: str | None = None  # where the plan has brought the robot so far
    changed: set[str] = field(default_factory=set)  # opened, closed or switched by the plan
    liquid: dict[str, bool] = field(default_factory=dict)  # vessel -> holds a liquid, by then

    def copy(self) -> PlanState:
        return PlanState(self.holding, set(self.opened), set(self.seen), self.at,
                         set(self.changed), dict(self.liquid))

    def restore(self, saved: PlanState) -> None:
        """Back to `saved`, but `changed` stays as it is: a branch that ran may have changed
        a thing all the same (it only grows, so `saved`'s is part of it)."""
        self.holding, self.opened, self.seen, self.at = (
            saved.holding, set(saved.opened), set(saved.seen), saved.at)


@dataclass(frozen=True)
class DoorGuards:
    """A check for a tree that may run at any time, in any door state (a skill saved, or
    called): each door on a drive's way, open or closed now, gets a guard, "open it if
    it is closed" (`fallback(is_open(door), sequence(go_to(door), open(door)))`), in
    place of the repairs for the doors closed now. `values` says what a parameter may
    be, so a drive to it gets the guards of each value as a switch on it:

        DoorGuards({"room": ("kitchen", "bedroom", ...)}, starts_anywhere=True)  # go_to({room}):
        # switch({room}, bedroom: sequence(guard(bedroom_door), go_to({room})), ...)
    """

    values: Mapping[str, tuple[str, ...]] = field(default_factory=dict)
    #: the tree starts wherever its caller has the robot then (a skill saved): its first
    #: drive is guarded by the doors on the way there from every other room
    starts_anywhere: bool = False


@dataclass
class WalkRecord:
    """What a walk did besides its tree: notes to say ("already_holding:cup"), repairs."""

    notes: list[str] = field(default_factory=list)
    repairs: int = 0  # the steps that got repairs before them

    def note(self, key: str, thing: str) -> None:
        self.notes.append(f"{key}:{thing}")


def is_when(node: Node) -> bool:
    """when(C, X): an if_then_else whose else is nothing to do."""
    return (node.type is NodeType.IF_THEN_ELSE and len(node.children) == 3
            and node.children[2].type is NodeType.ALWAYS_SUCCESS)


def holds_after(step: Node, state: PlanState, means: Meanings) -> None:
    """A check that is a step of a sequence holds for the steps after it (they run only
    if it does): after "if the bedroom door is open" no repair opens that door; so does
    a guard's ("the bedroom door is open, or go and open it")."""
    if step.type is NodeType.FALLBACK and ensures_open(step, means):
        step = step.children[0]
    checks = means.of_step(step.name).checks
    if step.type is NodeType.CONDITION and checks is not None and tests_open(
            means.of_step(step.name)):
        state.opened.add(str(step.arg_map.get(checks.param, "")))


def tests_open(means: Semantics) -> bool:
    """Whether a condition tests that a thing is open (`checks: {state: {P: open}}`)."""
    return (means.checks is not None and means.checks.kind is Check.STATE
            and means.checks.value == OPEN)


def ensures_open(node: Node, means: Meanings) -> bool:
    """Whether `node` is a guard: a fallback that checks a thing is open, else ends by
    opening it (`fallback(is_open(door), sequence(go_to(door), open(door)))`)."""
    if node.type is not NodeType.FALLBACK or len(node.children) < 2:
        return False
    check, ends = node.children[0], list(node.children[-1].leaves())
    checked = means.of_step(check.name).checks
    if check.type is not NodeType.CONDITION or checked is None or not ends or not tests_open(
            means.of_step(check.name)):
        return False
    last = ends[-1]
    thing = check.arg_map.get(checked.param)
    return any(v == OPEN and last.arg_map.get(p) == thing
               for p, v in means.of_step(last.name).sets.items())
