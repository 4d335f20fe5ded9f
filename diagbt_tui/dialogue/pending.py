"""The question the robot waits on an answer to, and how a yes-or-no one is put.

The session keeps one `Pending` at a time; its `kind` says which answer reader
(dialogue/answering.py) takes the user's next words.
"""

from __future__ import annotations

from dataclasses import dataclass, field

from diagbt_tui.bt.spec import Node
from diagbt_tui.dialogue.disambiguator import Conflict
from diagbt_tui.dialogue.phrases import normalise
from diagbt_tui.dialogue.reply import Reply


@dataclass
class Pending:
    """The question waiting for an answer, and what it needs to go on."""

    # which | unknown_entity | conflict | offer_teach | teach | relearn | respell | forget
    kind: str
    request: str  # the instruction the question is about
    about: str = ""
    options: tuple[str, ...] = ()
    conflict: Conflict | None = None
    tree: Node | None = None
    answered: set[tuple[str, str]] = field(default_factory=set)
    done: tuple[str, ...] = ()  # relearn: the ids of the steps of `tree` that ran before it failed


def yes_no(text: str) -> Reply:
    """A question answered yes or no (the chat offers both; "1" and "2" are read too)."""
    return Reply("question", text, ("yes", "no"), ("yes", "no"))


def option_word(text: str) -> str:
    """The answer to a `yes_no` question: "1" is yes and "2" is no, as the chat numbers
    them; any other text as it is."""
    return {"1": "yes", "2": "no"}.get(normalise(text), text)
