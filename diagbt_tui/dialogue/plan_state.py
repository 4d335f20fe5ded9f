"""What a plan has changed by a point of the check's walk, and what the walk records.

The walk follows the tree in execution order; `PlanState` is its model of the world by
then: what the gripper holds, the doors and containers the plan opened, the things it
will have seen, where it has brought the robot:

    state = PlanState(holding=None)
    # after go_to(kitchen_table), pick(red_mug): holding "red_mug", at "red_mug"
"""

from __future__ import annotations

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
    if it does): after "if the bedroom door is open" no repair opens that door."""
    checks = means.of_step(step.name).checks
    if step.type is NodeType.CONDITION and checks is not None and tests_open(
            means.of_step(step.name)):
        state.opened.add(str(step.arg_map.get(checks.param, "")))


def tests_open(means: Semantics) -> bool:
    """Whether a condition tests that a thing is open (`checks: {state: {P: open}}`)."""
    return (means.checks is not None and means.checks.kind is Check.STATE
            and means.checks.value == OPEN)
