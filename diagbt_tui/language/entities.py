"""The things a sentence can name: what the world is made of, as words.

The world builds these from its file; the language layer grounds "the red mug" or
"the telly" against them. Pure data, so the core never imports the simulator.
"""

from __future__ import annotations

import re
from dataclasses import dataclass

#: Entity kinds. A `place` argument takes a room, furniture, an object or the user.
ENTITY_KINDS = frozenset({"room", "furniture", "object", "door", "obstacle", "user"})


@dataclass(frozen=True)
class Entity:
    """One nameable thing: `red_mug`, shown as "red mug", also called "mug"."""

    id: str
    name: str
    kind: str
    aliases: tuple[str, ...] = ()
    categories: tuple[str, ...] = ()  # e.g. ("container", "device") for the microwave
    room: str | None = None  # the room it is in, when fixed or known

    def words(self) -> tuple[str, ...]:
        """Every way to call it: the display name, its aliases and its id spelled out."""
        seen: dict[str, None] = {}
        for w in (self.name, *self.aliases, self.id.replace("_", " ")):
            seen.setdefault(w.lower(), None)
        return tuple(seen)


def kinds_of(arg_type: str) -> tuple[str, ...]:
    """The single types of a union: "door or container" (or "door|container") -> both."""
    return tuple(t for t in re.split(r"\s*\|\s*|\s+or\s+", arg_type.strip()) if t)


def fits(entity: Entity, arg_type: str) -> bool:
    """Whether `entity` can fill a parameter of `arg_type` (see memory.skill.ARG_TYPES).

    A union such as "door or container" takes what any of its types takes.
    """
    kinds = kinds_of(arg_type)
    if len(kinds) > 1:
        return any(_fits_one(entity, k) for k in kinds)
    return _fits_one(entity, arg_type)


def _fits_one(entity: Entity, arg_type: str) -> bool:
    if arg_type in ("any", "place"):
        return arg_type == "any" or entity.kind in ("room", "furniture", "object", "user", "door")
    if arg_type in ("room", "object", "door", "furniture"):
        return entity.kind == arg_type
    return arg_type in entity.categories  # a category: "device", "container", "plant"
