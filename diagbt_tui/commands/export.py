"""`diagbt export TREE_FILE --format F [--out FILE]`: a tree file in another format.

Reads YAML, JSON or BT.CPP XML (by suffix), writes any of `FORMATS`. Without
`--format` the format follows `--out`'s suffix, else YAML. The output file is
written atomically; any problem is a FileFormatError (one line, exit status 2).
"""

from __future__ import annotations

import argparse
import sys
from pathlib import Path
from typing import Any

from diagbt_tui.bt.files import FORMATS, WRITE_SUFFIXES, dump_tree, load_tree, write_text_atomic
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
                        help="also check that every thing the tree names is in this world "
                             "(a name or a world file)")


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
    from diagbt_tui.bt.files import id_line, read_text
    from diagbt_tui.bt.spec import iter_nodes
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
    from diagbt_tui.commands.run import leaf_kinds
    from diagbt_tui.memory.store import SkillStore

    store = SkillStore()
    tree = load_tree(args.tree_file, known=leaf_kinds(store))
    if args.world:
        _check_things(args.tree_file, tree, store, args.world)
    fmt = output_format(args.format, args.out)
    try:
        text = dump_tree(tree, fmt)
    except TreeSpecError as err:  # e.g. an argument name BT.CPP cannot hold as a port
        raise FileFormatError(args.tree_file, f"cannot write as {fmt}: {err}") from None
    if args.out:
        write_text_atomic(args.out, text)
    else:
        sys.stdout.write(text)
    return 0
