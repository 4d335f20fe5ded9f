"""The words of a lesson's answers: steps split apart, "each room", "step N is ...".

    split_steps("go to each room and look for it, then pick it up")
    # ["go to each room and look for it", "pick it up"]
    quantifier("look for it in each room")   # ("look for it", True)
    step_fix("no, step 2 is go to the bedroom")   # StepFix(2, "go to the bedroom")
"""

from __future__ import annotations

import re
from dataclasses import dataclass

from diagbt_tui.dialogue.phrases import normalise

#: "it" in a step: the thing a step before named.
IT = re.compile(r"\b(?:it|them|that one)\b")
#: Words of a name that stand for the thing it is about, never part of the name.
PRONOUN_WORDS = frozenset({"it", "them", "one"})

_QUANTIFIED = [
    re.compile(r"^(?:go to|go into|visit|check|search|go through|look in|search in|drive to)\s+"
               r"(?:each|every|all(?: of)?(?: the)?)\s+rooms?"
               r"(?:\s*(?:,|and)\s*(?:then\s+)?(?P<body>.+))?$"),
    re.compile(r"^(?P<body>.+?)\s+in\s+(?:each|every|all(?: of)?(?: the)?)\s+rooms?$"),
]
#: "search every room for it": the each-room search for that thing.
_SEARCH_EACH = re.compile(
    r"^(?:search|check|look in|look through|look around|search in|go through)\s+"
    r"(?:each|every|all(?: of)?(?: the)?)\s+rooms?\s+for\s+(?P<thing>.+)$")
_STEP_SPLIT = re.compile(
    r"(?:[.;!?]+\s*|\s*,?\s*\b(?:and then|then|after that|afterwards|next|finally|first)\b,?\s*"
    r"|\s*,\s*(?=(?:and )?(?:if you (?:don't|do not|can't|cannot|couldn't)"
    r"|otherwise|if it's not)\b))"
)
_FIX = re.compile(r"^(?:no,?\s*)?step\s+(?P<n>\d+)\s+(?:is|should be|=|:)\s*(?P<text>.+)$")


@dataclass(frozen=True)
class StepFix:
    """"step 2 is go to the bedroom": the step's number (1-based) and its new words."""

    number: int
    text: str


def split_steps(text: str) -> list[str]:
    """"first go to each room and look for it, then pick it up" -> two steps."""
    parts = [p.strip(" ,") for p in _STEP_SPLIT.split(text.strip())]
    return [p for p in parts if p]


def quantifier(text: str) -> tuple[str, bool]:
    """The step without its "each room" quantifier, and whether it had one."""
    said = text.strip().lower().rstrip(".!")
    search = _SEARCH_EACH.fullmatch(said)
    if search:
        return f"look for {search.group('thing')}", True
    for pattern in _QUANTIFIED:
        found = pattern.fullmatch(said)
        if found:
            return (found.group("body") or "").strip(), True
    return text, False


def step_fix(text: str) -> StepFix | None:
    """The step a "no, step N is ..." answer replaces, and with what; None otherwise."""
    fix = _FIX.match(text.strip().lower().rstrip(".!")) or _FIX.match(normalise(text))
    return None if fix is None else StepFix(int(fix.group("n")), fix.group("text").strip())
