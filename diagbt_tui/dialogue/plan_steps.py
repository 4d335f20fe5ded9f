"""Reading a plan's steps by id: which have finished, what is left, what was asked for.

    finished_ids(tree, snapshot.by_id())   # ("0.0", "0.1"): the drive and the pick done
    left_to_do(tree, ("0.0",))             # the plan without its finished drive
"""

from __future__ import annotations

from collections.abc import Mapping, Sequence

from diagbt_tui.bt.edit import prune
from diagbt_tui.bt.snapshot import NodeState, Status
from diagbt_tui.bt.spec import Node, NodeType, id_order, iter_nodes, sequence


def leaves_before(tree: Node, node_id: str, done: set[str]) -> Node | None:
    """The leaves still to run before `node_id`, in execution order, as one sequence (the
    plan whose effects that node is checked after); None when there are none."""
    leaves = []
    for other_id, node in iter_nodes(tree):
        if other_id == node_id:
            break
        if node.is_leaf and other_id not in done:
            leaves.append(node)
    return sequence(*leaves) if leaves else None


def finished_ids(node: Node, states: Mapping[str, NodeState], here: str = "0",
                 ) -> tuple[str, ...]:
    """The ids of a plan's steps that have succeeded: a sequence's finished prefix, then
    the same inside the step it stopped at when that is a sequence too (a step the robot
    repaired, "put the phone down first", is a sequence of its own)."""
    if node.type is not NodeType.SEQUENCE:
        return ()
    done: list[str] = []
    for index, child in enumerate(node.children):
        step = f"{here}.{index}"
        state = states.get(step)
        if state is None or state.status is not Status.SUCCESS:
            return (*done, *finished_ids(child, states, step))
        done.append(step)
    return tuple(done)


def left_to_do(tree: Node, done: Sequence[str]) -> Node:
    """The plan without its finished steps `done` (what is left to say)."""
    rest: Node | None = tree
    for node_id in sorted(done, key=id_order, reverse=True):  # later ids first: earlier stay
        rest = prune(rest, node_id) if rest is not None else None
    return rest if rest is not None else tree


def only_said(tree: Node, said: Sequence[Node]) -> Node:
    """`tree` with only the leaves in `said` (each matched once, in order), composites
    left empty dropped (a parallel keeps its branches); `tree` itself when that leaves
    nothing."""
    left = list(said)

    def keep(node: Node) -> Node | None:
        if node.is_leaf:
            if node in left:
                left.remove(node)
                return node
            return None
        kids = [k for k in (keep(c) for c in node.children) if k is not None]
        if not kids:
            return None
        if node.type in (NodeType.SEQUENCE, NodeType.FALLBACK) or len(kids) == len(node.children):
            return node if kids == list(node.children) else node.with_children(kids)
        return node  # a parallel that would lose a branch: as it was

    return keep(tree) or tree


def steps_of(node: Node) -> list[Node]:
    """A sequence's steps, or `node` as the one step."""
    return list(node.children) if node.type is NodeType.SEQUENCE else [node]
