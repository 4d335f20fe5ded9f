"""The things at a place, and "everything on the kitchen table" said as those things.

The grounder knows names, not where things lie; the session, which has the world's
facts, first says the request with the things there now named, so "everything" means
only what lies at that place: "bring me everything on the kitchen table" is read as
"bring me the red mug and the cup".
"""

from __future__ import annotations

import re
from collections.abc import Mapping, Sequence
from typing import Any

from diagbt_tui.dialogue.phrases import join_words
from diagbt_tui.dialogue.speech import PlanSpeaker
from diagbt_tui.dialogue.wording import mentions
from diagbt_tui.language.entities import Entity

PLACE_KINDS = ("furniture", "room")


def room_of(place: str | None, entities: Sequence[Entity]) -> str | None:
    """The room a place is in (a room is its own); None for no place or one in no room."""
    at = next((e for e in entities if e.id == place), None)
    return None if at is None else at.id if at.kind == "room" else at.room


def room_now(thing: str, entities: Sequence[Entity], facts: Mapping[str, Any]) -> str | None:
    """The room an object lies in now, by the place it lies on or in (an object's room in
    `entities` may be the one it started in); None when the robot does not know, holds it
    or handed it over."""
    lies = (facts.get("objects") or {}).get(thing)
    if not facts.get("known", {}).get(thing, True) or lies in (None, "robot", "user"):
        return None
    return room_of(lies, entities)


def things_at(place: Entity, entities: Sequence[Entity], facts: Mapping[str, Any]) -> list[str]:
    """The objects the robot knows to be on or in `place` (a room: anywhere in it now, not
    held by the robot or the user), in the world's order."""
    where = facts["objects"]
    return [e.id for e in entities if e.kind == "object"
            and facts["known"].get(e.id, True)
            and (where.get(e.id) == place.id
                 or (place.kind == "room" and room_now(e.id, entities, facts) == place.id))]


def everything_at(request: str, quantifiers: Sequence[str], entities: Sequence[Entity],
                  facts: Mapping[str, Any], speaker: PlanSpeaker,
                  ) -> tuple[str, Entity | None] | None:
    """`request` with "everything on <place>" replaced by the things there ("the red mug
    and the cup"), and None for the place; ("", place) when nothing is there; None when
    the request says no such thing or names no place right after it."""
    if not quantifiers:
        return None
    words = "|".join(re.escape(q) for q in sorted(quantifiers, key=len, reverse=True))
    m = re.search(rf"\b(?:{words}) (?:that is |that's |which is )?(?:on|in|inside|at|from|off) ",
                  request)
    if m is None:
        return None
    after = mentions(request[m.end():], entities)
    if not after or after[0][0] > len("the ") or after[0][2].kind not in PLACE_KINDS:
        return None
    _, end, place = after[0]
    there = things_at(place, entities, facts)
    if not there:
        return "", place
    named = join_words([speaker.the(t) for t in there])
    return request[:m.start()] + named + request[m.end() + end:], None
