"""Every instruction of regression.yaml gives the tree (or question, unknown, error)
written there by hand."""

from __future__ import annotations

import re
from pathlib import Path
from typing import Any

import pytest
import yaml

from diagbt_tui.bt.spec import Node, NodeType
from diagbt_tui.language.understand import Context, Understander
from diagbt_tui.memory.skill import Skill

TABLE = yaml.safe_load((Path(__file__).parent / "regression.yaml").read_text(encoding="utf-8"))
_TOKEN = re.compile(r"\s*(?:(\w+)(?:\[(\d+)\])?\(|(\))|(,)|([^,()]+))")


def parse_tree(text: str, kinds: dict[str, str]) -> Node:
    """The table's notation: `sequence(go_to(target=kitchen), repeat[2](say(text=hi)))`."""
    node, rest = _node(text.strip(), kinds)
    assert not rest.strip(), f"trailing text {rest!r}"
    return node


def _node(text: str, kinds: dict[str, str]) -> tuple[Node, str]:
    m = re.match(r"\s*(\w+)(?:\[(\d+)\])?\(", text)
    assert m, f"bad tree text {text!r}"
    name, count, rest = m.group(1), m.group(2), text[m.end():]
    composite = {"sequence", "fallback", "parallel", "inverter", "repeat", "retry", "timeout"}
    if name in composite:
        children: list[Node] = []
        while not rest.lstrip().startswith(")"):
            child, rest = _node(rest, kinds)
            children.append(child)
            rest = rest.lstrip()
            if rest.startswith(","):
                rest = rest[1:]
        rest = rest.lstrip()[1:]
        extra: dict[str, Any] = {}
        if name == "repeat":
            extra["times"] = int(count)
        elif name == "retry":
            extra["attempts"] = int(count)
        elif name == "timeout":
            extra["seconds"] = float(count)
        return Node(NodeType(name), children=tuple(children), **extra), rest
    close = rest.index(")")
    inner, rest = rest[:close], rest[close + 1:]
    args: dict[str, Any] = {}
    for part in filter(None, (p.strip() for p in inner.split(","))):
        key, _, value = part.partition("=")
        args[key.strip()] = int(value) if value.strip().isdigit() else value.strip()
    kind = {"action": NodeType.ACTION, "condition": NodeType.CONDITION,
            "skill": NodeType.SUBTREE}[kinds[name]]
    return Node(kind, name=name, args=tuple(args.items())), rest


def _id(case: dict[str, Any]) -> str:
    return str(case["say"])[:50] or "<empty>"


@pytest.mark.parametrize("case", TABLE, ids=[_id(c) for c in TABLE])
def test_instruction_gives_the_expected_answer(
    case: dict[str, Any], understander: Understander, primitives: list[Skill]
) -> None:
    context = Context(**case.get("context", {}))
    result = understander.understand(case["say"], context)
    assert result.text and "Understanding(" not in result.text
    if "tree" in case:
        kinds = {s.name: s.kind for s in primitives}
        assert result.kind == "tree", f"{result.kind}: {result.text}"
        assert result.tree == parse_tree(case["tree"], kinds), result.text
        ids = {e.node_id for e in result.explain}
        assert ids == {i for i, _ in _iter(result.tree)}
    elif "question" in case:
        qtype, *options = case["question"]
        assert result.kind == "question", f"{result.kind}: {result.text}"
        assert result.question_type == qtype
        if options:
            assert result.options == options
    elif "unknown" in case:
        assert result.kind == "unknown", f"{result.kind}: {result.text}"
        if case["unknown"] is not True:
            assert result.clause == case["unknown"]
    else:
        assert result.kind == "error", f"{result.kind}: {result.text}"


def _iter(tree: Node) -> list[tuple[str, Node]]:
    from diagbt_tui.bt.spec import iter_nodes

    return list(iter_nodes(tree))


def test_the_table_is_large_enough() -> None:
    assert len(TABLE) >= 80
