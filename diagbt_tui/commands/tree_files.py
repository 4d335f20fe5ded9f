"""A tree file as `diagbt run` and `diagbt export` read it, and the one check of its calls.

A BT.CPP file may hold several `<BehaviorTree>`s: the one `main_tree_to_execute` names
is the tree; the others are skills the file defines, with their parameters from the
TreeNodesModel's SubTree ports (or, undeclared, from the `{name}`s they use). A call is
looked up in the file first, then in the skill memory.

    tree_file = read_tree_file("fetch.xml", store)
    check_calls(tree_file, store)     # what run refuses, export refuses, same message
"""

from __future__ import annotations

import re
from collections.abc import Mapping, Sequence
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

from diagbt_tui.bt.btcpp import Document, main_tree_id, read_document
from diagbt_tui.bt.loops import loop_scopes
from diagbt_tui.bt.spec import ArgValue, Node, NodeType, get_node, iter_nodes
from diagbt_tui.errors import FileFormatError, SkillStoreError
from diagbt_tui.memory.skill import Param, Skill, is_arg_type
from diagbt_tui.memory.store import SkillStore, imported_provenance, substitute_tree

MAIN_TREE = "MainTree"


@dataclass(frozen=True)
class TreeFile:
    """The tree of a file, its ID, and the skills the file defines besides it."""

    path: str
    main_id: str
    tree: Node
    defined: dict[str, Skill] = field(default_factory=dict)

    def skill(self, name: str, store: SkillStore) -> Skill | None:
        """The skill a call of `name` runs: the file's own, else the memory's."""
        return self.defined.get(name) or store.get(name)

    def expand(self, store: SkillStore, name: str, args: Mapping[str, ArgValue]) -> Node:
        """The engine's SubtreeResolver: a call of a file-defined skill or a stored one."""
        skill = self.defined.get(name)
        if skill is None:
            return store.expand(name, args)
        assert skill.tree is not None
        missing = [p for p in skill.param_names if p not in args]
        extra = sorted(set(args) - set(skill.param_names))
        if missing or extra:
            raise SkillStoreError(f"{name} takes {', '.join(skill.param_names) or 'nothing'}; "
                                  f"got {', '.join(sorted(args)) or 'none'}")
        return substitute_tree(skill.tree, args)


def leaf_kinds(store: Any) -> dict[str, str]:
    """The primitives a BT.CPP file may use without declaring them, by kind."""
    return {s.name: s.kind for s in store.all() if s.kind in ("action", "condition")}


def read_tree_file(path: str, store: SkillStore) -> TreeFile:
    """The tree in `path` and, for BT.CPP XML, the other trees as skills."""
    from diagbt_tui.bt.files import load_tree
    from diagbt_tui.loading import read_text

    tree = load_tree(path, known=leaf_kinds(store))  # every error, with its line
    if not path.lower().endswith(".xml"):
        return TreeFile(path, MAIN_TREE, tree)
    doc = read_document(read_text(path), path, leaf_kinds(store))
    main = main_tree_id(doc, path)
    defined = {s.name: s for s in skills_from_document(doc, Path(path), store) if s.name != main}
    return TreeFile(path, main, tree, defined)


def skills_from_document(doc: Document, path: Path, store: SkillStore) -> list[Skill]:
    """Each tree of a BT.CPP document as a learned skill: parameters from its SubTree
    model's ports (typed by their `type`), else its `{name}`s; description from its
    `_description`."""
    skills = []
    for tree_id, tree in doc.trees.items():
        model = doc.model(NodeType.SUBTREE, tree_id)
        if model is not None:
            types = dict(model.types)
            params = tuple(Param(p, types[p] if is_arg_type(types.get(p, "")) else "any")
                           for p in model.ports)
            inferred = [p for p in infer_params(tree, store) if p.name not in model.ports]
            params = (*params, *inferred)
        else:
            params = infer_params(tree, store)
        skills.append(Skill(name=tree_id, kind="skill", params=params, tree=tree,
                            description=doc.descriptions.get(tree_id, ""),
                            provenance=imported_provenance(path.name)))
    return skills


_PLACEHOLDER = re.compile(r"\{([A-Za-z_][A-Za-z0-9_]*)\}")


def infer_params(tree: Node, store: SkillStore) -> tuple[Param, ...]:
    """The "{name}" placeholders of a tree, in order, typed by the ports they fill; a
    for_each's own `{var}` is the loop's, not a parameter."""
    types: dict[str, str] = {}
    scopes = loop_scopes(tree)
    for node_id, node in iter_nodes(tree):
        callee = store.get(node.name) if node.is_leaf else None
        port_types = {p.name: p.type for p in callee.params} if callee else {}
        for key, value in node.args:
            if not isinstance(value, str):
                continue
            for name in _PLACEHOLDER.findall(value):
                if name in scopes[node_id]:
                    continue
                found = port_types.get(key, "any") if _PLACEHOLDER.fullmatch(value) else "text"
                if types.get(name, "any") == "any":
                    types[name] = found
    return tuple(Param(name, kind) for name, kind in types.items())


def check_calls(tree_file: TreeFile, store: SkillStore, placeholders: bool = False) -> None:
    """Refuse, with the file's line, a step no skill provides or one whose arguments do
    not fit the skill it calls (`go_to(destination=kitchen)`): before running it, and
    before exporting it. `placeholders`: a "{param}" nobody fills is fine (an export
    of a skill's own tree: in BT.CPP the caller's blackboard fills it)."""
    from diagbt_tui.bt.files import id_line, name_lines, unknown_nodes_error
    from diagbt_tui.loading import read_text
    from diagbt_tui.memory.calls import call_problems

    path, spec = tree_file.path, tree_file.tree
    inner = [leaf for s in tree_file.defined.values() if s.tree for leaf in s.tree.leaves()]
    unknown = sorted({leaf.name for leaf in (*spec.leaves(), *inner)
                      if tree_file.skill(leaf.name, store) is None})
    if unknown:
        error = unknown_nodes_error(path, unknown)
        skipped = [n for n in unknown if store.skipped(n) is not None]
        why = (f"{skipped[0]} was skipped when the memory was read: {store.skipped(skipped[0])}"
               if skipped else f"no primitive or learned skill in {store.user_dir} has that "
               "name (--skills picks the folder)")
        raise FileFormatError(path, f"{error.message}; {why}", error.line)
    problems = [(spec, p) for p in call_problems(spec, lambda n: tree_file.skill(n, store),
                                                 placeholders)]
    for skill in tree_file.defined.values():
        assert skill.tree is not None
        problems += [(skill.tree, p) for p in call_problems(
            skill.tree, lambda n: tree_file.skill(n, store), placeholders=True)]
    if not problems:
        return
    tree, (node_id, message) = problems[0]
    text = read_text(path)
    name = str(get_node(tree, node_id).name)
    line = (name_lines(text, [name]).get(name) if path.lower().endswith(".xml") or
            tree is not spec else id_line(text, node_id))
    more = f" (and {len(problems) - 1} more)" if len(problems) > 1 else ""
    raise FileFormatError(path, message + more, line)


# --- self-contained BT.CPP ------------------------------------------------------------


def called_skills(roots: Mapping[str, Node], lookup: Any) -> dict[str, Skill]:
    """Every skill with a tree that `roots` call, directly or through each other, in the
    order first called; `lookup(name)` gives a skill or None."""
    found: dict[str, Skill] = {}
    queue = [leaf.name for tree in roots.values() for leaf in tree.leaves()
             if leaf.type is NodeType.SUBTREE]
    while queue:
        name = queue.pop(0)
        skill = lookup(name)
        if name in found or name in roots or skill is None or skill.tree is None:
            continue
        found[name] = skill
        queue += [leaf.name for leaf in skill.tree.leaves() if leaf.type is NodeType.SUBTREE]
    return found


def write_self_contained(roots: Mapping[str, Skill | Node], main: str, lookup: Any,
                         sets: Any, catalogue: Sequence[Skill] = ()) -> str:
    """A BT.CPP file with `roots` and every skill they call, each its own BehaviorTree,
    SubTree ports (with their types) and every leaf's ports in the TreeNodesModel,
    `main_tree_to_execute` set to `main`, loops' queues listed from `sets` (a world).
    `catalogue`: primitives modelled even if no tree uses them."""
    from diagbt_tui.bt.btcpp import write_btcpp

    trees = {k: v.tree if isinstance(v, Skill) else v for k, v in roots.items()}
    skills = {k: v for k, v in roots.items() if isinstance(v, Skill)}
    skills.update(called_skills({k: t for k, t in trees.items() if t is not None}, lookup))
    forest = {k: t for k, t in trees.items() if t is not None}
    forest.update({k: s.tree for k, s in skills.items() if k not in forest and s.tree})
    models = []
    used = {(leaf.type, leaf.name) for tree in forest.values() for leaf in tree.leaves()}
    for kind, name in sorted(used):
        skill = skills.get(name) or lookup(name)
        if skill is not None:
            models.append(_model(kind, skill))
    models += [_model(NodeType.SUBTREE, s) for s in skills.values()]
    models += [_model(_KINDS[s.kind], s) for s in catalogue if s.kind in _KINDS]
    descriptions = {k: s.description for k, s in skills.items() if s.description}
    return write_btcpp(forest, main, models, sets=sets, descriptions=descriptions)


_KINDS = {"action": NodeType.ACTION, "condition": NodeType.CONDITION}


def _model(kind: NodeType, skill: Skill) -> Any:
    from diagbt_tui.bt.btcpp import NodeModel

    return NodeModel(kind, skill.name, skill.param_names,
                     tuple((p.name, p.type) for p in skill.params))
