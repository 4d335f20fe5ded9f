"""The tree spec validates itself and names the offending node."""

from __future__ import annotations

import pytest

from diagbt_tui.bt import spec as s
from diagbt_tui.bt.canonical import from_dict, to_dict
from diagbt_tui.errors import TreeSpecError


def test_a_leaf_with_children_is_refused_by_name() -> None:
    with pytest.raises(TreeSpecError, match="tree.children\\[0\\]: a condition is a leaf"):
        from_dict({"type": "sequence", "children": [
            {"type": "condition", "name": "is_open", "children": [{"type": "action", "name": "x"}]}
        ]})


def test_an_empty_composite_is_refused() -> None:
    with pytest.raises(TreeSpecError, match="needs at least one child"):
        s.sequence()


def test_a_decorator_with_two_children_is_refused() -> None:
    with pytest.raises(TreeSpecError, match="exactly one child"):
        from_dict({"type": "inverter", "children": [
            {"type": "action", "name": "a"}, {"type": "action", "name": "b"}]})


def test_an_unknown_node_type_is_refused() -> None:
    with pytest.raises(TreeSpecError, match="unknown node type 'blender'"):
        from_dict({"type": "blender"})


def test_selector_reads_as_fallback_and_defaults_are_left_out() -> None:
    tree = from_dict({"tree": {"type": "selector", "children": [
        {"type": "parallel", "success_threshold": 2, "children": [
            {"type": "action", "name": "a", "args": {}}, {"type": "action", "name": "b"}]}]}})
    assert tree.type is s.NodeType.FALLBACK
    assert to_dict(tree) == {"type": "fallback", "children": [
        {"type": "parallel", "children": [
            {"type": "action", "name": "a"}, {"type": "action", "name": "b"}]}]}


def test_node_ids_are_child_index_paths() -> None:
    tree = s.sequence(s.action("a"), s.fallback(s.condition("c"), s.action("b")))
    ids = [node_id for node_id, _ in s.iter_nodes(tree)]
    assert ids == ["0", "0.0", "0.1", "0.1.0", "0.1.1"]
    assert s.get_node(tree, "0.1.1").name == "b"
