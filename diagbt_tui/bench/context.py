"""Dialogue context for MDI-BT: an instruction may edit what was built before.

The data's consecutive instructions build on each other, as turns of one
conversation do: "add child node X to the existing sequence node", "reuse the
previously created parallel node and add X", "add child nodes package_detection and
sequence" (where "sequence" is the sequence built before). The dialogue's merger
keeps the running tree for this; here the benchmark keeps the trees of the turns
already scored (the teacher's tree where one was given, else ours) and applies such
an edit to the answer. Nothing of the current instruction's truth is read: the
history only grows after the instruction is scored.
"""

from __future__ import annotations

import re
from collections.abc import Iterator
from dataclasses import dataclass, field

from diagbt_tui.bt.spec import Node, NodeType

_KIND = {"sequence": NodeType.SEQUENCE, "selector": NodeType.FALLBACK,
         "fallback": NodeType.FALLBACK, "parallel": NodeType.PARALLEL}
_CTRL = r"(sequence|selector|fallback|parallel)"
#: "... to the existing sequence node", "reuse the previously created parallel node and add"
_EDIT_RE = re.compile(
    rf"\b(?:to|into)\s+(?:the\s+|a\s+)?(?:existing|previous(?:ly created)?|current|last)\s+"
    rf"{_CTRL}(?:\s+controller)?\s+node\b"
    rf"|\breuse\s+the\s+(?:previous(?:ly created)?|existing|last)\s+{_CTRL}"
    rf"(?:\s+controller)?\s+node\b[^.]*\badd\b"
)
#: A controller word listed as a child name: "add child nodes package_detection and sequence".
_CHILD_REF_RE = re.compile(
    rf"\bchild nodes\s+(?:\w+\s+and\s+{_CTRL}|{_CTRL}\s+and\s+\w+)(?!\s+(?:node|controller))\b"
    rf"|\badd\s+(?:{_CTRL}\s+and\s+\w+|\w+\s+and\s+{_CTRL})\s+as\s+child\s+nodes\b"
)
#: Leaves an edit's answer may carry for the words of the reference itself.
_REFERENCE_LEAVES = frozenset({"reuse", "sequence", "selector", "fallback", "parallel"})
HISTORY = 20  # turns kept; the data refers back a few turns at most


@dataclass
class DialogueContext:
    """The trees of the turns so far, newest last, and the edits they allow."""

    history: list[Node] = field(default_factory=list)
    applied: int = 0  # edits made, for the report

    def push(self, tree: Node | None) -> None:
        """Record the tree the turn ended with (the teacher's, when one was given)."""
        if tree is not None:
            self.history.append(tree)
            del self.history[:-HISTORY]

    def apply(self, text: str, answer: Node | None) -> Node | None:
        """`answer` with the instruction's references to earlier trees resolved."""
        if answer is None or not self.history:
            return answer
        t = re.sub(r"[\"'`]", "", text.lower())
        edited = self._extend(t, answer)
        if edited is None:
            edited = self._child_ref(t, answer)
        if edited is None:
            return answer
        self.applied += 1
        return edited

    def _extend(self, t: str, answer: Node) -> Node | None:
        m = _EDIT_RE.search(t)
        if m is None:
            return None
        kind = _KIND[next(g for g in m.groups() if g)]
        base = next((tree for tree in reversed(self.history) if tree.type is kind), None)
        if base is None:
            return None
        new = _new_children(answer, kind)
        kids = list(base.children) + [n for n in new if n not in base.children]
        return Node(kind, children=tuple(kids)) if new else None

    def _child_ref(self, t: str, answer: Node) -> Node | None:
        m = _CHILD_REF_RE.search(t)
        if m is None or not answer.is_composite:
            return None
        word = next(g for g in m.groups() if g)
        ref = self._latest_subtree(_KIND[word])
        if ref is None or ref in answer.children:
            return None
        kids = [c for c in answer.children if not (c.is_leaf and c.name in _REFERENCE_LEAVES)]
        first = re.search(rf"\b{word}\s+and\b", m.group(0)) is not None
        kids = [ref, *kids] if first else [*kids, ref]
        return Node(answer.type, children=tuple(kids))

    def _latest_subtree(self, kind: NodeType) -> Node | None:
        """The newest tree's last-built node of `kind` (its deepest such subtree)."""
        for tree in reversed(self.history):
            found = [n for n in _nodes(tree) if n.type is kind]
            if found:
                return found[-1]
        return None


def _new_children(answer: Node, kind: NodeType) -> list[Node]:
    """What the edit adds: the answer's children when it is the referred controller (or
    holds a leaf for the reference itself, "reuse"), else the answer as one new child."""
    loose = any(c.is_leaf and c.name in _REFERENCE_LEAVES for c in answer.children)
    kids = list(answer.children) if answer.type is kind or loose else [answer]
    return [c for c in kids if not (c.is_leaf and c.name in _REFERENCE_LEAVES)]


def _nodes(tree: Node) -> Iterator[Node]:
    """Pre-order: a subtree comes after the nodes that contain it."""
    yield tree
    for child in tree.children:
        yield from _nodes(child)
