"""The app driven as a person would (Pilot, manual clock), on the real session,
world, encoder and engine."""

from __future__ import annotations

from pathlib import Path

import pytest
import yaml

from diagbt_tui.bt.snapshot import Status
from diagbt_tui.tui.app import DiagbtApp
from diagbt_tui.tui.chat import ChatPane, OptionLine
from diagbt_tui.tui.tree_pane import TreePane
from diagbt_tui.tui.world_map import WorldMap
from tests.tui.conftest import SIZE, play_out, playing_app, run_until_idle, say, settle

# each test drives the whole app through Pilot: run by `make test`, not `make check`
pytestmark = pytest.mark.slow


def _chat_text(app: DiagbtApp) -> str:
    return "\n".join(str(w.render()) for w in app.query(".turn").results())


async def test_the_prompt_has_focus_and_accepts_text_from_the_start(app: DiagbtApp) -> None:
    async with app.run_test(size=SIZE) as pilot:
        assert app.focused is app.query_one(ChatPane).prompt
        await pilot.press("h", "i")
        assert app.query_one(ChatPane).prompt.value == "hi"
        await settle(pilot)
        assert app.model_state == "ready"


async def test_go_to_the_kitchen_shows_a_tree_and_the_robot_gets_there(app: DiagbtApp) -> None:
    async with app.run_test(size=SIZE) as pilot:
        await say(pilot, "go to the kitchen")
        pane = app.query_one(TreePane)
        labels = [n.label.plain for n in _tree_nodes(pane)]
        assert any("go_to(kitchen)" in label for label in labels), labels
        await run_until_idle(pilot)
        assert app.world.facts()["robot_room"] == "kitchen"
        snapshot = app.session.snapshot()
        assert snapshot is not None and snapshot.status is Status.SUCCESS
        assert pane.bt_tree.root.label.plain.startswith("✔")
        leaves = [n for n in _tree_nodes(pane) if not n.children]
        assert any(n.label.plain.startswith("✔") for n in leaves)


async def test_a_question_is_answered_by_the_number_of_an_option(app: DiagbtApp) -> None:
    async with app.run_test(size=SIZE) as pilot:
        await say(pilot, "pick up the mug")
        options = list(app.query(OptionLine).results())
        assert len(options) >= 2, _chat_text(app)
        chosen = options[1].option_text
        await say(pilot, "2")
        labels = " ".join(n.label.plain for n in _tree_nodes(app.query_one(TreePane)))
        chosen_id = chosen.replace("the ", "").replace(" ", "_")
        assert chosen_id in labels, (chosen, labels)


async def test_ctrl_s_writes_a_transcript_that_replays_green(
    app: DiagbtApp, tmp_path: Path
) -> None:
    async with app.run_test(size=SIZE) as pilot:
        await say(pilot, "go to the kitchen")
        await run_until_idle(pilot)
        assert app.unsaved
        await pilot.press("ctrl+s")
        await pilot.pause()
        assert not app.unsaved
    path = tmp_path / "t.yaml"
    data = yaml.safe_load(path.read_text(encoding="utf-8"))
    assert data["turns"][0]["user"] == "go to the kitchen"
    data["turns"].append({"expect": {"world": {"robot_room": "kitchen"}}})
    path.write_text(yaml.safe_dump(data, sort_keys=False), encoding="utf-8")
    from diagbt_tui.cli import main

    assert main(["replay", str(path), "--check", "--skills", str(tmp_path / "replay")]) == 0


async def test_at_80x24_every_pane_stays_usable(app: DiagbtApp) -> None:
    async with app.run_test(size=SIZE) as pilot:
        await settle(pilot)
        await pilot.resize_terminal(80, 24)
        await pilot.pause()
        for widget in (app.query_one(ChatPane), app.query_one(TreePane),
                       app.query_one(WorldMap), app.query_one(ChatPane).prompt):
            region = widget.region
            assert region.width >= 10 and region.height >= 3, (widget, region)
            assert region.right <= 80 and region.bottom <= 24
        world_map = app.query_one(WorldMap)
        assert world_map._painter is not None
        assert world_map._painter.cols == world_map.size.width
        await say(pilot, "go to the kitchen")
        assert any("go_to" in n.label.plain for n in _tree_nodes(app.query_one(TreePane)))


async def test_slash_commands_and_keys_change_the_clock(app: DiagbtApp) -> None:
    async with app.run_test(size=SIZE) as pilot:
        await settle(pilot)
        await say(pilot, "/speed 4")
        assert app.clock.speed == 4
        await pilot.press("-")
        assert app.clock.speed == 2
        await pilot.press("ctrl+p")
        assert app.clock.paused
        await say(pilot, "/speed zero")
        assert "positive number" in _chat_text(app)
        await say(pilot, "/speed nan")  # refused: the speed stays a number
        assert app.clock.speed == 2 and "speed nanx" not in _chat_text(app)
        await say(pilot, "/speed 100")
        assert app.clock.speed == 16 and "speed 16x (the fastest)" in _chat_text(app)
        await say(pilot, "/fly")
        assert "unknown command /fly" in _chat_text(app)


async def test_quitting_unsaved_asks_once(app: DiagbtApp) -> None:
    async with app.run_test(size=SIZE) as pilot:
        await say(pilot, "go to the kitchen")
        await pilot.press("ctrl+q")
        await pilot.pause()
        assert type(app.screen).__name__ == "QuitScreen"
        await pilot.press("n")
        await pilot.pause()
        assert type(app.screen).__name__ != "QuitScreen"
        await pilot.press("ctrl+q", "y")
        await pilot.pause()
    assert app.return_value == 0


def _tree_nodes(pane: TreePane) -> list:
    out, stack = [], [pane.bt_tree.root]
    while stack:
        node = stack.pop()
        out.append(node)
        stack.extend(node.children)
    return out


async def test_with_the_real_clock_the_world_moves_on_its_own(tmp_path: Path) -> None:
    app = DiagbtApp(skills_dir=tmp_path / "skills", transcript_path=tmp_path / "t.yaml")
    async with app.run_test(size=SIZE) as pilot:
        await say(pilot, "/speed 4")
        await say(pilot, "go to the kitchen")
        start, t0 = app.world.robot_position, app.sim_time
        # the plan starts once the instruction is understood, which a loaded machine
        # may take a while to do: wait for the first move, up to 30 simulated seconds
        while app.world.robot_position == start and app.sim_time < t0 + 30.0:
            await pilot.pause(0.05)
        await pilot.press("ctrl+p")
        assert app.clock.paused
        assert app.world.robot_position != start


def test_headless_mode_plays_a_transcript_and_saves_a_screenshot(tmp_path: Path) -> None:
    transcript = tmp_path / "kitchen.yaml"
    transcript.write_text(
        "diagbt_transcript: 1\nworld: apartment\nseed: 0\nskills: shipped\nturns:\n"
        "  - user: go to the kitchen\n  - wait: idle\n",
        encoding="utf-8",
    )
    out = tmp_path / "shot.svg"
    from diagbt_tui.cli import main

    assert main(["tui", "--headless", "--transcript", str(transcript),
                 "--screenshot", str(out), "--skills", str(tmp_path / "skills")]) == 0
    svg = out.read_text(encoding="utf-8")
    assert svg.startswith("<svg") and "go_to(kitchen)" in svg
    assert "Done." in svg


def test_headless_mode_needs_a_screenshot_path() -> None:
    from diagbt_tui.cli import main

    assert main(["tui", "--headless"]) == 2


async def test_an_option_is_answered_by_clicking_it(app: DiagbtApp) -> None:
    async with app.run_test(size=SIZE) as pilot:
        await say(pilot, "pick up the mug")
        options = list(app.query(OptionLine).results())
        assert len(options) >= 2, _chat_text(app)
        assert await pilot.click(options[0])
        await settle(pilot)
        labels = " ".join(n.label.plain for n in _tree_nodes(app.query_one(TreePane)))
        chosen = options[0].option_text.replace("the ", "").replace(" ", "_")
        assert chosen in labels, (chosen, labels)


async def test_an_edit_while_running_is_marked_and_ctrl_z_undoes_it(app: DiagbtApp) -> None:
    async with app.run_test(size=SIZE) as pilot:
        await say(pilot, "go to the bedroom")
        app.advance(2.0)
        await say(pilot, "also switch on the tv")
        pane = app.query_one(TreePane)
        marked = [n.label.plain for n in _tree_nodes(pane) if "✎" in n.label.plain]
        assert any("switch_on(tv)" in label for label in marked), marked
        await pilot.press("ctrl+z")
        await settle(pilot)
        labels = [n.label.plain for n in _tree_nodes(pane)]
        assert not any("switch_on" in label or "✎" in label for label in labels), labels


async def test_selecting_a_node_says_why_it_is_there(app: DiagbtApp) -> None:
    async with app.run_test(size=SIZE) as pilot:
        await say(pilot, "go to the kitchen")
        pane = app.query_one(TreePane)
        leaf = next(n for n in _tree_nodes(pane) if "go_to(kitchen)" in n.label.plain)
        pane.bt_tree.move_cursor(leaf)
        await pilot.pause()
        why = str(pane._why.render())
        assert "go to the kitchen" in why, why


async def test_skills_can_be_listed_shown_and_learned_ones_exported(
    app: DiagbtApp, tmp_path: Path
) -> None:
    async with app.run_test(size=SIZE) as pilot:
        await say(pilot, "/skills")
        assert "go_to" in _chat_text(app)
        await say(pilot, "/show go_to")
        await say(pilot, "/show unicorn")
        assert "no skill called 'unicorn'" in _chat_text(app)
        await pilot.press("ctrl+e")
        await pilot.pause()
        assert "no learned skills yet" in _chat_text(app)
        for text in ("find my phone", "go to each room and look for it", "done", "yes"):
            await say(pilot, text)
        out = tmp_path / "skills.xml"
        await say(pilot, f"/export {out}")
        xml = out.read_text(encoding="utf-8")
        assert '<BehaviorTree ID="find"' in xml and "TreeNodesModel" in xml


async def test_what_the_robot_says_aloud_appears_in_the_chat(app: DiagbtApp) -> None:
    async with app.run_test(size=SIZE) as pilot:
        await say(pilot, "say hello")
        await run_until_idle(pilot, limit=30.0)
        assert '(says aloud) "hello"' in _chat_text(app), _chat_text(app)
        await say(pilot, "say hello")  # the same words again are shown again
        await run_until_idle(pilot, limit=30.0)
        await settle(pilot)
        assert _chat_text(app).count('(says aloud) "hello"') == 2, _chat_text(app)


async def test_reset_starts_the_world_and_the_conversation_again(app: DiagbtApp) -> None:
    async with app.run_test(size=SIZE) as pilot:
        await say(pilot, "go to the kitchen")
        app.advance(5.0)
        moved = app.world.robot_position
        await say(pilot, "/reset")
        await settle(pilot)
        assert app.model_state == "ready" and app.session is not None
        assert app.world.robot_position != moved
        assert app.session.tree is None


async def test_text_typed_while_the_model_loads_is_answered_when_it_is_ready(
    app: DiagbtApp, warm_encoder: object
) -> None:
    lock = warm_encoder._lock  # holding the encoder's own lock keeps the worker loading
    lock.acquire()
    try:
        async with app.run_test(size=SIZE) as pilot:
            await pilot.pause()
            chat = app.query_one(ChatPane)
            assert app.model_state == "loading"
            assert chat.prompt.placeholder == "loading the model..."
            await pilot.press(*"go to the kitchen")
            await pilot.press("enter")
            await pilot.pause()
            assert "waiting for the language model" in _chat_text(app)
            assert app.session is None
            lock.release()
            await settle(pilot)
            assert app.model_state == "ready"
            assert "I'll go to the kitchen" in _chat_text(app), _chat_text(app)
    finally:
        if lock.locked():
            lock.release()


async def test_a_transcript_plays_visibly_on_the_real_clock(tmp_path: Path) -> None:
    app = playing_app(tmp_path, "  - user: go to the kitchen\n  - wait: idle\n"
                                "  - user: say done\n")
    async with app.run_test(size=SIZE) as pilot:
        await play_out(pilot, 400)
        await settle(pilot)
        assert app.player.done
        assert app.world.facts()["robot_room"] == "kitchen"
        assert "say done" in _chat_text(app)


async def test_ctrl_q_again_while_asked_quits(app: DiagbtApp) -> None:
    async with app.run_test(size=SIZE) as pilot:
        await say(pilot, "go to the kitchen")
        await pilot.press("ctrl+q")
        await pilot.pause()
        assert type(app.screen).__name__ == "QuitScreen"
        await pilot.press("ctrl+q")
        await pilot.pause()
    assert app.return_value == 0


async def test_saving_where_one_cannot_says_why_in_words(app: DiagbtApp) -> None:
    async with app.run_test(size=SIZE) as pilot:
        await say(pilot, "go to the kitchen")
        await say(pilot, "/save /proc/x")
        await say(pilot, "/export /proc/x/skills.xml")
        text = _chat_text(app)
    assert "could not save the transcript to /proc/x: No such file" in text
    assert "could not export to /proc/x/skills.xml: there is no folder /proc/x" in text
    assert "Errno" not in text and ".tmp" not in text and app.unsaved


async def test_a_huge_paste_is_echoed_short_and_answered_in_one_line(app: DiagbtApp) -> None:
    async with app.run_test(size=SIZE) as pilot:
        await settle(pilot)
        app.chat.query_one("Input").value = "go to the kitchen and " * 200
        await pilot.press("enter")
        await settle(pilot)
        await say(pilot, "/show nonexistent")
        text = _chat_text(app)
    assert "(4399 characters)" in text and "That is too long for me" in text
    assert "no skill called 'nonexistent' (see /skills)" in text


def test_a_played_expectation_is_shown_in_words_not_as_a_python_dict(tmp_path: Path) -> None:
    transcript = tmp_path / "kitchen.yaml"
    transcript.write_text(
        "diagbt_transcript: 1\nworld: apartment\nseed: 0\nskills: shipped\nturns:\n"
        "  - user: go to the kitchen\n  - wait: idle\n"
        "  - expect: {status: SUCCESS, world: {robot_room: kitchen}}\n",
        encoding="utf-8",
    )
    out = tmp_path / "shot.svg"
    from diagbt_tui.cli import main

    assert main(["tui", "--headless", "--transcript", str(transcript),
                 "--screenshot", str(out), "--skills", str(tmp_path / "skills")]) == 0
    svg = out.read_text(encoding="utf-8")
    assert "SUCCESS" in svg and "&#x27;status&#x27;" not in svg and "{&#x27;" not in svg
    from diagbt_tui.tui.replay import describe_checks

    assert describe_checks({"status": "SUCCESS", "world": {"robot_room": "kitchen", "devices": {
        "tv": "on"}}}) == "status SUCCESS; world robot_room kitchen, devices (tv on)"


async def test_a_pending_question_never_traps_the_user(app: DiagbtApp) -> None:
    async with app.run_test(size=SIZE) as pilot:
        for text in ("switch on the bed", "pick up the unicorn", "stop", "bring me the mug",
                     "undo", "go to the kitchen"):
            await say(pilot, text)
        text = _chat_text(app)
        said = " ".join(getattr(t, "robot", "") or "" for t in app.session.transcript)
    assert "that needs a device" in text and "called 'unicorn'" in said
    assert "OK, never mind." in text and "OK, forget my question." in text
    assert said.count("switch on the bed") == 1  # said once, never asked again
    assert text.rstrip().endswith("I'll go to the kitchen.")


async def test_ctrl_z_while_teaching_takes_back_the_last_step_only(app: DiagbtApp) -> None:
    async with app.run_test(size=SIZE) as pilot:
        for text in ("find my phone", "go to each room and look for it", "switch on the tv"):
            await say(pilot, text)
        await pilot.press("ctrl+z")
        await settle(pilot)
        assert "I took back 'switch on the tv'" in _chat_text(app)
        for text in ("pick it up", "done"):
            await say(pilot, text)
        assert app.session is not None
        (readback,) = app.session.last_replies
        assert readback.text.endswith("1. go to each room and look for it 2. pick it up. "
                                      "Is that right?")
        assert [o.option_text for o in app.query(OptionLine).results()][-2:] == ["yes", "no"]


async def test_an_option_of_a_question_already_answered_is_not_sent_as_an_instruction(
    app: DiagbtApp,
) -> None:
    async with app.run_test(size=SIZE) as pilot:
        await say(pilot, "pick up the mug")
        first = next(iter(app.query(OptionLine).results()))
        await say(pilot, "the blue one")
        assert await pilot.click(first)
        await settle(pilot)
        text = _chat_text(app)
    assert "you › 1" not in text
    assert "English words" not in text
    assert "already answered" in text

async def test_pasted_lines_become_one_instruction(app: DiagbtApp) -> None:
    from textual import events

    async with app.run_test(size=SIZE) as pilot:
        await settle(pilot)
        prompt = app.chat.prompt
        prompt.post_message(events.Paste("go to the kitchen\n\nopen the fridge.\nsay hi\n"))
        await pilot.pause()
        assert prompt.value == "go to the kitchen, open the fridge. say hi"
        await pilot.press("enter")
        await settle(pilot)
        assert "I'll go to the kitchen, open the fridge and say 'hi'." in _chat_text(app)

async def test_the_plan_scrolls_to_the_running_step_of_a_long_tree(app: DiagbtApp) -> None:
    async with app.run_test(size=(80, 24)) as pilot:
        await say(pilot, "go to the kitchen, open the fridge, pick up the apple, close the fridge, "
                         "go to the living room, switch on the tv, then come back and say hello")
        await say(pilot, "avoid obstacles if you encounter them")
        pane = app.query_one(TreePane)
        tree = pane.bt_tree
        for _ in range(200):
            app.advance(0.5)
            await pilot.pause()
            snapshot = app.session.snapshot()
            running = [s.id for s in snapshot.running() if s.node.is_leaf] if snapshot else []
            if running and pane._tree_nodes[running[-1]].line >= tree.size.height:
                break
        else:
            raise AssertionError("the running step never got below the first screen")
        line = pane._tree_nodes[running[-1]].line
        assert tree.scroll_y <= line < tree.scroll_y + tree.size.height, (line, tree.scroll_y)

async def test_the_status_bar_names_the_help_and_quit_keys_at_120_columns(
    app: DiagbtApp,
) -> None:
    async with app.run_test(size=(120, 36)) as pilot:
        await settle(pilot)
        bar = str(app.status_bar.render())
        assert "F1 help" in bar and "^q quit" in bar, bar
        await pilot.resize_terminal(80, 24)
        await pilot.pause()
        bar = str(app.status_bar.render())
        assert "F1 help" in bar, bar

async def test_the_status_bar_names_what_the_robot_holds_in_words(app: DiagbtApp) -> None:
    async with app.run_test(size=SIZE) as pilot:
        await say(pilot, "pick up the blue mug")
        await run_until_idle(pilot)
        await settle(pilot)
        bar = str(app.status_bar.render())
    assert "holding blue mug" in bar, bar


async def test_the_first_screen_says_what_to_type_and_its_hints_fit_at_120_columns(
    app: DiagbtApp,
) -> None:
    async with app.run_test(size=(120, 36)) as pilot:
        await pilot.pause()
        prompt = app.query_one(ChatPane).prompt
        assert len(prompt.placeholder) <= prompt.content_size.width, prompt.placeholder
        await settle(pilot)
        assert len(prompt.placeholder) <= prompt.content_size.width, prompt.placeholder
        text = _chat_text(app)
    assert "go to the kitchen and get a bowl" in text and "F1" in text, text


async def test_typing_while_the_plan_has_focus_goes_to_the_prompt(app: DiagbtApp) -> None:
    async with app.run_test(size=SIZE) as pilot:
        await say(pilot, "go to the kitchen")
        await pilot.press("tab")
        assert app.focused is app.query_one(TreePane).bt_tree
        await pilot.press(*"stop")
        prompt = app.query_one(ChatPane).prompt
        assert app.focused is prompt and prompt.value == "stop"


async def test_a_narrow_terminal_hides_the_map_then_the_plan_never_the_chat(
    app: DiagbtApp,
) -> None:
    async with app.run_test(size=(120, 36)) as pilot:
        await settle(pilot)
        shown = {p: app.query_one(f"#{p}").display for p in ("chat", "tree", "world")}
        assert shown == {"chat": True, "tree": True, "world": True}
        await pilot.resize_terminal(60, 20)
        await pilot.pause()
        shown = {p: app.query_one(f"#{p}").display for p in ("chat", "tree", "world")}
        assert shown == {"chat": True, "tree": True, "world": False}
        assert app.chat.region.width >= 24 and app.tree_pane.region.right <= 60
        await pilot.resize_terminal(40, 12)
        await pilot.pause()
        assert [app.query_one(f"#{p}").display for p in ("chat", "tree")] == [True, False]
        await pilot.resize_terminal(120, 36)
        await pilot.pause()
        assert app.query_one("#world").display


def test_the_session_loads_in_a_daemon_thread_so_quitting_need_not_wait(
        tmp_path: Path) -> None:
    """Quitting while the model loads does not wait for the load: the session is built in
    a daemon thread, which exit does not join (a thread pool's threads would be)."""
    from diagbt_tui.tui import session_port as port

    world = port.load_world("apartment", 0)
    loading = port.build_session_in_background(world, tmp_path / "skills", 0)
    assert loading.thread.daemon
    assert loading.future.result(timeout=120).world is world


async def test_slash_world_starts_again_in_another_world(app: DiagbtApp) -> None:
    async with app.run_test(size=SIZE) as pilot:
        await say(pilot, "/world office")
        await settle(pilot)
        assert app.world_name == "office" and app.session is not None
        assert app.session.facts()["robot_near"] == "power_station"
        assert app.query_one("#world").border_title == "office"
        await say(pilot, "/world nowhere")  # no such world: said, and the office stays
        assert "could not start again" in _chat_text(app)
        assert app.world_name == "office"
        await say(pilot, "/world")
        assert "world office" in _chat_text(app) and "apartment" in _chat_text(app)
