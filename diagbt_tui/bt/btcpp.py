"""BehaviorTree.CPP v4 XML, the format Groot2 opens: writing and reading.

Mapping (both ways):

    sequence        <Sequence>                  (read also: ReactiveSequence,
    fallback        <Fallback>                   SequenceWithMemory, SequenceStar,
                                                 ReactiveFallback)
    parallel M/N    <Parallel success_count="M" failure_count="N-M+1">
    inverter        <Inverter>
    repeat          <Repeat num_cycles="times">
    retry           <RetryUntilSuccessful num_attempts="attempts">
    timeout         <Timeout msec="seconds * 1000">
    force_success   <ForceSuccess>              (read also: ForceFailure as
                                                 inverter(force_success))
    subtree         <SubTree ID="find" object="keys"/>
    action          <go_to target="kitchen"/>   or <Action ID="go to" .../>
    condition       <is_open target="door"/>    or <Condition ID="..." .../>

`failure_count = N - M + 1` because diagbt's parallel fails when more than N-M
children fail. A `<TreeNodesModel>` lists every action, condition and subtree with
its `input_port`s, so Groot2 (and our reader) know each leaf's kind.

Argument values: BT.CPP ports are text. The writer writes str as-is, bool as
`true`/`false`, int as decimal digits and float as Python's `repr` (`0.5`, `1e+20`).
The reader turns back exactly those spellings into typed values; any other text
stays text. So a str argument that *is* such a spelling (`"true"`, `"42"`, `"0.5"`)
reads back as a bool or number: the one case where a round trip is not exact.
Timeouts are written in whole milliseconds (BT.CPP's `msec` is an integer).

A learned skill's `{param}` argument is also BT.CPP's spelling of a blackboard
port, so `write_btcpp({"MainTree": tree, "find": find_skill.tree}, "MainTree")`
gives Groot2 a file whose SubTree calls pass their arguments the BT.CPP way.
"""

from __future__ import annotations

import math
import re
import xml.etree.ElementTree as ET
from collections.abc import Collection, Iterator, Mapping, Sequence
from dataclasses import dataclass

from diagbt_tui.bt.spec import ArgValue, Node, NodeType, iter_nodes
from diagbt_tui.errors import FileFormatError, TreeSpecError, UnknownNodeError
from diagbt_tui.loading import XmlElement, parse_xml

BTCPP_FORMAT = "4"
MAIN_TREE = "MainTree"

_LEAF_KINDS = {NodeType.ACTION: "Action", NodeType.CONDITION: "Condition",
               NodeType.SUBTREE: "SubTree"}
_KIND_TYPES = {v: k for k, v in _LEAF_KINDS.items()}

_SEQUENCES = frozenset({"Sequence", "ReactiveSequence", "SequenceWithMemory", "SequenceStar"})
_FALLBACKS = frozenset({"Fallback", "ReactiveFallback"})
_DECORATOR_TAGS = {
    "Inverter": NodeType.INVERTER,
    "Repeat": NodeType.REPEAT,
    "RetryUntilSuccessful": NodeType.RETRY,
    "RetryUntilSuccesful": NodeType.RETRY,  # BT.CPP v3 spelling
    "Timeout": NodeType.TIMEOUT,
    "ForceSuccess": NodeType.FORCE_SUCCESS,
    "ForceFailure": NodeType.FORCE_SUCCESS,  # read as inverter(force_success)
}
BUILTINS = frozenset(
    {*_SEQUENCES, *_FALLBACKS, "Parallel", *_DECORATOR_TAGS, "Action", "Condition", "SubTree"}
)
#: Tags a leaf must not be written as (they mean something else in the file).
_RESERVED_TAGS = BUILTINS | {"root", "BehaviorTree", "TreeNodesModel", "include",
                             "input_port", "output_port", "inout_port", "Decorator", "Control"}
#: Attributes that are not ports: the instance name, and BT.CPP's documentation hints.
_IGNORED_ATTRS = frozenset({"name", "_description", "_autoremap", "_uid", "_fullpath"})

_XML_NAME = re.compile(r"^[A-Za-z_][A-Za-z0-9_.\-]*$")
_INT = re.compile(r"^-?(0|[1-9][0-9]*)$")
_BAD_XML_CHARS = re.compile("[\x00-\x08\x0b\x0c\x0e-\x1f\ud800-\udfff\ufffe\uffff]")


@dataclass(frozen=True)
class NodeModel:
    """One `<TreeNodesModel>` entry: an action, condition or subtree and its input ports."""

    kind: NodeType
    id: str
    ports: tuple[str, ...] = ()


# --- values --------------------------------------------------------------------


def format_port_value(value: ArgValue) -> str:
    """An argument value as BT.CPP port text (see the module docstring for the rule)."""
    if isinstance(value, bool):
        return "true" if value else "false"
    if isinstance(value, int):
        return str(value)
    if isinstance(value, float):
        return repr(value)
    return value


def parse_port_value(text: str) -> ArgValue:
    """The typed value `text` stands for: the exact inverse of `format_port_value`."""
    if text in ("true", "false"):
        return text == "true"
    if _INT.match(text):
        return int(text)
    try:
        number = float(text)
    except ValueError:
        return text
    return number if math.isfinite(number) and repr(number) == text else text


# --- writing -------------------------------------------------------------------


def tree_to_btcpp(node: Node, tree_id: str = MAIN_TREE) -> str:
    """One tree as a complete BT.CPP v4 document (subtrees referenced, not defined)."""
    return write_btcpp({tree_id: node}, tree_id)


def write_btcpp(
    trees: Mapping[str, Node], main: str, models: Sequence[NodeModel] | None = None
) -> str:
    """A BT.CPP v4 document with one `<BehaviorTree>` per tree and a TreeNodesModel.

    `models` adds entries (e.g. a whole skill catalogue) to those derived from the
    trees; every leaf the trees use is listed either way, so the file always loads.
    """
    if main not in trees:
        raise TreeSpecError(f"the main tree {main!r} is not among the trees", main)
    all_models = _merge_models(models or (), derive_models(trees.values()))
    tag_kinds = _tag_form_names(all_models)
    root = ET.Element("root", {"BTCPP_format": BTCPP_FORMAT, "main_tree_to_execute": main})
    for tree_id, node in trees.items():
        tree_el = ET.SubElement(root, "BehaviorTree", {"ID": tree_id})
        tree_el.append(_element(node, tag_kinds))
    root.append(_models_element(all_models))
    ET.indent(root, space="  ")
    return ET.tostring(root, encoding="unicode", xml_declaration=False) + "\n"


def derive_models(trees: Collection[Node]) -> list[NodeModel]:
    """A model for every (kind, name) leaf in `trees`, ports = every arg name it is given."""
    ports: dict[tuple[NodeType, str], set[str]] = {}
    for tree in trees:
        for _, node in iter_nodes(tree):
            if node.is_leaf:
                ports.setdefault((node.type, node.name), set()).update(k for k, _ in node.args)
    return [NodeModel(kind, name, tuple(sorted(p))) for (kind, name), p in sorted(ports.items())]


def _merge_models(given: Sequence[NodeModel], derived: list[NodeModel]) -> list[NodeModel]:
    merged: dict[tuple[NodeType, str], set[str]] = {}
    for model in [*given, *derived]:
        merged.setdefault((NodeType(model.kind), model.id), set()).update(model.ports)
    return [NodeModel(kind, name, tuple(sorted(p))) for (kind, name), p in sorted(merged.items())]


def _tag_form_names(models: list[NodeModel]) -> set[str]:
    """Leaf names that can be written as their own tag: valid, not reserved, one kind."""
    kinds: dict[str, set[NodeType]] = {}
    for model in models:
        kinds.setdefault(model.id, set()).add(model.kind)
    return {
        name for name, ks in kinds.items()
        if len(ks) == 1 and NodeType.SUBTREE not in ks
        and _XML_NAME.match(name) and name not in _RESERVED_TAGS
        and not name.lower().startswith("xml")
    }


def _element(node: Node, tag_names: set[str]) -> ET.Element:
    if node.is_leaf:
        return _leaf_element(node, tag_names)
    attrs: dict[str, str] = {}
    t = node.type
    if t is NodeType.SEQUENCE:
        tag = "Sequence"
    elif t is NodeType.FALLBACK:
        tag = "Fallback"
    elif t is NodeType.PARALLEL:
        tag = "Parallel"
        n, m = len(node.children), node.threshold
        attrs = {"success_count": str(m), "failure_count": str(n - m + 1)}
    else:
        tag, attrs = _decorator_tag(node)
    element = ET.Element(tag, attrs)
    element.extend(_element(c, tag_names) for c in node.children)
    return element


def _decorator_tag(node: Node) -> tuple[str, dict[str, str]]:
    t = node.type
    if t is NodeType.INVERTER:
        return "Inverter", {}
    if t is NodeType.REPEAT:
        return "Repeat", {"num_cycles": str(node.times)}
    if t is NodeType.RETRY:
        return "RetryUntilSuccessful", {"num_attempts": str(node.attempts)}
    if t is NodeType.TIMEOUT:
        return "Timeout", {"msec": str(max(1, round((node.seconds or 0) * 1000)))}
    return "ForceSuccess", {}


def _leaf_element(node: Node, tag_names: set[str]) -> ET.Element:
    ports = {key: _checked_port(node, key, value) for key, value in node.args}
    _check_text(node, "name", node.name)
    if node.name in tag_names:
        return ET.Element(node.name, ports)
    return ET.Element(_LEAF_KINDS[node.type], {"ID": node.name, **ports})


def _checked_port(node: Node, key: str, value: ArgValue) -> str:
    if not _XML_NAME.match(key) or key == "ID" or key in _IGNORED_ATTRS or key.startswith("_"):
        raise TreeSpecError(f"argument {key!r} cannot be a BT.CPP port name", node.describe())
    text = format_port_value(value)
    _check_text(node, key, text)
    return text


def _check_text(node: Node, what: str, text: str) -> None:
    if _BAD_XML_CHARS.search(text):
        raise TreeSpecError(f"{what} holds a character XML cannot store", node.name)


def _models_element(models: list[NodeModel]) -> ET.Element:
    element = ET.Element("TreeNodesModel")
    for model in models:
        entry = ET.SubElement(element, _LEAF_KINDS[model.kind], {"ID": model.id})
        for port in model.ports:
            ET.SubElement(entry, "input_port", {"name": port})
    return element


# --- reading -------------------------------------------------------------------


_El = XmlElement  # an XML element with the line it starts on (ElementTree forgets lines)


def _parse_xml(text: str, path: str) -> _El:
    return parse_xml(text, path)  # no entity declarations, bounded depth


def read_btcpp(
    text: str, path: str = "<string>", known: Collection[str] | None = None
) -> dict[str, Node]:
    """Every `<BehaviorTree>` of a BT.CPP v3/v4 document, by ID.

    A leaf tag must be declared in the TreeNodesModel or named in `known` (a mapping
    name -> "action"/"condition" also gives the kind; otherwise it reads as an
    action). Unknown tags raise one UnknownNodeError that lists them all.
    """
    root = _parse_xml(text, path)
    if root.tag != "root":
        raise FileFormatError(path, f"expected a <root> element, got <{root.tag}>", root.line)
    models = _read_models(root, path)
    kinds = _leaf_kinds(models, known)
    trees = [c for c in root.children if c.tag == "BehaviorTree"]
    for other in root.children:
        if other.tag not in ("BehaviorTree", "TreeNodesModel"):
            raise FileFormatError(path, f"<{other.tag}> is not supported here", other.line)
    unknown = sorted({el.tag for tree in trees for el in _walk(tree.children)
                      if el.tag not in BUILTINS and el.tag not in kinds})
    if unknown:
        raise UnknownNodeError(unknown, path)
    reader = _Reader(path, kinds)
    result: dict[str, Node] = {}
    for tree in trees:
        tree_id = tree.attrs.get("ID", MAIN_TREE if len(trees) == 1 else "")
        if not tree_id:
            raise FileFormatError(path, "a <BehaviorTree> needs an ID", tree.line)
        if len(tree.children) != 1:
            raise FileFormatError(path, f"<BehaviorTree ID={tree_id!r}> needs exactly one "
                                  f"root node, it has {len(tree.children)}", tree.line)
        result[tree_id] = reader.node(tree.children[0])
    if not result:
        raise FileFormatError(path, "the file holds no <BehaviorTree>", root.line)
    return result


def read_main_tree(
    text: str, path: str = "<string>", known: Collection[str] | None = None
) -> Node:
    """The tree `main_tree_to_execute` names (or the only tree in the file)."""
    trees = read_btcpp(text, path, known)
    main = _parse_xml(text, path).attrs.get("main_tree_to_execute")
    if main is None:
        if len(trees) == 1:
            return next(iter(trees.values()))
        raise FileFormatError(path, "several trees and no main_tree_to_execute", 1)
    if main not in trees:
        raise FileFormatError(path, f"main_tree_to_execute names {main!r}, which is not "
                              f"among the trees ({', '.join(trees)})", 1)
    return trees[main]


def _walk(elements: list[_El]) -> Iterator[_El]:
    for element in elements:
        yield element
        yield from _walk(element.children)


def _read_models(root: _El, path: str) -> list[NodeModel]:
    models: list[NodeModel] = []
    for block in (c for c in root.children if c.tag == "TreeNodesModel"):
        for entry in block.children:
            if entry.tag not in _KIND_TYPES or "ID" not in entry.attrs:
                continue  # custom Decorator / Control models: their uses count as unknown
            ports = tuple(p.attrs["name"] for p in entry.children
                          if p.tag.endswith("_port") and "name" in p.attrs)
            models.append(NodeModel(_KIND_TYPES[entry.tag], entry.attrs["ID"], ports))
    return models


def _leaf_kinds(models: list[NodeModel], known: Collection[str] | None) -> dict[str, NodeType]:
    kinds: dict[str, NodeType] = {}
    for name in known or ():
        kind = known.get(name, "action") if isinstance(known, Mapping) else "action"
        if kind not in ("action", "condition"):
            raise TreeSpecError(f"a known leaf is an action or a condition, not {kind!r}", name)
        kinds[name] = NodeType(kind)
    for model in models:
        if model.kind is not NodeType.SUBTREE:
            kinds[model.id] = model.kind
    return kinds


class _Reader:
    """Turns parsed elements into Nodes; errors carry the element's line."""

    def __init__(self, path: str, kinds: Mapping[str, NodeType]) -> None:
        self.path = path
        self.kinds = kinds

    def fail(self, element: _El, message: str) -> FileFormatError:
        return FileFormatError(self.path, f"<{element.tag}>: {message}", element.line)

    def node(self, el: _El) -> Node:
        try:
            return self._node(el)
        except TreeSpecError as err:
            raise self.fail(el, err.message) from None

    def _node(self, el: _El) -> Node:
        children = tuple(self.node(c) for c in el.children)
        tag = el.tag
        if tag in _SEQUENCES:
            return Node(NodeType.SEQUENCE, children=children)
        if tag in _FALLBACKS:
            return Node(NodeType.FALLBACK, children=children)
        if tag == "Parallel":
            return self._parallel(el, children)
        if tag in _DECORATOR_TAGS:
            return self._decorator(el, children)
        if children:
            raise self.fail(el, "a leaf cannot have children")
        if tag in ("Action", "Condition", "SubTree"):
            name = el.attrs.get("ID")
            if not name:
                raise self.fail(el, "needs an ID")
            return self._leaf(_KIND_TYPES[tag], name, el, skip="ID")
        return self._leaf(self.kinds[tag], tag, el)

    def _leaf(self, kind: NodeType, name: str, el: _El, skip: str = "") -> Node:
        for key in el.attrs:
            if key.startswith("_") and key not in _IGNORED_ATTRS:
                raise self.fail(el, f"{key} (BT.CPP scripting) is not supported")
        args = tuple((k, parse_port_value(v)) for k, v in el.attrs.items()
                     if k != skip and k not in _IGNORED_ATTRS)
        return Node(kind, name=name, args=args)

    def _count(self, el: _El, *names: str) -> int | None:
        for attr in names:
            if attr in el.attrs:
                raw = el.attrs[attr]
                if not _INT.match(raw):
                    raise self.fail(el, f"{attr} must be a whole number, got {raw!r}")
                return int(raw)
        return None

    def _parallel(self, el: _El, children: tuple[Node, ...]) -> Node:
        n = len(children)
        success = self._count(el, "success_count", "success_threshold")
        m = n if success is None or success < 0 else success
        failure = self._count(el, "failure_count", "failure_threshold")
        if failure is not None and failure != n - m + 1 and not (failure < 0 and m == 1):
            raise self.fail(el, f"failure_count must be N-M+1 = {n - m + 1} (diagbt's parallel "
                            f"fails when more than N-M children fail), got {failure}")
        return Node(NodeType.PARALLEL, children=children, success_threshold=m)

    def _decorator(self, el: _El, children: tuple[Node, ...]) -> Node:
        kind = _DECORATOR_TAGS[el.tag]
        if kind is NodeType.REPEAT:
            return Node(kind, children=children, times=self._positive(el, "num_cycles"))
        if kind is NodeType.RETRY:
            return Node(kind, children=children, attempts=self._positive(el, "num_attempts"))
        if kind is NodeType.TIMEOUT:
            msec = self._positive(el, "msec")
            return Node(kind, children=children, seconds=msec / 1000)
        node = Node(kind, children=children)
        return Node(NodeType.INVERTER, children=(node,)) if el.tag == "ForceFailure" else node

    def _positive(self, el: _El, attr: str) -> int:
        value = self._count(el, attr)
        if value is None:
            raise self.fail(el, f"needs {attr}")
        if value < 1:
            raise self.fail(el, f"{attr} must be at least 1 (endless loops are not supported), "
                            f"got {value}")
        return value
