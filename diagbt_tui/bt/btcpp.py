"""BehaviorTree.CPP v4 XML, the format Groot2 opens: writing and reading.

Mapping (both ways):

    sequence        <Sequence>                  (read also: SequenceWithMemory,
    fallback        <Fallback>                   SequenceStar)
    reactive_sequence / reactive_fallback   <ReactiveSequence> / <ReactiveFallback>
    if_then_else / while_do_else            <IfThenElse> / <WhileDoElse>
    switch (N cases)  <SwitchN variable=".." case_1=".." ...>
    delay           <Delay delay_msec="seconds * 1000">
    sleep           <Sleep msec="seconds * 1000"/>
    always_success / always_failure         <AlwaysSuccess/> / <AlwaysFailure/>
    keep_running_until_failure              <KeepRunningUntilFailure>
    run_once        <RunOnce then_skip="false">  (the first result, kept; no SKIPPED)
    for_each        <LoopString queue="a;b;c" value="{item}">; stop_on success is
                    <Inverter><LoopString ..><Inverter>child</Inverter></LoopString></Inverter>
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

A for_each over a named set (`rooms`) writes the set's members for the world given
as `sets` as its queue, and keeps the set's name in `_description` ("over: rooms");
a repair keeps its reason there too ("repair: to reach the cup"), one per line. BT.CPP
accepts `_description` on every node and ignores it; our reader reads those lines back.
Scripting (`Precondition`, `Script`, `_skipIf`, ...) and blackboard writes
(`SetBlackboard`) are refused with the file, line and reason.

A learned skill's `{param}` argument is also BT.CPP's spelling of a blackboard
port, so `write_btcpp({"MainTree": tree, "find": find_skill.tree}, "MainTree")`
gives Groot2 a file whose SubTree calls pass their arguments the BT.CPP way.
"""

from __future__ import annotations

import dataclasses
import math
import re
import xml.etree.ElementTree as ET
from collections.abc import Collection, Iterator, Mapping, Sequence
from dataclasses import dataclass

from diagbt_tui.bt import loops
from diagbt_tui.bt.loops import SetResolver
from diagbt_tui.bt.spec import (
    SWITCH_CASES,
    ArgValue,
    Node,
    NodeType,
    StopOn,
    iter_nodes,
    literal_set,
    placeholder,
)
from diagbt_tui.errors import FileFormatError, TreeSpecError, UnknownNodeError
from diagbt_tui.loading import XmlElement, parse_xml

BTCPP_FORMAT = "4"
MAIN_TREE = "MainTree"

_LEAF_KINDS = {NodeType.ACTION: "Action", NodeType.CONDITION: "Condition",
               NodeType.SUBTREE: "SubTree"}
_KIND_TYPES = {v: k for k, v in _LEAF_KINDS.items()}

_SEQUENCES = frozenset({"Sequence", "SequenceWithMemory", "SequenceStar"})
_FALLBACKS = frozenset({"Fallback"})
#: Tags that map one to one to a node type with no fields.
_PLAIN_TAGS = {
    "ReactiveSequence": NodeType.REACTIVE_SEQUENCE,
    "ReactiveFallback": NodeType.REACTIVE_FALLBACK,
    "IfThenElse": NodeType.IF_THEN_ELSE,
    "WhileDoElse": NodeType.WHILE_DO_ELSE,
    "AlwaysSuccess": NodeType.ALWAYS_SUCCESS,
    "AlwaysFailure": NodeType.ALWAYS_FAILURE,
    "KeepRunningUntilFailure": NodeType.KEEP_RUNNING_UNTIL_FAILURE,
}
_TAG_OF = {t: tag for tag, t in _PLAIN_TAGS.items()}
_SWITCHES = frozenset(f"Switch{n}" for n in SWITCH_CASES)
#: Standard BT.CPP nodes we refuse, and why.
_REFUSED = {
    "Precondition": "Precondition's `if` is a script (BT.CPP scripting is not supported; "
                    "use IfThenElse with a condition node)",
    "Script": "BT.CPP scripting is not supported",
    "ScriptCondition": "BT.CPP scripting is not supported",
    "SetBlackboard": "blackboard writes are not supported (give the value literally)",
    "UnsetBlackboard": "blackboard writes are not supported (give the value literally)",
    "LoopInt": "only LoopString loops are supported (items are names)",
    "LoopDouble": "only LoopString loops are supported (items are names)",
    "LoopBool": "only LoopString loops are supported (items are names)",
}
_DECORATOR_TAGS = {
    "Inverter": NodeType.INVERTER,
    "Repeat": NodeType.REPEAT,
    "RetryUntilSuccessful": NodeType.RETRY,
    "RetryUntilSuccesful": NodeType.RETRY,  # BT.CPP v3 spelling
    "Timeout": NodeType.TIMEOUT,
    "ForceSuccess": NodeType.FORCE_SUCCESS,
    "ForceFailure": NodeType.FORCE_SUCCESS,  # read as inverter(force_success)
}
BUILTINS = frozenset({
    *_SEQUENCES, *_FALLBACKS, "Parallel", *_DECORATOR_TAGS, *_PLAIN_TAGS, *_SWITCHES,
    *_REFUSED, "Delay", "Sleep", "RunOnce", "LoopString", "Action", "Condition", "SubTree",
})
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
    """One `<TreeNodesModel>` entry: an action, condition or subtree and its input ports.

    `types` gives a port's type (`place`, `object`, ...), written as the port's `type`.
    """

    kind: NodeType
    id: str
    ports: tuple[str, ...] = ()
    types: tuple[tuple[str, str], ...] = ()


@dataclass(frozen=True)
class Document:
    """A whole BT.CPP file as read: every tree by ID, the main tree's ID (None if the
    file does not say), the models, and each tree's `_description`."""

    trees: dict[str, Node]
    main: str | None
    models: tuple[NodeModel, ...]
    descriptions: dict[str, str]

    def model(self, kind: NodeType, node_id: str) -> NodeModel | None:
        return next((m for m in self.models if m.kind is kind and m.id == node_id), None)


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
    trees: Mapping[str, Node],
    main: str,
    models: Sequence[NodeModel] | None = None,
    sets: SetResolver | None = None,
    descriptions: Mapping[str, str] | None = None,
) -> str:
    """A BT.CPP v4 document with one `<BehaviorTree>` per tree and a TreeNodesModel.

    `models` adds entries (e.g. a whole skill catalogue) to those derived from the
    trees; every leaf the trees use is listed either way, so the file always loads.
    `sets` lists the named sets of for_each loops (the world the export is for);
    `descriptions` gives trees a `_description` (a skill's description).
    """
    if main not in trees:
        raise TreeSpecError(f"the main tree {main!r} is not among the trees", main)
    all_models = _merge_models(models or (), derive_models(trees.values()))
    writer = _Writer(_tag_form_names(all_models), sets)
    root = ET.Element("root", {"BTCPP_format": BTCPP_FORMAT, "main_tree_to_execute": main})
    for tree_id, node in trees.items():
        attrs = {"ID": tree_id}
        if (descriptions or {}).get(tree_id):
            attrs["_description"] = (descriptions or {})[tree_id]
        tree_el = ET.SubElement(root, "BehaviorTree", attrs)
        tree_el.append(writer.element(node))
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
    """Given models first, keeping their port order; ports only derived are added after."""
    merged: dict[tuple[NodeType, str], list[str]] = {}
    types: dict[tuple[NodeType, str], dict[str, str]] = {}
    for model in [*given, *derived]:
        key = (NodeType(model.kind), model.id)
        ports = merged.setdefault(key, [])
        ports.extend(p for p in model.ports if p not in ports)
        types.setdefault(key, {}).update(dict(model.types))
    return [NodeModel(kind, name, tuple(merged[(kind, name)]),
                      tuple(types[(kind, name)].items()))
            for kind, name in sorted(merged)]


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


class _Writer:
    """Turns Nodes into elements; `tag_names` are the leaves written as their own tag."""

    def __init__(self, tag_names: set[str], sets: SetResolver | None) -> None:
        self.tag_names = tag_names
        self.sets = sets

    def element(self, node: Node) -> ET.Element:
        element = self._bare(node)
        description = _description(node)
        if description:
            element.set("_description", description)
        return element

    def _bare(self, node: Node) -> ET.Element:
        if node.is_leaf:
            return _leaf_element(node, self.tag_names)
        if node.type is NodeType.FOR_EACH:
            return self._loop(node)
        tag, attrs = _tag(node)
        element = ET.Element(tag, attrs)
        element.extend(self.element(c) for c in node.children)
        return element

    def _loop(self, node: Node) -> ET.Element:
        try:
            members = loops.items(node, self.sets)
        except LookupError as err:
            raise TreeSpecError(f"cannot write the queue of a for_each over {node.over}: "
                                f"{err.args[0] if err.args else err}", node.describe()) from None
        for item in members:
            if ";" in item or _BAD_XML_CHARS.search(item):
                raise TreeSpecError(f"{item!r} cannot be an item of a LoopString queue",
                                    node.describe())
        if not members:
            raise TreeSpecError(f"the for_each over {node.over} has no items to write",
                                node.describe())
        body = self.element(node.child)
        loop = ET.Element("LoopString", {"queue": ";".join(members),
                                         "value": placeholder(node.var)})
        if node.stop_on is StopOn.SUCCESS:
            inner = ET.SubElement(loop, "Inverter")
            inner.append(body)
            outer = ET.Element("Inverter")
            outer.append(loop)
            return outer
        loop.append(body)
        return loop


def _description(node: Node) -> str:
    """The `_description` lines that keep what BT.CPP has no port for."""
    lines = []
    if node.type is NodeType.FOR_EACH and node.members is None:
        lines.append(f"over: {node.over}")
    if node.repair:
        lines.append(f"repair: {node.repair}")
    text = "\n".join(lines)
    if _BAD_XML_CHARS.search(text):
        raise TreeSpecError("a repair holds a character XML cannot store", node.describe())
    return text


def _ms(seconds: float | None) -> str:
    return str(round((seconds or 0) * 1000))


def _tag(node: Node) -> tuple[str, dict[str, str]]:
    """The element tag and attributes of a composite, decorator or built-in leaf."""
    t = node.type
    if t in _TAG_OF:
        return _TAG_OF[t], {}
    if t is NodeType.SEQUENCE:
        return "Sequence", {}
    if t is NodeType.FALLBACK:
        return "Fallback", {}
    if t is NodeType.PARALLEL:
        n, m = len(node.children), node.threshold
        return "Parallel", {"success_count": str(m), "failure_count": str(n - m + 1)}
    if t is NodeType.SWITCH:
        for text in (node.variable, *node.cases):
            _check_text(node, "a switch value", text)
        cases = {f"case_{i + 1}": c for i, c in enumerate(node.cases)}
        return f"Switch{len(node.cases)}", {"variable": node.variable, **cases}
    if t is NodeType.DELAY:
        return "Delay", {"delay_msec": _ms(node.seconds)}
    if t is NodeType.SLEEP:
        return "Sleep", {"msec": _ms(node.seconds)}
    if t is NodeType.RUN_ONCE:
        return "RunOnce", {"then_skip": "false"}
    return _decorator_tag(node)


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
    if t is NodeType.FORCE_SUCCESS:
        return "ForceSuccess", {}
    raise TreeSpecError(f"a {t.value} has no BT.CPP element", t.value)  # pragma: no cover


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
        types = dict(model.types)
        for port in model.ports:
            attrs = {"name": port}
            if types.get(port):
                attrs["type"] = types[port]
            ET.SubElement(entry, "input_port", attrs)
    return element


# --- reading -------------------------------------------------------------------


_El = XmlElement  # an XML element with the line it starts on (ElementTree forgets lines)


def _parse_xml(text: str, path: str) -> _El:
    return parse_xml(text, path)  # no entity declarations, bounded depth


def read_btcpp(
    text: str, path: str = "<string>", known: Collection[str] | None = None
) -> dict[str, Node]:
    """Every `<BehaviorTree>` of a BT.CPP v3/v4 document, by ID (see `read_document`)."""
    return read_document(text, path, known).trees


def read_document(
    text: str, path: str = "<string>", known: Collection[str] | None = None
) -> Document:
    """A BT.CPP v3/v4 document: all its trees, its main tree, its models.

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
    descriptions: dict[str, str] = {}
    for tree in trees:
        tree_id = tree.attrs.get("ID", MAIN_TREE if len(trees) == 1 else "")
        if not tree_id:
            raise FileFormatError(path, "a <BehaviorTree> needs an ID", tree.line)
        if tree_id in result:
            raise FileFormatError(path, f"two trees have the ID {tree_id!r}", tree.line)
        if len(tree.children) != 1:
            raise FileFormatError(path, f"<BehaviorTree ID={tree_id!r}> needs exactly one "
                                  f"root node, it has {len(tree.children)}", tree.line)
        result[tree_id] = reader.node(tree.children[0])
        if tree.attrs.get("_description"):
            descriptions[tree_id] = tree.attrs["_description"]
    if not result:
        raise FileFormatError(path, "the file holds no <BehaviorTree>", root.line)
    main = root.attrs.get("main_tree_to_execute")
    return Document(result, main, tuple(models), descriptions)


def read_main_tree(
    text: str, path: str = "<string>", known: Collection[str] | None = None
) -> Node:
    """The tree `main_tree_to_execute` names (or the only tree in the file)."""
    doc = read_document(text, path, known)
    return doc.trees[main_tree_id(doc, path)]


def main_tree_id(doc: Document, path: str = "<string>") -> str:
    """The ID of the tree to run: `main_tree_to_execute`, or the only tree."""
    if doc.main is None:
        if len(doc.trees) == 1:
            return next(iter(doc.trees))
        raise FileFormatError(path, "several trees and no main_tree_to_execute", 1)
    if doc.main not in doc.trees:
        raise FileFormatError(path, f"main_tree_to_execute names {doc.main!r}, which is not "
                              f"among the trees ({', '.join(doc.trees)})", 1)
    return doc.main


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
            declared = [p for p in entry.children
                        if p.tag.endswith("_port") and "name" in p.attrs]
            ports = tuple(p.attrs["name"] for p in declared)
            types = tuple((p.attrs["name"], p.attrs["type"]) for p in declared
                          if p.attrs.get("type"))
            models.append(NodeModel(_KIND_TYPES[entry.tag], entry.attrs["ID"], ports, types))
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


_BLACKBOARD = re.compile(r"\{([A-Za-z_][A-Za-z0-9_]*)\}")


def _notes(description: str) -> dict[str, str]:
    """The `over:` and `repair:` lines of a `_description` (other text is the user's)."""
    notes = {}
    for line in description.splitlines():
        key, sep, value = line.partition(": ")
        if sep and key in ("over", "repair") and value.strip():
            notes[key] = value.strip()
    return notes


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
        if el.tag in _REFUSED:
            raise self.fail(el, _REFUSED[el.tag])
        for key in el.attrs:
            if key.startswith("_") and key not in _IGNORED_ATTRS:
                raise self.fail(el, f"{key} (BT.CPP scripting) is not supported")
        notes = _notes(el.attrs.get("_description", ""))
        loop = self._loop_until_success(el, notes)
        node = loop if loop is not None else self._bare(el, notes)
        repair = notes.get("repair", "")
        return dataclasses.replace(node, repair=repair) if repair else node

    def _bare(self, el: _El, notes: Mapping[str, str]) -> Node:
        tag = el.tag
        if tag == "LoopString":
            return self._loop(el, self._children(el), notes, StopOn.FAILURE)
        children = self._children(el)
        if tag in _PLAIN_TAGS:
            return Node(_PLAIN_TAGS[tag], children=children)
        if tag in _SWITCHES:
            return self._switch(el, children)
        if tag == "Delay":
            return Node(NodeType.DELAY, children=children,
                        seconds=self._msec(el, "delay_msec") / 1000)
        if tag == "Sleep":
            if children:
                raise self.fail(el, "a leaf cannot have children")
            return Node(NodeType.SLEEP, seconds=self._msec(el, "msec") / 1000)
        if tag == "RunOnce":
            if el.attrs.get("then_skip", "true") != "false":
                raise self.fail(el, 'needs then_skip="false" (diagbt has no SKIPPED status: '
                                "a finished RunOnce keeps returning its first result)")
            return Node(NodeType.RUN_ONCE, children=children)
        return self._classic(el, children)

    def _children(self, el: _El) -> tuple[Node, ...]:
        return tuple(self.node(c) for c in el.children)

    def _loop_until_success(self, el: _El, notes: Mapping[str, str]) -> Node | None:
        """Inverter(LoopString(Inverter(child))): a for_each with stop_on success."""
        if el.tag != "Inverter" or len(el.children) != 1 or el.children[0].tag != "LoopString":
            return None
        loop = el.children[0]
        if len(loop.children) != 1 or loop.children[0].tag != "Inverter" or \
                len(loop.children[0].children) != 1 or set(loop.attrs) - {"queue", "value"}:
            return None
        child = self.node(loop.children[0].children[0])
        return self._loop(loop, (child,), notes, StopOn.SUCCESS)

    def _loop(self, el: _El, children: tuple[Node, ...], notes: Mapping[str, str],
              stop_on: StopOn) -> Node:
        queue, value = el.attrs.get("queue"), el.attrs.get("value", "")
        if queue is None:
            raise self.fail(el, "needs a queue")
        if _BLACKBOARD.fullmatch(queue):
            raise self.fail(el, "a queue read from the blackboard is not supported; write "
                            "its items (queue=\"a;b;c\")")
        if el.attrs.get("if_empty", "SUCCESS") != "SUCCESS":
            raise self.fail(el, "only if_empty=\"SUCCESS\" is supported")
        var = _BLACKBOARD.fullmatch(value)
        if var is None:
            raise self.fail(el, f"value must be a blackboard key like {{item}}, got {value!r}")
        if len(children) != 1:
            raise self.fail(el, f"decorates exactly one child, it has {len(children)}")
        return Node(NodeType.FOR_EACH, children=children,
                    over=notes.get("over") or literal_set(queue.split(";")),
                    var=var.group(1), stop_on=stop_on)

    def _switch(self, el: _El, children: tuple[Node, ...]) -> Node:
        count = int(el.tag.removeprefix("Switch"))
        cases = []
        for index in range(1, count + 1):
            case = el.attrs.get(f"case_{index}")
            if case is None:
                raise self.fail(el, f"needs case_{index}")
            cases.append(case)
        if "variable" not in el.attrs:
            raise self.fail(el, "needs a variable")
        return Node(NodeType.SWITCH, variable=el.attrs["variable"], cases=tuple(cases),
                    children=children)

    def _msec(self, el: _El, attr: str) -> int:
        value = self._count(el, attr)
        if value is None:
            raise self.fail(el, f"needs {attr}")
        if value < 0:
            raise self.fail(el, f"{attr} must be 0 or more, got {value}")
        return value

    def _classic(self, el: _El, children: tuple[Node, ...]) -> Node:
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
