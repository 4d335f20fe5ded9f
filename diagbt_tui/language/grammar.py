"""The connective grammar as data: `skills/grammar.yaml` read into compiled rules.

Kept apart from the parser so a user can extend the grammar without code, and so
the parser, the grounding and the benchmark share one loaded copy.
"""

from __future__ import annotations

import re
from collections.abc import Mapping
from dataclasses import dataclass, field
from functools import lru_cache
from pathlib import Path
from typing import Any

import yaml

from diagbt_tui import paths
from diagbt_tui.errors import FileFormatError
from diagbt_tui.loading import yaml_error

OPS = frozenset(
    {"same", "sequence", "fallback", "parallel", "if", "unless", "if_else", "until",
     "wait_until", "while", "wait_while", "repeat", "retry", "timeout", "check", "explicit",
     "ensure", "shared_state", "for_time", "after_time", "each_thing", "join", "go_first",
     "go_check_each"}
)

_LIST_SPLIT = r"\s*(?:,\s*and|\band\b|,)\s*"


@dataclass(frozen=True)
class Rule:
    """One connective pattern: a regex with named groups and the op it builds."""

    name: str
    pattern: re.Pattern[str]
    op: str
    parts: tuple[str, ...] = ("a", "b")
    roles: frozenset[str] = frozenset({"do"})


@dataclass(frozen=True)
class Grammar:
    """Everything `skills/grammar.yaml` holds, compiled."""

    rules: tuple[Rule, ...]
    sentence_split: re.Pattern[str]
    sentence_joiners: tuple[str, ...]
    rewrites: tuple[tuple[re.Pattern[str], str], ...]
    numbers: Mapping[str, int]
    negations: tuple[str, ...]
    prohibitions: tuple[str, ...]
    antonyms: Mapping[str, str]
    check_fillers: tuple[str, ...]
    explicit_fillers: tuple[re.Pattern[str], ...]
    explicit_split: re.Pattern[str]
    explicit_types: Mapping[str, str]
    explicit_nested: re.Pattern[str] | None = None
    explicit_tail: re.Pattern[str] | None = None
    words: Mapping[str, tuple[str, ...]] = field(default_factory=dict)
    sentence_conditions: tuple[str, ...] = ()
    sentence_fillers: frozenset[str] = frozenset()  # "Thanks!" after a task: no sentence
    limits: Mapping[str, int] = field(default_factory=dict)
    grounding: Mapping[str, float] = field(default_factory=dict)
    #: "kitchen" alone: a thing of this kind named as a whole first step -> its skill
    bare_names: Mapping[str, str] = field(default_factory=dict)
    #: "open", "switched on" before a name -> the state asked for ("open", "on")
    state_words: Mapping[str, str] = field(default_factory=dict)
    #: a state -> the check that holds in it: "open" -> ("is_open", "target", True)
    state_checks: Mapping[str, tuple[str, str, bool]] = field(default_factory=dict)
    #: "check the stove": the state a check naming only a thing of a kind asks about
    #: ("device" -> "on"), read by `state_checks`; the first kind the thing has
    thing_states: Mapping[str, str] = field(default_factory=dict)
    #: "wait for the fridge to close": the state a change ends in ("close" -> "closed")
    changes: Mapping[str, str] = field(default_factory=dict)
    #: "make sure X is <state>": the step that brings <state> about ({thing} is X)
    ensure_steps: Mapping[str, str] = field(default_factory=dict)
    #: "X for 10 seconds": (pattern, replacement) that turn a step into its undoing
    undo_steps: tuple[tuple[re.Pattern[str], str], ...] = ()
    #: where a list of things or of steps is cut into items ("the keys, the book and the
    #: remote"; "switch on and off")
    list_split: re.Pattern[str] = re.compile(_LIST_SPLIT)

    def limit(self, key: str, default: int) -> int:
        return int(self.limits.get(key, default))

    def word_set(self, key: str) -> frozenset[str]:
        return frozenset(self.words.get(key, ()))

    def opposite(self, word: str, other: str) -> bool:
        """Whether one word is the other negated by a prefix ("lock" and "unlock"):
        such opposites embed close together and are spelled nearly alike."""
        return any(other == p + word or word == p + other
                   for p in self.word_set("negating_prefixes"))

    def room_step(self) -> tuple[str, str] | None:
        """The skill and parameter a room-only step uses to go to the room it names first
        (`words: room_step: [go_to, target]`), or None if the grammar gives none."""
        step = self.words.get("room_step", ())
        return (step[0], step[1]) if len(step) == 2 else None

    def wait_step(self) -> tuple[str, str] | None:
        """The skill and parameter "wait until ..." waits with (`words: wait_step: [wait,
        seconds]`), or None if the grammar gives none."""
        step = self.words.get("wait_step", ())
        return (step[0], step[1]) if len(step) == 2 else None

    def unit_seconds(self, word: str) -> int | None:
        """Seconds in one `word` of time ("s", "minute", "hrs"), None if it is no unit:
        the word lists `seconds`, `minutes` and `hours` say which word is which."""
        for key, seconds in (("seconds", 1), ("minutes", 60), ("hours", 3600)):
            if word in self.word_set(key):
                return seconds
        return 1 if word == "s" else None

    def undo_of(self, step: str) -> str | None:
        """The step that undoes `step` ("switch on the tv" -> "switch off the tv"), or None."""
        for pattern, replacement in self.undo_steps:
            if pattern.search(step):
                return pattern.sub(replacement, step, count=1)
        return None

    def number(self, word: str) -> int | None:
        """A count from a digit string or a number word, None if it is neither (or
        larger than the `max_number` limit: `number_problem` has refused it already)."""
        if word.isdigit():
            value = int(word) if len(word) <= 18 else None
            return value if value is not None and value <= self.max_number else None
        return self.numbers.get(word)

    @property
    def max_number(self) -> int:
        """The largest count or number of seconds an instruction may say (1,000,000)."""
        return self.limit("max_number", 1_000_000)

    def number_problem(self, text: str) -> str:
        """"negative_number" or "too_large_number" for a number no count or time can be
        ("repeat -5 times", "wait 1 followed by 309 zeros seconds"), else ""."""
        if _NEGATIVE.search(text):
            return "negative_number"
        for digits in _DIGITS.findall(text):
            if len(digits) > 18 or int(digits) > self.max_number:
                return "too_large_number"
        return ""


_NEGATIVE = re.compile(r"(?:^|[\s(,;:])[-\u2212]\s*\d")
_DIGITS = re.compile(r"\d+")


def default_grammar_path() -> Path:
    return paths.shipped_skills_dir() / "grammar.yaml"


@lru_cache(maxsize=8)
def load_grammar(path: str | None = None) -> Grammar:
    """Read and compile a grammar file (the shipped one by default); cached per path."""
    where = Path(path) if path else default_grammar_path()
    try:
        data = yaml.safe_load(where.read_text(encoding="utf-8"))
    except OSError as err:
        raise FileFormatError(where, f"cannot read: {err.strerror}") from None
    except yaml.YAMLError as err:
        raise yaml_error(where, err) from None
    if not isinstance(data, Mapping):
        raise FileFormatError(where, "a grammar file is a mapping with a `rules` list")
    return _compile(data, where)


def _yaml_words(value: Any) -> str:
    """YAML 1.1 reads a bare on/off/yes/no as a boolean; give the word back."""
    if value is True:
        return "on"
    if value is False:
        return "off"
    return str(value)


def _compile(data: Mapping[str, Any], where: Path) -> Grammar:
    rules = []
    for i, raw in enumerate(data.get("rules") or []):
        try:
            op = str(raw["op"])
            if op not in OPS:
                raise ValueError(f"unknown op {op!r}")
            rules.append(
                Rule(
                    name=str(raw.get("name", f"rule{i}")),
                    pattern=re.compile(_expand_words(str(raw["match"]), data)),
                    op=op,
                    parts=tuple(raw.get("parts") or ("a", "b")),
                    roles=frozenset(raw.get("roles") or ("do",)),
                )
            )
        except (KeyError, TypeError, ValueError, re.error) as err:
            raise FileFormatError(where, f"rule {i + 1}: {err}") from None
    rewrites = tuple(
        (re.compile(_word_pattern(str(k))), str(v)) for k, v in (data.get("rewrites") or {}).items()
    )
    return Grammar(
        rules=tuple(rules),
        sentence_split=re.compile(str(data.get("sentence_split", r"(?<=[.!?;])\s+"))),
        sentence_joiners=tuple(data.get("sentence_joiners") or ()),
        sentence_conditions=tuple(data.get("sentence_conditions") or ()),
        sentence_fillers=frozenset(str(w) for w in data.get("sentence_fillers") or ()),
        rewrites=rewrites,
        numbers={str(k): int(v) for k, v in (data.get("numbers") or {}).items()},
        negations=tuple(data.get("negations") or ()),
        prohibitions=tuple(str(p) for p in data.get("prohibitions") or ()),
        antonyms={_yaml_words(k): _yaml_words(v)
                  for k, v in (data.get("antonyms") or {}).items()},
        check_fillers=tuple(data.get("check_fillers") or ()),
        explicit_fillers=tuple(re.compile(p) for p in data.get("explicit_fillers") or ()),
        explicit_split=re.compile(str(data.get("explicit_split", r"\s*(?:,|\band\b)\s*"))),
        explicit_types={str(k): str(v) for k, v in (data.get("explicit_types") or {}).items()},
        explicit_nested=_optional_pattern(data.get("explicit_nested")),
        explicit_tail=_optional_pattern(data.get("explicit_tail")),
        words={str(k): tuple(_yaml_words(w) for w in v)
               for k, v in (data.get("words") or {}).items()},
        limits={str(k): int(v) for k, v in (data.get("limits") or {}).items()},
        grounding={str(k): float(v) for k, v in (data.get("grounding") or {}).items()},
        bare_names={str(k): str(v) for k, v in (data.get("bare_names") or {}).items()},
        state_words={_yaml_words(k): _yaml_words(v)
                     for k, v in (data.get("state_words") or {}).items()},
        state_checks={_yaml_words(k): (str(v[0]), str(v[1]), bool(v[2]))
                      for k, v in (data.get("state_checks") or {}).items()
                      if isinstance(v, list) and len(v) == 3},
        thing_states={str(k): _yaml_words(v) for k, v in (data.get("thing_states") or {}).items()},
        ensure_steps={_yaml_words(k): str(v) for k, v in (data.get("ensure_steps") or {}).items()},
        changes={_yaml_words(k): _yaml_words(v) for k, v in (data.get("changes") or {}).items()},
        undo_steps=tuple((re.compile(str(p)), str(r)) for p, r in data.get("undo_steps") or ()),
        list_split=re.compile(str(data.get("list_split", _LIST_SPLIT))),
    )


def _expand_words(pattern: str, data: Mapping[str, Any]) -> str:
    """`{words:verbs}` in a rule's pattern: the alternation of that word list, so a rule
    can say "a step starts with a verb" while the verbs stay a list in the same file."""

    def alternation(m: re.Match[str]) -> str:
        listed = (data.get("words") or {}).get(m.group(1))
        if not listed:
            raise ValueError(f"no word list {m.group(1)!r} for {m.group(0)}")
        words = sorted((_yaml_words(w) for w in listed), key=len, reverse=True)
        return "(?:" + "|".join(re.escape(w) for w in words) + ")"

    return re.sub(r"\{words:(\w+)\}", alternation, pattern)


def _optional_pattern(value: Any) -> re.Pattern[str] | None:
    return re.compile(str(value)) if value else None


def _word_pattern(word: str) -> str:
    """A rewrite key as a regex: whole word when it starts/ends with a letter."""
    escaped = re.escape(word)
    if word.startswith("'") or word.startswith("n'"):
        return r"(?<=[a-z])" + escaped + r"\b"  # a contraction's tail: "they're", "don't"
    head = r"\b" if word[:1].isalnum() else ""
    tail = r"\b" if word[-1:].isalnum() else ""
    return head + escaped + tail
