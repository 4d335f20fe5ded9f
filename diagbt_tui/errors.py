"""Every error diagbt raises on purpose, in one tree.

Each carries what a person needs to fix the problem (which file, which line, which
node, which word). The CLI and the TUI turn any of them into one line of text; none
of them should ever reach a user as a traceback.
"""

from __future__ import annotations

from pathlib import Path


def printable(text: str) -> str:
    """`text` with control characters escaped (a newline as \\n, ESC as \\x1b), so a
    file name or a name read from a file stays one line and sends no terminal codes."""
    if text.isprintable():
        return text
    return "".join(c if c.isprintable() else repr(c)[1:-1] for c in text)


class DiagbtError(Exception):
    """Base of every error diagbt raises on purpose."""


class TreeSpecError(DiagbtError):
    """A behavior-tree spec is not valid (a leaf with children, an empty composite...).

    `where` names the offending node: a node id ("0.1"), a path in a document
    ("tree.children[1]"), or a short description of the node.
    """

    def __init__(self, message: str, where: str = "") -> None:
        self.message = message
        self.where = where
        super().__init__(f"{where}: {message}" if where else message)


class FileFormatError(DiagbtError):
    """A file could not be read: missing, unreadable, or malformed.

    The message is one line: path, line (when known) and what is wrong.
    """

    def __init__(self, path: str | Path, message: str, line: int | None = None) -> None:
        self.path = str(path)
        self.line = line
        self.message = message
        location = f"{self.path}:{line}" if line is not None else self.path
        super().__init__(printable(f"{location}: {message}"))


class UnknownNodeError(DiagbtError):
    """A tree names actions, conditions or subtrees nobody registered."""

    def __init__(self, names: list[str], where: str = "") -> None:
        self.names = sorted(set(names))
        self.where = where
        listed = ", ".join(self.names)
        prefix = f"{where}: " if where else ""
        super().__init__(f"{prefix}unknown node(s): {listed}")


class SkillStoreError(DiagbtError):
    """The skill memory refused an operation (a duplicate, a write that failed...)."""


class UnreadableSkillFileError(SkillStoreError):
    """A save refused because the skill's file is there but cannot be used for it (it
    cannot be read, holds another skill or no tree): the file is left as it is, so the
    skill can only be kept under another name."""


class WorldError(DiagbtError):
    """A world file or a world query is wrong (an unknown entity id, a bad layout)."""
