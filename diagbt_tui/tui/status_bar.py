"""The status bar: sim time and speed, battery, gripper, skills, model state, keys."""

from __future__ import annotations

from dataclasses import dataclass

from rich.text import Text
from textual.widgets import Static

KEY_HINTS = "^p pause  +/- speed  ^s save  ^e export  ^z undo  F1 help  ^q quit"
SHORT_HINTS = ("F1 help  ^q quit",)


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
#: and a model that is not ready (loading, failed) always stay.
DROPPED = ("model", "skills", "battery", "holding")


def render_status(info: StatusInfo, width: int = 160) -> Text:
    """The bar's text. When the terminal is narrow the key hints shrink to the help and
    quit keys, and then the facts go one by one (`DROPPED`): F1 and ^q always show."""
    if width == 0:
        return _facts(info, ()).append(f"   {KEY_HINTS}", style="dim")
    text = _facts(info, ())
    if text.cell_len + 3 + len(KEY_HINTS) <= width:
        return text.append(f"   {KEY_HINTS}", style="dim")
    for count in range(len(DROPPED) + 1):
        text = _facts(info, DROPPED[:count])
        if text.cell_len + 3 + len(SHORT_HINTS[-1]) <= width:
            break
    return text.append(f"   {SHORT_HINTS[-1]}", style="dim")


def _facts(info: StatusInfo, dropped: tuple[str, ...]) -> Text:
    minutes, seconds = divmod(info.sim_seconds, 60.0)
    clock = f"{int(minutes):02d}:{seconds:04.1f}"
    speed = "paused" if info.paused else f"{info.speed:g}x"
    battery = "?" if info.battery is None else f"{info.battery:.0f}%"
    skills = "?" if info.skills is None else str(info.skills)
    text = Text()
    text.append(f" sim {clock} {speed}", style="bold")
    if info.thinking:  # parsing can take a second: say so, or the app looks stuck
        text.append("  thinking…", style="bold yellow")
    if "battery" not in dropped:
        text.append(f"  battery {battery}")
    if "holding" not in dropped:
        text.append(f"  holding {info.holding or 'nothing'}")
    if "skills" not in dropped:
        text.append(f"  skills {skills}")
    if "model" not in dropped or info.model != "ready":
        model_style = "green" if info.model == "ready" else "yellow"
        if info.model.startswith("failed"):
            model_style = "bold red"
        text.append(f"  model {info.model}", style=model_style)
    return text
