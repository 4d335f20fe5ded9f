"""A conditional whose check does not hold is nothing to do: SUCCESS, not a failure, alone,
as a step of a plan, and as a step of a skill the user taught."""

from __future__ import annotations

from pathlib import Path

import pytest

from diagbt_tui.commands.replay import open_session
from diagbt_tui.dialogue.session import Session
from diagbt_tui.language.encoder import MiniLMEncoder


def _fridge(session: Session, is_open: bool) -> Session:
    getattr(session.world, "state").containers["fridge"] = is_open  # noqa: B009
    return session


@pytest.mark.parametrize("fridge_open", [True, False])
def test_close_the_fridge_if_it_is_open_ends_with_it_closed(session: Session,
                                                            fridge_open: bool) -> None:
    _fridge(session, fridge_open).say("close the fridge if it is open")
    assert session.run_until_idle()
    assert session.status == "SUCCESS"
    assert session.facts()["containers"]["fridge"] == "closed"
    (said,) = session.pop_events()
    assert said.text == ("Done." if fridge_open else "Nothing to do: the fridge is not open.")


def test_switching_off_the_oven_if_it_is_on_when_it_is_off_is_nothing_to_do(
        session: Session) -> None:
    session.say("if the oven is on, switch it off")
    assert session.run_until_idle()
    assert session.status == "SUCCESS"
    assert [r.text for r in session.pop_events()] == ["Nothing to do: the stove is off."]


@pytest.mark.parametrize("tv_on", [False, True])
def test_a_taught_conditional_step_is_skipped_and_the_skill_goes_on(
        tmp_path: Path, encoder: MiniLMEncoder, tv_on: bool) -> None:
    teaching = open_session("apartment", 0, tmp_path / "skills", encoder)
    teaching.say("get ready to watch tv")
    teaching.say("if the tv is off switch it on, then bring me the remote")
    teaching.say("done")
    teaching.say("yes")
    assert [p.stem for p in (tmp_path / "skills").glob("*.yaml")], teaching.last_replies
    later = open_session("apartment", 0, tmp_path / "skills", encoder)
    getattr(later.world, "state").devices["tv"] = tv_on  # noqa: B009
    later.say("get ready to watch tv")
    assert later.run_until_idle()
    facts = later.facts()
    assert later.status == "SUCCESS", later.pop_events()
    assert facts["objects"]["remote"] == "user" and facts["devices"]["tv"] == "on"
