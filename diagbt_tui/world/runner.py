"""Run a tree spec in a world headless: the tree ticks at 10 Hz, the physics at 60 Hz.

Used by `diagbt run`, `diagbt bench world` and the world tests; the TUI drives the same
two clocks from its own timers instead.

    result = run_tree(world, spec.sequence(spec.action("go_to", target="kitchen"),
                                           spec.action("pick", object="cup")))
    result.failed.feedback              # "the cup is out of reach (2.9 m away)"
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass
from typing import Any

from diagbt_tui.bt.engine import Engine, SubtreeResolver
from diagbt_tui.bt.registry import Registry
from diagbt_tui.bt.snapshot import NodeState, Snapshot, Status
from diagbt_tui.bt.spec import Node
from diagbt_tui.world.behaviours import register_primitives
from diagbt_tui.world.world import World

TICK = 0.1


@dataclass(frozen=True)
class RunResult:
    """How a run ended."""

    status: Status
    sim_seconds: float
    failed: NodeState | None
    snapshot: Snapshot
    ticks: int

    def to_json(self, world: World) -> dict[str, Any]:
        """The `diagbt run --json` document."""
        failed = None
        if self.failed is not None:
            failed = {"id": self.failed.id, "node": self.failed.node.describe(),
                      "feedback": self.failed.feedback}
        return {
            "status": self.status.value,
            "sim_seconds": round(self.sim_seconds, 1),
            "failed": failed,
            "world": world.facts(),
        }


def primitives_registry(world: World) -> Registry:
    """A registry holding every primitive, bound to `world`."""
    return register_primitives(world, Registry())


def run_tree(
    world: World,
    spec: Node,
    max_sim_seconds: float = 600.0,
    resolve_subtree: SubtreeResolver | None = None,
    on_tick: Callable[[Snapshot], None] | None = None,
) -> RunResult:
    """Tick `spec` in `world` until it finishes or `max_sim_seconds` pass."""
    engine = Engine(primitives_registry(world), resolve_subtree=resolve_subtree,
                    clock=world.clock, sets=world)
    run = engine.load(spec)
    start = world.time
    snap = run.snapshot()
    ticks = 0
    while not run.done and world.time - start < max_sim_seconds - 1e-9:
        snap = run.tick()
        ticks += 1
        if on_tick is not None:
            on_tick(snap)
        if run.done:
            break
        world.advance(TICK)
    if not run.done:
        run.halt()
        world.stop()
    failed = snap.failed_leaf() if snap.status is not Status.SUCCESS else None
    return RunResult(snap.status, world.time - start, failed, snap, ticks)
