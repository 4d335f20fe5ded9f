"""What the user tells rather than asks, and what no plan can do: answered in words.

- a statement or a preference ("popcorn is preferred when watching movies", "I like my
  tea with milk") is acknowledged, never read as a task;
- a request to move furniture ("move the couch in front of the television") is refused
  with the reason: the robot carries things, not furniture.

The patterns are the phrase book's (`patterns: statement` and `patterns: moves_furniture`
in skills/dialogue.yaml); the furniture is the world's (entities of kind furniture).

    told("I like my tea with milk", phrases, entities)  # "Thanks, I'll keep that in mind..."
"""

from __future__ import annotations

import re
from collections.abc import Sequence

from diagbt_tui.dialogue.phrases import Phrases, normalise
from diagbt_tui.dialogue.wording import mentions
from diagbt_tui.language.entities import Entity


def told(text: str, phrases: Phrases, entities: Sequence[Entity]) -> str | None:
    """The robot's answer to a statement or to moving furniture, None for anything else."""
    said = normalise(text)
    furniture = _moved_furniture(said, phrases, entities)
    if furniture is not None:
        return phrases.say("cannot_move_furniture", thing=f"the {furniture.name}")
    if any(re.search(p, said) for p in phrases.patterns.get("request", ())):
        return None
    if any(re.search(p, said) for p in phrases.patterns.get("statement", ())):
        return phrases.say("statement_noted")
    return None


def _moved_furniture(said: str, phrases: Phrases,
                     entities: Sequence[Entity]) -> Entity | None:
    """The piece of furniture a moving verb takes as its object ("push the table"), if any:
    the first thing named right after the verb (and a determiner)."""
    low = said.lower()  # as `mentions` reads it
    if not any(w in low for e in entities if e.kind == "furniture" for w in e.words()):
        return None  # no furniture named: no need to find every name in the text
    for pattern in phrases.patterns.get("moves_furniture", ()):
        m = re.match(pattern, said)
        if m is None:
            continue
        found = [(s, end, e) for s, end, e in mentions(said, entities) if e.kind != "user"]
        first = found[0] if found else None
        if first is not None and first[0] <= m.end() < first[1] and first[2].kind == "furniture":
            return first[2]
    return None
