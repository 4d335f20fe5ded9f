"""Every message the app's widgets and workers post (messages up; attributes down).

A long operation has Started / Completed / Failed messages; a worker thread talks to
the UI only through these.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Any

from textual.message import Message


@dataclass
class ModelLoadStarted(Message):
    """The language model (and the session built on it) began loading in a worker."""


@dataclass
class ModelLoadCompleted(Message):
    """The session is ready: instructions can be parsed now."""

    session: Any
    seconds: float


@dataclass
class ModelLoadFailed(Message):
    """Loading failed; `error` is the one line shown to the user."""

    error: str


@dataclass
class Submitted(Message):
    """The user sent a line from the chat input (text or a slash command)."""

    text: str


@dataclass
class OptionChosen(Message):
    """The user clicked option `number` (1-based) of a question; `live` is False when
    the user has spoken since it was asked (the question is over)."""

    number: int
    text: str
    live: bool = True


@dataclass
class SayStarted(Message):
    """An instruction went to the session's parser (in a worker)."""

    text: str


@dataclass
class SayCompleted(Message):
    """The session answered `text` with `replies`."""

    text: str
    replies: list[Any]


@dataclass
class SayFailed(Message):
    """The session raised a user-facing error for `text`."""

    text: str
    error: str


@dataclass
class NodeChosen(Message):
    """The user selected tree node `node_id` (to read why it is there)."""

    node_id: str


@dataclass
class SpeedChange(Message):
    """`+` (faster, +1) or `-` (slower, -1) pressed on an empty prompt."""

    direction: int


@dataclass
class MapShortForms(Message):
    """The map now writes these short forms where a name does not fit: the legend
    says what they stand for ({"fr": "fridge"})."""

    short_forms: dict[str, str]
