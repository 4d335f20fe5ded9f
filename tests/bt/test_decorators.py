"""Each decorator, with scripted children; the timeout runs on a clock the test moves."""

from __future__ import annotations

import pytest
from py_trees.common import Status as Pt

from diagbt_tui.bt import spec as s
from diagbt_tui.bt.behaviours import ScriptedLeaf, scripted_registry
from diagbt_tui.bt.engine import Engine, RunningTree, tick_until
from diagbt_tui.bt.snapshot import Status


class ManualClock:
    """Simulated time that only moves when the test says so."""

    def __init__(self) -> None:
        self.now = 0.0

    def __call__(self) -> float:
        return self.now


def load(tree: s.Node, clock: ManualClock | None = None) -> tuple[RunningTree, list[ScriptedLeaf]]:
    registry, made = scripted_registry("a")
    engine = Engine(registry, clock=clock or ManualClock())
    return engine.load(tree), made["a"]


def statuses(run: RunningTree, ticks: int) -> list[str]:
    return [run.tick().status.value[0] for _ in range(ticks)]


@pytest.mark.parametrize(("child", "want"), [("S", "F"), ("F", "S"), ("R", "R")])
def test_inverter_swaps_success_and_failure(child: str, want: str) -> None:
    run, _ = load(s.inverter(s.action("a", script=child)))
    assert statuses(run, 1) == [want]


@pytest.mark.parametrize(("child", "want"), [("S", "S"), ("F", "S"), ("R", "R")])
def test_force_success_turns_failure_into_success(child: str, want: str) -> None:
    run, _ = load(s.force_success(s.action("a", script=child)))
    assert statuses(run, 1) == [want]


def test_repeat_runs_its_child_times_times() -> None:
    run, (leaf,) = load(s.repeat(s.action("a", script="S"), times=3))
    assert statuses(run, 3) == ["R", "R", "S"]
    assert leaf.initialised == 3 and run.done


def test_repeat_fails_as_soon_as_its_child_fails() -> None:
    run, (leaf,) = load(s.repeat(s.action("a", script="SF"), times=3))
    assert statuses(run, 2) == ["R", "F"]
    assert run.snapshot().by_id()["0"].feedback == "failed on run 2/3"


def test_repeat_waits_for_a_running_child() -> None:
    run, (leaf,) = load(s.repeat(s.action("a", script="RSRS"), times=2))
    # as BT.CPP's Repeat: a child that finishes after running starts again in that tick
    assert statuses(run, 3) == ["R", "R", "S"]
    assert leaf.initialised == 2


def test_retry_tries_again_after_a_failure() -> None:
    run, (leaf,) = load(s.retry(s.action("a", script="FFS"), attempts=3))
    assert statuses(run, 3) == ["R", "R", "S"]
    assert leaf.initialised == 3


def test_retry_fails_on_the_last_attempt() -> None:
    run, (leaf,) = load(s.retry(s.action("a", script="F"), attempts=3))
    assert statuses(run, 3) == ["R", "R", "F"]
    assert leaf.initialised == 3 and run.done


def test_retry_with_one_attempt_is_the_child_itself() -> None:
    run, _ = load(s.retry(s.action("a", script="F"), attempts=1))
    assert statuses(run, 1) == ["F"]


def test_timeout_fails_and_cancels_a_child_that_runs_too_long_on_the_given_clock() -> None:
    clock = ManualClock()
    run, (leaf,) = load(s.timeout(s.action("a", script="R"), seconds=2), clock)
    assert statuses(run, 1) == ["R"]  # started at t = 0
    clock.now = 2.0
    assert statuses(run, 1) == ["R"]
    assert run.snapshot().by_id()["0"].feedback == "0.0 s left"
    clock.now = 2.5
    snap = run.tick()
    assert snap.status is Status.FAILURE
    assert snap.by_id()["0.0"].status is Status.INVALID and leaf.terminated == [Pt.INVALID]
    assert snap.by_id()["0"].feedback == "timed out after 2 s"


def test_timeout_passes_on_a_result_that_comes_in_time() -> None:
    clock = ManualClock()
    run, _ = load(s.timeout(s.action("a", script="RRF"), seconds=10), clock)
    for now in (1.0, 2.0, 3.0):
        clock.now = now
        snap = run.tick()
    assert snap.status is Status.FAILURE and snap.by_id()["0.0"].status is Status.FAILURE


def test_timeout_measures_from_its_own_start_not_from_the_tree_start() -> None:
    clock = ManualClock()
    tree = s.sequence(s.action("a", script="RS"), s.timeout(s.action("a", script="RRS"), seconds=3))
    run, _ = load(tree, clock)
    snap = tick_until(run, on_tick=lambda _snap: setattr(clock, "now", clock.now + 2.0))
    # the timeout starts at t = 2: at t = 4 its child still runs, 2 s in, well inside 3 s
    assert snap.status is Status.SUCCESS
