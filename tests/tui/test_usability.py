"""What a first-time user meets: help that matches the app, keys that do what a person
expects, marks that read without colour, and an 80x24 screen with nothing cut off."""

from __future__ import annotations

import re
from pathlib import Path

import pytest

from diagbt_tui.tui.app import DiagbtApp
from diagbt_tui.tui.chat import READY_HINT
from diagbt_tui.tui.help_screen import HelpScreen
from diagbt_tui.tui.slash import COMMANDS
from tests.tui.conftest import region_text, run_until_idle, say, screen_text, settle

# each test drives the whole app through Pilot: run by `make test`, not `make check`
pytestmark = pytest.mark.slow

GUIDE = Path(__file__).resolve().parents[2] / "docs" / "user-guide.md"
SMALL = (80, 24)


def _turns(app: DiagbtApp, kind: str) -> list[str]:
    return [str(w.render()) for w in app.query(f".turn.{kind}").results()]


def _robot_turns(app: DiagbtApp, kind: str) -> list[str]:
    """The text of each robot turn of `kind` (a question's first line is its Static)."""
    out = []
    for turn in app.query(f".turn.robot.{kind}").results():
        statics = [turn] if not turn.children else list(turn.children)
        out.append(str(statics[0].render()))
    return out


async def test_the_help_screen_names_every_slash_command_the_app_has(app: DiagbtApp) -> None:
    async with app.run_test(size=(120, 40)) as pilot:
        await settle(pilot)
        await pilot.press("f1")
        await pilot.pause()
        assert isinstance(app.screen, HelpScreen)
        shown = "\n".join(screen_text(app))
    missing = [name for name in COMMANDS if not re.search(rf"/{name}\b", shown)]
    assert not missing, missing


def test_the_user_guide_lists_every_slash_command() -> None:
    guide = GUIDE.read_text(encoding="utf-8")
    table = guide[guide.index("## Keys and commands"):]
    missing = [name for name in COMMANDS if f"`/{name}" not in table]
    assert not missing, missing


async def test_at_80x24_the_help_screen_reads_to_its_end_with_no_line_broken(
    app: DiagbtApp,
) -> None:
    """At 80x24 the help scrolls to its end (the commands and the closing hint) and no
    line wraps mid-phrase: every line of the help is a whole row."""
    from diagbt_tui.tui.help_screen import help_text

    async with app.run_test(size=SMALL) as pilot:
        await settle(pilot)
        await pilot.press("f1")
        await pilot.pause()
        seen = "\n".join(screen_text(app))
        for _ in range(6):
            await pilot.press("pagedown")
            await pilot.pause()
            seen += "\n".join(screen_text(app))
        rows = seen.splitlines()
    for line in help_text().plain.splitlines():
        if line.strip():
            assert any(line.rstrip() in row for row in rows), line
    assert any("escape or F1 to close" in row for row in rows)


async def test_ctrl_c_says_how_to_quit(app: DiagbtApp) -> None:
    """Ctrl+C (copy in Textual) says how to quit: Textual's own hint looks for an action
    called "quit", and ours is "quit_app", so the app gives the hint itself."""
    async with app.run_test(size=SMALL) as pilot:
        await settle(pilot)
        await pilot.press("ctrl+c")
        await pilot.pause()
        assert app.is_running
        notes = _turns(app, "note")
    assert any("ctrl+q" in note for note in notes), notes


async def test_escape_brings_the_focus_back_to_the_prompt(app: DiagbtApp) -> None:
    async with app.run_test(size=SMALL) as pilot:
        await say(pilot, "go to the kitchen")
        await pilot.press("tab")
        assert app.focused is app.tree_pane.bt_tree
        await pilot.press("escape")
        assert app.focused is app.chat.prompt


async def test_errors_and_questions_are_marked_in_words_not_only_in_colour(
    app: DiagbtApp,
) -> None:
    async with app.run_test(size=(120, 40)) as pilot:
        await say(pilot, "/frobnicate")
        await say(pilot, "find my phone")
        await say(pilot, "stop")
        await say(pilot, "look for the phone")  # not in sight from the dock: it fails
        await run_until_idle(pilot, limit=120.0)
        await settle(pilot)
        errors, questions = _robot_turns(app, "error"), _robot_turns(app, "question")
        app_errors = [t for t in _turns(app, "note") if "frobnicate" in t]
    assert errors and all(t.startswith("✘ ") for t in errors), errors
    assert questions and all(t.startswith("? ") for t in questions), questions
    assert app_errors and app_errors[0].startswith("✘ "), app_errors


async def test_only_failures_are_marked_failed_not_a_no_or_nothing_to_do(
    app: DiagbtApp,
) -> None:
    """The mark follows the reply's kind: "no" to nothing asked, a condition that
    leaves nothing to do, nothing to save or export are news, not failures (no ✘);
    a task that could not finish is one."""
    async with app.run_test(size=(120, 40)) as pilot:
        await say(pilot, "no")  # nothing was asked
        await say(pilot, "if the tv is on turn it off")  # it is off: nothing to do
        await run_until_idle(pilot, limit=60.0)
        await settle(pilot)
        await say(pilot, "tidy up the kitchen")  # offered a lesson ...
        await say(pilot, "no")  # ... and declined
        await pilot.press("ctrl+e")  # no learned skills to export
        await pilot.pause()
        news = _robot_turns(app, "info") + _turns(app, "note")
        before = _robot_turns(app, "error") + [t for t in _turns(app, "note") if "✘" in t]
        await say(pilot, "look for the phone")  # not in sight from the dock: it fails
        await run_until_idle(pilot, limit=120.0)
        await settle(pilot)
        failed = _robot_turns(app, "error")
    said = " | ".join(news)
    for words in ("haven't asked anything", "Nothing to do: the tv is off",
                  "won't learn that now", "no learned skills yet"):
        assert words in said, (words, said)
    assert not before, before
    assert not any("✘" in t for t in news), news
    assert len(failed) == 1 and failed[0].startswith("✘ ") and "couldn't finish" in failed[0]


async def test_the_empty_plan_does_not_look_like_a_running_step(app: DiagbtApp) -> None:
    """`▶` means running in the plan, so the empty plan reads without it."""
    async with app.run_test(size=SMALL) as pilot:
        await settle(pilot)
        rows = screen_text(app)
        row = next(r for r in rows if "no task yet" in r)
        assert "▶" not in row, row
        await say(pilot, "go to the kitchen")
        tree = app.tree_pane.bt_tree
        tree.root.collapse()
        await pilot.pause()
        row = next(r for r in screen_text(app) if "sequence" in r)
    assert row.count("▶") == 0, row  # collapsed, not running yet: no running mark


async def test_at_80x24_the_prompt_hint_and_the_map_legend_are_whole(app: DiagbtApp) -> None:
    async with app.run_test(size=SMALL) as pilot:
        await settle(pilot)
        rows = screen_text(app)
    assert any(READY_HINT in row for row in rows), rows
    for entry in ("robot", "path", "object", "in sight", "obstacle", "open door",
                  "closed door", "you"):
        assert any(f"■ {entry}" in row for row in rows), (entry, rows[-6:])


async def test_reset_with_a_world_file_broken_since_the_start_says_so_and_keeps_going(
    tmp_path: Path,
) -> None:
    """/reset reloads the world file; one edited into bad YAML meanwhile is reported in
    words and the app goes on, with no traceback."""
    from diagbt_tui.tui.app import make_app

    world_file = tmp_path / "flat.yaml"
    world_file.write_text((GUIDE.parents[1] / "worlds" / "apartment.yaml").read_text())
    app = make_app(world=str(world_file), skills_dir=tmp_path / "skills",
                   transcript_path=tmp_path / "t.yaml")
    async with app.run_test(size=SMALL) as pilot:
        await settle(pilot)
        world = app.world
        world_file.write_text("rooms: [unclosed\n")
        await say(pilot, "/reset")
        assert app.is_running and app.world is world and app.model_state == "ready"
        errors = [t for t in _turns(app, "error") if "could not start again" in t]
        assert errors and str(world_file) in errors[0], _turns(app, "note")
        await say(pilot, "go to the kitchen")
        assert "go_to(kitchen)" in " ".join(screen_text(app))


async def test_a_robot_that_could_not_start_says_so_instead_of_loading_for_ever(
    tmp_path: Path,
) -> None:
    """With no world the model never loads: the prompt kept saying "loading the
    model...", an instruction got no answer at all, and /skills said "still loading"."""
    from diagbt_tui.tui.app import make_app
    from diagbt_tui.tui.chat import LOADING_HINT

    app = make_app(world=str(tmp_path / "missing.yaml"), skills_dir=tmp_path / "skills",
                   transcript_path=tmp_path / "t.yaml")
    async with app.run_test(size=SMALL) as pilot:
        await settle(pilot)
        assert app.model_state == "failed"
        assert app.chat.prompt.placeholder != LOADING_HINT
        await say(pilot, "go to the kitchen")
        await say(pilot, "/skills")
        errors = _turns(app, "error")
    assert any("could not start" in t for t in errors), errors
    assert not any("still loading" in t for t in errors), errors


async def test_a_narrow_status_bar_gives_up_facts_before_the_help_key(
    app: DiagbtApp,
) -> None:
    """At 60 columns the bar keeps the help key hint and gives up facts ("skills 23")."""
    async with app.run_test(size=(60, 20)) as pilot:
        await settle(pilot)
        bar = screen_text(app)[-1]
        assert "F1 help" in bar and "sim 00:00.0" in bar and "holding nothing" in bar, bar
        await pilot.resize_terminal(40, 12)
        await pilot.pause()
        bar = screen_text(app)[-1]
    assert "F1 help" in bar and "sim 00:00.0" in bar, bar


async def test_a_question_shows_its_last_option(app: DiagbtApp) -> None:
    """The chat scrolled to its end before a question's options were laid out, so the
    last option ("2. the blue mug") was below the fold."""
    async with app.run_test(size=(60, 18)) as pilot:  # the question just overflows
        await say(pilot, "pick up the mug")
        rows = screen_text(app)
    assert any("2. the blue mug" in row for row in rows), "\n".join(rows)


async def test_a_wrapped_option_hangs_under_its_text_not_its_number() -> None:
    from textual.app import App, ComposeResult

    from diagbt_tui.tui.chat import ChatPane

    class Host(App[None]):
        def compose(self) -> ComposeResult:
            yield ChatPane(id="chat")

    host = Host()
    async with host.run_test(size=(30, 16)) as pilot:
        host.query_one(ChatPane).add_robot("Which one?", "question",
                                           ("the red mug on the kitchen table", "no"))
        await pilot.pause()
        await pilot.pause()
        rows = screen_text(host)
    first = next(i for i, row in enumerate(rows) if "1. the red" in row)
    text_column = rows[first].index("the red")
    assert rows[first + 1][text_column - 1] == " ", rows[first:first + 2]
    assert rows[first + 1][text_column:].strip(), rows[first:first + 2]


async def test_a_selected_step_cut_short_by_a_narrow_plan_is_named_in_full(
    app: DiagbtApp,
) -> None:
    """At 80 columns the plan row reads "go_to(bedr…"; selecting it now names the
    whole step above why it is there. The `…` stays the row's last shown cell when
    the plan's scrollbar comes, never hidden under it with a letter after it."""
    async with app.run_test(size=SMALL) as pilot:
        await say(pilot, "go to the bedroom and avoid obstacles if you encounter them")
        tree = app.tree_pane.bt_tree
        node = next(n for n in app.tree_pane._tree_nodes.values()
                    if n.label.plain.endswith("go_to(bedroom_door)"))
        await pilot.press("tab")
        tree.move_cursor(node)
        for _ in range(3):  # the why text grows, then the plan's scrollbar comes
            await pilot.pause()
        plan, why = region_text(app, tree), region_text(app, app.tree_pane._why)
    assert re.search(r"go_to\(bedr\w*…(\s|$)", plan), plan
    assert "go_to(bedroom_door)" not in plan, plan
    assert "go_to(bedroom_door)" in why.replace(" ", ""), why


async def test_at_80x24_a_robot_turn_uses_nearly_the_whole_chat_width(
    app: DiagbtApp,
) -> None:
    """Its 4-column offset left a question 14 characters a line in the 24-column chat."""
    async with app.run_test(size=SMALL) as pilot:
        await say(pilot, "pick up the mug")
        shown = app.chat.turns.scrollable_content_region.width
        question = app.query_one(".turn.robot.question")
        user = app.query_one(".turn.user")
    assert question.outer_size.width >= shown - 1, (question.outer_size, shown)
    assert user.outer_size.width >= shown - 2, (user.outer_size, shown)


async def test_at_80x24_what_the_robot_sees_is_never_cut_mid_list(app: DiagbtApp) -> None:
    """In the kitchen the two-line sight line stopped at "pot, red mug," and the spoon
    was never named: now what does not fit is counted ("and 1 more")."""
    async with app.run_test(size=SMALL) as pilot:
        await say(pilot, "go to the kitchen")
        await run_until_idle(pilot)
        view = app.world.view()
        visible = set(view.visible)
        names = [name for oid, name, _, _ in view.objects if oid in visible]
        seen = region_text(app, app.seen)
    assert len(names) >= 6, names  # enough to overflow two lines of 28 cells
    more = re.search(r"and (\d+) more$", seen)
    shown = [name for name in names if name in seen]
    assert len(shown) + (int(more.group(1)) if more else 0) == len(names), seen
    assert not seen.endswith(","), seen


async def test_a_question_stays_in_sight_when_the_terminal_gets_smaller(
    app: DiagbtApp,
) -> None:
    """Read to its end, the chat stayed at the same line when the window shrank: at
    40x15 the last option ("2. the blue mug") went below the fold."""
    async with app.run_test(size=SMALL) as pilot:
        await say(pilot, "pick up the mug")
        assert any("2. the blue mug" in row for row in screen_text(app))
        await pilot.resize_terminal(40, 15)
        await pilot.pause()
        await pilot.pause()
        rows = screen_text(app)
    assert any("2. the blue mug" in row for row in rows), "\n".join(rows)


async def test_a_bare_slash_lists_the_commands_and_a_bare_speed_says_the_speed(
    app: DiagbtApp,
) -> None:
    """"/" answered "✘ unknown command / (known: ...)" and "/speed" alone "needs a
    positive number": a person trying what there is got told off twice."""
    async with app.run_test(size=SMALL) as pilot:
        await say(pilot, "/")
        await say(pilot, "/speed")
        notes = _turns(app, "note")
        errors = _turns(app, "error")
    assert not errors, errors
    assert any(all(f"/{name}" in note for name in COMMANDS) for note in notes), notes
    assert any("speed 1x" in note and "/speed 2" in note for note in notes), notes


async def test_the_prompt_takes_the_focus_when_the_focused_plan_is_hidden(
    app: DiagbtApp,
) -> None:
    """Below 48 columns the plan goes; with the focus on it nothing had the focus any
    more: enter and the arrows did nothing and no cursor showed."""
    async with app.run_test(size=SMALL) as pilot:
        await say(pilot, "go to the kitchen")
        await pilot.press("tab")
        assert app.focused is app.tree_pane.bt_tree
        await pilot.resize_terminal(40, 15)
        await pilot.pause()
        await pilot.pause()
        assert app.focused is app.chat.prompt, app.focused


async def test_a_taught_skill_runs_step_by_step_in_the_plan(app: DiagbtApp) -> None:
    """A taught skill, "find(phone)", shows its steps as rows of the plan, and selecting
    one says it is a step of the skill, not something the robot added."""
    async with app.run_test(size=(120, 40)) as pilot:
        for words in ("find my phone", "go to each room and look for it", "done", "yes"):
            await say(pilot, words)
        app.advance(2.0)
        await pilot.pause()
        pane, tree = app.tree_pane, app.tree_pane.bt_tree
        running = [n for n in pane._tree_nodes.values() if n.label.plain.startswith("▶ ● go_to")]
        assert running and pane.skill_of(running[0].data) is not None
        await pilot.press("tab")
        tree.move_cursor(running[0])
        await pilot.pause()
        why = region_text(app, pane._why)
    assert "a step of the skill find" in why, why


async def test_the_status_bar_says_thinking_while_an_instruction_is_understood(
    app: DiagbtApp,
) -> None:
    """"find my phone" took 0.7 s to understand with nothing on screen: the app looked
    stuck. The bar says "thinking…" from the moment the words go to the robot."""
    async with app.run_test(size=(80, 24)) as pilot:
        await settle(pilot)
        assert "thinking" not in str(app.status_bar.render())
        app.submit("find my phone")
        assert "thinking…" in str(app.status_bar.render())
        await settle(pilot)
        bar = str(app.status_bar.render())
    assert "thinking" not in bar and "F1 help" in bar, bar
