"""The check's walk over a tree, in execution order, with the repairs each step needs.

Leaves go to `StepNeeds`, calls of learned skills to `SkillCalls`; a sequence's door
closings are ordered by `DoorClosings`. A fallback's later branch starts from the state
before the first (it runs only when that failed); after branches that end in different
places the robot's place is unknown. A for_each gets the repairs each item needs as a
switch on the item:

    walk.walk(for_each(go_to({room}), over rooms), "0", state)   # bedroom door closed
    # for_each(switch({room}, bedroom: sequence(go_to(bedroom_door), open(bedroom_door),
    #                                           go_to({room})),
    #                         ...,    default: go_to({room})))

With `DoorGuards` (a skill saved or called) each door on a drive's way is guarded
instead, and a drive to a parameter whose values are known becomes a switch on it:

    walk.walk(go_to({room}), "0", state)   # DoorGuards({"room": rooms})
    # switch({room}, bedroom: sequence(fallback(is_open(bedroom_door),
    #                                            sequence(go_to(bedroom_door),
    #                                                     open(bedroom_door))),
    #                                   go_to({room})), ..., default: go_to({room}))
"""

from __future__ import annotations

from collections.abc import Iterable, Sequence

from diagbt_tui.bt.loops import bind_item
from diagbt_tui.bt.spec import SWITCH_CASES, Node, NodeType, placeholder, sequence, switch
from diagbt_tui.dialogue.check_world import CheckWorld
from diagbt_tui.dialogue.conflicts import ConflictChecks
from diagbt_tui.dialogue.door_closings import DoorClosings
from diagbt_tui.dialogue.plan_state import (
    UNKNOWN_PLACE,
    DoorGuards,
    PlanState,
    WalkRecord,
    holds_after,
)
from diagbt_tui.dialogue.skill_calls import SkillCalls
from diagbt_tui.dialogue.step_needs import StepNeeds


class PlanWalk:
    """One walk of a check: the tree with its repairs; stops at a conflict (raised)."""

    def __init__(self, world: CheckWorld, checks: ConflictChecks, record: WalkRecord,
                 guards: DoorGuards | None = None) -> None:
        self.world = world
        self.record = record
        self.guards = guards
        self.steps = StepNeeds(world, checks, record, guards)
        self.calls = SkillCalls(world, checks)
        self.closings = DoorClosings(world)

    def walk(self, node: Node, node_id: str, state: PlanState) -> list[Node]:
        """`node` as it should run from `state` (none, one, or several nodes in its place);
        `state` is left as the plan leaves it."""
        if node.type in (NodeType.ACTION, NodeType.CONDITION):
            param = self._drives_to_param(node)
            if param is not None:
                return [self._per_value(node, param, node_id, state)]
            return self.steps.leaf(node, node_id, state)
        if node.type is NodeType.FOR_EACH:
            return [self._loop(node, node_id, state)]
        if node.type is NodeType.SWITCH and not _is_placeholder(node.variable):
            return [self._chosen(node, node_id, state)]
        if node.type is NodeType.SUBTREE:
            self.calls.check(node, node_id, state)
            return [node]
        return self._composite(node, node_id, state)

    def _composite(self, node: Node, node_id: str, state: PlanState) -> list[Node]:
        kids: list[Node] = []
        walked: list[Node] = []
        entry, ends = state.copy(), []
        for index, child in self._children(node, state):
            walked.append(child)
            entry = self._enter_branch(node, index, state, entry)
            out = self.walk(child, f"{node_id}.{index}", state)
            if index or node.type is not NodeType.IF_THEN_ELSE:
                ends.append(state.copy())
            if node.type is NodeType.SEQUENCE:
                kids += out
                holds_after(child, state, self.world.means)
            else:
                kids.append(single(out) or child)
        if node.type in (NodeType.FALLBACK, NodeType.IF_THEN_ELSE) and len(ends) > 1:
            # the plan goes on as the first branch leaves it; where the robot is depends
            # on which branch ran
            state.restore(ends[0])
            if len({end.at for end in ends}) > 1:
                state.at = UNKNOWN_PLACE
        if kids == list(node.children) and walked == kids:
            return [node]
        if not kids:
            return []
        return [node.with_children(kids)]

    def _children(self, node: Node, state: PlanState) -> Iterable[tuple[int, Node]]:
        """The children in the order they run (a sequence's door closings ordered)."""
        if node.type is NodeType.SEQUENCE:
            return self.closings.in_order(node.children, state)
        return enumerate(node.children)

    def _enter_branch(self, node: Node, index: int, state: PlanState,
                      entry: PlanState) -> PlanState:
        """Set `state` to what child `index` of a fallback or if_then_else starts from;
        returns the state a later branch starts from."""
        if node.type is NodeType.FALLBACK and index:
            state.restore(entry)  # a later branch runs only when the ones before failed
        if node.type is NodeType.IF_THEN_ELSE and index == 1:
            entry = state.copy()  # the else branch runs after the check, as the then
            holds_after(node.children[0], state, self.world.means)
        if node.type is NodeType.IF_THEN_ELSE and index == 2:
            state.restore(entry)
        return entry

    def _chosen(self, node: Node, node_id: str, state: PlanState) -> Node:
        """A switch on a known value (a skill's call, its argument given): only the case
        that runs is walked; the others stay as they are."""
        index = node.cases.index(node.variable) if node.variable in node.cases \
            else len(node.children) - 1
        out = single(self.walk(node.children[index], f"{node_id}.{index}", state))
        if out is None or out == node.children[index]:
            return node
        kids = list(node.children)
        kids[index] = out
        return node.with_children(kids)

    def _drives_to_param(self, node: Node) -> str | None:
        """With `DoorGuards`, the parameter a drive goes to ("{room}"), when its values
        are known: the doors on its way depend on the value."""
        if self.guards is None:
            return None
        means = self.world.means.of_step(node.name)
        if means.at is None or not means.at.param:
            return None
        target = str(node.arg_map.get(means.at.param, ""))
        name = target[1:-1] if _is_placeholder(target) else ""
        return name if self.guards.values.get(name) else None

    def _per_value(self, node: Node, param: str, node_id: str, state: PlanState) -> Node:
        """A drive to a parameter ("go_to({room})") as a switch on it, with the guards of
        the doors on the way to each value (each from where the plan has the robot); the
        drive as it was the default. Afterwards the walk cannot say where the robot is."""
        assert self.guards is not None
        values = self.guards.values[param]
        cases: dict[str, Node] = {}
        for value in values:
            repairs = self.record.repairs
            out = single(self.steps.leaf(bind_item(node, param, value), node_id, state.copy()))
            if out is not None and self.record.repairs > repairs:
                cases[value] = _unbound(out, param, value)
        state.at = UNKNOWN_PLACE
        made = _switch_of(placeholder(param), values, cases, node)
        return node if made is None else made.with_repair(
            f"the doors on the way depend on the {param}")

    def _loop(self, node: Node, node_id: str, state: PlanState) -> Node:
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
        items = node.members if node.members is not None else tuple(self.world.members(node.over))
        cases = self._cases(base, node.var, items, f"{node_id}.0", state)
        state.at = UNKNOWN_PLACE  # in the last item's place, or where one stopped it
        made = _switch_of(ref, items, cases, base)
        if made is None:
            return node if base is node.child else node.with_children([base])
        return node.with_children([made])

    def _cases(self, base: Node, var: str, items: Sequence[str], child_id: str,
               state: PlanState) -> dict[str, Node]:
        """The loop's child for each item that needs repairs, the item said as `var`."""
        cases: dict[str, Node] = {}
        for item in items:
            bound = bind_item(base, var, item)
            repairs = self.record.repairs
            out = single(self.walk(bound, child_id, state))
            if out is not None and self.record.repairs > repairs:
                cases[item] = _unbound(out, var, item)
        return cases


def single(out: list[Node]) -> Node | None:
    """The nodes a walk put in a node's place as one node (a sequence of several)."""
    if not out:
        return None
    if len(out) == 1:
        return out[0]
    return sequence(*out)


def _switch_of(ref: str, items: Sequence[str], cases: dict[str, Node],
               default: Node) -> Node | None:
    """A switch on `ref` with `cases` in the items' order, `default` last; None with no
    case or more than a switch holds. A switch has 2 cases at least: the next item is
    added as it is."""
    if not cases or len(cases) > max(SWITCH_CASES):
        return None
    for item in items:
        if len(cases) >= min(SWITCH_CASES):
            break
        cases.setdefault(item, default)
    return switch(ref, {item: cases[item] for item in items if item in cases}, default)


def _is_placeholder(value: str) -> bool:
    return value.startswith("{") and value.endswith("}")


def _unbound(node: Node, var: str, item: str) -> Node:
    """A case of a loop's switch: the item's repaired steps with the item itself said as
    the loop's var again (`go_to(target={room})`), so the case reads as the loop's child."""
    ref = placeholder(var)
    if node.is_leaf:
        return node.with_args(**{k: ref for k, v in node.args if v == item})
    return node.with_children([_unbound(c, var, item) for c in node.children])
