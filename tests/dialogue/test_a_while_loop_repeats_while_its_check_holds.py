""""while C, X" repeats X while C holds and ends with SUCCESS when it stops holding; a
failure of X ends it with FAILURE (and says why); "while C, wait" waits until C stops
holding, and is nothing to do when C does not hold at the start."""

from __future__ import annotations

from diagbt_tui.dialogue.reply import ReplyKind
from diagbt_tui.dialogue.session import Session


def _set(session: Session, fridge_open: bool | None = None, tv_on: bool | None = None) -> None:
    state = getattr(session.world, "state")  # noqa: B009
    if fridge_open is not None:
        state.containers["fridge"] = fridge_open
    if tv_on is not None:
        state.devices["tv"] = tv_on


def _hellos(session: Session) -> int:
    return getattr(session.world, "spoken")().count("hello")  # noqa: B009


def test_saying_hello_while_the_fridge_is_open_repeats_until_it_is_closed(
        session: Session) -> None:
    _set(session, fridge_open=True)
    session.say("while the fridge is open say hello")
    session.step(9.0)
    assert session.status == "RUNNING"
    assert _hellos(session) >= 3  # again and again, a pause between
    _set(session, fridge_open=False)
    assert session.run_until_idle(max_sim_seconds=5.0)
    assert session.status == "SUCCESS"
    assert [r.text for r in session.pop_events()] == ["Done."]
    said = _hellos(session)
    session.step(5.0)
    assert _hellos(session) == said  # the loop is over


def test_a_while_loop_whose_step_fails_ends_with_failure_and_says_so(
        session: Session) -> None:
    _set(session, fridge_open=True)
    session.say("while the fridge is open, look for the keys")  # not in the hallway
    assert session.run_until_idle(max_sim_seconds=60.0)
    assert session.status == "FAILURE"
    (said,) = session.pop_events()
    assert said.kind is ReplyKind.ERROR
    assert said.text == "I couldn't finish: I looked around the hallway but can't see the keys."


def test_waiting_while_the_tv_is_off_with_the_tv_on_is_done_at_once(session: Session) -> None:
    _set(session, tv_on=True)
    (plan,) = session.say("while the tv is off, wait")
    assert plan.text == "I'll wait while the tv is off."
    assert session.run_until_idle(max_sim_seconds=0.2)
    assert session.status == "SUCCESS"
    assert [r.text for r in session.pop_events()] == ["Nothing to do: the tv is on."]


def test_waiting_while_the_tv_is_off_ends_when_it_is_switched_on(session: Session) -> None:
    _set(session, tv_on=False)
    session.say("while the tv is off, wait")
    session.step(20.0)
    assert session.status == "RUNNING"
    _set(session, tv_on=True)
    assert session.run_until_idle(max_sim_seconds=1.0)
    assert session.status == "SUCCESS"
    assert [r.text for r in session.pop_events()] == ["Done."]
