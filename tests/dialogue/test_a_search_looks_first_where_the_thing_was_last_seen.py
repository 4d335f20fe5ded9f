"""A search for a thing the robot saw before starts where it last saw it (the facts'
`last_seen`), then looks in the other rooms; a thing never seen is searched for room by
room as before."""

from __future__ import annotations

from diagbt_tui.bt.spec import Node, NodeType
from diagbt_tui.dialogue.session import Session


def _branches(session: Session) -> list[list[str]]:
    """Each branch of the plan's search: its leaves, `name(arg)`."""
    assert session.tree is not None
    search = next(n for n in _nodes(session.tree) if n.type is NodeType.FALLBACK)
    return [[f"{leaf.name}({','.join(str(v) for v in leaf.arg_map.values())})"
             for leaf in branch.leaves()] for branch in search.children]


def _nodes(node: Node) -> list[Node]:
    return [node, *(n for child in node.children for n in _nodes(child))]


def test_a_thing_moved_since_it_was_seen_is_looked_for_there_first(session: Session) -> None:
    session.say("go to the kitchen")
    assert session.run_until_idle() and session.status == "SUCCESS"
    session.world.move_thing("remote", "coffee_table")
    assert session.say("bring me the remote")[0].kind == "question"
    said = session.say("yes")
    assert "where I last saw the remote, on the couch" in said[0].text, said
    branches = _branches(session)
    assert branches[0] == ["go_to(couch)", "look_for(remote)"]
    rooms = [b[-2] for b in branches[1:]]
    assert "go_to(living_room)" not in rooms and "go_to(bedroom)" in rooms
    assert session.run_until_idle() and session.status == "SUCCESS"
    assert session.facts()["objects"]["remote"] == "user"


def test_a_thing_never_seen_is_looked_for_room_by_room(session: Session) -> None:
    assert session.say("bring me my phone")[0].kind == "question"
    said = session.say("yes")
    assert "look for the phone in every room" in said[0].text, said
    assert all(b[0].startswith("go_to(") and b[0] != "go_to(bed)"
               for b in _branches(session))
