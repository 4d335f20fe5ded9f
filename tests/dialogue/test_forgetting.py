""""Shall I forget how to make coffee?" answered by something else than yes or no."""

from __future__ import annotations

from diagbt_tui.dialogue.session import Session
from tests.dialogue.test_replies_about_the_robot_skills_and_slips import teach_make_coffee


def test_a_new_instruction_at_shall_i_forget_keeps_the_skill_and_is_done(
        session: Session) -> None:
    """A new instruction answering "Shall I forget how to make coffee?" drops the
    question, as any yes-or-no question does: "go to the bedroom" is planned, the skill
    kept."""
    teach_make_coffee(session)
    (asked,) = session.say("forget make coffee")
    assert asked.kind == "question" and "forget how to make coffee" in asked.text
    replies = session.say("go to the bedroom")
    assert [r.kind for r in replies] == ["tree"], [r.text for r in replies]
    assert session.pending is None and "make_coffee" in session.store
    assert session.run_until_idle() and session.facts()["robot_room"] == "bedroom"
