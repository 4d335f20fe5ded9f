"""Step 2 of Algorithm 1: ground each clause to a skill and fill its arguments.

Cheap evidence first: a skill's regex patterns, then its name and synonyms as word
sequences (verbs at the start of a step, condition phrases anywhere in a check; a
phrasal verb may be split: "turn the tv on"). Only when none matches is the clause
embedded (one encoder call) and compared with every skill's description, synonyms and
examples; below the threshold it is not understood (type B) instead of being mapped
to the nearest skill.

Arguments come from the entities the clause names: names and aliases, with articles
and possessives, or a head noun ("the mug" fits red_mug and blue_mug); a parameter's
type picks the kind of entity; "it"/"them" take the last entity named that fits. A
plural or quantified reference ("the doors", "all the doors") takes every entity that
fits: one step for each. A reference that fits several entities, or none, is never
guessed: it becomes a `Problem` the caller turns into a question (with the states it
asked for, "the open door", so the dialogue can pick by what the world shows).
"""

from __future__ import annotations

from collections.abc import Mapping, Sequence
from dataclasses import dataclass, replace
from typing import Any

import numpy as np

from diagbt_tui.bt.spec import ArgValue
from diagbt_tui.language.encoder import Encoder
from diagbt_tui.language.entities import Entity, fits, kinds_of
from diagbt_tui.language.grammar import Grammar
from diagbt_tui.language.parser import Clause
from diagbt_tui.language.references import (
    _TOKEN,
    ENTITY_TYPES,
    EntityIndex,
    Mention,
    References,
    tokens,
)
from diagbt_tui.language.skill_index import Phrase, SkillIndex
from diagbt_tui.memory.skill import Param, Skill, is_category_type

__all__ = ["ENTITY_TYPES", "EntityIndex", "Grounder", "Grounding", "Mention", "Problem",
           "References", "ground_clause", "tokens"]

#: A skill's `scope` -> the kinds of place its step goes to first when it names one:
#: `room` acts in the robot's room (look_for: "on the couch" goes to the couch first),
#: `here` just where the robot is (wait).
_GOES_FIRST = {"room": ("room", "furniture"), "here": ("room", "furniture", "door")}


@dataclass(frozen=True)
class Problem:
    """Why a clause cannot become a node yet: what to ask the user."""

    kind: str  # ambiguous | unknown_entity | missing_argument | not_understood | prohibition
    #          | not_on (a thing named after "next to": `about` is "next to the plate")
    #          | unknown_check (a condition no check skill reads: "when you leave")
    about: str  # the words concerned: "the mug", "find my phone"
    options: tuple[str, ...] = ()  # entity ids that fit (ambiguous) or come close
    skill: str = ""
    param: str = ""
    param_type: str = ""
    states: tuple[str, ...] = ()  # asked for with the words: "the open door" -> ("open",)


@dataclass(frozen=True)
class Grounding:
    """One reading of one clause: a skill with arguments, or a problem."""

    clause: Clause
    skill: Skill | None
    args: tuple[tuple[str, ArgValue], ...] = ()
    by: str = ""
    score: float = 0.0
    negated: bool = False
    negation: str = ""  # the words that negated a check ("not", "closed")
    problem: Problem | None = None
    mentioned: tuple[str, ...] = ()  # entity ids named, in order
    #: a room a room-only step names besides its arguments ("look for the keys in the
    #: kitchen"): the robot goes there first (see Combiner and `room_step` in the grammar)
    place: str = ""
    #: one argument list per thing when a step is about several ("close all the doors"):
    #: the step is done for each, in order; empty for a step about one thing
    each: tuple[tuple[tuple[str, ArgValue], ...], ...] = ()
    group: tuple[str, ...] = ()  # the things of `each`, for a "them" that follows
    #: the states the things of `each` were asked in ("the open doors"): a step is done
    #: only for a thing in them (see `state_checks` in the grammar)
    only: tuple[str, ...] = ()

    @property
    def ok(self) -> bool:
        return self.skill is not None and self.problem is None


@dataclass(frozen=True)
class _Several:
    """What "all the (open) doors" names: every thing that fits, and the states asked."""

    ids: tuple[str, ...]
    states: tuple[str, ...] = ()
    param: str = ""


@dataclass(frozen=True)
class _Match:
    skill: Skill
    phrase: str
    used: frozenset[int]
    rank: tuple[float, ...]
    by: str


#: The texts of one skill the similarity matrix embeds (its description, then synonyms,
#: then examples): a skill with 100,000 synonyms costs what one with 64 does to embed.
EMBEDDED_PER_SKILL = 64


class Grounder:
    """Maps clauses to skills over one skill list and one entity list."""

    def __init__(self, skills: Sequence[Skill], entities: Sequence[Entity], grammar: Grammar,
                 encoder: Encoder | None = None, naive: bool = False,
                 embedded_per_skill: int | None = EMBEDDED_PER_SKILL) -> None:
        """`embedded_per_skill`: how many of a skill's texts the similarity matrix holds
        (None: all, at a cost that grows with every synonym); the lexical match uses
        every synonym, through the index by first word, whatever this is."""
        self.skills = list(skills)
        self.grammar = grammar
        self.encoder = encoder
        self.naive = naive
        self.index = EntityIndex.shared(entities, grammar)
        self.threshold = float(grammar.grounding.get("similarity_threshold", 0.62))
        self.alt_margin = float(grammar.grounding.get("alternative_margin", 0.04))
        #: a reading by similarity must beat the best other skill by this much, unless
        #: its score reaches `sure_similarity` (docs/benchmarks.md: how it was measured)
        self.lookalike_margin = float(grammar.grounding.get("lookalike_margin", 0.0))
        self.sure = float(grammar.grounding.get("sure_similarity", 1.0))
        #: (clause words, best skill, its score, the next other skill's score), each time
        #: similarity decides: what `diagbt bench household` measures the margin on
        self.similarity_seen: list[tuple[str, str, float, float]] = []
        self.particles = grammar.word_set("particles")
        self.stop = grammar.word_set("stop") | self.index.determiners
        self.not_on = grammar.word_set("not_on")
        self.prepositions = grammar.word_set("prepositions")
        # the look-ups over the skills, built once for the same skills (skill_index.py)
        shared = SkillIndex.shared(self.skills, grammar, embedded_per_skill)
        self._phrases = shared.phrases
        self._by_first = shared.by_first
        self._split = shared.split
        self._rest_lengths = shared.rest_lengths
        self._split_lengths = shared.split_lengths
        self._order = shared.order
        self._first_words = shared.first_words
        self._synonyms = shared.synonyms
        self._by_name = shared.by_name
        self._patterns = shared.fresh_patterns()
        self._texts = shared.texts
        self._owners = shared.owners
        self._said_with = shared.said_with
        self.verbs = shared.verbs
        self._matrix: np.ndarray | None = None
        self._memo: dict[tuple[str, str], list[_Match]] = {}  # prefetch's lexical matches
        self.encoder_calls = 0

    def distribute(self, text: str) -> str:
        """`EntityIndex.distribute`, a word a skill's phrase starts with never read as a name
        ("go to the kitchen and dock": dock is charge)."""
        return self.index.distribute(text, self._first_words)

    # --- the entry point ---------------------------------------------------------------
    def ground_clause(self, clause: Clause, refs: References | None = None,
                      following: Sequence[Clause] = ()) -> list[Grounding]:
        """Readings of `clause`, best first; each either ok or carrying a problem.

        `refs` is updated with the entities the best reading names. `following` are the
        steps said after it in the same sequence: a step that is only its verb takes the
        thing they name ("open and close the fridge", see `_shared_object`).
        """
        refs = refs if refs is not None else References()
        toks = tokens(clause.text)
        negated, negation = False, ""
        if clause.role == "check":
            toks, negated, negation = self._negation(toks)
        if clause.role == "do" and self._prohibition(toks):
            return [Grounding(clause, None, problem=Problem("prohibition", clause.text))]
        matches = self._memo.pop((clause.text, clause.role), None)
        if matches is None:
            matches = self._lexical(toks, clause)
        readings = self._by_tiers(clause, toks, matches, refs, negated, negation)
        if not readings and clause.role == "check":
            readings = self._thing_state(clause, toks, refs, negated, negation)
        inside: list[Grounding] = []
        if clause.role == "do" and readings and all(
                r.skill is not None and r.skill.kind == "condition" for r in readings) and not any(
                m.rank[0] for m in matches if m.skill.kind == "condition"):
            # "look in the bedroom for the book": a step is no check named in its middle
            # when its words read as a step by similarity (a search there)
            inside, readings = readings, []
        # "switch the tv on and then off (again)": the step before, the other way
        bare = self._only_particles(toks) and refs.last_step is not None and any(
            t in self.particles for t in tokens(refs.last_step[1]))
        elided = not readings and refs.last_step is not None and (
            bare or self._bare_reference(toks, clause))
        if elided:  # ellipsis: "open the bathroom door and the bedroom door"
            readings = self._ellipsis(clause, toks, refs)
        elif not readings and refs.last_step is None and self._bare_reference(toks, clause):
            readings = self._bare_name(clause, toks, refs)  # "kitchen": go there
        if not readings or all(_only_missing(r) for r in readings):
            similar = self._by_similarity(clause, toks, refs, negated, negation)
            if any(r.ok for r in similar) or not readings:
                readings = similar
        if inside and not any(r.ok for r in readings):
            readings = inside  # "go near the window": no step by similarity either
        readings = self._in_scope(clause, toks, readings)
        if clause.role == "check" and readings and all(
                (_only_missing(r) and r.skill is not None and r.skill.kind != "condition")
                or (r.problem is not None and r.problem.kind == "not_understood")
                for r in readings):  # "when you leave": no check, nor a step it lacks
            readings = [Grounding(clause, None, problem=Problem("unknown_check", clause.text))]
        ok = [r for r in readings if r.ok]
        chosen = ok or _best_problems(readings)
        if following and chosen and _only_missing(chosen[0]):
            shared = self._shared_object(clause, toks, chosen[0], following, refs)
            chosen = [shared] if shared is not None else chosen
        if chosen and chosen[0].mentioned:
            refs.history.extend(chosen[0].mentioned)
            refs.group = chosen[0].group  # "close the doors and lock them": each door
        if chosen and chosen[0].ok and clause.role == "do" and chosen[0].skill is not None:
            # a step that borrowed the verb passes on the words that have it
            words = refs.last_step[1] if elided and refs.last_step is not None else clause.text
            refs.last_step, refs.last_args = (chosen[0].skill, words), chosen[0].args
        return chosen

    def _bare_name(self, clause: Clause, toks: list[str], refs: References) -> list[Grounding]:
        """A first step that only names one thing of a kind the grammar's
        `bare_names` lists ("kitchen" alone: a room) is that kind's skill
        (go_to): the name alone has no verb to compare by similarity ("kitchen" scored
        0.73 with leave_room's "leave the kitchen"). [] for any other thing."""
        mentions = self.index.mentions(toks, frozenset())
        if len(mentions) != 1 or mentions[0].pronoun:
            return []
        kinds = {self.index.entities[i].kind for i in mentions[0].ids}
        names = self.grammar.bare_names
        wanted = {names[k] for k in kinds if k in names}
        if len(kinds) != 1 or len(wanted) != 1:
            return []
        skill = next((s for s in self.skills if s.name in wanted), None)
        if skill is None:
            return []
        kind = next(iter(kinds))
        reading = self._fill(clause, toks, skill, frozenset(), f"a {kind} named alone",
                             1.0, refs, False, "")
        return [reading] if reading.ok or reading.problem is not None else []

    def _thing_state(self, clause: Clause, toks: list[str], refs: References, negated: bool,
                     negation: str) -> list[Grounding]:
        """"check the stove": a check that only names one thing asks for the state a thing
        of its kind has (the grammar's `thing_states`: a device is on, a door open); none
        for any other words, or a thing of no such kind."""
        mentions = self.index.mentions(toks, frozenset())
        covered = {i for m in mentions for i in range(m.start, m.end)}
        if (len(mentions) != 1 or len(mentions[0].ids) != 1 or mentions[0].pronoun
                or any(i not in covered and t not in self.stop for i, t in enumerate(toks))):
            return []
        entity = self.index.entities[mentions[0].ids[0]]
        kinds = [k for k in self.grammar.thing_states if k in (entity.kind, *entity.categories)]
        check = self.grammar.state_checks.get(self.grammar.thing_states[kinds[0]]) if kinds \
            else None
        skill = next((s for s in self.skills if check and s.name == check[0]), None)
        if check is None or skill is None:
            return []
        reading = self._fill(clause, toks, skill, frozenset(), f"the state of a {kinds[0]}",
                             1.0, refs, negated != (not check[2]), negation)
        return [reading] if reading.ok else []

    def _ellipsis(self, clause: Clause, toks: list[str], refs: References) -> list[Grounding]:
        """A step that only names things takes the previous step's verb; with a particle
        of its own ("switch the stove off and the tv on") the verb is read with it. What it
        does not name it takes from the previous step too ("take the keys to the couch and
        the remote": to the couch), once each thing it names has its place in the step."""
        assert refs.last_step is not None
        skill, words = refs.last_step
        before = tokens(words)
        verb = before[:1]
        if verb and any(t in self.particles for t in toks):
            said = [*verb, *toks]
            if self._only_particles(toks):  # the same thing, the other way
                said = [t for t in before if t not in self.particles] + [
                    t for t in toks if t in self.particles]
            for m in sorted(self._lexical(said, clause), key=lambda m: m.rank, reverse=True):
                reading = self._fill(clause, said, m.skill, m.used,
                                     f"the verb of '{words}' with '{toks[-1]}' ({m.skill.name})",
                                     1.0, refs, False, "")
                if reading.ok:
                    return [reading]
        reading = self._fill(clause, toks, skill, frozenset(), f"the verb of '{words}' "
                             f"({skill.name})", 1.0, refs, False, "", dict(refs.last_args))
        if reading.problem is not None and reading.problem.kind == "missing_argument":
            # said with its verb: "I can't open the bed", not "I can't the bed"
            first = min((m.start for m in self.index.mentions(before, frozenset())),
                        default=len(before))
            about = " ".join([*before[:first], *toks])
            reading = replace(reading, problem=replace(reading.problem, about=about))
        return [reading]

    def _shared_object(self, clause: Clause, toks: list[str], reading: Grounding,
                       following: Sequence[Clause], refs: References) -> Grounding | None:
        """"open and close the fridge", "pick up and bring me the keys": a step that is
        only its verb takes the first thing the next step names that fits the parameter it
        lacks (passing over steps that are only verbs too: "open, close and open the
        fridge"). None when the step is more than its verb, or nothing there fits ("open
        and go to the kitchen" still asks what to open)."""
        p, skill = reading.problem, reading.skill
        if clause.role != "do" or p is None or skill is None:
            return None
        param = next((q for q in skill.params if q.name == p.param), None)
        verb = self._verb_only(clause, toks, skill)
        if param is None or param.type in ("text", "number") or verb is None:
            return None
        ptype = self._param_type(param)
        for step in following:
            after = tokens(step.text)
            if step.role != "do" or self._verb_only(step, after) is not None:
                continue
            thing = next((m for m in self.index.mentions(after, frozenset()) if m.pronoun or any(
                fits(self.index.entities[e], ptype) for e in m.ids)), None)
            if thing is None:
                return None
            shared = self._fill(clause, [*toks, *after[thing.start:thing.end]], skill, verb.used,
                                f"{verb.by}, the thing from '{step.text}'", 1.0, refs, False, "")
            return None if _only_missing(shared) else shared
        return None

    def _verb_only(self, clause: Clause, toks: list[str], skill: Skill | None = None
                   ) -> _Match | None:
        """The verb (of `skill`) a step is all of, but for particles and stop words
        ("pick up", "opening", "switch on"); None if the step names anything, "it" too."""
        for m in sorted(self._lexical(toks, clause), key=lambda m: m.rank, reverse=True):
            if (skill is None or m.skill is skill) and not self.index.mentions(toks, m.used) \
                    and all(i in m.used or t in self.stop or t in self.particles
                            for i, t in enumerate(toks)):
                return m
        return None

    def _only_particles(self, toks: Sequence[str]) -> bool:
        """"off", "off again": a particle and nothing of content."""
        return any(t in self.particles for t in toks) and all(
            t in self.particles or t in self.stop for t in toks)

    def _in_scope(self, clause: Clause, toks: Sequence[str],
                  readings: list[Grounding]) -> list[Grounding]:
        """Drop readings by a room-only skill (`scope: room`) when the step reaches beyond.

        "look everywhere for the keys" is not "look for the keys" (turn around here):
        read that way the robot would silently do less than asked; with no other
        reading the step is not understood and the robot asks to be taught.
        """
        text = " " + " ".join(toks) + " "
        if not any(f" {w} " in text for w in self.grammar.words.get("beyond_room", ())):
            return readings
        kept = [r for r in readings if r.skill is None or r.skill.scope != "room"]
        if len(kept) == len(readings):
            return readings
        return kept or [Grounding(clause, None, problem=Problem("not_understood", clause.text))]

    def _prohibition(self, toks: Sequence[str]) -> bool:
        """"do not go to the kitchen": a step must not become its opposite (or itself)."""
        text = " ".join(toks) + " "
        return any(text.startswith(p + " ") for p in self.grammar.prohibitions)

    def _bare_reference(self, toks: Sequence[str], clause: Clause) -> bool:
        """A step that only names things: it borrows the previous step's verb."""
        if clause.role != "do" or not toks:
            return False
        mentions = self.index.mentions(toks, frozenset())
        covered = {i for m in mentions for i in range(m.start, m.end)}
        rest = [t for i, t in enumerate(toks) if i not in covered and t not in self.stop]
        if toks[0] in self.index.determiners and toks[0] not in ("this", "that"):
            return True  # "..., and the unicorn": a thing, named or not
        return bool(mentions) and not rest and not all(m.pronoun for m in mentions)

    def _by_tiers(self, clause: Clause, toks: list[str], matches: list[_Match],
                  refs: References, negated: bool, negation: str) -> list[Grounding]:
        """Readings of the strongest tier of matches that names fitting things.

        A tier whose readings only miss an argument (no entity of the right type at
        all) gives way to the next tier; an ambiguous or unknown reference does not.
        When every reading misses one, the first that took the most of what was said
        asks ("leave the cup": where to put it, not which room to leave).
        """
        tiers: dict[tuple[float, ...], dict[str, _Match]] = {}
        for m in sorted(matches, key=lambda m: m.rank, reverse=True):
            tiers.setdefault(m.rank[:3], {}).setdefault(m.skill.name, m)
        first: list[Grounding] = []
        missing: list[tuple[int, Grounding]] = []  # how many named things fit, the reading
        for per_skill in tiers.values():
            if first and clause.role == "do" and all(
                    m.skill.kind == "condition" for m in per_skill.values()):
                # "put them down in the kitchen" with no "them" yet: a step that starts
                # as an action is asked about, not read as the check "in the kitchen"
                continue
            readings = [self._fill(clause, toks, m.skill, m.used, m.by, 1.0, refs, negated,
                                   negation) for m in per_skill.values()]
            first = first or readings
            if not all(_only_missing(r) for r in readings):
                return readings
            missing += [(self._fitting(m.skill, toks, m.used), r)
                        for m, r in zip(per_skill.values(), readings, strict=True)]
        most = max((n for n, _ in missing), default=0)
        if first and all(n < most for n, r in missing if r in first):
            return [next(r for n, r in missing if n == most)]
        return first

    def _fitting(self, skill: Skill, toks: list[str], used: frozenset[int]) -> int:
        """How many of the things a clause names fit a parameter of `skill`."""
        types = [self._param_type(p) for p in skill.params]
        return sum(any(fits(self.index.entities[e], t) for e in m.ids for t in types)
                   for m in self.index.mentions(toks, used) if not m.pronoun)

    # --- lexical evidence --------------------------------------------------------------
    def _lexical(self, toks: list[str], clause: Clause) -> list[_Match]:
        out: list[_Match] = []
        text = " ".join(toks)
        for skill, pattern in self._patterns:
            m = pattern.search(clause.text) or pattern.search(text)
            if m and (clause.role != "check" or skill.kind == "condition"):
                used = _positions_of(text, m.span())
                rank = (1.0, 1.5, _kind_fit(skill, clause.role), _learned(skill))
                out.append(_Match(skill, m.group(0), used, rank, f"pattern '{pattern.pattern}' "
                                  f"of {skill.name}"))
        head = clause.text.split(" ", 1)[0].strip(",.;:")
        for skill in self._by_name.get(head, ()):
            if clause.role != "check" or skill.kind == "condition":
                rank = (2.0, 99.0, _kind_fit(skill, clause.role), _learned(skill))
                out.append(_Match(skill, head, frozenset(range(len(tokens(head)))), rank,
                                  f"name {skill.name}"))
        for skill, phrase, ptoks in self._candidates(toks):
            found = self._find(toks, ptoks, skill, clause.role)
            if found is None:
                continue
            used, at_start = found
            used = frozenset(i for i in used if (toks[i],) not in self.index.pronouns)
            start = 1.0 if at_start else 0.0
            fit = _kind_fit(skill, clause.role)
            rank = ((float(len(ptoks)), start, fit, _learned(skill)) if clause.role == "check"
                    else (start, float(len(ptoks)), fit, _learned(skill)))
            what = "synonym" if phrase in self._synonyms.get(id(skill), ()) else "name"
            out.append(_Match(skill, phrase, used, rank, f"{what} '{phrase}' of {skill.name}"))
        if clause.role == "check":
            conditions = [m for m in out if m.skill.kind == "condition"]
            out = conditions or out
        return out

    def _candidates(self, toks: Sequence[str]) -> list[Phrase]:
        """The phrases that occur in the clause from one of its words (the first word in
        its base form, the rest as said), and the particle phrases split around their
        object at its start; `_find` decides which of them hold where they must."""
        seen: set[int] = set()
        out: list[Phrase] = []

        def add(entries: Sequence[Phrase]) -> None:
            for entry in entries:
                if id(entry) not in seen:
                    seen.add(id(entry))
                    out.append(entry)

        for i, tok in enumerate(toks):
            for base in _bases(tok):
                rests = self._by_first.get(base)
                for n in self._rest_lengths if rests else ():
                    if i + 1 + n <= len(toks):
                        add(rests.get(tuple(toks[i + 1:i + 1 + n]), ()))  # type: ignore[union-attr]
                splits = self._split.get(base) if i == 0 else None
                for n in self._split_lengths if splits else ():
                    add(splits.get(tuple(toks[1:1 + n]), ()))  # type: ignore[union-attr]
        out.sort(key=lambda e: self._order[id(e)])
        return out

    def _find(self, toks: list[str], ptoks: list[str], skill: Skill,
              role: str) -> tuple[frozenset[int], bool] | None:
        n = len(ptoks)
        anywhere = skill.kind == "condition" or role == "check"
        starts = range(len(toks) - n + 1) if anywhere else range(min(1, len(toks) - n + 1))
        for i in starts:
            if _verb_eq(toks[i], ptoks[0]) and toks[i + 1:i + n] == ptoks[1:]:
                return frozenset(range(i, i + n)), i == 0
        if not anywhere and n >= 2 and ptoks[-1] in self.particles and len(toks) > n:
            # a split phrasal verb: "turn the tv on"; not when the verb already has its
            # particle ("switch off the switched on tv" does not switch it on)
            if _verb_eq(toks[0], ptoks[0]) and toks[1:n - 1] == ptoks[1:-1] and \
                    toks[n - 1] not in self.particles:
                for j in range(n - 1, len(toks)):
                    if toks[j] == ptoks[-1]:
                        return frozenset([*range(n - 1), j]), True
        return None

    def _negation(self, toks: list[str]) -> tuple[list[str], bool, str]:
        negated = False
        words: list[str] = []
        text = " " + " ".join(toks) + " "
        for neg in self.grammar.negations:
            if f" {neg} " in text:
                text = text.replace(f" {neg} ", " ", 1)
                negated, words = not negated, [*words, neg]
        out = []
        for t in text.split():
            if t in self.grammar.antonyms:
                negated, words = not negated, [*words, t]
                out.append(self.grammar.antonyms[t])
            else:
                out.append(t)
        return out, negated, " ".join(words)

    # --- similarity ----------------------------------------------------------------------
    def _by_similarity(self, clause: Clause, toks: list[str], refs: References, negated: bool,
                       negation: str) -> list[Grounding]:
        not_understood = Grounding(clause, None, problem=Problem("not_understood", clause.text))
        if self.encoder is None or not self._texts or not toks:
            return [not_understood]
        matrix = self._skill_matrix()
        vec = self.encoder.encode([self.similarity_text(toks)])[0]
        self.encoder_calls += 1
        sims = matrix @ vec
        best: dict[int, tuple[float, int]] = {}
        for row, owner in enumerate(self._owners):
            skill = self.skills[owner]
            if clause.role == "check" and skill.kind != "condition":
                continue
            if self.grammar.opposite(toks[0], self._texts[row].split(" ", 1)[0]):
                continue  # "lock" is not "unlock", however near they embed
            if self._other_verb(toks[0], owner):
                continue  # "turn around" is not "steer around", "move" not "wait"
            if skill.is_learned and not self._says_learned(toks, skill):
                continue  # "clean the mug" is no reading of a taught "tidy up"
            if sims[row] > best.get(owner, (-2.0, 0))[0]:
                best[owner] = (float(sims[row]), row)
        ranked = sorted(best.items(), key=lambda kv: -kv[1][0])
        if ranked:
            second = ranked[1][1][0] if len(ranked) > 1 else 0.0
            self.similarity_seen.append((" ".join(toks), self.skills[ranked[0][0]].name,
                                         ranked[0][1][0], second))
        if ranked and self._lookalike(ranked[0][1][0],
                                      ranked[1][1][0] if len(ranked) > 1 else 0.0):
            return [Grounding(clause, None, score=ranked[0][1][0],
                              problem=Problem("not_understood", clause.text))]
        if not ranked or ranked[0][1][0] < self.threshold:
            score = ranked[0][1][0] if ranked else 0.0
            return [Grounding(clause, None, score=score,
                              problem=Problem("not_understood", clause.text))]
        top = ranked[0][1][0]
        out = []
        for owner, (score, row) in ranked[:3]:
            if score < max(self.threshold, top - self.alt_margin):
                break
            skill = self.skills[owner]
            by = f"similar to '{self._texts[row]}' ({skill.name})"
            out.append(self._fill(clause, toks, skill, frozenset(), by, round(score, 3), refs,
                                  negated, negation))
        return out

    def _lookalike(self, top: float, second: float) -> bool:
        """Whether the best reading by similarity only looks like the clause: over the
        threshold but not clearly above the next skill (and short of sure)."""
        return self.threshold <= top < self.sure and top - second < self.lookalike_margin

    def _says_learned(self, toks: Sequence[str], skill: Skill) -> bool:
        """Whether a clause says a learned skill by its own words: the verb phrase of
        one of its texts (name, synonyms, examples; without the things they name and
        stop words) starts the clause's, and each of its other words is in the clause:
        "make a coffee" says `make_coffee`, "clean the mug" does not say `tidy_up`."""
        said = self._verb_words(toks)
        if not said:
            return False
        for text in (skill.name.replace("_", " "), *skill.synonyms, *skill.examples):
            own = self._verb_words(tokens(text))
            if own and _verb_eq(said[0], own[0]) and set(own[1:]) <= set(said[1:]):
                return True
        return False

    def _verb_words(self, toks: Sequence[str]) -> list[str]:
        """A clause's words without the things it names and stop words."""
        covered = {i for m in self.index.mentions(list(toks), frozenset())
                   for i in range(m.start, m.end)}
        return [t for i, t in enumerate(toks) if i not in covered and t not in self.stop]

    def _other_verb(self, said: str, owner: int) -> bool:
        """Whether `said` is a verb the grammar knows (`words: verbs`) that other skills
        are said with and this one never is: "turn around" embeds near avoid_obstacle's
        "steer around", but "turn" is switch_on's; such a reading is a guess."""
        words = self._said_with[owner]
        return bool(words) and said in self.verbs and not any(_verb_eq(said, w) for w in words)

    def prefetch(self, clauses: Sequence[Clause]) -> None:
        """Embed, in one batch, every clause that no pattern or synonym covers.

        The caching encoder then answers `_by_similarity` from memory: one forward
        pass per instruction however many clauses need similarity.
        """
        if self.encoder is None or self.naive or not self._texts:
            return
        texts: list[str] = []
        self._memo.clear()
        for clause in clauses:
            toks = tokens(clause.text)
            if clause.role == "check":
                toks = self._negation(toks)[0]
            if clause.role == "do" and self._prohibition(toks):
                continue
            matches = self._lexical(toks, clause)
            self._memo[(clause.text, clause.role)] = matches
            if toks and not matches and not self._bare_reference(toks, clause):
                texts.append(self.similarity_text(toks))
        if texts:
            self._skill_matrix()
            self.encoder.encode(texts)

    def nearest_skill(self, text: str) -> tuple[str, float]:
        """The skill whose texts are most similar to `text` as given, and the cosine."""
        if self.encoder is None or not self._texts:
            return "", 0.0
        sims = self._skill_matrix() @ self.encoder.encode([text])[0]
        row = int(np.argmax(sims))
        return self.skills[self._owners[row]].name, float(sims[row])

    def similarity_text(self, toks: Sequence[str]) -> str:
        """The clause as it is embedded: its words without the things it names.

        "stroll over to the bathroom" is compared as "stroll over to": the entity
        words otherwise dominate the similarity ("clean the kitchen" scores 0.74 with
        go_to's "go to the kitchen", "clean" only 0.53; measured, see the tests).
        """
        covered = {i for m in self.index.mentions(toks, frozenset())
                   for i in range(m.start, m.end)}
        kept = [t for i, t in enumerate(toks) if i not in covered]
        return _embed_text(kept if kept else list(toks))

    def _skill_matrix(self) -> np.ndarray:
        assert self.encoder is not None
        if self._matrix is None or self.naive:
            self._matrix = self.encoder.encode(self._texts)
            self.encoder_calls += 1
        return self._matrix

    def warm(self) -> None:
        """Embed the skill texts now (a UI calls this while the user types)."""
        if self.encoder is not None and self._texts:
            self._skill_matrix()

    # --- arguments -----------------------------------------------------------------------
    def _fill(self, clause: Clause, toks: list[str], skill: Skill, used: frozenset[int], by: str,
              score: float, refs: References, negated: bool, negation: str,
              defaults: Mapping[str, ArgValue] | None = None) -> Grounding:
        """The reading of `clause` by `skill`; a parameter nothing fills takes its value
        from `defaults` when every thing the clause names has found its parameter."""
        mentions = self.index.mentions(toks, used)
        taken: set[int] = set()
        args: dict[str, ArgValue] = {}
        named: list[str] = []
        several: _Several | None = None  # "all the doors": the first such parameter
        base = dict(clause=clause, skill=skill, by=by, score=score, negated=negated,
                    negation=negation)
        for param in skill.params:
            if param.type == "text":
                rest = [t for i, t in enumerate(toks) if i not in used]
                if not rest:
                    return Grounding(**base, problem=_missing(skill, param, clause))  # type: ignore[arg-type]
                args[param.name] = " ".join(rest)
                continue
            if param.type == "number":
                value = self._number(toks, used)
                if value is None:
                    stay = self._stay_at(skill, mentions, refs, base)
                    return stay or Grounding(**base, problem=_missing(skill, param, clause))  # type: ignore[arg-type]
                args[param.name] = value
                continue
            before = set(taken)
            got = self._entity_for(param, mentions, taken, refs, named, skill, clause)
            beside = self._beside(param, [mentions[k] for k in taken - before], toks)
            if beside:
                return Grounding(**base, problem=Problem("not_on", beside, skill=skill.name,  # type: ignore[arg-type]
                                                         param=param.name))
            if (isinstance(got, Problem) and got.kind == "missing_argument" and defaults
                    and param.name in defaults and len(taken) == len(mentions)):
                got = str(defaults[param.name])
            if isinstance(got, Problem):
                return Grounding(**base, problem=got)  # type: ignore[arg-type]
            if isinstance(got, _Several):
                several = several or replace(got, param=param.name)
                got = got.ids[-1]
            args[param.name] = got
            named.append(got)
        place = self._place(skill, mentions, taken, refs)
        if isinstance(place, Problem):
            return Grounding(**base, problem=place)  # type: ignore[arg-type]
        itself = _onto_itself(skill, args)
        if itself is not None:  # "put it under the faucet": never place(pot, pot)
            return Grounding(**base, problem=_missing(skill, itself, clause))  # type: ignore[arg-type]
        if self._stray_object(skill, toks, mentions, taken):  # "tidy up the kitchen"
            return Grounding(**base, problem=Problem("not_understood", clause.text))  # type: ignore[arg-type]
        group = several.ids if several is not None else ()
        each = () if several is None else tuple(
            tuple((k, one if k == several.param else v) for k, v in args.items())
            for one in several.ids)
        return Grounding(**base, args=tuple(args.items()),  # type: ignore[arg-type]
                         mentioned=tuple(named) + ((place,) if place else ()), place=place,
                         each=each, group=group,
                         only=several.states if several is not None else ())

    def _stray_object(self, skill: Skill, toks: Sequence[str], mentions: list[Mention],
                      taken: set[int]) -> str:
        """The words of a thing a clause names as the object of a learned skill that the
        skill neither takes nor is named with, or "": "tidy up the kitchen" is no call of
        a taught `tidy_up()`, nor of `tidy_up_the_living_room()`. A thing after a
        preposition says where or for whom ("make coffee in the kitchen") and may stay."""
        if not skill.is_learned:
            return ""
        own = {e for text in (skill.name.replace("_", " "), *skill.synonyms, *skill.examples)
               for m in self.index.mentions(tokens(text), frozenset()) for e in m.ids}
        for k, mention in enumerate(mentions):
            after = toks[mention.start - 1] if mention.start > 0 else ""
            if k in taken or mention.pronoun or set(mention.ids) & own or (
                    after in self.prepositions):
                continue
            return mention.words
        return ""

    def _beside(self, param: Param, took: list[Mention], toks: Sequence[str]) -> str:
        """The words ("next to the plate") when a parameter that takes a thing itself (not
        a place near it) got it after words that say near it (`words: not_on`), else "":
        "put the cup next to the plate" is no placing on the plate; the robot says so."""
        if self._param_type(param) in ("place", "any") or not took:
            return ""
        said = " ".join(toks[:took[0].start])
        near = next((w for w in self.not_on if said == w or said.endswith(" " + w)), "")
        return " ".join([near, *toks[took[0].start:took[0].end]]) if near else ""

    def _stay_at(self, skill: Skill, mentions: list[Mention], refs: References,
                 base: Mapping[str, Any]) -> Grounding | None:
        """"wait by the couch": a step of a skill that acts where the robot is (`scope:
        here`) with no time said but a place is staying there: going there is all it asks
        (the robot stays where a plan leaves it); the `room_step` to that place. None when
        it names no place (then it asks how long); a question when the place is ambiguous."""
        step = self.grammar.room_step()
        goes = next((s for s in self.skills if step and s.name == step[0]), None)
        if skill.scope != "here" or step is None or goes is None:
            return None
        place = self._place(skill, mentions, set(), refs)
        if isinstance(place, Problem):
            return Grounding(**base, problem=place)
        if not place:
            return None
        return Grounding(**{**base, "skill": goes, "by": f"{base['by']}, no time said: "
                            f"staying at a place is going there ({goes.name})"},
                         args=((step[1], place),), mentioned=(place,))

    def _place(self, skill: Skill, mentions: list[Mention], taken: set[int],
               refs: References) -> str | Problem:
        """The one place a step of a skill that acts where the robot is names and no
        argument took, read as where to go first: a room for a room-only skill ("look for
        the keys in the kitchen"), any place the robot stays at for `scope: here` ("wait
        on the couch for 2 minutes"). One mention that fits several places ("wait by the
        door") is asked about, not dropped: the step would wait in the wrong place; but
        several rooms ("in the room", "in this room") mean the one the robot is in."""
        kinds = _GOES_FIRST.get(skill.scope, ())
        if not kinds or self.grammar.room_step() is None:
            return ""
        fits_each = [(m, [e for e in m.ids if self.index.entities[e].kind in kinds])
                     for k, m in enumerate(mentions) if k not in taken and not m.pronoun]
        fits_each = [(m, ids) for m, ids in fits_each if ids]
        places = {e for _, ids in fits_each for e in ids}
        # "by the couch in the living room": the couch (a room around a place it names)
        inner = {e for e in places if self.index.entities[e].room in places}
        if inner and len(fits_each) > 1:
            places -= {self.index.entities[e].room for e in inner}
            fits_each = [(m, ids) for m, ids in fits_each if set(ids) & places]
        if len(places) == 1:
            return places.pop()
        if len(fits_each) != 1:
            return ""
        mention, ids = fits_each[0]
        if all(self.index.entities[e].kind == "room" for e in ids):
            return ""
        chosen = _resolved(refs.resolved, mention.words, ids)
        if chosen is not None:
            return chosen
        return Problem("ambiguous", mention.words, tuple(ids), skill.name, "place", "place",
                       mention.states)

    def _entity_for(self, param: Param, mentions: list[Mention], taken: set[int],
                    refs: References, named: list[str], skill: Skill,
                    clause: Clause) -> str | _Several | Problem:
        """The entity (or, for "all the doors", the entities) `param` takes, or why not."""
        ptype = self._param_type(param)
        for k, m in enumerate(mentions):
            if k in taken:
                continue
            if m.pronoun:
                group = self._group(m, ptype, refs)
                if group:
                    taken.add(k)
                    return _Several(group)
                target = refs.resolved.get(m.words) or self._antecedent(ptype, refs, named)
                if target is not None:
                    taken.add(k)
                    return target
                continue
            fitting = [e for e in m.ids if fits(self.index.entities[e], ptype)]
            if not fitting:
                continue
            taken.add(k)
            if len(fitting) == 1:
                return fitting[0]
            chosen = _resolved(refs.resolved, m.words, fitting)
            if chosen is not None:
                return chosen
            if m.every:  # doors last: "close everything" shuts none it must pass again
                doors_last = sorted(fitting, key=lambda e: self.index.entities[e].kind == "door")
                return _Several(tuple(doors_last), m.states)
            return Problem("ambiguous", m.words, tuple(fitting), skill.name, param.name, ptype,
                           m.states)
        unknown = self._unknown_phrase(clause, mentions, taken)
        if not unknown and (user := self._user_place(clause, ptype)):
            return user
        if unknown:
            chosen = refs.resolved.get(unknown) or refs.resolved.get(_strip_det(unknown, self))
            if chosen in self.index.entities:
                return chosen
            return Problem("unknown_entity", unknown,
                           self.index.near_names(_strip_det(unknown, self)), skill.name,
                           param.name, ptype)
        return _missing(skill, param, clause, ptype)

    def _group(self, m: Mention, ptype: str, refs: References) -> tuple[str, ...]:
        """"them" after a step about several things ("if the doors are open close them"):
        all of those that fit; empty for any other pronoun or none."""
        if m.words not in self.grammar.word_set("plural_pronouns") or m.words in refs.resolved:
            return ()
        fitting = tuple(e for e in refs.group if fits(self.index.entities[e], ptype))
        return fitting if len(fitting) > 1 else ()

    def _user_place(self, clause: Clause, ptype: str) -> str | None:
        """The user, for a place the step leaves unsaid but says is theirs: "come back",
        "come here" (the grammar's `user_place` words); None if the type cannot take them."""
        if not self.grammar.word_set("user_place") & set(tokens(clause.text)):
            return None
        users = [e for e in self.index.entities.values() if e.kind == "user" and fits(e, ptype)]
        return users[0].id if len(users) == 1 else None

    @staticmethod
    def _param_type(param: Param) -> str:
        """The kinds a parameter takes: its type, or a union ("door|container")."""
        kinds = kinds_of(param.type)
        return param.type if kinds and all(k in ENTITY_TYPES or is_category_type(k)
                                           for k in kinds) else "any"

    def _antecedent(self, ptype: str, refs: References, named: list[str]) -> str | None:
        """Who "it" is: the last thing named that fits, but never a thing the same step
        already names ("put the apple in it" is not the apple in the apple)."""
        def fitting(eid: str | None) -> bool:
            e = self.index.entities.get(eid or "")
            return e is not None and e.kind != "user" and eid not in named and fits(e, ptype)

        for eid in reversed(refs.history):
            if fitting(eid):
                return eid
        # "turn it off": the tv of the turn before; "go to the fridge", "put the cup in it"
        earlier = next((eid for eid in refs.earlier if fitting(eid)), None)
        return earlier or (refs.last_object if fitting(refs.last_object) else None)

    def _unknown_phrase(self, clause: Clause, mentions: list[Mention], taken: set[int]) -> str:
        """Content words no entity claims, with their determiner: "the unicorn"."""
        toks = tokens(clause.text)
        covered = {i for m in mentions for i in range(m.start, m.end)}
        for i, t in enumerate(toks):
            if t in self.index.determiners and i + 1 < len(toks):
                words: list[str] = []
                for j in range(i + 1, len(toks)):
                    if j in covered or toks[j] in self.stop:
                        break
                    words.append(toks[j])
                if words:
                    return " ".join([t, *words])
        return ""

    def _number(self, toks: list[str], used: frozenset[int]) -> int | None:
        for i, t in enumerate(toks):
            if i in used:
                continue
            unit = toks[i + 1] if i + 1 < len(toks) else ""
            per = self.grammar.unit_seconds(unit) if unit != "s" else None
            # "a" is a number only before a unit: "wait a minute", not "wait a bit"
            value = self.grammar.number(t) if t not in ("a", "an") or per else None
            if value is not None:
                return value * (per or 1)
        return None


def _embed_text(toks: Sequence[str], limit: int = 32) -> str:
    """What a clause is embedded as: its words, at most `limit` of them."""
    return " ".join(toks[:limit])


def _bases(token: str) -> set[str]:
    """The words `token` may inflect (the inverse of `_verb_eq`)."""
    out = {token}
    if token.endswith("s"):
        out |= {token[:-1], token[:-2]}
    if token.endswith("ing") and len(token) > 4:
        out |= {token[:-3], token[:-3] + "e", token[:-4]}
    return out


def _verb_eq(token: str, word: str) -> bool:
    """`looking` = `look`, `gets` = `get`, `moving` = `move`, `getting` = `get`."""
    if token == word:
        return True
    if len(word) < 2:
        return False
    return token in (word + "s", word + "es", word + "ing", word[:-1] + "ing",
                     word + word[-1] + "ing")


def _kind_fit(skill: Skill, role: str) -> float:
    is_condition = skill.kind == "condition"
    return 1.0 if is_condition == (role == "check") else 0.0


def _learned(skill: Skill) -> float:
    return 1.0 if skill.kind == "skill" else 0.0


def _positions_of(text: str, span: tuple[int, int]) -> frozenset[int]:
    """Token positions of `text` inside a character span."""
    out, pos = set(), 0
    for i, m in enumerate(_TOKEN.finditer(text)):
        pos = m.start()
        if span[0] <= pos < span[1]:
            out.add(i)
    return frozenset(out)


def _resolved(resolved: Mapping[str, str], words: str, fitting: list[str]) -> str | None:
    for key in (words, " ".join(words.split()[1:])):
        value = resolved.get(key)
        if value in fitting:
            return value
    return None


def _strip_det(words: str, grounder: Grounder) -> str:
    parts = words.split()
    while parts and parts[0] in grounder.index.determiners:
        parts = parts[1:]
    return " ".join(parts)


def _missing(skill: Skill, param: Param, clause: Clause, ptype: str = "") -> Problem:
    """A parameter no named thing can fill; its type is said in words ("door or container")."""
    return Problem("missing_argument", clause.text, (), skill.name, param.name,
                   " or ".join(kinds_of(ptype or param.type)))


def _onto_itself(skill: Skill, args: Mapping[str, Any]) -> Param | None:
    """The later of two parameters given the same thing (a thing put on itself, poured
    into itself), None when every argument is its own."""
    seen: set[str] = set()
    for param in skill.params:
        value = args.get(param.name)
        if isinstance(value, str) and value in seen:
            return param
        if isinstance(value, str):
            seen.add(value)
    return None


def _only_missing(g: Grounding) -> bool:
    return g.problem is not None and g.problem.kind == "missing_argument"


def _best_problems(readings: list[Grounding]) -> list[Grounding]:
    """When no reading is clean, the most useful problem first (ask before giving up)."""
    order = {"ambiguous": 0, "unknown_entity": 1, "missing_argument": 2, "not_on": 3,
             "not_understood": 3, "prohibition": 4}
    return sorted(readings, key=lambda r: order.get(r.problem.kind if r.problem else "", 9))[:1]


def ground_clause(clause: Clause, skills: Sequence[Skill], entities: Sequence[Entity],
                  encoder: Encoder | None = None, refs: References | None = None,
                  grammar: Grammar | None = None) -> list[Grounding]:
    """One clause grounded without keeping a Grounder (tests, one-off tools); an
    Understander keeps its Grounder so the skill texts are embedded once."""
    from diagbt_tui.language.grammar import load_grammar

    grounder = Grounder(skills, entities, grammar or load_grammar(), encoder)
    return grounder.ground_clause(clause, refs)
