"""A run of door closings in a sequence, put in an order that never needs a closed door.

"close all the doors" closes each door from a side, in an order in which the robot is
never shut away from a door it still has to close, or from where the next step goes
(`closing.py` finds the order over the world's `room_links`); a drive to the side it
needs is added before a closing, as a repair:

    close(bedroom_door), close(kitchen_door)   # the plan has the robot in the bedroom
    # go_to(hallway) "to close the bedroom door from the side that leaves the way open",
    # then each door driven to and closed: the robot is not shut in the bedroom
"""

from __future__ import annotations

from collections.abc import Iterator, Sequence

from diagbt_tui.bt.spec import Node, NodeType, sequence
from diagbt_tui.dialogue.check_world import CheckWorld
from diagbt_tui.dialogue.closing import close_order, one_side_strands
from diagbt_tui.dialogue.plan_state import PlanState, is_when, tests_open
from diagbt_tui.memory.semantics import CLOSED


class DoorClosings:
    """Orders the door closings of a sequence's steps."""

    def __init__(self, world: CheckWorld) -> None:
        self.world = world

    def in_order(self, kids: Sequence[Node], state: PlanState) -> Iterator[tuple[int, Node]]:
        """A sequence's steps with their indices, but a run of door closings ("close all the
        doors") in an order that never needs a closed door again, from the state the steps
        before leave (read lazily, as the walk goes); a drive it adds has the index of the
        closing it leads to (ids stay those of the checked tree)."""
        index = 0
        while index < len(kids):
            end = index
            while end < len(kids) and self.closed_door(kids[end], state):
                end += 1
            if end - index < 2 and not (end > index and self._strands(kids, index, state)):
                yield index, kids[index]
                index += 1
                continue
            yield from self._closings(kids, index, end, state)
            index = end

    def _strands(self, kids: Sequence[Node], at: int, state: PlanState) -> bool:
        """Whether the one door `kids[at]` closes could shut the robot away from where the
        next step goes (then it is closed from the side that does not)."""
        world = self.world
        goal = world.room_of(first_target(kids[at + 1:])) if at + 1 < len(kids) else None
        return goal is not None and one_side_strands(
            self.closed_door(kids[at], state) or "", world.links(), world.opened(state), goal)

    def _closings(self, kids: Sequence[Node], start: int, end: int,
                  state: PlanState) -> list[tuple[int, Node]]:
        world = self.world
        doors = [self.closed_door(kid, state) or "" for kid in kids[start:end]]
        opened = world.opened(state)
        goal = world.room_of(first_target(kids[end:])) if end < len(kids) else None
        plan = close_order(doors, world.links(), world.room_of(state.at), opened, goal)
        if plan is None:
            return list(enumerate(kids[start:end], start))
        out: list[tuple[int, Node]] = []
        for closing in plan:
            at = start + doors.index(closing.door)
            drive = world.means.drive_to(closing.side).with_repair(
                f"to close {world.the(closing.door)} from the side that leaves the way open")
            if closing.drive and is_when(kids[at]):  # only if open: then
                check, close, nothing = kids[at].children
                out.append((at, kids[at].with_children([check, sequence(drive, close),
                                                         nothing])))
                continue
            if closing.drive:
                out.append((at, drive))
            out.append((at, kids[at]))
        return out

    def closed_door(self, node: Node, state: PlanState) -> str | None:
        """The door a step closes, when the step is just that, or that only if the door is
        open ("close the open doors", "make sure the doors are closed") and it is open now
        or by then (a closed one is skipped when it runs: it needs no side)."""
        means = self.world.means
        if is_when(node):
            check, close = node.children[0], node.children[1]
            door = self.closed_door(close, state)
            shut = (check.type is NodeType.CONDITION
                    and tests_open(means.of_step(check.name))
                    and door in check.arg_map.values())
            return door if door and shut and self.world.opened(state).get(door) else None
        sets = means.of_step(node.name).sets
        if node.type is not NodeType.ACTION or len(sets) != 1:
            return None
        param, value = next(iter(sets.items()))
        target = str(node.arg_map.get(param, ""))
        entity = self.world.entities.get(target)
        if value == CLOSED and entity is not None and entity.kind == "door":
            return target
        return None


def first_target(steps: Sequence[Node]) -> str | None:
    """The first place or thing the steps name (where the plan goes after a closing run)."""
    for step in steps:
        for leaf in step.leaves():
            values = leaf.arg_map
            for key in ("target", "object"):
                if isinstance(values.get(key), str):
                    return str(values[key])
    return None
