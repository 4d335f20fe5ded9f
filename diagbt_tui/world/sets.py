"""The named sets a for_each goes over, listed from a world, in a fixed order.

    rooms                 the rooms, in world-file order
    doors                 the doors, in world-file order
    devices, containers   furniture of that category, in world-file order
    objects               the movable objects, in world-file order
    category:<name>       furniture, then objects, of category <name>, in file order
    things_at:<place>     the objects on or in furniture <place>, or lying in room
                          <place> (on its floor or on its furniture), in file order

The order is the file's so that the same world always gives the same loop, in our
engine and in a BT.CPP export (whose LoopString queue is this list written out).
"""

from __future__ import annotations

from collections.abc import Callable

from diagbt_tui.world.layout import Layout

#: The set names with no parameter, and what lists them.
PLAIN: dict[str, Callable[[Layout], tuple[str, ...]]] = {
    "rooms": lambda layout: tuple(r.id for r in layout.rooms),
    "doors": lambda layout: tuple(d.id for d in layout.doors),
    "devices": lambda layout: tuple(f.id for f in layout.furniture if "device" in f.categories),
    "containers": lambda layout: tuple(
        f.id for f in layout.furniture if "container" in f.categories),
    "objects": lambda layout: tuple(t.id for t in layout.objects),
}


def members(layout: Layout, location: Callable[[str], str], set_name: str) -> tuple[str, ...]:
    """The ids in `set_name`; `location(obj)` says where an object is now.
    LookupError naming the set when there is no such set or place."""
    name = set_name.strip()
    if name in PLAIN:
        return PLAIN[name](layout)
    kind, _, arg = name.partition(":")
    if kind == "category" and arg:
        return layout.with_category(arg)
    if kind == "things_at" and arg:
        return _things_at(layout, location, arg)
    known = ", ".join([*PLAIN, "category:<name>", "things_at:<place>"])
    raise LookupError(f"there is no set {set_name!r} (known: {known})")


def _things_at(layout: Layout, location: Callable[[str], str], place: str) -> tuple[str, ...]:
    rooms = {r.id for r in layout.rooms}
    furniture = {f.id: f.room for f in layout.furniture}
    if place not in rooms and place not in furniture:
        raise LookupError(f"there is no place {place!r} for things_at")
    out = []
    for thing in layout.objects:
        where = location(thing.id)
        if where == place or (place in rooms and furniture.get(where) == place):
            out.append(thing.id)
    return tuple(out)
