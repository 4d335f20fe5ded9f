"""What a grounder looks a clause up in, built from one skill list under one grammar.

The phrases every skill is said with (indexed by their first word), its patterns, the
texts its similarity row embeds and the verbs it is said with: all a function of the
skills and the grammar only, never of a clause, a world or a conversation. `shared`
builds it once for the same skills (the same objects) and grammar, so a command that
answers instruction after instruction, each in a fresh session, does not index the same
skills again for every one. Nothing in it changes after it is built; what a grounder
changes while it works (a pattern switched off after a timeout, the similarity matrix,
the lexical matches prefetched) stays in the grounder.

    index = SkillIndex.shared(store.all(), grammar, EMBEDDED_PER_SKILL)
    index is SkillIndex.shared(store.all(), grammar, EMBEDDED_PER_SKILL)   # True
"""

from __future__ import annotations

from collections.abc import Sequence

from diagbt_tui.language.grammar import Grammar
from diagbt_tui.language.references import tokens
from diagbt_tui.memory.patterns import SkillPattern, pattern_problem
from diagbt_tui.memory.skill import Skill

#: A phrase a skill is said with: the skill, the phrase, its words.
Phrase = tuple[Skill, str, list[str]]

#: (skill object ids, grammar id, embedded per skill) -> (skills, grammar, index); the
#: skills and grammar are kept so an id is never reused while its entry lives
_SHARED: dict[tuple[tuple[int, ...], int, int | None],
              tuple[tuple[Skill, ...], Grammar, SkillIndex]] = {}
_KEPT = 8


class SkillIndex:
    """The look-ups of one skill list under one grammar (read only once built)."""

    @classmethod
    def shared(cls, skills: Sequence[Skill], grammar: Grammar,
               embedded_per_skill: int | None) -> SkillIndex:
        """The index of these skills (the same objects, in the same order) under this
        grammar, built once; a changed memory (a skill taught, edited, forgotten) holds
        other objects and gets an index of its own. A few are kept."""
        listed = tuple(skills)
        key = (tuple(map(id, listed)), id(grammar), embedded_per_skill)
        found = _SHARED.get(key)
        if found is not None and found[1] is grammar and all(
                a is b for a, b in zip(found[0], listed, strict=True)):
            return found[2]
        index = cls(listed, grammar, embedded_per_skill)
        if len(_SHARED) >= _KEPT:
            _SHARED.pop(next(iter(_SHARED)))
        _SHARED[key] = (listed, grammar, index)
        return index

    def __init__(self, skills: Sequence[Skill], grammar: Grammar,
                 embedded_per_skill: int | None) -> None:
        """`embedded_per_skill`: how many of a skill's texts its similarity rows hold
        (None: all of them)."""
        self.skills: tuple[Skill, ...] = tuple(skills)
        self.particles = grammar.word_set("particles")
        self.phrases: list[Phrase] = [(s, p, tokens(p)) for s in self.skills
                                      for p in _phrases(s)]
        # phrases by their first word, then by the words after it: a clause looks up the
        # words that follow each of its words, so its cost does not grow with the number
        # of synonyms (50,000 starting with "tidy" are one look-up, not 50,000 tries)
        self.by_first: dict[str, dict[tuple[str, ...], list[Phrase]]] = {}
        # phrases ending in a particle, by first word and the words between: "turn X on"
        self.split: dict[str, dict[tuple[str, ...], list[Phrase]]] = {}
        for entry in self.phrases:
            ptoks = entry[2]
            if ptoks:
                self.by_first.setdefault(ptoks[0], {}).setdefault(
                    tuple(ptoks[1:]), []).append(entry)
            if len(ptoks) >= 2 and ptoks[-1] in self.particles:
                self.split.setdefault(ptoks[0], {}).setdefault(
                    tuple(ptoks[1:-1]), []).append(entry)
        self.rest_lengths = sorted({len(e[2]) - 1 for e in self.phrases if e[2]})
        self.split_lengths = sorted({len(e[2]) - 2 for e in self.phrases if len(e[2]) >= 2})
        self.order = {id(e): i for i, e in enumerate(self.phrases)}
        # words a phrase starts with, and verbs: never read as a name
        self.first_words = frozenset(self.by_first) | grammar.word_set("verbs")
        self.synonyms = {id(s): _lower(s.synonyms) for s in self.skills}
        self.by_name: dict[str, list[Skill]] = {}
        for s in self.skills:
            if "_" in s.name:  # a snake_case id written as such is the strongest evidence
                self.by_name.setdefault(s.name.lower(), []).append(s)
        # the patterns that compile and do not backtrack (a file's broken pattern was
        # reported on reading); a grounder searches with its own `fresh_patterns`
        self._patterns = [(s, SkillPattern.compile(p)) for s in self.skills
                          for p in s.patterns if not pattern_problem(p)]
        self.texts: list[str] = []
        self.owners: list[int] = []
        for i, s in enumerate(self.skills):
            for t in (s.texts() or [s.name.replace("_", " ")])[:embedded_per_skill]:
                self.texts.append(t)
                self.owners.append(i)
        # the words each skill is said with: a known verb none of them uses is no call of it
        # (known from the shipped skills: a taught "search whole house for" leaves "search
        # for the remote" to look_for)
        self.said_with = [{w for t in (*s.synonyms, *s.examples) for w in tokens(t)}
                          for s in self.skills]
        said = set().union(*(w for w, s in zip(self.said_with, self.skills, strict=True)
                             if not s.is_learned))
        self.verbs = {v for v in grammar.word_set("verbs") if v in said}


    def fresh_patterns(self) -> list[tuple[Skill, SkillPattern]]:
        """The patterns, compiled once, each in a wrapper of its own: one that times out is
        switched off for the grounder that searched with it, not for every later one."""
        return [(s, SkillPattern(p.pattern, p.compiled)) for s, p in self._patterns]


def _phrases(skill: Skill) -> list[str]:
    out = dict.fromkeys([*skill.synonyms, skill.name.replace("_", " "), skill.name])
    return [p.lower() for p in out if p and "X" not in p.split()]


def _lower(words: Sequence[str]) -> set[str]:
    return {w.lower() for w in words}
