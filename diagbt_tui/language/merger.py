"""Edits of a running tree from what the user says next, by merge rules kept as data.

`skills/merge_rules.yaml` says which follow-ups are edits (progression, condition
habits, contrast, parallel, correction, insertion, cancel, undo) and, for habits,
which tree wraps each guarded call. This module classifies a sentence with those rules
and computes each edit as pure operations over the spec (`EditOp`s addressed by node
id), so the engine can apply exactly those operations to the running tree and keep
the state of everything else; the inverse operations make `undo` exact.
"""

from __future__ import annotations

import re
from collections.abc import Iterable, Mapping, Sequence
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import yaml

from diagbt_tui import paths
from diagbt_tui.bt.canonical import from_dict
from diagbt_tui.bt.spec import ArgValue, Node, NodeType, get_node, iter_nodes, sequence
from diagbt_tui.errors import DiagbtError, FileFormatError

EDIT_KINDS = frozenset(
    {"cancel", "stay", "pause", "undo", "resume", "again", "drop", "habit_off", "habit", "contrast",
     "parallel", "correct", "instead", "insert", "append"}
)


@dataclass(frozen=True)
class MergeRule:
    """One rule: sentences matching any pattern are an edit of `kind`."""

    name: str
    kind: str
    patterns: tuple[re.Pattern[str], ...]
    habit: str | None = None


@dataclass(frozen=True)
class Habit:
    """A standing condition: every `guards` call still to run is wrapped in `tree`."""

    name: str
    says: str
    says_ing: str
    guards: str
    tree: Node
    within: tuple[re.Pattern[str], ...] = ()
    #: what the guard does for one call, offered when a call it would have guarded failed
    #: ("go round it"); "" offers nothing
    offer: str = ""
    #: answers that take the offer for that call, the offer itself first
    offer_words: tuple[str, ...] = ()

    def wrap(self, call: Node) -> Node:
        """The guard tree for one call, "{target}" filled with the call's argument."""
        values = {k: v for k, v in call.args}
        return _fill(self.tree, values)

    def is_guard(self, node: Node) -> bool:
        """Whether `node` is this habit's guard around some call (marked as a repair or
        not: a skill taught with the habit on keeps it so)."""
        first = node.children[0] if node.children else None
        return (
            node.type is NodeType.FALLBACK
            and first is not None
            and first.name == self.guards
            and node.with_repair("") == self.wrap(first)
        )


@dataclass(frozen=True)
class MergeMatch:
    """A sentence classified as an edit; `rest` is the instruction it carries."""

    rule: MergeRule
    text: str
    rest: str = ""

    @property
    def kind(self) -> str:
        return self.rule.kind


@dataclass(frozen=True)
class EditOp:
    """One change to a tree: replace a node, insert a child, or remove a node."""

    op: str  # replace | insert | remove
    node_id: str  # replace/remove: the node; insert: the parent
    node: Node | None = None
    index: int | None = None  # insert: the position among the parent's children


@dataclass(frozen=True)
class Edit:
    """An edit's result: the new tree, the ops that make it, their inverse, the changed ids."""

    tree: Node
    ops: tuple[EditOp, ...]
    inverse: tuple[EditOp, ...]
    changed: tuple[str, ...]
    kind: str = ""
    summary: str = ""

    @property
    def empty(self) -> bool:
        return not self.ops


@dataclass
class Merger:
    """The merge rules and habits, loaded from data."""

    rules: list[MergeRule]
    habits: dict[str, Habit] = field(default_factory=dict)

    @classmethod
    def load(cls, path: Path | None = None) -> Merger:
        path = path or paths.shipped_skills_dir() / "merge_rules.yaml"
        try:
            data = yaml.safe_load(path.read_text(encoding="utf-8"))
        except (OSError, yaml.YAMLError) as err:
            raise FileFormatError(path, f"cannot read the merge rules: {err}") from None
        try:
            return cls.from_dict(data)
        except (DiagbtError, re.error, KeyError, TypeError) as err:
            raise FileFormatError(path, f"bad merge rules: {err}") from None

    @classmethod
    def from_dict(cls, data: Mapping[str, Any]) -> Merger:
        rules = []
        for raw in data.get("rules") or []:
            kind = str(raw["kind"])
            if kind not in EDIT_KINDS:
                raise DiagbtError(f"rule {raw.get('name')!r}: unknown kind {kind!r}")
            rules.append(MergeRule(
                name=str(raw["name"]), kind=kind,
                patterns=tuple(re.compile(p) for p in raw["patterns"]),
                habit=raw.get("habit"),
            ))
        habits = {}
        for name, raw in (data.get("habits") or {}).items():
            habits[str(name)] = Habit(
                name=str(name), says=str(raw["says"]), says_ing=str(raw["says_ing"]),
                guards=str(raw["guards"]), tree=from_dict(raw["tree"]),
                within=tuple(re.compile(p) for p in raw.get("within") or ()),
                offer=str(raw.get("offer") or ""),
                offer_words=tuple(str(w) for w in [raw.get("offer"),
                                                   *(raw.get("offer_words") or ())] if w),
            )
        return cls(rules, habits)

    # --- reading sentences -----------------------------------------------------------
    def classify(self, text: str) -> MergeMatch | None:
        """The first rule matching the whole sentence, or None (then it is a new task)."""
        said = clean(text)
        for rule in self.rules:
            for pattern in rule.patterns:
                found = pattern.fullmatch(said)
                if found:
                    rest = found.groupdict().get("rest") or ""
                    return MergeMatch(rule, said, rest.strip(" ,"))
        return None

    def split_habits(self, text: str) -> tuple[str, list[str]]:
        """Take habit clauses out of an instruction: the rest, and the habits named."""
        found: list[str] = []
        rest = text
        for habit in self.habits.values():
            for pattern in habit.within:
                new = pattern.sub("", rest.lower()) if pattern.search(rest.lower()) else None
                if new is not None:
                    match = pattern.search(rest.lower())
                    assert match is not None
                    rest = (rest[: match.start()] + rest[match.end():]).strip(" ,.")
                    found.append(habit.name)
                    break
        return rest, found

    # --- edits -----------------------------------------------------------------------
    def guard(self, tree: Node, habit: Habit, done: Iterable[str] = (), why: str = "") -> Edit:
        """Wrap every `habit.guards` call not yet finished in the habit's guard (marked as
        a repair, `why`, when one is given)."""
        finished = set(done)
        ops = []
        inverse = []
        for node_id, node in iter_nodes(tree):
            if node.name != habit.guards or not node.is_leaf or node_id in finished:
                continue
            if _inside_guard(tree, node_id, habit):
                continue
            wrapped = habit.wrap(node)
            ops.append(EditOp("replace", node_id, wrapped.with_repair(why) if why else wrapped))
            inverse.append(EditOp("replace", node_id, node))
        return _edit(tree, ops, inverse, "habit")

    def guard_step(self, tree: Node, habit: Habit, node_id: str) -> Edit:
        """Wrap the one `habit.guards` call at `node_id` in the habit's guard ("yes, go
        round it" guards the drive the box stopped, not the later ones)."""
        return self._replace(tree, node_id, habit.wrap(get_node(tree, node_id)), "habit")

    def unguard(self, tree: Node, habit: Habit, done: Iterable[str] = ()) -> Edit:
        """Undo `guard`: every guard of this habit not finished becomes its call again."""
        finished = set(done)
        ops = []
        inverse = []
        for node_id, node in iter_nodes(tree):
            if node_id not in finished and habit.is_guard(node):
                ops.append(EditOp("replace", node_id, node.children[0]))
                inverse.append(EditOp("replace", node_id, node))
        return _edit(tree, _outermost(ops), _outermost(inverse), "habit_off")

    def append(self, tree: Node, new: Node) -> Edit:
        """Progression / juxtaposition: `new` runs after everything else."""
        if tree.type is NodeType.SEQUENCE:
            steps = _steps(new)
            ops = [EditOp("insert", "0", step, len(tree.children) + i) for i, step in
                   enumerate(steps)]
            inverse = [EditOp("remove", f"0.{len(tree.children) + i}") for i in
                       range(len(steps))]
            return _edit(tree, ops, inverse, "append")
        return self._replace(tree, "0", sequence(tree, *_steps(new)), "append")

    def insert_before(self, tree: Node, current: str, new: Node) -> Edit:
        """Insertion ("first open the door"): `new` runs now, then the current step again."""
        old = get_node(tree, current)
        return self._replace(tree, current, sequence(*_steps(new), *_steps(old)), "insert")

    def contrast(self, tree: Node, current: str, new: Node) -> Edit:
        """Contrast ("if you can't find it, tell me"): a fallback around the current step."""
        from diagbt_tui.bt.spec import fallback

        return self._replace(tree, current, fallback(get_node(tree, current), new), "contrast")

    def parallel(self, tree: Node, current: str, new: Node) -> Edit:
        """Parallel ("say hello while you drive"): `new` runs beside the current step."""
        from diagbt_tui.bt.spec import parallel

        return self._replace(tree, current, parallel(get_node(tree, current), new), "parallel")

    def correct(self, tree: Node, old: ArgValue, new: ArgValue, done: Iterable[str] = ()) -> Edit:
        """Correction: every argument `old` still to be used becomes `new`."""
        finished = set(done)
        ops = []
        inverse = []
        for node_id, node in iter_nodes(tree):
            if node.is_leaf and node_id not in finished and old in node.arg_map.values():
                changed = {k: (new if v == old else v) for k, v in node.args}
                ops.append(EditOp("replace", node_id, node.with_args(**changed)))
                inverse.append(EditOp("replace", node_id, node))
        return _edit(tree, ops, inverse, "correct")

    @staticmethod
    def _replace(tree: Node, node_id: str, new: Node, kind: str) -> Edit:
        old = get_node(tree, node_id)
        return _edit(tree, [EditOp("replace", node_id, new)], [EditOp("replace", node_id, old)],
                     kind)


# --- pure tree operations --------------------------------------------------------------


def apply_op(tree: Node, op: EditOp) -> Node:
    """The tree after one op (the spec side of what the engine does to the running tree)."""
    if op.op == "replace":
        assert op.node is not None
        return _at(tree, op.node_id, lambda _: op.node)  # type: ignore[arg-type,return-value]
    if op.op == "insert":
        assert op.node is not None and op.index is not None
        new = op.node

        def _insert(parent: Node) -> Node:
            kids = list(parent.children)
            kids.insert(op.index if op.index is not None else len(kids), new)
            return parent.with_children(kids)

        return _at(tree, op.node_id, _insert)
    if op.op == "remove":
        head, _, last = op.node_id.rpartition(".")
        if not head:
            raise DiagbtError("cannot remove the root of a tree")
        index = int(last)
        return _at(tree, head, lambda p: p.with_children(
            [c for i, c in enumerate(p.children) if i != index]))
    raise DiagbtError(f"unknown edit op {op.op!r}")


def apply_ops(tree: Node, ops: Sequence[EditOp]) -> Node:
    for op in ops:
        tree = apply_op(tree, op)
    return tree


def _at(tree: Node, node_id: str, change: Any) -> Node:
    parts = node_id.split(".")[1:]
    return _rebuild(tree, [int(p) for p in parts], change)


def _rebuild(node: Node, path: list[int], change: Any) -> Node:
    if not path:
        result: Node = change(node)
        return result
    kids = list(node.children)
    kids[path[0]] = _rebuild(kids[path[0]], path[1:], change)
    return node.with_children(kids)


def _edit(tree: Node, ops: list[EditOp], inverse: list[EditOp], kind: str) -> Edit:
    new = apply_ops(tree, ops)
    changed = tuple(_changed_ids(ops))
    return Edit(new, tuple(ops), tuple(reversed(inverse)), changed, kind)


def _changed_ids(ops: Sequence[EditOp]) -> list[str]:
    out = []
    for op in ops:
        if op.op == "replace" and op.node is not None:
            out += [i for i, _ in iter_nodes(op.node, op.node_id)]
        elif op.op == "insert" and op.node is not None:
            out += [i for i, _ in iter_nodes(op.node, f"{op.node_id}.{op.index}")]
    return out


def _outermost(ops: list[EditOp]) -> list[EditOp]:
    """Drop ops inside another op's node (a replace of the parent covers them)."""
    ids = [op.node_id for op in ops]
    return [op for op in ops if not any(op.node_id.startswith(o + ".") for o in ids)]


def _inside_guard(tree: Node, node_id: str, habit: Habit) -> bool:
    """Whether some ancestor of `node_id` is already this habit's guard."""
    head, sep, _ = node_id.rpartition(".")
    while sep:
        if habit.is_guard(get_node(tree, head)):
            return True
        head, sep, _ = head.rpartition(".")
    return False


def _steps(node: Node) -> list[Node]:
    """A sequence's children, or the node itself: the steps it adds to a plan."""
    return list(node.children) if node.type is NodeType.SEQUENCE else [node]


def _fill(node: Node, values: Mapping[str, ArgValue]) -> Node:
    if node.is_leaf:
        args = {}
        for key, value in node.args:
            name = value[1:-1] if isinstance(value, str) and value.startswith("{") else None
            args[key] = values.get(name, value) if name else value
        return node.with_args(**args)
    return node.with_children([_fill(c, values) for c in node.children])


def clean(text: str) -> str:
    """Lower case, curly quotes straightened, end punctuation and extra spaces dropped."""
    said = text.replace("’", "'").lower().strip()
    said = re.sub(r"\s+", " ", said)
    return said.rstrip(" .!?")
