""""never mind the cup" while a plan runs: which steps go, as an edit that undo reverses.

The steps still to run that name the thing go, and so does a drive whose only purpose
was the step right after it ("go to you" before "give you the cup"). Pure functions over
the spec; the session applies the edit to the running tree.
"""

from __future__ import annotations

from collections.abc import Callable, Collection

from diagbt_tui.bt import edit
from diagbt_tui.bt.spec import Node, get_node, id_order, iter_nodes, parent_id
from diagbt_tui.errors import TreeSpecError
from diagbt_tui.language.merger import Edit, EditOp


def steps_about(tree: Node, things: Collection[str], done: Collection[str],
                drives: Collection[str],
                is_guard: Callable[[Node], bool] = lambda _: False) -> list[str]:
    """The ids of the steps still to run that name one of `things`, with the drives (the
    steps named in `drives`, which lead to the step after them) right before them, in
    tree order. A call wrapped in a habit's guard (`is_guard`) is its guard: "never mind
    the cup" under "avoid obstacles" takes the whole guard of `go_to(cup)`."""
    leaves = [(_step(tree, i, is_guard), n) for i, n in iter_nodes(tree)
              if n.is_leaf and i not in done]
    about = {i for i, n in leaves if any(v in things for v in n.arg_map.values())}
    acts = {i for i, n in leaves if i in about and n.name not in drives}
    led = set()
    for node_id, node in leaves:
        parent, _, index = node_id.rpartition(".")
        if node.name in drives and parent and f"{parent}.{int(index) + 1}" in acts:
            led.add(node_id)
    return [i for i, _ in leaves if i in about | led]


def _step(tree: Node, node_id: str, is_guard: Callable[[Node], bool]) -> str:
    """The guard whose call `node_id` is, else `node_id` itself."""
    parent = parent_id(node_id)
    if parent is not None and node_id.endswith(".0") and is_guard(get_node(tree, parent)):
        return parent
    return node_id


def removal(tree: Node, ids: list[str]) -> Edit | None:
    """The edit that removes `ids` (later ones first, so the earlier ids hold) and its
    inverse; None when nothing of the plan would be left."""
    ops, inverse = [], []
    current = tree
    for node_id in sorted(ids, key=id_order, reverse=True):
        try:
            gone = edit.removed_id(current, node_id)
        except TreeSpecError:  # the whole tree: nothing would be left
            return None
        parent = parent_id(gone)
        assert parent is not None
        inverse.append(EditOp("insert", parent, get_node(current, gone),
                              int(gone.rsplit(".", 1)[1])))
        ops.append(EditOp("remove", node_id))
        current = edit.remove(current, node_id)
    return Edit(current, tuple(ops), tuple(reversed(inverse)), (), "drop")
