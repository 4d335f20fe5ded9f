"""A world whose furniture cuts a place off loads, and the robot says so as the session
starts: "the laundry basket blocks the bathroom side of bathroom_door", with the file."""

from __future__ import annotations

from pathlib import Path

from diagbt_tui.commands.replay import open_session
from diagbt_tui.paths import worlds_dir

BASKET = ("  - id: laundry_basket\n    name: laundry basket\n    room: bathroom\n"
          "    rect: [11.0, 2.9, 12.0, 3.8]\n")


def test_a_blocked_doorway_is_said_when_the_session_starts(tmp_path: Path, encoder) -> None:  # type: ignore[no-untyped-def]
    world = tmp_path / "flat.yaml"
    world.write_text((worlds_dir() / "apartment.yaml").read_text().replace(
        "furniture:\n  # kitchen\n", f"furniture:\n{BASKET}  # kitchen\n"))
    session = open_session(str(world), 0, tmp_path / "skills", encoder)
    said = " ".join(r.text for r in session.startup if r.kind == "error")
    assert "the laundry basket blocks the bathroom side of bathroom_door" in said
    assert f"{world}:" in said


def test_a_good_world_starts_without_a_word(tmp_path: Path, encoder) -> None:  # type: ignore[no-untyped-def]
    assert open_session("office", 0, tmp_path / "skills", encoder).startup == []
