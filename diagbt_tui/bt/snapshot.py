"""What a running tree looks like after a tick: the only view the UI and transcripts get.

The engine fills these in; nobody outside the engine pokes py_trees nodes.
"""

from __future__ import annotations

from dataclasses import dataclass
from enum import Enum

from diagbt_tui.bt.spec import Node, parent_id


class Status(str, Enum):
    """A node's status, as py_trees names them."""

    INVALID = "INVALID"
    """Not run yet (or reset)."""
    RUNNING = "RUNNING"
    SUCCESS = "SUCCESS"
    FAILURE = "FAILURE"


@dataclass(frozen=True)
class NodeState:
    """One spec node after a tick: its stable id, the spec, its status and feedback."""

    id: str
    node: Node
    status: Status
    feedback: str = ""
    item: str = ""
    """A running for_each's current item ("kitchen"); "" for every other node."""


@dataclass(frozen=True)
class Snapshot:
    """Every node of the tree after tick number `tick`, parents before children."""

    tick: int
    status: Status
    nodes: tuple[NodeState, ...]

    def by_id(self) -> dict[str, NodeState]:
        return {state.id: state for state in self.nodes}

    def running(self) -> list[NodeState]:
        """The nodes currently RUNNING, deepest last."""
        return [s for s in self.nodes if s.status is Status.RUNNING]

    def failed_leaf(self) -> NodeState | None:
        """The deepest leaf that failed, to say why a tree failed: one whose failure no
        inverter or fallback above it turned into a success (in "look for the keys while
        the battery is not low" the battery check fails, and that is fine)."""
        failed = [s for s in self.nodes if s.status is Status.FAILURE and s.node.is_leaf]
        by_id = self.by_id()

        def absorbed(state: NodeState) -> bool:
            node_id = parent_id(state.id)
            while node_id is not None:
                above = by_id.get(node_id)
                if above is not None and above.status is Status.SUCCESS:
                    return True
                node_id = parent_id(node_id)
            return False

        meant = [s for s in failed if not absorbed(s)]
        return (meant or failed)[-1] if failed else None
