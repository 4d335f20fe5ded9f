"""What a user of a chat TUI expects of the app (issue: "the app as people expect it"),
driven with Pilot on the real session, world and encoder."""

from __future__ import annotations

from pathlib import Path

import pytest

from diagbt_tui.tui.app import DiagbtApp, make_app
from diagbt_tui.tui.chat import WELCOME, ChatPane
from diagbt_tui.tui.tree_pane import WHY_HINT, TreePane
from tests.tui.conftest import SIZE, play_out, playing_app, run_until_idle, say, settle

# drives the whole app through Pilot: run by `make test`, not `make check`
pytestmark = pytest.mark.slow


def _turns(app: DiagbtApp) -> list[str]:
    return [str(w.render()) for w in app.query(".turn").results()]


def _why(app: DiagbtApp) -> str:
    return str(app.query_one(TreePane).query_one("#why").render())


@pytest.fixture
def data_home(tmp_path: Path, monkeypatch: pytest.MonkeyPatch) -> Path:
    """The user's data folder (platformdirs reads XDG_DATA_HOME) in a temporary place."""
    home = tmp_path / "data-home"
    monkeypatch.setenv("XDG_DATA_HOME", str(home))
    return home / "diagbt"


async def test_the_why_box_is_cleared_by_a_new_plan_and_by_reset(app: DiagbtApp) -> None:
    async with app.run_test(size=SIZE) as pilot:
        await say(pilot, "go to the kitchen")
        pane = app.query_one(TreePane)
        app.on_node_chosen(type("Chosen", (), {"node_id": "0.0"})())  # as a click does
        assert "go_to(kitchen)" in _why(app)
        await run_until_idle(pilot)
        await say(pilot, "go to the bedroom")
        assert _why(app) == WHY_HINT
        app.on_node_chosen(type("Chosen", (), {"node_id": "0.0"})())
        assert "go_to(" in _why(app)
        await say(pilot, "/reset")
        await settle(pilot)
        assert _why(app) == WHY_HINT
        assert pane is app.query_one(TreePane)


async def test_a_replayed_task_says_done_before_the_next_turn_not_after_it(
        tmp_path: Path) -> None:
    app = playing_app(tmp_path, "  - user: go to the kitchen\n  - wait: idle\n"
                                "  - user: go to the bedroom\n  - wait: idle\n")
    async with app.run_test(size=SIZE) as pilot:
        await play_out(pilot, 600)
        for _ in range(10):  # a few more tree ticks: a late "Done." would come now
            await pilot.pause(0.1)
        turns = [t for t in _turns(app) if "›" in t or "transcript is over" in t]
    shape = ["you" if t.startswith("you ›") else "Done." if t.endswith("› Done.")
             else "over" if "transcript is over" in t else "robot" for t in turns[-7:]]
    assert shape == ["you", "robot", "Done.", "you", "robot", "Done.", "over"], turns


async def test_a_message_typed_before_the_model_is_ready_comes_after_the_welcome(
        app: DiagbtApp, warm_encoder: object) -> None:
    lock = warm_encoder._lock  # type: ignore[attr-defined]  # keeps the worker loading
    lock.acquire()
    try:
        async with app.run_test(size=SIZE) as pilot:
            await pilot.pause()
            await pilot.press(*"go to the kitchen", "enter")
            await pilot.pause()
            lock.release()
            await settle(pilot)
            turns = _turns(app)
    finally:
        if lock.locked():
            lock.release()
    welcome = next(i for i, t in enumerate(turns) if t.startswith(WELCOME[:20]))
    typed = next(i for i, t in enumerate(turns) if "you › go to the kitchen" in t)
    assert welcome < typed, turns


async def test_save_without_a_path_goes_to_the_user_data_folder_and_says_where(
        tmp_path: Path, data_home: Path, monkeypatch: pytest.MonkeyPatch) -> None:
    monkeypatch.chdir(tmp_path)
    app = make_app(skills_dir=tmp_path / "skills")
    async with app.run_test(size=SIZE) as pilot:
        await say(pilot, "go to the kitchen")
        await pilot.press("ctrl+s")
        await pilot.pause()
        text = "\n".join(_turns(app))
    saved = sorted((data_home / "transcripts").glob("diagbt-transcript-*.yaml"))
    assert len(saved) == 1, text
    assert f"transcript saved to {saved[0]}" in text
    assert not list(tmp_path.glob("diagbt-*"))  # nothing in the current folder


async def test_export_without_a_path_goes_to_the_user_data_folder(
        tmp_path: Path, data_home: Path, monkeypatch: pytest.MonkeyPatch) -> None:
    from diagbt_tui.tui import session_port as port

    monkeypatch.chdir(tmp_path)
    assert port.default_export_path().parent == data_home / "exports"


async def test_saving_into_a_missing_folder_is_refused_and_creates_nothing(
        app: DiagbtApp, tmp_path: Path) -> None:
    missing = tmp_path / "no" / "such" / "dir"
    async with app.run_test(size=SIZE) as pilot:
        await say(pilot, "go to the kitchen")
        await say(pilot, f"/save {missing / 'x.yaml'}")
        text = "\n".join(_turns(app))
    assert f"there is no folder {missing}" in text, text
    assert not (tmp_path / "no").exists()
    assert app.unsaved


async def test_up_and_down_recall_earlier_messages_kept_across_runs(
        tmp_path: Path, data_home: Path) -> None:
    first = make_app(skills_dir=tmp_path / "skills")
    async with first.run_test(size=SIZE) as pilot:
        await say(pilot, "go to the kitchen")
        await say(pilot, "stop")
    second = make_app(skills_dir=tmp_path / "skills")
    async with second.run_test(size=SIZE) as pilot:
        await settle(pilot)
        prompt = second.query_one(ChatPane).prompt
        await pilot.press(*"half typed")
        await pilot.press("up")
        assert prompt.value == "stop"
        await pilot.press("up")
        assert prompt.value == "go to the kitchen"
        await pilot.press("up")
        assert prompt.value == "go to the kitchen"  # the oldest stays
        await pilot.press("down")
        assert prompt.value == "stop"
        await pilot.press("down")
        assert prompt.value == "half typed"  # back to what was being typed
    assert (data_home / "history.txt").read_text(encoding="utf-8").splitlines()[-2:] == [
        "go to the kitchen", "stop"]


async def test_the_status_bar_keeps_the_quit_key_at_70_columns(app: DiagbtApp) -> None:
    async with app.run_test(size=(70, 24)) as pilot:
        await settle(pilot)
        bar = str(app.status_bar.render())
    assert "^q quit" in bar and "F1 help" in bar, bar


async def test_the_input_line_says_what_is_expected_during_a_lesson_and_a_question(
        app: DiagbtApp) -> None:
    async with app.run_test(size=(120, 36)) as pilot:
        prompt = app.query_one(ChatPane).prompt
        await say(pilot, "tidy up the kitchen")  # unknown: the robot asks to be taught
        lesson = prompt.placeholder
        await say(pilot, "go to the kitchen")
        still = prompt.placeholder
        await say(pilot, "done")
        after = prompt.placeholder
        await say(pilot, "yes")  # "To tidy up the kitchen, I'll: ... Is that right?"
        learned = prompt.placeholder
        await say(pilot, "pick up the mug")  # which of the mugs?
        which = prompt.placeholder
    assert lesson == still == "the next step, or done", (lesson, still)
    assert after == "yes or no", after
    assert learned == "What should I do?", learned
    assert which == "a number, or the name", which
    assert max(len(lesson), len(which)) <= 23  # fits the prompt at 120 columns



async def test_a_y_typed_before_the_quit_question_shows_still_quits(app: DiagbtApp) -> None:
    """ctrl+q and y queued together, as a quick typist on a busy machine sends them:
    the y answers the question even though the app had not drawn it yet."""
    from textual import events

    async with app.run_test(size=SIZE) as pilot:
        await say(pilot, "go to the kitchen")
        assert app.unsaved  # so ctrl+q asks
        app.post_message(events.Key("ctrl+q", None))
        app.post_message(events.Key("y", "y"))
        for _ in range(40):
            if app.return_value is not None:
                break
            await pilot.pause(0.05)
        typed = app.chat.prompt.value
    assert app.return_value == 0, typed
    assert typed == ""  # the y answers the question, it is not typed into the input line
