"""Tree files: reading YAML / JSON / BT.CPP XML and writing every format.

Every problem a user can cause becomes one FileFormatError with the path, the line
(when there is one) and what is wrong, e.g.

    tree.yaml:7: tree.children[1]: a condition is a leaf and cannot have children

A spec error names its node by document path (`tree.children[1]`); we map that
path back to a line through the YAML node marks (`yaml.compose`). JSON is parsed
with `json` and, since JSON is YAML, mapped to lines the same way.
"""

from __future__ import annotations

import json
import re
from collections.abc import Callable, Collection
from pathlib import Path
from typing import Any

import yaml

from diagbt_tui.atomic import atomic_write_text
from diagbt_tui.bt.btcpp import read_main_tree, tree_to_btcpp
from diagbt_tui.bt.canonical import from_dict, to_dict
from diagbt_tui.bt.render import render_text, to_dot, to_mermaid
from diagbt_tui.bt.spec import DECORATORS, Node, NodeType
from diagbt_tui.errors import FileFormatError, TreeSpecError, UnknownNodeError
from diagbt_tui.loading import compose_yaml, parse_json, parse_yaml, read_text

#: Formats `dump_tree` writes, in the order `--help` lists them.
FORMATS = ("yaml", "json", "btcpp", "dot", "mermaid", "text")
#: Formats `load_tree` reads, by file suffix (anything else is read as YAML).
READ_SUFFIXES = {".yaml": "yaml", ".yml": "yaml", ".json": "json", ".xml": "btcpp"}
#: The format a file suffix suggests for writing.
WRITE_SUFFIXES = {**READ_SUFFIXES, ".dot": "dot", ".gv": "dot", ".mmd": "mermaid",
                  ".mermaid": "mermaid", ".txt": "text"}


# --- reading -------------------------------------------------------------------


def load_tree(path: str | Path, known: Collection[str] | None = None) -> Node:
    """The tree in `path` (format by suffix); FileFormatError for any problem.

    `known` names leaves a BT.CPP file may use without declaring them (see `read_btcpp`).
    """
    text = read_text(path)
    fmt = READ_SUFFIXES.get(Path(path).suffix.lower(), "yaml")
    return loads_tree(text, fmt, str(path), known)


def loads_tree(
    text: str, fmt: str = "yaml", path: str = "<string>", known: Collection[str] | None = None
) -> Node:
    """The tree in `text` written in `fmt` (yaml, json or btcpp)."""
    try:
        return _loads_tree(text, fmt, path, known)
    except RecursionError:
        raise FileFormatError(path, "the tree is nested too deeply") from None


def _loads_tree(text: str, fmt: str, path: str, known: Collection[str] | None) -> Node:
    if fmt == "btcpp":
        if not text.strip():
            raise FileFormatError(path, "the file is empty; expected a BT.CPP <root> document")
        try:
            return read_main_tree(text, path, known)
        except UnknownNodeError as err:  # with the line of each, as for a YAML tree
            raise _unknown_in(path, text, err.names) from None
    data = parse_json(text, path) if fmt == "json" else _parse_yaml(text, path)
    if data is None:
        raise FileFormatError(path, "the file is empty; expected a tree (a mapping with a type)")
    _refuse_answer_without_tree(data, path)
    try:
        return from_dict(data)
    except TreeSpecError as err:
        line = node_line(text, err.where) if err.where else None
        raise FileFormatError(path, str(err), line) from None


#: The reply kinds of `diagbt say --json` that hold no tree.
ANSWERS_WITHOUT_TREE = ("question", "unknown", "info", "error")


def _refuse_answer_without_tree(data: Any, path: str) -> None:
    """A `diagbt say --json` answer of a kind without a tree is said to be one, with its
    text: {"kind": "info", "text": "..."} is not "tree: a node needs a type"."""
    if (isinstance(data, dict) and "type" not in data and "tree" not in data
            and data.get("kind") in ANSWERS_WITHOUT_TREE):
        said = str(data.get("text") or "")[:120]
        raise FileFormatError(path, f"this `diagbt say` answer holds no tree: its kind is "
                              f"{data['kind']} ({said!r}); only a `tree` answer has one")


def _parse_yaml(text: str, path: str) -> Any:
    return parse_yaml(text, path)[0]


_STEP = re.compile(r"\.(\w+)|\[(\d+)\]")


def name_lines(text: str, names: Collection[str]) -> dict[str, int]:
    """The first line on which each of `names` appears as a whole word (YAML, JSON and
    BT.CPP alike), for errors that are found after loading, such as unknown nodes."""
    found: dict[str, int] = {}
    for number, line in enumerate(text.splitlines(), start=1):
        for name in names:
            if name not in found and re.search(rf"(?<![\w-]){re.escape(name)}(?![\w-])", line):
                found[name] = number
    return found


def unknown_nodes_error(path: str | Path, names: Collection[str]) -> FileFormatError:
    """An unknown-node error for a tree file, pointing at the line of the first one."""
    try:
        text = read_text(path)
    except FileFormatError:
        text = ""
    return _unknown_in(path, text, names)


def _unknown_in(path: str | Path, text: str, names: Collection[str]) -> FileFormatError:
    lines = name_lines(text, names)
    listed = ", ".join(f"{n} (line {lines[n]})" if n in lines else n for n in sorted(names))
    first = min(lines.values(), default=None)
    return FileFormatError(path, f"unknown node(s): {listed}", first)


def node_line(text: str, where: str) -> int | None:
    """The 1-based line of the node a document path (`tree.children[1].child`) names."""
    head, _, rest = where.partition(".")
    if head != "tree" and not head.startswith("tree["):
        return None
    node = _unwrap(compose_yaml(text))
    for match in _STEP.finditer(where[len("tree"):]):
        key, index = match.groups()
        node = _mapping_value(node, key) if key else _sequence_item(node, int(index))
        if node is None:
            return None
    return node.start_mark.line + 1 if node is not None else None


def id_line(text: str, node_id: str) -> int | None:
    """The 1-based line of the node `node_id` ("0.1.0") in a YAML or JSON tree file."""
    return tree_node_line(compose_yaml(text), node_id)


def tree_node_line(tree: yaml.Node | None, node_id: str) -> int | None:
    """The 1-based line of node `node_id` in a composed tree (or below its `tree:` key).

    It is the line of the node itself, the one a person should look at: a decorator's
    child is found whether it is written `children: [...]` or `child:`.
    """
    node = _unwrap(tree)
    for part in node_id.split(".")[1:]:
        index = int(part)
        children = _mapping_value(node, "children")
        node = (_sequence_item(children, index) if children is not None
                else _mapping_value(node, "child") if index == 0 else None)
        if node is None:
            return None
    return node.start_mark.line + 1 if node is not None else None


def _unwrap(node: yaml.Node | None) -> yaml.Node | None:
    """Step into a `tree:` wrapper (a skill file's, say), as `from_dict` does."""
    if _mapping_value(node, "type") is None and isinstance(_mapping_value(node, "tree"),
                                                           yaml.MappingNode):
        return _unwrap(_mapping_value(node, "tree"))
    return node


def _mapping_value(node: yaml.Node | None, key: str) -> yaml.Node | None:
    if isinstance(node, yaml.MappingNode):
        for k, v in node.value:
            if isinstance(k, yaml.ScalarNode) and k.value == key:
                value: yaml.Node = v
                return value
    return None


def _sequence_item(node: yaml.Node | None, index: int) -> yaml.Node | None:
    if isinstance(node, yaml.SequenceNode) and index < len(node.value):
        item: yaml.Node = node.value[index]
        return item
    return None


# --- writing -------------------------------------------------------------------


class _Flow(dict):  # type: ignore[type-arg]
    """A mapping the YAML dumper writes on one line: `{type: action, name: go_to}`."""


class _FlowList(list):  # type: ignore[type-arg]
    """A list the YAML dumper writes on one line: a decorator's single leaf child."""


class _TreeDumper(yaml.SafeDumper):
    """Block style for composites and decorators, flow style for leaves, lists indented."""

    def increase_indent(self, flow: bool = False, indentless: bool = False) -> None:
        super().increase_indent(flow, False)


def _represent_flow(dumper: yaml.SafeDumper, data: _Flow) -> yaml.Node:
    return dumper.represent_mapping("tag:yaml.org,2002:map", data.items(), flow_style=True)


def _represent_flow_list(dumper: yaml.SafeDumper, data: _FlowList) -> yaml.Node:
    return dumper.represent_sequence("tag:yaml.org,2002:seq", data, flow_style=True)


_TreeDumper.add_representer(_Flow, _represent_flow)
_TreeDumper.add_representer(_FlowList, _represent_flow_list)


def _is_decorator(data: dict[str, Any]) -> bool:
    return NodeType(data["type"]) in DECORATORS


def _flow_leaves(data: dict[str, Any]) -> dict[str, Any]:
    if "children" not in data:
        return _Flow(data)
    children = [_flow_leaves(c) for c in data["children"]]
    if len(children) == 1 and isinstance(children[0], _Flow) and _is_decorator(data):
        return {**data, "children": _FlowList(children)}
    return {**data, "children": children}


def tree_to_yaml(node: Node) -> str:
    """The canonical YAML form: block style, one leaf a line."""
    return yaml.dump(_flow_leaves(to_dict(node)), Dumper=_TreeDumper, sort_keys=False,
                     default_flow_style=False, allow_unicode=True, width=120)


def tree_to_json(node: Node) -> str:
    return json.dumps(to_dict(node), indent=2, ensure_ascii=False) + "\n"


_WRITERS: dict[str, Callable[[Node], str]] = {
    "yaml": tree_to_yaml,
    "json": tree_to_json,
    "btcpp": tree_to_btcpp,
    "dot": to_dot,
    "mermaid": to_mermaid,
    "text": render_text,
}


def dump_tree(node: Node, fmt: str = "yaml") -> str:
    """`node` written in `fmt`, one of FORMATS."""
    try:
        writer = _WRITERS[fmt]
    except KeyError:
        raise TreeSpecError(f"unknown format {fmt!r} (known: {', '.join(FORMATS)})") from None
    return writer(node)


def write_text_atomic(path: str | Path, text: str) -> None:
    """Write `text` to `path` atomically (see `diagbt_tui.atomic`), as a user-facing error.

    Any OSError becomes one FileFormatError naming the path, so the CLI prints one line.
    """
    try:
        atomic_write_text(Path(path), text)
    except OSError as err:
        raise FileFormatError(path, f"cannot write: {err.strerror or err}") from None
