"""A room named alone means going there: "kitchen" is go_to(kitchen), never leave_room.
A name has no verb to compare by similarity, so the grammar reads it as a drive."""

from __future__ import annotations

import pytest

from diagbt_tui.language.understand import Understander


@pytest.mark.parametrize("said, room", [("kitchen", "kitchen"), ("the bedroom", "bedroom"),
                                        ("living room", "living_room")])
def test_a_room_named_alone_means_go_there(understander: Understander, said: str,
                                           room: str) -> None:
    doc = understander.understand(said).to_json()
    assert doc["kind"] == "tree", doc
    leaves = [n for n in _leaves(doc["tree"]) if n["name"] != "open"]
    assert leaves[-1] == {"type": "action", "name": "go_to", "args": {"target": room}}
    assert not any(n["name"] == "leave_room" for n in _leaves(doc["tree"]))
    assert any(e["by"].startswith("a room named alone") for e in doc["explain"]), doc


def test_a_name_after_a_step_still_borrows_that_steps_verb(understander: Understander) -> None:
    doc = understander.understand("open the bathroom door and the bedroom door").to_json()
    assert [n["name"] for n in _leaves(doc["tree"])].count("open") == 2


def _leaves(node: dict) -> list[dict]:
    children = node.get("children")
    if not children:
        return [node] if node.get("type") == "action" else []
    return [leaf for child in children for leaf in _leaves(child)]
