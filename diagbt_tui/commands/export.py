"""`diagbt export TREE_FILE --format F [--out FILE] [--world W]`: a tree file in another format.

Reads YAML, JSON or BT.CPP XML (by suffix), writes any of `FORMATS`. Without
`--format` the format follows `--out`'s suffix, else YAML. The output file is
written atomically; any problem is a FileFormatError (one line, exit status 2).

What `diagbt run` refuses (an unknown step, an argument the skill does not take) is
refused here with the same message. A BT.CPP export is self-contained: every learned
skill the tree calls is its own BehaviorTree, its ports in the TreeNodesModel, and a
for_each's queue is listed for `--world`. A format that holds one tree refuses a file
whose other trees the tree calls (they would be lost).
"""

from __future__ import annotations

import argparse
import sys
from pathlib import Path
from typing import Any

from diagbt_tui.bt.files import FORMATS, WRITE_SUFFIXES, dump_tree, write_text_atomic
from diagbt_tui.errors import FileFormatError, TreeSpecError

HELP = "convert a tree file to yaml, json, btcpp (Groot2 XML), dot, mermaid or text"


def add_arguments(parser: argparse.ArgumentParser) -> None:
    parser.add_argument("tree_file", metavar="TREE_FILE",
                        help="a tree in YAML, JSON or BT.CPP XML (.yaml/.yml/.json/.xml)")
    parser.add_argument("--format", "-f", choices=FORMATS, default=None,
                        help="output format (default: from --out's suffix, else yaml)")
    parser.add_argument("--out", "-o", metavar="FILE", default=None,
                        help="write here (atomically) instead of to standard output")
    parser.add_argument("--world", metavar="WORLD", default=None,
                        help="the world (a name or a world file): every thing the tree names "
                             "must be in it, and a BT.CPP export's loops list its items "
                             "(default: no check, loops listed for the apartment)")
    parser.add_argument("--skills", metavar="DIR", default=None,
                        help="the learned-skill folder the tree's subtrees come from")


def output_format(fmt: str | None, out: str | None) -> str:
    """The format asked for, or the one `out`'s suffix suggests, or yaml."""
    if fmt:
        return fmt
    if out:
        return WRITE_SUFFIXES.get(Path(out).suffix.lower(), "yaml")
    return "yaml"


def _check_things(path: str, tree: Any, store: Any, world: str) -> None:
    """FileFormatError, with the node's line, for the first argument naming a thing
    `world` has not: a tree made for the apartment exported for the office."""
    from diagbt_tui.bt.files import id_line
    from diagbt_tui.bt.spec import iter_nodes
    from diagbt_tui.loading import read_text
    from diagbt_tui.world.layout import entities, load_layout

    layout = load_layout(world)
    ids = {e.id for e in entities(layout)}
    for node_id, node in iter_nodes(tree):
        skill = store.get(node.name)
        types = {p.name: p.type for p in skill.params} if skill is not None else {}
        for key, value in node.args:
            if types.get(key, "text") in ("text", "number") or not isinstance(value, str):
                continue
            if value not in ids and not value.startswith("{"):
                raise FileFormatError(path, f"node {node_id} ({node.name}): {key}={value!r} "
                                      f"is nothing of world {layout.name!r}",
                                      id_line(read_text(Path(path)), node_id))


def run(args: argparse.Namespace) -> int:
    from diagbt_tui.commands import warn_skipped
    from diagbt_tui.commands.tree_files import check_calls, read_tree_file
    from diagbt_tui.memory.store import SkillStore

    store = SkillStore(user_dir=args.skills)
    warn_skipped(store)
    tree_file = read_tree_file(args.tree_file, store)
    check_calls(tree_file, store, placeholders=True)
    if args.world:
        _check_things(args.tree_file, tree_file.tree, store, args.world)
    fmt = output_format(args.format, args.out)
    try:
        text = _write(tree_file, store, fmt, args.world or "apartment")
    except TreeSpecError as err:  # e.g. an argument name BT.CPP cannot hold as a port
        raise FileFormatError(args.tree_file, f"cannot write as {fmt}: {err}") from None
    if args.out:
        write_text_atomic(args.out, text)
    else:
        sys.stdout.write(text)
    return 0


def _write(tree_file: Any, store: Any, fmt: str, world_name: str) -> str:
    from diagbt_tui.commands.tree_files import called_skills, write_self_contained
    from diagbt_tui.world.world import World

    def lookup(name: str) -> Any:
        return tree_file.skill(name, store)

    if fmt == "btcpp":
        world = World.load(world_name)
        return write_self_contained({tree_file.main_id: tree_file.tree}, tree_file.main_id,
                                    lookup, world)
    lost = [n for n in called_skills({tree_file.main_id: tree_file.tree}, lookup)
            if n in tree_file.defined and not _same(tree_file.defined[n], store.get(n))]
    if lost:
        raise TreeSpecError(f"the tree calls {', '.join(lost)}, defined in this file, which "
                            f"{fmt} cannot hold beside the tree (export to btcpp, or "
                            "`diagbt skills import` the file first)")
    return dump_tree(tree_file.tree, fmt)


def _same(defined: Any, stored: Any) -> bool:
    """A file's skill that the memory holds as it is (the same steps and parameters)."""
    return stored is not None and (stored.tree, stored.param_names) == (
        defined.tree, defined.param_names)
