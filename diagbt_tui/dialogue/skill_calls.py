"""A call of a learned skill, seen from the plan that makes it: its needs and effects.

The check does not repair inside a learned skill; it reads the skill's leaves, its
arguments bound, to know what the call needs before it runs and what it leaves behind:

    calls.grip(subtree("tidy_up", object="cup"), "0.1", state)   # holding the keys:
    # HOLDING_OTHER (the skill picks the cup up first: the gripper must be free)
    calls.effects(subtree("find", object="phone"), state)        # phone seen, robot moved
"""

from __future__ import annotations

from diagbt_tui.bt.spec import Node, NodeType
from diagbt_tui.dialogue.check_world import CheckWorld
from diagbt_tui.dialogue.conflicts import ConflictChecks
from diagbt_tui.dialogue.plan_state import UNKNOWN_PLACE, PlanState
from diagbt_tui.memory.semantics import OPEN

#: How deep skills calling skills are followed.
_DEPTH = 8


class SkillCalls:
    """What calls of learned skills need and change."""

    def __init__(self, world: CheckWorld, checks: ConflictChecks) -> None:
        self.world = world
        self.checks = checks

    def check(self, node: Node, node_id: str, state: PlanState) -> None:
        """Everything the call `node` needs (a free hand, things in reach); then the
        state it leaves."""
        self.grip(node, node_id, state)
        self.reach(node, node_id, state.holding)
        self.effects(node, state)

    def grip(self, node: Node, node_id: str, state: PlanState) -> None:
        """A learned skill that picks something up needs the gripper free, as a pick does:
        ask to put down what is held (else it fails inside the skill, "gripper is full")."""
        obj = self._first_pick(node)
        if obj and state.holding != obj:
            self.checks.free_hand(obj, node_id, state.holding)

    def reach(self, node: Node, node_id: str, holding: str | None, depth: int = 0) -> str | None:
        """A learned skill that takes a thing the user has ("serve tea" as "bring me the
        cup", the cup handed over) is said before it runs, as a plan naming the thing is.
        Returns what the gripper holds after the call."""
        for leaf in self._called_leaves(node, depth):
            if leaf.type is NodeType.SUBTREE:
                holding = self.reach(leaf, node_id, holding, depth + 1)
            elif (means := self.world.means.of_step(leaf.name)).holds or means.puts:
                obj = str(leaf.arg_map.get(means.holds or (means.puts or ("",))[0], ""))
                if obj and obj != holding:
                    self.checks.reach(obj, node_id)
                holding = obj if means.holds else None
        return holding

    def effects(self, node: Node, state: PlanState, depth: int = 0) -> None:
        """What a learned skill's call leaves behind: held thing, place, things seen."""
        for leaf in self._called_leaves(node, depth):
            values = leaf.arg_map
            means = self.world.means.of_step(leaf.name)
            if leaf.type is NodeType.SUBTREE:
                self.effects(leaf, state, depth + 1)
            elif means.holds:
                state.holding = str(values.get(means.holds, ""))
            elif means.puts is not None:
                state.holding = None
            elif means.sees:
                state.seen.add(str(values.get(means.sees, "")))
            elif means.at is not None:
                target = means.at.resolve(values, self.world.roles)
                state.at = target if not target.startswith("{") else None
            elif means.sets:
                state.opened |= {str(values.get(p, "")) for p, v in means.sets.items()
                                 if v == OPEN}
            elif means.leaves:
                state.at = UNKNOWN_PLACE

    def _called_leaves(self, node: Node, depth: int) -> list[Node]:
        """The leaves of the learned skill `node` calls, its arguments bound ("{object}"
        -> "phone"); none for an unknown skill or past the nesting bound."""
        skill = self.world.skill(node.name)
        if skill is None or skill.tree is None or depth > _DEPTH:
            return []
        args = node.arg_map
        return [leaf.with_args(**{k: args.get(v[1:-1], v)
                                  if isinstance(v, str) and v.startswith("{") else v
                                  for k, v in leaf.args})
                for leaf in skill.tree.leaves()]

    def _first_pick(self, node: Node, depth: int = 0) -> str | None:
        """The object a learned skill's call picks up first (through the skills it calls)."""
        for leaf in self._called_leaves(node, depth):
            means = self.world.means.of_step(leaf.name)
            if leaf.type is NodeType.SUBTREE:
                found = self._first_pick(leaf, depth + 1)
                if found:
                    return found
            elif means.puts is not None:
                return None  # it puts something down first: the gripper may well be free
            elif means.holds:
                return str(leaf.arg_map.get(means.holds, "")) or None
        return None
