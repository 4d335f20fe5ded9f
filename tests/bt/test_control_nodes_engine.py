"""The BT.CPP control nodes and for_each in diagbt's engine, with scripted calls."""

from __future__ import annotations

from diagbt_tui.bt import spec as s
from diagbt_tui.bt.engine import Engine, RunningTree, tick_until
from diagbt_tui.bt.snapshot import Status
from tests.bt.scripting import Script, scripted_registry

NAMES = ["a", "b", "c", "go_to", "look_for", "is_open"]


class Clock:
    def __init__(self) -> None:
        self.now = 0.0

    def __call__(self) -> float:
        return self.now


class Rooms:
    """A SetResolver over a fixed list of rooms."""

    def members(self, set_name: str) -> tuple[str, ...]:
        if set_name != "rooms":
            raise LookupError(f"there is no set {set_name!r}")
        return ("kitchen", "bedroom", "bathroom")


def load(tree: s.Node, runs: dict[str, list[str]] | None = None,
         clock: Clock | None = None) -> tuple[RunningTree, Script]:
    script = Script(runs=runs or {})
    engine = Engine(scripted_registry(NAMES, script), clock=clock or Clock(), sets=Rooms())
    return engine.load(tree), script


def ticks(run: RunningTree, n: int) -> str:
    return "".join(run.tick().status.value[0] for _ in range(n))


def test_when_with_a_false_condition_does_nothing_and_succeeds() -> None:
    run, script = load(s.when(s.condition("is_open"), s.action("a")), {"is_open()": ["F"]})
    assert ticks(run, 1) == "S"
    assert script.log == [("start", "is_open()")]


def test_if_then_else_with_two_children_fails_when_the_condition_fails() -> None:
    run, _ = load(s.if_then_else(s.condition("is_open"), s.action("a")), {"is_open()": ["F"]})
    assert ticks(run, 1) == "F"


def test_if_then_else_does_not_recheck_the_condition_while_the_branch_runs() -> None:
    run, script = load(s.if_then_else(s.condition("is_open"), s.action("a"), s.action("b")),
                       {"a()": ["RRS"]})
    assert ticks(run, 3) == "RRS"
    assert script.log == [("start", "is_open()"), ("start", "a()")]


def test_reactive_sequence_rechecks_the_condition_and_halts_the_running_child() -> None:
    run, script = load(s.reactive_sequence(s.condition("is_open"), s.action("a")),
                       {"is_open()": ["S", "S", "F"], "a()": ["RRRS"]})
    assert ticks(run, 3) == "RRF"
    assert script.log == [("start", "is_open()"), ("start", "a()"), ("start", "is_open()"),
                          ("start", "is_open()"), ("halt", "a()")]


def test_reactive_fallback_halts_the_running_child_when_an_earlier_one_succeeds() -> None:
    run, script = load(s.reactive_fallback(s.condition("is_open"), s.action("a")),
                       {"is_open()": ["F", "S"], "a()": ["RRS"]})
    assert ticks(run, 2) == "RS"
    assert script.log[-1] == ("halt", "a()")


def test_while_do_else_switches_branch_when_the_condition_changes() -> None:
    run, script = load(s.while_do_else(s.condition("is_open"), s.action("a"), s.action("b")),
                       {"is_open()": ["S", "F"], "a()": ["RRS"], "b()": ["S"]})
    assert ticks(run, 2) == "RS"
    assert script.log == [("start", "is_open()"), ("start", "a()"), ("start", "is_open()"),
                          ("halt", "a()"), ("start", "b()")]


def test_switch_runs_the_matching_case_or_the_default() -> None:
    tree = s.switch("bedroom", {"kitchen": s.action("a"), "bedroom": s.action("b")},
                    s.action("c"))
    run, script = load(tree)
    assert ticks(run, 1) == "S" and script.log == [("start", "b()")]
    run, script = load(s.switch("hall", {"kitchen": s.action("a"), "x": s.action("b")},
                                s.action("c")))
    assert ticks(run, 1) == "S" and script.log == [("start", "c()")]


def test_delay_waits_in_simulation_time_then_runs_its_child() -> None:
    clock = Clock()
    run, script = load(s.delay(s.action("a"), 2.0), clock=clock)
    assert ticks(run, 2) == "RR" and script.log == []
    clock.now = 2.0
    assert ticks(run, 1) == "S" and script.log == [("start", "a()")]


def test_sleep_runs_for_its_seconds_and_zero_succeeds_at_once() -> None:
    clock = Clock()
    run, _ = load(s.sleep(1.0), clock=clock)
    assert ticks(run, 2) == "RR"
    clock.now = 1.0
    assert ticks(run, 1) == "S"
    run, _ = load(s.sleep(0), clock=clock)
    assert ticks(run, 1) == "S"


def test_keep_running_until_failure_repeats_a_succeeding_child() -> None:
    run, script = load(s.keep_running_until_failure(s.action("a")), {"a()": ["S", "S", "F"]})
    assert ticks(run, 3) == "RRF"
    assert len(script.log) == 3


def test_run_once_keeps_its_first_result_for_later_runs() -> None:
    run, script = load(s.repeat(s.sequence(s.run_once(s.action("a")), s.action("b")), 3))
    assert ticks(run, 3) == "RRS"
    assert [c for _, c in script.log] == ["a()", "b()", "b()", "b()"]


def test_always_nodes_return_their_status() -> None:
    run, _ = load(s.sequence(s.always_success(), s.always_failure()))
    assert ticks(run, 1) == "F"


def test_for_each_goes_over_the_rooms_in_order_binding_item() -> None:
    run, script = load(s.for_each(s.action("go_to", target="{item}"), "rooms"))
    snap = tick_until(run)
    assert snap.status is Status.SUCCESS
    assert [c for _, c in script.log] == [
        "go_to(target=kitchen)", "go_to(target=bedroom)", "go_to(target=bathroom)"]


def test_for_each_fails_at_the_first_failing_item() -> None:
    run, script = load(s.for_each(s.action("go_to", target="{item}"), "rooms"),
                       {"go_to(target=bedroom)": ["F"]})
    assert tick_until(run).status is Status.FAILURE
    assert len(script.log) == 2


def test_for_each_until_success_stops_at_the_first_item_found() -> None:
    loop = s.for_each(s.action("look_for", object="phone", place="{room}"), "rooms",
                      var="room", stop_on=s.StopOn.SUCCESS)
    run, script = load(loop, {"look_for(object=phone, place=kitchen)": ["RF"]})
    snap = tick_until(run)
    assert snap.status is Status.SUCCESS
    assert [c for _, c in script.log] == ["look_for(object=phone, place=kitchen)",
                                          "look_for(object=phone, place=bedroom)"]
    run, _ = load(loop, {"look_for(object=phone, place=kitchen)": ["F"],
                         "look_for(object=phone, place=bedroom)": ["F"],
                         "look_for(object=phone, place=bathroom)": ["F"]})
    assert tick_until(run).status is Status.FAILURE


def test_the_snapshot_shows_the_current_item_and_the_bound_child() -> None:
    run, _ = load(s.for_each(s.action("go_to", target="{item}"), "kitchen;bedroom"),
                  {"go_to(target=kitchen)": ["RRS"]})
    snap = run.tick()
    by_id = snap.by_id()
    assert by_id["0"].item == "kitchen"
    assert by_id["0.0"].node == s.action("go_to", target="kitchen")
    assert by_id["0"].feedback == "now: kitchen (1/2)"


def test_for_each_over_an_unknown_set_fails_saying_so() -> None:
    run, _ = load(s.for_each(s.action("a"), "planets"))
    snap = run.tick()
    assert snap.status is Status.FAILURE
    assert snap.by_id()["0"].feedback == "there is no set 'planets'"


def test_nested_loops_bind_their_own_vars() -> None:
    inner = s.for_each(s.action("look_for", object="{thing}", place="{item}"), "keys;phone",
                       var="thing")
    run, script = load(s.for_each(inner, "kitchen;bedroom"))
    assert tick_until(run).status is Status.SUCCESS
    assert [c for _, c in script.log] == [
        "look_for(object=keys, place=kitchen)", "look_for(object=phone, place=kitchen)",
        "look_for(object=keys, place=bedroom)", "look_for(object=phone, place=bedroom)"]


def test_an_edit_inside_a_running_loop_applies_to_the_next_items() -> None:
    run, script = load(s.for_each(s.action("go_to", target="{item}"), "kitchen;bedroom"),
                       {"go_to(target=kitchen)": ["RRS"]})
    run.tick()
    run.replace("0.0", s.action("look_for", place="{item}"))
    assert tick_until(run).status is Status.SUCCESS
    assert script.log == [("start", "go_to(target=kitchen)"), ("halt", "go_to(target=kitchen)"),
                          ("start", "look_for(place=kitchen)"),
                          ("start", "look_for(place=bedroom)")]
