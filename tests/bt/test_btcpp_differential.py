"""diagbt's engine and the real BehaviorTree.CPP (behaviortreepy) run the same trees the
same way: the same leaves start (and are halted) in the same order with the same
arguments, and the tree ends with the same status.

The corpus: every tree of the language regression table, every tree of a Groot2-style
file in btcpp_corpus/, trees built from every BT.CPP node type we support, and every
skill the transcripts teach (tests/taught.py). Each runs with several scripts of its
leaves' results (failures and RUNNING for a few ticks included). Our trees are exported
with `write_self_contained`, as `diagbt export` does; the corpus files are read with
our reader and run in BT.CPP as written.
"""

from __future__ import annotations

import random
from pathlib import Path

import pytest
import yaml

from diagbt_tui import paths
from diagbt_tui.bt import spec as s
from diagbt_tui.memory.skill import Skill
from tests.bt.differential import TICK_SECONDS, Case, compare
from tests.language.conftest import parse_tree

SEEDS = (0, 1, 2)
CORPUS_DIR = Path(__file__).with_name("btcpp_corpus")
REGRESSION = Path(__file__).parents[1] / "language" / "regression.yaml"
#: The generated trees' Delay and Sleep: just under one tick of ours, so one RUNNING tick
#: on both sides; the longer it is, the longer BT.CPP's ticking thread would have to
#: stall inside a Delay's first tick for the timer to fire before the Delay looks.
WAIT_SECONDS = TICK_SECONDS * 0.9


def regression_cases() -> list[Case]:
    text = (paths.shipped_skills_dir() / "primitives.yaml").read_text(encoding="utf-8")
    kinds = {d["name"]: d["kind"] for d in yaml.safe_load(text)["skills"]}
    cases = []
    for index, row in enumerate(yaml.safe_load(REGRESSION.read_text(encoding="utf-8"))):
        if "tree" in row:
            cases.append(Case(f"regression[{index}] {row['say']}",
                              parse_tree(row["tree"], kinds)))
    return cases


def corpus_cases() -> list[Case]:
    return [Case(p.name, xml=p.read_text(encoding="utf-8"))
            for p in sorted(CORPUS_DIR.glob("*.xml"))]


def _leaf(rng: random.Random, var: str | None) -> s.Node:
    if var is not None and rng.random() < 0.5:
        return s.action("go_to", target=s.placeholder(var))
    if rng.random() < 0.35:
        return s.condition(rng.choice(["is_open", "is_on"]), target=rng.choice("xyz"))
    return s.action(rng.choice(["a", "b", "c"]), n=rng.randint(1, 3))


def generated(rng: random.Random, depth: int, var: str | None = None) -> s.Node:
    """A random tree over every node type we support (it always finishes)."""
    if depth == 0:
        return _leaf(rng, var)
    def kid(v: str | None = var) -> s.Node:
        return generated(rng, depth - 1, v)
    kind = rng.choice(["sequence", "fallback", "reactive_sequence", "reactive_fallback",
                       "if", "when", "while", "switch", "for_each", "for_each_success",
                       "inverter", "force_success", "run_once", "keep_running", "repeat",
                       "retry", "delay", "sleep", "always", "parallel", "leaf"])
    if kind == "sequence":
        return s.sequence(kid(), kid(), kid())
    if kind == "fallback":
        return s.fallback(kid(), kid())
    if kind == "reactive_sequence":
        return s.reactive_sequence(_leaf(rng, None), kid())
    if kind == "reactive_fallback":
        return s.reactive_fallback(_leaf(rng, None), kid())
    if kind == "if":
        return s.if_then_else(s.condition("is_on", target="tv"), kid(), kid())
    if kind == "when":
        return s.when(s.condition("is_open", target="fridge"), kid())
    if kind == "while":
        return s.while_do_else(s.condition("is_on", target="lamp"), kid(), kid())
    if kind == "switch":
        return s.switch(s.placeholder(var) if var else rng.choice(["kitchen", "hall"]),
                        {"kitchen": kid(), "bedroom": kid()}, kid())
    if kind in ("for_each", "for_each_success"):
        stop = s.StopOn.SUCCESS if kind == "for_each_success" else s.StopOn.FAILURE
        over = rng.choice(["rooms", "doors", "kitchen;bedroom", "hall;"])
        return s.for_each(kid("item" if var is None else "inner"), over, stop_on=stop,
                          var="item" if var is None else "inner")
    if kind == "inverter":
        return s.inverter(kid())
    if kind == "force_success":
        return s.force_success(kid())
    if kind == "run_once":
        return s.repeat(s.sequence(s.run_once(kid()), _leaf(rng, var)), 2)
    if kind == "keep_running":
        return s.keep_running_until_failure(s.action("until_fail"))
    if kind == "repeat":
        return s.repeat(kid(), rng.randint(1, 3))
    if kind == "retry":
        return s.retry(kid(), rng.randint(1, 3))
    if kind == "delay":
        return s.delay(kid(), WAIT_SECONDS)
    if kind == "sleep":
        return s.sequence(s.sleep(WAIT_SECONDS), kid())
    if kind == "always":
        return s.sequence(rng.choice([s.always_success(), s.always_failure()]), kid())
    if kind == "parallel":
        return s.parallel(kid(), kid(), success_threshold=rng.randint(1, 2))
    return _leaf(rng, var)


def generated_cases(count: int = 120) -> list[Case]:
    rng = random.Random(23)
    return [Case(f"generated[{i}]", generated(rng, rng.randint(1, 3))) for i in range(count)]


CASES = [*regression_cases(), *corpus_cases(), *generated_cases()]


def _check(case: Case) -> None:
    for seed in SEEDS:
        case.seed = seed
        ours, theirs, xml = compare(case)
        assert theirs.log == ours.log, f"seed {seed}\n{xml}"
        assert theirs.status == ours.status, f"seed {seed}\n{xml}"


@pytest.mark.parametrize("case", CASES, ids=lambda c: c.id)
def test_btcpp_calls_the_same_leaves_as_our_engine(case: Case) -> None:
    _check(case)


def test_btcpp_waits_for_timers_that_fire_long_after_their_tick() -> None:
    """A Delay or Sleep whose timer fires long after the tick that started it (100 ms
    here, as a 1 ms timer can on a loaded machine) still takes one RUNNING tick in BT.CPP,
    as in our engine, whose ticks are longer than the delay; two at once included."""
    tree = s.sequence(
        s.reactive_sequence(s.action("b", n=1), s.delay(s.action("a", n=1), 0.1)),
        s.reactive_fallback(s.condition("is_on", target="x"),
                            s.sequence(s.sleep(0.1), s.action("c", n=1))),
        s.parallel(s.delay(s.action("a", n=2), 0.1), s.delay(s.action("b", n=2), 0.1),
                   success_threshold=2),
    )
    _check(Case("slow timers", tree, tick_seconds=1.0))


def test_the_corpus_covers_every_source_and_node_type() -> None:
    from tests.bt.differential import node_types

    assert len(CASES) >= 150
    assert len(corpus_cases()) >= 10 and len(regression_cases()) >= 100
    covered: set[s.NodeType] = set()
    for case in CASES:
        if case.tree is not None:
            covered |= node_types(case.tree, case.skills)
    assert covered >= set(s.NodeType) - {s.NodeType.SUBTREE}


@pytest.mark.slow
def test_every_taught_skill_runs_alike_in_btcpp() -> None:
    from tests.taught import taught_skills

    count = 0
    for learned in taught_skills().values():
        skills: dict[str, Skill] = {k.name: k for k in learned}
        for skill in learned:
            call = s.subtree(skill.name, **{p.name: f"some_{p.name}" for p in skill.params})
            _check(Case(f"taught {skill.name}", call, skills))
            count += 1
    assert count >= 10
