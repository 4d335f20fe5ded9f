"""The tree pane: the tree the robot runs, lit node by node from engine snapshots.

It reads `Snapshot`s only (it never pokes py_trees). When the tree itself changes it
is rebuilt; otherwise only the nodes whose status, feedback or edit mark changed get
a new label. Labels are `rich.text.Text` (a name like `pick[cup]` must stay literal).
"""

from __future__ import annotations

from collections.abc import Iterable
from typing import Any, cast

from rich.cells import cell_len
from rich.segment import Segment
from rich.text import Text
from textual.app import ComposeResult
from textual.containers import Vertical
from textual.geometry import Region, Size
from textual.strip import Strip
from textual.widgets import Static, Tree
from textual.widgets.tree import TreeNode

from diagbt_tui.bt.render import SYMBOLS
from diagbt_tui.bt.snapshot import NodeState, Snapshot, Status
from diagbt_tui.bt.spec import Node, NodeType, StopOn, iter_nodes
from diagbt_tui.language.templates import load_templates
from diagbt_tui.tui.messages import NodeChosen

KIND_MARK: dict[NodeType, str] = {
    NodeType.SEQUENCE: "→",
    NodeType.FALLBACK: "?",
    NodeType.PARALLEL: "⇉",
    NodeType.INVERTER: "¬",
    NodeType.REPEAT: "↻",
    NodeType.RETRY: "↺",
    NodeType.TIMEOUT: "⏱",
    NodeType.FORCE_SUCCESS: "✓",
    NodeType.ACTION: "●",
    NodeType.CONDITION: "◇",
    NodeType.SUBTREE: "◈",
    **{t: mark for t, mark in SYMBOLS.items() if t not in (
        NodeType.SEQUENCE, NodeType.FALLBACK, NodeType.PARALLEL, NodeType.INVERTER,
        NodeType.REPEAT, NodeType.RETRY, NodeType.TIMEOUT, NodeType.FORCE_SUCCESS)},
}
STATUS_MARK = {
    Status.INVALID: ("·", "grey50"),
    Status.RUNNING: ("▶", "bold yellow"),
    Status.SUCCESS: ("✔", "green"),
    Status.FAILURE: ("✘", "bold red"),
}
EDIT_MARK = " ✎"
ELLIPSIS = "…"

NodeKey = tuple[Status, str, bool, str]  # status, feedback, edited, a loop's current item
EMPTY = "no task yet"


#: The fold toggle's width (`PlanTree.ICON_NODE`, `ICON_NODE_EXPANDED`).
TOGGLE_CELLS = 2


class PlanTree(Tree[str]):
    """A `Tree` whose fold toggles cannot be read as a status: Textual's collapsed
    toggle is `▶`, the very mark of a running step."""

    ICON_NODE = "+ "
    ICON_NODE_EXPANDED = "− "

    def __init__(self, *args: Any, **kwargs: Any) -> None:
        super().__init__(*args, **kwargs)
        #: Each row's width by node data, kept by the pane as it relabels (measuring
        #: a row for each line drawn cost a third of the drawing).
        self.row_cells: dict[str, int] = {}
        self._view = (0, 0, 0)  # scroll x, scroll y, shown width: set by render_lines

    def render_lines(self, crop: Region) -> list[Strip]:
        """Measure the view once for the lines drawn now (a third of `render_line`'s
        time went to asking for each line)."""
        self._view = (*self.scroll_offset, self.scrollable_content_region.width)
        return super().render_lines(crop)

    def render_line(self, y: int) -> Strip:
        """A row that goes on past the pane's right edge ends in `…` ("open(bedroom_do…"),
        so a cut name never reads as a whole one. Scrolling sideways shows the rest."""
        strip = super().render_line(y)
        scroll_x, scroll_y, shown = self._view  # shown: the strip runs under the scrollbar
        node = self.get_node_at_line(y + scroll_y)
        if node is None or shown < 1:
            return strip
        cells = self.row_cells.get(node.data) if node.data is not None else None
        if cells is None:
            cells = self._row_width(node)
        if cells <= scroll_x + shown:
            return strip
        return ellipsis_at(strip, shown - 1)

    def get_label_width(self, node: TreeNode[str]) -> int:
        """`render_label`'s width without rendering it: asked for each row drawn."""
        icon = ""
        if node.allow_expand:
            icon = self.ICON_NODE_EXPANDED if node.is_expanded else self.ICON_NODE
        return cell_len(icon) + cast(Text, node.label).cell_len  # Tree keeps labels as Text

    def fit_width(self, width: int) -> None:
        """Scroll sideways as far as `width`, the widest row now. Tree measures rows
        only when it is rebuilt: feedback that grew since could not be scrolled to,
        and one that shrank left a scrollbar behind."""
        now, shown = self.virtual_size, self.scrollable_content_region.width
        if width == now.width or (width <= shown and now.width <= shown):
            return  # nothing to scroll before or after: no layout pass
        self.virtual_size = Size(width, now.height)

    def watch_show_vertical_scrollbar(self) -> None:
        """The `…` moves by a column when the scrollbar comes or goes: draw again."""
        self.refresh()

    def _row_width(self, node: TreeNode[str]) -> int:
        """Cells from the tree's left edge to the end of `node`'s label."""
        depth, parent = 0, node.parent
        while parent is not None:
            depth, parent = depth + 1, parent.parent
        if not self.show_root:
            depth -= 1
        return max(0, depth) * self.guide_depth + self.get_label_width(node)


def ellipsis_at(strip: Strip, cell: int) -> Strip:
    """`strip` with the cell at `cell` replaced by `…` in that cell's style."""
    width = strip.cell_length
    if not 0 <= cell < width:
        return strip
    here = list(strip.crop(cell, cell + 1))
    style = here[-1].style if here else None
    mark = Strip([Segment(ELLIPSIS, style)], 1)
    return Strip.join([strip.crop(0, cell), mark, strip.crop(cell + 1, width)])


def node_title(node: Node) -> str:
    """`go_to(kitchen)`: a leaf's name and argument values; a conditional or a while loop
    in words ("wait while the tv is off"); any other composite's kind."""
    if node.is_leaf:
        return f"{node.name}({', '.join(str(v) for _, v in node.args)})"
    if node.type is NodeType.FOR_EACH:
        until = ", until one succeeds" if node.stop_on is StopOn.SUCCESS else ""
        return f"for each {node.var} in {node.over}{until}"
    if node.type is NodeType.IF_THEN_ELSE:  # "if the fridge is open: ...; otherwise nothing"
        return load_templates().branch_label(node)
    if node.type is NodeType.WHILE_DO_ELSE:  # "wait while the tv is off"
        return load_templates().back_translate(node)
    return node.describe()


def node_label(node: Node, status: Status, feedback: str, edited: bool,
               item: str = "") -> Text:
    """One tree row: status mark, kind mark, title, a loop's current item, feedback when
    it says something, and why the robot added the step (a repair)."""
    mark, style = STATUS_MARK.get(status, STATUS_MARK[Status.INVALID])
    label = Text()
    label.append(f"{mark} ", style=style)
    label.append(f"{KIND_MARK.get(node.type, '')} ", style="dim")
    title_style = style if status is not Status.INVALID else ""
    if node.type is NodeType.CONDITION:
        title_style += " italic"
    label.append(node_title(node), style=title_style.strip())
    if item:
        label.append(f" (now: {item})", style="bold")
    if edited:
        label.append(EDIT_MARK, style="bold magenta")
    if feedback and node.is_leaf and status in (Status.RUNNING, Status.FAILURE):
        label.append(f"  {feedback}", style="italic grey70")  # first: what happens now
    if node.repair:
        label.append(f"  + {node.repair}", style="dim italic")
    return label


#: The box under the plan before a node is chosen (and after the plan it explained went).
WHY_HINT = "Select a node to see why it is there."


class TreePane(Vertical):
    """A `Tree` of the current plan and, below it, why the selected node is there."""

    def __init__(self, *, id: str | None = None) -> None:
        super().__init__(id=id)
        self._root_spec: Node | None = None
        self._node_keys: dict[str, NodeKey] = {}
        self._tree_nodes: dict[str, TreeNode[str]] = {}
        self._node_specs: dict[str, Node] = {}
        self._row_cells: dict[str, int] = {}  # each row's width, guides included
        self._row_offset: dict[str, int] = {}  # a row's guides and fold toggle
        self._spec_ids: frozenset[str] = frozenset()  # the rows of the spec itself
        self._skills: dict[str, Node] = {}  # a learned skill's step -> the skill's leaf
        self.relabelled = 0  # how many labels the last update rewrote (tests read it)
        self._followed: str | None = None  # the running leaf the pane last scrolled to
        self._now = ""
        self.bt_tree = PlanTree(Text(EMPTY, style="dim"), id="bt-tree")
        self.bt_tree.row_cells = self._row_cells  # one dict: the pane fills it
        self.bt_tree.root.allow_expand = False  # nothing to fold: no toggle
        self.bt_tree.show_root = True
        self.bt_tree.guide_depth = 3
        self._now_line = Static(Text(""), id="now")
        self._why = Static(Text(WHY_HINT, style="dim"), id="why")
        self._why_about: tuple[str, Node] | None = None  # the node the box explains

    def compose(self) -> ComposeResult:
        yield self.bt_tree
        yield self._now_line
        yield self._why

    def show(self, spec: Node | None, snapshot: Snapshot | None,
             edited: Iterable[str] = ()) -> None:
        """Present `spec` with the statuses of `snapshot` and the last edit's marks."""
        edited_ids = frozenset(edited)
        if spec is None:
            if self._root_spec is not None:
                self._root_spec = None
                self._node_keys, self._tree_nodes, self._node_specs = {}, {}, {}
                self.bt_tree.reset(Text(EMPTY, style="dim"))
                self.bt_tree.root.allow_expand = False
                self._clear_why()
            self.relabelled = 0
            self._show_now(None)
            return
        if spec != self._root_spec:
            self._rebuild(spec)
        states = snapshot.by_id() if snapshot is not None else {}
        if snapshot is not None and len(states) != len(self._tree_nodes):
            self._graft(spec, snapshot, states)
        count, widened = 0, False
        for node_id, tnode in self._tree_nodes.items():
            state = states.get(node_id)
            status = state.status if state is not None else Status.INVALID
            feedback = state.feedback if state is not None else ""
            item = state.item if state is not None else ""
            key = (status, feedback, node_id in edited_ids, item)
            if self._node_keys.get(node_id) == key:
                continue
            self._node_keys[node_id] = key
            label = node_label(self._node_specs[node_id], *key)
            tnode.set_label(label)
            count += 1
            cells = self._row_offset[node_id] + label.cell_len
            if cells != self._row_cells.get(node_id):  # feedback or ✎ came or went
                self._row_cells[node_id], widened = cells, True
        if widened:  # a folded node's row counts too: a little more room, no harm
            self.bt_tree.fit_width(max(self._row_cells.values()))
        self.relabelled = count
        self._follow(snapshot)
        self._show_now(snapshot)

    def _follow(self, snapshot: Snapshot | None) -> None:
        """Scroll a step into view when it starts running (a long tree is taller than
        the pane); between steps the user may scroll freely."""
        running = None
        if snapshot is not None:
            leaves = [s.id for s in snapshot.running() if s.node.is_leaf]
            running = leaves[-1] if leaves else None
        if running == self._followed:
            return
        self._followed = running
        tnode = self._tree_nodes.get(running) if running is not None else None
        if tnode is not None:  # after the refresh: a rebuilt tree has no lines yet
            self.call_after_refresh(self.bt_tree.scroll_to_node, tnode, False)

    def _show_now(self, snapshot: Snapshot | None) -> None:
        """The running leaf's feedback in full (a tree row may be too narrow for it)."""
        now = ""
        if snapshot is not None:
            running = [s for s in snapshot.running() if s.node.is_leaf and s.feedback]
            if running:
                now = f"▶ {running[-1].feedback}"
            elif snapshot.status is Status.FAILURE and snapshot.failed_leaf() is not None:
                failed = snapshot.failed_leaf()
                now = f"✘ {failed.feedback}" if failed and failed.feedback else ""
        if now != self._now:
            self._now = now
            self._now_line.update(Text(now, style="italic"))

    def _rebuild(self, spec: Node) -> None:
        if self._why_about is not None and \
                dict(iter_nodes(spec)).get(self._why_about[0]) != self._why_about[1]:
            self._clear_why()  # the node it explained is gone (a new plan)
        self._root_spec = spec
        self._followed = None
        self._node_keys, self._tree_nodes, self._node_specs = {}, {}, {}
        self._row_cells.clear()
        self._row_offset = {"0": TOGGLE_CELLS}
        self._skills = {}
        tree = self.bt_tree
        tree.reset(node_label(spec, Status.INVALID, "", False), data="0")
        tree.root.allow_expand = True
        self._tree_nodes["0"] = tree.root
        self._node_specs["0"] = spec
        for node_id, node in iter_nodes(spec):
            if node_id == "0":
                continue
            parent = self._tree_nodes[node_id.rpartition(".")[0]]
            label = node_label(node, Status.INVALID, "", False)
            if node.children:
                child = parent.add(label, data=node_id, expand=True)
            else:
                child = parent.add_leaf(label, data=node_id)
            self._tree_nodes[node_id] = child
            self._node_specs[node_id] = node
            toggle = TOGGLE_CELLS if node.children else 0
            self._row_offset[node_id] = node_id.count(".") * tree.guide_depth + toggle
        self._spec_ids = frozenset(self._tree_nodes)
        tree.root.expand_all()

    def _graft(self, spec: Node, snapshot: Snapshot, states: dict[str, NodeState]) -> None:
        """Add the steps of the learned skills the snapshot runs under their skill's row
        (the spec names a skill by one leaf): which step runs, and what comes next,
        can be seen. Steps no longer run (the skill changed) go with a rebuild."""
        if any(node_id not in self._spec_ids for node_id in self._tree_nodes.keys() - states):
            self._rebuild(spec)
        shown, tree = self._tree_nodes, self.bt_tree
        for state in snapshot.nodes:  # parents before children
            node_id, parent_id = state.id, state.id.rpartition(".")[0]
            parent = shown.get(parent_id)
            if node_id in shown or parent is None or not self._in_skill(parent_id):
                continue  # a row of another tree (a snapshot older than `spec`)
            label = node_label(state.node, Status.INVALID, "", False)
            if state.node.children:
                child = parent.add(label, data=node_id, expand=True)
            else:
                child = parent.add_leaf(label, data=node_id)
            if not parent.allow_expand:  # the skill's row: a leaf of the spec
                parent.allow_expand = True
                parent.expand()
                self._row_offset[parent_id] += TOGGLE_CELLS
                self._node_keys.pop(parent_id, None)  # measure it again
            shown[node_id] = child
            self._node_specs[node_id] = state.node
            self._skills[node_id] = self._skills.get(parent_id) or self._node_specs[parent_id]
            toggle = TOGGLE_CELLS if state.node.children else 0
            self._row_offset[node_id] = node_id.count(".") * tree.guide_depth + toggle

    def _in_skill(self, node_id: str) -> bool:
        """`node_id` is a skill's row or one of its steps."""
        return node_id in self._skills or self._node_specs[node_id].type is NodeType.SUBTREE

    def skill_of(self, node_id: str) -> Node | None:
        """The learned skill whose step `node_id` is; None for a step of the plan."""
        return self._skills.get(node_id)

    def explain(self, text: str, node_id: str | None = None) -> None:
        """Show why the selected node is there (the app asks the session), after the
        node's whole title: a row narrower than `go_to(bedroom_door)` cuts it short."""
        spec = self._node_specs.get(node_id) if node_id is not None else None
        why = Text()
        if spec is not None:
            why.append(node_title(spec), style="bold")
            why.append(": ")
        why.append(text)
        self._why.update(why)
        self._why_about = (node_id, spec) if node_id is not None and spec is not None else None

    def _clear_why(self) -> None:
        self._why_about = None
        self._why.update(Text(WHY_HINT, style="dim"))

    def on_tree_node_highlighted(self, event: Tree.NodeHighlighted[str]) -> None:
        event.stop()
        if event.node.data is not None and self._root_spec is not None:
            self.post_message(NodeChosen(event.node.data))

    def on_tree_node_selected(self, event: Tree.NodeSelected[str]) -> None:
        event.stop()
        if event.node.data is not None and self._root_spec is not None:
            self.post_message(NodeChosen(event.node.data))
