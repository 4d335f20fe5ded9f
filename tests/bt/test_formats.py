"""Every format keeps a tree exactly: spec -> format -> spec is identical (hypothesis),
and the drawings (DOT, Mermaid, text) are well formed for any tree."""

from __future__ import annotations

import re
import xml.etree.ElementTree as ET

import pytest
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from diagbt_tui.bt import spec as s
from diagbt_tui.bt.btcpp import (
    NodeModel,
    format_port_value,
    parse_port_value,
    read_btcpp,
    read_main_tree,
    tree_to_btcpp,
    write_btcpp,
)
from diagbt_tui.bt.canonical import to_dict
from diagbt_tui.bt.files import dump_tree, loads_tree
from diagbt_tui.bt.render import label, render_text, to_dot, to_mermaid
from diagbt_tui.bt.snapshot import Status
from diagbt_tui.errors import FileFormatError, TreeSpecError, UnknownNodeError

# --- strategies ----------------------------------------------------------------------

# Control characters included: XML, YAML and JSON must escape them, drawings flatten them.
_CHARS = st.characters(exclude_categories=("Cs", "Cc"), include_characters="\n\t\r")
_TEXT = st.text(_CHARS, min_size=1, max_size=10)

names = st.one_of(
    st.from_regex(r"[a-z_][a-z0-9_]{0,8}", fullmatch=True),
    st.sampled_from(["Sequence", "Action", "SubTree", "root", "xml_node", "go to", "is-open"]),
    _TEXT.filter(str.strip),
)
arg_names = st.from_regex(r"[a-z][a-z0-9_]{0,6}", fullmatch=True).filter(lambda k: k != "name")
# BT.CPP ports are text: a str that is the exact spelling of a bool or number
# ("true", "42", "0.5") reads back typed, so the str strategy leaves those out.
str_values = st.text(_CHARS, max_size=12).filter(
    lambda v: isinstance(parse_port_value(v), str)
)
arg_values = st.one_of(
    str_values,
    st.integers(-(10**12), 10**12),
    st.floats(allow_nan=False, allow_infinity=False),
    st.booleans(),
)
args = st.dictionaries(arg_names, arg_values, max_size=3)


_MSEC = st.integers(0, 10**6).map(lambda ms: ms / 1000)
# A repair is a reason in words, on one line.
repairs = st.text(st.characters(categories=("L", "N", "Zs", "P")), max_size=20).map(str.strip)
items = st.from_regex(r"[a-z_][a-z0-9_]{0,8}", fullmatch=True)


@st.composite
def leaves(draw: st.DrawFn) -> s.Node:
    kind = draw(st.sampled_from([s.NodeType.ACTION, s.NodeType.CONDITION, s.NodeType.SUBTREE,
                                 s.NodeType.ALWAYS_SUCCESS, s.NodeType.ALWAYS_FAILURE,
                                 s.NodeType.SLEEP]))
    if kind is s.NodeType.SLEEP:
        return s.sleep(draw(_MSEC))
    if kind in s.BUILTIN_LEAVES:
        return s.Node(kind)
    return s.Node(kind, name=draw(names), args=tuple(draw(args).items()))


def _switch(children: st.SearchStrategy[s.Node]) -> st.SearchStrategy[s.Node]:
    return st.integers(2, 6).flatmap(lambda n: st.builds(
        lambda var, cases, kids: s.Node(s.NodeType.SWITCH, variable=var, cases=tuple(cases),
                                        children=tuple(kids)),
        st.one_of(items, st.just("{item}")),
        st.lists(items, min_size=n, max_size=n),
        st.lists(children, min_size=n + 1, max_size=n + 1)))


def _loop(child: st.SearchStrategy[s.Node]) -> st.SearchStrategy[s.Node]:
    return st.builds(
        lambda c, over, var, stop: s.for_each(c, s.literal_set(over), var, stop),
        child, st.lists(items, min_size=1, max_size=4),
        st.from_regex(r"[a-z][a-z0-9_]{0,5}", fullmatch=True),
        st.sampled_from(list(s.StopOn)))


def _composite(children: st.SearchStrategy[s.Node]) -> st.SearchStrategy[s.Node]:
    kids = st.lists(children, min_size=1, max_size=3)
    return st.one_of(
        kids.map(lambda cs: s.sequence(*cs)),
        kids.map(lambda cs: s.fallback(*cs)),
        kids.flatmap(lambda cs: st.integers(1, len(cs)).map(
            lambda m: s.parallel(*cs, success_threshold=m))),
        kids.map(lambda cs: s.reactive_sequence(*cs)),
        kids.map(lambda cs: s.reactive_fallback(*cs)),
        st.lists(children, min_size=2, max_size=3).map(
            lambda cs: s.Node(s.NodeType.IF_THEN_ELSE, children=tuple(cs))),
        st.lists(children, min_size=2, max_size=3).map(
            lambda cs: s.Node(s.NodeType.WHILE_DO_ELSE, children=tuple(cs))),
        _switch(children),
    )


def _decorator(child: st.SearchStrategy[s.Node]) -> st.SearchStrategy[s.Node]:
    counts = st.integers(1, 1000)
    # Timeouts in whole milliseconds: BT.CPP's msec port is an integer.
    seconds = st.integers(1, 10**7).map(lambda ms: ms / 1000)
    return st.one_of(
        child.map(s.inverter),
        child.map(s.force_success),
        st.builds(s.repeat, child, counts),
        st.builds(s.retry, child, counts),
        st.builds(s.timeout, child, seconds),
        st.builds(s.delay, child, _MSEC),
        child.map(s.keep_running_until_failure),
        child.map(s.run_once),
        _loop(child),
    )


def _repaired(nodes: st.SearchStrategy[s.Node]) -> st.SearchStrategy[s.Node]:
    """Some nodes marked as repairs, with a reason."""
    return st.tuples(nodes, repairs).map(lambda nr: nr[0].with_repair(nr[1]))


def trees(depth: int = 4) -> st.SearchStrategy[s.Node]:
    """Random valid trees up to `depth` levels below the root, every node type."""
    if depth == 0:
        return st.one_of(leaves(), _repaired(leaves()))
    below = trees(depth - 1)
    return st.one_of(leaves(), _composite(below), _decorator(below),
                     _repaired(_composite(below)))


def assert_identical(got: s.Node, want: s.Node) -> None:
    """Equal, and with the same value types (1 == 1.0 == True in Python)."""
    assert got == want
    assert repr(to_dict(got)) == repr(to_dict(want))


FAST = settings(max_examples=60, deadline=None, suppress_health_check=[HealthCheck.too_slow])

# --- round trips -------------------------------------------------------------------------


@FAST
@given(trees())
def test_yaml_round_trip_is_identical(tree: s.Node) -> None:
    assert_identical(loads_tree(dump_tree(tree, "yaml"), "yaml"), tree)


@FAST
@given(trees())
def test_json_round_trip_is_identical(tree: s.Node) -> None:
    assert_identical(loads_tree(dump_tree(tree, "json"), "json"), tree)


@FAST
@given(trees())
def test_btcpp_round_trip_is_identical(tree: s.Node) -> None:
    assert_identical(read_main_tree(tree_to_btcpp(tree)), tree)


@FAST
@given(st.dictionaries(st.from_regex(r"[A-Za-z][A-Za-z0-9]{0,6}", fullmatch=True),
                       trees(2), min_size=1, max_size=3))
def test_btcpp_keeps_several_trees(forest: dict[str, s.Node]) -> None:
    main = sorted(forest)[0]
    back = read_btcpp(write_btcpp(forest, main))
    assert list(back) == list(forest)
    for tree_id, tree in forest.items():
        assert_identical(back[tree_id], tree)


@given(arg_values)
def test_port_values_parse_back_to_the_same_typed_value(value: object) -> None:
    back = parse_port_value(format_port_value(value))  # type: ignore[arg-type]
    assert back == value and type(back) is type(value)


def test_str_values_that_spell_numbers_are_the_documented_lossy_case() -> None:
    assert parse_port_value("42") == 42 and parse_port_value("true") is True
    assert parse_port_value("007") == "007" and parse_port_value("1e5") == "1e5"


# --- BT.CPP specifics ---------------------------------------------------------------------


def test_a_parallel_fails_when_more_than_n_minus_m_children_fail() -> None:
    tree = s.parallel(s.action("a"), s.action("b"), s.action("c"), success_threshold=1)
    element = ET.fromstring(tree_to_btcpp(tree)).find("BehaviorTree/Parallel")
    assert element is not None
    assert element.attrib == {"success_count": "1", "failure_count": "3"}


def test_decorators_use_the_btcpp_ports() -> None:
    tree = s.sequence(s.repeat(s.action("a"), 3), s.retry(s.action("b"), 2),
                      s.timeout(s.action("c"), 1.5), s.force_success(s.action("d")),
                      s.inverter(s.condition("e")))
    body = ET.fromstring(tree_to_btcpp(tree)).find("BehaviorTree/Sequence")
    assert body is not None
    assert [(c.tag, c.attrib) for c in body] == [
        ("Repeat", {"num_cycles": "3"}), ("RetryUntilSuccessful", {"num_attempts": "2"}),
        ("Timeout", {"msec": "1500"}), ("ForceSuccess", {}), ("Inverter", {})]


def test_names_that_are_not_xml_tags_use_the_generic_form() -> None:
    tree = s.sequence(s.action("go to", target="kitchen"), s.action("Sequence"),
                      s.condition("twice"), s.action("twice"))
    body = ET.fromstring(tree_to_btcpp(tree)).find("BehaviorTree/Sequence")
    assert body is not None
    assert [(c.tag, c.get("ID")) for c in body] == [
        ("Action", "go to"), ("Action", "Sequence"), ("Condition", "twice"), ("Action", "twice")]


GROOT = """<?xml version="1.0"?>
<root BTCPP_format="4" main_tree_to_execute="Fetch">
  <BehaviorTree ID="Fetch">
    <ReactiveSequence name="top">
      <ReactiveFallback>
        <Condition ID="is_open" target="door"/>
        <open target="door" _description="push it"/>
      </ReactiveFallback>
      <SequenceWithMemory>
        <Action ID="go_to" target="kitchen"/>
        <ForceFailure><beep/></ForceFailure>
      </SequenceWithMemory>
      <Parallel>
        <SubTree ID="Find" object="cup" _autoremap="false"/>
        <beep times="2"/>
      </Parallel>
    </ReactiveSequence>
  </BehaviorTree>
  <BehaviorTree ID="Find"><beep/></BehaviorTree>
  <TreeNodesModel>
    <Action ID="open"><input_port name="target"/></Action>
    <Action ID="beep"><input_port name="times"/></Action>
  </TreeNodesModel>
</root>
"""


def test_groot_style_files_keep_reactive_nodes_and_read_memory_variants() -> None:
    tree = read_main_tree(GROOT)
    assert tree == s.reactive_sequence(
        s.reactive_fallback(s.condition("is_open", target="door"),
                            s.action("open", target="door")),
        s.sequence(s.action("go_to", target="kitchen"), s.inverter(s.force_success(
            s.action("beep")))),
        s.parallel(s.subtree("Find", object="cup"), s.action("beep", times=2)),
    )
    assert set(read_btcpp(GROOT)) == {"Fetch", "Find"}


def test_unknown_tags_are_listed_all_at_once() -> None:
    text = GROOT.replace("<TreeNodesModel>", "<TreeNodesModel><Control ID='beep'/>").replace(
        '<Action ID="beep"><input_port name="times"/></Action>', "")
    text = text.replace("<beep/></BehaviorTree>", "<wave/></BehaviorTree>")
    with pytest.raises(UnknownNodeError, match="beep, wave") as caught:
        read_btcpp(text, "fetch.xml")
    assert caught.value.names == ["beep", "wave"]


def test_known_names_stand_in_for_a_missing_model() -> None:
    text = '<root BTCPP_format="4"><BehaviorTree ID="T"><Sequence>' \
           '<is_on device="tv"/><press button="7"/></Sequence></BehaviorTree></root>'
    with pytest.raises(UnknownNodeError, match="is_on, press"):
        read_main_tree(text)
    tree = read_main_tree(text, known={"is_on": "condition", "press": "action"})
    assert tree == s.sequence(s.condition("is_on", device="tv"), s.action("press", button=7))
    assert read_main_tree(text, known=["is_on", "press"]).children[0].type is s.NodeType.ACTION


@pytest.mark.parametrize(("body", "message"), [
    ('<Parallel success_count="1" failure_count="1"><a/><a/></Parallel>', "failure_count must"),
    ('<Repeat num_cycles="-1"><a/></Repeat>', "endless"),
    ('<Timeout msec="soon"><a/></Timeout>', "whole number"),
    ('<Inverter><a/><a/></Inverter>', "exactly one child"),
    ('<a><a/></a>', "cannot have children"),
    ('<Sequence/>', "at least one child"),
    ('<a _skipIf="x"/>', "scripting"),
])
def test_bad_btcpp_nodes_are_reported_with_their_line(body: str, message: str) -> None:
    text = '<root BTCPP_format="4">\n<BehaviorTree ID="T">\n' + body + \
           '\n</BehaviorTree>\n<TreeNodesModel><Action ID="a"/></TreeNodesModel></root>'
    with pytest.raises(FileFormatError, match=message) as caught:
        read_main_tree(text, "t.xml")
    assert caught.value.line == 3 and str(caught.value).startswith("t.xml:3: <")


def test_xml_syntax_errors_and_entities_are_refused_with_a_line() -> None:
    with pytest.raises(FileFormatError, match=r"t.xml:3: XML syntax error: mismatched tag"):
        read_main_tree("<root>\n<BehaviorTree ID='x'>\n</root>", "t.xml")
    bomb = '<!DOCTYPE r [<!ENTITY a "aaaa">]>\n<root/>'
    with pytest.raises(FileFormatError, match="entity declarations"):
        read_main_tree(bomb, "t.xml")


def test_the_model_lists_extra_catalogue_entries() -> None:
    xml = write_btcpp({"MainTree": s.action("go_to", target="x")}, "MainTree",
                      models=[NodeModel(s.NodeType.CONDITION, "is_open", ("target",))])
    model = ET.fromstring(xml).find("TreeNodesModel")
    assert model is not None
    assert [(e.tag, e.get("ID")) for e in model] == [("Action", "go_to"), ("Condition", "is_open")]


def test_arguments_that_cannot_be_ports_are_refused() -> None:
    with pytest.raises(TreeSpecError, match="cannot be a BT.CPP port"):
        tree_to_btcpp(s.Node(s.NodeType.ACTION, "go_to", args=(("name", "kitchen"),)))


# --- drawings ----------------------------------------------------------------------------

_DOT_STRING = r'"(?:[^"\\\n]|\\.)*"'
_DOT_DECL = re.compile(rf"  (n[0-9_]+) \[label=({_DOT_STRING}), [^\[\]]*\];")
_DOT_EDGE = re.compile(r"  (n[0-9_]+) -> (n[0-9_]+);")


def _dot_unquote(quoted: str) -> str:
    return re.sub(r"\\(.)", lambda m: "\n" if m.group(1) == "n" else m.group(1), quoted[1:-1])


@FAST
@given(trees())
def test_dot_is_well_formed_and_names_every_node(tree: s.Node) -> None:
    lines = to_dot(tree).splitlines()
    assert lines[0] == 'digraph "behavior_tree" {' and lines[-1] == "}"
    decls = [m for m in map(_DOT_DECL.fullmatch, lines) if m]
    edges = [m for m in map(_DOT_EDGE.fullmatch, lines) if m]
    ids = [node_id for node_id, _ in s.iter_nodes(tree)]
    assert [m.group(1) for m in decls] == ["n" + i.replace(".", "_") for i in ids]
    assert [_dot_unquote(m.group(2)) for m in decls] == [label(n) for _, n in s.iter_nodes(tree)]
    assert len(edges) == len(ids) - 1 == len(lines) - 4 - len(ids)
    declared = {m.group(1) for m in decls}
    assert all(a in declared and b in declared for a, b in (e.groups() for e in edges))


_MERMAID_DECL = re.compile(r'  (n[0-9_]+)(\[\[|\(\[|\[|\{)"([^"]*)"(\]\]|\]\)|\]|\})')
_PAIRS = {"[[": "]]", "([": "])", "[": "]", "{": "}"}


def _mermaid_unescape(text: str) -> str:
    entities = {"quot": '"', "35": "#", "lt": "<", "gt": ">", "96": "`"}
    return re.sub(r"#(\w+);", lambda m: entities[m.group(1)], text)


@FAST
@given(trees())
def test_mermaid_is_well_formed_and_labels_cannot_break_out(tree: s.Node) -> None:
    lines = to_mermaid(tree).splitlines()
    assert lines[0] == "flowchart TD"
    nodes = list(s.iter_nodes(tree))
    decls = [_MERMAID_DECL.fullmatch(line) for line in lines[1:len(nodes) + 1]]
    assert all(decls)
    for m, (node_id, node) in zip(decls, nodes, strict=True):
        assert m is not None and m.group(1) == "n" + node_id.replace(".", "_")
        assert _PAIRS[m.group(2)] == m.group(4)
        assert not set(m.group(3)) & set("<>`\n")
        assert _mermaid_unescape(m.group(3)) == label(node).replace("\n", " ").replace("\r", " ")
    edges = lines[len(nodes) + 1:]
    assert len(edges) == len(nodes) - 1 and all(" --> " in e for e in edges)


@FAST
@given(trees())
def test_text_tree_has_one_line_per_node_with_its_status(tree: s.Node) -> None:
    ids = [node_id for node_id, _ in s.iter_nodes(tree)]
    statuses = {node_id: Status.SUCCESS for node_id in ids[::2]}
    lines = render_text(tree, statuses).split("\n")
    assert lines[-1] == "" and len(lines) - 1 == len(ids)
    for line, node_id in zip(lines, ids, strict=False):
        body = line.lstrip("│├└─ ")
        assert len(line) - len(body) == 4 * node_id.count(".")
        assert body.startswith("✔ " if node_id in statuses else "· ")


def test_text_tree_draws_branches_marks_and_feedback() -> None:
    tree = s.sequence(s.fallback(s.condition("is_open", target="door"),
                                 s.action("open", target="door")),
                      s.repeat(s.subtree("find", object="keys"), 2))
    statuses = {"0": Status.RUNNING, "0.0": Status.SUCCESS, "0.0.0": Status.FAILURE,
                "0.0.1": Status.SUCCESS, "0.1": Status.RUNNING}
    assert render_text(tree, statuses, {"0.1.0": "looking in the hall"}) == (
        "▶ → sequence\n"
        "├── ✔ ? fallback\n"
        "│   ├── ✘ is_open(door)?\n"
        "│   └── ✔ open(door)\n"
        "└── ▶ ↻ repeat x2\n"
        "    └── · ⤷ find(keys)  — looking in the hall\n"
    )
    assert render_text(tree).splitlines()[2] == "│   ├── is_open(door)?"


def test_control_characters_never_reach_the_terminal_and_xml_refuses_them() -> None:
    tree = s.action("say\x1b[2J", text="one\ntwo")
    assert render_text(tree) == "say [2J(one two)\n"
    with pytest.raises(TreeSpecError, match="character XML cannot store"):
        tree_to_btcpp(tree)
