"""What the robot says back: one `Reply` per line, the kind telling the UI how to show it."""

from __future__ import annotations

from dataclasses import dataclass
from enum import StrEnum
from typing import Any

from diagbt_tui.bt.spec import Node


class ReplyKind(StrEnum):
    """How the UI shows a reply; the value is the `kind` of `say --json` and replay."""

    TREE = "tree"  #: a plan the robot runs now, shown in the plan pane
    QUESTION = "question"  #: the robot waits on an answer (options, if any, are offered)
    CONFIRM = "confirm"  #: something learned or saved ("Thanks, now I know how to ...")
    INFO = "info"  #: news, an answer to a question, or a plan left as it was
    ERROR = "error"  #: what the robot could not understand or do


@dataclass(frozen=True)
class Reply:
    """One thing the robot says: a plan, a question, a confirmation, news, or an error."""

    kind: ReplyKind
    text: str
    options: tuple[str, ...] = ()  # a question's choices, as display names
    option_ids: tuple[str, ...] = ()  # the same choices as entity ids
    tree: Node | None = None

    def to_dict(self) -> dict[str, Any]:
        out: dict[str, Any] = {"kind": self.kind, "text": self.text}
        if self.options:
            out["options"] = list(self.option_ids or self.options)
        return out
