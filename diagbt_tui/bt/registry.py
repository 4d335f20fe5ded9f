"""Binds action and condition names to the py_trees behaviours that carry them out.

The world registers its primitives here; the engine looks every leaf up before it
runs anything, so an unbound name is an error at compile time, not mid-task.
"""

from __future__ import annotations

from collections.abc import Callable, Iterable, Mapping
from dataclasses import dataclass

import py_trees

from diagbt_tui.bt.spec import ArgValue, NodeType
from diagbt_tui.errors import DiagbtError

#: Makes a fresh behaviour for one leaf: (py_trees node name, the leaf's arguments).
BehaviourFactory = Callable[[str, Mapping[str, ArgValue]], py_trees.behaviour.Behaviour]


@dataclass(frozen=True)
class Binding:
    """One registered leaf: its kind and the factory that builds its behaviour."""

    name: str
    kind: NodeType  # ACTION or CONDITION
    factory: BehaviourFactory


class Registry:
    """Name -> Binding, for actions and conditions."""

    def __init__(self) -> None:
        self._bindings: dict[str, Binding] = {}

    def register(self, name: str, kind: NodeType, factory: BehaviourFactory) -> None:
        if kind not in (NodeType.ACTION, NodeType.CONDITION):
            raise DiagbtError(f"only actions and conditions are registered, not {kind.value}")
        self._bindings[name] = Binding(name, kind, factory)

    def action(self, name: str, factory: BehaviourFactory) -> None:
        self.register(name, NodeType.ACTION, factory)

    def condition(self, name: str, factory: BehaviourFactory) -> None:
        self.register(name, NodeType.CONDITION, factory)

    def get(self, name: str) -> Binding | None:
        return self._bindings.get(name)

    def __contains__(self, name: object) -> bool:
        return name in self._bindings

    def names(self) -> list[str]:
        return sorted(self._bindings)

    def update(self, bindings: Iterable[Binding]) -> None:
        for binding in bindings:
            self._bindings[binding.name] = binding
