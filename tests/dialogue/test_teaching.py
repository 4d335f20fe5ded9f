"""Teaching answered the way people answer: a list that ends in "done", "I don't know",
a step that is the skill itself, "undo" of a step, a memory file that holds another
skill. The Session on the real world, skills and encoder."""

from __future__ import annotations

from pathlib import Path

import pytest

from diagbt_tui.commands.replay import open_session
from diagbt_tui.dialogue.session import Session
from diagbt_tui.language.encoder import shared_encoder


@pytest.fixture(scope="module")
def encoder():  # type: ignore[no-untyped-def]
    return shared_encoder()


@pytest.fixture
def session(tmp_path: Path, encoder) -> Session:  # type: ignore[no-untyped-def]
    return open_session("apartment", 0, tmp_path / "skills", encoder)


def learned(session: Session) -> set[str]:
    return {s.name for s in session.store.learned()}


def test_done_at_the_end_of_a_list_of_steps_ends_the_list(session: Session) -> None:
    session.say("find my phone")
    (reply,) = session.say("go to each room and look for it, then pick it up, done")
    assert reply.text == ("To find your phone, I'll: 1. go to each room and look for it "
                          "2. pick it up. Is that right?")
    assert [r.kind for r in session.say("yes")] == ["confirm", "tree"]
    assert learned(session) == {"find"}


def test_done_after_a_nested_lesson_reads_the_list_back_once_it_is_learned(
        session: Session) -> None:
    session.say("serve breakfast")
    session.say("yes")
    assert "make toast either" in session.say("make toast, then bring me the plate. done")[0].text
    session.say("switch on the stove")
    session.say("done")
    (reply,) = session.say("yes")
    assert reply.text.startswith("Thanks, now I know how to make toast.")
    assert "To serve breakfast, I'll: 1. make toast 2. bring you the plate" in reply.text
    assert learned(session) == {"make_toast"}
