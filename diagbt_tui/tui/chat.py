"""The chat pane: the conversation and the input line.

It shows turns the app hands it and reports what the user sends (`Submitted`) or
clicks (`OptionChosen`); it never talks to the session itself.
"""

from __future__ import annotations

from typing import Any

from rich.table import Table
from rich.text import Text
from textual import events
from textual.app import ComposeResult
from textual.containers import Vertical, VerticalScroll
from textual.geometry import Size
from textual.widgets import Input, Static

from diagbt_tui.tui.input_history import InputHistory
from diagbt_tui.tui.messages import OptionChosen, SpeedChange, Submitted
from diagbt_tui.tui.session_port import Expected

# Both fit the prompt of a 120-column terminal (23 cells).
LOADING_HINT = "loading the model..."
READY_HINT = "What should I do?"
FAILED_HINT = "failed to start"
#: The empty input line's hint for what the robot waits for (each fits 23 cells).
EXPECTED_HINTS = {
    Expected.INSTRUCTION: READY_HINT,
    Expected.LESSON_STEP: "the next step, or done",
    Expected.YES_NO: "yes or no",
    Expected.ONCE_OR_ALWAYS: "yes, from now on, or no",
    Expected.CHOICE: "a number, or the name",
    Expected.ANSWER: "your answer",
}
#: Said when the user talks to a robot whose world or model did not load.
NOT_STARTED = "the robot could not start (why is above, in red): ctrl+q quits"
WELCOME = ('Type what the robot should do, e.g. "go to the kitchen and get a bowl". '
           'Not sure? Ask "what can you do", or press F1 for help.')
ECHO_LIMIT = 300  # characters of a user turn shown in the chat
#: A mark before a turn of these kinds, so an error or a question stands out without
#: colour too (the same ✘ as a failed step in the plan).
TURN_MARK = {"error": "✘ ", "question": "? "}


def option_grid(number: int, text: str) -> Table:
    """`  2. the blue mug`, a wrapped option going on under its text, not its number."""
    grid = Table.grid(padding=(0, 1))
    grid.add_column(no_wrap=True)
    grid.add_column()
    grid.add_row(Text(f"  {number}."), Text(text))
    return grid


class OptionLine(Static):
    """One numbered option of a question; clicking it answers with its number.

    Once the user has said anything after the question, the option is `answered`:
    a click then reports that instead of sending a bare number as a new instruction.
    """

    def __init__(self, number: int, text: str) -> None:
        super().__init__(option_grid(number, text), classes="option")
        self.number = number
        self.option_text = text

    @property
    def answered(self) -> bool:
        return self.has_class("answered")

    def on_click(self, event: events.Click) -> None:
        event.stop()
        self.post_message(OptionChosen(self.number, self.option_text, live=not self.answered))


def join_pasted(text: str) -> str:
    """Pasted lines as one message: "go to the kitchen, open the fridge" (a line that
    ends a sentence is followed by a space only); blank lines are dropped."""
    lines = [line.strip() for line in text.splitlines() if line.strip()]
    joined = ""
    for line in lines:
        if joined:
            joined += " " if joined[-1] in ".,;:!?" else ", "
        joined += line
    return joined


class PromptInput(Input):
    """The input line; on an empty line `+` and `-` change the sim speed instead.
    A multi-line paste is kept whole (Input alone keeps only its first line). Up and
    Down show earlier messages (`InputHistory`)."""

    def __init__(self, history: InputHistory, **kwargs: Any) -> None:
        super().__init__(**kwargs)
        self.history = history

    def key_up(self, event: events.Key) -> None:
        self._recall(self.history.back(self.value), event)

    def key_down(self, event: events.Key) -> None:
        self._recall(self.history.forward(), event)

    def _recall(self, text: str | None, event: events.Key) -> None:
        event.stop()
        event.prevent_default()
        if text is not None:
            self.value = text
            self.cursor_position = len(text)

    def _on_paste(self, event: events.Paste) -> None:
        event.stop()
        event.prevent_default()  # Input's own handler would insert the first line again
        text = join_pasted(event.text)
        if not text:
            return
        if self.selection.is_empty:
            self.insert_text_at_cursor(text)
        else:
            self.replace(text, *self.selection)

    async def _on_key(self, event: events.Key) -> None:
        if not self.value and event.character in ("+", "-"):
            event.stop()
            event.prevent_default()
            self.post_message(SpeedChange(1 if event.character == "+" else -1))
            return
        await super()._on_key(event)


class History(VerticalScroll):
    """The conversation so far. Seen to its end, it stays at the end while a new turn
    grows (a question's options are laid out frames after the turn is added, and a
    single scroll to the end left the last of them below the fold) and when the
    terminal gets smaller (at 40x15 the last option went below the fold). Textual's
    `anchor()` does both but lays a short conversation out at the bottom."""

    def __init__(self, *, id: str | None = None) -> None:
        super().__init__(id=id)
        self._at_end = True  # where the last scroll left it

    def watch_virtual_size(self, old: Size, new: Size) -> None:
        shown = self.scrollable_content_region.height
        if new.height > old.height and self.scroll_y >= old.height - shown:
            self.scroll_end(animate=False)

    def watch_scroll_y(self, old: float, new: float) -> None:
        super().watch_scroll_y(old, new)
        self._at_end = new >= self.max_scroll_y

    def on_resize(self) -> None:
        if self._at_end:
            self.scroll_end(animate=False)


class ChatPane(Vertical):
    """The conversation above, the input line below (focused from the start)."""

    def __init__(self, history: InputHistory | None = None, *, id: str | None = None) -> None:
        super().__init__(id=id)
        self.turns = History(id="turns")
        # No select-all on focus: coming back to a half-typed line, a key must not erase it.
        self.prompt: Input = PromptInput(history or InputHistory(), placeholder=LOADING_HINT,
                                         id="prompt", select_on_focus=False)

    def compose(self) -> ComposeResult:
        yield self.turns
        yield self.prompt

    def set_ready(self, ready: bool) -> None:
        self.prompt.placeholder = READY_HINT if ready else LOADING_HINT

    def expect(self, expected: Expected) -> None:
        """Say in the empty input line what the robot waits for (an instruction, the
        next step of a lesson, an answer)."""
        hint = EXPECTED_HINTS[expected]
        if self.prompt.placeholder != hint:
            self.prompt.placeholder = hint

    def set_failed(self) -> None:
        """The model or the world did not load: the hint must stop saying "loading"."""
        self.prompt.placeholder = FAILED_HINT

    def add_user(self, text: str) -> None:
        """The user's turn; a huge paste is shown cut short (the robot answers the whole)."""
        if len(text) > ECHO_LIMIT:
            text = f"{text[:ECHO_LIMIT]}… ({len(text)} characters)"
        for line in self.query(OptionLine).results():
            line.add_class("answered")  # the user spoke: earlier questions are over
        self._add(Static(Text.assemble(("you › ", "bold"), text), classes="turn user"))

    def add_robot(self, text: str, kind: str = "info", options: tuple[str, ...] = ()) -> None:
        """A robot turn; a question's options become a clickable numbered list."""
        css = f"turn robot {kind}"
        body = Text.assemble((TURN_MARK.get(kind, ""), "bold"), ("robot › ", "bold"), text)
        if options:  # built whole before it is added, so scrolling to the end sees all
            lines = [OptionLine(number, option) for number, option in enumerate(options, 1)]
            self._add(Vertical(Static(body), *lines, classes=css))
        else:
            self._add(Static(body, classes=css))

    def add_note(self, text: str, kind: str = "note", *, first: bool = False) -> None:
        """A line from the app itself (saved to..., speed 2x): not a dialogue turn.
        An error note is a note too (`.turn.note.error`: red, marked ✘). `first` puts
        it above every turn so far (the welcome, when the model is ready)."""
        css = "turn note" if kind == "note" else f"turn note {kind}"
        self._add(Static(Text(TURN_MARK.get(kind, "") + text), classes=css), first=first)

    def _add(self, widget: Static | Vertical, first: bool = False) -> None:
        if first and self.turns.children:
            self.turns.mount(widget, before=0)
        else:
            self.turns.mount(widget)
        self.turns.scroll_end(animate=False)

    def on_input_submitted(self, event: Input.Submitted) -> None:
        event.stop()
        text = event.value.strip()
        event.input.clear()
        if text:
            self.post_message(Submitted(text))
