"""The status bar at every width: the quit key is the last thing to go, the bar never
runs past the terminal's edge, and facts go whole before the clock is cut."""

from __future__ import annotations

import pytest

from diagbt_tui.tui.status_bar import StatusInfo, render_status

STATES = [
    StatusInfo(),
    StatusInfo(sim_seconds=3725.4, battery=87.0, holding="blue mug", skills=36, model="ready"),
    StatusInfo(sim_seconds=12.0, paused=True, holding="remote control", model="loading",
               thinking=True),
    StatusInfo(model="failed: the model file is missing", thinking=True),
]


@pytest.mark.parametrize("info", STATES)
def test_the_quit_key_shows_whole_at_every_width_and_the_bar_fits(info: StatusInfo) -> None:
    for width in range(8, 171):
        text = render_status(info, width).plain
        assert len(text) <= width, (width, text)
        assert "^q quit" in text, (width, text)
        if width >= 40:
            assert "F1 help" in text and " sim " in text, (width, text)


@pytest.mark.parametrize("width", [60, 70])
def test_a_narrow_bar_keeps_the_keys_and_whole_facts(width: int) -> None:
    info = STATES[2]
    text = render_status(info, width).plain
    assert text.endswith("F1 help  ^q quit"), text
    assert "sim 00:12.0 paused" in text and "…" not in text.replace("thinking…", ""), text
