""""X instead" while a plan runs changes a thing of the same kind as the one it names."""

from __future__ import annotations

from diagbt_tui.bt.spec import iter_nodes
from diagbt_tui.dialogue.session import Session


def test_a_drive_instead_changes_the_room_not_the_fridge(session: Session) -> None:
    """"actually go to the living room instead" changes the room of the drive, never the
    fridge: "OK, the living room instead of the kitchen.", open(fridge) kept."""
    session.say("go to the kitchen, open the fridge, then close it")
    session.step(1.0)
    (reply,) = session.say("actually go to the living room instead")
    assert (reply.kind, reply.text) == ("confirm", "OK, the living room instead of the kitchen.")
    assert session.tree is not None
    steps = [n.describe() for _, n in iter_nodes(session.tree) if n.is_leaf]
    assert "open(target=fridge)" in steps and "go_to(target=living_room)" in steps
    assert not any("living_room" in s and not s.startswith("go_to") for s in steps)
