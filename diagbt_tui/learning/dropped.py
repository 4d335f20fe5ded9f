"""Clauses a taught tree has no step for, learned so that like clauses are left out.

Teachers often give no step for a clause that only says when a step runs: "interrupt
the assembly if there is danger" is taught as `interrupt_assembly` alone, "request help
and grab the parts if necessary" keeps both. Which clauses go is a matter of their
words, not of the sentence's shape (`P if P` is taught both ways), so each taught
clause is remembered with whether the tree had a step for it, and a clause whose
nearest taught clauses mostly had none is left out of the reading: the sentence is
then read as the shorter one it would be without that clause.
"""

from __future__ import annotations

from collections.abc import Callable, Sequence
from dataclasses import dataclass, field
from typing import Any

import numpy as np

#: sep exact of 4,521 (3,189 without): at K 5, near 0.7 3,195, 0.8 3,196, 0.85 3,192;
#: at 0.8, K 1 3,186, K 3 3,199, K 5 3,197 (the last three with the declared-root fix)
DROP_NEAR = 0.8  # cosine from which a taught clause is a neighbour
DROP_K = 3  # nearest taught clauses that vote

Encode = Callable[[Sequence[str]], np.ndarray]


@dataclass
class DroppedClauses:
    """Taught clauses, each with whether its tree had a step for it."""

    texts: list[str] = field(default_factory=list)
    dropped: list[bool] = field(default_factory=list)
    _vectors: np.ndarray | None = field(default=None, repr=False)

    def observe(self, clauses: Sequence[str], used: set[int]) -> None:
        """A taught sentence's clauses; `used` are those the taught tree has a step for."""
        if len(clauses) < 2:  # one clause always has its step
            return
        self.texts += list(clauses)
        self.dropped += [i not in used for i in range(len(clauses))]

    def predict(self, clauses: Sequence[str], encode: Encode) -> list[bool]:
        """Per clause, whether to leave it out (never all of them, never a lone one)."""
        out = [False] * len(clauses)
        if len(clauses) < 2 or not any(self.dropped):
            return out
        have = 0 if self._vectors is None else len(self._vectors)
        if have < len(self.texts):  # embed only the clauses taught since
            fresh = np.asarray(encode(self.texts[have:]), dtype=np.float32)
            self._vectors = fresh if self._vectors is None else np.vstack([self._vectors, fresh])
        assert self._vectors is not None
        sims = np.asarray(encode(list(clauses)), dtype=np.float32) @ self._vectors.T
        for i, row in enumerate(sims):
            near = [j for j in np.argsort(-row)[:DROP_K] if row[j] >= DROP_NEAR]
            out[i] = bool(near) and 2 * sum(self.dropped[j] for j in near) > len(near)
        return out if not all(out) else [False] * len(clauses)

    def to_dict(self) -> dict[str, list[str]]:
        return {"dropped": [t for t, d in zip(self.texts, self.dropped, strict=True) if d],
                "kept": [t for t, d in zip(self.texts, self.dropped, strict=True) if not d]}

    @classmethod
    def from_dict(cls, data: Any) -> DroppedClauses:
        """From `to_dict`'s form; ValueError if it is not that."""
        data = data or {}
        if not isinstance(data, dict):
            raise ValueError("clauses_without_step is not a mapping")
        dropped = [str(t) for t in data.get("dropped") or ()]
        kept = [str(t) for t in data.get("kept") or ()]
        return cls(dropped + kept, [True] * len(dropped) + [False] * len(kept))


def without(clauses: Sequence[str], key: str, drop: Sequence[bool]) -> tuple[list[str], str]:
    """The clauses and clause key of the sentence with the `drop` clauses left out: each
    kept clause after the first keeps the connector said before it ("P & P if P"
    without its last clause is "P & P"). Unchanged if the key is not one connector
    between each two clauses."""
    tokens = key.split()
    n = len(clauses)
    body, markers = tokens[:2 * n - 1], tokens[2 * n - 1:]
    if n == 0 or body[0::2] != ["P"] * n or not all(m.startswith("~") for m in markers):
        return list(clauses), key
    kept = [i for i in range(n) if not drop[i]]
    if not kept or len(kept) == n:
        return list(clauses), key
    out = ["P"]
    for i in kept[1:]:
        out += [body[2 * i - 1], "P"]
    return [clauses[i] for i in kept], " ".join(out + markers)
