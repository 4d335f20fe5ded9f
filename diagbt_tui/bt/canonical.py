"""The canonical dict form of a tree: what YAML and JSON files hold, and `--json` prints.

    type: sequence
    children:
      - {type: action, name: go_to, args: {target: bedroom}}
      - type: repeat
        times: 2
        children: [{type: subtree, name: find, args: {object: keys}}]

Reading accepts sugar (`selector`, a `tree:` wrapper, `child:` for a decorator);
writing always gives the form above with default fields left out.
"""

from __future__ import annotations

from collections.abc import Mapping
from typing import Any

from diagbt_tui.bt.spec import LEAVES, Node, NodeType, StopOn, node_type
from diagbt_tui.errors import TreeSpecError

_PARAMS = ("success_threshold", "times", "attempts", "seconds")
#: Text fields, written when not empty: a loop's set and switch's variable, a repair's reason.
_TEXTS = ("over", "variable", "repair")
_KNOWN_KEYS = frozenset(
    {"type", "name", "args", "children", "child", "var", "stop_on", "cases", *_PARAMS, *_TEXTS}
)


def to_dict(node: Node) -> dict[str, Any]:
    """The canonical form of `node`, fields at their defaults left out."""
    out: dict[str, Any] = {"type": node.type.value}
    if node.name:
        out["name"] = node.name
    if node.args:
        out["args"] = dict(node.args)
    for param in _PARAMS:
        value = getattr(node, param)
        if value is not None:
            out[param] = value
    for text in _TEXTS:
        if getattr(node, text):
            out[text] = getattr(node, text)
    if node.type is NodeType.FOR_EACH:
        if node.var != "item":
            out["var"] = node.var
        if node.stop_on is not StopOn.FAILURE:
            out["stop_on"] = node.stop_on.value if node.stop_on else None
    if node.cases:
        out["cases"] = list(node.cases)
    if node.children:
        out["children"] = [to_dict(c) for c in node.children]
    return out


def from_dict(data: Any, where: str = "tree") -> Node:
    """Build a validated Node from the canonical form (or its sugar).

    Errors name the offending node by its place in the document, e.g.
    `tree.children[1]: a condition is a leaf and cannot have children`.
    """
    if isinstance(data, Mapping) and "type" not in data and isinstance(data.get("tree"), Mapping):
        return from_dict(data["tree"], where)  # `tree:`, a skill file, `diagbt say --json`
    if not isinstance(data, Mapping):
        raise TreeSpecError(f"expected a node (a mapping with a type), got {_kind(data)}", where)
    if "type" not in data:
        raise TreeSpecError("a node needs a type", where)
    unknown = sorted(set(map(str, data)) - _KNOWN_KEYS)
    if unknown:
        raise TreeSpecError(f"unknown field(s): {', '.join(unknown)}", where)
    try:
        kind = node_type(str(data["type"]))
    except TreeSpecError as err:
        raise TreeSpecError(err.message, where) from None
    children = _children(data, where)
    args = data.get("args") or {}
    if not isinstance(args, Mapping):
        raise TreeSpecError(f"args must be a mapping, got {_kind(args)}", where)
    params = {p: data[p] for p in _PARAMS if data.get(p) is not None}
    if kind is NodeType.REPEAT and "times" not in params:
        params["times"] = 1
    name = data.get("name", "")
    if not isinstance(name, str | None):  # `name: [go_to]` was exported as "['go_to']"
        raise TreeSpecError(f"name must be text, got {_kind(name)}", where)
    try:
        return Node(
            kind,
            name="" if name is None else str(name) if kind in LEAVES else "",
            args=tuple((str(k), v) for k, v in args.items()),
            children=tuple(children),
            **params,
            **_texts(data, where),
        )
    except TreeSpecError as err:
        raise TreeSpecError(err.message, where) from None


def _texts(data: Mapping[str, Any], where: str) -> dict[str, Any]:
    """The loop, switch and repair fields, checked for their kinds (the Node checks the rest)."""
    out: dict[str, Any] = {}
    for key in (*_TEXTS, "var"):
        value = data.get(key)
        if value is None:
            continue
        if not isinstance(value, (str, int, float)) or isinstance(value, bool):
            raise TreeSpecError(f"{key} must be text, got {_kind(value)}", where)
        out[key] = str(value)
    if data.get("stop_on") is not None:
        try:
            out["stop_on"] = StopOn(str(data["stop_on"]).strip().lower())
        except ValueError:
            known = ", ".join(s.value for s in StopOn)
            raise TreeSpecError(f"stop_on must be one of {known}, got {data['stop_on']!r}",
                                where) from None
    cases = data.get("cases")
    if cases is not None:
        if not isinstance(cases, list):
            raise TreeSpecError(f"cases must be a list, got {_kind(cases)}", where)
        out["cases"] = tuple(str(c) for c in cases)
    return out


def _children(data: Mapping[str, Any], where: str) -> list[Node]:
    if "child" in data:
        if "children" in data:
            raise TreeSpecError("give either child or children, not both", where)
        return [from_dict(data["child"], f"{where}.child")]
    raw = data.get("children") or []
    if not isinstance(raw, list):
        raise TreeSpecError(f"children must be a list, got {_kind(raw)}", where)
    return [from_dict(c, f"{where}.children[{i}]") for i, c in enumerate(raw)]


def _kind(value: Any) -> str:
    if value is None:
        return "nothing"
    names = {str: "text", int: "a number", float: "a number", list: "a list", bool: "true/false"}
    return names.get(type(value), type(value).__name__)
