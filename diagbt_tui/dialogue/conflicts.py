"""What cannot hold in a plan: one `Conflict` at a time, each a question for the user.

A check stops at the first conflict whose `(kind, subject)` is not in its `answered`
set; the session asks it (templates in skills/dialogue.yaml) and checks again with the
answer added:

    Conflict(ConflictKind.HOLDING_OTHER, "0.2", subject="keys", held="red_mug")
    # "I'm holding the red mug. Shall I put it down first?"

A thing the user has is said, never asked (no answer makes it reachable).
"""

from __future__ import annotations

from dataclasses import dataclass, field
from enum import StrEnum

from diagbt_tui.bt.spec import Node
from diagbt_tui.dialogue.answered import ALL_ANSWERED
from diagbt_tui.dialogue.check_world import CheckWorld
from diagbt_tui.dialogue.plan_state import PlanState


class ConflictKind(StrEnum):
    """Why a step cannot run as planned."""

    HOLDING_OTHER = "holding_other"  #: the gripper holds something else ("put the cup down?")
    UNKNOWN_PLACE = "unknown_place"  #: nobody knows where the thing is ("shall I look for it?")
    WITH_USER = "with_user"  #: the user has the thing: said, never asked
    EMPTY_VESSEL = "empty_vessel"  #: a vessel to pour from is empty ("shall I fill it first?")


@dataclass(frozen=True)
class Conflict:
    """Something that cannot hold: `kind`, the node (its id in the checked tree), the thing."""

    kind: ConflictKind
    node_id: str
    subject: str  # the entity id the question is about
    held: str = ""  # holding_other: what the gripper holds


@dataclass
class CheckResult:
    """The tree with standard repairs, what to say about them, and the first conflict."""

    tree: Node | None
    notes: list[str] = field(default_factory=list)
    repairs: int = 0
    conflict: Conflict | None = None


class ConflictFound(Exception):
    """The walk stops at `conflict`."""

    def __init__(self, conflict: Conflict) -> None:
        super().__init__(conflict.kind.value)
        self.conflict = conflict


@dataclass
class ConflictChecks:
    """The checks that stop a walk; `repair_only`: none does (the walk only follows what
    a plan does, to know the state it leaves)."""

    world: CheckWorld
    answered: set[tuple[str, str]]
    repair_only: bool = False

    @classmethod
    def none(cls, world: CheckWorld) -> ConflictChecks:
        """Checks that never stop the walk."""
        return cls(world, ALL_ANSWERED, repair_only=True)

    def _ask(self, kind: ConflictKind, node_id: str, subject: str, held: str = "") -> None:
        if (kind, subject) not in self.answered:
            raise ConflictFound(Conflict(kind, node_id, subject, held))

    def free_hand(self, obj: str, node_id: str, holding: str | None) -> None:
        """Taking `obj` needs the gripper free: asked to put down what it holds."""
        if holding:
            self._ask(ConflictKind.HOLDING_OTHER, node_id, obj, holding)

    def reach(self, thing: str, node_id: str) -> None:
        """A thing the user has is out of reach: "again" after "bring me the cup" planned
        taking the cup back from them. No answer makes that possible, so it is said."""
        if not self.repair_only and self.world.lies_in(thing) == "user":
            raise ConflictFound(Conflict(ConflictKind.WITH_USER, node_id, thing))

    def place(self, thing: str, node_id: str, state: PlanState) -> None:
        """An object must be somewhere known (or seen by then): else "shall I look for it?"."""
        entity = self.world.entities.get(thing)
        if entity is None or entity.kind != "object":
            return
        if self.world.known(thing) or thing in state.seen:
            return
        self._ask(ConflictKind.UNKNOWN_PLACE, node_id, thing)

    def liquid(self, vessel: str, node_id: str, state: PlanState, heats: bool = False) -> None:
        """A vessel poured or boiled (or a vessel that heats, switched on) holds a liquid by
        then, or the user is asked whether to fill it first."""
        entity = self.world.entities.get(vessel)
        if entity is None or "vessel" not in entity.categories:
            return
        if heats and "heater" not in entity.categories:
            return
        if self.world.liquid(vessel, state) or self.repair_only:
            return
        self._ask(ConflictKind.EMPTY_VESSEL, node_id, vessel)
