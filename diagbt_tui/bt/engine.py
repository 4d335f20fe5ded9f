"""Runs a tree spec on py_trees: compile once, tick, snapshot, and edit while running.

    engine = Engine(registry, resolve_subtree=store.expand, clock=world.clock)
    run = engine.load(spec)          # every leaf bound, or UnknownNodeError listing all
    snap = run.tick()                # Snapshot: id, status, feedback for every node
    run.insert("0", 1, action("say", text="hi"))   # the rest keeps its state

Semantics (the paper's, section II-A; behaviours.py holds the composites):
- Sequences and fallbacks have memory: a RUNNING child is resumed, not restarted, and
  earlier children are not re-checked. A sequence ticks, in order, each child that has
  not succeeded in this run; a fallback each child that has not failed.
- Parallel M of N: SUCCESS when M children succeeded, FAILURE when more than N - M
  failed (default M = N). Finished children are not ticked again in that run; when the
  parallel finishes, children still running are stopped.
- Decorators: inverter; repeat(times) fails as soon as its child fails; retry(attempts)
  fails on the attempts-th failure; timeout(seconds) on the injected `clock`;
  force_success turns FAILURE into SUCCESS (RUNNING stays RUNNING).
- BT.CPP's nodes (bt/control.py): reactive_sequence / reactive_fallback re-tick from
  the first child and halt the running one; if_then_else, while_do_else, switch,
  delay and sleep (on `clock`), keep_running_until_failure, run_once, always_*.
- for_each resolves its set through `sets` (a SetResolver, the world) when it starts,
  and rebuilds its child bound to each item as the item starts (ids "<loop id>.0...");
  the snapshot's NodeState.item is the current item.
- A subtree node calls a learned skill: `resolve_subtree(name, args)` returns its
  expanded tree, inlined under the subtree node (ids "<subtree id>.0..."), nested at
  most `max_depth` deep.
- Snapshots list every spec node (plus inlined ones) with py_trees' status: INVALID
  until ticked in this run; a finished node shows SUCCESS/FAILURE until its parent
  starts a new run (or the tree is halted); a node stopped while running is INVALID.
  Feedback is the behaviour's feedback_message, left out ("") for INVALID nodes.
- Once the root has finished, tick() does nothing: halt() then tick() runs it afresh.
- halt() stops every running behaviour (terminate() cancels motion) and resets the
  whole tree to INVALID.

Edits (replace / insert / remove by spec id) keep the state of everything untouched:
finished children stay finished, a running behaviour keeps running (same instance, no
terminate/initialise) unless the edit removes it or puts new work before it. A
replaced or removed running node is stopped first; nothing is ever left running under
a node that is not. The new children are INVALID, so by the resume rules above:
- inserting at or before the running child of a sequence runs the inserted child
  next; the interrupted child is stopped and restarts (initialise) after it;
- replacing a finished child of a running sequence runs the replacement next;
- a replacement that contains a node of the replaced subtree unchanged (the running
  step wrapped in a timeout, a parallel, a fallback, a sequence; or such a wrap undone)
  takes that node over with its state: a running action goes on running (in a new
  sequence behind a new first step it is paused, and restarts when its turn comes).
A finished ancestor of the edit re-opens (RUNNING again, so only the new work runs)
when, given its children's statuses after the edit, it has work left: e.g. a failed
sequence whose failed step was replaced, or a finished sequence with a step appended.
A finished timeout that re-opens gets a fresh deadline; repeat/retry keep their counts.
"""

from __future__ import annotations

import time
from collections.abc import Callable, Collection, Iterator, Mapping
from dataclasses import dataclass, field

import py_trees
from py_trees.behaviour import Behaviour
from py_trees.common import Status as PtStatus

from diagbt_tui.bt import edit, loops
from diagbt_tui.bt.behaviours import (
    ClockTimeout,
    Fallback,
    ParallelMofN,
    Repeat,
    ResumingComposite,
    Retry,
    Sequence,
    SubtreeCall,
)
from diagbt_tui.bt.control import (
    Constant,
    Delay,
    ForEach,
    IfThenElse,
    KeepRunningUntilFailure,
    Reactive,
    RunOnce,
    Sleep,
    Switch,
    WhileDoElse,
)
from diagbt_tui.bt.loops import SetResolver
from diagbt_tui.bt.registry import Registry
from diagbt_tui.bt.snapshot import NodeState, Snapshot, Status
from diagbt_tui.bt.spec import ROOT_ID, ArgValue, Node, NodeType, StopOn, parent_id
from diagbt_tui.errors import TreeSpecError, UnknownNodeError

#: Expands a learned skill's call: (skill name, call arguments) -> its tree with the
#: arguments substituted. Raise UnknownNodeError / LookupError (or return None) if unknown.
SubtreeResolver = Callable[[str, Mapping[str, ArgValue]], Node | None]

_FINISHED = (PtStatus.SUCCESS, PtStatus.FAILURE)
_STATUS = {pt: Status(pt.value) for pt in PtStatus}


@dataclass
class _Plan:
    """A spec node with its subtree calls resolved, before any behaviour exists."""

    node: Node
    children: list[_Plan] = field(default_factory=list)
    reused: _Part | None = None  # an already running part taken over unchanged


@dataclass
class _Part:
    """A compiled node: its spec node, its behaviour, and its parts (inlined for subtrees)."""

    node: Node
    behaviour: Behaviour
    children: list[_Part] = field(default_factory=list)


def _mark_done(root: _Part, node_id: str) -> None:
    """Put an always-succeeding stand-in where the subtree `node_id` was ticked; the
    subtree's own parts stay for display, marked succeeded (nothing ticks them)."""
    chain = _chain(root, node_id)
    if len(chain) < 2:
        return
    parent, part = chain[-2], chain[-1]
    if not isinstance(parent.behaviour, py_trees.composites.Composite):
        raise TreeSpecError("only a step of a composite can be marked done", node_id)
    stand_in = py_trees.behaviours.Success(part.behaviour.name)
    stand_in.status = PtStatus.SUCCESS
    _set_child(parent.behaviour, _last_index(node_id), stand_in)
    for inner in _walk(part):
        inner.behaviour.status = PtStatus.SUCCESS
    part.behaviour = stand_in


def _walk(part: _Part) -> Iterator[_Part]:
    yield part
    for child in part.children:
        yield from _walk(child)


class _Reuse:
    """The parts of a replaced subtree that its replacement may take over unchanged.

    A replacement that contains a node of the old subtree (wrapping the running step
    in a timeout, a parallel, a fallback; undoing such a wrap) keeps that node's
    behaviours, so a running action goes on running instead of restarting.
    """

    def __init__(self, root: _Part) -> None:
        self._parts = list(self._spec_parts(root))
        self._used: set[int] = set()
        self.taken: list[_Part] = []

    @staticmethod
    def _spec_parts(part: _Part) -> Iterator[_Part]:
        yield part
        if part.node.type is not NodeType.SUBTREE:
            for child in part.children:
                yield from _Reuse._spec_parts(child)

    def take(self, node: Node) -> _Part | None:
        for part in self._parts:
            if part.node != node:
                continue
            inside = [id(p) for p in _walk(part)]
            if not self._used.intersection(inside):
                self._used.update(inside)
                self.taken.append(part)
                return part
        return None

    def kept(self) -> set[int]:
        return set(self._used)


class Engine:
    """Compiles specs against a registry of leaves and a resolver of learned skills."""

    def __init__(
        self,
        registry: Registry,
        resolve_subtree: SubtreeResolver | None = None,
        clock: Callable[[], float] = time.monotonic,
        max_depth: int = 8,
        sets: SetResolver | None = None,
    ) -> None:
        self.registry = registry
        self.resolve_subtree = resolve_subtree
        self.clock = clock
        self.max_depth = max_depth
        self.sets = sets

    def unbound(self, spec: Node) -> list[str]:
        """Names in `spec` (and the skills it calls) that nothing binds, sorted."""
        unknown: list[str] = []
        self._plan(spec, ROOT_ID, 0, unknown)
        return sorted(set(unknown))

    def load(self, spec: Node, done: Collection[str] = ()) -> RunningTree:
        """Validate and compile `spec` once; UnknownNodeError before anything runs.

        `done` names subtrees (by id) that already succeeded, such as the steps finished
        before a stop that the user undoes: they show as succeeded and do not run again.
        """
        root = self.compile(spec)
        for node_id in done:
            _mark_done(root, node_id)
        return RunningTree(self, spec, root)

    def compile(self, spec: Node, where: str = ROOT_ID) -> _Part:
        """The compiled parts of `spec`, or UnknownNodeError listing every unbound name.

        A leaf is looked up by name whatever its kind (action or condition).
        """
        return self._build(self._checked_plan(spec, where))

    def _checked_plan(self, spec: Node, where: str, reuse: _Reuse | None = None) -> _Plan:
        unknown: list[str] = []
        plan = self._plan(spec, where, 0, unknown, reuse)
        if unknown:
            raise UnknownNodeError(unknown)
        return plan

    # --- resolving ------------------------------------------------------------
    def _plan(
        self, node: Node, node_id: str, depth: int, unknown: list[str], reuse: _Reuse | None = None
    ) -> _Plan:
        taken = reuse.take(node) if reuse is not None else None
        if taken is not None:
            return _Plan(node, reused=taken)
        if node.type in (NodeType.ACTION, NodeType.CONDITION):
            if node.name not in self.registry:
                unknown.append(node.name)
            return _Plan(node)
        if node.type is NodeType.SUBTREE:
            expanded = self._resolve(node, node_id, depth, unknown)
            if expanded is None:
                return _Plan(node)
            return _Plan(node, [self._plan(expanded, f"{node_id}.0", depth + 1, unknown)])
        kids = [
            self._plan(c, f"{node_id}.{i}", depth, unknown, reuse)
            for i, c in enumerate(node.children)
        ]
        return _Plan(node, kids)

    def _resolve(self, node: Node, node_id: str, depth: int, unknown: list[str]) -> Node | None:
        if depth >= self.max_depth:
            raise TreeSpecError(
                f"skill {node.name!r} nests subtrees more than {self.max_depth} deep "
                "(does a skill call itself?)",
                node_id,
            )
        if self.resolve_subtree is None:
            unknown.append(node.name)
            return None
        try:
            expanded = self.resolve_subtree(node.name, node.arg_map)
        except UnknownNodeError as error:
            unknown.extend(error.names or [node.name])
            return None
        except LookupError:
            unknown.append(node.name)
            return None
        if expanded is None:
            unknown.append(node.name)
        return expanded

    # --- building -------------------------------------------------------------
    def _build(self, plan: _Plan) -> _Part:
        if plan.reused is not None:
            return plan.reused
        kids = [self._build(c) for c in plan.children]
        if plan.node.type is NodeType.FOR_EACH:
            return self._loop(plan.node, kids[0])
        return _Part(plan.node, self._behaviour(plan.node, [k.behaviour for k in kids]), kids)

    def _loop(self, node: Node, child: _Part) -> _Part:
        """A for_each part: its child is rebuilt, bound to each item, as the item starts."""
        part = _Part(node, py_trees.behaviours.Success("for_each"), [child])

        def start_item(item: str) -> Behaviour:  # the spec as edited by now: part.node
            bound = loops.bind_item(part.node.child, part.node.var, item)
            fresh = self._build(self._checked_plan(bound, "for_each"))
            part.children[0] = fresh
            _set_child(part.behaviour, 0, fresh.behaviour)
            return fresh.behaviour

        stop_on = PtStatus.SUCCESS if node.stop_on is StopOn.SUCCESS else PtStatus.FAILURE
        part.behaviour = ForEach(node.describe(), child.behaviour,
                                 lambda: loops.items(part.node, self.sets), start_item, stop_on)
        return part

    def _behaviour(self, node: Node, kids: list[Behaviour]) -> Behaviour:
        label = node.describe()
        t = node.type
        builtin = self._builtin(node, label, kids)
        if builtin is not None:
            return builtin
        if t in (NodeType.ACTION, NodeType.CONDITION):
            binding = self.registry.get(node.name)
            assert binding is not None  # checked by _plan
            return binding.factory(label, node.arg_map)
        if t is NodeType.SUBTREE:
            return SubtreeCall(label, kids[0])
        if t is NodeType.SEQUENCE:
            return Sequence(label, kids)
        if t is NodeType.FALLBACK:
            return Fallback(label, kids)
        if t is NodeType.PARALLEL:
            return ParallelMofN(label, node.success_threshold, kids)
        return self._decorator(node, label, kids[0])

    def _builtin(self, node: Node, label: str, kids: list[Behaviour]) -> Behaviour | None:
        """The BT.CPP control nodes (see control.py); None for the others."""
        t = node.type
        if t is NodeType.ALWAYS_SUCCESS:
            return Constant(label, PtStatus.SUCCESS)
        if t is NodeType.ALWAYS_FAILURE:
            return Constant(label, PtStatus.FAILURE)
        if t is NodeType.SLEEP:
            return Sleep(label, float(node.seconds or 0.0), self.clock)
        if t is NodeType.REACTIVE_SEQUENCE:
            return Reactive(label, PtStatus.FAILURE, kids)
        if t is NodeType.REACTIVE_FALLBACK:
            return Reactive(label, PtStatus.SUCCESS, kids)
        if t is NodeType.IF_THEN_ELSE:
            return IfThenElse(label, kids)
        if t is NodeType.WHILE_DO_ELSE:
            return WhileDoElse(label, kids)
        if t is NodeType.SWITCH:
            return Switch(label, node.variable, node.cases, kids)
        if t is NodeType.DELAY:
            return Delay(label, kids[0], float(node.seconds or 0.0), self.clock)
        if t is NodeType.KEEP_RUNNING_UNTIL_FAILURE:
            return KeepRunningUntilFailure(label, kids[0])
        if t is NodeType.RUN_ONCE:
            return RunOnce(label, kids[0])
        return None

    def _decorator(self, node: Node, label: str, child: Behaviour) -> Behaviour:
        t = node.type
        if t is NodeType.INVERTER:
            return py_trees.decorators.Inverter(label, child)
        if t is NodeType.REPEAT:
            return Repeat(label, child, num_success=int(node.times or 1))
        if t is NodeType.RETRY:
            return Retry(label, child, num_failures=int(node.attempts or 1))
        if t is NodeType.TIMEOUT:
            return ClockTimeout(label, child, float(node.seconds or 0.0), self.clock)
        if t is NodeType.FORCE_SUCCESS:
            return py_trees.decorators.FailureIsSuccess(label, child)
        raise TreeSpecError(f"the engine cannot run a {t.value}", label)  # pragma: no cover


class RunningTree:
    """One loaded tree: tick it, read snapshots, edit it by spec id while it runs."""

    def __init__(self, engine: Engine, spec: Node, root: _Part) -> None:
        self._engine = engine
        self._spec = spec
        self._root = root
        self.tick_count = 0

    @property
    def spec(self) -> Node:
        """The current spec (edits change it)."""
        return self._spec

    @property
    def status(self) -> Status:
        return _STATUS[self._root.behaviour.status]

    @property
    def done(self) -> bool:
        """True once the root finished with SUCCESS or FAILURE."""
        return self._root.behaviour.status in _FINISHED

    def tick(self) -> Snapshot:
        """Tick the tree once (nothing happens once it is done) and return the snapshot."""
        if not self.done:
            self._root.behaviour.tick_once()
            self.tick_count += 1
        return self.snapshot()

    def snapshot(self) -> Snapshot:
        """Every node's id, status and feedback, parents before children."""
        states: list[NodeState] = []
        stack = [(ROOT_ID, self._root)]
        while stack:
            node_id, part = stack.pop()
            b = part.behaviour
            status = _STATUS[b.status]
            feedback = b.feedback_message if status is not Status.INVALID else ""
            item = b.current_item if isinstance(b, ForEach) and status is Status.RUNNING else ""
            states.append(NodeState(node_id, part.node, status, feedback, item))
            for index in range(len(part.children) - 1, -1, -1):
                stack.append((f"{node_id}.{index}", part.children[index]))
        return Snapshot(self.tick_count, self.status, tuple(states))

    def halt(self) -> None:
        """Stop every running behaviour (cancelling its work) and reset the tree to INVALID."""
        self._root.behaviour.stop(PtStatus.INVALID)

    # --- edits ----------------------------------------------------------------
    def replace(self, node_id: str, new: Node) -> Node:
        """Put `new` in place of the subtree at `node_id`; returns the new spec.

        Parts of the old subtree that reappear unchanged in `new` keep their behaviours
        (and state); everything else of the old subtree that was running is stopped.
        """
        new_spec = edit.replace(self._spec, node_id, new)
        chain = _chain(self._root, node_id)
        new = _bound_in_loops(chain[:-1], new)
        reuse = _Reuse(chain[-1])
        plan = self._engine._checked_plan(new, node_id, reuse)  # nothing changed before this
        parents = [taken.behaviour.parent for taken in reuse.taken]
        for taken in reuse.taken:
            taken.behaviour.parent = None  # py_trees refuses a child that has a parent
        try:
            part = self._engine._build(plan)
        except BaseException:
            for taken, parent in zip(reuse.taken, parents, strict=True):
                taken.behaviour.parent = parent
            raise
        _stop_parts(chain[-1], reuse.kept())
        if len(chain) == 1:
            self._root = part
        else:
            index = _last_index(node_id)
            chain[-2].children[index] = part
            _set_child(chain[-2].behaviour, index, part.behaviour)
        for taken in reuse.taken:
            if taken.behaviour.status == PtStatus.INVALID:
                continue  # not started: its new wrappers start with it
            for wrapper in reversed(_path(part, taken)[:-1]):
                _wake(wrapper.behaviour)
        return self._commit(new_spec, parent_id(node_id), chain[:-1])

    def insert(self, parent: str, index: int, new: Node) -> Node:
        """Insert `new` as child `index` of the composite `parent`; returns the new spec."""
        new_spec = edit.insert(self._spec, parent, index, new)
        chain = _chain(self._root, parent)
        part = self._engine.compile(_bound_in_loops(chain, new), f"{parent}.{index}")
        chain[-1].children.insert(index, part)
        owner = chain[-1].behaviour
        owner.children.insert(index, part.behaviour)
        part.behaviour.parent = owner
        return self._commit(new_spec, parent, chain)

    def remove(self, node_id: str) -> Node:
        """Remove the subtree at `node_id` (see edit.remove); returns the new spec."""
        new_spec = edit.remove(self._spec, node_id)
        gone = edit.removed_id(self._spec, node_id)
        chain = _chain(self._root, gone)
        old = chain[-1].behaviour
        _stop_if_running(old)
        owner = chain[-2].behaviour
        index = _last_index(gone)
        del chain[-2].children[index]
        del owner.children[index]
        old.parent = None
        if getattr(owner, "current_child", None) is old:
            owner.current_child = None  # type: ignore[attr-defined]
        return self._commit(new_spec, parent_id(gone), chain[:-1])

    def _commit(self, new_spec: Node, edited: str | None, ancestors: list[_Part]) -> Node:
        self._spec = new_spec
        _resync(self._root, new_spec)
        if edited is not None:
            for part in reversed(ancestors):
                _reopen_or_settle(part.behaviour)
        _stop_orphans(self._root, parent_running=True)
        return new_spec


def tick_until(
    run: RunningTree,
    until: Callable[[Snapshot], bool] | None = None,
    max_ticks: int = 10_000,
    on_tick: Callable[[Snapshot], None] | None = None,
) -> Snapshot:
    """Tick until `until(snapshot)` holds or the tree is done, at most `max_ticks` ticks.

    `on_tick` runs after every tick (a world test steps its simulation there). Returns
    the last snapshot; the caller checks whether the condition was reached.
    """
    snap = run.snapshot()
    for _ in range(max_ticks):
        if (until(snap) if until is not None else run.done) or run.done:
            return snap
        snap = run.tick()
        if on_tick is not None:
            on_tick(snap)
    return snap


# --- helpers for edits ------------------------------------------------------------


def _chain(root: _Part, node_id: str) -> list[_Part]:
    """The parts from `root` down to `node_id` (a spec id, validated by the caller)."""
    chain = [root]
    for part in node_id.split(".")[1:]:
        chain.append(chain[-1].children[int(part)])
    return chain


def _bound_in_loops(ancestors: list[_Part], new: Node) -> Node:
    """`new` as it runs under `ancestors`: bound to each running loop's current item
    (the spec keeps `{item}`, so the later items get their own binding)."""
    for part in ancestors:
        if isinstance(part.behaviour, ForEach) and part.behaviour.current_item:
            new = loops.bind_item(new, part.node.var, part.behaviour.current_item)
    return new


def _last_index(node_id: str) -> int:
    return int(node_id.rsplit(".", 1)[1])


def _stop_if_running(behaviour: Behaviour) -> None:
    if behaviour.status == PtStatus.RUNNING:
        behaviour.stop(PtStatus.INVALID)


def _set_child(owner: Behaviour, index: int, child: Behaviour) -> None:
    old = owner.children[index]
    if old is not child and old.parent is owner:
        old.parent = None
    owner.children[index] = child
    child.parent = owner
    if isinstance(owner, py_trees.decorators.Decorator):
        owner.decorated = child
    if getattr(owner, "current_child", None) is old:
        owner.current_child = None  # type: ignore[attr-defined]


def _stop_parts(part: _Part, kept: set[int]) -> None:
    """Stop what runs in a discarded subtree, except the parts kept (no cascading stop)."""
    if id(part) in kept:
        return
    for child in part.children:
        _stop_parts(child, kept)
    behaviour = part.behaviour
    if behaviour.status == PtStatus.RUNNING:
        if part.children:
            behaviour.terminate(PtStatus.INVALID)
            behaviour.status = PtStatus.INVALID
        else:
            behaviour.stop(PtStatus.INVALID)


def _path(root: _Part, target: _Part) -> list[_Part]:
    """The parts from `root` down to `target`, both included (empty if not inside)."""
    if root is target:
        return [root]
    for child in root.children:
        below = _path(child, target)
        if below:
            return [root, *below]
    return []


def _wake(behaviour: Behaviour) -> None:
    """A new node around a kept running (or finished) part: start it as if it had run."""
    if behaviour.status == PtStatus.INVALID and _has_work_left(behaviour):
        behaviour.initialise()
        behaviour.status = PtStatus.RUNNING
    if isinstance(behaviour, ResumingComposite) and behaviour.status == PtStatus.RUNNING:
        behaviour.settle()


def _stop_orphans(part: _Part, parent_running: bool) -> None:
    """Stop anything left running under a node that is not running (it would dangle)."""
    behaviour = part.behaviour
    if behaviour.status == PtStatus.RUNNING and not parent_running:
        behaviour.stop(PtStatus.INVALID)
    running = behaviour.status == PtStatus.RUNNING
    for child in part.children:
        _stop_orphans(child, running)


def _resync(part: _Part, node: Node) -> None:
    """Point the parts at the new spec's nodes (their behaviours stay)."""
    part.node = node
    if isinstance(part.behaviour, ParallelMofN):
        part.behaviour.success_threshold = node.success_threshold
    if node.type in (NodeType.SUBTREE, NodeType.FOR_EACH):
        return  # its parts are the inlined skill / the child bound to the current item
    assert len(part.children) == len(node.children)
    for child_part, child_node in zip(part.children, node.children, strict=True):
        _resync(child_part, child_node)


def _has_work_left(behaviour: Behaviour) -> bool:
    """Would this (finished) node do more, given its children's statuses now?"""
    if isinstance(behaviour, ResumingComposite):
        child = behaviour.resume_child()
        blocked = PtStatus.FAILURE if behaviour.passed == PtStatus.SUCCESS else PtStatus.SUCCESS
        return child is not None and child.status != blocked
    if isinstance(behaviour, ParallelMofN):
        return behaviour.verdict() == PtStatus.RUNNING
    return bool(behaviour.children) and behaviour.children[0].status not in _FINISHED


def _reopen_or_settle(behaviour: Behaviour) -> None:
    """After an edit below it: re-open a finished node with work left; settle a running one."""
    if behaviour.status in _FINISHED and _has_work_left(behaviour):
        behaviour.status = PtStatus.RUNNING
        reopen = getattr(behaviour, "reopen", None)
        if callable(reopen):
            reopen()
    if isinstance(behaviour, ResumingComposite) and behaviour.status == PtStatus.RUNNING:
        behaviour.settle()
