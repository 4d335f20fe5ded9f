"""Whether a tree's steps call the skills they name the way those skills are declared.

The engine binds a leaf by name only, so a tree file with `go_to(destination=kitchen)`,
`pick` with no object or `wait(seconds=soon)` used to run and go wrong later (or, by
luck, right). `call_problems` finds these before anything runs, each with the node's
id, so the caller can point at the line of the file.
"""

from __future__ import annotations

import re
from collections.abc import Callable

from diagbt_tui.bt.spec import Node, NodeType, iter_nodes
from diagbt_tui.memory.skill import Skill

_PLACEHOLDER = re.compile(r"^\{(\w+)\}$")
_CALLS = (NodeType.ACTION, NodeType.CONDITION, NodeType.SUBTREE)


def call_problems(tree: Node, skill: Callable[[str], Skill | None],
                  placeholders: bool = False) -> list[tuple[str, str]]:
    """(node id, what is wrong) for each call of a known skill whose arguments do not fit
    it: a missing or unknown argument, a number that is no number, and (unless
    `placeholders`, as in a skill's own tree) a "{param}" that nothing fills."""
    problems = []
    for node_id, node in iter_nodes(tree):
        known = skill(node.name) if node.type in _CALLS else None
        if known is not None:
            problems += [(node_id, p) for p in _problems(node, known, placeholders)]
    return problems


def _problems(node: Node, skill: Skill, placeholders: bool) -> list[str]:
    names = skill.param_names
    takes = ", ".join(names) if names else "no arguments"
    given = node.arg_map
    extra = [k for k in given if k not in names]
    missing = [p for p in names if p not in given]
    if extra:  # a misspelt name most likely: say it first, with what the skill takes
        return [f"{node.name} has no argument {extra[0]!r} (it takes {takes})"]
    if missing:
        return [f"{node.name} needs {missing[0]!r} (it takes {takes})"]
    for param in skill.params:
        value = given.get(param.name)
        if isinstance(value, str) and _PLACEHOLDER.match(value):
            if not placeholders:
                return [f"{node.name}: {value} is a skill's parameter, not a value here "
                        "(call the skill with its arguments instead)"]
        elif param.type == "number" and (isinstance(value, bool)
                                         or not isinstance(value, (int, float))):
            return [f"{node.name}: {param.name} must be a number, got {value!r}"]
    return []
