"""The BT.CPP control nodes, loops and repairs as spec nodes: built, validated, stored."""

from __future__ import annotations

import json

import pytest
import yaml

from diagbt_tui.bt import spec as s
from diagbt_tui.bt.canonical import from_dict, to_dict
from diagbt_tui.errors import TreeSpecError

CLOSE = s.action("close", object="fridge")
IS_OPEN = s.condition("is_open", object="fridge")


def _round_trip(tree: s.Node) -> s.Node:
    via_yaml = from_dict(yaml.safe_load(yaml.safe_dump(to_dict(tree))))
    via_json = from_dict(json.loads(json.dumps(to_dict(tree))))
    assert via_yaml == via_json == tree
    return via_yaml


def test_when_is_if_then_else_with_an_always_success_else() -> None:
    tree = s.when(IS_OPEN, CLOSE)
    assert tree.type is s.NodeType.IF_THEN_ELSE
    assert tree.children == (IS_OPEN, CLOSE, s.always_success())
    assert to_dict(tree)["children"][2] == {"type": "always_success"}
    _round_trip(tree)


def test_if_then_else_has_two_or_three_children() -> None:
    with pytest.raises(TreeSpecError, match="2 or 3 children"):
        from_dict({"type": "if_then_else", "children": [{"type": "always_success"}]})
    with pytest.raises(TreeSpecError, match="2 or 3 children"):
        s.Node(s.NodeType.WHILE_DO_ELSE, children=(IS_OPEN, CLOSE, CLOSE, CLOSE))
    assert len(s.if_then_else(IS_OPEN, CLOSE).children) == 2


def test_builtin_leaves_take_no_name_arguments_or_children() -> None:
    with pytest.raises(TreeSpecError, match="has no name"):
        s.Node(s.NodeType.ALWAYS_FAILURE, name="x")
    with pytest.raises(TreeSpecError, match="takes no arguments"):
        from_dict({"type": "always_success", "args": {"a": 1}})
    with pytest.raises(TreeSpecError, match="cannot have children"):
        from_dict({"type": "sleep", "seconds": 1, "children": [{"type": "always_success"}]})
    assert s.sleep(2).describe() == "sleep 2s"
    assert s.always_failure().describe() == "always_failure"
    assert not s.always_success().is_leaf and s.always_success().is_builtin_leaf


def test_delay_and_sleep_need_seconds() -> None:
    with pytest.raises(TreeSpecError, match="needs a number of seconds"):
        from_dict({"type": "delay", "child": {"type": "always_success"}})
    with pytest.raises(TreeSpecError, match="needs a number of seconds"):
        s.sleep(-1)
    assert s.delay(CLOSE, 1.5).describe() == "delay 1.5s"
    _round_trip(s.delay(s.sleep(0.5), 1.5))


def test_for_each_defaults_to_item_and_stop_on_failure() -> None:
    tree = s.for_each(s.action("go_to", target="{item}"), "rooms")
    assert (tree.var, tree.stop_on) == ("item", s.StopOn.FAILURE)
    assert to_dict(tree) == {"type": "for_each", "over": "rooms", "children": [
        {"type": "action", "name": "go_to", "args": {"target": "{item}"}}]}
    assert tree.describe() == "for_each item in rooms"
    assert tree.members is None
    _round_trip(tree)


def test_for_each_until_success_over_a_literal_list_round_trips() -> None:
    tree = s.for_each(s.action("look_for", object="{x}", place="{room}"), "kitchen; bedroom",
                      var="room", stop_on=s.StopOn.SUCCESS)
    assert tree.members == ("kitchen", "bedroom")
    data = to_dict(tree)
    assert (data["var"], data["stop_on"]) == ("room", "success")
    assert tree.describe() == "for_each room in kitchen;bedroom until success"
    _round_trip(tree)


@pytest.mark.parametrize(("fields", "message"), [
    ({}, "needs a set to go over"),
    ({"over": ";;"}, "has no items"),
    ({"over": "rooms", "var": "the item"}, "must be a plain name"),
    ({"over": "rooms", "stop_on": "never"}, "stop_on must be one of failure, success"),
])
def test_bad_for_each_fields_are_refused(fields: dict[str, str], message: str) -> None:
    with pytest.raises(TreeSpecError, match=message):
        from_dict({"type": "for_each", **fields, "child": {"type": "always_success"}})


def test_loop_fields_on_other_nodes_are_refused() -> None:
    with pytest.raises(TreeSpecError, match="has no over"):
        from_dict({"type": "sequence", "over": "rooms", "children": [{"type": "always_success"}]})
    with pytest.raises(TreeSpecError, match="has no variable"):
        from_dict({"type": "sequence", "cases": ["a", "b"],
                   "children": [{"type": "always_success"}]})


def test_switch_has_one_child_per_case_and_a_default() -> None:
    tree = s.switch("{item}", {"kitchen": CLOSE, "bedroom": s.always_failure()},
                    s.always_success())
    assert tree.describe() == "switch {item}: kitchen | bedroom | default"
    assert _round_trip(tree).cases == ("kitchen", "bedroom")
    with pytest.raises(TreeSpecError, match="has 3 children"):
        s.Node(s.NodeType.SWITCH, variable="a", cases=("a", "b"), children=(CLOSE,))
    with pytest.raises(TreeSpecError, match="2 to 6 cases"):
        s.Node(s.NodeType.SWITCH, variable="a", cases=("a",), children=(CLOSE, CLOSE))


def test_reactive_and_decorator_nodes_round_trip() -> None:
    tree = s.reactive_sequence(
        IS_OPEN,
        s.reactive_fallback(s.keep_running_until_failure(CLOSE), s.run_once(CLOSE)),
        s.while_do_else(IS_OPEN, CLOSE, s.always_failure()),
    )
    assert _round_trip(tree) == tree
    assert s.node_type("ReactiveSequence") is s.NodeType.REACTIVE_SEQUENCE


def test_a_repair_is_kept_by_yaml_and_json_and_makes_trees_differ() -> None:
    drive = s.action("go_to", target="kitchen").with_repair("to reach the cup")
    tree = s.sequence(drive, s.action("pick", object="cup"))
    assert to_dict(tree)["children"][0]["repair"] == "to reach the cup"
    assert _round_trip(tree).children[0].repair == "to reach the cup"
    assert drive != s.action("go_to", target="kitchen")
    assert "repair" not in to_dict(s.action("go_to", target="kitchen"))
