"""One learned rule: what it matches, the tree template it gives, and its votes.

A rule is kept per sentence shape, not per sentence: teaching a shape again adds a
vote, and a shape taught with another tree keeps both, the most voted one answering
(noisy teachers do not get the last word). The memory of rules is `rules.RuleMemory`.
"""

from __future__ import annotations

from collections.abc import Mapping
from dataclasses import dataclass, field
from typing import Any


@dataclass
class LearnedRule:
    """One rule: its kind, its key (what it matches), its tree template and its votes."""

    kind: str
    key: str
    tree: Any = None
    source: str = "learned"
    votes: int = 1
    steps: tuple[str, ...] = ()
    #: the fine keys (see `RuleMemory._refine`) this rule was taught under
    shapes: tuple[str, ...] = ()
    #: other trees taught for the same key, with their votes; the most voted is `tree`
    others: list[tuple[Any, int]] = field(default_factory=list)

    def vote(self, template: Any) -> None:
        """One more teaching of `template` for this key; the majority becomes `tree`."""
        if template == self.tree:
            self.votes += 1
            return
        for i, (other, votes) in enumerate(self.others):
            if other == template:
                if votes + 1 > self.votes:
                    self.others[i] = (self.tree, self.votes)
                    self.tree, self.votes = template, votes + 1
                else:
                    self.others[i] = (other, votes + 1)
                return
        self.others.append((template, 1))

    def trees(self) -> list[Any]:
        """The taught trees for this key, most voted first."""
        others = sorted(self.others, key=lambda tv: -tv[1])
        return [self.tree, *(t for t, _ in others)]

    def to_dict(self) -> dict[str, Any]:
        out: dict[str, Any] = {"kind": self.kind, "key": self.key, "source": self.source}
        if self.tree is not None:
            out["tree"] = self.tree
        if self.votes != 1:
            out["votes"] = self.votes
        if self.steps:
            out["steps"] = list(self.steps)
        if self.shapes:
            out["shapes"] = list(self.shapes)
        if self.others:
            out["others"] = [{"tree": t, "votes": v} for t, v in self.others]
        return out

    @classmethod
    def from_dict(cls, data: Mapping[str, Any]) -> LearnedRule:
        return cls(
            kind=str(data["kind"]),
            key=str(data["key"]),
            tree=data.get("tree"),
            source=str(data.get("source", "learned")),
            votes=int(data.get("votes", 1)),
            steps=tuple(str(s) for s in data.get("steps") or ()),
            shapes=tuple(str(s) for s in data.get("shapes") or ()),
            others=[(o["tree"], int(o.get("votes", 1))) for o in data.get("others") or ()],
        )
