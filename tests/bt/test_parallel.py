"""Parallel M of N, as the paper states it: SUCCESS when M children succeed, FAILURE when
more than N - M fail. The table covers N = 3, M = 1..3 and every mix of child results."""

from __future__ import annotations

import itertools

import pytest
from py_trees.common import Status as Pt

from diagbt_tui.bt import spec as s
from diagbt_tui.bt.behaviours import scripted_registry
from diagbt_tui.bt.engine import Engine, tick_until
from diagbt_tui.bt.snapshot import Status

MIXES = ["".join(mix) for mix in itertools.product("SFR", repeat=3)]


def expected(mix: str, m: int) -> Status:
    """Independent of the engine: success once M succeeded; failure once the children
    that have succeeded or may still succeed (the running ones) cannot make M."""
    could_succeed = mix.count("S") + mix.count("R")
    if mix.count("S") >= m:
        return Status.SUCCESS
    if could_succeed < m:
        return Status.FAILURE
    return Status.RUNNING


def test_the_table_has_every_mix() -> None:
    assert len(MIXES) == 27 and len(set(MIXES)) == 27


@pytest.mark.parametrize("m", [1, 2, 3])
@pytest.mark.parametrize("mix", MIXES)
def test_parallel_m_of_3(mix: str, m: int) -> None:
    registry, made = scripted_registry("a")
    tree = s.parallel(*(s.action("a", script=letter) for letter in mix), success_threshold=m)
    run = Engine(registry).load(tree)
    snap = run.tick()
    want = expected(mix, m)
    assert snap.status is want
    children = [snap.by_id()[f"0.{i}"].status.value[0] for i in range(3)]
    if want is Status.RUNNING:
        assert children == list(mix)
    else:  # finished: running children were stopped, finished ones keep their result,
        # the ones after the child that decided were not ticked (BT.CPP's Parallel)
        ticked = deciding_child(mix, m) + 1
        assert children == [("I" if letter == "R" else letter) for letter in mix[:ticked]] + \
            ["I"] * (3 - ticked)
        for letter, leaf in zip(mix[:ticked], made["a"][:ticked], strict=True):
            if letter == "R":
                assert leaf.terminated == [Pt.INVALID]


def deciding_child(mix: str, m: int) -> int:
    """The index of the child after whose tick the outcome is known."""
    for index in range(len(mix)):
        ticked = mix[: index + 1]
        rest = len(mix) - index - 1
        if ticked.count("S") >= m or ticked.count("S") + ticked.count("R") + rest < m:
            return index
    return len(mix) - 1


def test_default_threshold_is_all_children() -> None:
    registry, _ = scripted_registry("a")
    run = Engine(registry).load(s.parallel(s.action("a", script="S"), s.action("a", script="RS")))
    assert run.tick().status is Status.RUNNING
    assert run.tick().status is Status.SUCCESS


def test_finished_children_are_not_ticked_again_while_the_parallel_runs() -> None:
    registry, made = scripted_registry("a")
    run = Engine(registry).load(
        s.parallel(s.action("a", script="SF"), s.action("a", script="RRRS"))
    )
    snap = tick_until(run)
    assert snap.status is Status.SUCCESS and snap.tick == 4
    first, second = made["a"]
    assert (first.ticks, first.initialised) == (1, 1)  # "F" would have come on tick 2
    assert (second.ticks, second.initialised) == (4, 1)


def test_two_of_three_fails_as_soon_as_two_have_failed() -> None:
    registry, made = scripted_registry("a")
    run = Engine(registry).load(
        s.parallel(
            s.action("a", script="RF"),
            s.action("a", script="RRRRS"),
            s.action("a", script="RRF"),
            success_threshold=2,
        )
    )
    assert [run.tick().status for _ in range(3)] == [Status.RUNNING] * 2 + [Status.FAILURE]
    assert made["a"][1].terminated == [Pt.INVALID]  # the still-running one was cancelled
    assert run.tick().tick == 3  # done: not ticked again
