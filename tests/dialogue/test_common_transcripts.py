"""The common transcripts (tests/transcripts/common/) replay green on every shipped world:
they name things by what they are (the dock, the fridge, the tv), never by id."""

from __future__ import annotations

from pathlib import Path

import pytest

from diagbt_tui.cli import main
from diagbt_tui.paths import worlds_dir

COMMON = sorted((Path(__file__).resolve().parents[1] / "transcripts" / "common").glob("*.yaml"))
WORLDS = sorted(p.stem for p in worlds_dir().glob("*.yaml"))


def test_there_are_two_shipped_worlds_and_common_transcripts() -> None:
    assert {"apartment", "office"} <= set(WORLDS)
    assert len(COMMON) >= 4


@pytest.mark.parametrize("world", WORLDS)
@pytest.mark.parametrize("path", COMMON, ids=lambda p: p.stem)
def test_the_common_transcript_replays_green_in_the_world(
        path: Path, world: str, capsys: pytest.CaptureFixture[str]) -> None:
    code = main(["replay", str(path), "--check", "--world", world])
    out = capsys.readouterr().out
    assert code == 0, out
    assert "all expectations hold" in out
