"""Spec edits by node id, and the same edits applied to a running tree.

In a running tree everything the edit does not touch keeps its state: finished steps
are not redone (their initialise() count stays), a running step keeps running.
"""

from __future__ import annotations

import pytest
from hypothesis import given, settings
from hypothesis import strategies as st
from py_trees.common import Status as Pt

from diagbt_tui.bt import edit
from diagbt_tui.bt import spec as s
from diagbt_tui.bt.behaviours import ScriptedLeaf, scripted_registry
from diagbt_tui.bt.engine import Engine, RunningTree, tick_until
from diagbt_tui.bt.snapshot import Snapshot, Status
from diagbt_tui.errors import TreeSpecError, UnknownNodeError, WorldError

TREE = s.sequence(
    s.fallback(s.condition("is_open", target="door"), s.action("open", target="door")),
    s.action("go_to", target="kitchen"),
    s.retry(s.action("pick", object="cup"), attempts=2),
)

# --- pure spec edits --------------------------------------------------------------------


def test_replace_puts_a_new_subtree_at_an_id_and_leaves_the_original_alone() -> None:
    new = edit.replace(TREE, "0.1", s.action("go_to", target="bedroom"))
    assert s.get_node(new, "0.1") == s.action("go_to", target="bedroom")
    assert s.get_node(TREE, "0.1") == s.action("go_to", target="kitchen")
    assert edit.replace(TREE, "0", s.action("x")) == s.action("x")


def test_insert_goes_under_a_composite_at_any_position_including_the_end() -> None:
    say = s.action("say", text="hi")
    assert edit.insert(TREE, "0", 0, say).children[0] == say
    assert edit.insert(TREE, "0", 3, say).children[3] == say
    assert edit.insert(TREE, "0.0", 1, say).children[0].children == (
        s.condition("is_open", target="door"), say, s.action("open", target="door"))


@pytest.mark.parametrize(
    ("parent", "index", "message"),
    [("0.2", 0, "only insert under a composite"), ("0", 4, "between 0 and 3"),
     ("0.9", 0, "no such node"), ("0.1", 0, "only insert under a composite")],
)
def test_insert_refuses_impossible_places(parent: str, index: int, message: str) -> None:
    with pytest.raises(TreeSpecError, match=message):
        edit.insert(TREE, parent, index, s.action("x"))


def test_remove_takes_a_child_out() -> None:
    assert edit.remove(TREE, "0.1").children == (TREE.children[0], TREE.children[2])


def test_removing_an_only_child_removes_its_parent_too() -> None:
    assert edit.removed_id(TREE, "0.2.0") == "0.2"  # the retry goes with its only child
    assert edit.remove(TREE, "0.2.0") == s.sequence(TREE.children[0], TREE.children[1])
    nested = s.sequence(s.action("a"), s.inverter(s.sequence(s.action("b"))))
    assert edit.remove(nested, "0.1.0.0") == s.sequence(s.action("a"))


def test_removing_everything_is_refused() -> None:
    with pytest.raises(TreeSpecError, match="cannot remove the whole tree"):
        edit.remove(TREE, "0")
    with pytest.raises(TreeSpecError, match="cannot remove the whole tree"):
        edit.remove(s.inverter(s.action("a")), "0.0")


def test_removing_from_a_parallel_lowers_m_to_the_new_n() -> None:
    par = s.parallel(s.action("a"), s.action("b"), s.action("c"), success_threshold=3)
    assert edit.remove(par, "0.2").threshold == 2
    two_of_three = s.parallel(s.action("a"), s.action("b"), s.action("c"), success_threshold=2)
    assert edit.remove(two_of_three, "0.0").threshold == 2
    one_of_three = s.parallel(s.action("a"), s.action("b"), s.action("c"), success_threshold=1)
    assert edit.remove(one_of_three, "0.0").threshold == 1


PRUNED = [
    TREE,
    s.inverter(s.action("a")),
    s.parallel(s.action("a"), s.sequence(s.action("b")), s.action("c"), success_threshold=2),
    s.parallel(s.action("a"), s.retry(s.action("b"), attempts=3), success_threshold=1),
    s.sequence(s.action("a"), s.inverter(s.sequence(s.action("b"))), s.timeout(
        s.fallback(s.action("c"), s.action("d")), seconds=5)),
]


@pytest.mark.parametrize("tree", PRUNED)
def test_prune_is_remove_and_none_where_nothing_is_left(tree: s.Node) -> None:
    """The dialogue drops finished or refused steps with prune: the same edit as remove
    (parents left empty go too, a parallel keeps its M), None for the whole plan."""
    for node_id, _ in s.iter_nodes(tree):
        pruned = edit.prune(tree, node_id)
        if _removable(tree, node_id):
            assert pruned == edit.remove(tree, node_id), node_id
        else:
            assert pruned is None, node_id
    two_of_three = PRUNED[2]
    assert edit.prune(two_of_three, "0.1.0").threshold == 2  # M = N: the default
    assert edit.prune(two_of_three, "0.1.0").success_threshold is None


def test_wrap_puts_a_decorator_around_a_node() -> None:
    new = edit.wrap(TREE, "0.1", lambda node: s.timeout(node, seconds=30))
    assert s.get_node(new, "0.1") == s.timeout(s.action("go_to", target="kitchen"), seconds=30)


def test_find_returns_ids_depth_first() -> None:
    assert edit.find(TREE, lambda node: node.name == "open") == ["0.0.1"]
    assert edit.find(TREE, lambda node: node.is_leaf) == ["0.0.0", "0.0.1", "0.1", "0.2.0"]
    assert edit.find(TREE, lambda node: node.name == "fly") == []


# --- edits of a running tree --------------------------------------------------------------

NAMES = ("a", "b", "c", "d", "x")


def marks(snap: Snapshot) -> dict[str, str]:
    return {state.id: state.status.value[0] for state in snap.nodes}


def leaf(name: str, script: str = "S") -> s.Node:
    return s.action(name, script=script)


class Rig:
    """A loaded tree plus every scripted leaf it built, by registered name."""

    def __init__(self, tree: s.Node) -> None:
        registry, self.made = scripted_registry(*NAMES)
        self.registry = registry
        self.now = 0.0
        self.run: RunningTree = Engine(registry, clock=lambda: self.now).load(tree)

    def one(self, name: str) -> ScriptedLeaf:
        (only,) = self.made[name]
        return only

    def initialised(self) -> dict[str, list[int]]:
        return {name: [leaf.initialised for leaf in leaves] for name, leaves in self.made.items()
                if leaves}


def assert_ids_match(run: RunningTree) -> None:
    ids = [state.id for state in run.snapshot().nodes]
    assert ids == [node_id for node_id, _ in s.iter_nodes(run.spec)]


@pytest.fixture
def midway() -> Rig:
    """a and b done, c running (it would run for ever), d still to come."""
    rig = Rig(s.sequence(leaf("a", "RS"), leaf("b"), leaf("c", "R"), leaf("d")))
    for _ in range(3):
        rig.run.tick()
    assert marks(rig.run.snapshot()) == {"0": "R", "0.0": "S", "0.1": "S", "0.2": "R", "0.3": "I"}
    return rig


def test_replacing_the_running_step_stops_it_and_runs_the_new_one_without_redoing_the_rest(
    midway: Rig,
) -> None:
    run = midway.run
    old_c = midway.one("c")
    spec = run.replace("0.2", leaf("x", "RS"))
    assert spec == run.spec and s.get_node(spec, "0.2") == leaf("x", "RS")
    assert old_c.terminated == [Pt.INVALID]  # its motion was cancelled
    assert marks(run.tick()) == {"0": "R", "0.0": "S", "0.1": "S", "0.2": "R", "0.3": "I"}
    assert tick_until(run).status is Status.SUCCESS
    assert midway.initialised() == {"a": [1], "b": [1], "c": [1], "d": [1], "x": [1]}
    assert_ids_match(run)


def test_replacing_back_is_an_undo_that_still_does_not_redo_finished_steps(midway: Rig) -> None:
    run = midway.run
    original = s.get_node(run.spec, "0.2")
    run.replace("0.2", leaf("x", "R"))
    run.tick()
    run.replace("0.2", original)
    assert run.spec == s.sequence(leaf("a", "RS"), leaf("b"), leaf("c", "R"), leaf("d"))
    assert midway.made["x"][0].terminated == [Pt.INVALID]
    assert marks(run.tick())["0.2"] == "R"
    assert midway.initialised() == {"a": [1], "b": [1], "c": [1, 1], "d": [0], "x": [1]}


def test_inserting_after_the_running_step_leaves_it_running_untouched(midway: Rig) -> None:
    run = midway.run
    c = midway.one("c")
    run.insert("0", 3, leaf("x"))
    run.tick()
    assert midway.one("c") is c and c.initialised == 1 and c.terminated == []
    assert c.ticks == 3
    assert marks(run.snapshot()) == {
        "0": "R", "0.0": "S", "0.1": "S", "0.2": "R", "0.3": "I", "0.4": "I"}
    assert_ids_match(run)


def test_inserting_at_the_running_step_runs_the_new_step_next_then_restarts_the_interrupted(
    midway: Rig,
) -> None:
    run = midway.run
    c = midway.one("c")
    run.insert("0", 2, leaf("x", "RS"))
    assert c.terminated == [Pt.INVALID]  # paused at once, not on the next tick
    assert marks(run.snapshot()) == {
        "0": "R", "0.0": "S", "0.1": "S", "0.2": "I", "0.3": "I", "0.4": "I"}
    assert marks(run.tick()) == {
        "0": "R", "0.0": "S", "0.1": "S", "0.2": "R", "0.3": "I", "0.4": "I"}
    assert marks(run.tick())["0.3"] == "R"  # x done, c started again
    assert c.initialised == 2
    assert midway.initialised() == {"a": [1], "b": [1], "c": [2], "d": [0], "x": [1]}


def test_inserting_before_finished_steps_runs_the_new_step_but_does_not_redo_them(
    midway: Rig,
) -> None:
    run = midway.run
    run.insert("0", 0, leaf("x"))
    snap = run.tick()  # x succeeds at once; a and b are skipped; c restarts
    assert marks(snap) == {"0": "R", "0.0": "S", "0.1": "S", "0.2": "S", "0.3": "R", "0.4": "I"}
    assert midway.initialised() == {"a": [1], "b": [1], "c": [2], "d": [0], "x": [1]}


def test_removing_the_running_step_cancels_it_and_moves_on(midway: Rig) -> None:
    run = midway.run
    run.remove("0.2")
    assert midway.one("c").terminated == [Pt.INVALID]
    assert marks(run.tick()) == {"0": "S", "0.0": "S", "0.1": "S", "0.2": "S"}
    assert midway.initialised() == {"a": [1], "b": [1], "c": [1], "d": [1]}


def test_removing_a_finished_or_future_step_keeps_the_running_one(midway: Rig) -> None:
    run = midway.run
    run.remove("0.0")
    run.remove("0.2")  # d, now at index 2
    c = midway.one("c")
    assert run.spec == s.sequence(leaf("b"), leaf("c", "R"))
    assert marks(run.tick()) == {"0": "R", "0.0": "S", "0.1": "R"}
    assert c.terminated == [] and c.initialised == 1
    assert midway.one("d").initialised == 0


def test_an_edit_naming_an_unknown_action_changes_nothing(midway: Rig) -> None:
    run = midway.run
    before = run.spec
    with pytest.raises(UnknownNodeError, match="fly"):
        run.replace("0.2", s.action("fly"))
    with pytest.raises(TreeSpecError):
        run.insert("0.2", 0, leaf("x"))
    assert run.spec == before and midway.one("c").terminated == []
    assert marks(run.tick())["0.2"] == "R"


def test_appending_to_a_finished_sequence_runs_only_the_new_step() -> None:
    rig = Rig(s.sequence(leaf("a"), leaf("b")))
    rig.run.tick()
    assert rig.run.done
    rig.run.insert("0", 2, leaf("x", "RS"))
    assert not rig.run.done
    assert marks(rig.run.tick()) == {"0": "R", "0.0": "S", "0.1": "S", "0.2": "R"}
    assert tick_until(rig.run).status is Status.SUCCESS
    assert rig.initialised() == {"a": [1], "b": [1], "x": [1]}


def test_replacing_the_failed_step_of_a_failed_tree_resumes_from_there() -> None:
    rig = Rig(s.sequence(leaf("a"), s.sequence(leaf("b"), leaf("c", "F")), leaf("d")))
    rig.run.tick()
    assert rig.run.status is Status.FAILURE
    rig.run.replace("0.1.1", leaf("x"))
    snap = rig.run.tick()
    assert marks(snap) == {"0": "S", "0.0": "S", "0.1": "S", "0.1.0": "S", "0.1.1": "S", "0.2": "S"}
    assert rig.initialised() == {"a": [1], "b": [1], "c": [1], "d": [1], "x": [1]}


def test_an_edit_behind_the_deciding_step_keeps_a_finished_result() -> None:
    rig = Rig(s.sequence(s.fallback(leaf("a"), leaf("b")), leaf("c", "F"), leaf("d")))
    rig.run.tick()
    rig.run.replace("0.0.1", leaf("x"))  # an alternative that was never needed
    rig.run.insert("0", 3, leaf("x"))  # after the step that failed
    assert rig.run.status is Status.FAILURE and rig.run.done


def test_inserting_into_a_running_parallel_ticks_the_new_child_and_keeps_the_others() -> None:
    rig = Rig(s.parallel(leaf("a", "R"), leaf("b", "RRS"), leaf("c", "R"), success_threshold=2))
    rig.run.tick()
    rig.run.insert("0", 0, leaf("x", "S"))
    snap = rig.run.tick()
    assert marks(snap) == {"0": "R", "0.0": "S", "0.1": "R", "0.2": "R", "0.3": "R"}
    assert marks(rig.run.tick()) == {"0": "S", "0.0": "S", "0.1": "I", "0.2": "S", "0.3": "I"}
    assert rig.initialised() == {"a": [1], "b": [1], "c": [1], "x": [1]}


def test_replacing_under_a_repeat_keeps_its_count() -> None:
    rig = Rig(s.repeat(leaf("a", "RS"), times=2))
    for _ in range(3):  # run 1 done, run 2 halfway
        rig.run.tick()
    rig.run.replace("0.0", leaf("x", "S"))
    assert marks(rig.run.tick()) == {"0": "S", "0.0": "S"}
    assert rig.initialised() == {"a": [2], "x": [1]}


# --- wrapping the running step: its behaviour is kept, not restarted ------------------------


def test_wrapping_the_running_step_in_a_timeout_keeps_it_running(midway: Rig) -> None:
    run, c = midway.run, midway.one("c")
    midway.now = 100.0
    run.replace("0.2", s.timeout(leaf("c", "R"), seconds=5))
    assert marks(run.snapshot())["0.2"] == "R" and marks(run.snapshot())["0.2.0"] == "R"
    midway.now = 104.0
    assert marks(run.tick())["0.2"] == "R"  # the deadline counts from the wrap
    assert (c.initialised, c.terminated, midway.made["c"]) == (1, [], [c])
    midway.now = 106.0
    assert marks(run.tick())["0.2"] == "F" and c.terminated == [Pt.INVALID]
    assert_ids_match(run)


def test_a_step_put_in_parallel_goes_on_and_undo_keeps_it_going(midway: Rig) -> None:
    run, c = midway.run, midway.one("c")
    original = s.get_node(run.spec, "0.2")
    run.replace("0.2", s.parallel(original, leaf("x", "R")))
    snap = run.tick()
    assert marks(snap) == {"0": "R", "0.0": "S", "0.1": "S", "0.2": "R", "0.2.0": "R",
                           "0.2.1": "R", "0.3": "I"}
    run.replace("0.2", original)  # undo
    assert midway.one("x").terminated == [Pt.INVALID]
    assert marks(run.tick())["0.2"] == "R"
    assert (c.initialised, c.terminated, c.ticks) == (1, [], 4)


def test_a_fallback_around_the_running_step_catches_its_failure() -> None:
    rig = Rig(s.sequence(leaf("a"), leaf("b", "RRF")))
    rig.run.tick()
    rig.run.replace("0.1", s.fallback(leaf("b", "RRF"), leaf("x")))
    snap = tick_until(rig.run)
    assert marks(snap) == {"0": "S", "0.0": "S", "0.1": "S", "0.1.0": "F", "0.1.1": "S"}
    assert rig.initialised() == {"a": [1], "b": [1], "x": [1]}


def test_doing_something_first_pauses_the_running_step_and_resumes_it_after(
    midway: Rig,
) -> None:
    run, c = midway.run, midway.one("c")
    run.replace("0.2", s.sequence(leaf("x", "RS"), leaf("c", "R")))
    assert c.terminated == [Pt.INVALID]  # paused: its motion stops now
    assert marks(run.tick())["0.2.0"] == "R"
    assert marks(run.tick())["0.2.1"] == "R"
    assert midway.made["c"] == [c] and c.initialised == 2


def test_a_replacement_whose_behaviour_cannot_be_built_changes_nothing(midway: Rig) -> None:
    def refuse(label: str, args: object) -> ScriptedLeaf:
        raise WorldError("no such place: moon")

    run, c = midway.run, midway.one("c")
    midway.registry.action("go_to", refuse)
    before = run.spec
    with pytest.raises(WorldError, match="moon"):
        run.replace("0.2", s.parallel(leaf("c", "R"), s.action("go_to", target="moon")))
    assert run.spec == before and c.terminated == [] and c.parent is not None
    assert marks(run.tick())["0.2"] == "R" and c.ticks == 3


# --- any sequence of edits and ticks keeps the running tree consistent ----------------------

SCRIPTS = ("S", "F", "RS", "RRF", "RRRS")
START = s.sequence(
    s.fallback(leaf("a", "RF"), leaf("b", "RRS")),
    s.parallel(leaf("c", "RRS"), leaf("d", "RF"), success_threshold=1),
    s.retry(s.sequence(leaf("a", "F"), leaf("b")), attempts=2),
    s.repeat(leaf("c", "RS"), times=2),
)


def _new_node(data: st.DataObject, old: s.Node) -> s.Node:
    fresh = leaf(data.draw(st.sampled_from(NAMES)), data.draw(st.sampled_from(SCRIPTS)))
    shapes = [
        fresh,
        s.timeout(old, seconds=50),
        s.parallel(old, fresh, success_threshold=1),
        s.fallback(old, fresh),
        s.sequence(fresh, old),
        s.sequence(old, fresh),
        s.inverter(old),
    ]
    return data.draw(st.sampled_from(shapes))


def _edit_once(data: st.DataObject, run: RunningTree, expected: s.Node) -> s.Node:
    ids = [node_id for node_id, _ in s.iter_nodes(expected)]
    kind = data.draw(st.sampled_from(["replace", "insert", "remove"]))
    if kind == "replace":
        node_id = data.draw(st.sampled_from(ids))
        new = _new_node(data, s.get_node(expected, node_id))
        run.replace(node_id, new)
        return edit.replace(expected, node_id, new)
    if kind == "insert":
        parents = [i for i in ids if s.get_node(expected, i).is_composite]
        if not parents:
            return expected
        parent = data.draw(st.sampled_from(parents))
        index = data.draw(st.integers(0, len(s.get_node(expected, parent).children)))
        new = leaf(data.draw(st.sampled_from(NAMES)), data.draw(st.sampled_from(SCRIPTS)))
        run.insert(parent, index, new)
        return edit.insert(expected, parent, index, new)
    removable = [i for i in ids if _removable(expected, i)]
    if not removable:
        return expected
    node_id = data.draw(st.sampled_from(removable))
    run.remove(node_id)
    return edit.remove(expected, node_id)


def _removable(tree: s.Node, node_id: str) -> bool:
    try:
        edit.removed_id(tree, node_id)
    except TreeSpecError:
        return False
    return True


def _assert_consistent(rig: Rig) -> None:
    run = rig.run
    snap = run.snapshot()
    assert [x.id for x in snap.nodes] == [node_id for node_id, _ in s.iter_nodes(run.spec)]
    by_id = snap.by_id()
    for state in snap.nodes:
        up = s.parent_id(state.id)
        if state.status is Status.RUNNING and up is not None:
            assert by_id[up].status is Status.RUNNING, f"{state.id} runs under a stopped parent"
    running_leaves = sum(x.status is Status.RUNNING and x.node.is_leaf for x in snap.nodes)
    running_made = sum(one.status is Pt.RUNNING for leaves in rig.made.values() for one in leaves)
    assert running_made == running_leaves, "a behaviour outside the tree was left running"


@pytest.mark.slow
@settings(max_examples=120, deadline=None)
@given(st.data())
def test_any_edits_between_ticks_keep_the_running_tree_consistent(data: st.DataObject) -> None:
    rig = Rig(START)
    expected = START
    for _ in range(data.draw(st.integers(1, 5))):
        for _ in range(data.draw(st.integers(0, 3))):
            rig.run.tick()
            _assert_consistent(rig)
        expected = _edit_once(data, rig.run, expected)
        assert rig.run.spec == expected
        _assert_consistent(rig)
    tick_until(rig.run, max_ticks=300, on_tick=lambda _snap: _assert_consistent(rig))
    assert rig.run.done
    assert not rig.run.snapshot().running()
