"""Pure edits of a tree spec by node id; every result is a new, validated `Node`.

The engine applies the same edits to a running tree, and the dialogue merger uses
them to build candidate trees. Ids are the `spec.iter_nodes` ids ("0", "0.1", ...).

Decisions:
- `insert` only goes under a composite (a decorator already has its one child);
  `index` runs from 0 to the number of children (that last one appends).
- `remove` of the only child of a composite or decorator removes that parent too,
  and so on upwards (a `retry` around the only step goes with it); `removed_id` says
  which node actually goes. Removing the root (or all of it) is an error; `prune`
  (the dialogue's "drop the steps done") gives None there instead.
- Removing a child of a parallel whose M would exceed the new N lowers M to N.
"""

from __future__ import annotations

from collections.abc import Callable

from diagbt_tui.bt.spec import ROOT_ID, Node, NodeType, get_node, iter_nodes, parent_id
from diagbt_tui.errors import TreeSpecError


def replace(root: Node, node_id: str, new: Node) -> Node:
    """`root` with the subtree at `node_id` replaced by `new`."""
    return _rebuild(root, _path(root, node_id), lambda _old: new)


def wrap(root: Node, node_id: str, make: Callable[[Node], Node]) -> Node:
    """`root` with the subtree at `node_id` replaced by `make(that subtree)`."""
    return _rebuild(root, _path(root, node_id), make)


def insert(root: Node, parent: str, index: int, new: Node) -> Node:
    """`root` with `new` inserted as child number `index` of the composite `parent`."""
    target = get_node(root, parent)
    if not target.is_composite:
        raise TreeSpecError(f"can only insert under a composite, not a {target.type.value}", parent)
    if not 0 <= index <= len(target.children):
        raise TreeSpecError(
            f"insert position must be between 0 and {len(target.children)}, got {index}", parent
        )

    def add(node: Node) -> Node:
        kids = list(node.children)
        kids.insert(index, new)
        return node.with_children(kids)

    return _rebuild(root, _path(root, parent), add)


def removed_id(root: Node, node_id: str) -> str:
    """The id `remove(root, node_id)` takes out: the node, or the ancestor it was alone in."""
    gone = _removed(root, node_id)
    if gone is None:
        raise TreeSpecError("cannot remove the whole tree", node_id)
    return gone


def remove(root: Node, node_id: str) -> Node:
    """`root` without the node at `node_id` (and without parents left empty)."""
    return _drop(root, removed_id(root, node_id))


def prune(root: Node, node_id: str) -> Node | None:
    """`remove`, but None where it would take the whole tree (a plan with nothing left)."""
    gone = _removed(root, node_id)
    return _drop(root, gone) if gone is not None else None


def _removed(root: Node, node_id: str) -> str | None:
    """The id that removing `node_id` takes out; None for the whole tree."""
    get_node(root, node_id)
    current = node_id
    while True:
        up = parent_id(current)
        if up is None:
            return None
        if len(get_node(root, up).children) > 1:
            return current
        current = up


def _drop(root: Node, gone: str) -> Node:
    up = parent_id(gone)
    assert up is not None  # _removed never returns the root
    index = int(gone.rsplit(".", 1)[1])

    def drop(node: Node) -> Node:
        kids = node.children[:index] + node.children[index + 1 :]
        threshold = node.success_threshold
        if node.type is NodeType.PARALLEL and threshold is not None:
            threshold = min(threshold, len(kids))
        return Node(node.type, children=kids, success_threshold=threshold)

    return _rebuild(root, _path(root, up), drop)


def find(root: Node, predicate: Callable[[Node], bool]) -> list[str]:
    """Ids of every node satisfying `predicate`, depth first, parents first."""
    return [node_id for node_id, node in iter_nodes(root) if predicate(node)]


def _path(root: Node, node_id: str) -> list[int]:
    get_node(root, node_id)  # raises TreeSpecError naming a bad id
    return [int(part) for part in node_id.split(".")[1:]] if node_id != ROOT_ID else []


def _rebuild(node: Node, path: list[int], change: Callable[[Node], Node]) -> Node:
    if not path:
        return change(node)
    index, rest = path[0], path[1:]
    kids = list(node.children)
    kids[index] = _rebuild(kids[index], rest, change)
    return node.with_children(kids)
