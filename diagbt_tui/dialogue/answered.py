"""The `answered` set a check is given when it should only repair, never ask.

A check stops at the first conflict whose `(kind, subject)` is not in its `answered`
set; with `ALL_ANSWERED` every question counts as answered, so the walk adds its
standard repairs and never stops:

    disambiguator.check(tree, ALL_ANSWERED).conflict   # always None
"""

from __future__ import annotations


class _Everything(set[tuple[str, str]]):
    """A set that holds every item."""

    def __contains__(self, item: object) -> bool:
        return True


#: Every question counts as answered: a check with it only repairs.
ALL_ANSWERED: set[tuple[str, str]] = _Everything()
