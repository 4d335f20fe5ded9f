"""What a part of the session may hand back to the turn loop, as a Protocol.

An answer may turn out to be a new request ("go to the kitchen" instead of "the bedroom
one"), and a question's answer plans the request it was asked about: the parts give the
words back to the session's routing through this, never by calling one another in a
circle.

    turns.dispatch("close the bedroom door")    # an edit of the plan, or a new task
"""

from __future__ import annotations

from typing import Protocol

from diagbt_tui.bt.spec import Node
from diagbt_tui.dialogue.reply import Reply


class Turns(Protocol):
    """The session's routing, as the parts call it."""

    def reread(self, text: str) -> list[Reply]:
        """`text` through the whole turn table, as a message of its own."""
        ...

    def dispatch(self, said: str) -> list[Reply]:
        """An edit of the running plan if the merge rules say so, else a new task."""
        ...

    def new_task(self, text: str, answered: set[tuple[str, str]] | None = None
                 ) -> list[Reply]:
        """`text` as a new request (habits it switches on, then the new-task table)."""
        ...

    def plan(self, tree: Node, request: str, answered: set[tuple[str, str]]) -> list[Reply]:
        """Check, repair, guard and run `tree`; or ask about its first conflict."""
        ...
