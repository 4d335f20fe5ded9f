"""A while loop the language builds ("while the fridge is open say hello", "while the tv
is off, wait"), exported to BT.CPP XML as `diagbt export` writes it, runs in the real
BehaviorTree.CPP (behaviortreepy) tick by tick as in our engine: the same root status
after every tick, the same leaves started and halted in the same order, while the check
holds for some ticks and then flips (and when the step fails, or the check never held)."""

from __future__ import annotations

import pytest
import yaml

from diagbt_tui import paths
from diagbt_tui.bt import spec as s
from diagbt_tui.bt.engine import Engine
from diagbt_tui.commands.tree_files import write_self_contained
from diagbt_tui.language.encoder import shared_encoder
from diagbt_tui.language.understand import Understander
from diagbt_tui.memory.skill import Skill
from diagbt_tui.world.layout import entities, load_layout
from tests.bt.btcpp_harness import tick_statuses
from tests.bt.differential import Clock, world
from tests.bt.scripting import Script, scripted_registry

TICKS = 40
FRIDGE_OPEN = "is_open(target=fridge)"
TV_ON = "is_on(target=tv)"
HELLO = "say(text=hello)"
PAUSE = "wait(seconds=2)"


@pytest.fixture(scope="module")
def understander() -> Understander:
    text = (paths.shipped_skills_dir() / "primitives.yaml").read_text(encoding="utf-8")
    primitives = [Skill.from_dict(d) for d in yaml.safe_load(text)["skills"]]
    return Understander(primitives, entities(load_layout("apartment")), shared_encoder())


def _plan(understander: Understander, said: str) -> s.Node:
    understood = understander.understand(said)
    assert understood.kind == "tree" and understood.tree is not None, understood.text
    assert any(n.type is s.NodeType.WHILE_DO_ELSE for _, n in s.iter_nodes(understood.tree))
    return understood.tree


def _ours(tree: s.Node, script: Script, ticks: int) -> list[str]:
    """The root's status after each tick in our engine (stops when done)."""
    leaves = [leaf for leaf in tree.leaves() if leaf.type is not s.NodeType.SUBTREE]
    names = sorted({leaf.name for leaf in leaves})
    conditions = frozenset(leaf.name for leaf in leaves if leaf.type is s.NodeType.CONDITION)
    clock = Clock()
    run = Engine(scripted_registry(names, script, conditions), clock=clock,
                 sets=world()).load(tree)
    out = []
    for _ in range(ticks):
        out.append(run.tick().status.value)
        clock.now += 0.01
        if run.done:
            break
    return out


def _both(tree: s.Node, runs: dict[str, list[str]]) -> tuple[list[str], Script]:
    """Run `tree` with `runs` on both sides; assert they agree; ours statuses and log."""
    xml = write_self_contained({"Main": tree}, "Main", {}.get, world())
    assert "<WhileDoElse" in xml and "<KeepRunningUntilFailure" in xml, xml
    ours, theirs = Script(runs=dict(runs)), Script(runs=dict(runs))
    statuses = _ours(tree, ours, TICKS)
    assert tick_statuses(xml, theirs, TICKS) == statuses, xml
    assert theirs.log == ours.log, xml
    return statuses, ours


def _checks(held: int, then: str) -> list[str]:
    """A check's runs, one per tick: `held` ticks the first letter, then `then` for good."""
    first = "F" if then == "S" else "S"
    return [first] * held + [then]


def test_saying_hello_while_the_fridge_is_open_stops_when_it_is_closed(
        understander: Understander) -> None:
    tree = _plan(understander, "while the fridge is open say hello")
    runs = {FRIDGE_OPEN: _checks(11, "F"), HELLO: ["RS"], PAUSE: ["RRS"]}
    statuses, log = _both(tree, runs)  # a round: 2 ticks of hello, 2 of the pause
    assert statuses == ["RUNNING"] * 11 + ["SUCCESS"]
    starts = [call for kind, call in log.log if kind == "start"]
    assert starts.count(HELLO) == 3 and starts.count(FRIDGE_OPEN) == 12
    assert log.log[-1] == ("halt", PAUSE)  # the third round's pause, stopped


def test_waiting_while_the_tv_is_off_ends_when_it_is_on(understander: Understander) -> None:
    tree = _plan(understander, "while the tv is off, wait")
    runs = {TV_ON: _checks(12, "S"), PAUSE: ["RRS"]}
    statuses, log = _both(tree, runs)
    assert statuses == ["RUNNING"] * 12 + ["SUCCESS"]
    assert [call for kind, call in log.log if kind == "start"].count(PAUSE) == 4


def test_a_while_loop_whose_step_fails_ends_with_failure(understander: Understander) -> None:
    tree = _plan(understander, "while the fridge is open say hello")
    runs = {FRIDGE_OPEN: ["S"], HELLO: ["S", "RF"], PAUSE: ["RS"]}
    statuses, log = _both(tree, runs)  # the second hello fails
    assert statuses == ["RUNNING"] * 3 + ["FAILURE"]
    assert [call for kind, call in log.log if kind == "start"].count(HELLO) == 2


def test_waiting_while_the_tv_is_off_with_the_tv_on_is_done_at_once(
        understander: Understander) -> None:
    tree = _plan(understander, "while the tv is off, wait")
    statuses, log = _both(tree, {TV_ON: ["S"]})
    assert statuses == ["SUCCESS"]
    assert log.log == [("start", TV_ON)]

