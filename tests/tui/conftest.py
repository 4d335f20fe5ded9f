"""Shared fixtures for the app tests: the real encoder loaded once, a fresh skill
folder per test, and helpers that drive the manual clock."""

from __future__ import annotations

from pathlib import Path
from typing import Any

import pytest

from diagbt_tui.tui.app import DiagbtApp, make_app

SIZE = (160, 45)


@pytest.fixture(scope="session", autouse=True)
def warm_encoder() -> Any:
    """Load all-MiniLM once: each app's loading worker then finishes at once."""
    from diagbt_tui.language.encoder import shared_encoder

    encoder = shared_encoder()
    encoder.load()
    return encoder


@pytest.fixture
def app(tmp_path: Path) -> DiagbtApp:
    return make_app(skills_dir=tmp_path / "skills", transcript_path=tmp_path / "t.yaml")


def playing_app(tmp_path: Path, turns: str) -> DiagbtApp:
    """An app on the real clock at 16x that plays, visibly, a transcript in the apartment
    with the shipped skills; `turns` is its `turns:` list, e.g. "  - user: go home\n"."""
    from diagbt_tui.dialogue.transcript import parse_transcript
    from diagbt_tui.tui.replay import TranscriptPlayer

    transcript = parse_transcript(
        "diagbt_transcript: 1\nworld: apartment\nseed: 0\nskills: shipped\nturns:\n" + turns)
    app = DiagbtApp(skills_dir=tmp_path / "skills")
    app.clock.set_speed(16)
    app.player = TranscriptPlayer(transcript)
    return app


async def play_out(pilot: Any, polls: int) -> None:
    """Wait, polling every 0.05 s at most `polls` times, until the app's player has typed
    every turn and the app has nothing left to do."""
    app = pilot.app
    for _ in range(polls):
        if app.player.done and not app.busy:
            break
        await pilot.pause(0.05)


async def settle(pilot: Any) -> None:
    """Wait until every worker (model load, parsing) is done and its messages shown."""
    await pilot.app.workers.wait_for_complete()
    await pilot.pause()
    await pilot.app.workers.wait_for_complete()
    await pilot.pause()


async def say(pilot: Any, text: str) -> None:
    """Type `text` into the prompt and press enter, as a person would."""
    await settle(pilot)
    await pilot.press(*text)
    await pilot.press("enter")
    await settle(pilot)


async def run_until_idle(pilot: Any, limit: float = 300.0, step: float = 0.5) -> float:
    """Advance the manual clock until the session is idle; the sim seconds it took."""
    from diagbt_tui.tui import session_port as port

    app = pilot.app
    waited = 0.0
    while waited < limit:
        app.advance(step)
        waited += step
        if port.is_idle(app.session):
            break
    await pilot.pause()
    return waited


def screen_text(app: Any) -> list[str]:
    """The screen as a person reads it: one string per row, colours dropped (what a
    user without colour, or a screen reader, gets)."""
    return [strip.text for strip in app.screen._compositor.render_strips()]


def region_text(app: Any, widget: Any) -> str:
    """What `widget` shows on the screen, its rows joined by spaces."""
    region = widget.region
    rows = screen_text(app)[region.y:region.bottom]
    return " ".join(row[region.x:region.right].strip() for row in rows)


@pytest.fixture(autouse=True)
def user_data_home(tmp_path: Path, monkeypatch: pytest.MonkeyPatch) -> Path:
    """The user's data folder (history, saved transcripts) in the test's own folder."""
    home = tmp_path / "xdg-data"
    monkeypatch.setenv("XDG_DATA_HOME", str(home))
    monkeypatch.delenv("DIAGBT_DATA", raising=False)
    return home / "diagbt"
