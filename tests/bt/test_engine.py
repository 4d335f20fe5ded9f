"""The engine compiles a spec once, ticks it on py_trees and reports every node's status.

Leaves are ScriptedLeaf: each plays a script of statuses (R, S, F), one per tick.
`marks(snap)` gives every node's status letter (I for INVALID) by id.
"""

from __future__ import annotations

from collections.abc import Mapping

import pytest
from py_trees.common import Status as Pt

from diagbt_tui.bt import edit
from diagbt_tui.bt import spec as s
from diagbt_tui.bt.behaviours import ScriptedLeaf, scripted_registry
from diagbt_tui.bt.engine import Engine, tick_until
from diagbt_tui.bt.snapshot import Snapshot, Status
from diagbt_tui.errors import TreeSpecError, UnknownNodeError


def marks(snap: Snapshot) -> dict[str, str]:
    return {state.id: state.status.value[0] for state in snap.nodes}


def a(script: str) -> s.Node:
    return s.action("a", script=script)


@pytest.fixture
def engine() -> Engine:
    registry, _ = scripted_registry("a", "b")
    return Engine(registry)


def test_a_sequence_runs_its_children_in_order_and_succeeds_when_all_do(engine: Engine) -> None:
    run = engine.load(s.sequence(a("RS"), a("S")))
    assert marks(run.tick()) == {"0": "R", "0.0": "R", "0.1": "I"}
    assert marks(run.tick()) == {"0": "S", "0.0": "S", "0.1": "S"}
    assert run.done and run.status is Status.SUCCESS


def test_a_sequence_fails_at_the_first_failure_and_never_ticks_the_rest(engine: Engine) -> None:
    run = engine.load(s.sequence(a("S"), a("F"), a("S")))
    assert marks(run.tick()) == {"0": "F", "0.0": "S", "0.1": "F", "0.2": "I"}


def test_a_fallback_succeeds_at_the_first_success_and_keeps_failures_visible(
    engine: Engine,
) -> None:
    run = engine.load(s.fallback(a("F"), a("RS"), a("S")))
    assert marks(run.tick()) == {"0": "R", "0.0": "F", "0.1": "R", "0.2": "I"}
    assert marks(run.tick()) == {"0": "S", "0.0": "F", "0.1": "S", "0.2": "I"}


def test_a_fallback_fails_when_every_child_fails(engine: Engine) -> None:
    run = engine.load(s.fallback(a("F"), a("F")))
    assert marks(run.tick()) == {"0": "F", "0.0": "F", "0.1": "F"}


def test_memory_a_running_child_is_resumed_and_earlier_ones_are_not_rechecked() -> None:
    registry, made = scripted_registry("check", "move")
    run = Engine(registry).load(
        s.sequence(s.action("check", script="SF"), s.action("move", script="RRS"))
    )
    tick_until(run)
    assert run.status is Status.SUCCESS  # check would fail if it were ticked again
    assert made["check"][0].ticks == 1
    assert made["move"][0].initialised == 1 and made["move"][0].ticks == 3


def test_feedback_messages_reach_the_snapshot(engine: Engine) -> None:
    run = engine.load(s.sequence(a("RRS")))
    run.tick()
    assert run.tick().by_id()["0.0"].feedback == "tick 2"


def test_snapshot_ids_are_the_spec_ids_parents_first(engine: Engine) -> None:
    tree = s.sequence(
        s.fallback(a("F"), s.inverter(a("F"))), s.parallel(a("S"), a("R"), success_threshold=1)
    )
    snap = engine.load(tree).snapshot()
    assert [state.id for state in snap.nodes] == [node_id for node_id, _ in s.iter_nodes(tree)]
    assert [state.node for state in snap.nodes] == [node for _, node in s.iter_nodes(tree)]
    assert snap.tick == 0 and {state.status for state in snap.nodes} == {Status.INVALID}


def test_unbound_names_are_all_listed_before_anything_runs() -> None:
    registry, made = scripted_registry("a")
    tree = s.sequence(a("S"), s.action("fly"), s.condition("is_purple"), s.subtree("dance"))
    with pytest.raises(UnknownNodeError) as caught:
        Engine(registry).load(tree)
    assert caught.value.names == ["dance", "fly", "is_purple"]
    assert made["a"] == []  # nothing was even built
    assert Engine(registry).unbound(tree) == ["dance", "fly", "is_purple"]


def test_halt_cancels_running_behaviours_and_resets_the_tree() -> None:
    registry, made = scripted_registry("a")
    run = Engine(registry).load(s.parallel(a("R"), a("R")))
    run.tick()
    run.halt()
    assert run.status is Status.INVALID and not run.done
    assert set(marks(run.snapshot()).values()) == {"I"}
    assert [leaf.terminated for leaf in made["a"]] == [[Pt.INVALID], [Pt.INVALID]]
    run.tick()  # a fresh run starts
    assert [leaf.initialised for leaf in made["a"]] == [2, 2]


def test_a_finished_tree_is_not_ticked_again(engine: Engine) -> None:
    run = engine.load(a("S"))
    run.tick()
    assert run.tick().tick == 1 and run.done


def test_tick_until_stops_at_a_condition_and_calls_on_tick(engine: Engine) -> None:
    run = engine.load(s.sequence(a("RRRS"), a("S")))
    seen: list[int] = []
    snap = tick_until(run, lambda sn: sn.tick == 2, on_tick=lambda sn: seen.append(sn.tick))
    assert snap.tick == 2 and seen == [1, 2] and not run.done
    assert tick_until(run).status is Status.SUCCESS and run.tick_count == 4


# --- subtrees ------------------------------------------------------------------------

SKILLS: dict[str, s.Node] = {
    # fetch(object): find it, then take it; the store substitutes "{object}" for us.
    "fetch": s.sequence(s.subtree("find", object="{object}"), s.action("take", object="{object}")),
    "find": s.fallback(
        s.condition("sees", object="{object}"), s.action("search", object="{object}")
    ),
    "loop": s.subtree("loop"),
}


def resolve(name: str, args: Mapping[str, s.ArgValue]) -> s.Node:
    """A tiny skill store: substitute the call's arguments into the skill's tree."""
    tree = SKILLS[name]  # KeyError means unknown, the engine reports it
    out = tree
    for node_id, node in s.iter_nodes(tree):
        if node.is_leaf and node.args:
            filled = {k: args.get(str(v).strip("{}"), v) for k, v in node.args}
            out = edit.replace(out, node_id, s.Node(node.type, node.name, tuple(filled.items())))
    return out


def test_a_subtree_is_inlined_with_its_arguments_under_the_subtree_id() -> None:
    registry, made = scripted_registry("sees", "search", "take")
    run = Engine(registry, resolve_subtree=resolve).load(
        s.sequence(s.action("take", object="cup"), s.subtree("fetch", object="keys"))
    )
    snap = tick_until(run)
    assert run.status is Status.SUCCESS
    ids = [state.id for state in snap.nodes]
    assert ids == ["0", "0.0", "0.1", "0.1.0", "0.1.0.0", "0.1.0.0.0", "0.1.0.0.0.0",
                   "0.1.0.0.0.1", "0.1.0.1"]
    by_id = snap.by_id()
    assert by_id["0.1"].node == s.subtree("fetch", object="keys")
    assert by_id["0.1.0.1"].node == s.action("take", object="keys")
    assert by_id["0.1.0.0.0.0"].node == s.condition("sees", object="keys")
    assert marks(snap)["0.1.0.0.0.1"] == "I"  # sees succeeded, no search needed
    assert [leaf.name for leaf in made["take"]] == ["take(object=cup)", "take(object=keys)"]


def test_a_subtree_reports_its_inner_feedback() -> None:
    registry, _ = scripted_registry("take")
    registry.condition("sees", lambda label, args: ScriptedLeaf(label, "F"))
    registry.action("search", lambda label, args: ScriptedLeaf(label, "RS"))
    run = Engine(registry, resolve_subtree=resolve).load(s.subtree("find", object="x"))
    snap = run.tick()
    assert marks(snap) == {"0": "R", "0.0": "R", "0.0.0": "F", "0.0.1": "R"}
    assert snap.by_id()["0"].feedback == "tick 1"  # the running search's feedback
    assert marks(run.tick()) == {"0": "S", "0.0": "S", "0.0.0": "F", "0.0.1": "S"}


def test_an_unknown_skill_is_an_unbound_name() -> None:
    registry, _ = scripted_registry("a")
    with pytest.raises(UnknownNodeError, match="unknown node\\(s\\): nope"):
        Engine(registry, resolve_subtree=resolve).load(s.sequence(s.subtree("nope")))
    with pytest.raises(UnknownNodeError, match="fetch"):
        Engine(registry).load(s.subtree("fetch", object="x"))  # no resolver at all


def test_names_inside_skills_are_checked_too() -> None:
    registry, _ = scripted_registry("take")
    with pytest.raises(UnknownNodeError) as caught:
        Engine(registry, resolve_subtree=resolve).load(s.subtree("fetch", object="x"))
    assert caught.value.names == ["search", "sees"]


def test_a_skill_calling_itself_is_stopped_at_the_depth_limit() -> None:
    registry, _ = scripted_registry("a")
    with pytest.raises(TreeSpecError, match="more than 8 deep"):
        Engine(registry, resolve_subtree=resolve).load(s.subtree("loop"))


def test_inlined_ids_follow_their_subtree_when_an_edit_moves_it() -> None:
    registry, made = scripted_registry("sees", "search", "take")
    run = Engine(registry, resolve_subtree=resolve).load(
        s.sequence(s.action("take", object="cup", script="RS"), s.subtree("find", object="keys"))
    )
    run.tick()
    run.insert("0", 0, s.action("take", object="mug"))
    ids = [state.id for state in run.snapshot().nodes]
    assert ids == ["0", "0.0", "0.1", "0.2", "0.2.0", "0.2.0.0", "0.2.0.1"]
    assert run.snapshot().by_id()["0.2.0.0"].node == s.condition("sees", object="keys")
    assert tick_until(run).status is Status.SUCCESS
    assert marks(run.snapshot())["0.2.0.0"] == "S"


def test_a_stopped_node_shows_no_stale_feedback(engine: Engine) -> None:
    run = engine.load(s.parallel(a("RS"), a("R"), success_threshold=1))
    assert run.tick().by_id()["0.1"].feedback == "tick 1"
    snap = run.tick()
    assert snap.by_id()["0.1"].status is Status.INVALID and snap.by_id()["0.1"].feedback == ""
    assert snap.by_id()["0.0"].feedback == "tick 2"


def test_steps_loaded_as_done_show_succeeded_and_never_run(engine: Engine) -> None:
    # a failing script would fail the sequence if the done steps were ticked
    tree = s.sequence(a("F"), s.sequence(a("F"), a("F")), a("RS"))
    run = engine.load(tree, done=["0.0", "0.1"])
    assert marks(run.snapshot()) == {"0": "I", "0.0": "S", "0.1": "S", "0.1.0": "S",
                                     "0.1.1": "S", "0.2": "I"}
    assert marks(run.tick())["0.2"] == "R"
    assert marks(run.tick()) == {"0": "S", "0.0": "S", "0.1": "S", "0.1.0": "S",
                                 "0.1.1": "S", "0.2": "S"}
    assert run.spec == tree
