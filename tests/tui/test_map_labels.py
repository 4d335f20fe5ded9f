"""The map's names: each room's name in the room, each piece of furniture's name (or
its short form, explained in the legend) inside it, and no two names overlapping or
running into each other, at every pane size the app gives the map."""

from __future__ import annotations

from itertools import combinations

import pytest

from diagbt_tui.tui.map_render import OUTSIDE, MapPainter, _rect, short_forms
from diagbt_tui.tui.world_map import legend
from diagbt_tui.world.world import World

#: the map pane (cells) of the app at 160x45, 120x36, 100x30 and 80x24, legend below it
APP_SIZES = [(64, 36), (48, 25), (40, 19), (30, 13)]
#: and odd ones: wide and flat, tall and thin, tiny, large
SIZES = [*APP_SIZES, (52, 35), (38, 26), (31, 20), (24, 14), (70, 20), (20, 40), (12, 8),
         (90, 50)]


@pytest.fixture(scope="module")
def view() -> object:
    return World.load("apartment").view()


def _text(painter: MapPainter) -> list[str]:
    return ["".join(s.text for s in painter.strip(r)) for r in range(painter.rows)]


@pytest.mark.parametrize("size", SIZES)
def test_no_two_names_on_the_map_overlap_or_touch(view: object, size: tuple[int, int]) -> None:
    painter = MapPainter(view, *size)
    boxes = painter.label_boxes
    assert boxes or size[0] < 20
    for a, b in combinations(boxes, 2):
        assert not a.clashes(b), (a, b)
        assert not (a.row == b.row and a.col <= b.end + 1 and b.col <= a.end + 1)
    rows = _text(painter)  # the floor plan (before update: no robot over the dock)
    for box in boxes:  # written whole, where the box says
        assert 0 <= box.col and box.end < painter.cols
        assert rows[box.row][box.col:box.end + 1] == box.text, (box, rows[box.row])


@pytest.mark.parametrize("size", SIZES)
def test_every_short_form_on_the_map_is_in_the_legend(view: object,
                                                      size: tuple[int, int]) -> None:
    painter = MapPainter(view, *size)
    labels = {fid: label for fid, label, _, _ in view.furniture}  # type: ignore[attr-defined]
    for box in painter.label_boxes:
        if box.kind == "furniture" and box.text != labels[box.of]:
            assert painter.short_forms[box.text] == labels[box.of]
    text = legend(0, painter.short_forms).plain
    for short, full in painter.short_forms.items():
        assert f"{short} {full}" in text


def test_the_rooms_are_named_inside_them_at_the_apps_map_size(view: object) -> None:
    painter = MapPainter(view, 52, 35)
    named = {b.of for b in painter.label_boxes if b.kind == "room"}
    assert named == {"kitchen", "living_room", "hallway", "bedroom", "bathroom"}
    for box in painter.label_boxes:
        if box.kind == "room":
            room = next(r for r in view.rooms if r[0] == box.of)  # type: ignore[attr-defined]
            x0, y0, x1, y1 = _rect(room[2])
            left, top = painter.px(x0, y1)
            right, bottom = painter.px(x1, y0)
            assert left <= box.col and box.end <= right
            assert top // 2 <= box.row <= bottom // 2


def test_short_forms_are_unique_and_say_initials_first() -> None:
    shorts = short_forms(["fridge", "k.table", "kettle", "c.table", "counter", "couch"])
    assert shorts["k.table"] == "kt" and shorts["c.table"] == "ct"
    assert shorts["fridge"] == "fr"
    assert len(set(shorts.values())) == len(shorts)


@pytest.mark.parametrize("size", APP_SIZES)
def test_you_are_drawn_as_a_word_beside_your_dot(view: object, size: tuple[int, int]) -> None:
    painter = MapPainter(view, *size)
    painter.update(view)
    assert any("you" in row for row in _text(painter))


@pytest.mark.parametrize("size", APP_SIZES)
def test_the_map_uses_the_panes_height_as_well_as_its_width(view: object,
                                                           size: tuple[int, int]) -> None:
    """The apartment is wider than tall: scaled by the width alone it filled half of a
    tall pane; stretched (at most MAX_STRETCH) it fills nine tenths of it or more."""
    painter = MapPainter(view, *size)
    plan = painter._static
    rows = [r for r, line in enumerate(plan) if any(p != OUTSIDE for p in line)]
    cols = {c for line in plan for c, p in enumerate(line) if p != OUTSIDE}
    assert len(cols) == painter.cols
    assert len(rows) >= 0.9 * 2 * painter.rows, (len(rows), 2 * painter.rows)
