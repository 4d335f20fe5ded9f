"""The status bar: sim time and speed, battery, gripper, skills, model state, keys."""

from __future__ import annotations

from dataclasses import dataclass

from rich.text import Text
from textual.widgets import Static

KEY_HINTS = "^p pause  +/- speed  ^s save  ^e export  ^z undo  F1 help  ^q quit"
#: What a narrower bar keeps of the key hints, widest first: the quit key goes last.
SHORT_HINTS = ("F1 help  ^q quit", "^q quit")
GAP = "   "  # between the facts and the key hints


@dataclass(frozen=True)
class StatusInfo:
    """Everything the bar shows; the app builds one per tree tick."""

    sim_seconds: float = 0.0
    speed: float = 1.0
    paused: bool = False
    battery: float | None = None
    holding: str | None = None
    skills: int | None = None
    model: str = "loading"
    thinking: bool = False  # an instruction is being understood (the world waits)


class StatusBar(Static):
    """One line; it re-renders only when what it shows changed."""

    def __init__(self, *, id: str | None = None) -> None:
        super().__init__(id=id)
        self._info: StatusInfo | None = None

    def show(self, info: StatusInfo) -> None:
        if info == self._info:
            return
        self._info = info
        self.update(render_status(info, self.size.width))

    def on_resize(self) -> None:
        if self._info is not None:
            self.update(render_status(self._info, self.size.width))


#: What a narrower bar leaves out, in turn, before the help key would go: the sim clock
#: and a model that is not ready (loading, failed) stay longest.
DROPPED = ("model", "skills", "battery", "holding")
#: Then, should it still not fit, these go from the end, and the clock is cut last.
LAST = ("model", "thinking")
MIN_FACTS = 12  # cells of facts worth showing beside the keys (" sim 02:05.3")


def render_status(info: StatusInfo, width: int = 160) -> Text:
    """The bar's text, at most `width` cells (0: unbounded). When the terminal is
    narrow the key hints shrink to the help and quit keys, the facts go one by one
    (`DROPPED`, then `LAST`), and only then is the clock cut: never the keys, so
    `^q quit` shows down to 8 columns.

        render_status(StatusInfo(), 40).plain   # ' sim 00:00.0 1x   F1 help  ^q quit'
    """
    parts = _facts(info)
    if not width or _joined(parts).cell_len + len(GAP) + len(KEY_HINTS) <= width:
        return _joined(parts).append(f"{GAP}{KEY_HINTS}", style="dim")
    for hints in SHORT_HINTS:
        room = width - len(GAP) - len(hints)
        if room >= MIN_FACTS:
            text = _fitted(parts, info, room)
            return text.append(f"{GAP}{hints}", style="dim")
    text = Text(f" {SHORT_HINTS[-1]}", style="dim")
    text.truncate(width)
    return text


def _fitted(parts: dict[str, Text], info: StatusInfo, room: int) -> Text:
    """The facts in at most `room` cells: whole facts left out first, the clock cut last."""
    parts = dict(parts)
    order = [k for k in DROPPED if k != "model" or info.model == "ready"] + list(LAST)
    for key in order:
        if _joined(parts).cell_len <= room:
            break
        parts.pop(key, None)
    text = _joined(parts)
    text.truncate(room, overflow="ellipsis")
    return text


def _joined(parts: dict[str, Text]) -> Text:
    return Text().join(parts.values()) if parts else Text()


def _facts(info: StatusInfo) -> dict[str, Text]:
    """Each fact the bar can show, by name, in the order shown."""
    minutes, seconds = divmod(info.sim_seconds, 60.0)
    clock = f"{int(minutes):02d}:{seconds:04.1f}"
    speed = "paused" if info.paused else f"{info.speed:g}x"
    battery = "?" if info.battery is None else f"{info.battery:.0f}%"
    skills = "?" if info.skills is None else str(info.skills)
    parts = {"clock": Text(f" sim {clock} {speed}", style="bold")}
    if info.thinking:  # parsing can take a second: say so, or the app looks stuck
        parts["thinking"] = Text("  thinking…", style="bold yellow")
    parts["battery"] = Text(f"  battery {battery}")
    parts["holding"] = Text(f"  holding {info.holding or 'nothing'}")
    parts["skills"] = Text(f"  skills {skills}")
    model_style = "green" if info.model == "ready" else "yellow"
    if info.model.startswith("failed"):
        model_style = "bold red"
    parts["model"] = Text(f"  model {info.model}", style=model_style)
    return parts
