"""Reading and writing skill YAML files, with the line of every mistake.

A file holds one skill (a mapping with `name`) or a list of them (`skills: [...]`).
Everything a person can get wrong by hand -- YAML syntax, an unknown field, a wrong
type, a bad tree -- becomes a `FileFormatError` with the file's path and the line of
the offending key or node, so `diagbt skills list` can say exactly where to look.
"""

from __future__ import annotations

import re
from collections.abc import Mapping
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import yaml

from diagbt_tui.bt.files import tree_node_line
from diagbt_tui.bt.loops import loop_scopes
from diagbt_tui.bt.spec import iter_nodes
from diagbt_tui.errors import DiagbtError, FileFormatError, TreeSpecError
from diagbt_tui.loading import parse_yaml, read_text
from diagbt_tui.memory.patterns import pattern_problem
from diagbt_tui.memory.skill import ARG_TYPES, SKILL_KINDS, Skill, is_arg_type

#: A skill name: also its file name in the memory folder, so no slashes or spaces.
NAME_RE = re.compile(r"[A-Za-z][A-Za-z0-9_\-]*")  # whole names only: use fullmatch
#: The longest skill name: the file "<name>.yaml" stays far below a file system's 255
#: bytes (a longer name would load, then fail to save with "File name too long").
NAME_MAX = 100
FIELDS = (
    "name", "kind", "params", "description", "synonyms", "examples", "patterns",
    "preconditions", "scope", "means", "tree", "provenance", "version",
)
_TEXT_LISTS = ("synonyms", "examples", "patterns", "preconditions")
_PLACEHOLDER = re.compile(r"\{([A-Za-z_][A-Za-z0-9_]*)\}")


@dataclass(frozen=True)
class LoadedSkill:
    """A skill read from a file, with where it was found (for messages and rewrites)."""

    skill: Skill
    path: Path
    line: int | None


@dataclass(frozen=True)
class FileResult:
    """Every skill a file holds, and every problem found in it (each skipped skill)."""

    skills: tuple[LoadedSkill, ...]
    problems: tuple[FileFormatError, ...]
    is_skill_file: bool = True


def read_skill_file(path: Path, *, single: bool = False) -> FileResult:
    """Read `path`; never raises for bad content (problems are returned).

    `single` (a learned skill's file) accepts exactly one skill per file.
    A document that is neither a skill nor a `skills:` list gives
    `is_skill_file=False` so a pack folder can hold other data beside its skills.
    """
    try:
        text = read_text(path)  # a binary or non-UTF-8 file, a pipe, too large: one line
        data, root = parse_yaml(text, path)
    except FileFormatError as err:
        return FileResult((), (err,))
    return skills_from_document(data, root, path, single=single)


def skills_from_document(
    data: Any, root: yaml.Node | None, path: Path, *, single: bool = False
) -> FileResult:
    """Split a parsed document into skills and problems."""
    if isinstance(data, Mapping) and "skills" in data and "name" not in data:
        if single:
            return _fail(path, root, [], "a learned skill file holds one skill, not a list")
        entries = data["skills"]
        if not isinstance(entries, list):
            return _fail(path, root, ["skills"], "skills must be a list of skills")
        skills: list[LoadedSkill] = []
        problems: list[FileFormatError] = []
        for index, entry in enumerate(entries):
            try:
                skills.append(build_skill(entry, root, path, ["skills", index]))
            except FileFormatError as err:
                problems.append(err)
        return FileResult(tuple(skills), tuple(problems))
    if isinstance(data, Mapping) and "name" in data:
        try:
            return FileResult((build_skill(data, root, path, []),), ())
        except FileFormatError as err:
            return FileResult((), (err,))
    if single:
        empty = "the file is empty; " if data is None else ""
        return _fail(path, root, [], f"{empty}expected a skill: a mapping with name, kind and tree")
    return FileResult((), (), is_skill_file=False)


def _fail(path: Path, root: yaml.Node | None, where: list[str | int], msg: str) -> FileResult:
    return FileResult((), (FileFormatError(path, msg, line_of(root, where)),))


def build_skill(
    data: Any, root: yaml.Node | None, path: Path, where: list[str | int]
) -> LoadedSkill:
    """One validated skill from its mapping; FileFormatError with the offending line."""
    here = line_of(root, where)
    if not isinstance(data, Mapping):
        raise FileFormatError(path, "a skill must be a mapping with name and kind", here)
    name = data.get("name")
    label = f"skill {name!r}: " if isinstance(name, str) else ""
    problem = check_fields(data)
    if problem is not None:
        key, message = problem
        raise FileFormatError(path, label + message, line_of(root, [*where, key], key_line=True))
    try:
        skill = Skill.from_dict(data)
    except TreeSpecError as err:
        node_path = [*where, *split_where(err.where or "tree")]
        line = line_of(root, node_path)
        raise FileFormatError(path, f"{label}bad tree: {err.message}", line) from None
    except DiagbtError as err:
        if ": means:" in str(err):  # the semantics: their own key's line
            here = line_of(root, [*where, "means"], key_line=True) or here
        raise FileFormatError(path, str(err), here) from None
    except RecursionError:  # thousands of levels, or a YAML anchor inside itself
        line = line_of(root, [*where, "tree"])
        raise FileFormatError(path, f"{label}the tree is nested too deeply", line) from None
    unknown = unknown_placeholders(skill)
    if unknown:
        node_id, missing = unknown
        raise FileFormatError(
            path,
            f"{label}the tree uses {{{missing}}} but the skill has no parameter {missing!r}",
            tree_node_line(node_at(root, [*where, "tree"]), node_id),
        )
    return LoadedSkill(skill, path, here)


def too_long(name: str) -> str:
    """What is wrong with `name`'s length, or "" when it is short enough."""
    if len(name) <= NAME_MAX:
        return ""
    return f"the name has {len(name)} characters; at most {NAME_MAX}"


def check_fields(data: Mapping[str, Any]) -> tuple[str, str] | None:
    """(key, message) for the first field a person got wrong, or None."""
    for key in data:
        if key not in FIELDS:
            return str(key), f"unknown field {key!r} (known: {', '.join(FIELDS)})"
    name = data.get("name")
    if not isinstance(name, str) or not NAME_RE.fullmatch(name):
        return "name", f"name must be a word of letters, digits, _ or -, got {name!r}"
    if too_long(name):
        return "name", too_long(name)
    kind = data.get("kind")
    if kind is not None and kind not in SKILL_KINDS:
        return "kind", f"kind must be one of {', '.join(sorted(SKILL_KINDS))}, got {kind!r}"
    if kind == "skill" and data.get("tree") is None:
        return "kind", "a skill of kind 'skill' needs a tree"
    message = _check_params(data.get("params"), categories=kind in ("action", "condition"))
    if message:
        return "params", message
    for key in ("description", "scope"):
        if key in data and not isinstance(data[key], str | None):
            return key, f"{key} must be text"
    for key in _TEXT_LISTS:
        value = data.get(key)
        if value is not None and not isinstance(value, str) and not (
            isinstance(value, list) and all(isinstance(v, str | int | float) for v in value)
        ):
            return key, f"{key} must be a list of text"
    patterns = data.get("patterns") or ()
    for pattern in [patterns] if isinstance(patterns, str) else patterns:
        problem = pattern_problem(str(pattern))
        if problem:  # an invalid or slow pattern is the file's problem, said at load
            return "patterns", problem
    provenance = data.get("provenance")
    if provenance is not None and not isinstance(provenance, Mapping):
        return "provenance", "provenance must be a mapping such as {source: taught, date: ...}"
    version = data.get("version", 1)
    if isinstance(version, bool) or not isinstance(version, int) or version < 1:
        return "version", f"version must be a whole number >= 1, got {version!r}"
    return None


def _check_params(params: Any, categories: bool = False) -> str | None:
    if params is None:
        return None
    if isinstance(params, Mapping):
        params = [{"name": k, "type": v} for k, v in params.items()]
    if not isinstance(params, list):
        return "params must be a list of {name, type}"
    seen: set[str] = set()
    for p in params:
        if isinstance(p, str):
            p = {"name": p}
        if not isinstance(p, Mapping) or not isinstance(p.get("name"), str):
            return "params must be a list of {name, type}"
        if set(p) - {"name", "type"}:
            return f"parameter {p['name']!r}: unknown field(s) {sorted(set(p) - {'name', 'type'})}"
        ptype = p.get("type", "any")
        if not isinstance(ptype, str) or not is_arg_type(ptype, categories):
            also = "a category word or " if categories else ""
            return (f"parameter {p['name']!r}: type must be {also}one of "
                    f"{', '.join(sorted(ARG_TYPES))}"
                    " (or a union such as door|container)")
        if p["name"] in seen:
            return f"parameter {p['name']!r} appears twice"
        seen.add(p["name"])
    return None


def unknown_placeholders(skill: Skill) -> tuple[str, str] | None:
    """(node id, name) of the first "{name}" in the tree that is not a parameter."""
    if skill.tree is None:
        return None
    params = set(skill.param_names)
    scopes = loop_scopes(skill.tree)
    for node_id, node in iter_nodes(skill.tree):
        for _, value in node.args:
            if isinstance(value, str):
                for found in _PLACEHOLDER.findall(value):
                    if found not in params and found not in scopes[node_id]:
                        return node_id, found
    return None


def placeholders_in(value: str) -> list[str]:
    """The parameter names "{like_this}" inside an argument value."""
    return _PLACEHOLDER.findall(value)


def substitute(value: Any, args: Mapping[str, Any]) -> Any:
    """`value` with its "{param}" placeholders replaced; a whole placeholder keeps the type."""
    if not isinstance(value, str):
        return value
    whole = _PLACEHOLDER.fullmatch(value)
    if whole:
        return args.get(whole.group(1), value)  # not a parameter: a loop's {item}
    return _PLACEHOLDER.sub(lambda m: str(args.get(m.group(1), m.group(0))), value)


# --- lines ---------------------------------------------------------------------------

_WHERE_TOKEN = re.compile(r"\[(\d+)\]|([^.\[\]]+)")


def split_where(where: str) -> list[str | int]:
    """`tree.children[1].child` -> ["tree", "children", 1, "child"]."""
    out: list[str | int] = []
    for index, key in _WHERE_TOKEN.findall(where):
        out.append(int(index) if index else key)
    return out


def line_of(root: yaml.Node | None, where: list[str | int], key_line: bool = False) -> int | None:
    """1-based line of the deepest node along `where` (the key itself if `key_line`)."""
    node = node_at(root, where, key_line)
    return node.start_mark.line + 1 if node is not None else None


def node_at(root: yaml.Node | None, where: list[str | int],
            key_line: bool = False) -> yaml.Node | None:
    """The deepest node along `where` (the key itself if `key_line`)."""
    if root is None:
        return None
    node: yaml.Node = root
    for index, step in enumerate(where):
        nxt = _step(node, step, key_line and index == len(where) - 1)
        if nxt is None:
            break
        node = nxt
    return node


def _step(node: yaml.Node, step: str | int, want_key: bool) -> yaml.Node | None:
    if isinstance(node, yaml.MappingNode):
        pairs: list[tuple[yaml.Node, yaml.Node]] = node.value
        for key, value in pairs:
            if isinstance(step, str) and getattr(key, "value", None) == step:
                return key if want_key else value
            if step == "child" and getattr(key, "value", None) == "children":
                return value  # sugar mismatch: close enough
    if isinstance(node, yaml.SequenceNode) and isinstance(step, int) and step < len(node.value):
        item: yaml.Node = node.value[step]
        return item
    if isinstance(node, yaml.MappingNode) and step == "tree":
        return node  # a tree with no `tree:` wrapper
    return None


# --- writing -------------------------------------------------------------------------


class _Flow(dict):  # type: ignore[type-arg]
    """A mapping written on one line: `{type: action, name: go_to, args: {...}}`."""


class _Dumper(getattr(yaml, "CSafeDumper", yaml.SafeDumper)):  # type: ignore[misc]
    pass


_Dumper.add_representer(
    _Flow, lambda d, data: d.represent_mapping("tag:yaml.org,2002:map", data, flow_style=True)
)


def _leaves_inline(tree: Any) -> Any:
    if isinstance(tree, Mapping):
        if "children" not in tree:
            return _Flow(tree)
        return {k: _leaves_inline(v) if k == "children" else v for k, v in tree.items()}
    if isinstance(tree, list):
        return [_leaves_inline(t) for t in tree]
    return tree


def skill_document(skill: Skill) -> dict[str, Any]:
    """The dict written for a skill: its canonical form, leaves of the tree on one line."""
    data = skill.to_dict()
    if "tree" in data:
        data["tree"] = _leaves_inline(data["tree"])
    return data


def _dump(data: Any) -> str:
    return yaml.dump(
        data, Dumper=_Dumper, sort_keys=False, allow_unicode=True,
        default_flow_style=None, width=100,
    )


def dump_skill(skill: Skill) -> str:
    """The YAML text of one learned skill's file (fields in a fixed order)."""
    return _dump(skill_document(skill))


def dump_skills(skills: list[Skill]) -> str:
    """A `skills: [...]` file holding several skills (for export)."""
    return _dump({"skills": [skill_document(s) for s in skills]})
