"""The diagbt app: chat, live behavior tree and apartment side by side.

It presents one dialogue `Session` and adds no logic of its own: text goes to
`session.say` (in a thread worker), the world steps through `session.step` on the
UI thread at 60 Hz, the tree pane reads `session.snapshot()` at 10 Hz, the map
redraws from `world.view()` at up to 30 fps. With `manual_clock=True` no timer runs
and tests call `advance(sim_seconds)`.
"""

from __future__ import annotations

import logging
import time
from collections import deque
from concurrent.futures import TimeoutError as FutureTimeout
from pathlib import Path
from typing import Any

from textual import events, work
from textual.app import App, ComposeResult
from textual.binding import Binding
from textual.containers import Horizontal, Vertical
from textual.worker import get_current_worker

from diagbt_tui import paths
from diagbt_tui.errors import DiagbtError
from diagbt_tui.tui import session_port as port
from diagbt_tui.tui.actions import Actions
from diagbt_tui.tui.chat import NOT_STARTED, WELCOME, ChatPane
from diagbt_tui.tui.clock import MAP_FPS, SIM_HZ, TREE_HZ, SimClock
from diagbt_tui.tui.input_history import InputHistory
from diagbt_tui.tui.messages import (
    MapShortForms,
    ModelLoadCompleted,
    ModelLoadFailed,
    ModelLoadStarted,
    NodeChosen,
    OptionChosen,
    SayCompleted,
    SayFailed,
    SpeedChange,
    Submitted,
)
from diagbt_tui.tui.slash import parse_slash
from diagbt_tui.tui.status_bar import StatusBar, StatusInfo
from diagbt_tui.tui.tree_pane import TreePane
from diagbt_tui.tui.world_map import Legend, SightLine, WorldMap

#: Terminal widths below which the map pane, then the plan pane, are hidden (the three
#: panes' minimum widths add up to about 70 columns).
NARROW = 72
TINY = 48
#: Below this width the chat is under 30 columns: its turns give up most of their
#: side margins (at 80 columns a robot line held 14 characters).
COMPACT = 120
LOAD_POLL_SECONDS = 0.1  # how often the load worker looks whether the app is quitting

log = logging.getLogger(__name__)


class DiagbtApp(App[int]):
    """The product: a person talks, the tree shows the plan, the map shows it happen."""

    CSS_PATH = "app.tcss"
    TITLE = "diagbt"
    ENABLE_COMMAND_PALETTE = False
    BINDINGS = [
        Binding("ctrl+p", "pause", "pause", priority=True),
        Binding("plus,equals_sign", "faster", "faster", show=False),
        Binding("minus", "slower", "slower", show=False),
        Binding("ctrl+s", "save", "save", priority=True),
        Binding("ctrl+e", "export", "export", priority=True),
        Binding("ctrl+z", "undo", "undo", priority=True),
        Binding("f1", "help", "help", priority=True),
        Binding("escape", "focus_prompt", "to the input line", show=False),
        Binding("ctrl+q", "quit_app", "quit", priority=True),
    ]

    def __init__(
        self,
        world: str = "apartment",
        skills_dir: Path | None = None,
        seed: int = 0,
        *,
        manual_clock: bool = False,
        transcript_path: Path | None = None,
    ) -> None:
        super().__init__()
        port.preload()
        self.world_name, self.skills_dir, self.seed = world, skills_dir, seed
        self.clock = SimClock(manual=manual_clock)
        self.transcript_path = transcript_path
        self.world: Any = None
        self.session: Any = None
        self.model_state = "loading"
        self.unsaved = False
        self._pending: deque[str] = deque()
        self._busy = False
        self._owed = 0.0  # sim seconds the 60 Hz timer still owes the world
        self._last_frame = time.perf_counter()
        self._spoken = 0  # how many of the world's utterances the chat has shown
        self.player: Any = None  # a replay.TranscriptPlayer when replaying visibly
        self.mount_seconds: float | None = None
        self._welcomed = False
        self._asked: tuple[str, ...] = ()  # the options of the last question shown
        self._started = time.perf_counter()
        self.history = InputHistory.load(paths.input_history_file())
        self.actions = Actions(self)

    # --- layout ------------------------------------------------------------------
    def compose(self) -> ComposeResult:
        self.chat, self.tree_pane = ChatPane(self.history, id="chat"), TreePane(id="tree")
        self.world_map, self.status_bar = WorldMap(id="map"), StatusBar(id="status")
        self.seen, self.legend = SightLine(id="seen"), Legend(id="legend")
        with Horizontal(id="panes"):
            yield self.chat
            yield self.tree_pane
            with Vertical(id="world"):
                yield self.world_map
                yield self.seen
                yield self.legend
        yield self.status_bar

    def on_resize(self, event: events.Resize) -> None:
        """Too narrow for three panes: the map goes first, then the plan (the chat, where
        the user types, always stays)."""
        self.screen.set_class(event.size.width < NARROW, "-narrow")
        self.screen.set_class(event.size.width < TINY, "-tiny")
        self.screen.set_class(event.size.width < COMPACT, "-compact")
        self.call_after_refresh(self._refocus)

    def _refocus(self) -> None:
        """A hidden pane loses the focus to nothing (enter and arrows then went
        nowhere): the input line takes it."""
        screen = self.screen
        if screen is self.screen_stack[0] and (
                self.focused is None or self.focused not in screen.focus_chain):
            self.chat.prompt.focus()

    def on_mount(self) -> None:
        chat = self.chat
        chat.border_title = "chat"
        self.tree_pane.border_title = "plan"
        self.query_one("#world").border_title = self.world_name
        if self.clock.manual:
            chat.prompt.cursor_blink = False
        chat.prompt.focus()
        try:
            self.world = port.load_world(self.world_name, self.seed)
        except (DiagbtError, ImportError) as err:
            chat.add_robot(f"could not load the world: {err}", "error")
            self.model_state = "failed"
            chat.set_failed()
        if self.world is not None:
            self._load_session()
        if not self.clock.manual:
            self.set_interval(1 / SIM_HZ, self._sim_frame)
            self.set_interval(1 / TREE_HZ, self._tree_tick)
            self.set_interval(1 / MAP_FPS, self.refresh_map)
        self.refresh_map()
        self.refresh_tree()
        self.call_after_refresh(self._first_frame)

    def _first_frame(self) -> None:
        self.mount_seconds = time.perf_counter() - self._started

    # --- the session, loaded in a worker -----------------------------------------
    @work(thread=True, exclusive=True, group="load")
    def _load_session(self) -> None:
        """Waits on a daemon thread that builds the session; quitting cancels the wait,
        so the app closes at once instead of after the model has loaded."""
        self.post_message(ModelLoadStarted())
        started = time.perf_counter()
        future = port.build_session_in_background(self.world, self.skills_dir, self.seed,
                                                  self.world_name).future
        worker = get_current_worker()
        while not worker.is_cancelled:
            try:
                session = future.result(timeout=LOAD_POLL_SECONDS)
            except FutureTimeout:
                continue
            except (DiagbtError, ImportError) as err:
                self.post_message(ModelLoadFailed(str(err)))
            except Exception as err:  # a bug: logged, shown as one line
                log.exception("loading the session failed")
                self.post_message(ModelLoadFailed(f"internal error: {err!r}"))
            else:
                self.post_message(ModelLoadCompleted(session, time.perf_counter() - started))
            return

    def on_model_load_completed(self, message: ModelLoadCompleted) -> None:
        self.session = message.session
        self.model_state = "ready"
        self.chat.set_ready(True)
        if not self._welcomed:  # above anything typed while the model loaded
            self._welcomed = True
            self.chat.add_note(WELCOME, first=True)
        self.show_replies(port.startup_replies(self.session))
        self.refresh_tree()
        self._next_instruction()

    def on_model_load_failed(self, message: ModelLoadFailed) -> None:
        self.model_state = "failed"
        self.chat.add_robot(message.error, "error")
        self.chat.set_failed()
        self.refresh_tree()

    # --- talking -----------------------------------------------------------------
    def on_key(self, event: events.Key) -> None:
        """A letter typed while the plan or the chat history has focus (after a click on
        a node, say) goes to the prompt instead of being lost."""
        prompt = self.chat.prompt
        if (event.is_printable and event.character and self.screen is self.screen_stack[0]
                and self.focused is not prompt):
            event.stop()
            prompt.focus()
            prompt.insert_text_at_cursor(event.character)

    def on_submitted(self, message: Submitted) -> None:
        self.submit(message.text)

    def on_option_chosen(self, message: OptionChosen) -> None:
        if not message.live:
            self.note("that question was already answered: say what you want instead")
            return
        self.submit(str(message.number))

    def submit(self, text: str) -> None:
        """What the user typed: a slash command, or words for the robot."""
        command = parse_slash(text)
        if command is not None:
            self.actions.run_slash(command.name, command.argument)
            return
        if self.session is not None and not self._busy:
            self.show_replies(port.pop_events(self.session))  # what it said came first
        self.chat.add_user(text)
        self.history.add(text)
        if self.session is None and self.model_state == "failed":
            self.note(NOT_STARTED, "error")
            return
        self._pending.append(text)
        if self.session is None and self.model_state == "loading":
            self.chat.add_note("(waiting for the language model...)")
        self._next_instruction()

    def _next_instruction(self) -> None:
        if self._busy or self.session is None or not self._pending:
            return
        self._busy = True
        self.status_bar.show(self._status())
        self._say(self._pending.popleft())

    @work(thread=True, exclusive=True, group="say")
    def _say(self, text: str) -> None:
        """The session parses in this thread; the world waits (no step meanwhile)."""
        try:
            replies = list(self.session.say(text))
        except DiagbtError as err:
            self.post_message(SayFailed(text, str(err)))
            return
        except Exception as err:  # a bug: logged, shown as one line
            log.exception("session.say failed")
            self.post_message(SayFailed(text, f"internal error: {err!r}"))
            return
        self.post_message(SayCompleted(text, replies))

    def on_say_completed(self, message: SayCompleted) -> None:
        self._busy = False
        self.unsaved = True
        self.show_replies(message.replies)
        self.refresh_tree()
        self.refresh_map()
        self._next_instruction()

    def on_say_failed(self, message: SayFailed) -> None:
        self._busy = False
        self.chat.add_robot(message.error, "error")
        self._next_instruction()

    def show_replies(self, replies: Any) -> None:
        chat = self.chat
        for reply in replies or ():
            view = port.read_reply(reply)
            chat.add_robot(view.text, view.kind, view.options)
            self._asked = view.options if view.kind == "question" else ()

    @property
    def busy(self) -> bool:
        """An instruction is being parsed or waits for the model."""
        return self._busy or bool(self._pending)

    # --- keys and choices: Textual looks for these names here; `actions` acts -----
    def on_node_chosen(self, message: NodeChosen) -> None:
        self.actions.node_chosen(message.node_id)

    def on_speed_change(self, message: SpeedChange) -> None:
        self.actions.speed_change(message.direction)

    def action_pause(self) -> None:
        self.actions.pause()

    def action_faster(self) -> None:
        self.actions.faster()

    def action_slower(self) -> None:
        self.actions.slower()

    def action_save(self, path: str = "") -> None:
        self.actions.save(path)

    def action_export(self, path: str = "") -> None:
        self.actions.export(path)

    def action_undo(self) -> None:
        self.actions.undo()

    def action_help(self) -> None:
        self.actions.help()

    def action_help_quit(self) -> None:
        self.actions.help_quit()

    def action_focus_prompt(self) -> None:
        self.actions.focus_prompt()

    def action_quit_app(self) -> None:
        self.actions.quit_app()

    # --- the clock ---------------------------------------------------------------
    def _sim_frame(self) -> None:
        """60 Hz: the wall time since the last frame, at the clock's speed, in whole
        1/60 s world frames (a late timer catches up; owed time carries over)."""
        now = time.perf_counter()
        wall, self._last_frame = min(now - self._last_frame, 0.25), now
        if self.session is None or self._busy or self.clock.paused:
            return
        self._owed += wall * self.clock.speed
        frames = int(self._owed * SIM_HZ + 1e-9)
        if frames:
            self._owed -= frames / SIM_HZ
            self._step(frames / SIM_HZ)

    def advance(self, sim_seconds: float) -> None:
        """Manual clock: run the session `sim_seconds` and redraw every pane."""
        if self.session is None:
            return
        self._step(sim_seconds)
        self.refresh_tree()
        self.refresh_map()

    def _step(self, sim_seconds: float) -> None:
        """Step the session; a bug in a behaviour pauses the world instead of the app."""
        try:
            self.session.step(sim_seconds)
        except Exception as err:  # a bug: logged, shown once, the clock paused
            log.exception("session.step failed")
            self.clock.paused = True
            self.note(f"the simulation stopped on an internal error: {err!r} (paused)", "error")
            return
        self.clock.sim_seconds += sim_seconds

    @property
    def sim_time(self) -> float:
        """Sim seconds so far (the world's clock when it has one)."""
        return port.sim_seconds(self.session, self.clock.sim_seconds)

    def _tree_tick(self) -> None:
        """10 Hz: what the robot said since the last tick is shown before a replayed
        transcript's next turn is typed, so each "Done." stays under its own task."""
        self.refresh_tree()
        if self.player is not None and not self.player.done:
            self.player.tick(self)
            if self.player.done:
                self.refresh_tree()
                self.note("the transcript is over: keep talking, or ctrl+q to quit")

    def refresh_tree(self) -> None:
        session = self.session
        if session is not None and not self._busy:
            self.show_replies(port.pop_events(session))
        if session is not None:
            self.tree_pane.show(
                session.tree, session.snapshot(), port.last_edit_ids(session)
            )
        self.status_bar.show(self._status())
        if self.model_state == "ready":
            self.chat.expect(port.expected_input(session, self._asked))

    def refresh_map(self) -> None:
        if self.world is None:
            return
        view = self.world.view()
        self.world_map.show(view)
        self.seen.show(view)
        said, spoken = getattr(view, "said", None), getattr(view, "spoken", 0)
        if said and spoken > self._spoken:  # "I can see the cup." twice is shown twice
            self.chat.add_robot(f'(says aloud) "{said}"', "speech")
        self._spoken = spoken

    def on_map_short_forms(self, message: MapShortForms) -> None:
        self.legend.show(message.short_forms)

    def _status(self) -> StatusInfo:
        facts = port.world_facts(self.world)
        return StatusInfo(
            sim_seconds=self.sim_time,
            speed=self.clock.speed,
            paused=self.clock.paused,
            battery=facts.get("battery"),
            holding=port.holding_name(self.world, facts),
            skills=port.skill_count(self.session),
            model=self.model_state,
            thinking=self._busy,
        )

    def reset(self, world: str | None = None) -> None:
        """A fresh world and conversation (learned skills stay: they are saved), in the
        world named `world` if given (`/world office`). A world file that does not load
        (edited since the start, or no such world) is reported, and everything stays as
        it was."""
        name = world or self.world_name
        try:
            loaded = port.load_world(name, self.seed)
        except (DiagbtError, ImportError) as err:
            self.note(f"could not start again: {err}", "error")
            return
        world_view, self.world_name = loaded, name
        self.query_one("#world").border_title = name
        self.workers.cancel_group(self, "say")
        self._pending.clear()
        self._busy = False
        self.session, self.model_state = None, "loading"
        self.clock.sim_seconds = 0.0
        self.world = world_view
        self.world_map.replan()
        self.tree_pane.show(None, None)
        self.chat.set_ready(False)
        self.note("the world and the conversation start again")
        self.refresh_map()
        self._load_session()

    def note(self, text: str, kind: str = "note") -> None:
        self.chat.add_note(text, kind)


def make_app(**kwargs: Any) -> DiagbtApp:
    """The app as tests build it: manual clock, no blinking cursor."""
    kwargs.setdefault("manual_clock", True)
    return DiagbtApp(**kwargs)

