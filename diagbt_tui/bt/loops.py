"""What a for_each goes over, and how its child names the current item.

A for_each's `over` is a literal list (`kitchen;bedroom`) or a named set that the world
lists through a `SetResolver` when the loop starts (`rooms`, `doors`, `devices`,
`things_at:kitchen_table`, ...). Inside the child, an argument whose whole value is the
loop's var in braces (`{item}`, BT.CPP's blackboard syntax) is the current item:

    for_each(action("go_to", target="{item}"), "rooms")   # go_to(target=kitchen), ...
"""

from __future__ import annotations

import dataclasses
from typing import Any, Protocol

from diagbt_tui.bt.spec import ROOT_ID, Node, NodeType, placeholder


class SetResolver(Protocol):
    """Lists the members of a named set, in a fixed, documented order."""

    def members(self, set_name: str) -> tuple[str, ...]:
        """The ids in `set_name` now (`rooms` -> ("kitchen", "bedroom", ...));
        LookupError naming the set if there is no such set."""
        ...


def items(node: Node, sets: SetResolver | None) -> tuple[str, ...]:
    """The items a for_each goes over now; LookupError if its set cannot be listed."""
    literal = node.members
    if literal is not None:
        return literal
    if sets is None:
        raise LookupError(f"nothing here can list the {node.over}")
    return tuple(sets.members(node.over))


def bind_item(node: Node, var: str, value: str) -> Node:
    """`node` with every argument (and switch variable) equal to `{var}` set to `value`;
    a nested for_each over the same var keeps its own binding."""
    ref = placeholder(var)
    if node.type is NodeType.FOR_EACH and node.var == var:
        return node
    changes: dict[str, Any] = {}
    if any(v == ref for _, v in node.args):
        changes["args"] = tuple((k, value if v == ref else v) for k, v in node.args)
    if node.variable == ref:
        changes["variable"] = value
    if node.children:
        kids = tuple(bind_item(c, var, value) for c in node.children)
        if kids != node.children:
            changes["children"] = kids
    return dataclasses.replace(node, **changes) if changes else node


def loop_scopes(tree: Node, root_id: str = ROOT_ID) -> dict[str, frozenset[str]]:
    """For every node id, the vars of the for_each loops around it (their `{var}` is
    filled by the loop, not by a skill's caller): {"0.0": {"item"}, ...}."""
    scopes: dict[str, frozenset[str]] = {}
    stack: list[tuple[str, Node, frozenset[str]]] = [(root_id, tree, frozenset())]
    while stack:
        node_id, node, outer = stack.pop()
        scopes[node_id] = outer
        inner = outer | {node.var} if node.type is NodeType.FOR_EACH else outer
        for index, child in enumerate(node.children):
            stack.append((f"{node_id}.{index}", child, inner))
    return scopes
