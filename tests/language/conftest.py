"""The real pieces for the language tests: shipped primitives, the apartment's
entities, the shared all-MiniLM-L6-v2 encoder, loaded once per session."""

from __future__ import annotations

import re
from collections.abc import Callable
from typing import Any

import pytest
import yaml

from diagbt_tui import paths
from diagbt_tui.bt import spec
from diagbt_tui.bt.spec import Node, NodeType, iter_nodes
from diagbt_tui.language.encoder import MiniLMEncoder, shared_encoder
from diagbt_tui.language.entities import Entity
from diagbt_tui.language.understand import Context, Understander
from diagbt_tui.memory.skill import Skill
from diagbt_tui.world.layout import entities, load_layout


@pytest.fixture(scope="session")
def primitives() -> list[Skill]:
    text = (paths.shipped_skills_dir() / "primitives.yaml").read_text(encoding="utf-8")
    return [Skill.from_dict(d) for d in yaml.safe_load(text)["skills"]]


@pytest.fixture(scope="session")
def apartment_entities() -> list[Entity]:
    return entities(load_layout("apartment"))


@pytest.fixture(scope="session")
def encoder() -> MiniLMEncoder:
    return shared_encoder()


@pytest.fixture(scope="session")
def understander(primitives: list[Skill], apartment_entities: list[Entity],
                 encoder: MiniLMEncoder) -> Understander:
    return Understander(primitives, apartment_entities, encoder)


@pytest.fixture(scope="session")
def check_case() -> Callable[[dict[str, Any], Understander, list[Skill]], tuple[bool, str]]:
    """The table checker (regression.yaml, heldout.yaml): (answer is right, why not)."""
    return _check_case




def parse_tree(text: str, kinds: dict[str, str]) -> Node:
    """The table's notation: `sequence(go_to(target=kitchen), repeat[2](say(text=hi)))`."""
    node, rest = _node(text.strip(), kinds)
    assert not rest.strip(), f"trailing text {rest!r}"
    return node


def _node(text: str, kinds: dict[str, str]) -> tuple[Node, str]:
    m = re.match(r"\s*(\w+)(?:\[([^\]]+)\])?\(", text)
    assert m, f"bad tree text {text!r}"
    name, count, rest = m.group(1), m.group(2), text[m.end():]
    composite = {"sequence", "fallback", "parallel", "inverter", "repeat", "retry", "timeout",
                 "if_then_else", "when", "for_each", "while_do_else",
                 "keep_running_until_failure"}
    if name in ("always_success", "always_failure"):
        close = rest.index(")")
        return Node(NodeType(name)), rest[close + 1:]
    if name in composite:
        children: list[Node] = []
        while not rest.lstrip().startswith(")"):
            child, rest = _node(rest, kinds)
            children.append(child)
            rest = rest.lstrip()
            if rest.startswith(","):
                rest = rest[1:]
        rest = rest.lstrip()[1:]
        extra: dict[str, Any] = {}
        if name == "repeat":
            extra["times"] = int(count)
        elif name == "retry":
            extra["attempts"] = int(count)
        elif name == "timeout":
            extra["seconds"] = float(count)
        elif name == "when":  # when(C, X) = if_then_else(C, X, always_success())
            return spec.when(*children), rest
        elif name == "for_each":  # for_each[rooms](x), for_each[rooms until success](x)
            over, _, until = str(count).partition(" until ")
            stop = spec.StopOn.SUCCESS if until == "success" else spec.StopOn.FAILURE
            return spec.for_each(children[0], over, stop_on=stop), rest
        return Node(NodeType(name), children=tuple(children), **extra), rest
    close = rest.index(")")
    inner, rest = rest[:close], rest[close + 1:]
    args: dict[str, Any] = {}
    for part in filter(None, (p.strip() for p in inner.split(","))):
        key, _, value = part.partition("=")
        args[key.strip()] = int(value) if value.strip().isdigit() else value.strip()
    kind = {"action": NodeType.ACTION, "condition": NodeType.CONDITION,
            "skill": NodeType.SUBTREE}[kinds[name]]
    return Node(kind, name=name, args=tuple(args.items())), rest



def _check_case(case: dict[str, Any], understander: Understander,
               primitives: list[Skill]) -> tuple[bool, str]:
    """Whether the answer to `case["say"]` is the one the table gives, and why not."""
    context = Context(**case.get("context", {}))
    result = understander.understand(case["say"], context)
    said = f"{result.kind}: {result.text}"
    if not result.text or "Understanding(" in result.text:
        return False, f"no plain text: {said}"
    if "tree" in case:
        kinds = {s.name: s.kind for s in primitives}
        if result.kind != "tree" or result.tree is None:
            return False, said
        if result.tree != parse_tree(case["tree"], kinds):
            return False, f"{said} {result.tree.describe()}"
        ids = {e.node_id for e in result.explain}
        return ids == {i for i, _ in _iter(result.tree)}, "explanations missing"
    if "question" in case:
        qtype, *options = case["question"]
        good = result.kind == "question" and result.question_type == qtype
        return good and (not options or result.options == options), said
    if "unknown" in case:
        good = result.kind == "unknown"
        return good and (case["unknown"] is True or result.clause == case["unknown"]), said
    return result.kind == "error", said


def _iter(tree: Node) -> list[tuple[str, Node]]:
    return list(iter_nodes(tree))


