"""A skill: what the robot can do, as the language layer and the engine see it.

Primitives (shipped, bound to world behaviours) and learned skills (a stored tree
with parameters) share this one record. It is plain data: reading and writing files
is `store.py`'s job.

YAML form of one skill (the same in `skills/*.yaml` lists and in one-skill files):

    name: go_to
    kind: action            # action | condition | skill (a learned tree)
    params: [{name: target, type: place}]
    description: drive to a room, a piece of furniture, a known object or the user
    synonyms: [go to, head to, move to, walk over to]
    examples: [go to the kitchen]
    patterns: []            # optional regular expressions over a clause
    preconditions: []       # checks for the disambiguator, e.g. "door_open_on_path(target)"
    means: {needs: {near: target}, sets: {target: open}}   # primitives: what it needs
                            # and changes (the format: memory/semantics.py)
    scope: room             # optional: acts in the robot's current room only (room), or
                            # just where it is (here); a place the step names is gone to first
    tree: ...               # kind: skill only, canonical tree; "{object}" = a parameter
    provenance: {source: shipped}
    version: 1
"""

from __future__ import annotations

import re
from collections.abc import Mapping
from dataclasses import dataclass, field
from typing import Any

from diagbt_tui.bt.spec import Node, NodeType
from diagbt_tui.errors import DiagbtError
from diagbt_tui.memory.semantics import Semantics, parse_semantics

#: The argument types a parameter can have.
ARG_TYPES = frozenset(
    {"room", "place", "furniture", "object", "device", "container", "door", "text", "number",
     "any"}
)
SKILL_KINDS = frozenset({"action", "condition", "skill"})


#: A category a world file gives its things (`categories: [plant]`), usable as a type.
CATEGORY_RE = re.compile(r"[a-z][a-z0-9_]*")


def is_arg_type(text: str, categories: bool = False) -> bool:
    """A type, or a union of types written "door|container" (either one fits). With
    `categories` (a primitive's parameter) a type may also be a category word ("plant":
    what a world file gives `categories: [plant]`); a learned skill's types are ARG_TYPES."""
    return all(part.strip() in ARG_TYPES
               or (categories and CATEGORY_RE.fullmatch(part.strip()) is not None)
               for part in text.split("|"))


def is_category_type(kind: str) -> bool:
    """A type that is a world's category ("device", "plant"), not a kind or a value."""
    return kind not in ARG_TYPES - {"device", "container"} and bool(CATEGORY_RE.fullmatch(kind))


@dataclass(frozen=True)
class Param:
    """One parameter of a skill: its name and the type of thing it takes."""

    name: str
    type: str = "any"


@dataclass(frozen=True)
class Skill:
    """One entry of the skill memory."""

    name: str
    kind: str
    params: tuple[Param, ...] = ()
    description: str = ""
    synonyms: tuple[str, ...] = ()
    examples: tuple[str, ...] = ()
    patterns: tuple[str, ...] = ()
    preconditions: tuple[str, ...] = ()
    tree: Node | None = None
    provenance: Mapping[str, str] = field(default_factory=lambda: {"source": "shipped"})
    version: int = 1
    scope: str = ""  # "room": in the current room only, never "everywhere"; "here": where it is
    means: Semantics = field(default_factory=Semantics)  # what it needs and changes

    def __post_init__(self) -> None:
        if self.kind not in SKILL_KINDS:
            raise DiagbtError(f"skill {self.name!r}: kind must be one of {sorted(SKILL_KINDS)}")
        if self.kind == "skill" and self.tree is None:
            raise DiagbtError(f"skill {self.name!r}: a learned skill needs a tree")
        for p in self.params:
            if not is_arg_type(p.type, categories=self.kind != "skill"):
                raise DiagbtError(f"skill {self.name!r}: unknown parameter type {p.type!r}")

    @property
    def node_type(self) -> NodeType:
        """How a call of this skill appears in a tree."""
        return {
            "action": NodeType.ACTION,
            "condition": NodeType.CONDITION,
            "skill": NodeType.SUBTREE,
        }[self.kind]

    @property
    def param_names(self) -> tuple[str, ...]:
        return tuple(p.name for p in self.params)

    @property
    def is_learned(self) -> bool:
        return self.provenance.get("source", "shipped") != "shipped"

    def texts(self) -> list[str]:
        """Every text that says what this skill is, for embedding-based grounding."""
        return [t for t in (self.description, *self.synonyms, *self.examples) if t]

    def to_dict(self) -> dict[str, Any]:
        """The YAML/JSON form, defaults left out."""
        from diagbt_tui.bt.canonical import to_dict as tree_to_dict

        out: dict[str, Any] = {"name": self.name, "kind": self.kind}
        if self.params:
            out["params"] = [{"name": p.name, "type": p.type} for p in self.params]
        for key in ("description", "scope"):
            if getattr(self, key):
                out[key] = getattr(self, key)
        for key in ("synonyms", "examples", "patterns", "preconditions"):
            if getattr(self, key):
                out[key] = list(getattr(self, key))
        means = self.means.to_dict()
        if means:
            out["means"] = means
        if self.tree is not None:
            out["tree"] = tree_to_dict(self.tree)
        out["provenance"] = dict(self.provenance)
        out["version"] = self.version
        return out

    @classmethod
    def from_dict(cls, data: Mapping[str, Any]) -> Skill:
        """Build from the YAML form; DiagbtError with a clear message if it is wrong."""
        from diagbt_tui.bt.canonical import from_dict as tree_from_dict

        if not isinstance(data, Mapping):
            raise DiagbtError("a skill must be a mapping with at least name and kind")
        name = data.get("name")
        if not isinstance(name, str) or not name:
            raise DiagbtError("a skill needs a name")
        params = data.get("params") or []
        if isinstance(params, Mapping):
            params = [{"name": k, "type": v} for k, v in params.items()]
        try:
            parsed = tuple(
                Param(str(p["name"]), str(p.get("type", "any"))) if isinstance(p, Mapping)
                else Param(str(p))
                for p in params
            )
        except (KeyError, TypeError):
            raise DiagbtError(f"skill {name!r}: params must be a list of {{name, type}}") from None
        tree = data.get("tree")
        return cls(
            name=name,
            kind=str(data.get("kind", "skill" if tree is not None else "action")),
            params=parsed,
            description=str(data.get("description", "")),
            scope=str(data.get("scope") or ""),
            synonyms=_strings(data, "synonyms"),
            examples=_strings(data, "examples"),
            patterns=_strings(data, "patterns"),
            preconditions=_strings(data, "preconditions"),
            means=parse_semantics(data.get("means"), (p.name for p in parsed), name),
            tree=tree_from_dict(tree) if tree is not None else None,
            provenance={str(k): str(v) for k, v in (data.get("provenance") or {}).items()}
            or {"source": "shipped"},
            version=int(data.get("version", 1)),
        )


def _strings(data: Mapping[str, Any], key: str) -> tuple[str, ...]:
    value = data.get(key) or []
    if isinstance(value, str):
        value = [value]
    if not isinstance(value, list):
        raise DiagbtError(f"skill {data.get('name')!r}: {key} must be a list of text")
    return tuple(str(v) for v in value)
