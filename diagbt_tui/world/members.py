"""What `Driving` and `Handling` use of `World`, declared once for readers and mypy.

The attributes are set by `World.__init__`; the methods are defined in `world.py`.
Nothing here exists at run time but the annotations."""

from __future__ import annotations

from typing import TYPE_CHECKING

from diagbt_tui.world.layout import Door, Furniture, Layout, Point, Room
from diagbt_tui.world.navigation import Navigator
from diagbt_tui.world.physics import Bodies
from diagbt_tui.world.state import Motion, State


class WorldMembers:
    """The parts of a `World` its mixins read and call."""

    layout: Layout
    time: float
    state: State
    motion: Motion | None
    bodies: Bodies
    nav: Navigator
    _furniture: dict[str, Furniture]
    _rooms: dict[str, Room]
    _doors: dict[str, Door]

    if TYPE_CHECKING:
        @property
        def robot_position(self) -> Point: ...
        @property
        def robot_heading(self) -> float: ...
        @property
        def robot_room(self) -> str | None: ...
        def room_links(self) -> list[tuple[str, str, str | None]]: ...
        def resolve(self, word: str) -> str: ...
        def kind(self, eid: str) -> str: ...
        def name(self, eid: str) -> str: ...
        def knows(self, obj: str) -> bool: ...
        def near(self, eid: str) -> bool: ...
        def is_open(self, eid: str) -> bool: ...
        def is_visible(self, obj: str) -> bool: ...
        def room_of(self, eid: str) -> str | None: ...
        def _perceive(self) -> None: ...
