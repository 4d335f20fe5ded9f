"""How a produced tree is scored against MDI-BT's ground truth.

- parsed: a tree came out and every leaf is in the capability set.
- exact: the normalised trees are equal. Normalising unifies controller synonyms
  (selector = fallback), names leaves by tag only, and removes what does not change
  behaviour: a composite with one child is that child, and a composite directly under
  one of the same type is merged into it (sequence(a, sequence(b, c)) = sequence(a, b, c)),
  and a parallel's children are compared as a set (it ticks them all, order aside).
- tree similarity: 1 - TED / size of the larger normalised tree, TED by APTED
  (unit costs), the `apted` library.
- plausible (the paper's measure): cosine > 0.6 between sentence embeddings of the two
  trees rendered as MDI-BT XML text. The paper used a BERT model; we use our encoder.
"""

from __future__ import annotations

import re
from collections.abc import Iterable, Sequence
from dataclasses import dataclass
from typing import Any, Union

import numpy as np

from diagbt_tui.bt.spec import Node, NodeType

PLAUSIBLE_THRESHOLD = 0.6
#: A normalised tree: a leaf's name, or (controller, (children...)).
Norm = Union[str, tuple[str, tuple[Any, ...]]]
_TAG = {NodeType.SEQUENCE: "sequence", NodeType.FALLBACK: "selector",
        NodeType.PARALLEL: "parallel"}


def normalise(node: Node) -> Norm:
    """The comparable form of `node` (see the module doc)."""
    if node.is_leaf:
        return node.name
    if not node.is_composite:  # a decorator: keep it, it changes behaviour
        return (node.type.value, (normalise(node.children[0]),))
    kids: list[Norm] = []
    for child in node.children:
        norm = normalise(child)
        if isinstance(norm, tuple) and norm[0] == node.type.value:
            kids.extend(norm[1])
        else:
            kids.append(norm)
    if len(kids) == 1:
        return kids[0]
    if node.type is NodeType.PARALLEL:  # a parallel ticks every child: order is no matter
        kids.sort(key=repr)
    return (node.type.value, tuple(kids))


def exact(ours: Node | None, truth: Node | None) -> bool:
    if ours is None or truth is None:
        return ours is None and truth is None
    return normalise(ours) == normalise(truth)


def _size(norm: Norm) -> int:
    return 1 if isinstance(norm, str) else 1 + sum(_size(c) for c in norm[1])


def _bracket(norm: Norm) -> str:
    if isinstance(norm, str):
        return "{" + _label(norm) + "}"
    return "{" + _label(norm[0]) + "".join(_bracket(c) for c in norm[1]) + "}"


def _label(text: str) -> str:
    return "".join(ch for ch in text if ch not in "{}") or "_"


def tree_edit_distance(a: Node, b: Node) -> int:
    """APTED distance between the normalised trees (insert, delete, rename cost 1)."""
    from apted import APTED
    from apted.helpers import Tree

    ta = Tree.from_text(_bracket(normalise(a)))
    tb = Tree.from_text(_bracket(normalise(b)))
    return int(APTED(ta, tb).compute_edit_distance())


def tree_similarity(ours: Node | None, truth: Node | None) -> float:
    """1 - TED / larger normalised size; 0 when a tree is missing (1 if both are)."""
    if ours is None or truth is None:
        return 1.0 if ours is None and truth is None else 0.0
    larger = max(_size(normalise(ours)), _size(normalise(truth)))
    return 1.0 - tree_edit_distance(ours, truth) / larger


def is_parsed(ours: Node | None, capabilities: Iterable[str]) -> bool:
    """A tree came out and uses only leaves the robot has."""
    if ours is None:
        return False
    known = set(capabilities)
    return all(leaf.name in known for leaf in ours.leaves())


def is_parsed_named(ours: Node | None, capabilities: Iterable[str], text: str) -> bool:
    """`is_parsed`, also accepting a leaf whose name the instruction spells out."""
    if ours is None:
        return False
    known = set(capabilities) | set(re.findall(r"[a-z0-9_]+", text.lower()))
    return all(leaf.name in known for leaf in ours.leaves())


def to_xml(node: Node | None) -> str:
    """A tree in MDI-BT's own XML style (how the paper embedded trees for 'plausible')."""
    if node is None:
        return ""
    if node.is_leaf:
        kind = "condition" if node.type is NodeType.CONDITION else "action"
        return f"<{node.name} name='{node.name}' type=\"{kind}\"/>"
    tag = _TAG.get(node.type, node.type.value)
    inner = "".join(to_xml(c) for c in node.children)
    return f"<{tag} name='{tag}' type=\"controller\">{inner}</{tag}>"


def plausibility(encoder: Any, ours: Sequence[str], truth: Sequence[str]) -> np.ndarray:
    """Cosine similarity of each (ours, truth) XML pair, encoded in one batch; 0 if ours empty."""
    texts = list(dict.fromkeys([t for t in (*ours, *truth) if t]))
    index = {t: i for i, t in enumerate(texts)}
    vectors = encoder.encode(texts) if texts else np.zeros((0, 1), dtype=np.float32)
    out = np.zeros(len(ours), dtype=np.float32)
    for i, (a, b) in enumerate(zip(ours, truth, strict=True)):
        if a and b:
            out[i] = float(vectors[index[a]] @ vectors[index[b]])
    return out


@dataclass
class Outcome:
    """One instruction's result."""

    scenario: str
    index: int
    level: int
    text: str
    truth: Node | None
    ours: Node | None
    source: str  # which part produced the tree: a rule kind, "understander" or "none"
    parsed: bool
    exact: bool
    similarity: float
    latency_ms: float
    rules_after: int
    cosine: float = 0.0
    parsed_named: bool = False  # parsed, if node names spelled out in the text count


    @property
    def plausible(self) -> bool:
        return self.cosine > PLAUSIBLE_THRESHOLD


def summarise(outcomes: Sequence[Outcome]) -> dict[str, float | int]:
    """n and the four rates (fractions 0..1) over some outcomes."""
    n = len(outcomes)
    if n == 0:
        return {"n": 0, "parsed": 0.0, "plausible": 0.0, "exact": 0.0, "tree_similarity": 0.0}

    def rate(values: Iterable[float]) -> float:
        return round(float(sum(values)) / n, 4)

    return {
        "n": n,
        "parsed": rate(o.parsed for o in outcomes),
        "plausible": rate(o.plausible for o in outcomes),
        "exact": rate(o.exact for o in outcomes),
        "tree_similarity": rate(o.similarity for o in outcomes),
    }
