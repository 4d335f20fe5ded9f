"""A skill's regular expressions: checked when a file is read, searched with a time limit.

Patterns come from skill files other people write, so a pattern is compiled with the
`regex` engine (Python's `re` has no time limit), case-insensitively, and:

- when the file is read, `pattern_problem` reports a pattern that does not compile, or
  that takes longer than `PROBE_SECONDS` on one of a few probe strings known to make
  backtracking explode (`(a|aa)+$` on "aaaa...!"), with the skill's file and line;
- every search runs with a `SEARCH_SECONDS` limit; a search that hits it counts as no
  match and the pattern is switched off for the rest of the process (and logged), so
  no instruction can take more than that per pattern.

    >>> pattern_problem("^(a|aa)+$")
    "pattern '^(a|aa)+$' backtracks for too long (over 0.02 s on 'aaaa…!')"
    >>> SkillPattern.compile("^(pick|grab) .*up").search("pick the cup up") is not None
    True

Measured (2 cores): a shipped pattern searches in ~14 µs with `regex` (~8 µs with
`re`); `^(a|aa)+$` on 60 a's stops at the limit (`re`: does not finish).
"""

from __future__ import annotations

import logging
from dataclasses import dataclass, field
from functools import lru_cache
from typing import Any

import regex

log = logging.getLogger(__name__)

#: The limit on one search of one pattern over one clause (the engine overshoots it by
#: up to ~8x, so the real bound is about a tenth of a second).
SEARCH_SECONDS = 0.01
#: The limit on each probe search when a file is read.
PROBE_SECONDS = 0.02
#: Strings that make a backtracking pattern explode if it can: runs of one character,
#: of two alternating ones and of words, each ending in one that cannot match.
PROBES = tuple(c * 40 + "!" for c in "a1 _.") + ("ab" * 20 + "!", "go to the " * 12 + "!")


def _compile(pattern: str) -> Any:
    return regex.compile(pattern, regex.IGNORECASE | regex.VERSION0)


@lru_cache(maxsize=4096)
def pattern_problem(pattern: str) -> str:
    """Why `pattern` cannot be used, in words, or "" if it can."""
    try:
        compiled = _compile(pattern)
    except (regex.error, ValueError, OverflowError, RecursionError) as err:
        return f"pattern {pattern!r} is not a valid regular expression: {err}"
    own = dict.fromkeys(c for c in pattern.lower() if c.isalnum())  # runs of its own letters
    for probe in (*PROBES, *(c * 200 + "!" for c in list(own)[:8])):
        try:
            compiled.search(probe, timeout=PROBE_SECONDS)
        except TimeoutError:
            shown = probe[:4] + "\u2026" + probe[-1]
            return (f"pattern {pattern!r} backtracks for too long (over {PROBE_SECONDS:g} s "
                    f"on {shown!r})")
    return ""


@dataclass
class SkillPattern:
    """One compiled pattern; `search` is bounded by SEARCH_SECONDS."""

    pattern: str
    compiled: Any
    off: bool = field(default=False)

    @classmethod
    def compile(cls, pattern: str) -> SkillPattern:
        """The compiled pattern (regex.error if it does not compile)."""
        return cls(pattern, _compile(pattern))

    def search(self, text: str) -> Any:
        """The first match in `text`, or None (also once the pattern has timed out)."""
        if self.off:
            return None
        try:
            return self.compiled.search(text, timeout=SEARCH_SECONDS)
        except TimeoutError:
            self.off = True
            log.warning("skill pattern %r took over %g s on %r; switched off",
                        self.pattern, SEARCH_SECONDS, text[:80])
            return None
