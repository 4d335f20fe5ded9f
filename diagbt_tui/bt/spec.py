"""The behavior-tree spec: immutable, validated, plain data.

The language layer produces a `Node`, the skill memory stores `Node`s, the engine
compiles a `Node` to py_trees once. Nothing here knows about py_trees, the world or
the UI, so a tree can be built, compared, hashed, saved and drawn anywhere.

Node ids are paths of child indexes from the root: the root is "0", its second
child "0.1", that child's first child "0.1.0". `iter_nodes` yields them.
"""

from __future__ import annotations

import dataclasses
import math
from collections.abc import Iterator, Mapping
from dataclasses import dataclass
from enum import Enum
from typing import Any, Union

from diagbt_tui.errors import TreeSpecError

ArgValue = Union[str, int, float, bool]


class NodeType(str, Enum):
    """Every kind of node a tree can hold."""

    SEQUENCE = "sequence"
    """Ticks children in order; fails at the first failure, succeeds when all do."""
    FALLBACK = "fallback"
    """Ticks children in order; succeeds at the first success, fails when all do."""
    PARALLEL = "parallel"
    """Ticks all children; succeeds when `success_threshold` of them succeed."""
    INVERTER = "inverter"
    """Swaps its child's SUCCESS and FAILURE."""
    REPEAT = "repeat"
    """Runs its child `times` times; fails as soon as the child fails."""
    RETRY = "retry"
    """Re-runs a failing child, up to `attempts` tries in all."""
    TIMEOUT = "timeout"
    """Fails its child if it is still running after `seconds`."""
    FORCE_SUCCESS = "force_success"
    """Reports SUCCESS whatever its child ends with."""
    ACTION = "action"
    """A leaf that does something: a primitive or learned skill's step."""
    CONDITION = "condition"
    """A leaf that checks something and never changes the world."""
    SUBTREE = "subtree"
    """A call of a stored skill, with its arguments."""


COMPOSITES = frozenset({NodeType.SEQUENCE, NodeType.FALLBACK, NodeType.PARALLEL})
DECORATORS = frozenset(
    {NodeType.INVERTER, NodeType.REPEAT, NodeType.RETRY, NodeType.TIMEOUT, NodeType.FORCE_SUCCESS}
)
LEAVES = frozenset({NodeType.ACTION, NodeType.CONDITION, NodeType.SUBTREE})

#: Names accepted on reading for a node type (sugar); output always uses the value.
TYPE_ALIASES: Mapping[str, NodeType] = {
    **{t.value: t for t in NodeType},
    "selector": NodeType.FALLBACK,
    "invert": NodeType.INVERTER,
    "not": NodeType.INVERTER,
    "loop": NodeType.REPEAT,
    "forcesuccess": NodeType.FORCE_SUCCESS,
    "force-success": NodeType.FORCE_SUCCESS,
}


def node_type(name: str) -> NodeType:
    """The NodeType a (possibly sugared) name stands for; TreeSpecError if none."""
    try:
        return TYPE_ALIASES[name.strip().lower()]
    except (KeyError, AttributeError):
        known = ", ".join(t.value for t in NodeType)
        raise TreeSpecError(f"unknown node type {name!r} (known: {known})") from None


@dataclass(frozen=True)
class Node:
    """One node of a behavior tree, with its whole subtree.

    Build nodes with the helpers below (`action`, `sequence`, ...); the constructor
    validates the node itself (its children were validated when they were built).
    `args` is kept sorted by name so that equal trees compare and hash equal.
    """

    type: NodeType
    name: str = ""
    args: tuple[tuple[str, ArgValue], ...] = ()
    children: tuple[Node, ...] = ()
    success_threshold: int | None = None
    times: int | None = None
    attempts: int | None = None
    seconds: float | None = None

    def __post_init__(self) -> None:
        object.__setattr__(self, "type", NodeType(self.type))
        object.__setattr__(self, "args", tuple(sorted(dict(self.args).items())))
        object.__setattr__(self, "children", tuple(self.children))
        if self.type is NodeType.PARALLEL and self.success_threshold == len(self.children):
            object.__setattr__(self, "success_threshold", None)  # M = N is the default
        _check(self)

    # --- reading -------------------------------------------------------------
    @property
    def arg_map(self) -> dict[str, ArgValue]:
        """The arguments as a fresh dict (the node itself stays immutable)."""
        return dict(self.args)

    def arg(self, key: str, default: ArgValue | None = None) -> ArgValue | None:
        """One argument's value, or `default`."""
        return self.arg_map.get(key, default)

    @property
    def is_leaf(self) -> bool:
        return self.type in LEAVES

    @property
    def is_composite(self) -> bool:
        return self.type in COMPOSITES

    @property
    def is_decorator(self) -> bool:
        return self.type in DECORATORS

    @property
    def child(self) -> Node:
        """A decorator's only child."""
        if not self.is_decorator:
            raise TreeSpecError("only a decorator has a single child", self.describe())
        return self.children[0]

    def describe(self) -> str:
        """Short human label: `go_to(target=kitchen)`, `repeat x3`, `parallel 1/2`."""
        if self.is_leaf:
            inner = ", ".join(f"{k}={v}" for k, v in self.args)
            return f"{self.name}({inner})"
        count = self.count_text()
        return f"{self.type.value} {count}" if count else self.type.value

    def count_text(self) -> str:
        """The number a composite or decorator carries, as labels show it: `1/2` (M of N),
        `x3` (repeat times, retry attempts), `5s` (timeout); "" when it has none."""
        if self.type is NodeType.PARALLEL:
            return f"{self.threshold}/{len(self.children)}"
        if self.type is NodeType.REPEAT:
            return f"x{self.times}"
        if self.type is NodeType.RETRY:
            return f"x{self.attempts}"
        if self.type is NodeType.TIMEOUT:
            return f"{self.seconds:g}s"
        return ""

    @property
    def threshold(self) -> int:
        """A parallel's M: its success_threshold, or N (all children) by default."""
        return self.success_threshold if self.success_threshold is not None else len(self.children)

    def size(self) -> int:
        """Number of nodes in this subtree."""
        return 1 + sum(c.size() for c in self.children)

    def leaves(self) -> Iterator[Node]:
        """Every leaf (action, condition, subtree) in depth-first order."""
        for _, node in iter_nodes(self):
            if node.is_leaf:
                yield node

    # --- editing (returns new trees) -------------------------------------------
    def with_children(self, children: tuple[Node, ...] | list[Node]) -> Node:
        return _replace(self, children=tuple(children))

    def with_args(self, **changes: ArgValue) -> Node:
        merged = {**self.arg_map, **changes}
        return _replace(self, args=tuple(merged.items()))


def _replace(node: Node, **changes: Any) -> Node:
    return dataclasses.replace(node, **changes)


def _check(node: Node) -> None:
    """Validate one node; raise TreeSpecError naming it."""
    t = node.type
    label = node.name or t.value
    if t in LEAVES:
        if node.children:
            raise TreeSpecError(f"{_a(t)} is a leaf and cannot have children", label)
        if not node.name or not isinstance(node.name, str):
            raise TreeSpecError(f"{_a(t)} needs a name", t.value)
        for key, value in node.args:
            if not isinstance(key, str) or not key:
                raise TreeSpecError(f"argument names must be non-empty text, got {key!r}", label)
            if not isinstance(value, (str, int, float, bool)):
                raise TreeSpecError(
                    f"argument {key!r} must be text, a number or true/false, got {value!r}", label
                )
    elif node.args:
        raise TreeSpecError(f"{_a(t)} takes no arguments", label)
    if t in COMPOSITES and not node.children:
        raise TreeSpecError(f"{_a(t)} needs at least one child", label)
    if t in DECORATORS and len(node.children) != 1:
        raise TreeSpecError(
            f"{_a(t)} decorates exactly one child, it has {len(node.children)}", label
        )
    _check_params(node)


def _a(t: NodeType) -> str:
    """'a sequence', 'an action': node kinds named in messages."""
    return f"an {t.value}" if t.value[0] in "aeiou" else f"a {t.value}"


def _check_params(node: Node) -> None:
    t = node.type
    expected = {
        NodeType.PARALLEL: "success_threshold",
        NodeType.REPEAT: "times",
        NodeType.RETRY: "attempts",
        NodeType.TIMEOUT: "seconds",
    }.get(t)
    for param in ("success_threshold", "times", "attempts", "seconds"):
        value = getattr(node, param)
        if value is None:
            continue
        if param != expected:
            raise TreeSpecError(f"{_a(t)} has no {param}", node.name or t.value)
        if isinstance(value, bool) or not isinstance(value, (int, float)):
            raise TreeSpecError(f"{param} must be a number, got {value!r}", t.value)
        if not math.isfinite(value):  # .nan ran, and crashed the BT.CPP export
            raise TreeSpecError(f"{param} must be a finite number, got {value!r}", t.value)
        if param != "seconds" and int(value) != value:
            raise TreeSpecError(f"{param} must be a whole number, got {value!r}", t.value)
    if t is NodeType.PARALLEL and node.success_threshold is not None:
        if not 1 <= node.success_threshold <= len(node.children):
            raise TreeSpecError(
                f"success_threshold must be between 1 and {len(node.children)}, "
                f"got {node.success_threshold}",
                t.value,
            )
    if t in (NodeType.REPEAT, NodeType.RETRY):
        value = node.times if t is NodeType.REPEAT else node.attempts
        if value is None or value < 1:
            raise TreeSpecError(f"{_a(t)} needs a count of at least 1", t.value)
    if t is NodeType.TIMEOUT and (node.seconds is None or node.seconds <= 0):
        raise TreeSpecError("a timeout needs a positive number of seconds", t.value)


# --- building ------------------------------------------------------------------


#: A room argument filled when the step runs: the room the robot is in then ("leave the
#: room" as a step of a lesson; the world's leave_room reads it).
HERE_ROOM = "{here:room}"


def action(name: str, **args: ArgValue) -> Node:
    return Node(NodeType.ACTION, name=name, args=tuple(args.items()))


def condition(name: str, **args: ArgValue) -> Node:
    return Node(NodeType.CONDITION, name=name, args=tuple(args.items()))


def subtree(name: str, **args: ArgValue) -> Node:
    return Node(NodeType.SUBTREE, name=name, args=tuple(args.items()))


def sequence(*children: Node) -> Node:
    return Node(NodeType.SEQUENCE, children=children)


def fallback(*children: Node) -> Node:
    return Node(NodeType.FALLBACK, children=children)


def parallel(*children: Node, success_threshold: int | None = None) -> Node:
    return Node(NodeType.PARALLEL, children=children, success_threshold=success_threshold)


def inverter(child: Node) -> Node:
    return Node(NodeType.INVERTER, children=(child,))


def negated(check: Node) -> Node:
    """The check that holds when `check` does not: not X, and X for not X (no double not)."""
    return check.child if check.type is NodeType.INVERTER else inverter(check)


def repeat(child: Node, times: int) -> Node:
    return Node(NodeType.REPEAT, children=(child,), times=times)


def retry(child: Node, attempts: int) -> Node:
    return Node(NodeType.RETRY, children=(child,), attempts=attempts)


def timeout(child: Node, seconds: float) -> Node:
    return Node(NodeType.TIMEOUT, children=(child,), seconds=seconds)


def force_success(child: Node) -> Node:
    return Node(NodeType.FORCE_SUCCESS, children=(child,))


# --- walking -------------------------------------------------------------------

ROOT_ID = "0"


def iter_nodes(root: Node, root_id: str = ROOT_ID) -> Iterator[tuple[str, Node]]:
    """Every (id, node) pair, depth first, parents before children."""
    stack: list[tuple[str, Node]] = [(root_id, root)]
    while stack:
        node_id, node = stack.pop()
        yield node_id, node
        for index in range(len(node.children) - 1, -1, -1):
            stack.append((f"{node_id}.{index}", node.children[index]))


def child_id(parent_id: str, index: int) -> str:
    return f"{parent_id}.{index}"


def parent_id(node_id: str) -> str | None:
    """The id of a node's parent, None for the root."""
    head, sep, _ = node_id.rpartition(".")
    return head if sep else None


def id_order(node_id: str) -> tuple[int, ...]:
    """A sort key for ids in tree order ("0.2" before "0.10", a parent before its children);
    reversed, later ids come first, so removing in that order leaves the others valid."""
    return tuple(int(part) for part in node_id.split("."))


def get_node(root: Node, node_id: str) -> Node:
    """The node at `node_id`; TreeSpecError if there is none."""
    parts = node_id.split(".")
    if parts[0] != ROOT_ID:
        raise TreeSpecError(f"node ids start at {ROOT_ID!r}", node_id)
    node = root
    for part in parts[1:]:
        try:
            node = node.children[int(part)]
        except (ValueError, IndexError):
            raise TreeSpecError("no such node", node_id) from None
    return node
