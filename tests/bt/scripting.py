"""Leaves scripted by their call, the same way in diagbt's engine and in BT.CPP.

A call is a leaf's name and its argument values (`go_to(target=kitchen)`). The script
gives each call a list of runs, each run a string of statuses, one per tick: "RRS" is
RUNNING twice, then SUCCESS. Every start of a call takes its next run (the last one
repeats). A call not in the script succeeds at once. Both sides log ("start", call) when
a leaf starts and ("halt", call) when it is stopped while running.
"""

from __future__ import annotations

from collections.abc import Mapping
from dataclasses import dataclass, field

from py_trees.behaviour import Behaviour
from py_trees.common import Status

from diagbt_tui.bt.btcpp import format_port_value
from diagbt_tui.bt.registry import Registry
from diagbt_tui.bt.spec import ArgValue

Call = str
LETTERS = {"R": Status.RUNNING, "S": Status.SUCCESS, "F": Status.FAILURE}


def call_text(name: str, args: Mapping[str, str]) -> Call:
    """`go_to(target=kitchen)`: a call as both sides log it, arguments sorted."""
    return f"{name}({', '.join(f'{k}={v}' for k, v in sorted(args.items()))})"


@dataclass
class Script:
    """The runs each call plays, and the log both sides write."""

    runs: dict[Call, list[str]] = field(default_factory=dict)
    log: list[tuple[str, Call]] = field(default_factory=list)
    _started: dict[Call, int] = field(default_factory=dict)

    def start(self, call: Call) -> str:
        """Log the start of `call` and return the run it plays now."""
        self.log.append(("start", call))
        runs = self.runs.get(call, ["S"])
        index = self._started.get(call, 0)
        self._started[call] = index + 1
        return runs[min(index, len(runs) - 1)]


class ScriptedCall(Behaviour):
    """A py_trees leaf playing its call's run from `script`."""

    def __init__(self, label: str, call: Call, script: Script) -> None:
        super().__init__(label)
        self.call = call
        self.script = script
        self.run = "S"
        self.ticks = 0

    def initialise(self) -> None:
        self.run = self.script.start(self.call)
        self.ticks = 0

    def update(self) -> Status:
        letter = self.run[min(self.ticks, len(self.run) - 1)]
        self.ticks += 1
        return LETTERS[letter]

    def terminate(self, new_status: Status) -> None:
        if new_status == Status.INVALID and self.status == Status.RUNNING:
            self.script.log.append(("halt", self.call))


class ScriptedCondition(Behaviour):
    """A condition: every tick is a new start of its call (as BT.CPP calls a condition
    on every tick), its status the first letter of that start's run."""

    def __init__(self, label: str, call: Call, script: Script) -> None:
        super().__init__(label)
        self.call = call
        self.script = script

    def update(self) -> Status:
        return LETTERS[self.script.start(self.call)[0]]


def scripted_registry(names: list[str], script: Script,
                      conditions: frozenset[str] = frozenset()) -> Registry:
    """Every name bound to a ScriptedCall on `script` (a ScriptedCondition if in
    `conditions`)."""
    registry = Registry()
    for name in names:
        def build(label: str, args: Mapping[str, ArgValue], name: str = name) -> Behaviour:
            call = call_text(name, {k: format_port_value(v) for k, v in args.items()})
            if name in conditions:
                return ScriptedCondition(label, call, script)
            return ScriptedCall(label, call, script)

        registry.action(name, build)
    return registry
