"""The app's keys and slash commands: the same actions either way.

A mixin of `DiagbtApp` (kept apart so app.py stays about wiring); every action only
calls the session or the clock and reports in the chat.
"""

from __future__ import annotations

import math
from pathlib import Path
from typing import TYPE_CHECKING, Any

from diagbt_tui.errors import DiagbtError
from diagbt_tui.tui import session_port as port
from diagbt_tui.tui.clock import SPEEDS
from diagbt_tui.tui.help_screen import HelpScreen, QuitScreen
from diagbt_tui.tui.messages import NodeChosen, SpeedChange
from diagbt_tui.tui.slash import COMMANDS, command_list, unknown_message

if TYPE_CHECKING:
    from textual.app import App

    _AppBase = App[int]
else:
    _AppBase = object


class ActionsMixin(_AppBase):
    """Keys (BINDINGS in the app) and `/commands`, for `DiagbtApp`."""

    session: Any
    clock: Any
    chat: Any
    tree_pane: Any
    transcript_path: Path | None
    unsaved: bool
    model_state: str
    world_name: str

    if TYPE_CHECKING:  # provided by DiagbtApp

        def note(self, text: str, kind: str = "note") -> None: ...
        def refresh_tree(self) -> None: ...
        def submit(self, text: str) -> None: ...
        def reset(self, world: str | None = None) -> None: ...

    def on_node_chosen(self, message: NodeChosen) -> None:
        if self.session is None:
            return
        skill = self.tree_pane.skill_of(message.node_id)
        if skill is not None:  # the session records why for the plan's own nodes only
            why = f"a step of the skill {skill.name} (/show {skill.name} shows it whole)"
        else:
            why = port.explain(self.session, message.node_id)
        self.tree_pane.explain(why, message.node_id)

    def on_speed_change(self, message: SpeedChange) -> None:
        self.action_faster() if message.direction > 0 else self.action_slower()

    def action_pause(self) -> None:
        self.clock.paused = not self.clock.paused
        self.note("paused" if self.clock.paused else f"running at {self.clock.speed:g}x")
        self.refresh_tree()

    def action_faster(self) -> None:
        self.clock.faster()
        self.refresh_tree()

    def action_slower(self) -> None:
        self.clock.slower()
        self.refresh_tree()

    def action_save(self, path: str = "") -> None:
        if self.session is None:  # nothing to do, not a failure
            self.note("nothing to save yet")
            return
        default = port.default_transcript_path()
        target = _full(Path(path) if path else self.transcript_path or default)
        try:
            port.check_folder(target, default)
            port.save_transcript(self.session, target)
        except (DiagbtError, OSError) as err:
            self.note(f"could not save the transcript to {target}: {_reason(err)}", "error")
            return
        self.transcript_path, self.unsaved = target, False
        self.note(f"transcript saved to {target}")

    def action_export(self, path: str = "") -> None:
        if self.session is None:
            self._say_not_ready()
            return
        default = port.default_export_path()
        target = _full(Path(path) if path else default)
        try:
            port.check_folder(target, default)
            if not port.learned_count(self.session):  # nothing to do, not a failure
                self.note("no learned skills yet to export: teach the robot one first")
                return
            count = port.export_skills(self.session, target)
        except (DiagbtError, OSError) as err:
            self.note(f"could not export to {target}: {_reason(err)}", "error")
            return
        self.note(f"{count} learned skill(s) exported to {target} (BT.CPP XML for Groot2)")

    def action_undo(self) -> None:
        """The same as saying "undo": the session reverts its last edit."""
        self.submit("undo")

    def action_help(self) -> None:
        if not isinstance(self.screen, HelpScreen):
            self.push_screen(HelpScreen())

    def action_help_quit(self) -> None:
        """ctrl+c copies selected text; pressed with nothing selected, the user most
        likely wanted to quit (Textual's own hint looks for an action named "quit")."""
        self.note("ctrl+q quits (ctrl+c only copies selected text)")

    def action_focus_prompt(self) -> None:
        """escape: back to the input line from the plan or the chat history."""
        self.chat.prompt.focus()

    def action_quit_app(self) -> None:
        """Quit; with an unsaved transcript ask once (ctrl+q again while asked quits)."""
        if not self.unsaved or isinstance(self.screen, QuitScreen):
            self.exit(0)
            return

        def answered(quit_: bool | None) -> None:
            if quit_:
                self.exit(0)

        self.push_screen(QuitScreen(), answered)

    def run_slash(self, name: str, argument: str) -> None:
        """The slash commands: the same actions as the keys, plus a few look-ups."""
        simple = {"help": self.action_help, "pause": self.action_pause,
                  "undo": self.action_undo, "quit": self.action_quit_app}
        if not name:
            self.note(command_list())
        elif name in simple:
            simple[name]()
        elif name == "save":
            self.action_save(argument)
        elif name == "export":
            self.action_export(argument)
        elif name == "speed":
            self._slash_speed(argument)
        elif name == "reset":
            self.reset()
        elif name == "world":
            self._slash_world(argument)
        elif name in ("skills", "show") and self.session is None:
            self._say_not_ready()
        elif name in ("skills", "show"):
            self.note(port.describe_skills(self.session, argument or None, name == "show"))
        elif name in COMMANDS:
            self.note(f"/{name} is not available here", "error")
        else:
            self.note(unknown_message(name), "error")

    def _slash_world(self, argument: str) -> None:
        """`/world office`: start again there; `/world` alone: which world, which others."""
        if not argument:
            from diagbt_tui.paths import worlds_dir

            shipped = ", ".join(sorted(p.stem for p in worlds_dir().glob("*.yaml")))
            self.note(f"world {self.world_name}: /world NAME starts again in another "
                      f"(shipped: {shipped})")
            return
        self.reset(world=argument)

    def _say_not_ready(self) -> None:
        """Why there are no skills to show yet: still loading (news), or never going to
        load (a failure, marked so)."""
        if self.model_state == "failed":
            self.note("the skills did not load: the robot could not start (why is above)",
                      "error")
        else:
            self.note("the skills are still loading")

    def _slash_speed(self, argument: str) -> None:
        if not argument:  # a question, not a mistake
            self.note(f"speed {self.clock.speed:g}x: /speed 2 sets it "
                      f"({SPEEDS[0]:g} to {SPEEDS[-1]:g})")
            return
        try:
            speed = float(argument)
        except ValueError:
            speed = 0.0
        if not (math.isfinite(speed) and speed > 0):  # "nan" set the speed to nan
            self.note("/speed needs a positive number, e.g. /speed 2", "error")
            return
        got = self.clock.set_speed(speed)
        bound = " (the fastest)" if got < speed else " (the slowest)" if got > speed else ""
        self.note(f"speed {got:g}x{bound}")
        self.refresh_tree()


def _full(path: Path) -> Path:
    """`path` as the user can find it again: absolute, `~` expanded."""
    return path.expanduser().absolute()


def _reason(err: Exception) -> str:
    """An error in a few words for the chat: "No such file or directory", no temp-file names."""
    if isinstance(err, OSError) and err.strerror:
        return err.strerror
    return str(err)
