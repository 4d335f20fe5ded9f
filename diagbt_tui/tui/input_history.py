"""What the user typed before, recalled with Up and Down and kept across runs.

Plain data (no Textual): the input line asks it for the previous or next entry and
tells it what was sent. The file holds one message a line, oldest first; it is
appended to as messages are sent and trimmed to `LIMIT` lines when read. A file that
cannot be read or written only costs the history, never the message.

    history = InputHistory.load(Path("history.txt"))
    history.add("go to the kitchen")
    history.back("half typed")   # "go to the kitchen"
    history.forward()            # "half typed"
"""

from __future__ import annotations

import logging
from dataclasses import dataclass, field
from pathlib import Path

from diagbt_tui.atomic import atomic_write_text

log = logging.getLogger(__name__)

LIMIT = 1000  # messages kept


@dataclass
class InputHistory:
    """The messages sent, oldest first, and where Up/Down browsing stands."""

    entries: list[str] = field(default_factory=list)
    path: Path | None = None
    _at: int | None = None  # index being shown, None when not browsing
    _draft: str = ""  # what was being typed when browsing began

    @classmethod
    def load(cls, path: Path) -> InputHistory:
        """The history kept in `path` ([] when it does not exist or cannot be read)."""
        try:
            lines = path.read_text(encoding="utf-8", errors="replace").splitlines()
        except OSError:
            lines = []
        entries = [line for line in lines if line.strip()]
        history = cls(entries[-LIMIT:], path)
        if len(entries) > LIMIT:
            history._rewrite()
        return history

    def add(self, text: str) -> None:
        """A message was sent: remember it (not twice in a row) and stop browsing."""
        self._at, self._draft = None, ""
        text = " ".join(text.split())  # one line in the file
        if not text or (self.entries and self.entries[-1] == text):
            return
        self.entries.append(text)
        if self.path is None:
            return
        try:
            self.path.parent.mkdir(parents=True, exist_ok=True)
            with self.path.open("a", encoding="utf-8") as handle:
                handle.write(text + "\n")
        except OSError as err:
            log.info("cannot keep the input history in %s: %s", self.path, err)

    def back(self, current: str) -> str | None:
        """The entry before the one shown (Up); None when there is nothing earlier.
        `current` is what the input line holds, given back by `forward` at the end."""
        if not self.entries:
            return None
        if self._at is None:
            self._at, self._draft = len(self.entries), current
        if self._at == 0:
            return self.entries[0]
        self._at -= 1
        return self.entries[self._at]

    def forward(self) -> str | None:
        """The entry after the one shown (Down); past the newest, what was being
        typed; None when not browsing."""
        if self._at is None:
            return None
        self._at += 1
        if self._at >= len(self.entries):
            self._at = None
            return self._draft
        return self.entries[self._at]

    def _rewrite(self) -> None:
        assert self.path is not None
        try:
            atomic_write_text(self.path, "".join(e + "\n" for e in self.entries))
        except OSError as err:
            log.info("cannot trim the input history in %s: %s", self.path, err)
