""""what time is it?" is answered from the simulation's clock, never done as a task."""

from __future__ import annotations

from diagbt_tui.dialogue.session import Session


def test_what_time_is_it_says_the_simulation_clock(session: Session) -> None:
    """"What's the time?" after 75 s says "I only have the simulation's clock: 01:15
    since it started." and leaves the plan as it is."""
    session.say("go to the kitchen")
    assert session.run_until_idle()
    tree = session.tree
    t = int(session.sim_time)
    assert t >= 1
    (reply,) = session.say("What's the time?")
    assert (reply.kind, reply.text) == (
        "info", f"I only have the simulation's clock: {t // 60:02d}:{t % 60:02d} since it started.")
    assert session.tree is tree
