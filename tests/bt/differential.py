"""One tree, run in diagbt's engine and in BehaviorTree.CPP with the same scripted leaves.

`compare(case)` exports the case's tree (with every skill it calls) to BT.CPP XML, or
takes the case's own XML, runs it in both, and returns the two logs and statuses.
"""

from __future__ import annotations

import functools
import random
from collections.abc import Mapping
from dataclasses import dataclass, field

from diagbt_tui.bt.btcpp import Document, format_port_value, main_tree_id, read_document
from diagbt_tui.bt.engine import Engine, tick_until
from diagbt_tui.bt.spec import ArgValue, Node, NodeType, iter_nodes
from diagbt_tui.commands.tree_files import write_self_contained
from diagbt_tui.memory.skill import Param, Skill
from diagbt_tui.memory.store import substitute_tree
from diagbt_tui.world.world import World
from tests.bt.btcpp_harness import run_in_btcpp
from tests.bt.scripting import Script, call_text, scripted_registry

ACTION_RUNS = ["S", "RS", "RRS", "F", "RF", "RRRF"]
CONDITION_RUNS = ["S", "F"]
#: The leaf whose runs always end in a failure (the child of keep_running_until_failure).
UNTIL_FAIL = "until_fail"


@functools.cache
def world() -> World:
    """The world loops list their sets from, on both sides."""
    return World.load("apartment")


#: Our engine's time per tick: longer than every Delay and Sleep of the corpus (a few
#: ms), so each takes one RUNNING tick, as in BT.CPP, whose harness ticks again only once
#: the timers have fired (tests/bt/btcpp_harness.py); far shorter than every Timeout.
TICK_SECONDS = 0.01


class Clock:
    """Simulation time for our engine, moved on by the caller after each tick."""

    def __init__(self) -> None:
        self.now = 0.0

    def __call__(self) -> float:
        return self.now


@dataclass
class Case:
    """A tree to compare: its id, the tree and the skills it may call; or a document."""

    id: str
    tree: Node | None = None
    skills: Mapping[str, Skill] = field(default_factory=dict)
    xml: str = ""
    seed: int = 0
    tick_seconds: float = TICK_SECONDS


@dataclass
class Outcome:
    status: str
    log: list[tuple[str, str]]


def scripts_for(tree_leaves: list[Node], seed: int) -> dict[str, list[str]]:
    """Runs for each call of the leaves, chosen by `seed`: failures and RUNNING included."""
    rng = random.Random(seed)
    runs: dict[str, list[str]] = {}
    for leaf in tree_leaves:
        call = call_text(leaf.name, {k: format_port_value(v) for k, v in leaf.args})
        choices = CONDITION_RUNS if leaf.type is NodeType.CONDITION else ACTION_RUNS
        runs.setdefault(call, [rng.choice(choices) for _ in range(3)])
        if leaf.name == UNTIL_FAIL:
            runs[call] = ["S", "RS", "F"]  # so a keep_running_until_failure ends
    return runs


def _all_leaves(tree: Node, skills: Mapping[str, Skill]) -> list[Node]:
    leaves = list(tree.leaves())
    for skill in skills.values():
        if skill.tree is not None:
            leaves += list(skill.tree.leaves())
    return [leaf for leaf in leaves if leaf.type is not NodeType.SUBTREE]


def _document_case(case: Case) -> tuple[Node, dict[str, Skill]]:
    doc: Document = read_document(case.xml, case.id)
    main = main_tree_id(doc, case.id)
    skills = {}
    for tree_id, tree in doc.trees.items():
        model = doc.model(NodeType.SUBTREE, tree_id)
        ports = model.ports if model is not None else ()
        skills[tree_id] = Skill(tree_id, "skill", params=tuple(Param(p) for p in ports),
                                tree=tree, provenance={"source": "imported"})
    return doc.trees[main], skills


def run_ours(tree: Node, skills: Mapping[str, Skill], script: Script,
             max_ticks: int = 2000, tick_seconds: float = TICK_SECONDS) -> str:
    leaves = _all_leaves(tree, skills)
    names = sorted({leaf.name for leaf in leaves} | {"_"})
    conditions = frozenset(leaf.name for leaf in leaves if leaf.type is NodeType.CONDITION)

    def expand(name: str, args: Mapping[str, ArgValue]) -> Node | None:
        skill = skills.get(name)
        if skill is None or skill.tree is None:
            return None
        full = {p: args.get(p, "{" + p + "}") for p in skill.param_names}
        return substitute_tree(skill.tree, full)

    clock = Clock()
    engine = Engine(scripted_registry(names, script, conditions), resolve_subtree=expand,
                    clock=clock,
                    sets=world())
    run = engine.load(tree)

    def step(_: object) -> None:
        clock.now += tick_seconds

    snap = tick_until(run, max_ticks=max_ticks, on_tick=step)
    return snap.status.value


def compare(case: Case) -> tuple[Outcome, Outcome, str]:
    """(ours, BT.CPP's, the XML BT.CPP ran) for one case."""
    if case.xml:
        tree, skills = _document_case(case)
        xml = case.xml
    else:
        assert case.tree is not None
        tree, skills = case.tree, dict(case.skills)
        xml = write_self_contained({"Main": tree}, "Main", skills.get, world())
    runs = scripts_for(_all_leaves(tree, skills), case.seed)
    ours, theirs = Script(runs=dict(runs)), Script(runs=dict(runs))
    status_ours = run_ours(tree, skills, ours, tick_seconds=case.tick_seconds)
    status_theirs = run_in_btcpp(xml, theirs)
    return Outcome(status_ours, ours.log), Outcome(status_theirs, theirs.log), xml


def node_types(tree: Node, skills: Mapping[str, Skill]) -> set[NodeType]:
    """The node types a case exercises (for the corpus coverage figures)."""
    found = {n.type for _, n in iter_nodes(tree)}
    for skill in skills.values():
        if skill.tree is not None:
            found |= {n.type for _, n in iter_nodes(skill.tree)}
    return found
