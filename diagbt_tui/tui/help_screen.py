"""The help screen (F1) and the one question asked when quitting unsaved."""

from __future__ import annotations

from rich.text import Text
from textual.app import ComposeResult
from textual.binding import Binding
from textual.containers import Horizontal, Vertical, VerticalScroll
from textual.screen import ModalScreen
from textual.widgets import Button, Static

from diagbt_tui.tui.slash import COMMANDS

#: Every line is at most 72 cells: the box at 80 columns holds 73 beside its scrollbar,
#: so no line wraps mid-phrase.
INTRO = """\
Talk to the robot in plain English in the chat on the left. The tree it
will run appears in the middle; the apartment on the right shows it
driving.

Examples
  go to the kitchen and get a bowl
  go to the bedroom and avoid obstacles if you encounter them
  find my phone            (it asks you to teach it)
  then bring it to me      (said while it runs: changes the running plan)
  no, the blue one  ·  first open the door  ·  stop  ·  undo

Answer a question by typing, by its number, or by clicking an option.

In the plan: ▶ running  ✔ done  ✘ failed  · not run yet  ✎ your edit

Keys
  ctrl+p  pause / resume          + / -   faster / slower (empty input)
  ctrl+s  save the transcript     ctrl+e  export learned skills (XML)
  ctrl+z  undo the last edit      F1      this help
  ctrl+q  quit                    tab     move between panes
  escape  back to the input line  ctrl+c  copy selected text
"""


def help_text() -> Text:
    """The help; its commands are read from `slash.COMMANDS`, so the list cannot fall
    behind what `/name` actually does."""
    lines = [INTRO, "Commands"]
    for name, (hint, what) in COMMANDS.items():
        lines.append(f"  {f'/{name} {hint}'.rstrip():<16} {what}")
    return Text("\n".join(lines))


class HelpScreen(ModalScreen[None]):
    """Keys, commands and example sentences; any of escape / F1 / q closes it.
    It scrolls (arrows, page keys, wheel) when the terminal is shorter than the help."""

    BINDINGS = [
        Binding("escape,f1,q", "close", "close"),
    ]

    def compose(self) -> ComposeResult:
        with VerticalScroll(id="help-box"):
            yield Static(Text("diagbt: help", style="bold"), id="help-title")
            yield Static(help_text(), id="help-text")
            yield Static(Text("escape or F1 to close", style="dim"), id="help-close")

    def on_mount(self) -> None:
        self.query_one("#help-box").focus()

    def action_close(self) -> None:
        self.dismiss(None)


class QuitScreen(ModalScreen[bool]):
    """Asked once when the transcript is unsaved: quit anyway?"""

    BINDINGS = [
        Binding("y", "answer(True)", "quit"),
        Binding("n,escape", "answer(False)", "stay"),
    ]

    def compose(self) -> ComposeResult:
        with Vertical(id="quit-box"):
            yield Static(
                Text("The transcript is not saved (ctrl+s saves it). Quit anyway?"),
                id="quit-question",
            )
            with Horizontal(id="quit-buttons"):
                yield Button("Quit (y)", id="quit-yes", variant="error")
                yield Button("Stay (n)", id="quit-no", variant="primary")

    def on_button_pressed(self, event: Button.Pressed) -> None:
        self.dismiss(event.button.id == "quit-yes")

    def action_answer(self, quit_: bool) -> None:
        self.dismiss(quit_)
