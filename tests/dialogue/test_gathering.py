""""everything on the kitchen table" is the things the robot knows to be there."""

from __future__ import annotations

from diagbt_tui.bt.spec import iter_nodes
from diagbt_tui.dialogue.session import Session


def _steps(session: Session, name: str) -> list[str]:
    assert session.tree is not None
    return [str(n.arg_map.get("object")) for _, n in iter_nodes(session.tree)
            if n.is_leaf and n.name == name]


def test_bring_me_everything_on_a_table_brings_each_thing_there(session: Session) -> None:
    """"everything on the kitchen table" is the things the robot knows to lie there now:
    the blue mug, the spoon and the plate, each given."""
    (reply,) = session.say("bring me everything on the kitchen table")
    assert reply.kind == "tree", reply.text
    # worlds/apartment.yaml: the blue mug, the spoon and the plate are on the kitchen table
    assert _steps(session, "give") == ["blue_mug", "spoon", "plate"]
    assert session.run_until_idle() and session.status == "SUCCESS"
    objects = session.facts()["objects"]
    assert [objects[t] for t in ("blue_mug", "spoon", "plate")] == ["user"] * 3


def test_everything_from_one_place_to_another(session: Session) -> None:
    (reply,) = session.say("put everything on the counter on the kitchen table")
    assert reply.kind == "tree", reply.text
    assert _steps(session, "place") == ["red_mug", "cup", "bowl"]
    assert session.run_until_idle() and session.status == "SUCCESS"
    assert {session.facts()["objects"][t] for t in ("red_mug", "cup", "bowl")} == {
        "kitchen_table"}


def test_nothing_known_there_is_said_not_asked(session: Session) -> None:
    """The phone lies on the bed, but the robot has not seen it."""
    (reply,) = session.say("bring me everything on the bed")
    assert (reply.kind, reply.text) == ("info", "I don't know of anything on the bed.")
    assert session.tree is None or not _steps(session, "give")


def test_everything_without_a_place_is_still_each_thing(session: Session) -> None:
    session.say("switch on the tv")  # the others are off already: said, and left as they are
    assert session.run_until_idle()
    replies = session.say("switch everything off")
    assert replies[-1].kind == "tree", replies


def test_a_room_holds_what_lies_in_it_now_not_what_started_there(session: Session) -> None:
    """A room holds what lies in it now: the cup put on the couch is in the living room,
    not in the kitchen it started in, and "bring me everything in the kitchen" leaves it."""
    session.say("put the cup on the couch")
    assert session.run_until_idle() and session.facts()["objects"]["cup"] == "couch"
    (kitchen,) = session.say("what is in the kitchen?")
    (living,) = session.say("what is in the living room?")
    said = kitchen.text.lower(), living.text.lower()
    assert "the cup" not in said[0] and "the cup" in said[1], said
    (reply,) = session.say("bring me everything in the kitchen")
    assert reply.kind == "tree", reply.text
    assert "cup" not in _steps(session, "give") and "red_mug" in _steps(session, "give")
