"""Our py_trees composites and decorators, where py_trees' own do not fit.

- `Sequence` / `Fallback`: memory composites whose resume point is read from the
  children's statuses, not from a remembered child. A sequence ticks, in order, each
  child that has not succeeded in this run; a fallback each child that has not failed.
  In an untouched tree that is exactly py_trees' `memory=True`; after an edit it means
  a newly inserted (or replaced) child runs when its turn comes, and finished children
  keep their status (py_trees' Selector clears its failed children each tick).
- `ParallelMofN`: the paper's parallel: SUCCESS when M children succeed, FAILURE when
  more than N - M fail, decided after each child as BT.CPP's Parallel does (the later
  children are not ticked then). Finished children are not ticked again in this run;
  when the parallel finishes, children still running are stopped (terminate() cancels).
- `ClockTimeout`: py_trees' Timeout measured with an injected clock (simulation time).
- `Repeat`: py_trees' Repeat, but finishes at `>= times` so a re-opened repeat ends;
  `Repeat` and `Retry` tick as BT.CPP's do (`tick_cycles`).
- `SubtreeCall`: the node a learned skill call compiles to; mirrors its inlined tree.

`reopen()` is called by the engine when an edit re-opens a finished node (see engine).
"""

from __future__ import annotations

from collections.abc import Callable, Iterator, Mapping
from collections.abc import Sequence as Seq

import py_trees
from py_trees.behaviour import Behaviour
from py_trees.common import Status

from diagbt_tui.bt.registry import BehaviourFactory, Registry
from diagbt_tui.bt.spec import ArgValue


def start_new_run(composite: py_trees.composites.Composite) -> None:
    """A composite ticked afresh forgets its children's results from the last run."""
    for child in composite.children:
        if child.status != Status.INVALID:
            child.stop(Status.INVALID)
    composite.initialise()


class ResumingComposite(py_trees.composites.Composite):
    """Shared tick for Sequence and Fallback: resume at the first child not yet `passed`."""

    passed: Status  # the child status that lets the composite move on to the next child

    def resume_child(self) -> Behaviour | None:
        """The child the next tick continues with, or None if every child has passed."""
        return next((c for c in self.children if c.status != self.passed), None)

    def settle(self) -> None:
        """Stop (cancel) running children the next tick would not continue with."""
        target = self.resume_child()
        for child in self.children:
            if child is not target and child.status == Status.RUNNING:
                child.stop(Status.INVALID)

    def tick(self) -> Iterator[Behaviour]:
        if self.status != Status.RUNNING:
            start_new_run(self)
        while True:
            nxt = self.resume_child()
            if nxt is None:
                self.current_child = self.children[-1] if self.children else None
                self.stop(self.passed)
                yield self
                return
            child = nxt
            self.settle()
            self.current_child = child
            yield from child.tick()
            if child.status == self.passed:
                continue
            if child.status == Status.RUNNING:
                self.status = Status.RUNNING
            else:
                self.stop(child.status)
            yield self
            return


class Sequence(ResumingComposite, py_trees.composites.Sequence):
    """Memory sequence: each child that has not succeeded in this run, in order."""

    passed = Status.SUCCESS

    def __init__(self, name: str, children: Seq[Behaviour] | None = None) -> None:
        py_trees.composites.Sequence.__init__(self, name, memory=True, children=children)


class Fallback(ResumingComposite, py_trees.composites.Selector):
    """Memory fallback: each child that has not failed in this run, in order."""

    passed = Status.FAILURE

    def __init__(self, name: str, children: Seq[Behaviour] | None = None) -> None:
        py_trees.composites.Selector.__init__(self, name, memory=True, children=children)


class ParallelMofN(py_trees.composites.Composite):
    """SUCCESS once M children succeeded, FAILURE once more than N - M failed.

    `success_threshold` None means M = N. Children that finished are not ticked again
    until the parallel starts a new run; on finishing, running children are stopped.
    """

    def __init__(
        self,
        name: str,
        success_threshold: int | None = None,
        children: Seq[Behaviour] | None = None,
    ) -> None:
        super().__init__(name, children)
        self.success_threshold = success_threshold

    @property
    def threshold(self) -> int:
        """M: children that must succeed."""
        n = len(self.children)
        return n if self.success_threshold is None else min(self.success_threshold, n)

    def tick(self) -> Iterator[Behaviour]:
        if self.status != Status.RUNNING:
            start_new_run(self)
        for child in self.children:  # decided as soon as it can be, as BT.CPP's Parallel
            if child.status not in (Status.SUCCESS, Status.FAILURE):
                yield from child.tick()
            if self.verdict() != Status.RUNNING:
                break
        new_status = self.verdict()
        self.feedback_message = self._progress()
        self.current_child = self.children[-1] if self.children else None
        if new_status != Status.RUNNING:
            self.stop(new_status)
        self.status = new_status
        yield self

    def verdict(self) -> Status:
        """The parallel's status given its children's statuses as they are now."""
        successes = sum(c.status == Status.SUCCESS for c in self.children)
        failures = sum(c.status == Status.FAILURE for c in self.children)
        m, n = self.threshold, len(self.children)
        if successes >= m:
            return Status.SUCCESS
        if failures > n - m:
            return Status.FAILURE
        return Status.RUNNING

    def _progress(self) -> str:
        successes = sum(c.status == Status.SUCCESS for c in self.children)
        failures = sum(c.status == Status.FAILURE for c in self.children)
        return f"{successes}/{self.threshold} succeeded, {failures} failed"

    def stop(self, new_status: Status = Status.INVALID) -> None:
        for child in self.children:
            if child.status == Status.RUNNING:
                child.stop(Status.INVALID)
        super().stop(new_status)


class ClockTimeout(py_trees.decorators.Timeout):
    """FAILURE (child stopped) if the child still runs `duration` seconds after it started.

    Time is read from `clock`, so in the simulation it is simulated time.
    """

    def __init__(
        self, name: str, child: Behaviour, duration: float, clock: Callable[[], float]
    ) -> None:
        super().__init__(name=name, child=child, duration=duration)
        self.clock = clock

    def initialise(self) -> None:
        self.finish_time = self.clock() + self.duration
        self.feedback_message = ""

    def reopen(self) -> None:
        """An edit re-opened this timeout: give the new work a fresh deadline."""
        self.initialise()

    def update(self) -> Status:
        now = self.clock()
        if self.decorated.status == Status.RUNNING and now > self.finish_time:
            self.feedback_message = f"timed out after {self.duration:g} s"
            self.decorated.stop(Status.INVALID)
            return Status.FAILURE
        if self.decorated.status == Status.RUNNING:
            self.feedback_message = f"{self.finish_time - now:.1f} s left"
        else:
            self.feedback_message = ""
        return self.decorated.status


def tick_cycles(decorator: py_trees.decorators.Decorator) -> Iterator[Behaviour]:
    """The tick of BT.CPP's Repeat and RetryUntilSuccessful: a child that finishes after
    running starts its next cycle in the same tick; one that finished at once waits for
    the next tick (so a loop of instant children stays interruptible)."""
    if decorator.status != Status.RUNNING:
        decorator.initialise()
    for _ in range(2):
        was_running = decorator.decorated.status == Status.RUNNING
        yield from decorator.decorated.tick()
        new_status = decorator.update()
        if new_status != Status.RUNNING:
            decorator.stop(new_status)
            yield decorator
            return
        if decorator.decorated.status == Status.RUNNING or not was_running:
            break
    decorator.status = Status.RUNNING
    yield decorator


class Repeat(py_trees.decorators.Repeat):
    """Runs the child `times` times in a row; FAILURE as soon as it fails."""

    def tick(self) -> Iterator[Behaviour]:
        yield from tick_cycles(self)

    def update(self) -> Status:
        child = self.decorated.status
        if child == Status.FAILURE:
            self.feedback_message = f"failed on run {self.success + 1}/{self.num_success}"
            return Status.FAILURE
        if child == Status.SUCCESS:
            self.success += 1
        self.feedback_message = f"{self.success}/{self.num_success} done"
        return Status.SUCCESS if self.success >= self.num_success else Status.RUNNING


class Retry(py_trees.decorators.Retry):
    """Re-runs a failing child, `num_failures` tries in all (BT.CPP's cycle tick)."""

    def tick(self) -> Iterator[Behaviour]:
        yield from tick_cycles(self)


class SubtreeCall(py_trees.decorators.Decorator):
    """A learned skill's call: reports its inlined tree's status and deepest feedback."""

    def update(self) -> Status:
        tip = self.decorated.tip()
        self.feedback_message = tip.feedback_message if tip is not None else ""
        return self.decorated.status


class ScriptedLeaf(Behaviour):
    """A leaf that plays a script of statuses, one per tick, for tests and demos.

    The script is text: R (running), S (success), F (failure), e.g. "RRS"; it advances
    on every tick across runs and repeats its last letter once played. It counts its
    initialise() calls and records every terminate() status, so a test can tell a
    resumed behaviour from a restarted one.
    """

    LETTERS = {"R": Status.RUNNING, "S": Status.SUCCESS, "F": Status.FAILURE}

    def __init__(self, name: str, script: str) -> None:
        super().__init__(name)
        if not script or set(script) - set(self.LETTERS):
            raise ValueError(f"a script is letters R, S, F, got {script!r}")
        self.script = script
        self.ticks = 0
        self.initialised = 0
        self.terminated: list[Status] = []

    def initialise(self) -> None:
        self.initialised += 1

    def update(self) -> Status:
        letter = self.script[min(self.ticks, len(self.script) - 1)]
        self.ticks += 1
        self.feedback_message = f"tick {self.ticks}"
        return self.LETTERS[letter]

    def terminate(self, new_status: Status) -> None:
        self.terminated.append(new_status)


def scripted_registry(*names: str) -> tuple[Registry, dict[str, list[ScriptedLeaf]]]:
    """A registry binding each name to ScriptedLeaf, scripted by the leaf's `script` arg.

    Every leaf built is appended to `made[name]`, so a test can inspect its counters.
    Without a `script` argument a leaf succeeds at once.
    """
    registry = Registry()
    made: dict[str, list[ScriptedLeaf]] = {name: [] for name in names}

    def factory_for(name: str) -> BehaviourFactory:
        def build(label: str, args: Mapping[str, ArgValue]) -> Behaviour:
            leaf = ScriptedLeaf(label, str(args.get("script", "S")))
            made[name].append(leaf)
            return leaf

        return build

    for name in names:
        registry.action(name, factory_for(name))
    return registry, made
