"""A world file read into plain, validated dataclasses, without the simulator.

The language layer needs the names of things ("the red mug" -> `red_mug`) and the
dialogue needs the map; neither should pay for (or depend on) pymunk. `load_layout`
checks the file and raises FileFormatError naming the path and line of what is wrong;
`entities` turns a layout into the language layer's `Entity` records.

    layout = load_layout("apartment")   # or a path; worlds/apartment.yaml
    layout.with_category("dock")        # ("charging_dock",)
"""

from __future__ import annotations

import math
from collections.abc import Mapping
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import yaml

from diagbt_tui import paths
from diagbt_tui.errors import FileFormatError
from diagbt_tui.language.entities import Entity
from diagbt_tui.loading import FastLoader, load_yaml, unknown_key
from diagbt_tui.paths import world_file

SIDES = ("north", "south", "east", "west")
#: How far in front of a piece of furniture the robot stops (centre to edge, metres).
APPROACH_GAP = 0.42


@dataclass(frozen=True)
class Rect:
    """An axis-aligned rectangle: [x0, y0, x1, y1] with x0 < x1, y0 < y1."""

    x0: float
    y0: float
    x1: float
    y1: float

    @property
    def centre(self) -> tuple[float, float]:
        return ((self.x0 + self.x1) / 2, (self.y0 + self.y1) / 2)

    @property
    def width(self) -> float:
        return self.x1 - self.x0

    @property
    def height(self) -> float:
        return self.y1 - self.y0

    def contains(self, x: float, y: float) -> bool:
        return self.x0 <= x <= self.x1 and self.y0 <= y <= self.y1

    def distance(self, x: float, y: float) -> float:
        """Distance from a point to the rectangle (0 inside)."""
        dx = max(self.x0 - x, 0.0, x - self.x1)
        dy = max(self.y0 - y, 0.0, y - self.y1)
        return float((dx * dx + dy * dy) ** 0.5)

    def corners(self) -> tuple[tuple[float, float], ...]:
        return ((self.x0, self.y0), (self.x1, self.y0), (self.x1, self.y1), (self.x0, self.y1))


Segment = tuple[float, float, float, float]
Point = tuple[float, float]


def segment_centre(segment: Segment) -> Point:
    """The middle of a door's or an opening's segment (where the robot passes through)."""
    x0, y0, x1, y1 = segment
    return ((x0 + x1) / 2, (y0 + y1) / 2)


@dataclass(frozen=True)
class Room:
    """A room: its rectangle and the centre the robot drives to for "go to the kitchen"."""

    id: str
    name: str
    aliases: tuple[str, ...]
    rect: Rect
    centre: Point


@dataclass(frozen=True)
class Door:
    """A door between two rooms: the segment it closes and whether it starts open."""

    id: str
    name: str
    aliases: tuple[str, ...]
    between: tuple[str, str]
    segment: Segment
    open: bool

    @property
    def centre(self) -> Point:
        return segment_centre(self.segment)


@dataclass(frozen=True)
class Opening:
    """A doorless gap between two rooms (the kitchen's archway)."""

    id: str
    between: tuple[str, str]
    segment: Segment

    @property
    def centre(self) -> Point:
        return segment_centre(self.segment)


@dataclass(frozen=True)
class Furniture:
    """A piece of furniture: where it stands, the side the robot uses (`front`), its
    categories (`container`, `device`, `dock`, ...) and the state it starts in."""

    id: str
    name: str
    aliases: tuple[str, ...]
    categories: tuple[str, ...]
    room: str
    rect: Rect
    front: str
    open: bool | None = None  # containers: open or closed
    on: bool | None = None  # devices: on or off
    dirty: bool = False  # surfaces: wiped clean or not
    watered: bool | None = None  # plants: watered or dry

    @property
    def approach(self) -> Point:
        """Where the robot stops to use it: in front of the middle of its front side."""
        return front_point(self.rect, self.front, None)

    @property
    def label(self) -> str:
        """A short label for drawing ("kitchen table" -> "k.table")."""
        words = self.name.split()
        if len(self.name) <= 8 or len(words) == 1:
            return self.name[:8]
        return f"{words[0][0]}.{words[-1]}"[:8]


@dataclass(frozen=True)
class Thing:
    """A movable object: on or in a piece of furniture, or on the floor of a room."""

    id: str
    name: str
    aliases: tuple[str, ...]
    categories: tuple[str, ...]
    room: str
    pos: Point
    on: str | None = None  # furniture id it lies on or in
    inside: bool = False  # in (a container) rather than on
    known: bool = True
    colour: str | None = None
    holds: str | None = None  # vessels: the liquid in it ("water"), None when empty
    dirty: bool = False
    hot: bool = False


@dataclass(frozen=True)
class Obstacle:
    """A heavy movable thing in the way (a box): the robot drives round it, never
    through it."""

    id: str
    name: str
    aliases: tuple[str, ...]
    room: str
    centre: Point
    size: Point
    mass: float


@dataclass(frozen=True)
class UserSpec:
    """The person: which furniture they are at (`on`) and where they are."""

    id: str
    name: str
    aliases: tuple[str, ...]
    on: str
    pos: Point


@dataclass(frozen=True)
class RobotSpec:
    """The robot: the furniture it starts at, its size, battery (%) and speed (m/s)."""

    start: str
    radius: float = 0.25
    battery: float = 100.0
    speed: float = 1.0


@dataclass(frozen=True)
class Layout:
    """Everything a world file says, checked."""

    name: str
    path: str
    size: Point
    robot: RobotSpec
    rooms: tuple[Room, ...]
    walls: tuple[Segment, ...]
    doors: tuple[Door, ...]
    openings: tuple[Opening, ...]
    furniture: tuple[Furniture, ...]
    objects: tuple[Thing, ...]
    obstacles: tuple[Obstacle, ...]
    user: UserSpec
    #: (section, id) -> the line of the file its entry starts on: ("furniture", "stove")
    lines: Mapping[tuple[str, str], int] = field(default_factory=dict, compare=False)

    def room(self, room_id: str) -> Room:
        return next(r for r in self.rooms if r.id == room_id)

    def furniture_by_id(self) -> dict[str, Furniture]:
        return {f.id: f for f in self.furniture}

    def with_category(self, category: str) -> tuple[str, ...]:
        """The ids of the furniture and objects of a category, in file order:
        with_category("dock") -> ("charging_dock",) in the apartment."""
        things: tuple[Furniture | Thing, ...] = (*self.furniture, *self.objects)
        return tuple(t.id for t in things if category in t.categories)

    def room_at(self, x: float, y: float) -> str | None:
        """The room containing a point (the first one when on a shared wall)."""
        for room in self.rooms:
            if room.rect.contains(x, y):
                return room.id
        return None


def front_point(rect: Rect, side: str, along: float | None, gap: float = APPROACH_GAP) -> Point:
    """A point `gap` in front of `side` of `rect`, at `along` (x or y) or the middle."""
    cx, cy = rect.centre
    if side == "south":
        return (cx if along is None else along, rect.y0 - gap)
    if side == "north":
        return (cx if along is None else along, rect.y1 + gap)
    if side == "west":
        return (rect.x0 - gap, cy if along is None else along)
    return (rect.x1 + gap, cy if along is None else along)


# --- reading -------------------------------------------------------------------


def _finite(value: Any) -> bool:
    """A number YAML read (not a bool, not .nan or .inf)."""
    return isinstance(value, (int, float)) and not isinstance(value, bool) \
        and math.isfinite(value)


class _Lined(dict):  # type: ignore[type-arg]
    """A YAML mapping that remembers the line it started on."""

    line: int | None = None


class _Loader(FastLoader):  # type: ignore[misc, valid-type]
    pass


def _construct_mapping(loader: _Loader, node: yaml.MappingNode) -> _Lined:
    mapping = _Lined(loader.construct_mapping(node, deep=True))
    mapping.line = node.start_mark.line + 1
    return mapping


class _LinedList(list):  # type: ignore[type-arg]
    """A YAML sequence that remembers the line it started on (a wall has no mapping)."""

    line: int | None = None


def _construct_sequence(loader: _Loader, node: yaml.SequenceNode) -> _LinedList:
    items = _LinedList(loader.construct_sequence(node, deep=True))
    items.line = node.start_mark.line + 1
    return items


_Loader.add_constructor(yaml.resolver.BaseResolver.DEFAULT_MAPPING_TAG, _construct_mapping)
_Loader.add_constructor(yaml.resolver.BaseResolver.DEFAULT_SEQUENCE_TAG, _construct_sequence)


class _Reader:
    """Field access that reports the file, the line and the entity on error."""

    def __init__(self, path: Path) -> None:
        self.path = path

    def fail(self, where: Any, message: str) -> FileFormatError:
        line = getattr(where, "line", None)
        return FileFormatError(self.path, message, line)

    def need(self, data: Any, key: str, what: str) -> Any:
        if not isinstance(data, Mapping) or key not in data or data[key] is None:
            raise self.fail(data, f"{what} needs {key!r}")
        return data[key]

    def text(self, data: Any, key: str, what: str) -> str:
        value = self.need(data, key, what)
        if not isinstance(value, str) or not value.strip():
            raise self.fail(data, f"{what}: {key!r} must be text")
        return value.strip()

    def numbers(self, data: Any, key: str, what: str, count: int) -> tuple[float, ...]:
        value = self.need(data, key, what)
        if (
            not isinstance(value, list)
            or len(value) != count
            or not all(_finite(v) for v in value)
        ):
            raise self.fail(data, f"{what}: {key!r} must be a list of {count} numbers")
        return tuple(float(v) for v in value)

    def number(self, data: Mapping[str, Any], key: str, what: str, default: float,
               low: float, high: float = math.inf, zero: bool = False) -> float:
        """A finite number above `low` (or equal to it, if `zero`) and at most `high`, or
        `default` when not given: a speed of -1 or a radius of "big" is the file's mistake,
        not the simulator's."""
        value = data.get(key)
        value = default if value is None else value
        if not _finite(value) or not (low <= value if zero else low < value) or value > high:
            bounds = f"{'at least' if zero else 'more than'} {low:g}"
            if high != math.inf:
                bounds = f"from {low:g} to {high:g}" if zero else f"{bounds}, at most {high:g}"
            raise self.fail(data, f"{what}: {key!r} must be a number {bounds}")
        return float(value)

    def flag(self, data: Mapping[str, Any], key: str, what: str, default: bool) -> bool:
        """true or false (`default` when not given): "open: maybe" is no state."""
        value = data.get(key, default)
        if not isinstance(value, bool):
            raise self.fail(data, f"{what}: {key!r} must be true or false")
        return value

    def words(self, data: Mapping[str, Any], key: str, what: str) -> tuple[str, ...]:
        value = data.get(key) or []
        if not isinstance(value, list) or not all(isinstance(v, str) for v in value):
            raise self.fail(data, f"{what}: {key!r} must be a list of text")
        return tuple(v.strip() for v in value)

    def rect(self, data: Any, key: str, what: str) -> Rect:
        x0, y0, x1, y1 = self.numbers(data, key, what, 4)
        if not (x0 < x1 and y0 < y1):
            raise self.fail(data, f"{what}: {key!r} must be [x0, y0, x1, y1] with x0<x1, y0<y1")
        return Rect(x0, y0, x1, y1)

    def items(self, doc: Mapping[str, Any], key: str) -> list[Any]:
        value = doc.get(key) or []
        if not isinstance(value, list) or not all(isinstance(v, Mapping) for v in value):
            raise self.fail(doc, f"{key!r} must be a list of mappings")
        return value


#: The top-level fields of a world file.
WORLD_FIELDS = ("name", "size", "robot", "rooms", "walls", "doors", "openings", "furniture",
                "objects", "obstacles", "user")


def load_layout(name_or_path: str | Path = "apartment") -> Layout:
    """Read and check a world file by name ("apartment") or path."""
    path = world_file(str(name_or_path))
    if not path.exists():
        known = ", ".join(sorted(p.stem for p in paths.worlds_dir().glob("*.yaml"))) or "none"
        raise FileFormatError(path, f"no such world file (the worlds: {known})")
    document = load_yaml(path, _Loader)  # a pipe, binary, too big, an alias: one clear line
    doc = document.data
    if not isinstance(doc, Mapping):
        raise FileFormatError(path, "a world file must be a mapping (rooms, walls, doors, ...)")
    unknown = unknown_key(path, document.root, WORLD_FIELDS, "a world file")
    if unknown is not None:  # a typo ("furnitures") is named, not skipped
        raise unknown
    return _parse(_Reader(path), doc)


def _parse(r: _Reader, doc: Mapping[str, Any]) -> Layout:
    w, h = r.numbers(doc, "size", "the world", 2)
    rooms = tuple(_room(r, d) for d in r.items(doc, "rooms"))
    if not rooms:
        raise r.fail(doc, "a world needs at least one room")
    _check_unique(r, doc, rooms)  # before anything names a room
    room_ids = {room.id for room in rooms}
    walls = _walls(r, doc)
    doors = tuple(_door(r, d, room_ids) for d in r.items(doc, "doors"))
    openings = tuple(
        Opening(
            r.text(d, "id", "an opening"),
            _between(r, d, "an opening", room_ids),
            r.numbers(d, "segment", "an opening", 4),  # type: ignore[arg-type]
        )
        for d in r.items(doc, "openings")
    )
    furniture = tuple(_furniture(r, d, room_ids) for d in r.items(doc, "furniture"))
    by_id = {f.id: f for f in furniture}
    objects = _objects(r, r.items(doc, "objects"), by_id, room_ids)
    obstacles = tuple(_obstacle(r, d, room_ids) for d in r.items(doc, "obstacles"))
    user = _user(r, r.need(doc, "user", "the world"), by_id)
    robot = _robot(r, doc.get("robot") or {}, by_id)
    layout = Layout(
        name=str(doc.get("name") or r.path.stem),
        path=str(r.path),
        size=(w, h),
        robot=robot,
        rooms=rooms,
        walls=walls,
        doors=doors,
        openings=openings,
        furniture=furniture,
        objects=objects,
        obstacles=obstacles,
        user=user,
        lines=_lines(doc),
    )
    _check_unique(r, doc, (*rooms, *doors, *openings, *furniture, *objects, *obstacles, user))
    _check_placement(r, doc, layout)
    return layout


#: The sections of a world file whose entries have ids.
SECTIONS = ("rooms", "doors", "openings", "furniture", "objects", "obstacles")


def _lines(doc: Mapping[str, Any]) -> dict[tuple[str, str], int]:
    out: dict[tuple[str, str], int] = {}
    for key in SECTIONS:
        for d in _listed(doc.get(key)):
            line = getattr(d, "line", None)
            if isinstance(d, Mapping) and isinstance(d.get("id"), str) and line:
                out.setdefault((key, d["id"]), line)
    return out


def source_line(layout: Layout, section: str, item_id: str) -> int | None:
    """The line the entry `item_id` of `section` starts on in the layout's file."""
    return layout.lines.get((section, item_id))


def _check_placement(r: _Reader, doc: Mapping[str, Any], layout: Layout) -> None:
    """Furniture inside its room, objects and obstacles where they say they are."""
    w, h = layout.size
    for room in layout.rooms:
        if room.rect.x0 < 0 or room.rect.y0 < 0 or room.rect.x1 > w or room.rect.y1 > h:
            raise r.fail(_item(doc, "rooms", room.id), f"room {room.id!r} lies outside the size")
    rooms = {room.id: room for room in layout.rooms}
    furniture = layout.furniture_by_id()
    for f in layout.furniture:
        if not all(rooms[f.room].rect.contains(x, y) for x, y in f.rect.corners()):
            raise r.fail(_item(doc, "furniture", f.id),
                         f"furniture {f.id!r} does not lie inside room {f.room!r}")
    for o in layout.objects:
        if not rooms[o.room].rect.contains(*o.pos):
            raise r.fail(_item(doc, "objects", o.id),
                         f"object {o.id!r} does not lie inside room {o.room!r}")
        host = furniture.get(o.on or "")
        solid = [f.id for f in layout.furniture if f.rect.contains(*o.pos)]
        if host is not None and not host.rect.contains(*o.pos):
            raise r.fail(_item(doc, "objects", o.id),
                         f"object {o.id!r}: its 'pos' lies off {host.id!r}")
        if host is None and solid:  # on the floor under a bathtub: out of every reach
            raise r.fail(_item(doc, "objects", o.id), f"object {o.id!r} lies inside "
                         f"furniture {solid[0]!r} (say it is 'on' it)")
    for ob in layout.obstacles:
        (cx, cy), (sx, sy) = ob.centre, ob.size
        corners = [(cx + dx * sx / 2, cy + dy * sy / 2) for dx in (-1, 1) for dy in (-1, 1)]
        if not all(rooms[ob.room].rect.contains(x, y) for x, y in corners):
            raise r.fail(_item(doc, "obstacles", ob.id),
                         f"obstacle {ob.id!r} does not lie inside room {ob.room!r}")
    user_room = furniture[layout.user.on].room
    if not rooms[user_room].rect.contains(*layout.user.pos):
        raise r.fail(doc.get("user"), f"the user does not lie inside room {user_room!r}")
    _check_gaps(r, doc, layout)


def _check_gaps(r: _Reader, doc: Mapping[str, Any], layout: Layout) -> None:
    """A door or an opening lies where its two rooms meet: one elsewhere (in the middle
    of a room) would leave the real gap in the wall open and block nothing."""
    rooms = {room.id: room for room in layout.rooms}
    gaps = [("doors", "door", g.id, g.between, g.centre) for g in layout.doors]
    gaps += [("openings", "opening", g.id, g.between, g.centre) for g in layout.openings]
    for key, what, gid, between, centre in gaps:
        if between[0] == between[1] or not all(
                rooms[room].rect.contains(*centre) for room in between):
            raise r.fail(_item(doc, key, gid), f"{what} {gid!r} does not lie where rooms "
                         f"{between[0]!r} and {between[1]!r} meet")


def _item(doc: Mapping[str, Any], key: str, item_id: str) -> Any:
    """The mapping of `doc[key]` with this id (for its line number)."""
    return next((d for d in doc.get(key) or [] if d.get("id") == item_id), doc)


def _room(r: _Reader, d: Mapping[str, Any]) -> Room:
    rid = r.text(d, "id", "a room")
    rect = r.rect(d, "rect", f"room {rid!r}")
    centre = r.numbers(d, "centre", f"room {rid!r}", 2) if "centre" in d else rect.centre
    if not rect.contains(*centre):
        raise r.fail(d, f"room {rid!r}: its centre lies outside its rect")
    return Room(rid, str(d.get("name") or rid.replace("_", " ")), r.words(d, "aliases", rid),
                rect, (centre[0], centre[1]))


def _walls(r: _Reader, doc: Mapping[str, Any]) -> tuple[Segment, ...]:
    raw = doc.get("walls") or []
    if not isinstance(raw, list):
        raise r.fail(doc, "'walls' must be a list of [x0, y0, x1, y1]")
    out: list[Segment] = []
    for i, seg in enumerate(raw):
        if not (isinstance(seg, list) and len(seg) == 4 and all(_finite(v) for v in seg)):
            raise r.fail(seg if isinstance(seg, list) else raw, f"walls[{i}] must be "
                         "[x0, y0, x1, y1]")
        if seg[0] == seg[2] and seg[1] == seg[3]:
            raise r.fail(seg, f"walls[{i}] has zero length (both ends at {seg[:2]})")
        out.append((float(seg[0]), float(seg[1]), float(seg[2]), float(seg[3])))
    return tuple(out)


def _between(r: _Reader, d: Mapping[str, Any], what: str, rooms: set[str]) -> tuple[str, str]:
    value = r.need(d, "between", what)
    if not isinstance(value, list) or len(value) != 2 or not set(value) <= rooms:
        raise r.fail(d, f"{what}: 'between' must name two rooms of this world")
    return (str(value[0]), str(value[1]))


def _door(r: _Reader, d: Mapping[str, Any], rooms: set[str]) -> Door:
    did = r.text(d, "id", "a door")
    seg = r.numbers(d, "segment", f"door {did!r}", 4)
    return Door(
        did,
        str(d.get("name") or did.replace("_", " ")),
        r.words(d, "aliases", did),
        _between(r, d, f"door {did!r}", rooms),
        (seg[0], seg[1], seg[2], seg[3]),
        r.flag(d, "open", f"door {did!r}", False),
    )


def _furniture(r: _Reader, d: Mapping[str, Any], rooms: set[str]) -> Furniture:
    fid = r.text(d, "id", "a piece of furniture")
    what = f"furniture {fid!r}"
    room = r.text(d, "room", what)
    if room not in rooms:
        raise r.fail(d, f"{what}: unknown room {room!r}")
    front = str(d.get("front", "south"))
    if front not in SIDES:
        raise r.fail(d, f"{what}: 'front' must be one of {', '.join(SIDES)}")
    categories = r.words(d, "categories", what)
    is_container = "container" in categories
    is_device = "device" in categories
    return Furniture(
        fid,
        str(d.get("name") or fid.replace("_", " ")),
        r.words(d, "aliases", what),
        categories,
        room,
        r.rect(d, "rect", what),
        front,
        open=r.flag(d, "open", what, False) if is_container else None,
        on=r.flag(d, "on", what, False) if is_device else None,
        dirty=r.flag(d, "dirty", what, False),
        watered=r.flag(d, "watered", what, False) if "plant" in categories else None,
    )


def _objects(
    r: _Reader, items: list[Any], furniture: dict[str, Furniture], rooms: set[str]
) -> tuple[Thing, ...]:
    # objects on the same furniture are spread along its front edge
    groups: dict[str, list[str]] = {}
    for d in items:
        host = d.get("on") or d.get("in")
        if isinstance(host, str) and "pos" not in d:
            groups.setdefault(host, []).append(str(d.get("id")))
    return tuple(_object(r, d, furniture, rooms, groups) for d in items)


def _object(
    r: _Reader,
    d: Mapping[str, Any],
    furniture: dict[str, Furniture],
    rooms: set[str],
    groups: dict[str, list[str]],
) -> Thing:
    oid = r.text(d, "id", "an object")
    what = f"object {oid!r}"
    host_id = d.get("on") or d.get("in")
    inside = "in" in d and d.get("in") is not None
    if host_id is not None:
        host = furniture.get(str(host_id))
        if host is None:
            raise r.fail(d, f"{what}: unknown furniture {host_id!r}")
        if inside and "container" not in host.categories:
            raise r.fail(d, f"{what}: {host.id!r} is not a container")
        room = host.room
        if "pos" in d:
            px, py = r.numbers(d, "pos", what, 2)
            pos = (px, py)
        else:
            pos = _spread(host, groups[host.id].index(oid), len(groups[host.id]), inside)
    else:
        room = r.text(d, "room", f"{what} (not on furniture)")
        if room not in rooms:
            raise r.fail(d, f"{what}: unknown room {room!r}")
        px, py = r.numbers(d, "pos", what, 2)
        pos = (px, py)
    categories = r.words(d, "categories", what) or ("graspable",)
    holds = d.get("holds")
    if holds is not None and (not isinstance(holds, str) or "vessel" not in categories):
        raise r.fail(d, f"{what}: 'holds' names a liquid, and only a vessel holds one")
    return Thing(
        oid,
        str(d.get("name") or oid.replace("_", " ")),
        r.words(d, "aliases", what),
        categories,
        room,
        pos,
        on=None if host_id is None else str(host_id),
        inside=inside,
        known=r.flag(d, "known", what, True),
        colour=str(d["colour"]) if d.get("colour") else None,
        holds=holds.strip() if holds else None,
        dirty=r.flag(d, "dirty", what, False),
        hot=r.flag(d, "hot", what, False),
    )


def _spread(host: Furniture, index: int, count: int, inside: bool) -> Point:
    """The i-th of `count` objects along the front edge (or the middle, inside)."""
    rect = host.rect
    if inside:
        return rect.centre
    horizontal = host.front in ("north", "south")
    lo, hi = (rect.x0, rect.x1) if horizontal else (rect.y0, rect.y1)
    along = lo + (hi - lo) * (index + 1) / (count + 1)
    inset = min(0.2, (rect.height if horizontal else rect.width) / 2)
    edge = {"south": rect.y0 + inset, "north": rect.y1 - inset,
            "west": rect.x0 + inset, "east": rect.x1 - inset}[host.front]
    return (along, edge) if horizontal else (edge, along)


def _obstacle(r: _Reader, d: Mapping[str, Any], rooms: set[str]) -> Obstacle:
    oid = r.text(d, "id", "an obstacle")
    what = f"obstacle {oid!r}"
    room = r.text(d, "room", what)
    if room not in rooms:
        raise r.fail(d, f"{what}: unknown room {room!r}")
    cx, cy = r.numbers(d, "centre", what, 2)
    sx, sy = r.numbers(d, "size", what, 2)
    if sx <= 0 or sy <= 0:
        raise r.fail(d, f"{what}: 'size' must be two numbers more than 0")
    return Obstacle(oid, str(d.get("name") or oid), r.words(d, "aliases", what), room,
                    (cx, cy), (sx, sy), r.number(d, "mass", what, 50, 0))


def _user(r: _Reader, d: Any, furniture: dict[str, Furniture]) -> UserSpec:
    uid = r.text(d, "id", "the user")
    host = r.text(d, "on", "the user")
    if host not in furniture:
        raise r.fail(d, f"the user: unknown furniture {host!r}")
    px, py = r.numbers(d, "pos", "the user", 2) if "pos" in d else furniture[host].rect.centre
    return UserSpec(uid, str(d.get("name") or "you"), r.words(d, "aliases", "the user"),
                    host, (px, py))


def _robot(r: _Reader, d: Any, furniture: dict[str, Furniture]) -> RobotSpec:
    if not isinstance(d, Mapping):
        raise r.fail(d, "'robot' must be a mapping")
    docks = [f.id for f in furniture.values() if "dock" in f.categories]
    start = str(d.get("start") or (docks[0] if docks else ""))
    if not start:
        raise r.fail(d, "the robot needs a 'start' (a piece of furniture), or a dock "
                     "(categories: [dock]) to start at")
    if start not in furniture:
        raise r.fail(d, f"the robot: start {start!r} is not a piece of furniture")
    return RobotSpec(start, r.number(d, "radius", "the robot", 0.25, 0),
                     r.number(d, "battery", "the robot", 100, 0, 100, zero=True),
                     r.number(d, "speed", "the robot", 1.0, 0))


def _listed(value: Any) -> list[Any]:
    """`value` if it is a list: rooms are checked before "doors: 5" is read."""
    return value if isinstance(value, list) else []


def _check_unique(r: _Reader, doc: Mapping[str, Any], things: tuple[Any, ...]) -> None:
    """No id twice: the second one is reported, at its own line."""
    seen: set[str] = set()
    for thing in things:
        if thing.id in seen:
            twice = [d for key in ("rooms", "doors", "openings", "furniture", "objects",
                                   "obstacles") for d in _listed(doc.get(key))
                     if isinstance(d, Mapping) and d.get("id") == thing.id]
            where = twice[1] if len(twice) > 1 else doc.get("user", doc)  # the user's id
            raise r.fail(where, f"the id {thing.id!r} is used twice")
        seen.add(thing.id)


# --- for the language layer ------------------------------------------------------


def entities(layout: Layout) -> list[Entity]:
    """Every nameable thing of the world, as the language layer grounds words against."""
    out: list[Entity] = []
    for room in layout.rooms:
        out.append(Entity(room.id, room.name, "room", room.aliases, (), room.id))
    for door in layout.doors:
        out.append(Entity(door.id, door.name, "door", door.aliases, ("openable",), door.between[0]))
    for f in layout.furniture:
        out.append(Entity(f.id, f.name, "furniture", f.aliases, f.categories, f.room))
    for o in layout.objects:
        aliases = o.aliases
        if o.colour and o.colour not in aliases:
            aliases = (*aliases, f"{o.colour} one")
        out.append(Entity(o.id, o.name, "object", aliases, o.categories,
                          o.room if o.known else None))
    for ob in layout.obstacles:
        out.append(Entity(ob.id, ob.name, "obstacle", ob.aliases, (), ob.room))
    u = layout.user
    out.append(Entity(u.id, u.name, "user", u.aliases, (), layout.furniture_by_id()[u.on].room))
    return out
