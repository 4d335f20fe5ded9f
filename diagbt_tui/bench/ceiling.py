"""What MDI-BT's own labels allow, measured on the data alone (no system involved).

A target is only worth chasing below what the ground truth permits. Three measures,
per scenario and level, each computed prequentially (in the data's order, as the
protocols see it):

- `truth_parsed`: the truth's leaves are all capabilities at its turn (the pack's
  nodes plus every node of an earlier truth, all of which a `sep` learner is taught).
  This is the `parsed` score that answering with the truth itself would get.
- `reachable`: the same, also counting node names the instruction spells out. A tree
  with a leaf outside this set cannot be produced by any system that does not guess
  names it has never seen or read.
- `repeat_agreement`: over every pair of instructions with the same normalised text
  (same level), the fraction whose normalised trees are equal: how often the labels
  agree with themselves.
- `near_agreement` (given an encoder; levels 2 and 3, whose instructions do not spell
  node names, so near-identical words should mean the same tree): the same over every
  pair whose texts are near-identical (cosine >= `NEAR`: "Grab the package and move it
  to the target location" and the same ending "at the same time"). If a wording's
  trees are drawn from one distribution p, two draws agree with probability sum(p^2),
  and no answer is right more often than max(p) <= sqrt(sum(p^2)): `near_bound`, an
  estimate of the best exact score any system can reach on such instructions.
- `shape_pairs` / `shape_agreement` (level 1, given the pack's node kinds): over every
  pair of instructions whose words are the same once each spelled node name is a slot
  with its kind ("create a selector node with child nodes N0c and N1a"), the fraction
  whose trees have the same shape over those slots (other leaves as one wildcard, a
  parallel's children as a set): how consistently the labels turn a wording into a tree.
- `renamed` (level 1): instructions that spell node names, whose truth drops one of
  those names and uses a name the instruction does not spell: the truth contradicts
  the words (e.g. "child nodes execute_steps and finish_cooking" with the truth
  `sequence(execution_steps, finish_cooking)`).
- `truth_parsed_n` / `unparsed_reachable`: the counts behind `truth_parsed`, and how
  many truths are not parsed yet reachable. They give `exact_if_parsed`, a bound and
  not an estimate: an answer equal to a truth whose leaf is not a capability is itself
  not parsed, so a system that keeps `parsed` at a goal may get right only as many of
  those truths as it may leave unparsed.
"""

from __future__ import annotations

import math
import re
from collections import Counter
from collections.abc import Iterable, Mapping, Sequence
from typing import Any

import numpy as np

from diagbt_tui.bench import metrics
from diagbt_tui.bench.mdibt_data import Pair
from diagbt_tui.language.encoder import Encoder

_NAME_RE = re.compile(r"[a-z0-9_]+")
LEVELS = (1, 2, 3)
NEAR_LEVELS = (2, 3)
NEAR = 0.95  # cosine between two instructions' texts above which they say the same


def spelled(text: str) -> set[str]:
    """Every word of the instruction that could be a node name."""
    return set(_NAME_RE.findall(text.lower()))


def _same_text(text: str) -> str:
    return " ".join(_NAME_RE.findall(text.lower()))


def scenario_ceiling(pairs: Sequence[Pair], pack: Iterable[str],
                     encoder: Encoder | None = None,
                     kinds: Mapping[str, str] | None = None) -> dict[str, dict[str, Any]]:
    """The measures of the module doc for one scenario, per level and "all"."""
    known = set(pack)
    rows: list[tuple[int, bool, bool, bool]] = []  # level, truth_parsed, reachable, renamed
    by_text: dict[tuple[int, str], list[Any]] = {}
    for pair in pairs:
        if pair.tree is None:
            continue
        leaves = {leaf.name for leaf in pair.tree.leaves()}
        words = spelled(pair.text)
        rows.append((pair.level, leaves <= known, leaves <= known | words,
                     pair.level == 1 and _renamed(words, leaves)))
        by_text.setdefault((pair.level, _same_text(pair.text)), []).append(
            metrics.normalise(pair.tree))
        known |= leaves
    out: dict[str, dict[str, Any]] = {}
    for level in (*LEVELS, "all"):
        picked = [r for r in rows if level == "all" or r[0] == level]
        groups = [g for (lv, _), g in by_text.items() if level == "all" or lv == level]
        out[str(level)] = _summary(picked, groups)
    if encoder is not None:
        _add_near(out, [p for p in pairs if p.tree is not None], encoder)
    if kinds is not None:
        shapes: dict[str, list[str]] = {}
        for pair in pairs:
            if pair.tree is not None and pair.level == 1:
                wording, shape = _shape(pair, kinds)
                shapes.setdefault(wording, []).append(shape)
        n, agree = _agreeing(shapes.values())
        out["1"].update(shape_pairs=n, shape_agreement=round(agree / n, 4) if n else None)
    return out


def _shape(pair: Pair, kinds: Mapping[str, str]) -> tuple[str, str]:
    """The wording with its spelled names as slots, and the tree over those slots."""
    assert pair.tree is not None
    leaves = {leaf.name for leaf in pair.tree.leaves()}
    slots: dict[str, str] = {}
    words = []
    for w in _NAME_RE.findall(pair.text.lower()):
        if "_" in w or w in leaves:
            w = slots.setdefault(w, f"N{len(slots)}{kinds.get(w, '?')[:1]}")
        words.append(w)

    def over_slots(x: Any) -> Any:
        if isinstance(x, str):
            return slots.get(x, "?")
        kind, children = x
        kids = [over_slots(c) for c in children]
        return (kind, tuple(sorted(kids, key=repr) if kind == "parallel" else kids))

    return " ".join(words), repr(over_slots(metrics.normalise(pair.tree)))


def _agreeing(groups: Iterable[Sequence[Any]]) -> tuple[int, int]:
    """Pairs within each group, and how many of them are equal."""
    n = agree = 0
    for items in groups:
        counts = Counter(repr(i) for i in items)
        n += len(items) * (len(items) - 1) // 2
        agree += sum(c * (c - 1) // 2 for c in counts.values())
    return n, agree


def _add_near(out: dict[str, dict[str, Any]], pairs: list[Pair], encoder: Encoder) -> None:
    """`near_pairs`, `near_agreement` and `near_bound` for levels 2 and 3. At level 1 two
    near-identical texts often name other nodes, so their trees rightly differ."""
    for level in NEAR_LEVELS:
        picked = [p for p in pairs if p.level == level and p.tree is not None]
        vectors = encoder.encode([p.text for p in picked])
        trees = [repr(metrics.normalise(p.tree)) for p in picked if p.tree is not None]
        first, second = np.nonzero(np.triu(vectors @ vectors.T >= NEAR, k=1))
        n, agree = len(first), sum(trees[a] == trees[b] for a, b in zip(first, second, strict=True))
        rate = agree / n if n else None
        out[str(level)].update(
            near_pairs=n, near_agreement=None if rate is None else round(rate, 4),
            near_bound=None if rate is None else round(float(np.sqrt(rate)), 4))


def exact_if_parsed(levels: Mapping[str, Mapping[str, Any]], n: int, level: str,
                    parsed_goal: float) -> int:
    """The most instructions of `level` (or "all") any system gets exact in a scenario of
    `n` instructions while it keeps `parsed` >= `parsed_goal` there: every truth that is
    parsed, plus as many of the reachable unparsed ones as the goal leaves room for."""
    m = levels[level]
    room = math.floor(round((1.0 - parsed_goal) * n, 9))
    return int(m["truth_parsed_n"]) + min(int(m["unparsed_reachable"]), room)


def _renamed(words: set[str], leaves: set[str]) -> bool:
    named = {w for w in words if "_" in w}
    return bool(named) and bool(named - leaves) and bool({n for n in leaves if "_" in n} - words)


def _summary(rows: list[tuple[int, bool, bool, bool]], groups: list[list[Any]]) -> dict[str, Any]:
    n = len(rows)
    same, agree = _agreeing(groups)
    return {
        "n": n,
        "truth_parsed": round(sum(r[1] for r in rows) / max(1, n), 4),
        "truth_parsed_n": sum(r[1] for r in rows),
        "unparsed_reachable": sum(r[2] and not r[1] for r in rows),
        "reachable": round(sum(r[2] for r in rows) / max(1, n), 4),
        "renamed": sum(r[3] for r in rows),
        "repeat_pairs": same,
        "repeat_agreement": round(agree / same, 4) if same else None,
    }
