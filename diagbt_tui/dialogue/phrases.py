"""Everything the robot says, from `skills/dialogue.yaml` (data, not code).

A phrase is a `str.format` template filled with display names. Missing phrases or
placeholders are a file error at load time, so a typo never reaches a user mid-task.
"""

from __future__ import annotations

import re
import string
from collections.abc import Iterable, Mapping, Sequence
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import yaml

from diagbt_tui import paths
from diagbt_tui.errors import FileFormatError
from diagbt_tui.language.templates import Agreement

_PUNCT = re.compile(r"[^\w' ]+")


class WordsLoader(yaml.SafeLoader):
    """A SafeLoader for conversation data: "yes", "no", "on", "off" stay words."""


WordsLoader.yaml_implicit_resolvers = {
    key: [(tag, regexp) for tag, regexp in resolvers if tag != "tag:yaml.org,2002:bool"]
    for key, resolvers in yaml.SafeLoader.yaml_implicit_resolvers.items()
}
WordsLoader.add_implicit_resolver(
    "tag:yaml.org,2002:bool", re.compile(r"^(?:true|True|TRUE|false|False|FALSE)$"),
    list("tTfF"))


def normalise(text: str) -> str:
    """Lower case, punctuation dropped, single spaces: how answers are compared."""
    return " ".join(_PUNCT.sub(" ", text.lower().replace("’", "'")).split())


def name_of(names: Mapping[str, str], entity_id: str) -> str:
    """An entity as words put back into a request: "the red mug" for red_mug (its id
    when `names` lacks it)."""
    return f"the {names.get(entity_id, entity_id)}"


@dataclass(frozen=True)
class Phrases:
    """The robot's phrase book: templates, ability list, and answer words."""

    templates: Mapping[str, str]
    abilities: tuple[str, ...] = ()
    words: Mapping[str, frozenset[str]] = field(default_factory=dict)
    steps: Mapping[str, str] = field(default_factory=dict)
    learn_first: tuple[str, ...] = ()
    #: a condition said as a state: (when it holds, when it does not)
    states: Mapping[str, tuple[str, str]] = field(default_factory=dict)
    #: "the keys are", not "the keys is" (the `agreement` section)
    agreement: Agreement = field(default_factory=lambda: Agreement({"is": "are"}))
    #: regular expressions over a normalised message, by what they find (`patterns`)
    patterns: Mapping[str, tuple[str, ...]] = field(default_factory=dict)

    def say(self, key: str, **values: Any) -> str:
        """The phrase `key` with its placeholders filled, in number with what they name
        ("the keys are", "put them down")."""
        try:
            template = self.agreement.apply(self.templates[key], values)
            return _Agreeing(self.agreement).vformat(template, (), values)
        except KeyError as err:
            raise FileFormatError("skills/dialogue.yaml", f"phrase {key!r} needs {err}") from None

    def is_word(self, kind: str, text: str) -> bool:
        """Whether `text` is one of the answer words of `kind` (yes, no, done, ...)."""
        return normalise(text) in self.words.get(kind, frozenset())

    def starts_with_word(self, kind: str, text: str) -> bool:
        """Whether `text` starts with an answer word of `kind` ("no, the blue one")."""
        said = normalise(text)
        return any(said == w or said.startswith(w + " ") for w in self.words.get(kind, ()))


    def has_word(self, kind: str, text: str) -> bool:
        """Whether an answer word of `kind` is in `text`, as whole words ("yes, from now
        on" has "from now on")."""
        said = f" {normalise(text)} "
        return any(f" {w} " in said for w in self.words.get(kind, ()))


class _Agreeing(string.Formatter):
    """`{held:it}` is the pronoun for the thing `held` names; other fields as `format`."""

    def __init__(self, agreement: Agreement) -> None:
        self.agreement = agreement

    def format_field(self, value: Any, format_spec: str) -> str:
        if format_spec in self.agreement.pronouns and isinstance(value, str):
            return self.agreement.pronoun(value, format_spec)
        return str(super().format_field(value, format_spec))


#: Phrase books read so far, by (path, modification time in ns, size): a book is read
#: again only when its file changed.
_READ: dict[tuple[str, int, int], Phrases] = {}


def load_phrases(path: Path | None = None) -> Phrases:
    """Read the phrase book; FileFormatError with the path if it is broken. A book
    already read, its file unchanged, is given again (Phrases is frozen and never
    changed): `load_phrases() is load_phrases()` until dialogue.yaml is edited."""
    path = path or paths.shipped_skills_dir() / "dialogue.yaml"
    try:
        stat = path.stat()
    except OSError as err:
        raise FileFormatError(path, f"cannot read the phrase book: {err}") from None
    key = (str(path.resolve()), stat.st_mtime_ns, stat.st_size)
    if key not in _READ:
        _READ.clear()  # one book in use at a time; an edited one replaces it
        _READ[key] = _read_phrases(path)
    return _READ[key]


def _read_phrases(path: Path) -> Phrases:
    try:
        data = yaml.load(path.read_text(encoding="utf-8"), Loader=WordsLoader)  # noqa: S506
    except (OSError, yaml.YAMLError) as err:
        raise FileFormatError(path, f"cannot read the phrase book: {err}") from None
    if not isinstance(data, Mapping) or not isinstance(data.get("phrases"), Mapping):
        raise FileFormatError(path, "expected a mapping with 'phrases'")
    words = {str(k): frozenset(normalise(str(w)) for w in v) for k, v in
             (data.get("words") or {}).items()}
    return Phrases(
        templates={str(k): str(v) for k, v in data["phrases"].items()},
        abilities=tuple(str(a) for a in data.get("abilities") or ()),
        words=words,
        steps={str(k): str(v) for k, v in (data.get("steps") or {}).items()},
        learn_first=tuple(normalise(str(v)) for v in data.get("learn_first") or ()),
        states={str(k): (str(v[0]), str(v[1])) for k, v in (data.get("states") or {}).items()
                if isinstance(v, list) and len(v) == 2},
        agreement=Agreement.from_data(data.get("agreement")),
        patterns={str(k): tuple(str(p) for p in v)
                  for k, v in (data.get("patterns") or {}).items() if isinstance(v, list)},
    )


def join_words(items: Sequence[str], last: str = "and") -> str:
    """"a", "a and b", "a, b and c"."""
    items = list(items)
    if not items:
        return ""
    if len(items) == 1:
        return items[0]
    return f"{', '.join(items[:-1])} {last} {items[-1]}"


def capitalised(text: str) -> str:
    """A phrase as the start of a sentence: "the keys are ..." -> "The keys are ..."."""
    return text[:1].upper() + text[1:]


def numbered(items: Iterable[str]) -> str:
    """"1. go to the kitchen 2. pick up the bowl"."""
    return " ".join(f"{i}. {text}" for i, text in enumerate(items, start=1))
