"""Which leaf an untaught clause names: a linear model over sentence embeddings.

Nearest-text grounding takes the one pack text or taught clause most like the clause; a
ridge classifier (scikit-learn's `RidgeClassifier`) weighs every text taught for every
leaf at once, so one odd synonym or one noisy teaching does not decide. The rule memory
adds its scores to the nearest-text cosines (`rules.MODEL_WEIGHT`). Measured on the
MDI-BT `sep` run (docs/benchmarks.md): +0.5 points exact overall, mostly on level 2.
The model is refitted once `refit_every` new clause teachings have come in, or when the
vocabulary changes (a fit takes about 0.1 s), after a lesson rather than while an answer
waits; an answer only uses teachings given before it.
"""

from __future__ import annotations

from collections.abc import Callable, Mapping, Sequence
from dataclasses import dataclass, field
from typing import Any

import numpy as np

Training = tuple[np.ndarray, list[str]]  # embeddings, one leaf name per row

REFIT_EVERY = 10  # clause teachings between two fits
ALPHA = 0.3  # ridge penalty (0.1, 0.3 and 1 measured within 0.2 points of each other)


@dataclass
class ClauseModel:
    """A ridge classifier from clause embedding to leaf name, refitted now and then."""

    refit_every: int = REFIT_EVERY
    alpha: float = ALPHA
    _model: Any = field(default=None, repr=False)
    _fitted: tuple[int, frozenset[str]] = (-1, frozenset())

    def refresh(self, teachings: int, leaves: frozenset[str],
                train: Callable[[], Training]) -> None:
        """Refit if due: `teachings` counts the clause teachings so far, `leaves` is the
        current vocabulary, `train` gives the training set (called only to refit)."""
        count, known = self._fitted
        if self._model is None or known != leaves or teachings - count >= self.refit_every:
            self._fit(*train())
            self._fitted = (teachings, leaves)

    def scores(self, vectors: np.ndarray) -> tuple[list[str], np.ndarray] | None:
        """The leaves the model knows and, per row of `vectors`, a score for each; None
        while fewer than two leaves are known."""
        if self._model is None:
            return None
        return [str(c) for c in self._model.classes_], self._model.decision_function(vectors)

    def _fit(self, x: np.ndarray, labels: Sequence[str]) -> None:
        from sklearn.linear_model import RidgeClassifier

        self._model = (RidgeClassifier(alpha=self.alpha).fit(x, list(labels))
                       if len(set(labels)) > 1 else None)


def training_set(
    texts: np.ndarray, owners: Sequence[str], clause_votes: Mapping[str, Mapping[str, int]],
    encode: Callable[[Sequence[str]], np.ndarray], leaves: frozenset[str],
) -> Training:
    """The vocabulary's texts (embedded) with their owners, and every taught clause once
    per teaching, for the leaves still in the vocabulary."""
    clauses: list[str] = []
    labels = list(owners)
    for clause, votes in clause_votes.items():
        for leaf, n in votes.items():
            if leaf in leaves:
                clauses += [clause] * n
                labels += [leaf] * n
    x = texts if not clauses else np.vstack([texts, encode(clauses)])
    return x, labels
