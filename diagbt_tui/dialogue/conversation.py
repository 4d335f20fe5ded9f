"""The state of one conversation, in dataclasses the session's parts are handed.

The plan (what was asked, the tree it became, its undo stack), the habits in force, the
things referred to and the question waiting: every part reads and writes these, never
an attribute of another part.

    conversation.question         # WhichOne(request="close the door", ...) or None
    conversation.habits           # ["avoid_obstacles"] after "always avoid obstacles"
    conversation.plan.tree        # the plan as it runs now, edits included
    conversation.last_object      # "red_mug" after "pick up the red mug": what "it" is
    conversation.group            # ("red_mug", "keys") after "bring me the mug and the keys"
    conversation.was_at           # {"red_mug": "kitchen_table"}: where "put it back" puts it
    conversation.came_from        # "kitchen" after "go to the bedroom": where "go back" goes
"""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import TYPE_CHECKING

from diagbt_tui.bt.engine import RunningTree
from diagbt_tui.bt.spec import Node
from diagbt_tui.dialogue.explain import Why
from diagbt_tui.language.merger import EditOp

if TYPE_CHECKING:
    from diagbt_tui.dialogue.questions import Question
    from diagbt_tui.language.understand import Explanation

#: How many earlier things are kept for "the other one" and a lesson's "it".
EARLIER = 8


@dataclass
class Undo:
    """How to take back one edit: its inverse ops, the habit it switched, or the stop.

    A stop cannot be taken back by ops (halting resets the whole tree), so it keeps the
    tree it halted and the ids of the steps that had finished: undo runs the rest.
    """

    what: str
    inverse: tuple[EditOp, ...] = ()
    habit: str | None = None
    habit_was_on: bool = False
    halted: RunningTree | None = None
    done: tuple[str, ...] = ()


@dataclass
class Plan:
    """The last request and the plan it became: "bring me the cup" is `request`, the
    tree with its repairs and guards is `tree` (edited as it runs)."""

    tree: Node | None = None  # the plan as it runs now (edits included)
    request: str = ""  # the words it was planned from
    planned: Node | None = None  # the plan `request` became (habit guards off)
    again_from: Node | None = None  # the edited plan "try again" planned last
    said: list[Node] = field(default_factory=list)  # the steps asked for (no repairs), edits too
    understood: tuple[Node | None, list[Explanation]] = (None, [])  # the parse and its reasons
    explain: list[Why] = field(default_factory=list)  # why each node of `tree` is there
    last_edit_ids: tuple[str, ...] = ()  # the nodes the last edit changed
    undo: list[Undo] = field(default_factory=list)  # the edits since it started, last last


@dataclass
class Conversation:
    """The plan, the habits, the question waiting and the things referred to so far
    (most recent first where it matters)."""

    plan: Plan = field(default_factory=Plan)
    habits: list[str] = field(default_factory=list)  # the habits in force, in order said
    question: Question | None = None  # the question the robot waits on
    heard: str = ""  # the message being answered, as said
    last_object: str | None = None  # the last object a plan handled or a question named
    earlier: list[str] = field(default_factory=list)  # things the plans named, newest first
    group: tuple[str, ...] = ()  # the things the last plan named ("them" next turn)
    was_at: dict[str, str] = field(default_factory=dict)  # where each object lay before it moved
    lies_at: dict[str, str] = field(default_factory=dict)  # where each lay when last put down
    came_from: str | None = None  # the room the robot left by the last drive
    way_doors: list[str] = field(default_factory=list)  # the doors the last plan passes or names

    def mention(self, thing: str, is_object: bool) -> None:
        """`thing` was just named: it is "it" (an object) and the newest earlier thing."""
        if is_object:
            self.last_object = thing
        self.earlier = [thing] + [e for e in self.earlier if e != thing][:EARLIER - 1]
