"""`diagbt world check`: every doorway side, furniture front and room centre reachable,
else one error naming what blocks it, at its line."""

from __future__ import annotations

from pathlib import Path

import pytest

from diagbt_tui.cli import main
from diagbt_tui.paths import worlds_dir
from diagbt_tui.world.check import check_world, plan_text

APARTMENT = (worlds_dir() / "apartment.yaml").read_text()


def _world(tmp_path: Path, text: str) -> Path:
    path = tmp_path / "flat.yaml"
    path.write_text(text)
    return path


def _line_of(path: Path, text: str) -> int:
    return next(i for i, line in enumerate(path.read_text().splitlines(), 1) if text in line)


def _with_furniture(entry: str) -> str:
    return APARTMENT.replace("furniture:\n  # kitchen\n", f"furniture:\n{entry}  # kitchen\n")


@pytest.mark.parametrize("name", sorted(p.stem for p in worlds_dir().glob("*.yaml")))
def test_every_shipped_world_passes_the_check(name: str) -> None:
    result = check_world(name)
    assert result.ok, result.error
    assert len(result.places) > 10


def test_furniture_in_front_of_a_doorway_is_named_with_its_line(tmp_path: Path) -> None:
    path = _world(tmp_path, _with_furniture(
        "  - id: oven\n    name: oven\n    room: kitchen\n    rect: [1.8, 6.6, 3.2, 7.3]\n"))
    result = check_world(path)
    assert result.error is not None
    assert result.error.message == "the oven blocks the kitchen side of kitchen_door"
    assert result.error.line == _line_of(path, "- id: oven")
    assert str(result.error).startswith(f"{path}:{result.error.line}: ")


def test_furniture_in_front_of_furniture_is_named_with_its_line(tmp_path: Path) -> None:
    path = _world(tmp_path, _with_furniture(
        "  - id: laundry_basket\n    name: laundry basket\n    room: kitchen\n"
        "    rect: [0.1, 8.3, 0.9, 9.0]\n    front: east\n"))
    result = check_world(path)
    assert result.error is not None
    assert result.error.message == "the laundry basket blocks the front of fridge"
    assert result.error.line == _line_of(path, "- id: laundry_basket")


def test_a_room_no_doorway_leads_to_is_named_with_its_line(tmp_path: Path) -> None:
    text = APARTMENT.replace("size: [14, 10]", "size: [16, 10]").replace(
        "rooms:\n", "rooms:\n  - id: pantry\n    name: pantry\n    rect: [14, 0, 16, 4]\n", 1
    ).replace("walls:\n", "walls:\n  - [14, 0, 16, 0]\n  - [16, 0, 16, 4]\n  - [14, 4, 16, 4]\n")
    path = _world(tmp_path, text)
    result = check_world(path)
    assert result.error is not None
    assert result.error.message == ("no way leads to the centre of room pantry from the "
                                    "robot's start: walls close it off")
    assert result.error.line == _line_of(path, "- id: pantry")
    assert "!" in plan_text(result)


def test_the_command_prints_the_plan_and_the_error(tmp_path: Path,
                                                   capsys: pytest.CaptureFixture[str]) -> None:
    path = _world(tmp_path, _with_furniture(
        "  - id: oven\n    name: oven\n    room: kitchen\n    rect: [1.8, 6.6, 3.2, 7.3]\n"))
    assert main(["world", "check", str(path)]) == 1
    out = capsys.readouterr().out
    assert f"{path}:{_line_of(path, '- id: oven')}: the oven blocks the kitchen side" in out
    assert "o oven" in out and "R the robot's start" in out


def test_the_command_says_ok_for_a_good_world(capsys: pytest.CaptureFixture[str]) -> None:
    assert main(["world", "check", "apartment"]) == 0
    assert "ok: 34 places reachable" in capsys.readouterr().out


def test_a_malformed_world_is_one_line_with_its_line(tmp_path: Path,
                                                     capsys: pytest.CaptureFixture[str]) -> None:
    path = _world(tmp_path, APARTMENT.replace("front: south\n    open: false", "front: up\n"
                                              "    open: false", 1))
    assert main(["world", "check", str(path)]) == 2
    assert f"{path}:" in capsys.readouterr().err
