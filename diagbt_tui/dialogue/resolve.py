"""Small pure helpers the session uses to read answers and expand quantifiers.

- `choose`: which option an answer means ("the red one", "red", "1", "the one on the table").
- `in_states`: the options in the state a question's words asked for ("the open door").
- `nearest_entities`: names close to an unknown word, by spelling (rapidfuzz) and meaning.
- `substitute` / `drop_clause`: rewrite the instruction with the answer, or without a step.
- `correction`: which argument "no, the blue one" / "I meant the bedroom" replaces.
- `rooms_in_order`: the rooms to search for a thing, current room first.
"""

from __future__ import annotations

import re
from collections.abc import Collection, Iterable, Mapping, Sequence
from typing import Any

import numpy as np

from diagbt_tui.bt.spec import ArgValue, Node
from diagbt_tui.dialogue.phrases import Phrases, normalise
from diagbt_tui.dialogue.world_access import DialogueWorld, distance_to
from diagbt_tui.language.encoder import Encoder
from diagbt_tui.language.entities import Entity
from diagbt_tui.language.references import SPELLING_FLOOR
from diagbt_tui.memory.semantics import Semantics

#: Cosine below which the nearest name by meaning is no guess worth offering ("glasses"
#: is 0.45 from the mugs, "toaster" 0.48 from the stove; "kettle" is 0.60 from the pot)
MEANING_FLOOR = 0.5
_ARTICLES = ("the ", "a ", "an ", "my ", "your ", "some ")
_FILLER = frozenset({"the", "a", "an", "one", "ones", "i", "mean", "meant", "no", "please",
                     "that", "this", "it", "is", "my", "want", "said", "oh", "sorry", "thing",
                     "too", "also", "as", "well"})
_ORDINALS = {"first": 1, "second": 2, "third": 3, "fourth": 4, "fifth": 5, "last": -1,
             "one": 1, "two": 2, "three": 3, "four": 4, "five": 5}
#: "no, the other one": the thing of the plan's kind that shares a name with it
_OTHER = "other"
_IN_PHRASE = re.compile(r"\b(?:the|a|an|my|your)\s+(?:\w+[\s-]+){0,2}$", re.IGNORECASE)
_WHERE = re.compile(r"\b(?:on|in|at|by|near|from|inside|under)\b\s+(?P<place>.+)$")


def strip_article(words: str) -> str:
    said = words.strip().strip("'\"").lower()
    for article in _ARTICLES:
        if said.startswith(article):
            return said[len(article):]
    return said


def choose(
    answer: str,
    options: Sequence[str],
    entities: Iterable[Entity],
    facts: Mapping[str, Any],
    phrases: Phrases | None = None,
    strict: bool = False,
) -> str | None:
    """The option `answer` picks, or None if it picks none (or several, or there are none)."""
    if not options:  # "I don't know anything called 'unicorn'. Say another name": no list
        return None
    said = normalise(answer)
    by_id = {e.id: e for e in entities}
    words = said.split()
    for word in words:
        if word.isdigit() and 1 <= int(word) <= len(options):
            return options[int(word) - 1]
    if len(words) <= 3:
        for word in words:
            if word in _ORDINALS and word != "one":
                index = _ORDINALS[word]
                return options[index - 1] if index > 0 else options[-1]
    place = _WHERE.search(said)
    if place:
        picked = _by_place(strip_article(place.group("place")), options, by_id, facts)
        if picked is not None:
            return picked
    tokens = [w for w in words if w not in _FILLER]
    if not tokens:
        return None
    scored = []
    for option in options:
        entity = by_id.get(option)
        names = " ".join(entity.words()) if entity else option.replace("_", " ")
        have = set(names.split())
        hits = sum(1 for t in tokens if t in have)
        scored.append((hits, option))
    best = max(h for h, _ in scored)
    winners = [o for h, o in scored if h == best]
    if best == 0 or len(winners) != 1:
        return None
    if strict and best < len(tokens):
        return None
    return winners[0]


def _by_place(place: str, options: Sequence[str], by_id: Mapping[str, Entity],
              facts: Mapping[str, Any]) -> str | None:
    where = facts.get("objects", {})
    hits = []
    for option in options:
        spot = where.get(option)
        entity = by_id.get(str(spot)) if spot else None
        names = entity.words() if entity else (str(spot).replace("_", " "),) if spot else ()
        if any(place == n or place in n.split() or n.endswith(place) for n in names):
            hits.append(option)
    return hits[0] if len(hits) == 1 else None


def nearest_entities(word: str, entities: Sequence[Entity], encoder: Encoder | None,
                     limit: int = 2, arg_type: str = "",
                     unlike: Collection[str] | None = None) -> list[str]:
    """Entity ids whose names are nearest `word`: one by spelling, one by meaning (when
    it is at least MEANING_FLOOR).

    With `arg_type` only the things that fit it are offered ("switch off the lamp" offers
    devices, not the cup), unless none does. `unlike`: `word` is a word of its own, no
    misspelling (the grammar's `not_plurals`), so only the meaning guess, and never one of
    these ids ("glasses" are no plural of the cup's "glass").
    """
    from rapidfuzz import fuzz, process

    from diagbt_tui.language.entities import fits

    pool = [e for e in entities if e.kind != "obstacle" and e.id not in (unlike or ())]
    if arg_type and arg_type != "any":
        pool = [e for e in pool if fits(e, arg_type)] or pool
    names = [(w, e.id) for e in pool for w in e.words()]
    if not names or not word:
        return []
    out: list[str] = []
    spelled = process.extractOne(word, [n for n, _ in names], scorer=fuzz.ratio)
    if spelled is not None and spelled[1] >= SPELLING_FLOOR and unlike is None:
        out.append(names[spelled[2]][1])
    if encoder is not None:
        vectors = np.asarray(encoder.encode([word] + [n for n, _ in names]))
        scores = vectors[1:] @ vectors[0]
        for index in np.argsort(-scores):
            if scores[index] < MEANING_FLOOR:
                break
            entity_id = names[int(index)][1]
            if entity_id not in out:
                out.append(entity_id)
                break
    return out[:limit]


def in_states(options: Sequence[str], states: Sequence[str],
              facts: Mapping[str, Any]) -> tuple[str, ...]:
    """The options the world shows in every state asked for ("the open door": the doors
    open now); all of them when none is, or when nothing was asked for."""
    fitting = tuple(o for o in options if all(_shows(o, s, facts) for s in states))
    return fitting if states and fitting else tuple(options)


def _shows(option: str, state: str, facts: Mapping[str, Any]) -> bool:
    return any((facts.get(section) or {}).get(option) == state
               for section in ("doors", "containers", "devices"))


def not_meant(option: str, means: Semantics, param: str,
              facts: Mapping[str, Any]) -> tuple[str, str] | None:
    """Why `option` cannot be meant as the `param` of a step declared `means`, as a phrase
    key and the state it is in; None when it can. A pick (`holds:`) of a thing the user
    has -> ("back_from_user", ""), of one the gripper holds -> ("already_holding", ""); a
    step that `sets:` a state the thing shows now -> ("already_state", "open")."""
    if means.holds == param:
        lies = (facts.get("objects") or {}).get(option)
        if lies == "user":
            return "back_from_user", ""
        if lies == "robot" or facts.get("holding") == option:
            return "already_holding", ""
    state = means.sets.get(param)
    if state is not None and _shows(option, state, facts):
        return "already_state", state
    return None


def substitute(request: str, about: str, replacement: str) -> str:
    """`request` with the words `about` replaced (the answer to a question about them).

    A bare noun inside a noun phrase takes the name without its article: "door" in "the
    open door" -> "the open kitchen door", not "the open the kitchen door".
    """
    if about:
        found = re.search(re.escape(about), request, flags=re.IGNORECASE)
        if found:
            if strip_article(about) == about.strip().lower() and _IN_PHRASE.search(
                    request[: found.start()]):
                replacement = strip_article(replacement)
            return request[: found.start()] + replacement + request[found.end():]
        bare = strip_article(about)
        found = re.search(rf"\b(?:the |a |an |my |your )?{re.escape(bare)}\b", request,
                          flags=re.IGNORECASE)
        if found:
            return request[: found.start()] + replacement + request[found.end():]
    return request


_CLAUSE_SPLIT = re.compile(r"\s*(?:,\s*(?:and\s+)?(?:then\s+)?|\band then\b|\bthen\b|\band\b|;)\s*")


def clauses(request: str) -> list[str]:
    """The clauses of an instruction, split at "and", "then" and commas."""
    return [p.strip() for p in _CLAUSE_SPLIT.split(request) if p and p.strip()]


def drop_clause(request: str, about: str) -> str:
    """`request` without the clause that names `about` ("no" to an unknown thing)."""
    parts = [p for p in _CLAUSE_SPLIT.split(request) if p and p.strip()]
    bare = strip_article(about)
    kept = [p for p in parts if bare not in p.lower()]
    return " and then ".join(kept)


def correction(rest: str, tree: Node, done: Iterable[str], entities: Sequence[Entity]
               ) -> tuple[ArgValue, str] | None:
    """(old value, new entity id) for "the blue one" / "the bedroom" in this tree."""
    finished = set(done)
    by_id = {e.id: e for e in entities}
    used: list[str] = []
    from diagbt_tui.bt.spec import iter_nodes

    for node_id, node in iter_nodes(tree):
        if node.is_leaf and node_id not in finished:
            for value in node.arg_map.values():
                if isinstance(value, str) and value in by_id and value not in used:
                    used.append(value)
    tokens = [w for w in normalise(rest).split() if w not in _FILLER]
    if not tokens or not used:
        return None
    if tokens[0] == _OTHER:
        return _the_other(tokens[1:], used, by_id, entities)
    said = " ".join(tokens)
    best: tuple[int, str, str] | None = None
    for old in used:
        old_entity = by_id[old]
        for entity in entities:
            if entity.id == old or entity.kind != old_entity.kind:
                continue
            names = set(" ".join(entity.words()).split())
            hits = sum(1 for t in tokens if t in names)
            if hits < len(tokens):
                continue
            shared = len(names & set(" ".join(old_entity.words()).split()))
            # "the cup" is the cup, not the red mug whose alias "red cup" also has "cup"
            exact = 5 if said in entity.words() else 0
            score = hits * 10 + exact + shared
            if best is None or score > best[0]:
                best = (score, old, entity.id)
    return (best[1], best[2]) if best else None


def _the_other(tokens: Sequence[str], used: Sequence[str], by_id: Mapping[str, Entity],
               entities: Sequence[Entity]) -> tuple[ArgValue, str] | None:
    """"the other one" (or "the other mug"): the first thing of the plan that shares a name
    with exactly one other thing of its kind ("mug": the red mug and the blue mug) and
    that one; None when no thing of the plan has just one such twin."""
    for old in used:
        names = set(by_id[old].words())
        twins = [e.id for e in entities if e.id != old and e.kind == by_id[old].kind
                 and names & set(e.words())
                 and all(t in " ".join(e.words()).split() for t in tokens)]
        if len(twins) == 1:
            return old, twins[0]
    return None


def rooms_in_order(rooms: Sequence[str], current: str | None,
                   world: DialogueWorld) -> list[str]:
    """The robot's room first, then the others nearest first (by path when the world can say)."""
    rest = [r for r in rooms if r != current]
    far = float("inf")

    def key(room: str) -> tuple[float, str]:
        distance = distance_to(world, room)
        return (distance if distance is not None else far, room)

    ordered = sorted(rest, key=key)
    first = [current] if current is not None and current in rooms else []
    return first + ordered

