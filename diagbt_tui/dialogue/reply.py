"""What the robot says back: one `Reply` per line, the kind telling the UI how to show it."""

from __future__ import annotations

from dataclasses import dataclass
from typing import Any

from diagbt_tui.bt.spec import Node


@dataclass(frozen=True)
class Reply:
    """One thing the robot says: a plan, a question, a confirmation, news, or an error."""

    kind: str  # tree | question | confirm | info | error
    text: str
    options: tuple[str, ...] = ()  # a question's choices, as display names
    option_ids: tuple[str, ...] = ()  # the same choices as entity ids
    tree: Node | None = None

    def to_dict(self) -> dict[str, Any]:
        out: dict[str, Any] = {"kind": self.kind, "text": self.text}
        if self.options:
            out["options"] = list(self.option_ids or self.options)
        return out
