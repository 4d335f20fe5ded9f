"""What the conversation refers back to, in one dataclass the session passes around.

"it", "them", "put it back", "go back" and "the door" are read against it:

    conversation.last_object   # "red_mug" after "pick up the red mug": what "it" is
    conversation.group         # ("red_mug", "keys") after "bring me the mug and the keys"
    conversation.was_at        # {"red_mug": "kitchen_table"}: where "put it back" puts it
    conversation.came_from     # "kitchen" after "go to the bedroom": where "go back" goes
"""

from __future__ import annotations

from dataclasses import dataclass, field

#: How many earlier things are kept for "the other one" and a lesson's "it".
EARLIER = 8


@dataclass
class Conversation:
    """The things referred to so far, most recent first where it matters."""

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
