"""Draw a world view as half-block text: two square pixels per terminal cell.

Pure drawing (no Textual): `MapPainter` turns the world's plain `view()` snapshot into
one `Strip` per terminal row. The static floor plan (floor, walls, furniture, labels)
is painted once per size and its rows cached; each frame paints only the moving parts
(doors, objects, obstacles, robot, path, sight) and rebuilds only the rows they touch.
"""

from __future__ import annotations

import math
from collections.abc import Iterable, Iterator, Mapping
from dataclasses import dataclass, field
from typing import Any

from rich.segment import Segment
from rich.style import Style
from textual.strip import Strip

#: Palette index -> colour. Pixels hold indexes so rows compare and hash cheaply.
PALETTE = (
    "#101418",  # 0 outside
    "#2b2f36",  # 1 floor
    "#c8ccd4",  # 2 wall
    "#6b4f3a",  # 3 furniture
    "#3d5a80",  # 4 container
    "#2e7d32",  # 5 door open
    "#c62828",  # 6 door closed
    "#e0b040",  # 7 object (known)
    "#ffee58",  # 8 object in sight
    "#8d6e63",  # 9 obstacle
    "#26c6da",  # 10 path
    "#ff8f00",  # 11 robot
    "#37474f",  # 12 sight (floor the robot sees)
    "#7e57c2",  # 13 user
)
OUTSIDE, FLOOR, WALL, FURNITURE, CONTAINER = 0, 1, 2, 3, 4
DOOR_OPEN, DOOR_CLOSED, OBJECT, OBJECT_SEEN, OBSTACLE, PATH, ROBOT, SIGHT, USER = range(5, 14)
LABEL_FG = "#f0f0f0"
ROOM_FG = "#8a93a3"  # a room's name, on its floor
#: At most this much taller than wide a world metre is drawn, to fill a tall pane.
MAX_STRETCH = 1.5
LABEL_ON = "#ffd54f"  # a device that is switched on
ARROWS = "→↗↑↖←↙↓↘"


def _get(obj: Any, key: str, default: Any = None) -> Any:
    """A field of a view part, whether the world hands dicts or objects."""
    if isinstance(obj, Mapping):
        return obj.get(key, default)
    return getattr(obj, key, default)


def _rect(rect: Any) -> tuple[float, float, float, float] | None:
    """[x0, y0, x1, y1] from a sequence or an object with x0..y1."""
    if rect is None:
        return None
    if hasattr(rect, "x0"):
        return (rect.x0, rect.y0, rect.x1, rect.y1)
    x0, y0, x1, y1 = rect
    return (float(x0), float(y0), float(x1), float(y1))


def _segment(seg: Any) -> tuple[tuple[float, float], tuple[float, float]] | None:
    """((xa, ya), (xb, yb)) from that form or a flat [xa, ya, xb, yb]."""
    if seg is None:
        return None
    if hasattr(seg, "x0"):
        return ((seg.x0, seg.y0), (seg.x1, seg.y1))
    values = list(seg)
    if len(values) == 4:
        return ((values[0], values[1]), (values[2], values[3]))
    (xa, ya), (xb, yb) = values
    return ((xa, ya), (xb, yb))


def plain_view(view: Any) -> dict[str, Any]:
    """The world's `WorldView` (tuples) as the dict this painter reads.

    Objects inside a closed container or held by the robot are left out (the robot
    shows what it holds in the status bar); obstacles stay polygons.
    """
    if isinstance(view, Mapping):
        return dict(view)
    closed = {fid for fid, _, _, state in view.furniture if state == "closed"}
    width, height = view.bounds[-2], view.bounds[-1]
    robot = view.robot
    return {
        "bounds": (0.0, 0.0, float(width), float(height)),
        "rooms": [{"id": rid, "name": name, "rect": rect} for rid, name, rect in view.rooms],
        "walls": list(view.walls),
        "doors": [{"id": did, "segment": seg, "open": is_open}
                  for did, seg, is_open in view.doors],
        "furniture": [{"id": fid, "rect": rect, "label": label,
                       "container": state in ("open", "closed"), "state": state}
                      for fid, label, rect, state in view.furniture],
        "objects": [{"id": oid, "position": pos, "held": where == "robot",
                     "hidden": where in closed or where == "user"}
                    for oid, _, pos, where in view.objects],
        "obstacles": [{"id": oid, "polygon": poly} for oid, poly in view.obstacles],
        "user": {"position": view.user},
        "robot": {"position": (robot.x, robot.y), "heading": robot.heading,
                  "radius": robot.radius},
        "path": list(view.path),
        "visible": set(view.visible),
    }


def static_key(view: Mapping[str, Any]) -> tuple[Any, ...]:
    """What the cached floor plan depends on besides size (devices on, containers open)."""
    return tuple(_get(f, "state", "") for f in view.get("furniture", ()) or ())


@dataclass(frozen=True)
class LabelBox:
    """Where one name is written: cells `col` to `col + len(text) - 1` of cell `row`.

    `of` is the furniture or room id; `short` marks a short form the legend explains."""

    row: int
    col: int
    text: str
    of: str
    kind: str  # "furniture" | "room"
    short: bool = False

    @property
    def end(self) -> int:
        """The last column the text covers."""
        return self.col + len(self.text) - 1

    def clashes(self, other: LabelBox) -> bool:
        """On one row, overlapping or touching (no blank cell between them, so
        "fridge" and "stove" would read as one word)."""
        return self.row == other.row and self.col <= other.end + 1 and other.col <= self.end + 1


def short_forms(labels: Iterable[str]) -> dict[str, str]:
    """A short form for each label, unique among them: the initials of a name of
    several words ("k.table" -> "kt"), else its first two letters, else the first
    letter and a later one: {"fridge": "fr", "k.table": "kt", "kettle": "ke"}."""
    out: dict[str, str] = {}
    taken: set[str] = set()
    for label in labels:
        if label in out:
            continue
        words = [w for w in "".join(c if c.isalnum() else " " for c in label).split() if w]
        letters = "".join(words) or label
        tries = ["".join(w[0] for w in words)] if len(words) > 1 else []
        tries += [letters[0] + c for c in letters[1:]] + [letters[:3], letters]
        short = next((t for t in tries if len(t) >= 2 and t not in taken), letters)
        out[label] = short
        taken.add(short)
    return out


@dataclass
class Cell:
    """What a cell shows over its two pixels: a glyph with its own colours."""

    char: str
    fg: str
    bg: str


@dataclass
class Frame:
    """The moving parts of one frame: pixel overrides and glyphs, by cell row."""

    pixels: dict[int, dict[int, int]] = field(default_factory=dict)  # pixel row -> col -> idx
    glyphs: dict[int, dict[int, Cell]] = field(default_factory=dict)  # cell row -> col -> glyph

    def row_key(self, row: int) -> tuple[Any, ...]:
        """Everything that decides cell row `row` beyond the static plan."""
        top = self.pixels.get(2 * row, {})
        bottom = self.pixels.get(2 * row + 1, {})
        glyphs = self.glyphs.get(row, {})
        return (
            tuple(sorted(top.items())),
            tuple(sorted(bottom.items())),
            tuple(sorted((c, g.char, g.fg, g.bg) for c, g in glyphs.items())),
        )


class MapPainter:
    """Half-block renderer of one world view at one terminal size."""

    def __init__(self, view: Any, cols: int, rows: int) -> None:
        view = plain_view(view)
        self.cols, self.rows = max(cols, 1), max(rows, 1)
        self._styles: dict[tuple[str | None, str | None], Style] = {}
        self._fit(_rect(_get(view, "bounds")) or (0.0, 0.0, 1.0, 1.0))
        self._static = [[OUTSIDE] * self.cols for _ in range(self.rows * 2)]
        self._labels: dict[int, dict[int, Cell]] = {}
        self.label_boxes: list[LabelBox] = []  # every name written, none clashing
        self._blocked: set[tuple[int, int]] = set()
        self.short_forms: dict[str, str] = {}  # short form written -> the full label
        self._paint_static(view)
        self._static_strips = [self._build_row(r, Frame()) for r in range(self.rows)]
        self._frame_keys: list[tuple[Any, ...] | None] = [None] * self.rows
        self._strips = list(self._static_strips)

    # --- geometry --------------------------------------------------------------
    def _fit(self, bounds: Any) -> None:
        x0, y0, x1, y1 = (float(v) for v in bounds)
        width, height = max(x1 - x0, 1e-6), max(y1 - y0, 1e-6)
        # one pixel to spare, so a wall on the far edge stays on the map
        # one pixel to spare, so a wall on the far edge stays on the map; a pane taller
        # than the world's shape is filled by stretching it up to MAX_STRETCH
        # vertically (a half-block pixel is already a little taller than wide)
        fit_x, fit_y = (self.cols - 1) / width, (self.rows * 2 - 1) / height
        self.scale = max(min(fit_x, fit_y), 1e-6)
        self.sx = self.scale
        self.sy = max(min(fit_y, self.scale * MAX_STRETCH), 1e-6)
        self.x0, self.y1 = x0, y1
        self.ox = (self.cols - width * self.sx) / 2
        self.oy = (self.rows * 2 - height * self.sy) / 2

    def px(self, x: float, y: float) -> tuple[int, int]:
        """Pixel (col, pixel row) of world point (x, y); y grows up in the world."""
        return (
            int(math.floor(self.ox + (x - self.x0) * self.sx)),
            int(math.floor(self.oy + (self.y1 - y) * self.sy)),
        )

    def px_f(self, x: float, y: float) -> tuple[float, float]:
        """Pixel coordinates of a world point, unrounded."""
        return (self.ox + (x - self.x0) * self.sx, self.oy + (self.y1 - y) * self.sy)

    def _inside(self, col: int, prow: int) -> bool:
        return 0 <= col < self.cols and 0 <= prow < self.rows * 2

    # --- the static plan -------------------------------------------------------
    def _paint_static(self, view: Any) -> None:
        for room in _get(view, "rooms", ()) or ():
            self._fill_rect(self._static, _get(room, "rect"), FLOOR)
        if not _get(view, "rooms"):
            self._fill_rect(self._static, _get(view, "bounds"), FLOOR)
        for wall in _get(view, "walls", ()) or ():
            self._line(self._static, wall, WALL)
        self._blocked = self._obstacle_cells(view)
        furniture = list(_get(view, "furniture", ()) or ())
        for item in furniture:
            colour = CONTAINER if _get(item, "container") else FURNITURE
            self._fill_rect(self._static, _get(item, "rect"), colour)
        shorts = short_forms(str(_get(i, "label", "") or "") for i in furniture)
        for item in furniture:
            colour = CONTAINER if _get(item, "container") else FURNITURE
            self._label(item, colour, shorts, LABEL_ON if _get(item, "state") == "on" else LABEL_FG)
        for room in _get(view, "rooms", ()) or ():
            self._room_name(room)

    def _cells_of(self, rect: Any) -> tuple[int, int, int, int] | None:
        """The cells wholly inside a world rectangle: (first col, last col, first row,
        last row), or None when it covers no whole cell."""
        cells = list(self._rect_pixels(rect))
        if not cells:
            return None
        cols = [c for _, c in cells]
        prows = [r for r, _ in cells]
        r0, r1 = (min(prows) + 1) // 2, (max(prows) + 1) // 2 - 1  # both pixels inside
        if r1 < r0:
            r0 = r1 = (min(prows) + max(prows)) // 4
        return min(cols), max(cols), r0, r1

    def _obstacle_cells(self, view: Any) -> set[tuple[int, int]]:
        """The (row, col) cells a door or an obstacle covers now: a name written there
        would be hidden under it."""
        frame = Frame()
        for door in _get(view, "doors", ()) or ():
            self._line(None, _get(door, "segment"), DOOR_OPEN, frame)
        for obstacle in _get(view, "obstacles", ()) or ():
            if _get(obstacle, "polygon"):
                self._fill_polygon(frame, _get(obstacle, "polygon"), OBSTACLE)
            else:
                self._fill_frame_rect(frame, _get(obstacle, "rect"), OBSTACLE)
        return {(prow // 2, col) for prow, cols in frame.pixels.items() for col in cols}

    def _place(self, box: LabelBox) -> bool:
        if not (0 <= box.row < self.rows and box.col >= 0 and box.end < self.cols):
            return False
        if any((box.row, c) in self._blocked for c in range(box.col, box.end + 1)):
            return False
        if any(box.clashes(other) for other in self.label_boxes):
            return False
        self.label_boxes.append(box)
        return True

    def _label(self, item: Any, colour: int, shorts: Mapping[str, str],
               fg: str = LABEL_FG) -> None:
        """The furniture's name inside it, on the free row nearest its middle; its
        short form (in the legend) where the name does not fit; nothing where neither
        does. A name is never cut, and never touches another."""
        text, span = str(_get(item, "label", "") or ""), self._cells_of(_get(item, "rect"))
        if not text or span is None:
            return
        c0, c1, r0, r1 = span
        middle = (r0 + r1) // 2
        rows = sorted(range(r0, r1 + 1), key=lambda r: (abs(r - middle), r))
        for word, short in ((text, False), (shorts.get(text, text), True)):
            if len(word) > c1 - c0 + 1:
                continue
            start = c0 + (c1 - c0 + 1 - len(word)) // 2
            for row in rows:
                box = LabelBox(row, start, word, str(_get(item, "id", text)), "furniture", short)
                if self._place(box):
                    self._write(box, fg, PALETTE[colour])
                    if short and word != text:
                        self.short_forms[word] = text
                    return

    def _room_name(self, room: Any) -> None:
        """The room's name on its floor, as high in the room as it fits clear of the
        furniture and of every other name (rooms too small for it go unnamed)."""
        name = str(_get(room, "name", "") or _get(room, "id", "")).replace("_", " ")
        span = self._cells_of(_get(room, "rect"))
        if not name or span is None:
            return
        c0, c1, r0, r1 = span
        width = c1 - c0 + 1
        if len(name) > width - 2:
            return
        centre = c0 + (width - len(name)) // 2
        starts = sorted(range(c0 + 1, c1 - len(name) + 1), key=lambda c: (abs(c - centre), c))
        for row in range(r0, r1 + 1):
            for col in starts:
                if not self._floor(row, col, len(name)):
                    continue
                box = LabelBox(row, col, name, str(_get(room, "id", name)), "room")
                if self._place(box):
                    self._write(box, ROOM_FG, PALETTE[FLOOR])
                    return

    def _floor(self, row: int, col: int, length: int) -> bool:
        """Both pixels of each of the cells are bare floor."""
        return all(self._static[2 * row + half][c] == FLOOR
                   for c in range(col, col + length) for half in (0, 1))

    def _write(self, box: LabelBox, fg: str, bg: str) -> None:
        for i, char in enumerate(box.text):
            self._labels.setdefault(box.row, {})[box.col + i] = Cell(char, fg, bg)

    def _rect_pixels(self, rect: Any) -> Iterator[tuple[int, int]]:
        """The (pixel row, column) pairs a world rectangle covers, clipped to the map."""
        rect = _rect(rect)
        if not rect:
            return
        x0, y0, x1, y1 = rect
        c0, r0 = self.px(min(x0, x1), max(y0, y1))
        c1, r1 = self.px(max(x0, x1), min(y0, y1))
        for prow in range(max(r0, 0), min(max(r1, r0 + 1), self.rows * 2)):
            for col in range(max(c0, 0), min(max(c1, c0 + 1), self.cols)):
                yield prow, col

    def _fill_rect(self, grid: list[list[int]], rect: Any, idx: int) -> None:
        for prow, col in self._rect_pixels(rect):
            grid[prow][col] = idx

    def _line(self, grid: list[list[int]] | None, seg: Any, idx: int,
              frame: Frame | None = None) -> None:
        points = _segment(seg)
        if points is None:
            return
        (xa, ya), (xb, yb) = points
        ca, ra = self.px(xa, ya)
        cb, rb = self.px(xb, yb)
        steps = max(abs(cb - ca), abs(rb - ra), 1)
        for i in range(steps + 1):
            col = round(ca + (cb - ca) * i / steps)
            prow = round(ra + (rb - ra) * i / steps)
            if not self._inside(col, prow):
                continue
            if grid is not None:
                grid[prow][col] = idx
            elif frame is not None:
                frame.pixels.setdefault(prow, {})[col] = idx

    # --- one frame -------------------------------------------------------------
    def frame(self, view: Any) -> Frame:
        """The moving parts of `view` as pixel overrides and glyphs."""
        frame = Frame()
        for door in _get(view, "doors", ()) or ():
            idx = DOOR_OPEN if _get(door, "open") else DOOR_CLOSED
            self._line(None, _get(door, "segment"), idx, frame)
        visible = set(_get(view, "visible", ()) or ())
        robot = _get(view, "robot")
        if robot is not None and visible:
            self._sight(frame, robot, view, visible)
        path = list(_get(view, "path", ()) or ())
        for a, b in zip(path, path[1:], strict=False):
            self._dotted(frame, a, b)
        for obstacle in _get(view, "obstacles", ()) or ():
            if _get(obstacle, "polygon"):
                self._fill_polygon(frame, _get(obstacle, "polygon"), OBSTACLE)
            else:
                self._fill_frame_rect(frame, _get(obstacle, "rect"), OBSTACLE)
        for obj in _get(view, "objects", ()) or ():
            self._object(frame, obj, visible)
        user = _get(view, "user")
        if user is not None:
            self._you(frame, self._dot(frame, _get(user, "position", user), USER))
        if robot is not None:
            self._robot(frame, robot)
        return frame

    def _dot(self, frame: Frame, pos: Any, idx: int) -> tuple[int, int] | None:
        if pos is None:
            return None
        col, prow = self.px(*pos)
        if self._inside(col, prow):
            frame.pixels.setdefault(prow, {})[col] = idx
            return col, prow
        return None

    def _you(self, frame: Frame, at: tuple[int, int] | None) -> None:
        """The user's dot, with "you" written beside it (right, else left)."""
        if at is None:
            return
        col, prow = at
        row = prow // 2
        for r, start in ((row, col + 1), (row, col - 3), (row - 1, col - 1), (row + 1, col - 1)):
            cells = range(start, start + 3)
            if not (0 <= r < self.rows and 0 <= start and start + 2 < self.cols):
                continue
            if any(c in self._labels.get(r, {}) for c in cells):
                continue  # never over a name
            glyphs = frame.glyphs.setdefault(r, {})
            for c, char in zip(cells, "you", strict=True):
                glyphs[c] = Cell(char, PALETTE[USER], PALETTE[self._static[2 * r][c]])
            return

    def _object(self, frame: Frame, obj: Any, visible: set[str]) -> None:
        pos = _get(obj, "position")
        if pos is None or _get(obj, "held") or _get(obj, "hidden"):
            return
        self._dot(frame, pos, OBJECT_SEEN if _get(obj, "id") in visible else OBJECT)

    def _fill_frame_rect(self, frame: Frame, rect: Any, idx: int) -> None:
        for prow, col in self._rect_pixels(rect):
            frame.pixels.setdefault(prow, {})[col] = idx

    def _fill_polygon(self, frame: Frame, points: Any, idx: int) -> None:
        """Fill the pixels whose centres lie inside a (convex or not) polygon."""
        poly = [self.px_f(x, y) for x, y in points]
        cols = [p[0] for p in poly]
        rows = [p[1] for p in poly]
        for prow in range(max(int(min(rows)), 0), min(int(max(rows)) + 1, self.rows * 2)):
            for col in range(max(int(min(cols)), 0), min(int(max(cols)) + 1, self.cols)):
                if _inside_polygon(col + 0.5, prow + 0.5, poly):
                    frame.pixels.setdefault(prow, {})[col] = idx

    def _dotted(self, frame: Frame, a: Any, b: Any) -> None:
        ca, ra = self.px(*a)
        cb, rb = self.px(*b)
        steps = max(abs(cb - ca), abs(rb - ra), 1)
        for i in range(0, steps + 1, 2):
            col = round(ca + (cb - ca) * i / steps)
            prow = round(ra + (rb - ra) * i / steps)
            if self._inside(col, prow) and self._static[prow][col] in (FLOOR, OUTSIDE):
                frame.pixels.setdefault(prow, {})[col] = PATH

    def _sight(self, frame: Frame, robot: Any, view: Any, visible: set[str]) -> None:
        """A faint line from the robot to each thing it sees right now."""
        start = _get(robot, "position")
        for obj in _get(view, "objects", ()) or ():
            if _get(obj, "id") in visible and _get(obj, "position") is not None:
                (xa, ya), (xb, yb) = start, _get(obj, "position")
                ca, ra = self.px(xa, ya)
                cb, rb = self.px(xb, yb)
                steps = max(abs(cb - ca), abs(rb - ra), 1)
                for i in range(1, steps):
                    col = round(ca + (cb - ca) * i / steps)
                    prow = round(ra + (rb - ra) * i / steps)
                    if self._inside(col, prow) and self._static[prow][col] == FLOOR:
                        frame.pixels.setdefault(prow, {}).setdefault(col, SIGHT)

    def _robot(self, frame: Frame, robot: Any) -> None:
        x, y = _get(robot, "position")
        radius = float(_get(robot, "radius", 0.25) or 0.25)
        r_px = max(radius * self.sx, 0.8)
        r_py = max(radius * self.sy, 0.8)
        col, prow = self.px(x, y)
        span = int(math.ceil(max(r_px, r_py)))
        for dr in range(-span, span + 1):
            for dc in range(-span, span + 1):
                if (dc / r_px) ** 2 + (dr / r_py) ** 2 <= 1.0 + 0.5 / (r_px * r_py):
                    c, r = col + dc, prow + dr
                    if self._inside(c, r):
                        frame.pixels.setdefault(r, {})[c] = ROBOT
        heading = float(_get(robot, "heading", 0.0) or 0.0)
        arrow = ARROWS[int(round(heading / (math.pi / 4))) % 8]
        if self._inside(col, prow):
            frame.glyphs.setdefault(prow // 2, {})[col] = Cell(arrow, "#000000", PALETTE[ROBOT])

    # --- rows ------------------------------------------------------------------
    def update(self, view: Any) -> list[int]:
        """Paint `view`'s moving parts; return the cell rows that changed."""
        frame = self.frame(view if isinstance(view, dict) else plain_view(view))
        changed: list[int] = []
        for row in range(self.rows):
            key = frame.row_key(row)
            if key == self._frame_keys[row]:
                continue
            self._frame_keys[row] = key
            empty = not (key[0] or key[1] or key[2])
            self._strips[row] = self._static_strips[row] if empty else self._build_row(row, frame)
            changed.append(row)
        return changed

    def strip(self, row: int) -> Strip:
        return self._strips[row] if 0 <= row < self.rows else Strip.blank(self.cols)

    def _style(self, fg: str | None, bg: str | None) -> Style:
        key = (fg, bg)
        style = self._styles.get(key)
        if style is None:
            style = self._styles[key] = Style(color=fg, bgcolor=bg)
        return style

    @staticmethod
    def _label_cell(label: Cell | None, top: int | None, bottom: int | None) -> Cell | None:
        """A label letter stays readable under small things: an object, the user or the
        sight tints it; the robot or an obstacle covers it (None: draw the pixels)."""
        if label is None:
            return None
        over = [p for p in (top, bottom) if p is not None]
        if not over:
            return label
        if any(p in (ROBOT, OBSTACLE, DOOR_OPEN, DOOR_CLOSED) for p in over):
            return None
        tint = next((p for p in over if p in (OBJECT_SEEN, OBJECT, USER)), None)
        return label if tint is None else Cell(label.char, PALETTE[tint], label.bg)

    def _build_row(self, row: int, frame: Frame) -> Strip:
        top = self._static[2 * row]
        bottom = self._static[2 * row + 1]
        top_over = frame.pixels.get(2 * row, {})
        bottom_over = frame.pixels.get(2 * row + 1, {})
        labels = self._labels.get(row, {})
        moving = frame.glyphs.get(row, {})
        cells: list[tuple[str, str | None, str | None]] = []
        for col in range(self.cols):
            glyph = moving.get(col) or self._label_cell(labels.get(col), top_over.get(col),
                                                        bottom_over.get(col))
            if glyph is not None:
                cells.append((glyph.char, glyph.fg, glyph.bg))
                continue
            t = top_over.get(col, top[col])
            b = bottom_over.get(col, bottom[col])
            if t == b:
                cells.append((" ", None, PALETTE[t]))
            else:
                cells.append(("▀", PALETTE[t], PALETTE[b]))
        return Strip(_segments(cells, self._style), self.cols)


def _inside_polygon(x: float, y: float, poly: list[tuple[float, float]]) -> bool:
    """Even-odd rule."""
    inside = False
    j = len(poly) - 1
    for i, (xi, yi) in enumerate(poly):
        xj, yj = poly[j]
        if (yi > y) != (yj > y) and x < (xj - xi) * (y - yi) / (yj - yi) + xi:
            inside = not inside
        j = i
    return inside


def _segments(cells: Iterable[tuple[str, str | None, str | None]], style_of: Any) -> list[Segment]:
    """Merge runs of cells with one style into one segment each."""
    out: list[Segment] = []
    run: list[str] = []
    current: tuple[str | None, str | None] | None = None
    for char, fg, bg in cells:
        if (fg, bg) != current and run and current is not None:
            out.append(Segment("".join(run), style_of(*current)))
            run = []
        current = (fg, bg)
        run.append(char)
    if run and current is not None:
        out.append(Segment("".join(run), style_of(*current)))
    return out
