"""Whether a tree's steps call the skills they name the way those skills are declared.

The engine binds a leaf by name only, so a tree file with `go_to(destination=kitchen)`,
`pick` with no object or `wait(seconds=soon)` would start and go wrong later.
`call_problems` finds these before anything runs, each with the node's id, so the
caller can point at the line of the file: `go_to(destination=kitchen)` gives
"go_to has no argument 'destination' (it takes target)".
"""

from __future__ import annotations

import re
from collections.abc import Callable

from diagbt_tui.bt.loops import loop_scopes
from diagbt_tui.bt.spec import Node, NodeType, iter_nodes
from diagbt_tui.memory.skill import Skill

_PLACEHOLDER = re.compile(r"^\{(\w+)\}$")
#: The node types that call a skill by name.
CALLS = (NodeType.ACTION, NodeType.CONDITION, NodeType.SUBTREE)


def call_problems(tree: Node, skill: Callable[[str], Skill | None],
                  placeholders: bool = False) -> list[tuple[str, str]]:
    """(node id, what is wrong) for each call of a known skill whose arguments do not fit
    it: a missing or unknown argument, a number that is no number, and (unless
    `placeholders`, as in a skill's own tree) a "{param}" that nothing fills."""
    problems = []
    scopes = loop_scopes(tree)
    for node_id, node in iter_nodes(tree):
        known = skill(node.name) if node.type in CALLS else None
        problem = (call_problem(node, known, placeholders, scopes[node_id])
                   if known is not None else None)
        if problem is not None:
            problems.append((node_id, problem))
    return problems


def call_problem(node: Node, skill: Skill, placeholders: bool = False,
                 loop_vars: frozenset[str] = frozenset()) -> str | None:
    """What is wrong with `node`'s call of `skill` (see `call_problems`), or None.
    A "{var}" of a for_each around the node (`loop_vars`) is filled by the loop."""
    wrong_kind = _kind_problem(node, skill)
    if wrong_kind:
        return wrong_kind
    names = skill.param_names
    takes = ", ".join(names) if names else "no arguments"
    given = node.arg_map
    extra = [k for k in given if k not in names]
    missing = [p for p in names if p not in given]
    if extra:  # a misspelt name most likely: say it first, with what the skill takes
        return f"{node.name} has no argument {extra[0]!r} (it takes {takes})"
    if missing:
        return f"{node.name} needs {missing[0]!r} (it takes {takes})"
    for param in skill.params:
        value = given.get(param.name)
        found = _PLACEHOLDER.match(value) if isinstance(value, str) else None
        if found is not None:
            if not placeholders and found.group(1) not in loop_vars:
                return (f"{node.name}: {value} is a skill's parameter, not a value here "
                        "(call the skill with its arguments instead)")
        elif param.type == "number" and (isinstance(value, bool)
                                         or not isinstance(value, (int, float))):
            return f"{node.name}: {param.name} must be a number, got {value!r}"
    return None


def _kind_problem(node: Node, skill: Skill) -> str | None:
    """A skill with a tree is called as a subtree, a primitive as a leaf, and a call of
    the wrong type says how to call it: "go_to is a primitive action, not a skill: call
    it as {type: action, name: go_to}"."""
    if node.type is NodeType.SUBTREE and skill.tree is None:
        return (f"{node.name} is a primitive {skill.kind}, not a skill: call it as "
                f"{{type: {skill.kind}, name: {node.name}}}")
    if node.type is not NodeType.SUBTREE and skill.tree is not None:
        what = "a learned skill" if skill.is_learned else "a skill with a tree"
        return f"{node.name} is {what}: call it as {{type: subtree, name: {node.name}}}"
    return None
