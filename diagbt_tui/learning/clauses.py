"""Clause keys: an imperative read as its clauses and the connectors between them.

An imperative ("grab the parts, position them, and then assemble them") becomes its
clauses and a key of its connectors with the clauses as slots (`P & P & P`): connectors
that mean the same for a tree's shape share a class (`&`, `or`, `if`), the others
(`before`, `after`, `while`) stay as they are said, and modifiers that say how the
clauses combine ("at the same time") are markers at the end (`~par`). A clause rule's
tree template names the clauses as `$p<i>`; the templates here are the ones no teacher
gave: the clauses in the order said, and an initial DiaGBT rule's clause groups.
"""

from __future__ import annotations

import re
from typing import Any

#: Modifiers that say how clauses combine; kept in a clause key as markers.
MODIFIERS = (
    (r"\bat the same time( if necessary)?\b|\bsimultaneously\b|\bin parallel\b|\bconcurrently\b",
     "~par"),
    (r"\b(?:if|when|as) (?:necessary|needed|required)\b", "~ifnec"),
    (r"\bstep by step\b|\bone by one\b|\bin order\b|\bin sequence\b", "~seq"),
)
#: Clause connectors, longest first.
CONNECTORS = (
    r",?\s*and then\s+|,\s*then\s+|,\s*and\s+|,\s*or\s+|,\s*|;\s*|\.\s+|\s+then\s+|\s+and\s+"
    r"|\s+before\s+|\s+after\s+|\s+while\s+|\s+if\s+|\s+when\s+|\s+otherwise\s+|\s+or\s+"
    r"|\s+until\s+|\s+unless\s+"
)
_SPLIT_RE = re.compile(f"({CONNECTORS})")
#: "check if X" asks a question, it sets no condition: one clause, as "check whether X"
_EMBEDDED_IF_RE = re.compile(
    r"\b(check|checks|checking|determine|determines|verify|verifies|confirm|confirms|see|"
    r"detect|detects|inspect|inspects|test|tests|ask)\s+if\b"
)


def clauses_of(t: str) -> tuple[list[str], str]:
    """A sentence's clauses and its key (connectors and modifiers, clauses as P)."""
    markers: list[str] = []
    for pattern, marker in MODIFIERS:
        if re.search(pattern, t):
            markers.append(marker)
            t = re.sub(pattern, " ", t)
    t = _EMBEDDED_IF_RE.sub(r"\1 whether", t)
    t = re.sub(r"\s+", " ", t).strip(" ,.")
    parts = _SPLIT_RE.split(t)
    clauses: list[str] = []
    key: list[str] = []
    for i, part in enumerate(parts):
        if i % 2 == 0:
            part = part.strip(" ,.")
            if part:
                clauses.append(part)
                key.append("P")
        else:
            key.append(_connector_class(part))
    while key and key[-1] != "P":
        key.pop()
    while key and key[0] != "P":
        key.pop(0)
    return clauses, " ".join(key + markers)


#: Connectors that mean the same for a tree's shape, in one class each.
_CONNECTOR_CLASSES = (
    ("&", frozenset({",", ", and", ", and then", "and then", "then", ", then", "and", ";", "."})),
    ("or", frozenset({"or", ", or", "otherwise"})),
    ("if", frozenset({"if", "when", "unless", "until"})),
)


def _connector_class(part: str) -> str:
    word = re.sub(r"\s+", " ", part.strip()) or ","
    for name, members in _CONNECTOR_CLASSES:
        if word in members:
            return name
    return word  # before, after, while: they change the order or the shape


def plain_template(n: int, key: str, declared: str | None = None) -> Any:
    """The clauses in the order said: a sequence, or the declared controller, or a
    parallel when they happen "at the same time" (sep: 68 of 70 level-2 truths)."""
    slots = [f"$p{i}" for i in range(n)]
    kind = declared or ("parallel" if "~par" in key.split() else "sequence")
    return slots[0] if n == 1 else {"type": kind, "children": slots}


def is_modifier(group: str) -> bool:
    """A split rule's group that says how its clauses run ("if necessary", "at the same
    time"), or says nothing: no clause of its own."""
    g = group.strip().lower()
    return g.startswith(("if ", "when ", "at the same", "step by step", "assembly")) or not g


def split_template(intent: str, demo: str) -> Any:
    """The tree template of an initial DiaGBT rule: its clause groups in a sequence
    (a parallel when the rule says "at the same time")."""
    groups = [g for g in re.findall(r"\(([^()]*)\)", intent) if not is_modifier(g)]
    if not groups:
        return None
    kind = "parallel" if "same time" in (intent + demo) else "sequence"
    slots = [f"$p{i}" for i in range(len(groups))]
    return slots[0] if len(slots) == 1 else {"type": kind, "children": slots}


#: Words a clause can lose without saying another step ("first grab the required parts").
_GIST_DROP = frozenset({"the", "a", "an", "all", "any", "necessary", "required", "needed",
                        "first", "finally", "then", "next", "also", "please", "each", "every",
                        "them", "it", "they", "their", "its"})


def gist_of(clause: str) -> str:
    """A clause without articles, quantifiers and sequence adverbs: the key under which
    differently worded clauses share their taught leaves."""
    return " ".join(w for w in clause.split() if w not in _GIST_DROP)


def phrase_slots(template: Any) -> set[int]:
    """The clause slots (`$p<i>`) a tree template uses."""
    if isinstance(template, str):
        return {int(template[2:])} if template.startswith("$p") else set()
    if isinstance(template, dict) and "children" in template:
        return set().union(*(phrase_slots(c) for c in template["children"]))
    return set()
