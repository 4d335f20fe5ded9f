"""What the dialogue uses of the skill memory, as a complete Protocol.

`diagbt_tui.memory.store.SkillStore` is the one implementation; the dialogue reads and
writes skills only through these methods:

    store.get("make_coffee")        # the Skill, or None
    store.is_shipped("go_to")       # True: a primitive, never taught or forgotten
"""

from __future__ import annotations

from collections.abc import Mapping
from pathlib import Path
from typing import Protocol

from diagbt_tui.bt.spec import ArgValue, Node
from diagbt_tui.errors import FileFormatError
from diagbt_tui.memory.skill import Skill


class SkillMemory(Protocol):
    """The skills the session reads, runs, saves and forgets."""

    @property
    def problems(self) -> list[FileFormatError]:
        """Every file that could not be read (said at start-up)."""
        ...

    def all(self) -> list[Skill]: ...

    def names(self) -> list[str]: ...

    def get(self, name: str, default: Skill | None = None) -> Skill | None: ...

    def __contains__(self, name: object) -> bool: ...

    def learned(self) -> list[Skill]: ...

    def is_shipped(self, name: str) -> bool: ...

    def path_of(self, name: str) -> Path | None: ...

    def users_of(self, name: str) -> list[str]: ...

    def expand(self, name: str, args: Mapping[str, ArgValue] | None = None) -> Node: ...

    def save(self, skill: Skill) -> Skill: ...

    def add_synonym(self, name: str, phrase: str) -> Skill: ...

    def remove(self, name: str, force: bool = False) -> None: ...


