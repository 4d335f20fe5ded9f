"""Why each node of the tree that runs is there, after repairs and habits changed it.

The language layer explains the tree it built (words, rule or synonym, score) by node
id; the session then wraps it in a sequence, inserts standard repairs and guards calls
for habits, so ids move. `explain_tree` maps every explanation to the node's new id
(matching leaves in order) and adds one for each node the dialogue put in itself.
"""

from __future__ import annotations

from collections.abc import Callable, Sequence
from dataclasses import dataclass
from typing import TYPE_CHECKING, Any

from diagbt_tui.bt.spec import Node, get_node, iter_nodes

if TYPE_CHECKING:
    from diagbt_tui.language.understand import Explanation


@dataclass(frozen=True)
class Why:
    """One node's reason: the words behind it and the rule, synonym, repair or habit."""

    node_id: str
    words: str
    by: str
    score: float = 1.0

    def to_json(self) -> dict[str, Any]:
        return {"node": self.node_id, "words": self.words, "by": self.by,
                "score": round(self.score, 3)}


def explain_tree(
    understood: Node | None,
    explanations: Sequence[Explanation],
    final: Node,
    is_guard: Callable[[Node], bool],
) -> list[Why]:
    """Explanations for every node of `final`, from those of `understood` where they match."""
    given = {e.node_id: e for e in explanations}
    originals: list[tuple[Node, Explanation | None]] = []
    if understood is not None:
        originals = [(n, given.get(i)) for i, n in iter_nodes(understood) if n.is_leaf]
    out: list[Why] = []
    root = given.get("0") if understood is not None and not understood.is_leaf else None
    guarded: set[str] = set()
    for node_id, node in iter_nodes(final):
        if is_guard(node):
            guarded.update(i for i, _ in iter_nodes(node, node_id) if i != f"{node_id}.0")
            out.append(Why(node_id, "", "habit: a standing condition guards this step"))
            continue
        if node_id in guarded:
            out.append(Why(node_id, "", "habit: part of the guard"))
            continue
        if node.is_leaf:
            out.append(_leaf_reason(node_id, node, originals))
        elif node_id == "0" and root is not None:
            out.append(_copy(root, "0"))
    return out


def _leaf_reason(node_id: str, node: Node,
                 originals: list[tuple[Node, Explanation | None]]) -> Why:
    if node.repair:  # a step the robot added, and why ("the bedroom door is closed on the way")
        return Why(node_id, "", f"repair: {node.repair}")
    for index, (original, why) in enumerate(originals):
        if original == node:
            del originals[index]
            if why is not None:
                return _copy(why, node_id)
            return Why(node_id, "", "understood")
    return Why(node_id, "", "repair: a standard step the next one needs")


def _copy(why: Explanation, node_id: str) -> Why:
    return Why(node_id, why.words, why.by, float(why.score or 0.0))


def reason_for(explain: Sequence[Why], final: Node, node_id: str) -> Why | None:
    """The reason recorded for `node_id` (None if the id is not in the tree)."""
    try:
        get_node(final, node_id)
    except Exception:  # noqa: BLE001 - an id from an older tree
        return None
    return next((w for w in explain if w.node_id == node_id), None)
