"""Drawings of a tree: Graphviz DOT, Mermaid flowchart and a unicode text tree.

All three are write-only views of a spec. Node ids are the spec ids of
`iter_nodes` ("0", "0.1", ...), so a status keyed by id lands on the right line.
"""

from __future__ import annotations

import re
from collections.abc import Mapping

from diagbt_tui.bt.snapshot import Status
from diagbt_tui.bt.spec import ArgValue, Node, NodeType, iter_nodes

#: The glyph a composite or decorator is drawn with.
SYMBOLS: Mapping[NodeType, str] = {
    NodeType.SEQUENCE: "→",
    NodeType.FALLBACK: "?",
    NodeType.PARALLEL: "⇉",
    NodeType.INVERTER: "¬",
    NodeType.REPEAT: "↻",
    NodeType.RETRY: "⟲",
    NodeType.TIMEOUT: "⏱",
    NodeType.FORCE_SUCCESS: "✓",
    NodeType.REACTIVE_SEQUENCE: "⇢",
    NodeType.REACTIVE_FALLBACK: "⁇",
    NodeType.IF_THEN_ELSE: "⋔",
    NodeType.WHILE_DO_ELSE: "⟳",
    NodeType.SWITCH: "⑂",
    NodeType.DELAY: "⌛",
    NodeType.KEEP_RUNNING_UNTIL_FAILURE: "∞",
    NodeType.RUN_ONCE: "①",
    NodeType.FOR_EACH: "∀",
    NodeType.ALWAYS_SUCCESS: "⊤",
    NodeType.ALWAYS_FAILURE: "⊥",
    NodeType.SLEEP: "⏾",
}

#: The mark a status puts in front of a line of the text tree.
STATUS_MARKS: Mapping[Status, str] = {
    Status.INVALID: "·",
    Status.RUNNING: "▶",
    Status.SUCCESS: "✔",
    Status.FAILURE: "✘",
}


_CONTROL = re.compile("[\x00-\x1f\x7f-\x9f]")


def one_line(text: str) -> str:
    """`text` with control characters (newlines, tabs, ESC) as spaces: safe on one line."""
    return _CONTROL.sub(" ", text)


def _value(value: ArgValue) -> str:
    if isinstance(value, bool):
        return "true" if value else "false"
    return one_line(str(value))


def label(node: Node) -> str:
    """A short one-line label: `go_to(kitchen)`, `→`, `⇉ 1/2`, `↻ x2`, `⏱ 5s`."""
    if node.is_leaf:
        return f"{one_line(node.name)}({', '.join(_value(v) for _, v in node.args)})"
    symbol = SYMBOLS[node.type]
    if node.type in (NodeType.FOR_EACH, NodeType.SWITCH):
        return f"{symbol} {one_line(node.describe())}"
    count = node.count_text()
    return f"{symbol} {count}" if count else symbol


def long_label(node: Node) -> str:
    """The label for the terminal, type spelled out: `→ sequence`, `is_open(door)?`."""
    if node.type is NodeType.CONDITION:
        return f"{label(node)}?"
    if node.type is NodeType.SUBTREE:
        return f"⤷ {label(node)}"
    if node.is_leaf:
        return label(node)
    return f"{SYMBOLS[node.type]} {one_line(node.describe())}"


# --- text ------------------------------------------------------------------------


def render_text(
    node: Node,
    statuses: Mapping[str, Status] | None = None,
    feedback: Mapping[str, str] | None = None,
) -> str:
    """A unicode tree (├── └── │), one node a line, with optional status marks.

    `statuses` and `feedback` are keyed by node id; a node without a status gets
    the INVALID mark when any status is given, no mark otherwise.
    """
    lines: list[str] = []
    _text_lines(node, "0", "", "", lines, statuses, feedback or {})
    return "\n".join(lines) + "\n"


def _text_lines(
    node: Node,
    node_id: str,
    lead: str,
    branch: str,
    lines: list[str],
    statuses: Mapping[str, Status] | None,
    feedback: Mapping[str, str],
) -> None:
    mark = ""
    if statuses is not None:
        mark = STATUS_MARKS[statuses.get(node_id, Status.INVALID)] + " "
    note = one_line(feedback.get(node_id, ""))
    text = f"{lead}{branch}{mark}{long_label(node)}" + (f"  — {note}" if note else "")
    lines.append(text)
    child_lead = lead + {"├── ": "│   ", "└── ": "    "}.get(branch, "")
    for index, child in enumerate(node.children):
        last = index == len(node.children) - 1
        _text_lines(child, f"{node_id}.{index}", child_lead, "└── " if last else "├── ",
                    lines, statuses, feedback)


# --- Graphviz DOT ------------------------------------------------------------------

_DOT_SHAPES: Mapping[NodeType, str] = {
    NodeType.ACTION: 'shape=box, style="rounded"',
    NodeType.CONDITION: "shape=ellipse",
    NodeType.SUBTREE: "shape=box, peripheries=2",
    NodeType.SEQUENCE: "shape=box",
    NodeType.FALLBACK: "shape=box",
    NodeType.PARALLEL: "shape=box",
}


def dot_id(node_id: str, prefix: str = "") -> str:
    """The DOT/Mermaid node name for a spec id: "0.1" -> "n0_1" (prefix "s2_": "s2_n0_1")."""
    return prefix + "n" + node_id.replace(".", "_")


def dot_quote(text: str) -> str:
    escaped = text.replace("\\", "\\\\").replace('"', '\\"')
    return '"' + escaped.replace("\n", "\\n").replace("\r", "") + '"'


def to_dot(node: Node, graph_name: str = "behavior_tree") -> str:
    """A Graphviz digraph: actions boxes, conditions ellipses, decorators diamonds."""
    lines = [f"digraph {dot_quote(graph_name)} {{", "  rankdir=TB;",
             '  node [fontname="Helvetica"];', *dot_body(node), "}"]
    return "\n".join(lines) + "\n"


def dot_body(node: Node, prefix: str = "", indent: str = "  ") -> list[str]:
    """The node and edge statements of one tree (ids prefixed, for several in one graph)."""
    lines = []
    for node_id, item in iter_nodes(node):
        shape = _DOT_SHAPES.get(item.type, "shape=diamond")
        lines.append(f"{indent}{dot_id(node_id, prefix)} [label={dot_quote(label(item))}, "
                     f"{shape}];")
    lines += [f"{indent}{parent} -> {child};" for parent, child in _edges(node, prefix)]
    return lines


def _edges(node: Node, prefix: str) -> list[tuple[str, str]]:
    """(parent id, child id) of every edge, parents in `iter_nodes` order: ("n0", "n0_0")."""
    return [(dot_id(node_id, prefix), dot_id(f"{node_id}.{index}", prefix))
            for node_id, item in iter_nodes(node) for index in range(len(item.children))]


# --- Mermaid -------------------------------------------------------------------------

_MERMAID_ENTITIES = {'"': "#quot;", "#": "#35;", "<": "#lt;", ">": "#gt;", "`": "#96;",
                     "\n": " ", "\r": " "}
_MERMAID_SHAPES: Mapping[NodeType, tuple[str, str]] = {
    NodeType.ACTION: ("[", "]"),
    NodeType.CONDITION: ("([", "])"),
    NodeType.SUBTREE: ("[[", "]]"),
    NodeType.SEQUENCE: ("[", "]"),
    NodeType.FALLBACK: ("[", "]"),
    NodeType.PARALLEL: ("[", "]"),
}


def mermaid_label(text: str) -> str:
    """A quoted Mermaid label; quotes, brackets, `#` and `<>` cannot break out of it."""
    return '"' + "".join(_MERMAID_ENTITIES.get(ch, ch) for ch in text) + '"'


def to_mermaid(node: Node) -> str:
    """A Mermaid `flowchart TD`: actions boxes, conditions stadiums, decorators rhombi."""
    return "\n".join(["flowchart TD", *mermaid_body(node)]) + "\n"


def mermaid_body(node: Node, prefix: str = "", indent: str = "  ") -> list[str]:
    """The node and link lines of one tree (ids prefixed, for several in one chart)."""
    lines = []
    for node_id, item in iter_nodes(node):
        opening, closing = _MERMAID_SHAPES.get(item.type, ("{", "}"))
        lines.append(f"{indent}{dot_id(node_id, prefix)}{opening}"
                     f"{mermaid_label(label(item))}{closing}")
    lines += [f"{indent}{parent} --> {child}" for parent, child in _edges(node, prefix)]
    return lines
