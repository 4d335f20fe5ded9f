"""What a clause names: the world's entities as words, and who "it" is.

`EntityIndex` knows every way an entity can be called (names, aliases, the id spelled
out, and a multi-word name's head noun: "the mug" fits red_mug and blue_mug, unless
that noun is a verb: "set" alone is no "tv set"; its plural or a quantifier means all of
them: "the doors", "every door"; a state word before a name is not part of it: "the open
door" is a door, asked for open);
`References` carries, through one instruction, the entities named so far, the
dialogue's last object and the answers to earlier questions. Pure data over
`Entity` records: the world itself is never imported.
"""

from __future__ import annotations

import functools
import re
from collections.abc import Mapping, Sequence
from dataclasses import dataclass, field, replace
from typing import TYPE_CHECKING

from diagbt_tui.language.entities import Entity
from diagbt_tui.language.grammar import Grammar

if TYPE_CHECKING:
    from diagbt_tui.bt.spec import ArgValue
    from diagbt_tui.memory.skill import Skill

_TOKEN = re.compile(r"[a-z0-9]+")
ENTITY_TYPES = frozenset({"room", "place", "furniture", "object", "device", "container", "door",
                          "any"})

#: Edit similarity (rapidfuzz `ratio`, 0-100) from which a name is offered as a misspelling:
#: a slip of the keys scores 85 or more ("keyz", "kitchn", "micowave"), a word of its own
#: less ("garage" 73 from the stove's "range", "cellar" 55, "laptop" 55)
SPELLING_FLOOR = 80


def _slip_score(word: str, name: str, **_: object) -> float:
    """rapidfuzz `ratio`, but two neighbouring letters swapped is a slip of the keys
    however short the word ("bwol" is 75 from "bowl" by ratio, under the floor)."""
    from rapidfuzz import fuzz
    from rapidfuzz.distance import OSA

    score = fuzz.ratio(word, name)
    if score < SPELLING_FLOOR and sorted(word) == sorted(name) and OSA.distance(word, name) == 1:
        return float(SPELLING_FLOOR)
    return float(score)


def tokens(text: str) -> list[str]:
    """The lower-cased word tokens: tokens("Go to the TV") == ["go", "to", "the", "tv"]."""
    return list(_tokens(text))


@functools.lru_cache(maxsize=8192)
def _tokens(text: str) -> tuple[str, ...]:
    return tuple(_TOKEN.findall(text.lower()))


#: EntityIndex.shared's indexes: (entities, id(grammar)) -> (grammar, index)
_SHARED: dict[tuple[tuple[Entity, ...], int], tuple[Grammar, EntityIndex]] = {}


@dataclass
class References:
    """Who "it" is: the entities named so far in this instruction, and the dialogue's."""

    history: list[str] = field(default_factory=list)
    last_object: str | None = None
    resolved: Mapping[str, str] = field(default_factory=dict)
    earlier: tuple[str, ...] = ()  # things of earlier turns, most recent first
    last_step: tuple[Skill, str] | None = None  # the previous step's skill and words
    last_args: tuple[tuple[str, ArgValue], ...] = ()  # and its arguments
    group: tuple[str, ...] = ()  # the things the last step was about, when several


@dataclass(frozen=True)
class Mention:
    start: int
    end: int
    ids: tuple[str, ...]
    words: str  # with its determiner: "the mug"
    pronoun: bool = False
    states: tuple[str, ...] = ()  # asked-for states: "the open door" -> ("open",)
    every: bool = False  # all that fit: "the doors", "all the mugs", "every door"


class EntityIndex:
    """Every way the world's entities can be named, as token sequences.

    Read-only once built; `EntityIndex.shared(entities, grammar)` gives one index per
    (entities, grammar), so each one-turn session of `diagbt say --file` does not build
    it again.
    """

    @classmethod
    def shared(cls, entities: Sequence[Entity], grammar: Grammar) -> EntityIndex:
        """The index of these entities under this grammar, built once (a few kept)."""
        key = (tuple(entities), id(grammar))
        found = _SHARED.get(key)
        if found is not None and found[0] is grammar:
            return found[1]
        index = cls(entities, grammar)
        if len(_SHARED) >= 8:
            _SHARED.pop(next(iter(_SHARED)))
        _SHARED[key] = (grammar, index)
        return index

    def __init__(self, entities: Sequence[Entity], grammar: Grammar) -> None:
        self.entities = {e.id: e for e in entities}
        self._order = {e.id: i for i, e in enumerate(entities)}
        self.determiners = grammar.word_set("determiners")
        self.pronouns = {tuple(p.split()) for p in grammar.word_set("pronouns")}
        self.robot_words = grammar.word_set("robot")
        self.quantifiers = grammar.word_set("quantifiers")
        self.everything = grammar.word_set("everything")
        self.states = {tuple(tokens(w)): state for w, state in grammar.state_words.items()}
        self.full: dict[tuple[str, ...], set[str]] = {}
        self.head: dict[str, set[str]] = {}
        preps = grammar.word_set("prepositions")
        verbs = grammar.word_set("verbs")  # "tv set": "set the cup down" names no tv
        for e in entities:
            for phrase in (*e.words(), e.id):
                toks = tokens(phrase)
                while len(toks) > 1 and toks[0] in self.determiners:
                    toks = toks[1:]
                if not toks or toks == ["you"] or set(toks) <= self.robot_words:
                    continue
                self.full.setdefault(tuple(toks), set()).add(e.id)
                head = _head_noun(toks, preps)
                if head is not None and head not in verbs:
                    self.head.setdefault(head, set()).add(e.id)
        # "every room" is every room, not only those whose names end in "room"
        self.kinds: dict[str, set[str]] = {}
        for e in entities:
            for kind in (e.kind, *e.categories):  # "all the devices" too
                if kind not in ("user", "object"):
                    self.kinds.setdefault(kind, set()).add(e.id)
        self.plural = self._plurals(grammar.word_set("not_plurals"))
        self.not_plural_of = self._plurals(grammar.word_set("not_plurals"), look_alike=True)
        self.max_len = max((len(k) for k in self.full), default=1)

    def _plurals(self, not_plurals: frozenset[str],
                 look_alike: bool = False) -> dict[str, set[str]]:
        """"doors" -> every door, "mugs" -> every mug: the plural of a head noun or of a
        one-word name, unless that plural is itself a name ("keys") or names something
        else (`not_plurals`: "glasses" are no glass). `look_alike`: only those others,
        "glasses" -> the cup (called "glass"), which no guess offers for them."""
        out: dict[str, set[str]] = {}
        nouns = {**{k[0]: ids for k, ids in self.full.items() if len(k) == 1}, **self.head,
                 **self.kinds}
        for noun, ids in nouns.items():
            many = plural_of(noun)
            if (many,) in self.full or many in self.head:
                continue
            if (many in not_plurals) == look_alike:
                out.setdefault(many, set()).update(ids)
        return out

    def distribute(self, text: str, verbs: frozenset[str] = frozenset()) -> str:
        """"the kitchen and bedroom doors" -> "the kitchen door and the bedroom door": a
        head noun said once after two names that each need it (both must name things);
        "the keys and remote" -> "the keys and the remote": a determiner said once before
        two names (the second starting with none of `verbs`, the words a step starts
        with: "go to the kitchen and dock" docks). `text` unchanged when nothing in it is
        such a pair. Done before parsing, which would split at the "and"."""
        text = self._shared_determiners(text, verbs)
        toks = tokens(text)
        for k, word in enumerate(toks):
            if word != "and":
                continue
            for la in (1, 2):
                for lb in (1, 2):
                    found = self._shared_head(toks, k, la, lb)
                    if found is not None:
                        a, b, noun, end = found
                        start = k - la
                        said = [*toks[:start], *a, noun, "and", "the", *b, noun, *toks[end:]]
                        return self.distribute(" ".join(said), verbs)
        return text

    def _shared_determiners(self, text: str, verbs: frozenset[str]) -> str:
        """The determiner of a name said again before a name listed after it (after "and"
        or a comma) that has none ("take the keys, remote and book to the couch"); the rest
        of `text` as it was (its commas too)."""
        spans = list(_TOKEN.finditer(text.lower()))
        toks = [m.group() for m in spans]
        named = {m.end: m for m in self.mentions(toks, frozenset())
                 if not m.pronoun and m.ids and toks[m.start] in self.determiners}
        skip = verbs | self.determiners | self.quantifiers
        for i in range(1, len(toks)):
            comma = "," in text[spans[i - 1].end():spans[i].start()]
            before = named.get(i if comma else i - 1)
            if before is None or (not comma and toks[i - 1] != "and") or toks[i] in skip:
                continue
            after = self._at(toks, i, frozenset(), i)
            if after is None or after.pronoun or any(
                    self.entities[e].kind == "user" for e in after.ids):
                continue
            at = spans[i].start()
            return self._shared_determiners(f"{text[:at]}{toks[before.start]} {text[at:]}", verbs)
        return text

    def _shared_head(self, toks: Sequence[str], k: int, la: int,
                     lb: int) -> tuple[list[str], list[str], str, int] | None:
        """Around the "and" at `k`: `la` words before it and `lb` after it (past a
        "the"), then a head noun or its plural, each pair naming a thing."""
        a = list(toks[max(0, k - la):k])
        after = k + 1 + (toks[k + 1:k + 2] == ["the"])
        b = list(toks[after:after + lb])
        if len(a) < la or len(b) < lb or after + lb >= len(toks):
            return None
        if any(w in self.determiners or w == "and" for w in (*a, *b)):
            return None
        said = toks[after + lb]
        for noun in self.head:
            if said in (noun, plural_of(noun)) and (*a, noun) in self.full \
                    and (*b, noun) in self.full:
                return a, b, noun, after + lb + 1
        return None

    def display(self, entity_id: str) -> str:
        e = self.entities.get(entity_id)
        if e is None:
            return entity_id.replace("_", " ")
        return e.name if e.kind == "user" else f"the {e.name}"

    def mentions(self, toks: Sequence[str], used: frozenset[int]) -> list[Mention]:
        """The entity references in `toks`, skipping the positions in `used`."""
        out: list[Mention] = []
        i = 0
        while i < len(toks):
            if i in used:
                i += 1
                continue
            j = i
            while j < len(toks) - 1 and j + 1 not in used and (
                    toks[j] in self.determiners or toks[j] in self.quantifiers):
                j += 1
            k, states = self._states_at(toks, j, used) if j != i else (j, ())
            m = self._at(toks, k, used, i) if j != i else None
            if m is None:
                states = ()
                m = self._at(toks, i, used, i)
            if m is None:
                i += 1
                continue
            every = m.every or any(t in self.quantifiers for t in toks[m.start:m.end])
            kind = self.kinds.get(toks[m.end - 1]) if every and m.end - m.start > 1 else None
            if kind and (toks[m.end - 1],) not in self.full:
                m = replace(m, ids=self._sorted(kind))
            out.append(replace(m, states=states, every=every and not m.pronoun))
            i = m.end
        return out

    def _states_at(self, toks: Sequence[str], i: int,
                   used: frozenset[int]) -> tuple[int, tuple[str, ...]]:
        """Past the state words at `i` ("the switched on tv"): where the name starts, and
        the states asked for; only when a name follows (else they are no adjectives)."""
        states: list[str] = []
        while True:
            for words, state in self.states.items():
                n = len(words)
                if tuple(toks[i:i + n]) == words and i + n < len(toks) and not any(
                        p in used for p in range(i, i + n + 1)):
                    states.append(state)
                    i += n
                    break
            else:
                return i, tuple(states)

    def _at(self, toks: Sequence[str], i: int, used: frozenset[int], det: int) -> Mention | None:
        for length in range(min(self.max_len, len(toks) - i), 0, -1):
            span = tuple(toks[i:i + length])
            if any(j in used for j in range(i, i + length)):
                continue
            words = " ".join(toks[det:i + length])
            if span in self.full:
                return Mention(det, i + length, self._sorted(self.full[span]), words)
            if span in self.pronouns and (i + length == len(toks) or length > 1
                                          or toks[i] not in ("this", "that")
                                          or toks[i + length] not in self.head):
                return Mention(det, i + length, (), words, pronoun=True)
            if length == 1 and span[0] in self.head:
                return Mention(det, i + 1, self._sorted(self.head[span[0]]), words)
            if length == 1 and span[0] in self.everything:  # each thing the step fits
                ids = {e.id for e in self.entities.values() if e.kind != "user"}
                return Mention(det, i + 1, self._sorted(ids), words, every=True)
            if length == 1 and span[0] in self.plural:
                return Mention(det, i + 1, self._sorted(self.plural[span[0]]), words,
                               every=True)
        return None

    def _sorted(self, ids: set[str]) -> tuple[str, ...]:
        return tuple(sorted(ids, key=lambda e: self._order.get(e, 0)))

    def near_names(self, word: str, limit: int = 3) -> tuple[str, ...]:
        """Entities whose names are spelled like `word` (for "did you mean ...?"), but
        never what `word` only looks like the plural of ("glasses": not the glass)."""
        from rapidfuzz import process

        choices = {" ".join(k): ids for k, ids in self.full.items()}
        found = process.extract(word, list(choices), scorer=_slip_score, limit=limit * 2)
        unlike = self.not_plural_of.get(word, set())
        out: list[str] = []
        for name, score, _ in found:
            for eid in sorted(choices[name]):
                if score >= SPELLING_FLOOR and eid not in out and eid not in unlike:
                    out.append(eid)
        return tuple(out[:limit])


def plural_of(noun: str) -> str:
    """The regular plural ("door" -> "doors", "glass" -> "glasses"): enough for the
    nouns a world names things by; an irregular one ("shelves") is an alias there."""
    if noun.endswith(("s", "x", "z", "ch", "sh")):
        return noun + "es"
    if noun.endswith("y") and noun[-2:-1] not in "aeiou":
        return noun[:-1] + "ies"
    return noun + "s"


def _head_noun(toks: list[str], prepositions: frozenset[str]) -> str | None:
    """The noun a multi-word name is about: "coffee table" -> table, "door to the
    kitchen" -> door; None for a one-word name (it is its own full match)."""
    for i, t in enumerate(toks):
        if i > 0 and t in prepositions:
            toks = toks[:i]
            break
    return toks[-1] if len(toks) > 1 else None
