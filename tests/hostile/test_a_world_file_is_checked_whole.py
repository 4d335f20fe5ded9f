"""World files: unknown top-level keys, zero-length walls, deep nesting, aliases."""

from __future__ import annotations

from pathlib import Path

import pytest

from diagbt_tui import paths
from diagbt_tui.errors import FileFormatError
from diagbt_tui.world.layout import load_layout

APARTMENT = (paths.worlds_dir() / "apartment.yaml").read_text(encoding="utf-8")


def _world(tmp_path: Path, text: str) -> Path:
    path = tmp_path / "w.yaml"
    path.write_text(text, encoding="utf-8")
    return path


def _line_of(text: str, needle: str) -> int:
    return text[: text.index(needle)].count("\n") + 1


def test_an_unknown_top_level_key_is_refused_at_its_line(tmp_path: Path) -> None:
    text = APARTMENT + "furnitures: []\n"
    with pytest.raises(FileFormatError, match="a world file has no field 'furnitures'") as err:
        load_layout(_world(tmp_path, text))
    assert err.value.line == _line_of(text, "furnitures:")


def test_a_wall_of_zero_length_is_refused_at_its_line(tmp_path: Path) -> None:
    text = APARTMENT.replace("walls:\n", "walls:\n  - [3, 3, 3, 3]\n", 1)
    with pytest.raises(FileFormatError, match=r"walls\[0\] has zero length") as err:
        load_layout(_world(tmp_path, text))
    assert err.value.line == _line_of(text, "[3, 3, 3, 3]")


@pytest.mark.parametrize("extra", ["name: " + "[" * 20_000 + "]" * 20_000 + "\n",
                                   "name: &n apartment\nalias: *n\n"], ids=["deep", "alias"])
def test_deep_nesting_and_aliases_under_any_key_are_one_line(tmp_path: Path,
                                                            extra: str) -> None:
    text = "\n".join(line for line in APARTMENT.splitlines() if not line.startswith("name:"))
    with pytest.raises(FileFormatError) as err:
        load_layout(_world(tmp_path, text + "\n" + extra))
    assert "nest" in err.value.message or "aliases are not allowed" in err.value.message
