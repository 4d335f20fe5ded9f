"""The world pane: the apartment from above, redrawn only where something moved."""

from __future__ import annotations

from typing import Any

from rich.console import Console
from rich.text import Text
from textual.geometry import Region, Size
from textual.strip import Strip
from textual.widget import Widget
from textual.widgets import Static

from diagbt_tui.tui.map_render import (
    DOOR_CLOSED,
    DOOR_OPEN,
    OBJECT,
    OBJECT_SEEN,
    OBSTACLE,
    PALETTE,
    PATH,
    ROBOT,
    USER,
    MapPainter,
    plain_view,
    static_key,
)
from diagbt_tui.tui.messages import MapShortForms


class WorldMap(Widget):
    """Draws the world's `view()`; the app sets `view` (attributes down) and hears of
    new short forms (`MapShortForms`, messages up) for the legend."""

    can_focus = False

    def __init__(self, *, id: str | None = None) -> None:
        super().__init__(id=id)
        self._view: Any = None
        self._painter: MapPainter | None = None
        self._painted_size = Size(0, 0)
        self._static_key: tuple[object, ...] | None = None
        self._told: dict[str, str] = {}  # the short forms the app has been told

    def show(self, view: Any) -> None:
        """Take a new world view; refresh only the rows that changed."""
        if view is None:
            return
        self._view = view = plain_view(view)
        if static_key(view) != self._static_key:
            self._painter = None
        if self._painter is None or self._painted_size != self.size:
            self._ensure_painter()
            self.refresh()
            return
        for row in self._painter.update(view):
            self.refresh(Region(0, row, self.size.width, 1))

    @property
    def short_forms(self) -> dict[str, str]:
        """The short forms the map writes where a name does not fit ("fr" -> "fridge")."""
        return dict(self._painter.short_forms) if self._painter is not None else {}

    def replan(self) -> None:
        """The world was rebuilt: paint the static plan again."""
        self._painter = None
        self.refresh()

    def _ensure_painter(self) -> None:
        """Paint the static plan for the current size (once per size)."""
        width, height = self.size
        if self._view is None or width <= 0 or height <= 0:
            return
        if self._painter is None or self._painted_size != self.size:
            self._painter = MapPainter(self._view, width, height)
            self._painted_size = self.size
            self._static_key = static_key(self._view)
        if self.short_forms != self._told:  # from this widget's own turn: a message made
            self.call_later(self._tell_short_forms)  # while painting has another sender
        self._painter.update(self._view)

    def _tell_short_forms(self) -> None:
        """Post the short forms when they changed (a message posted before this widget
        runs is dropped: it is posted again on the next paint)."""
        shorts = self.short_forms
        if shorts != self._told and self.post_message(MapShortForms(shorts)):
            self._told = shorts

    def on_resize(self) -> None:
        self._ensure_painter()
        self.refresh()

    def render_line(self, y: int) -> Strip:
        if self._painter is None or self._painted_size != self.size:
            self._ensure_painter()
        if self._painter is None:
            return Strip.blank(self.size.width)
        return self._painter.strip(y)


LEGEND = ((ROBOT, "robot"), (PATH, "path"), (OBJECT, "object"), (OBJECT_SEEN, "in sight"),
          (OBSTACLE, "obstacle"), (DOOR_OPEN, "open door"), (DOOR_CLOSED, "closed door"),
          (USER, "you"))
LEGEND_GAP = "  "


def legend(width: int = 0, shorts: dict[str, str] | None = None) -> Text:
    """What each colour on the map is, then what each short form written on the map
    stands for (`fr fridge`), in lines of at most `width` cells (0: one line) broken
    only between entries: wrapped as prose, "■" ended one line and "in sight" began
    the next."""
    entries = [(Text("■", style=PALETTE[idx]), name) for idx, name in LEGEND]
    entries += [(Text(short, style="bold"), full) for short, full in (shorts or {}).items()]
    text, column = Text(), 0
    for mark, name in entries:
        cells = mark.cell_len + 1 + len(name)
        if column and width and column + len(LEGEND_GAP) + cells > width:
            text.append("\n")
            column = 0
        elif column:
            text.append(LEGEND_GAP)
            column += len(LEGEND_GAP)
        text.append_text(mark)
        text.append(f" {name}")
        column += cells
    return text


class Legend(Static):
    """The map's legend, laid out again for each width and set of short forms."""

    def __init__(self, *, id: str | None = None) -> None:
        super().__init__(legend(), id=id)
        self._shorts: dict[str, str] = {}

    def show(self, shorts: dict[str, str]) -> None:
        """The short forms the map writes now (the app passes WorldMap.short_forms)."""
        if shorts != self._shorts:
            self._shorts = dict(shorts)
            self.update(legend(self.content_size.width, self._shorts))

    def on_resize(self) -> None:
        self.update(legend(self.content_size.width, self._shorts))


#: The sight line's rows (app.tcss: #seen max-height).
SIGHT_ROWS = 2


def sight_text(names: tuple[str, ...], width: int = 0, console: Console | None = None) -> Text:
    """`in sight: cup, pot and 2 more`: as many names as `SIGHT_ROWS` rows of `width`
    cells hold, the rest counted (cut by the pane, "pot, red mug," hid the spoon)."""
    if not names:
        return _sight("nothing")
    for count in range(len(names), 0, -1):
        rest = len(names) - count
        text = _sight(", ".join(names[:count]) + (f" and {rest} more" if rest else ""))
        if not width or console is None or len(text.wrap(console, width)) <= SIGHT_ROWS:
            return text
    return _sight(f"{len(names)} things")


def _sight(body: str) -> Text:
    return Text("in sight: ", style="bold").append(body)


class SightLine(Static):
    """What the robot sees right now, by name (the map marks it too, but names read)."""

    def __init__(self, *, id: str | None = None) -> None:
        super().__init__(id=id)
        self._names: tuple[str, ...] | None = None

    def show(self, view: Any) -> None:
        visible = set(getattr(view, "visible", ()) or ())
        names = tuple(sorted(name for oid, name, _, _ in getattr(view, "objects", ())
                             if oid in visible))
        if names == self._names:
            return
        self._names = names
        self._draw()

    def on_resize(self) -> None:
        if self._names is not None:
            self._draw()

    def _draw(self) -> None:
        self.update(sight_text(self._names or (), self.content_size.width, self.app.console))
