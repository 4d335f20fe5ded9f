"""Slash commands typed in the chat: the same actions as the keys."""

from __future__ import annotations

from dataclasses import dataclass

#: command -> (argument hint, what it does); /help lists them in this order.
COMMANDS = {
    "help": ("", "keys, commands and examples"),
    "skills": ("", "the skills the robot knows"),
    "show": ("NAME", "one skill's tree"),
    "export": ("[FILE]", "learned skills as BT.CPP XML (Groot2)"),
    "save": ("[FILE]", "save the transcript"),
    "reset": ("", "start the world and the conversation again"),
    "world": ("[NAME]", "start again in another world"),
    "speed": ("N", "simulation speed (0.25 to 16)"),
    "pause": ("", "pause or resume the simulation"),
    "undo": ("", "undo the last edit"),
    "quit": ("", "quit"),
}


@dataclass(frozen=True)
class SlashCommand:
    name: str
    argument: str


def parse_slash(text: str) -> SlashCommand | None:
    """`/speed 2` -> SlashCommand("speed", "2"); None if `text` is no slash command."""
    if not text.startswith("/"):
        return None
    name, _, argument = text[1:].strip().partition(" ")
    return SlashCommand(name.lower(), argument.strip())


def command_list() -> str:
    """What a bare `/` answers: every command with its argument, in /help's order."""
    listed = ", ".join(f"/{name} {hint}".rstrip() for name, (hint, _) in COMMANDS.items())
    return f"commands: {listed} (F1 says what each does)"


def unknown_message(name: str) -> str:
    known = ", ".join(f"/{c}" for c in COMMANDS)
    return f"unknown command /{name} (known: {known})"
