"""BehaviorTree.CPP's own gtest cases for the nodes diagbt supports (cases.yaml), run
tick by tick in diagbt's engine, and in BT.CPP itself so the port is checked too."""

from __future__ import annotations

from collections import Counter
from pathlib import Path
from typing import Any

import pytest
import yaml

from diagbt_tui.bt.btcpp import BUILTINS, read_document
from diagbt_tui.bt.engine import Engine
from diagbt_tui.errors import DiagbtError
from tests.bt.btcpp_harness import tick_statuses
from tests.bt.scripting import Script, scripted_registry

CASES = yaml.safe_load(Path(__file__).with_name("cases.yaml").read_text(encoding="utf-8"))
RUN = [c for c in CASES if "xml" in c]
REFUSED = [c for c in CASES if "refused" in c]


def document(body: str, conditions: list[str]) -> str:
    models = "".join(f'<Condition ID="{c}"/>' for c in conditions)
    return (f'<root BTCPP_format="4"><BehaviorTree ID="T">{body}</BehaviorTree>'
            f"<TreeNodesModel>{models}</TreeNodesModel></root>")


def _leaf_names(xml: str) -> list[str]:
    import re

    tags = set(re.findall(r"<([A-Za-z_][A-Za-z0-9_]*)", xml))
    return sorted(tags - set(BUILTINS) - {"root", "BehaviorTree", "TreeNodesModel"})


def ours(case: dict[str, Any], script: Script, ticks: int) -> list[str]:
    xml = document(case["xml"], case.get("conditions", []))
    names = _leaf_names(case["xml"])
    tree = read_document(xml, case["gtest"], known=names).trees["T"]

    class Clock:
        now = 0.0

        def __call__(self) -> float:
            return self.now

    clock = Clock()
    engine = Engine(scripted_registry(names, script, frozenset(case.get("conditions", []))),
                    clock=clock)
    run = engine.load(tree)
    out: list[str] = []
    for again in (False, True):
        if again:
            if "again" not in case:
                break
            run.halt()
        for _ in range(len(case["again"] if again else case["ticks"])):
            out.append(run.tick().status.value)
            clock.now += 0.01
            if run.done:
                break
    return out


def expected(case: dict[str, Any]) -> list[str]:
    return [*case["ticks"], *case.get("again", [])]


def _check_counts(case: dict[str, Any], script: Script) -> None:
    starts = Counter(call for event, call in script.log if event == "start")
    for call, count in (case.get("counts") or {}).items():
        assert starts[call] == count, f"{call} started {starts[call]} times"
    halted = [call for event, call in script.log if event == "halt"]
    assert halted == case.get("halted", [])


@pytest.mark.parametrize("case", RUN, ids=lambda c: c["gtest"])
def test_the_ported_case_ticks_as_in_btcpp(case: dict[str, Any]) -> None:
    script = Script(runs={k: list(v) for k, v in (case.get("runs") or {}).items()})
    assert ours(case, script, len(expected(case))) == expected(case)
    _check_counts(case, script)


@pytest.mark.parametrize("case", RUN, ids=lambda c: c["gtest"])
def test_the_port_is_faithful_to_btcpp_itself(case: dict[str, Any]) -> None:
    script = Script(runs={k: list(v) for k, v in (case.get("runs") or {}).items()})
    xml = document(case["xml"], case.get("conditions", []))
    got = tick_statuses(xml, script, len(case["ticks"]), len(case.get("again", [])))
    assert got == expected(case)
    _check_counts(case, script)


@pytest.mark.parametrize("case", REFUSED, ids=lambda c: c["gtest"])
def test_an_unsupported_feature_is_refused_with_its_reason(case: dict[str, Any]) -> None:
    xml = document(case["refused"], [])
    with pytest.raises(DiagbtError, match=case["message"]) as caught:
        read_document(xml, "case.xml", known=_leaf_names(case["refused"]))
    assert "case.xml:1:" in str(caught.value)


def test_every_supported_node_type_has_ported_cases() -> None:
    types = {c["node"] for c in RUN}
    assert types >= {"if_then_else", "while_do_else", "switch", "reactive_sequence",
                     "reactive_fallback", "run_once", "delay", "keep_running_until_failure",
                     "for_each", "sequence", "fallback", "parallel", "inverter",
                     "force_success", "repeat", "retry", "timeout"}
