"""The app's keys and slash commands: the same actions either way.

`Actions` is a part the app holds (`app.actions`); the app's Textual handlers
(`action_*`, `on_node_chosen`, `on_speed_change`) are one-line calls of it. Every action
only calls the session or the clock and reports in the chat, e.g. `actions.pause()`
pauses the clock and says "paused".
"""

from __future__ import annotations

import math
from collections.abc import Callable
from pathlib import Path
from typing import Any, Protocol

from textual.screen import Screen

from diagbt_tui.errors import DiagbtError
from diagbt_tui.tui import session_port as port
from diagbt_tui.tui.chat import ChatPane
from diagbt_tui.tui.clock import SPEEDS, SimClock
from diagbt_tui.tui.help_screen import HelpScreen, QuitScreen
from diagbt_tui.tui.slash import COMMANDS, command_list, unknown_message
from diagbt_tui.tui.tree_pane import TreePane


class ActionHost(Protocol):
    """What the actions use of the app: its session, clock and panes, what it knows of
    the transcript and the model, its screens, and a few of its doings."""

    session: Any
    clock: SimClock
    chat: ChatPane
    tree_pane: TreePane
    transcript_path: Path | None
    unsaved: bool
    model_state: str
    world_name: str

    @property
    def screen(self) -> Screen[object]: ...

    def push_screen(self, screen: Screen[Any],
                    callback: Callable[[Any], None] | None = None) -> object: ...

    def exit(self, result: int) -> None: ...

    def note(self, text: str, kind: str = "note") -> None: ...

    def refresh_tree(self) -> None: ...

    def submit(self, text: str) -> None: ...

    def reset(self, world: str | None = None) -> None: ...


class Actions:
    """Keys (BINDINGS in the app) and `/commands`, acting on `app`."""

    def __init__(self, app: ActionHost) -> None:
        self.app = app

    def node_chosen(self, node_id: str) -> None:
        if self.app.session is None:
            return
        skill = self.app.tree_pane.skill_of(node_id)
        if skill is not None:  # the session records why for the plan's own nodes only
            why = f"a step of the skill {skill.name} (/show {skill.name} shows it whole)"
        else:
            why = port.explain(self.app.session, node_id)
        self.app.tree_pane.explain(why, node_id)

    def speed_change(self, direction: int) -> None:
        self.faster() if direction > 0 else self.slower()

    def pause(self) -> None:
        clock = self.app.clock
        clock.paused = not clock.paused
        self.app.note("paused" if clock.paused else f"running at {clock.speed:g}x")
        self.app.refresh_tree()

    def faster(self) -> None:
        self.app.clock.faster()
        self.app.refresh_tree()

    def slower(self) -> None:
        self.app.clock.slower()
        self.app.refresh_tree()

    def save(self, path: str = "") -> None:
        if self.app.session is None:  # nothing to do, not a failure
            self.app.note("nothing to save yet")
            return
        default = port.default_transcript_path()
        target = _full(Path(path) if path else self.app.transcript_path or default)
        try:
            port.check_folder(target, default)
            port.save_transcript(self.app.session, target)
        except (DiagbtError, OSError) as err:
            self.app.note(f"could not save the transcript to {target}: {_reason(err)}", "error")
            return
        self.app.transcript_path, self.app.unsaved = target, False
        self.app.note(f"transcript saved to {target}")

    def export(self, path: str = "") -> None:
        if self.app.session is None:
            self._say_not_ready()
            return
        default = port.default_export_path()
        target = _full(Path(path) if path else default)
        try:
            port.check_folder(target, default)
            if not port.learned_count(self.app.session):  # nothing to do, not a failure
                self.app.note("no learned skills yet to export: teach the robot one first")
                return
            count = port.export_skills(self.app.session, target)
        except (DiagbtError, OSError) as err:
            self.app.note(f"could not export to {target}: {_reason(err)}", "error")
            return
        self.app.note(f"{count} learned skill(s) exported to {target} (BT.CPP XML for Groot2)")

    def undo(self) -> None:
        """The same as saying "undo": the session reverts its last edit."""
        self.app.submit("undo")

    def help(self) -> None:
        if not isinstance(self.app.screen, HelpScreen):
            self.app.push_screen(HelpScreen())

    def help_quit(self) -> None:
        """ctrl+c copies selected text; pressed with nothing selected, the user most
        likely wanted to quit (Textual's own hint looks for an action named "quit")."""
        self.app.note("ctrl+q quits (ctrl+c only copies selected text)")

    def focus_prompt(self) -> None:
        """escape: back to the input line from the plan or the chat history."""
        self.app.chat.prompt.focus()

    def quit_app(self) -> None:
        """Quit; with an unsaved transcript ask once (ctrl+q again while asked quits)."""
        if not self.app.unsaved or isinstance(self.app.screen, QuitScreen):
            self.app.exit(0)
            return

        def answered(quit_: bool | None) -> None:
            if quit_:
                self.app.exit(0)

        self.app.push_screen(QuitScreen(), answered)

    def run_slash(self, name: str, argument: str) -> None:
        """The slash commands: the same actions as the keys, plus a few look-ups."""
        simple = {"help": self.help, "pause": self.pause,
                  "undo": self.undo, "quit": self.quit_app}
        if not name:
            self.app.note(command_list())
        elif name in simple:
            simple[name]()
        elif name == "save":
            self.save(argument)
        elif name == "export":
            self.export(argument)
        elif name == "speed":
            self._slash_speed(argument)
        elif name == "reset":
            self.app.reset()
        elif name == "world":
            self._slash_world(argument)
        elif name in ("skills", "show") and self.app.session is None:
            self._say_not_ready()
        elif name in ("skills", "show"):
            shown = port.describe_skills(self.app.session, argument or None, name == "show")
            self.app.note(shown)
        elif name in COMMANDS:
            self.app.note(f"/{name} is not available here", "error")
        else:
            self.app.note(unknown_message(name), "error")

    def _slash_world(self, argument: str) -> None:
        """`/world office`: start again there; `/world` alone: which world, which others."""
        if not argument:
            from diagbt_tui.paths import worlds_dir

            shipped = ", ".join(sorted(p.stem for p in worlds_dir().glob("*.yaml")))
            self.app.note(f"world {self.app.world_name}: /world NAME starts again in another "
                          f"(shipped: {shipped})")
            return
        self.app.reset(world=argument)

    def _say_not_ready(self) -> None:
        """Why there are no skills to show yet: still loading (news), or never going to
        load (a failure, marked so)."""
        if self.app.model_state == "failed":
            self.app.note("the skills did not load: the robot could not start (why is above)",
                          "error")
        else:
            self.app.note("the skills are still loading")

    def _slash_speed(self, argument: str) -> None:
        if not argument:  # a question, not a mistake
            self.app.note(f"speed {self.app.clock.speed:g}x: /speed 2 sets it "
                          f"({SPEEDS[0]:g} to {SPEEDS[-1]:g})")
            return
        try:
            speed = float(argument)
        except ValueError:
            speed = 0.0
        if not (math.isfinite(speed) and speed > 0):  # "nan" set the speed to nan
            self.app.note("/speed needs a positive number, e.g. /speed 2", "error")
            return
        got = self.app.clock.set_speed(speed)
        bound = " (the fastest)" if got < speed else " (the slowest)" if got > speed else ""
        self.app.note(f"speed {got:g}x{bound}")
        self.app.refresh_tree()


def _full(path: Path) -> Path:
    """`path` as the user can find it again: absolute, `~` expanded."""
    return path.expanduser().absolute()


def _reason(err: Exception) -> str:
    """An error in a few words for the chat: "No such file or directory", no temp-file names."""
    if isinstance(err, OSError) and err.strerror:
        return err.strerror
    return str(err)
