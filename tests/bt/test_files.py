"""Tree files: every problem is one line with the path, the line and what is wrong."""

from __future__ import annotations

import json
import os
import stat
from pathlib import Path

import pytest

from diagbt_tui.bt import spec as s
from diagbt_tui.bt.files import (
    dump_tree,
    load_tree,
    loads_tree,
    node_line,
    read_text,
    write_text_atomic,
)
from diagbt_tui.errors import FileFormatError, TreeSpecError
from tests.files import write_file

#: The tree of issue 2, exactly as the issue writes it (one copy, shared by the tests).
EXAMPLE_TEXT = Path(__file__).with_name("example_tree.yaml").read_text(encoding="utf-8")

EXAMPLE_TREE = s.sequence(
    s.fallback(s.condition("is_open", target="bedroom_door"),
               s.action("open", target="bedroom_door")),
    s.action("go_to", target="bedroom"),
    s.parallel(s.action("look_for", object="phone"), s.action("say", text="searching"),
               success_threshold=1),
    s.repeat(s.subtree("find", object="keys"), 2),
)


def _error(path: Path) -> FileFormatError:
    with pytest.raises(FileFormatError) as caught:
        load_tree(path)
    assert "\n" not in str(caught.value)
    return caught.value


def test_a_yaml_tree_loads_and_writes_back_exactly(tmp_path: Path) -> None:
    tree = load_tree(write_file(tmp_path, "tree.yaml", EXAMPLE_TEXT))
    assert tree == EXAMPLE_TREE
    assert dump_tree(tree, "yaml") == EXAMPLE_TEXT


def test_a_tree_wrapper_and_json_and_xml_load_by_suffix(tmp_path: Path) -> None:
    wrapped = "tree:\n" + "".join(f"  {line}\n" for line in EXAMPLE_TEXT.splitlines())
    assert load_tree(write_file(tmp_path, "a.yml", wrapped)) == EXAMPLE_TREE
    written = write_file(tmp_path, "a.json", dump_tree(EXAMPLE_TREE, "json"))
    assert load_tree(written) == EXAMPLE_TREE
    written = write_file(tmp_path, "a.xml", dump_tree(EXAMPLE_TREE, "btcpp"))
    assert load_tree(written) == EXAMPLE_TREE
    assert json.loads(dump_tree(EXAMPLE_TREE, "json"))["children"][2]["success_threshold"] == 1


def test_a_leaf_with_children_is_reported_at_its_line(tmp_path: Path) -> None:
    text = """\
type: sequence
children:
  - {type: action, name: go_to, args: {target: kitchen}}
  - type: condition
    name: is_open
    children:
      - {type: action, name: open}
"""
    err = _error(write_file(tmp_path, "tree.yaml", text))
    assert str(err) == (f"{tmp_path / 'tree.yaml'}:4: tree.children[1]: "
                        "a condition is a leaf and cannot have children")
    assert err.line == 4


def test_lines_count_inside_a_tree_wrapper_and_a_child_field(tmp_path: Path) -> None:
    text = """\
# a comment
tree:
  type: inverter
  child:
    type: retry
    attempts: 0
    children: [{type: action, name: x}]
"""
    err = _error(write_file(tmp_path, "t.yaml", text))
    assert err.line == 5 and "tree.child: a retry needs a count of at least 1" in str(err)


def test_json_spec_errors_get_a_line_too(tmp_path: Path) -> None:
    text = '{"type": "sequence",\n "children": [\n  {"type": "action", "name": "a"},\n' \
           '  {"type": "blender"}\n ]}\n'
    err = _error(write_file(tmp_path, "t.json", text))
    assert err.line == 4 and "unknown node type 'blender'" in str(err)


@pytest.mark.parametrize(("name", "content", "message", "line"), [
    ("bad.yaml", "type: sequence\nchildren: [\n  {type: action\n", "not valid YAML", 4),
    ("bad.yaml", "type: action\n\tname: x\n", "not valid YAML", 2),
    ("bad.json", '{"type": "action",\n "name": }', "JSON syntax error: Expecting value", 2),
    ("empty.yaml", "", "the file is empty", None),
    ("comments.yaml", "# nothing here\n\n", "the file is empty", None),
    ("empty.json", "  \n", "the file is empty", None),
    ("empty.xml", "", "the file is empty", None),
    ("list.yaml", "- type: action\n", "expected a node (a mapping with a type), got a list", 1),
    ("field.yaml", "type: action\nname: a\nargz: {}\n", "unknown field(s): argz", 1),
    ("arg.yaml", "type: action\nname: a\nargs: {at: [1, 2]}\n", "argument 'at' must be", 1),
    ("binary.yaml", b"type: \x00\x01\x02", "is a binary file", 1),
    ("latin1.yaml", "type: action\nname: caf\xe9\n".encode("latin-1"), "not UTF-8", 2),
])
def test_malformed_files_give_one_line(
    tmp_path: Path, name: str, content: str | bytes, message: str, line: int | None
) -> None:
    err = _error(write_file(tmp_path, name, content))
    assert message in err.message and err.line == line
    assert str(err).startswith(f"{tmp_path / name}:{line}:" if line else f"{tmp_path / name}:")


def test_missing_files_and_folders_are_one_line(tmp_path: Path) -> None:
    assert _error(tmp_path / "nope.yaml").message == "no such file"
    assert _error(tmp_path).message == "is a directory, not a file"


def test_unknown_btcpp_nodes_name_the_file(tmp_path: Path) -> None:
    path = write_file(tmp_path, "t.xml", '<root BTCPP_format="4"><BehaviorTree ID="T">'
                  "<Sequence><wave/><jump/></Sequence></BehaviorTree></root>")
    with pytest.raises(FileFormatError,
                       match=r"t.xml:1: unknown node\(s\): jump \(line 1\), wave \(line 1\)"):
        load_tree(path)


def test_a_btcpp_file_may_use_the_known_primitives_undeclared(tmp_path: Path) -> None:
    path = write_file(tmp_path, "t.xml", '<root BTCPP_format="4"><BehaviorTree ID="T">'
                  '<Sequence><go_to target="kitchen"/><fly/></Sequence></BehaviorTree></root>')
    with pytest.raises(FileFormatError, match=r"unknown node\(s\): fly \(line 1\)$"):
        load_tree(path, known={"go_to": "action"})


def test_node_line_follows_document_paths() -> None:
    assert node_line(EXAMPLE_TEXT, "tree") == 1
    assert node_line(EXAMPLE_TEXT, "tree.children[0].children[1]") == 6
    assert node_line(EXAMPLE_TEXT, "tree.children[3].children[0]") == 15
    assert node_line(EXAMPLE_TEXT, "tree.children[9]") is None


def test_utf8_with_a_byte_order_mark_reads(tmp_path: Path) -> None:
    path = write_file(tmp_path, "bom.yaml", "\ufefftype: action\nname: café\n".encode())
    assert read_text(path).startswith("type") and load_tree(path) == s.action("café")


def test_loads_tree_and_dump_tree_refuse_unknown_formats() -> None:
    assert loads_tree('{"type": "action", "name": "a"}', "json") == s.action("a")
    with pytest.raises(TreeSpecError, match="unknown format 'png'"):
        dump_tree(s.action("a"), "png")


def test_atomic_writes_replace_whole_files_and_leave_no_temporaries(tmp_path: Path) -> None:
    target = tmp_path / "out.yaml"
    write_text_atomic(target, "first\n")
    assert stat.S_IMODE(target.stat().st_mode) == 0o644
    os.chmod(target, 0o600)
    write_text_atomic(target, "second\n")
    assert target.read_text() == "second\n"
    assert stat.S_IMODE(target.stat().st_mode) == 0o600
    assert [p.name for p in tmp_path.iterdir()] == ["out.yaml"]
    with pytest.raises(FileFormatError, match="cannot write"):
        write_text_atomic(target / "under_a_file.yaml", "x")


@pytest.mark.parametrize(("name", "content", "line"), [
    ("dup.yaml", "type: action\nname: a\nargs: {x: 1}\nname: b\n", 4),
    ("dup.json", '{"type": "action",\n "name": "a",\n "args": {"x": 1, "x": 2}}', 3),
])
def test_duplicate_keys_are_refused_not_silently_dropped(
    tmp_path: Path, name: str, content: str, line: int
) -> None:
    err = _error(write_file(tmp_path, name, content))
    assert err.line == line and err.message.endswith("is given twice")


def test_a_btcpp_file_may_lean_on_known_leaves(tmp_path: Path) -> None:
    path = write_file(tmp_path, "t.xml", '<root BTCPP_format="4"><BehaviorTree ID="T">'
                  '<is_on device="tv"/></BehaviorTree></root>')
    assert load_tree(path, known={"is_on": "condition"}) == s.condition("is_on", device="tv")


@pytest.mark.parametrize("name", ["deep.json", "deep.yaml", "deep.xml"])
def test_absurdly_deep_trees_are_one_line_not_a_crash(tmp_path: Path, name: str) -> None:
    depth = 3000
    if name.endswith(".xml"):
        text = '<root BTCPP_format="4"><BehaviorTree ID="T">' + "<Inverter>" * depth + \
               '<Action ID="a"/>' + "</Inverter>" * depth + "</BehaviorTree></root>"
    else:
        text = '{"type": "inverter", "children": [' * depth + '{"type": "action", "name": "a"}' \
               + "]}" * depth
    assert _error(write_file(tmp_path, name, text)).message == \
        "nested too deeply (more than 100 levels)"


def test_a_tree_that_holds_itself_through_an_anchor_is_one_line(tmp_path: Path) -> None:
    text = "type: sequence\nchildren: &c [{type: sequence, children: *c}]\n"  # endless
    assert _error(write_file(tmp_path, "self.yaml", text)).message == \
        "YAML aliases are not allowed (*c)"
