"""Read the MDI-BT data (the DiaGBT paper's 4,521 instruction/tree pairs) into our trees.

The data was written by an LLM and is noisy. Every fix made on reading is counted per
kind in `Scenario.normalised`, so a report can say what was changed:

- `wrong_type`: a capability leaf whose `type` attribute disagrees with the
  init-memory folder it lives in (the folder decides).
- `name_differs`: `name` differs from the tag (the tag is what counts).
- `selector_as_fallback`: `selector` read as our `fallback` (same node).
- `multiple_roots` / `empty_tree`: `<bt>` held several trees (wrapped in a sequence)
  or none.
- `leaf_with_children`: a capability leaf with children: the leaf is kept, the
  children dropped (e.g. `assembly` holding `assembly_parts`).
- `group_as_sequence`: an unknown tag with children (`preparation`, `clean_house`,
  `controller`) read as a sequence of its children.
- `empty_controller`: a controller with no children, dropped.
- `controller_leaf`: a childless unknown tag typed `controller` kept as an action.
- `unknown_leaf`: a leaf outside the scenario's capability set (keeps its data type).
"""

from __future__ import annotations

import re
import xml.etree.ElementTree as ET
from collections import Counter
from collections.abc import Iterable
from dataclasses import dataclass, field
from pathlib import Path

from diagbt_tui.bt.spec import Node, NodeType
from diagbt_tui.errors import FileFormatError

#: The scenarios in the paper's incremental order (cooking, packaging, manufacturing, cleaning).
SCENARIOS = ("cooking", "logistics", "assembly", "cleaning")
#: Our file names -> the paper's names for them.
PAPER_NAMES = {
    "cooking": "cooking",
    "logistics": "packaging",
    "assembly": "manufacturing",
    "cleaning": "cleaning",
}
#: Controller tags -> our composite types.
CONTROLLERS = {
    "sequence": NodeType.SEQUENCE,
    "selector": NodeType.FALLBACK,
    "fallback": NodeType.FALLBACK,
    "parallel": NodeType.PARALLEL,
}


def data_dir() -> Path:
    """The packaged copy of the dataset."""
    return Path(__file__).resolve().parent / "data"


@dataclass(frozen=True)
class Capabilities:
    """What a scenario's robot can do: its action and condition names."""

    actions: frozenset[str]
    conditions: frozenset[str]

    @property
    def leaves(self) -> frozenset[str]:
        return self.actions | self.conditions

    def kind_of(self, name: str) -> NodeType | None:
        if name in self.actions:
            return NodeType.ACTION
        if name in self.conditions:
            return NodeType.CONDITION
        return None


@dataclass(frozen=True)
class Pair:
    """One instruction with its ground-truth tree (None when the data holds no tree)."""

    scenario: str
    index: int
    level: int
    text: str
    tree: Node | None
    xml: str


@dataclass
class Scenario:
    """All pairs of one scenario, its capabilities and what reading had to fix."""

    name: str
    pairs: list[Pair]
    capabilities: Capabilities
    normalised: Counter[str] = field(default_factory=Counter)

    def levels(self) -> Counter[int]:
        return Counter(p.level for p in self.pairs)


def read_capabilities(init_dir: Path) -> Capabilities:
    """The leaf names of one init-memory folder; the sub-folder decides action/condition."""
    def names(sub: str) -> frozenset[str]:
        folder = init_dir / sub
        if not folder.is_dir():
            raise FileFormatError(folder, "missing folder (expected actions/ and conditions/)")
        return frozenset(p.stem for p in folder.glob("*.xml"))

    return Capabilities(actions=names("actions"), conditions=names("conditions"))


def load_scenario(name: str, root: Path | None = None) -> Scenario:
    """Read `<root>/<name>.xml` with `<root>/init-memory/<name>/`."""
    root = root or data_dir()
    caps = read_capabilities(root / "init-memory" / name)
    path = root / f"{name}.xml"
    try:
        doc = ET.parse(path).getroot()
    except (OSError, ET.ParseError) as err:
        raise FileFormatError(path, f"cannot read MDI-BT file: {err}") from None
    counts: Counter[str] = Counter()
    pairs = [
        _pair(name, i, element, caps, counts, path)
        for i, element in enumerate(doc.findall("instruction"))
    ]
    return Scenario(name=name, pairs=pairs, capabilities=caps, normalised=counts)


def load_all(names: Iterable[str] = SCENARIOS, root: Path | None = None) -> list[Scenario]:
    return [load_scenario(n, root) for n in names]


def clean_text(text: str) -> str:
    """One line, single spaces (the data wraps long instructions over lines)."""
    return re.sub(r"\s+", " ", text or "").strip()


def _pair(
    scenario: str, index: int, element: ET.Element, caps: Capabilities,
    counts: Counter[str], path: Path,
) -> Pair:
    level_text = (element.findtext("level") or "").strip()
    if level_text not in ("1", "2", "3"):
        raise FileFormatError(path, f"instruction {index}: level must be 1, 2 or 3")
    bt = element.find("bt")
    roots = list(bt) if bt is not None else []
    xml = "".join(ET.tostring(r, encoding="unicode") for r in roots)
    return Pair(
        scenario=scenario,
        index=index,
        level=int(level_text),
        text=clean_text(element.findtext("desc") or ""),
        tree=tree_from_elements(roots, caps, counts),
        xml=clean_text(xml),
    )


def tree_from_elements(
    roots: list[ET.Element], caps: Capabilities, counts: Counter[str] | None = None
) -> Node | None:
    """The tree a `<bt>` element's children stand for, normalised (see module doc)."""
    counts = counts if counts is not None else Counter()
    nodes = [n for n in (_node(r, caps, counts) for r in roots) if n is not None]
    if not nodes:
        counts["empty_tree"] += 1
        return None
    if len(nodes) > 1:
        counts["multiple_roots"] += 1
        return Node(NodeType.SEQUENCE, children=tuple(nodes))
    return nodes[0]


def _node(e: ET.Element, caps: Capabilities, counts: Counter[str]) -> Node | None:
    tag = e.tag.strip()
    if e.get("name", tag) != tag:
        counts["name_differs"] += 1
    children = list(e)
    if tag in CONTROLLERS:
        if tag == "selector":
            counts["selector_as_fallback"] += 1
        return _composite(CONTROLLERS[tag], children, caps, counts)
    known = caps.kind_of(tag)
    if known is not None:
        if children:
            counts["leaf_with_children"] += 1
        if e.get("type") != known.value:
            counts["wrong_type"] += 1
        return Node(known, name=tag)
    if children:
        counts["group_as_sequence"] += 1
        return _composite(NodeType.SEQUENCE, children, caps, counts)
    counts["unknown_leaf"] += 1
    kind = e.get("type", "action")
    if kind == "condition":
        return Node(NodeType.CONDITION, name=tag)
    if kind != "action":
        counts["controller_leaf"] += 1
    return Node(NodeType.ACTION, name=tag)


def _composite(
    kind: NodeType, children: list[ET.Element], caps: Capabilities, counts: Counter[str]
) -> Node | None:
    kids = [n for n in (_node(c, caps, counts) for c in children) if n is not None]
    if not kids:
        counts["empty_controller"] += 1
        return None
    return Node(kind, children=tuple(kids))
