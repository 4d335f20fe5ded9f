"""What the app looks like (pytest-textual-snapshot): manual clock, no blinking
cursor, so each screen is the same on every run. Update with `--snapshot-update`
only after looking at the report."""

from __future__ import annotations

from pathlib import Path
from typing import Any

import pytest

from diagbt_tui.tui.app import make_app
from tests.tui.conftest import SIZE, run_until_idle, say, settle

# each test renders the whole app to an SVG snapshot: run by `make test`, not `make check`
pytestmark = pytest.mark.slow


def _app(tmp_path: Path) -> Any:
    return make_app(skills_dir=tmp_path / "skills", transcript_path=tmp_path / "t.yaml")


def test_the_first_screen(snap_compare: Any, tmp_path: Path) -> None:
    """Three panes, the model ready, the prompt focused and empty."""

    async def ready(pilot: Any) -> None:
        await settle(pilot)

    assert snap_compare(_app(tmp_path), terminal_size=SIZE, run_before=ready)


def test_a_running_task(snap_compare: Any, tmp_path: Path) -> None:
    """Mid-way to the kitchen: go_to running with its feedback, the path on the map."""

    async def running(pilot: Any) -> None:
        await say(pilot, "go to the kitchen and open the fridge")
        pilot.app.advance(4.0)
        await pilot.pause()

    assert snap_compare(_app(tmp_path), terminal_size=SIZE, run_before=running)


def test_a_teaching_question(snap_compare: Any, tmp_path: Path) -> None:
    """The robot does not know how to find things, so it asks for the steps."""

    async def teaching(pilot: Any) -> None:
        await say(pilot, "find my phone")
        await say(pilot, "go to each room and look for it")
        await say(pilot, "done")

    assert snap_compare(_app(tmp_path), terminal_size=SIZE, run_before=teaching)


def test_an_error_message(snap_compare: Any, tmp_path: Path) -> None:
    """A task that fails says why, in red, and the failed node is marked."""

    async def failing(pilot: Any) -> None:
        await say(pilot, "look for the phone")  # not in sight from the dock: it fails
        await run_until_idle(pilot, limit=120.0)
        await settle(pilot)

    assert snap_compare(_app(tmp_path), terminal_size=SIZE, run_before=failing)


def test_the_help_screen(snap_compare: Any, tmp_path: Path) -> None:
    """F1 opens the keys, commands and examples over the app."""

    async def helped(pilot: Any) -> None:
        await settle(pilot)
        await pilot.press("f1")
        await pilot.pause()

    assert snap_compare(_app(tmp_path), terminal_size=SIZE, run_before=helped)


def test_a_question_at_80x24(snap_compare: Any, tmp_path: Path) -> None:
    """The smallest usual terminal: three panes, the question marked `?` with both its
    options in sight, the legend whole, the hint and the F1 key shown."""

    async def asked(pilot: Any) -> None:
        await say(pilot, "pick up the mug")

    assert snap_compare(_app(tmp_path), terminal_size=(80, 24), run_before=asked)


def test_the_map_names_its_rooms_at_160x45(snap_compare: Any, tmp_path: Path) -> None:
    """Room names in the rooms, furniture names or short forms, the legend below."""

    async def ready(pilot: Any) -> None:
        await settle(pilot)

    assert snap_compare(_app(tmp_path), terminal_size=(160, 45), run_before=ready)


def test_the_map_names_its_rooms_at_100x30(snap_compare: Any, tmp_path: Path) -> None:
    """The same at 100x30: more short forms, no name cut or run into another."""

    async def ready(pilot: Any) -> None:
        await settle(pilot)

    assert snap_compare(_app(tmp_path), terminal_size=(100, 30), run_before=ready)
