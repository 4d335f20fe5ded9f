"""`diagbt skills list | show | check | rm | import | export | graph`: the skill memory.

Every action takes `--skills DIR` (the learned-skill folder; the parent `diagbt
skills --skills DIR` works too) and `--pack NAME` (shipped packs to load; default
primitives). Errors are DiagbtErrors, which the CLI prints as one line, exit 2.
"""

from __future__ import annotations

import argparse
import json
from collections.abc import Callable
from pathlib import Path

from diagbt_tui.bt.spec import Node
from diagbt_tui.errors import FileFormatError, SkillStoreError, TreeSpecError
from diagbt_tui.memory.skill import Skill
from diagbt_tui.memory.store import SkillInUseError, SkillStore, imported_provenance

HELPS = {
    "list": "list every skill: name, kind, parameters, source",
    "show": "show one skill: its YAML and its tree",
    "check": "check every skill file: each one skipped, with its path and line (exit 1 if any)",
    "rm": "remove a learned skill (asks first if other skills use it)",
    "import": "import skills from a skill YAML file or a BT.CPP XML file",
    "export": "export the learned skills (btcpp for Groot2, yaml, dot, mermaid)",
    "graph": "print the knowledge graph: skills, parameters, who uses whom",
}
EXPORT_FORMATS = ("btcpp", "yaml", "dot", "mermaid")


def help_for(action: str) -> str:
    return HELPS[action]


def add_arguments(action: str, parser: argparse.ArgumentParser) -> None:
    parser.add_argument("--skills", metavar="DIR", default=argparse.SUPPRESS,
                        help="the learned-skill folder (default: DIAGBT_SKILLS, else the "
                        "user data dir)")
    parser.add_argument("--pack", metavar="NAME", action="append", default=None,
                        help="a shipped skill pack to load (repeatable; default: primitives)")
    if action == "list":
        parser.add_argument("--json", action="store_true", help="print JSON")
    elif action == "check":
        parser.add_argument("--json", action="store_true",
                            help="print JSON: the folder, the learned count, each skipped file")
    elif action == "show":
        parser.add_argument("name", help="the skill's name")
        parser.add_argument("--json", action="store_true", help="print the skill as JSON")
    elif action == "rm":
        parser.add_argument("name", help="the learned skill to remove")
        parser.add_argument("-y", "--yes", action="store_true",
                            help="do not ask, even if other skills use it")
    elif action == "import":
        parser.add_argument("file", help="a skill YAML file or a BT.CPP XML file")
        parser.add_argument("--replace", action="store_true",
                            help="replace learned skills of the same name (a new version)")
    elif action == "export":
        parser.add_argument("--format", choices=EXPORT_FORMATS, default="btcpp")
        parser.add_argument("--out", metavar="FILE", help="write here instead of printing")
        parser.add_argument("--world", default="apartment",
                            help="the world btcpp loops list their items for (default: "
                                 "apartment)")
    elif action == "graph":
        parser.add_argument("--format", choices=("text", "dot", "mermaid", "json"),
                            default="text")


def run(args: argparse.Namespace) -> int:
    store = open_store(args, warn=args.action != "check")  # check says them itself
    return _ACTIONS[args.action](store, args)


def open_store(args: argparse.Namespace, warn: bool = True) -> SkillStore:
    """The store the arguments ask for; its corrupt files are reported on stderr."""
    from diagbt_tui.commands import warn_skipped

    folder = getattr(args, "skills", None)
    store = SkillStore(shipped=getattr(args, "pack", None) or None, user_dir=folder)
    if warn:
        warn_skipped(store)
    return store


# --- list / show -------------------------------------------------------------------------


def _source(skill: Skill) -> str:
    prov = skill.provenance
    source = prov.get("source", "shipped")
    if source == "taught":
        when = f" on {prov['date']}" if "date" in prov else ""
        where = f" in {Path(prov['transcript']).name}" if prov.get("transcript") else ""
        return f"taught{when}{where}"
    if source == "imported" and "file" in prov:
        return f"imported from {Path(prov['file']).name}"
    return source


def _params(skill: Skill) -> str:
    return ", ".join(f"{p.name}: {p.type}" for p in skill.params)


def do_list(store: SkillStore, args: argparse.Namespace) -> int:
    skills = store.all()
    if args.json:
        rows = [{"name": s.name, "kind": s.kind, "params": [p.__dict__ for p in s.params],
                 "source": s.provenance.get("source", "shipped"), "version": s.version,
                 "path": str(store.path_of(s.name))} for s in skills]
        print(json.dumps(rows, indent=2))
        return 0
    from rich.console import Console
    from rich.table import Table

    table = Table(title=f"{len(skills)} skills (learned in {store.user_dir})", title_justify="left")
    for column in ("name", "kind", "params", "source", "v"):
        table.add_column(column, overflow="fold")
    for skill in skills:
        table.add_row(skill.name, skill.kind, _params(skill), _source(skill), str(skill.version))
    Console(soft_wrap=True).print(table)
    return 0


def do_show(store: SkillStore, args: argparse.Namespace) -> int:
    from diagbt_tui.memory.skillfile import dump_skill

    skill = store[args.name]
    if args.json:
        print(json.dumps(skill.to_dict(), indent=2))
        return 0
    print(f"# {store.path_of(skill.name)}")
    print(dump_skill(skill), end="")
    if skill.tree is not None:
        print()
        print(_text_tree(skill.tree), end="")
    return 0


def do_check(store: SkillStore, args: argparse.Namespace) -> int:
    """Each skipped file or skill on its own line (path:line: what is wrong), then a count."""
    problems = store.problems
    learned = len(store.learned())
    if args.json:
        skipped = [{"path": p.path, "line": p.line, "message": p.message}
                   for p in problems]
        print(json.dumps({"folder": str(store.user_dir), "learned": learned,
                          "skipped": skipped}, indent=2))
        return 1 if problems else 0
    for problem in problems:
        print(f"skipped {problem}")
    print(f"{learned} learned skill{'s' * (learned != 1)} in {store.user_dir}, "
          f"{len(problems)} skipped")
    return 1 if problems else 0


def _text_tree(tree: Node) -> str:
    try:
        from diagbt_tui.bt.render import render_text
    except ImportError:  # the renderer is optional; the YAML above says it all
        return ""
    return render_text(tree)


# --- rm --------------------------------------------------------------------------------


def do_rm(store: SkillStore, args: argparse.Namespace) -> int:
    try:
        store.remove(args.name, force=args.yes)
    except SkillInUseError as err:
        if not _confirm(f"{err.name} is used by {', '.join(err.users)}. Remove it anyway? [y/N] "):
            print(f"kept {err.name}")
            return 1
        store.remove(args.name, force=True)
    print(f"removed {args.name}")
    return 0


def _confirm(question: str) -> bool:
    print(question, end="", flush=True)
    try:
        answer = input()
    except EOFError:
        print()
        return False
    return answer.strip().lower() in ("y", "yes")


# --- import ----------------------------------------------------------------------------


def do_import(store: SkillStore, args: argparse.Namespace) -> int:
    from diagbt_tui.loading import read_text
    from diagbt_tui.memory.skillfile import NAME_RE, too_long

    path = Path(args.file)
    text = read_text(path)  # a folder, binary or non-UTF-8 file: one line, as for a tree
    if path.suffix.lower() == ".xml":
        skills = skills_from_btcpp(path, text, store)
    else:
        skills = skills_from_yaml(path)
    for skill in skills:
        if not NAME_RE.fullmatch(skill.name):
            raise SkillStoreError(f"{path}: {skill.name!r} cannot be a skill name (letters, "
                                  "digits, _ -); rename the tree")
        if too_long(skill.name):
            raise SkillStoreError(f"{path}: {skill.name[:24]}...: {too_long(skill.name)}; "
                                  "rename the tree")
        if store.is_shipped(skill.name):
            raise SkillStoreError(f"{path}: {skill.name} is a shipped skill; rename the tree")
        if skill.name in store and not args.replace:
            raise SkillStoreError(f"{path}: {skill.name} already exists; use --replace")
    for stored in store.save_all(skills):  # all or nothing; no call of what nobody has
        print(f"imported {stored.name}({_params(stored)}) v{stored.version}")
    return 0


def skills_from_yaml(path: Path) -> list[Skill]:
    """Every skill in a YAML file (one, or a `skills:` list), provenance set to imported."""
    from diagbt_tui.memory.skillfile import read_skill_file

    result = read_skill_file(path)
    if result.problems:
        raise result.problems[0]
    if not result.skills:
        raise FileFormatError(path, "no skill in this file (expected name/kind/tree or skills:)", 1)
    skills = []
    for loaded in result.skills:
        if loaded.skill.tree is None:
            raise FileFormatError(path, f"{loaded.skill.name} has no tree; only skills with "
                                  "a tree can be imported", loaded.line)
        skills.append(_imported(loaded.skill, path))
    return skills


def _imported(skill: Skill, path: Path) -> Skill:
    import dataclasses

    return dataclasses.replace(skill, kind="skill", provenance=imported_provenance(path.name),
                               version=1)


def skills_from_btcpp(path: Path, text: str, store: SkillStore) -> list[Skill]:
    """Each `<BehaviorTree ID=...>` of file `path` (holding `text`) becomes a learned
    skill; its parameters are its SubTree ports in the TreeNodesModel (else its "{x}"s)."""
    from diagbt_tui.bt.btcpp import read_document
    from diagbt_tui.commands.tree_files import leaf_kinds, skills_from_document

    return skills_from_document(read_document(text, str(path), leaf_kinds(store)), path, store)


# --- export ----------------------------------------------------------------------------


def do_export(store: SkillStore, args: argparse.Namespace) -> int:
    learned = store.learned()
    if not learned:
        raise SkillStoreError(f"no learned skills to export in {store.user_dir}")
    if args.format == "btcpp":
        try:
            text = export_btcpp(store, learned, args.world)
        except TreeSpecError as err:
            raise SkillStoreError(f"cannot write as btcpp: {err}") from None
    else:
        text = _WRITERS[args.format](store, learned)
    if args.out:
        from diagbt_tui.bt.files import write_text_atomic

        write_text_atomic(args.out, text)
        print(f"wrote {len(learned)} skills to {args.out}")
    else:
        print(text, end="")
    return 0


def export_btcpp(store: SkillStore, learned: list[Skill], world: str = "apartment") -> str:
    """One Groot2-ready file: a BehaviorTree per learned skill (and per skill they call),
    SubTree ports typed in the model, loops' queues listed for `world`."""
    from diagbt_tui.commands.tree_files import write_self_contained
    from diagbt_tui.world.world import World

    return write_self_contained({s.name: s for s in learned}, learned[0].name, store.get,
                                World.load(world), catalogue=store.all())


def export_yaml(store: SkillStore, learned: list[Skill]) -> str:
    from diagbt_tui.memory.skillfile import dump_skills

    return dump_skills(learned)


def export_dot(store: SkillStore, learned: list[Skill]) -> str:
    """One digraph, one cluster per learned skill's tree."""
    from diagbt_tui.bt.render import dot_body, dot_quote

    out = ["digraph skills {", "  rankdir=TB;", '  node [fontname="Helvetica"];']
    for index, skill in enumerate(learned):
        assert skill.tree is not None
        out.append(f"  subgraph cluster_{index} {{")
        out.append(f"    label={dot_quote(f'{skill.name}({_params(skill)})')};")
        out.extend(dot_body(skill.tree, prefix=f"s{index}_", indent="    "))
        out.append("  }")
    out.append("}")
    return "\n".join(out) + "\n"


def export_mermaid(store: SkillStore, learned: list[Skill]) -> str:
    """One flowchart, one subgraph per learned skill's tree."""
    from diagbt_tui.bt.render import mermaid_body, mermaid_label

    out = ["flowchart TD"]
    for index, skill in enumerate(learned):
        assert skill.tree is not None
        out.append(f"  subgraph skill{index}[{mermaid_label(f'{skill.name}({_params(skill)})')}]")
        out.extend(mermaid_body(skill.tree, prefix=f"s{index}_", indent="    "))
        out.append("  end")
    return "\n".join(out) + "\n"


_WRITERS: dict[str, Callable[[SkillStore, list[Skill]], str]] = {
    "btcpp": export_btcpp, "yaml": export_yaml, "dot": export_dot, "mermaid": export_mermaid,
}


# --- graph -----------------------------------------------------------------------------


def do_graph(store: SkillStore, args: argparse.Namespace) -> int:
    from diagbt_tui.memory.graph import KnowledgeGraph

    graph = KnowledgeGraph.from_store(store)
    if args.format == "json":
        print(json.dumps(graph.to_json(), indent=2))
    else:
        print({"text": graph.to_text, "dot": graph.to_dot, "mermaid": graph.to_mermaid}[
            args.format](), end="")
    return 0


_ACTIONS: dict[str, Callable[[SkillStore, argparse.Namespace], int]] = {
    "list": do_list, "show": do_show, "check": do_check, "rm": do_rm, "import": do_import,
    "export": do_export, "graph": do_graph,
}
