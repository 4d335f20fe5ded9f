"""BehaviorTree.CPP 4's control nodes and decorators as py_trees behaviours.

Each mirrors the tick of its BT.CPP namesake (4.10), so a tree behaves the same in our
engine and in BT.CPP; tests/bt/btcpp_reference/ holds BT.CPP's own gtest cases ported.
"Halting" a child is py_trees' stop(INVALID) on a RUNNING child (its terminate() cancels
its work); a finished child keeps its status for display, and py_trees re-initialises it
when it is ticked again, as BT.CPP restarts an IDLE node.

- `Reactive`: ReactiveSequence / ReactiveFallback: every tick from the first child; a
  RUNNING child halts the others; the first FAILURE (sequence) / SUCCESS (fallback) ends.
- `IfThenElse`: the condition ticked until it finishes, then only the chosen branch.
- `WhileDoElse`: the condition every tick; the branch not chosen is halted.
- `Switch`: the child of the case equal to the variable, else the last (default).
- `Delay`: RUNNING on the first tick, the child ticked once `seconds` have passed
  (0 s: the child at once).
- `Sleep`: RUNNING until `seconds` have passed, then SUCCESS (0 s: SUCCESS at once).
- `KeepRunningUntilFailure`: a succeeding child is run again (RUNNING).
- `RunOnce`: the child's first result, kept for every later run (then_skip="false").
- `ForEach`: LoopString: one item per tick, the child rebuilt for the item; FAILURE at
  the first failing item (SUCCESS when the list is used up), or the reverse for
  stop_on success (Inverter(LoopString(Inverter(child)))).
"""

from __future__ import annotations

from collections.abc import Callable, Generator, Iterator
from collections.abc import Sequence as Seq

import py_trees
from py_trees.behaviour import Behaviour
from py_trees.common import Status

_DONE = (Status.SUCCESS, Status.FAILURE)


def _halt_running(children: Seq[Behaviour], keep: Behaviour | None = None) -> None:
    for child in children:
        if child is not keep and child.status == Status.RUNNING:
            child.stop(Status.INVALID)


class _Halting(py_trees.composites.Composite):
    """A BT.CPP control node: stopping it halts its running children."""

    def stop(self, new_status: Status = Status.INVALID) -> None:
        _halt_running(self.children)
        super().stop(new_status)

    def _tick_child(self, child: Behaviour) -> Generator[Behaviour, None, bool]:
        """Tick `child` as this node's current child; while it runs, this node is RUNNING
        and the tick ends here (True). False: the child finished, the caller goes on."""
        yield from child.tick()
        self.current_child = child
        if child.status != Status.RUNNING:
            return False
        self.status = Status.RUNNING
        yield self
        return True

    def _run_branch(self, chosen: Behaviour) -> Iterator[Behaviour]:
        """Tick `chosen` as this node's branch: RUNNING while it runs, then its end."""
        if not (yield from self._tick_child(chosen)):
            self.stop(chosen.status)
            yield self


class Reactive(_Halting):
    """ReactiveSequence (`ends_on` FAILURE) or ReactiveFallback (`ends_on` SUCCESS)."""

    def __init__(self, name: str, ends_on: Status, children: Seq[Behaviour]) -> None:
        super().__init__(name, list(children))
        self.ends_on = ends_on

    def tick(self) -> Iterator[Behaviour]:
        if self.status != Status.RUNNING:
            self.initialise()
        for child in self.children:
            yield from child.tick()
            self.current_child = child
            if child.status == Status.RUNNING:
                _halt_running(self.children, keep=child)
                self.status = Status.RUNNING
                yield self
                return
            if child.status == self.ends_on:
                self.stop(self.ends_on)
                yield self
                return
        self.stop(Status.SUCCESS if self.ends_on == Status.FAILURE else Status.FAILURE)
        yield self


class IfThenElse(_Halting):
    """Condition (ticked until it finishes), then child 1 or child 2 (none: FAILURE)."""

    def __init__(self, name: str, children: Seq[Behaviour]) -> None:
        super().__init__(name, list(children))
        self.branch = 0

    def initialise(self) -> None:
        self.branch = 0

    def tick(self) -> Iterator[Behaviour]:
        if self.status != Status.RUNNING:
            self.initialise()
            for child in self.children:
                if child.status != Status.INVALID:
                    child.stop(Status.INVALID)
        if self.branch == 0:
            cond = self.children[0]
            if (yield from self._tick_child(cond)):
                return
            if cond.status == Status.SUCCESS:
                self.branch = 1
            elif len(self.children) == 3:
                self.branch = 2
            else:
                self.stop(Status.FAILURE)
                yield self
                return
        chosen = self.children[self.branch]
        yield from self._run_branch(chosen)


class WhileDoElse(_Halting):
    """Condition every tick; child 1 while it holds, child 2 (none: FAILURE) while not."""

    def tick(self) -> Iterator[Behaviour]:
        cond = self.children[0]
        if (yield from self._tick_child(cond)):
            return
        index = 1 if cond.status == Status.SUCCESS else 2
        _halt_running(self.children[1:], keep=self.children[index] if index < len(
            self.children) else None)
        if index >= len(self.children):
            self.stop(Status.FAILURE)
            yield self
            return
        chosen = self.children[index]
        yield from self._run_branch(chosen)


class Switch(_Halting):
    """The child of the first case equal to `variable`; the last child when none is."""

    def __init__(self, name: str, variable: str, cases: Seq[str],
                 children: Seq[Behaviour]) -> None:
        super().__init__(name, list(children))
        self.variable = variable
        self.cases = tuple(cases)

    def chosen(self) -> Behaviour:
        index = next((i for i, c in enumerate(self.cases) if c == self.variable),
                     len(self.cases))
        return self.children[index]

    def tick(self) -> Iterator[Behaviour]:
        chosen = self.chosen()
        _halt_running(self.children, keep=chosen)
        yield from self._run_branch(chosen)


class Delay(py_trees.decorators.Decorator):
    """RUNNING for `seconds` on `clock` (at least one tick), then the child's status."""

    def __init__(self, name: str, child: Behaviour, seconds: float,
                 clock: Callable[[], float]) -> None:
        super().__init__(name=name, child=child)
        self.seconds = seconds
        self.clock = clock
        self.started_at: float | None = None

    def tick(self) -> Iterator[Behaviour]:
        if self.status != Status.RUNNING and self.seconds > 0:
            self.started_at = self.clock()
            self.status = Status.RUNNING
            self.feedback_message = f"waiting {self.seconds:g} s"
            yield self
            return
        left = (self.started_at or 0.0) + self.seconds - self.clock()
        if left > 0:
            self.feedback_message = f"{left:.1f} s to wait"
            yield self
            return
        self.feedback_message = ""
        yield from self.decorated.tick()
        if self.decorated.status in _DONE:
            self.stop(self.decorated.status)
        yield self

    def update(self) -> Status:  # pragma: no cover - tick() is overridden
        return self.status


class Sleep(Behaviour):
    """RUNNING until `seconds` have passed on `clock`, then SUCCESS; 0 s: SUCCESS at once."""

    def __init__(self, name: str, seconds: float, clock: Callable[[], float]) -> None:
        super().__init__(name)
        self.seconds = seconds
        self.clock = clock
        self.until = 0.0
        self.first = True

    def initialise(self) -> None:
        self.until = self.clock() + self.seconds
        self.first = True

    def update(self) -> Status:
        if self.seconds <= 0:
            return Status.SUCCESS
        if self.first:
            self.first = False
            return Status.RUNNING
        left = self.until - self.clock()
        self.feedback_message = f"{max(left, 0.0):.1f} s to sleep"
        return Status.RUNNING if left > 0 else Status.SUCCESS


class Constant(Behaviour):
    """AlwaysSuccess / AlwaysFailure: `status` at once."""

    def __init__(self, name: str, status: Status) -> None:
        super().__init__(name)
        self.constant = status

    def update(self) -> Status:
        return self.constant


class KeepRunningUntilFailure(py_trees.decorators.Decorator):
    """RUNNING while the child succeeds or runs (a success restarts it); FAILURE when it fails."""

    def update(self) -> Status:
        if self.decorated.status == Status.FAILURE:
            return Status.FAILURE
        return Status.RUNNING


class RunOnce(py_trees.decorators.Decorator):
    """Runs the child to its end once; every later run returns that result untouched."""

    def __init__(self, name: str, child: Behaviour) -> None:
        super().__init__(name=name, child=child)
        self.result: Status | None = None

    def tick(self) -> Iterator[Behaviour]:
        if self.result is not None:
            self.status = self.result
            yield self
            return
        yield from super().tick()

    def update(self) -> Status:
        if self.decorated.status in _DONE:
            self.result = self.decorated.status
        return self.decorated.status


class ForEach(py_trees.decorators.Decorator):
    """The child once per item of `items()` (read when the node starts), one per tick.

    `start_item(item)` builds the child for an item and puts it under this node (the
    engine does it, so the snapshot shows the bound child). `stop_on` is the child status
    that ends the loop with that status; after the last item the loop ends with the
    other one. `current_item` and `position` say where the loop is, for the plan pane.
    """

    def __init__(self, name: str, child: Behaviour, items: Callable[[], tuple[str, ...]],
                 start_item: Callable[[str], Behaviour], stop_on: Status) -> None:
        super().__init__(name=name, child=child)
        self.items = items
        self.start_item = start_item
        self.stop_on = stop_on
        self.queue: list[str] = []
        self.total = 0
        self.current_item = ""
        self.child_running = False

    @property
    def position(self) -> int:
        """1 for the first item, 0 before the loop started."""
        return self.total - len(self.queue) if self.current_item else 0

    def tick(self) -> Iterator[Behaviour]:
        if self.status != Status.RUNNING:
            if not self._start():
                yield self
                return
        if not self.child_running:
            if not self.queue:
                self.stop(Status.FAILURE if self.stop_on == Status.SUCCESS else Status.SUCCESS)
                yield self
                return
            self.current_item = self.queue.pop(0)
            self.decorated = self.start_item(self.current_item)
            self.feedback_message = f"now: {self.current_item} ({self.position}/{self.total})"
        yield from self.decorated.tick()
        child = self.decorated.status
        self.child_running = child == Status.RUNNING
        if child == self.stop_on:
            self.stop(child)
        else:
            self.status = Status.RUNNING
        yield self

    def _start(self) -> bool:
        self.current_item = ""
        self.child_running = False
        try:
            self.queue = list(self.items())
        except LookupError as err:
            self.queue = []
            self.feedback_message = str(err.args[0]) if err.args else str(err)
            self.status = Status.FAILURE
            return False
        self.total = len(self.queue)
        self.status = Status.RUNNING
        return True

    def update(self) -> Status:  # pragma: no cover - tick() is overridden
        return self.status
