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
from collections.abc import Iterable, Iterator, Mapping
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
    REACTIVE_SEQUENCE = "reactive_sequence"
    """BT.CPP ReactiveSequence: every tick starts again at the first child, so earlier
    conditions are re-checked; a running child is halted when an earlier one fails."""
    REACTIVE_FALLBACK = "reactive_fallback"
    """BT.CPP ReactiveFallback: every tick starts again at the first child; a running
    child is halted when an earlier one succeeds."""
    IF_THEN_ELSE = "if_then_else"
    """BT.CPP IfThenElse: 2 or 3 children (condition, then, else). The condition is ticked
    until it finishes, then only the chosen branch runs; with no else, a failed condition
    is FAILURE. `when(C, X)` is if_then_else(C, X, always_success): nothing to do if not C."""
    WHILE_DO_ELSE = "while_do_else"
    """BT.CPP WhileDoElse: 2 or 3 children (condition, do, else), reactive: the condition
    is re-checked every tick and the running branch halted when its outcome changes."""
    SWITCH = "switch"
    """BT.CPP Switch2..Switch6: `variable` (a literal or `{item}`) compared with `cases`;
    the matching case's child runs, the last child is the default."""
    DELAY = "delay"
    """BT.CPP Delay: waits `seconds` of simulation time, then runs its child."""
    KEEP_RUNNING_UNTIL_FAILURE = "keep_running_until_failure"
    """BT.CPP KeepRunningUntilFailure: a succeeding child is run again (RUNNING); FAILURE
    when the child fails."""
    RUN_ONCE = "run_once"
    """BT.CPP RunOnce: runs its child to the end once; later runs of the node return
    that first result without ticking the child."""
    FOR_EACH = "for_each"
    """Runs its child once per member of the set `over` (a named set such as `rooms`,
    `things_at:<place>`, or a literal `a;b;c`), the member readable as `{var}` in the
    child's arguments. `stop_on` failure: FAILURE at the first failing item, SUCCESS
    after the last (BT.CPP LoopString); success: SUCCESS at the first succeeding item,
    FAILURE if none (Inverter(LoopString(Inverter(child))))."""
    ALWAYS_SUCCESS = "always_success"
    """A leaf that returns SUCCESS at once (BT.CPP AlwaysSuccess)."""
    ALWAYS_FAILURE = "always_failure"
    """A leaf that returns FAILURE at once (BT.CPP AlwaysFailure)."""
    SLEEP = "sleep"
    """A leaf that is RUNNING for `seconds` of simulation time, then SUCCESS (BT.CPP Sleep)."""


class StopOn(str, Enum):
    """When a for_each stops before its last item."""

    FAILURE = "failure"
    """At the first item whose child fails (FAILURE); SUCCESS after the last item."""
    SUCCESS = "success"
    """At the first item whose child succeeds (SUCCESS); FAILURE if no item succeeds."""


COMPOSITES = frozenset({
    NodeType.SEQUENCE, NodeType.FALLBACK, NodeType.PARALLEL, NodeType.REACTIVE_SEQUENCE,
    NodeType.REACTIVE_FALLBACK, NodeType.IF_THEN_ELSE, NodeType.WHILE_DO_ELSE, NodeType.SWITCH,
})
DECORATORS = frozenset({
    NodeType.INVERTER, NodeType.REPEAT, NodeType.RETRY, NodeType.TIMEOUT,
    NodeType.FORCE_SUCCESS, NodeType.DELAY, NodeType.KEEP_RUNNING_UNTIL_FAILURE,
    NodeType.RUN_ONCE, NodeType.FOR_EACH,
})
#: Named calls: what the registry binds (primitives, conditions, learned skills).
LEAVES = frozenset({NodeType.ACTION, NodeType.CONDITION, NodeType.SUBTREE})
#: Built-in leaves: no name, no arguments, nothing to bind.
BUILTIN_LEAVES = frozenset({NodeType.ALWAYS_SUCCESS, NodeType.ALWAYS_FAILURE, NodeType.SLEEP})
#: Composites whose children play fixed roles (condition, then, else).
BRANCHING = frozenset({NodeType.IF_THEN_ELSE, NodeType.WHILE_DO_ELSE})
#: How many cases a switch may have (BT.CPP has Switch2 .. Switch6).
SWITCH_CASES = range(2, 7)

#: Names accepted on reading for a node type (sugar); output always uses the value.
TYPE_ALIASES: Mapping[str, NodeType] = {
    **{t.value: t for t in NodeType},
    "selector": NodeType.FALLBACK,
    "invert": NodeType.INVERTER,
    "not": NodeType.INVERTER,
    "loop": NodeType.REPEAT,
    "forcesuccess": NodeType.FORCE_SUCCESS,
    "force-success": NodeType.FORCE_SUCCESS,
    "foreach": NodeType.FOR_EACH,
    "for-each": NodeType.FOR_EACH,
    "ifthenelse": NodeType.IF_THEN_ELSE,
    "whiledoelse": NodeType.WHILE_DO_ELSE,
    "reactivesequence": NodeType.REACTIVE_SEQUENCE,
    "reactivefallback": NodeType.REACTIVE_FALLBACK,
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
    over: str = ""
    var: str = ""
    stop_on: StopOn | None = None
    variable: str = ""
    cases: tuple[str, ...] = ()
    repair: str = ""
    """Empty for a step the user asked for; else why it was added ("to reach the cup")."""

    def __post_init__(self) -> None:
        object.__setattr__(self, "type", NodeType(self.type))
        object.__setattr__(self, "args", tuple(sorted(dict(self.args).items())))
        object.__setattr__(self, "children", tuple(self.children))
        object.__setattr__(self, "cases", tuple(self.cases))
        if self.type is NodeType.FOR_EACH:
            if isinstance(self.over, str) and ";" in self.over:
                object.__setattr__(self, "over", literal_set(self.over.split(";")))
            object.__setattr__(self, "var", self.var or "item")
            object.__setattr__(self, "stop_on", StopOn(self.stop_on or StopOn.FAILURE))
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
    def is_builtin_leaf(self) -> bool:
        """always_success, always_failure, sleep: leaves with nothing to bind."""
        return self.type in BUILTIN_LEAVES

    @property
    def members(self) -> tuple[str, ...] | None:
        """A for_each's literal items (`over: a;b;c`), None for a named set (`rooms`)."""
        if ";" not in self.over:
            return None
        return tuple(part.strip() for part in self.over.split(";") if part.strip())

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
        if self.type is NodeType.FOR_EACH:
            until = " until success" if self.stop_on is StopOn.SUCCESS else ""
            return f"for_each {self.var} in {self.over}{until}"
        if self.type is NodeType.SWITCH:
            return f"switch {self.variable}: {' | '.join(self.cases)} | default"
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
        if self.type in (NodeType.TIMEOUT, NodeType.DELAY, NodeType.SLEEP):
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

    def with_repair(self, reason: str) -> Node:
        """This node marked as added by the robot, `reason` saying why ("to reach the cup")."""
        return _replace(self, repair=reason)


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
    if t in BUILTIN_LEAVES and node.name:
        raise TreeSpecError(f"{_a(t)} has no name", label)
    if t in BUILTIN_LEAVES and node.children:
        raise TreeSpecError(f"{_a(t)} is a leaf and cannot have children", label)
    if not isinstance(node.repair, str):
        raise TreeSpecError(f"a repair is a reason in words, got {node.repair!r}", label)
    if t in BRANCHING and len(node.children) not in (2, 3):
        raise TreeSpecError(
            f"{_a(t)} has 2 or 3 children (condition, then, else), it has {len(node.children)}",
            label,
        )
    if t in COMPOSITES and not node.children:
        raise TreeSpecError(f"{_a(t)} needs at least one child", label)
    if t in DECORATORS and len(node.children) != 1:
        raise TreeSpecError(
            f"{_a(t)} decorates exactly one child, it has {len(node.children)}", label
        )
    _check_params(node)
    _check_loop(node)
    _check_switch(node)


def _check_loop(node: Node) -> None:
    t = node.type
    if t is not NodeType.FOR_EACH:
        if node.over or node.var or node.stop_on is not None:
            raise TreeSpecError(f"{_a(t)} has no over, var or stop_on", node.name or t.value)
        return
    if not isinstance(node.over, str) or not node.over.strip():
        raise TreeSpecError("a for_each needs a set to go over (over: rooms)", t.value)
    if node.members == ():
        raise TreeSpecError(f"a for_each over {node.over!r} has no items", t.value)
    if not isinstance(node.var, str) or not node.var.isidentifier():
        raise TreeSpecError(f"a for_each's var must be a plain name, got {node.var!r}", t.value)


def _check_switch(node: Node) -> None:
    t = node.type
    if t is not NodeType.SWITCH:
        if node.variable or node.cases:
            raise TreeSpecError(f"{_a(t)} has no variable or cases", node.name or t.value)
        return
    if not isinstance(node.variable, str) or not node.variable:
        raise TreeSpecError("a switch needs a variable (a value or {item})", t.value)
    if len(node.cases) not in SWITCH_CASES:
        raise TreeSpecError(
            f"a switch has {SWITCH_CASES.start} to {SWITCH_CASES.stop - 1} cases, "
            f"it has {len(node.cases)}", t.value)
    if not all(isinstance(c, str) and c for c in node.cases):
        raise TreeSpecError("a switch's cases are non-empty text", t.value)
    if len(node.children) != len(node.cases) + 1:
        raise TreeSpecError(
            f"a switch with {len(node.cases)} cases has {len(node.cases) + 1} children "
            f"(one per case, then the default), it has {len(node.children)}", t.value)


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
        NodeType.DELAY: "seconds",
        NodeType.SLEEP: "seconds",
    }.get(t)
    for param in ("success_threshold", "times", "attempts", "seconds"):
        value = getattr(node, param)
        if value is None:
            continue
        if param != expected:
            raise TreeSpecError(f"{_a(t)} has no {param}", node.name or t.value)
        if isinstance(value, bool) or not isinstance(value, (int, float)):
            raise TreeSpecError(f"{param} must be a number, got {value!r}", t.value)
        if not math.isfinite(value):  # .nan, .inf: no number to run or to export to BT.CPP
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
    if t in (NodeType.DELAY, NodeType.SLEEP) and (node.seconds is None or node.seconds < 0):
        raise TreeSpecError(f"{_a(t)} needs a number of seconds (0 or more)", t.value)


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


def reactive_sequence(*children: Node) -> Node:
    return Node(NodeType.REACTIVE_SEQUENCE, children=children)


def reactive_fallback(*children: Node) -> Node:
    return Node(NodeType.REACTIVE_FALLBACK, children=children)


def always_success() -> Node:
    return Node(NodeType.ALWAYS_SUCCESS)


def always_failure() -> Node:
    return Node(NodeType.ALWAYS_FAILURE)


def if_then_else(cond: Node, then: Node, otherwise: Node | None = None) -> Node:
    """If `cond` succeeds run `then`, else `otherwise` (none: FAILURE when `cond` fails)."""
    kids = (cond, then) if otherwise is None else (cond, then, otherwise)
    return Node(NodeType.IF_THEN_ELSE, children=kids)


def when(cond: Node, then: Node) -> Node:
    """"X if C": `then` when `cond` holds, otherwise nothing to do (SUCCESS).

    >>> when(condition("is_open", object="fridge"), action("close", object="fridge")).describe()
    'if_then_else'
    """
    return if_then_else(cond, then, always_success())


def while_do_else(cond: Node, do: Node, otherwise: Node | None = None) -> Node:
    kids = (cond, do) if otherwise is None else (cond, do, otherwise)
    return Node(NodeType.WHILE_DO_ELSE, children=kids)


def switch(variable: str, cases: Mapping[str, Node], default: Node) -> Node:
    """Runs the child of the case equal to `variable` (a literal or `{item}`), else `default`."""
    return Node(NodeType.SWITCH, variable=variable, cases=tuple(cases),
                children=(*cases.values(), default))


def delay(child: Node, seconds: float) -> Node:
    return Node(NodeType.DELAY, children=(child,), seconds=seconds)


def sleep(seconds: float) -> Node:
    return Node(NodeType.SLEEP, seconds=seconds)


def keep_running_until_failure(child: Node) -> Node:
    return Node(NodeType.KEEP_RUNNING_UNTIL_FAILURE, children=(child,))


def run_once(child: Node) -> Node:
    return Node(NodeType.RUN_ONCE, children=(child,))


def for_each(
    child: Node, over: str, var: str = "item", stop_on: StopOn = StopOn.FAILURE
) -> Node:
    """`child` once per member of `over`, e.g. for_each(action("go_to", target="{item}"),
    "rooms"); stop_on SUCCESS stops at the first item that succeeds ("look for it")."""
    return Node(NodeType.FOR_EACH, children=(child,), over=over, var=var, stop_on=stop_on)


def literal_set(items: Iterable[str]) -> str:
    """A for_each's `over` for a literal list: "kitchen;bedroom"; one item is "kitchen;"
    (without the ";" it would name a set)."""
    parts = [i.strip() for i in items if i.strip()]
    return ";".join(parts) + (";" if len(parts) == 1 else "") if parts else ";"


def placeholder(var: str) -> str:
    """How a child's argument names a loop's current item: `{item}` (BT.CPP's syntax)."""
    return "{" + var + "}"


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
