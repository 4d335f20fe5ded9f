"""The box blocks the first drive: the app shows the robot's question with its three
answers as options, the input line says them, and clicking one answers it."""

from __future__ import annotations

import pytest

from diagbt_tui.tui.app import DiagbtApp
from diagbt_tui.tui.chat import OptionLine
from tests.tui.conftest import run_until_idle, say, settle

# drives the whole app through Pilot: run by `make test`, not `make check`
pytestmark = pytest.mark.slow


async def test_the_box_question_offers_yes_from_now_on_and_no_and_a_click_answers(
        app: DiagbtApp) -> None:
    async with app.run_test(size=(120, 36)) as pilot:
        await say(pilot, "go to the bedroom")  # the hallway box is in the way
        await run_until_idle(pilot)
        await settle(pilot)
        session = app.session
        assert session is not None and session.pending is not None
        last = list(app.query(".turn").results())[-1]
        assert str(last.query_one("Static").render()).endswith(
            "A box is in my way. Shall I go round it? (and from now on?)")
        options = list(last.query(OptionLine).results())
        assert [o.option_text for o in options] == ["yes", "yes, from now on", "no"]
        prompt = app.chat.prompt
        assert prompt.placeholder == "yes, from now on, or no"
        assert len(prompt.placeholder) <= prompt.content_size.width
        assert await pilot.click(options[1])
        await settle(pilot)
        assert session.pending is None and session.habits == ["avoid_obstacles"]
        assert prompt.placeholder == "What should I do?"
        await run_until_idle(pilot)
    assert session.status == "SUCCESS"
    assert session.facts()["robot_room"] == "bedroom"


async def test_no_to_the_box_question_is_news_not_a_failure_mark(app: DiagbtApp) -> None:
    async with app.run_test(size=(120, 36)) as pilot:
        await say(pilot, "go to the bedroom")
        await run_until_idle(pilot)
        await settle(pilot)
        await say(pilot, "no")
        turns = list(app.query(".turn.robot").results())
        assert not any(t.has_class("error") for t in turns)  # no ✘ anywhere
        last = turns[-1]
        assert last.has_class("info")
        assert str(last.render()) == "robot › OK, I'll stop here."
        assert app.session is not None and app.session.status == "FAILURE"
