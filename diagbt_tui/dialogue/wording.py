"""A request's words: the things it names, and the request as the robot says it back.

    mentions("bring me the red mug", entities)   # [(6, 8, <user>), (13, 20, <red_mug>)]
    you_form("find my phone")                    # "find your phone"
"""

from __future__ import annotations

import re
from collections.abc import Sequence

from diagbt_tui.language.entities import Entity

_PRONOUNS = {"my": "your", "me": "you", "i": "you", "mine": "yours", "myself": "yourself"}


def you_form(text: str) -> str:
    """"find my phone" as the robot says it back: "find your phone"."""
    return " ".join(_PRONOUNS.get(w, w) for w in text.strip().rstrip(".!?").split())


def mentions(text: str, entities: Sequence[Entity]) -> list[tuple[int, int, Entity]]:
    """Entities named in `text` (longest names first, no overlaps), as (start, end, entity)."""
    said = text.lower()
    found: list[tuple[int, int, Entity]] = []
    words = sorted(((w, e) for e in entities for w in e.words()), key=lambda p: -len(p[0]))
    for word, entity in words:
        for m in re.finditer(rf"\b{re.escape(word)}\b", said):
            if all(m.end() <= s or m.start() >= e for s, e, _ in found):
                found.append((m.start(), m.end(), entity))
    return sorted(found, key=lambda t: t[0])
