"""The help screen (F1) and the one question asked when quitting unsaved."""

from __future__ import annotations

from rich.text import Text
from textual.app import ComposeResult
from textual.binding import Binding
from textual.containers import Horizontal, Vertical
from textual.screen import ModalScreen
from textual.widgets import Button, Static

HELP_TEXT = """\
Talk to the robot in plain English in the chat on the left. The tree it
will run appears in the middle; the apartment on the right shows it driving.

Examples
  go to the kitchen and get a bowl
  go to the bedroom and avoid obstacles if you encounter them
  find my phone                (it will ask you to teach it)
  then bring it to me          (while it runs: an edit of the running tree)
  no, the blue one  ·  first open the door  ·  stop  ·  undo

Answer a question by typing, by its number, or by clicking an option.

Keys
  ctrl+p  pause / resume        +  /  -   faster / slower
  ctrl+s  save the transcript   ctrl+e    export learned skills (BT.CPP XML)
  ctrl+z  undo the last edit    F1        this help
  ctrl+q  quit                  tab       move between panes

Commands
  /help            this help          /skills        the skills it knows
  /show NAME       one skill's tree   /export        learned skills to XML
  /save [FILE]     save transcript    /reset         start the world again
  /speed N         sim speed          /pause         pause / resume
"""


class HelpScreen(ModalScreen[None]):
    """Keys, commands and example sentences; any of escape / F1 / q closes it."""

    BINDINGS = [
        Binding("escape,f1,q", "close", "close"),
    ]

    def compose(self) -> ComposeResult:
        with Vertical(id="help-box"):
            yield Static(Text("diagbt: help", style="bold"), id="help-title")
            yield Static(Text(HELP_TEXT), id="help-text")
            yield Static(Text("escape or F1 to close", style="dim"))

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
