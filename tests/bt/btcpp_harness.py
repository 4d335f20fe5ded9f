"""Runs a BT.CPP XML document in the real BehaviorTree.CPP (behaviortreepy), its leaves
played from a Script, so the same tree can be compared with diagbt's engine.

The binding registers leaves without ports (`register_simple_stateful_action(name,
on_start, on_running, on_halted)`), and BT.CPP refuses a port its node does not declare.
So before loading, every leaf element (a primitive or a condition; not a SubTree) is
replaced by `<ScriptedLeaf name="leafN"/>` (a stateful action: RUNNING for some ticks)
or, for a condition, `<ScriptedCondition name="leafN"/>` (a condition node, called on
every tick, as BT.CPP conditions are), and the harness keeps, by that name, the
leaf's own name and its ports as the XML wrote them. When BT.CPP starts the node, each
port is read: a literal as written, a `{key}` from the node's blackboard (so a LoopString's
`{item}` and a SubTree's remapped ports are BT.CPP's own values, not ours). SubTree
elements, their ports and the TreeNodesModel's SubTree entries stay as they are: BT.CPP
remaps them itself.

Time: BT.CPP's Delay and Sleep wait on a timer thread of their own, on the wall clock;
our engine runs on a clock that moves 10 ms a tick. The harness's model is that every
timer a tick starts (the corpus waits a few ms) has fired before the next tick, so a
delay takes one RUNNING tick on both sides. It does not pause for a fixed time (a timer
thread can be late by tens of ms on a loaded machine): every Delay and Sleep is watched
by a `TimerProbe` (`<Parallel success_count="1" failure_count="1">` around the node
and a probe that stays RUNNING, so the pair returns the node's status), which tells the
harness which timers the tick started and did not halt; the harness then waits for
BT.CPP's wake-up signal, which Delay and Sleep emit when their timer fires. A Delay sets
its flag before the wake-up, under the lock its tick takes, so one wake-up is the whole
story. What still depends on the wall clock, each with a margin far above what a busy
machine was seen to need (56 ms): two timers started by one tick (a Parallel over two
delays) merge their wake-ups, and a Sleep emits its wake-up before it stops waiting, so
after such a wake-up the harness waits `SETTLE_MS` more; a Delay whose timer fires
before its own first tick has looked (the ticking thread stalled for the whole delay)
ticks its child at once; a Timeout fires if a run outlasts it (the corpus's shortest is
1 s, a run takes milliseconds).
"""

from __future__ import annotations

import re
import time
import xml.etree.ElementTree as ET
from dataclasses import dataclass, field

import behaviortreepy as bt

from tests.bt.scripting import LETTERS, Script, call_text

#: BT.CPP's own nodes that may appear in our exports and the hand-written corpus.
BUILTIN_TAGS = frozenset({
    "Sequence", "SequenceWithMemory", "Fallback", "Parallel", "ReactiveSequence",
    "ReactiveFallback", "IfThenElse", "WhileDoElse", "Inverter", "Repeat",
    "RetryUntilSuccessful", "Timeout", "ForceSuccess", "ForceFailure", "Delay", "Sleep",
    "AlwaysSuccess", "AlwaysFailure", "KeepRunningUntilFailure", "RunOnce", "LoopString",
    "SubTree", *(f"Switch{n}" for n in range(2, 7)),
})
_KEY = re.compile(r"^\{([A-Za-z_][A-Za-z0-9_]*)\}$")
_STATUS = {"R": bt.NodeStatus.RUNNING, "S": bt.NodeStatus.SUCCESS, "F": bt.NodeStatus.FAILURE}
_NAMES = {bt.NodeStatus.SUCCESS: "SUCCESS", bt.NodeStatus.FAILURE: "FAILURE",
          bt.NodeStatus.RUNNING: "RUNNING", bt.NodeStatus.IDLE: "IDLE"}
assert set(_STATUS) == set(LETTERS)


@dataclass
class Leaves:
    """The leaves taken out of the XML: harness name -> (leaf name, ports as written)."""

    table: dict[str, tuple[str, dict[str, str]]] = field(default_factory=dict)
    conditions: set[str] = field(default_factory=set)

    def take(self, element: ET.Element) -> None:
        is_condition = element.tag == "Condition" or element.tag in self.conditions
        if element.tag in ("Action", "Condition"):
            name = element.attrib.pop("ID")
        else:
            name = element.tag
        ports = {k: v for k, v in element.attrib.items() if k not in ("name", "_description")}
        key = f"leaf{len(self.table)}"
        self.table[key] = (name, ports)
        element.tag = "ScriptedCondition" if is_condition else "ScriptedLeaf"
        element.attrib.clear()
        element.set("name", key)


def _watch_timers(tree: ET.Element) -> None:
    """Put every Delay and Sleep of `tree` in a Parallel with a TimerProbe."""
    for parent in list(tree.iter()):
        for index, child in enumerate(list(parent)):
            if child.tag in TIMER_TAGS:
                watch = ET.Element("Parallel", success_count="1", failure_count="1")
                parent.remove(child)
                parent.insert(index, watch)
                watch.append(child)
                ET.SubElement(watch, "TimerProbe", name=child.tag)


def port_free(xml: str) -> tuple[str, Leaves]:
    """The document with every leaf as a port-free ScriptedLeaf and every timer watched
    by a TimerProbe, and the leaves taken."""
    root = ET.fromstring(xml)
    leaves = Leaves(conditions={e.get("ID", "") for e in root.iterfind("TreeNodesModel/Condition")})
    for tree in root.findall("BehaviorTree"):
        for element in tree.iter():
            if element.tag not in BUILTIN_TAGS and element is not tree:
                leaves.take(element)
        _watch_timers(tree)
    model = root.find("TreeNodesModel")
    if model is not None:
        for entry in list(model):
            if entry.tag != "SubTree":
                model.remove(entry)
    return ET.tostring(root, encoding="unicode"), leaves


def _value(node: bt.TreeNode, text: str) -> str:
    found = _KEY.match(text)
    if found is None:
        return text
    try:
        return str(node.config().blackboard.get_string(found.group(1)))
    except RuntimeError:
        return text  # nothing set it: the leaf sees the text, as our engine would


class ScriptedLeaves:
    """The stateful action every leaf is, playing `script` by call."""

    def __init__(self, leaves: Leaves, script: Script) -> None:
        self.leaves = leaves
        self.script = script
        self.runs: dict[int, tuple[str, str, int]] = {}  # uid -> (call, run, ticks played)

    def call(self, node: bt.TreeNode) -> str:
        name, ports = self.leaves.table[node.name()]
        return call_text(name, {k: _value(node, v) for k, v in ports.items()})

    def on_start(self, node: bt.TreeNode) -> bt.NodeStatus:
        call = self.call(node)
        run = self.script.start(call)
        self.runs[node.uid()] = (call, run, 1)
        return _STATUS[run[0]]

    def on_running(self, node: bt.TreeNode) -> bt.NodeStatus:
        call, run, played = self.runs[node.uid()]
        self.runs[node.uid()] = (call, run, played + 1)
        return _STATUS[run[min(played, len(run) - 1)]]

    def condition(self, node: bt.TreeNode) -> bt.NodeStatus:
        run = self.script.start(self.call(node))
        return _STATUS[run[0]]

    def on_halted(self, node: bt.TreeNode) -> None:
        call, _, _ = self.runs[node.uid()]
        self.script.log.append(("halt", call))


#: BT.CPP's nodes that wait on a timer thread (and emit a wake-up when it fires).
TIMER_TAGS = frozenset({"Delay", "Sleep"})
#: How long a started timer may take to fire before the run is given up.
TIMER_LIMIT_MS = 10_000
#: How long the harness waits after a wake-up that may not tell all (see above).
SETTLE_MS = 100


class TimerProbes:
    """The TimerProbe beside every Delay and Sleep (named for it): it starts in the tick
    its node starts its timer (and is halted with it), so `started()` after a tick lists
    the timers that tick started and left running; e.g. ["Delay"] after the first tick
    of `<Delay>`."""

    def __init__(self) -> None:
        self._started: dict[int, str] = {}

    def on_start(self, node: bt.TreeNode) -> bt.NodeStatus:
        self._started[node.uid()] = node.name()
        return bt.NodeStatus.RUNNING

    def on_running(self, node: bt.TreeNode) -> bt.NodeStatus:
        return bt.NodeStatus.RUNNING

    def on_halted(self, node: bt.TreeNode) -> None:
        self._started.pop(node.uid(), None)

    def started(self) -> list[str]:
        """The tags of the timers the tick since the last call started and did not halt."""
        tags = list(self._started.values())
        self._started.clear()
        return tags


@dataclass
class ScriptedTree:
    """A BT.CPP tree whose leaves play a Script, ticked one tick at a time; the factory
    is kept, as it holds the leaves' callbacks while the tree runs."""

    factory: bt.BehaviorTreeFactory
    tree: bt.Tree
    probes: TimerProbes

    def tick(self) -> bt.NodeStatus:
        """One tick (`tick_exactly_once`); if the tree still runs, return only once every
        timer the tick started has fired."""
        self.tree.sleep(0)  # a wake-up left from an earlier tick is no news of this one
        status = self.tree.tick_exactly_once()
        timers = self.probes.started()
        if status == bt.NodeStatus.RUNNING and timers:
            if not self.tree.sleep(TIMER_LIMIT_MS):
                raise RuntimeError(f"BT.CPP's timer did not fire in {TIMER_LIMIT_MS} ms")
            if timers != ["Delay"]:
                time.sleep(SETTLE_MS / 1000)
        return status

    def halt(self) -> None:
        self.tree.halt_tree()
        self.probes.started()


def scripted_tree(xml: str, script: Script) -> ScriptedTree:
    """The document's main tree in BT.CPP with every leaf played by `script`."""
    text, leaves = port_free(xml)
    factory = bt.BehaviorTreeFactory()
    scripted = ScriptedLeaves(leaves, script)
    probes = TimerProbes()
    factory.register_simple_stateful_action("ScriptedLeaf", scripted.on_start,
                                            scripted.on_running, scripted.on_halted)
    factory.register_simple_condition("ScriptedCondition", scripted.condition)
    factory.register_simple_stateful_action("TimerProbe", probes.on_start,
                                            probes.on_running, probes.on_halted)
    tree = factory.create_tree_from_text(text, bt.Blackboard.create())
    return ScriptedTree(factory, tree, probes)


def run_in_btcpp(xml: str, script: Script, max_ticks: int = 2000) -> str:
    """Tick the document's main tree in BT.CPP (one tick each) until it finishes (or
    `max_ticks`); its final status."""
    tree = scripted_tree(xml, script)
    status = bt.NodeStatus.RUNNING
    for _ in range(max_ticks):
        status = tree.tick()
        if status != bt.NodeStatus.RUNNING:
            break
    if status == bt.NodeStatus.RUNNING:
        tree.halt()
    return _NAMES[status]


def tick_statuses(xml: str, script: Script, ticks: int, again: int = 0) -> list[str]:
    """The root's status after each of up to `ticks` single ticks (stops when done);
    then, if `again`, the tree halted and ticked up to `again` more times."""
    tree = scripted_tree(xml, script)
    out: list[str] = []
    for count in (ticks, again):
        if count and out:
            tree.halt()
        for _ in range(count):
            status = tree.tick()
            out.append(_NAMES[status])
            if status != bt.NodeStatus.RUNNING:
                break
    return out
