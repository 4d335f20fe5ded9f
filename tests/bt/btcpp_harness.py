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


def port_free(xml: str) -> tuple[str, Leaves]:
    """The document with every leaf as a port-free ScriptedLeaf, and the leaves taken."""
    root = ET.fromstring(xml)
    leaves = Leaves(conditions={e.get("ID", "") for e in root.iterfind("TreeNodesModel/Condition")})
    for tree in root.findall("BehaviorTree"):
        for element in tree.iter():
            if element.tag not in BUILTIN_TAGS and element is not tree:
                leaves.take(element)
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


#: Real time between two ticks of a tree with a Delay or Sleep: BT.CPP waits on the
#: wall clock, our engine on a clock that moves 10 ms a tick; the corpus waits a few ms.
TICK_SECONDS = 0.025


def tick_pause(xml: str) -> float:
    """Seconds to wait between two ticks: TICK_SECONDS for a tree that waits, else none."""
    return TICK_SECONDS if ("<Delay" in xml or "<Sleep" in xml) else 0.0


def scripted_tree(xml: str, script: Script) -> tuple[bt.BehaviorTreeFactory, bt.Tree]:
    """The document's main tree in BT.CPP with every leaf played by `script`; the factory
    comes with it, as it holds the leaves' callbacks while the tree runs."""
    text, leaves = port_free(xml)
    factory = bt.BehaviorTreeFactory()
    scripted = ScriptedLeaves(leaves, script)
    factory.register_simple_stateful_action("ScriptedLeaf", scripted.on_start,
                                            scripted.on_running, scripted.on_halted)
    factory.register_simple_condition("ScriptedCondition", scripted.condition)
    return factory, factory.create_tree_from_text(text, bt.Blackboard.create())


def run_in_btcpp(xml: str, script: Script, max_ticks: int = 2000,
                 max_seconds: float = 10.0) -> str:
    """Tick the document's main tree in BT.CPP (one tick each, `tick_exactly_once`) until
    it finishes (or `max_ticks`); its final status."""
    _factory, tree = scripted_tree(xml, script)  # the factory lives as long as the tree
    deadline = time.monotonic() + max_seconds
    status = bt.NodeStatus.RUNNING
    pause = tick_pause(xml)
    for _ in range(max_ticks):
        status = tree.tick_exactly_once()
        if status != bt.NodeStatus.RUNNING or time.monotonic() > deadline:
            break
        time.sleep(pause)
    if status == bt.NodeStatus.RUNNING:
        tree.halt_tree()
    return _NAMES[status]


def tick_statuses(xml: str, script: Script, ticks: int, again: int = 0) -> list[str]:
    """The root's status after each of up to `ticks` single ticks (stops when done);
    then, if `again`, the tree halted and ticked up to `again` more times."""
    _factory, tree = scripted_tree(xml, script)  # the factory lives as long as the tree
    pause, out = tick_pause(xml), []
    for count in (ticks, again):
        if count and out:
            tree.halt_tree()
        for _ in range(count):
            status = tree.tick_exactly_once()
            out.append(_NAMES[status])
            if status != bt.NodeStatus.RUNNING:
                break
            time.sleep(pause)
    return out
