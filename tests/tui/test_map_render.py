"""The map: half-block pixels from a world view; only rows that change are rebuilt."""

from __future__ import annotations

from diagbt_tui.tui.map_render import PALETTE, ROBOT, WALL, MapPainter

VIEW = {
    "bounds": (0.0, 0.0, 10.0, 10.0),
    "walls": [(0.0, 5.0, 10.0, 5.0)],
    "doors": [{"id": "d", "segment": ((4.0, 5.0), (6.0, 5.0)), "open": False}],
    "furniture": [{"id": "bed", "rect": (1.0, 1.0, 4.0, 3.0), "label": "bed"}],
    "objects": [{"id": "cup", "position": (8.0, 8.0)}],
    "robot": {"position": (2.0, 8.0), "heading": 0.0, "radius": 0.3},
    "path": [(2.0, 8.0), (8.0, 8.0)],
    "visible": ["cup"],
}


def _text(painter: MapPainter) -> list[str]:
    return ["".join(s.text for s in painter.strip(r)) for r in range(painter.rows)]


def test_two_pixels_per_cell_and_the_wall_and_labels_show() -> None:
    painter = MapPainter(VIEW, 20, 10)
    painter.update(VIEW)
    rows = _text(painter)
    assert all(len(row) == 20 for row in rows)
    assert any("bed" in row for row in rows)
    assert any("→" in row for row in rows)  # the robot, heading east
    styles = {str(s.style.color) for r in range(10) for s in painter.strip(r) if s.style}
    assert any(PALETTE[WALL].lstrip("#") in st for st in styles)


def test_moving_the_robot_rebuilds_only_the_rows_it_touches() -> None:
    painter = MapPainter(VIEW, 20, 10)
    first = painter.update(VIEW)
    assert len(first) > 0
    assert painter.update(VIEW) == []
    moved = {**VIEW, "robot": {**VIEW["robot"], "position": (2.0, 7.0)}, "path": []}
    changed = painter.update(moved)
    assert 0 < len(changed) <= 3
    robot_colour = PALETTE[ROBOT].lstrip("#")
    assert any(robot_colour in str(s.style) for r in changed for s in painter.strip(r))


def test_an_open_door_looks_different_from_a_closed_one() -> None:
    painter = MapPainter(VIEW, 20, 10)
    painter.update(VIEW)
    closed = _styles_row(painter, 10)
    opened = {**VIEW, "doors": [{**VIEW["doors"][0], "open": True}]}
    assert painter.update(opened)
    assert _styles_row(painter, 10) != closed


def _styles_row(painter: MapPainter, pixel_row: int) -> list[str]:
    return [str(s.style) for s in painter.strip(pixel_row // 2)]
