"""The tree pane: labels say what a node does and how it is doing; only changed
nodes are relabelled."""

from __future__ import annotations

import pytest
from textual.app import App, ComposeResult

from diagbt_tui.bt.snapshot import NodeState, Snapshot, Status
from diagbt_tui.bt.spec import action, condition, fallback, iter_nodes, sequence
from diagbt_tui.tui.tree_pane import TreePane, node_label, node_title

SPEC = sequence(
    fallback(condition("in_room", room="kitchen"), action("go_to", target="kitchen")),
    action("pick", object="pick[cup]"),
)


class Host(App[None]):
    def compose(self) -> ComposeResult:
        yield TreePane(id="tree")


def _snapshot(statuses: dict[str, Status], feedback: dict[str, str] | None = None) -> Snapshot:
    nodes = dict(iter_nodes(SPEC))
    return Snapshot(1, statuses.get("0", Status.RUNNING), tuple(
        NodeState(i, n, statuses.get(i, Status.INVALID), (feedback or {}).get(i, ""))
        for i, n in nodes.items()
    ))


def test_a_leaf_is_titled_by_name_and_argument_values() -> None:
    assert node_title(action("go_to", target="kitchen")) == "go_to(kitchen)"
    assert node_title(SPEC) == "sequence"


def test_a_label_keeps_brackets_literal_and_shows_running_feedback() -> None:
    label = node_label(action("pick", object="pick[cup]"), Status.RUNNING, "reaching", False)
    assert "pick(pick[cup])" in label.plain
    assert "reaching" in label.plain
    assert "✎" in node_label(SPEC, Status.INVALID, "", True).plain


async def test_only_nodes_whose_status_changed_are_relabelled() -> None:
    async with Host().run_test(size=(80, 24)) as pilot:
        pane = pilot.app.query_one(TreePane)
        pane.show(SPEC, _snapshot({"0": Status.RUNNING, "0.0": Status.RUNNING,
                                   "0.0.1": Status.RUNNING}))
        assert pane.relabelled == 5
        pane.show(SPEC, _snapshot({"0": Status.RUNNING, "0.0": Status.RUNNING,
                                   "0.0.1": Status.RUNNING}))
        assert pane.relabelled == 0
        pane.show(SPEC, _snapshot({"0": Status.RUNNING, "0.0": Status.SUCCESS,
                                   "0.0.1": Status.SUCCESS}))
        assert pane.relabelled == 2
        running = pane.bt_tree.root.children[0].children[1]
        assert running.label.plain.startswith("✔")
        await pilot.pause()


async def test_the_last_edit_is_marked_and_no_tree_says_so() -> None:
    async with Host().run_test(size=(80, 24)) as pilot:
        pane = pilot.app.query_one(TreePane)
        pane.show(SPEC, None, edited={"0.1"})
        assert "✎" in pane.bt_tree.root.children[1].label.plain
        pane.show(None, None)
        assert "no task" in pane.bt_tree.root.label.plain
        await pilot.pause()


LONG = sequence(action("open", target="bedroom_door_on_the_far_side"),
                action("go_to", target="kitchen"), action("go_to", target="hallway"))


def _plan_rows(host: App[None]) -> list[str]:
    """The plan pane's rows as shown, its scrollbars left out."""
    from tests.tui.conftest import screen_text

    tree = host.query_one(TreePane).bt_tree
    region = tree.scrollable_content_region
    return [row[region.x:region.right] for row in screen_text(host)[region.y:region.bottom]]


@pytest.mark.parametrize("height", [10, 7])
async def test_a_row_cut_short_by_a_narrow_pane_ends_in_an_ellipsis(height: int) -> None:
    """A row cut short ends in "…", so "open(bedroom_do…" is not taken for a whole name;
    at height 7 the plan has a vertical scrollbar and the "…" stays left of it."""
    host = Host()
    async with host.run_test(size=(24, height)) as pilot:
        pane = pilot.app.query_one(TreePane)
        pane.show(LONG, None)
        await pilot.pause()
        assert pane.bt_tree.show_vertical_scrollbar == (height == 7)
        rows = _plan_rows(host)
        cut = next(row for row in rows if "open(" in row)
        whole = next(row for row in rows if "go_to(" in row)
        assert cut.endswith("…"), rows
        assert "go_to(kitchen)" in whole and "…" not in whole, rows
        tree = pane.bt_tree
        tree.scroll_to(x=tree.max_scroll_x, animate=False)  # the pane still scrolls sideways
        await pilot.pause()
        rows = _plan_rows(host)
    assert any(row.rstrip().endswith("_far_side)") for row in rows), rows


async def test_the_plan_scrolls_sideways_as_far_as_its_widest_row_now() -> None:
    """The plan scrolls sideways as far as its widest row now, though Tree measures its
    rows only when it is rebuilt: feedback that grows ("1 m", then "blocked by box")
    can be scrolled to its end, and once it shrinks the scrollbar goes."""
    running = {"0": Status.RUNNING, "0.0": Status.RUNNING, "0.0.1": Status.RUNNING}
    host = Host()
    async with host.run_test(size=(30, 10)) as pilot:
        pane = pilot.app.query_one(TreePane)
        tree = pane.bt_tree
        pane.show(SPEC, _snapshot(running, {"0.0.1": "1 m"}))  # the widest row: 29 cells
        await pilot.pause()
        assert tree.max_scroll_x == 0
        pane.show(SPEC, _snapshot(running, {"0.0.1": "blocked by box"}))  # #now: 1 row still
        await pilot.pause()
        tree.scroll_to(x=tree.max_scroll_x, animate=False)
        await pilot.pause()
        rows = _plan_rows(host)
        assert any(row.rstrip().endswith("blocked by box") for row in rows), rows
        pane.show(SPEC, _snapshot(running, {"0.0.1": "2 m"}))
        await pilot.pause()
        assert tree.max_scroll_x == 0, tree.virtual_size


async def test_a_row_is_measured_as_tree_renders_it() -> None:
    """`PlanTree.get_label_width` skips rendering; it must agree with it."""
    from rich.style import Style
    from textual.widgets import Tree

    async with Host().run_test(size=(80, 24)) as pilot:
        pane = pilot.app.query_one(TreePane)
        pane.show(SPEC, _snapshot({"0.0.1": Status.RUNNING}, {"0.0.1": "reaching"}))
        tree = pane.bt_tree
        tree.root.children[0].collapse()
        await pilot.pause()
        for node in pane._tree_nodes.values():
            rendered = Tree.get_label_width(tree, node)
            assert tree.get_label_width(node) == rendered, node.label
            assert rendered == tree.render_label(node, Style(), Style()).cell_len


async def test_a_learned_skill_shows_its_steps_lit_as_they_run() -> None:
    """A taught skill shows its steps under its row, the running one lit: under
    "find(phone)", "▶ ● go_to(hallway)" then "· ● look_for(phone)", then "give(phone)"."""
    from diagbt_tui.bt.spec import subtree

    skill = sequence(action("go_to", target="hallway"), action("look_for", object="phone"))
    plan = sequence(subtree("find", object="phone"), action("give", object="phone"))
    inside = {"0.0.0": skill, **{f"0.0.0.{i}": c for i, c in enumerate(skill.children)}}
    nodes = {"0": plan, "0.0": plan.children[0], **inside, "0.1": plan.children[1]}
    running = {"0", "0.0", "0.0.0", "0.0.0.0"}
    snap = Snapshot(1, Status.RUNNING, tuple(
        NodeState(i, n, Status.RUNNING if i in running else Status.INVALID,
                  "driving to the hallway" if i in ("0.0", "0.0.0.0") else "")
        for i, n in nodes.items()))
    host = Host()
    async with host.run_test(size=(80, 24)) as pilot:
        pane = pilot.app.query_one(TreePane)
        pane.show(plan, snap)
        await pilot.pause()
        rows = [row.rstrip() for row in _plan_rows(host)]
        assert pane.skill_of("0.0.0.1") == plan.children[0]
        assert pane.skill_of("0.1") is None
    find = next(i for i, row in enumerate(rows) if "find(phone)" in row)
    go_to = next(i for i, row in enumerate(rows) if "go_to(hallway)" in row)
    look = next(i for i, row in enumerate(rows) if "look_for(phone)" in row)
    give = next(i for i, row in enumerate(rows) if "give(phone)" in row)
    assert find < go_to < look < give, rows
    assert "▶ ● go_to(hallway)" in rows[go_to] and "· ● look_for(phone)" in rows[look]


def test_a_loop_row_says_its_current_item_and_a_repair_says_why() -> None:
    from diagbt_tui.bt.spec import for_each

    loop = for_each(action("go_to", target="{item}"), "rooms")
    assert node_title(loop) == "for each item in rooms"
    label = node_label(loop, Status.RUNNING, "now: kitchen (1/5)", False, "kitchen")
    assert "for each item in rooms (now: kitchen)" in label.plain
    drive = action("go_to", target="kitchen").with_repair("to reach the cup")
    assert node_label(drive, Status.INVALID, "", False).plain.endswith("+ to reach the cup")
