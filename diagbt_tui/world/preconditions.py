"""The preconditions of skills/primitives.yaml, evaluated against a world.

The disambiguator asks `World.check("near(object)", {"object": "cup"})`; this module
holds what each name means (see the list at the top of skills/primitives.yaml).
"""

from __future__ import annotations

from typing import TYPE_CHECKING

from diagbt_tui.errors import WorldError

if TYPE_CHECKING:
    from diagbt_tui.world.world import World


def evaluate(world: World, name: str, target: str | None) -> tuple[bool, str]:
    """One named precondition on one (resolved) argument."""
    def need() -> str:
        if target is None:
            raise WorldError(f"{name} needs an argument")
        return target

    if name == "gripper_empty":
        held = world.holding
        return held is None, "" if held is None else f"I am holding {world.name(held)}"
    if name == "battery_ok":
        return world.battery > 0, "" if world.battery > 0 else "my battery is empty"
    if name == "at_dock":
        return world.at_dock(), "" if world.at_dock() else world.not_at_dock()
    t = need()
    if name == "known":
        ok = world.knows(t)
        return ok, "" if ok else f"I don't know where {world.name(t)} is"
    if name == "reachable":
        reason = world.can_go_to(t)
        return reason is None, reason or ""
    if name == "near":
        ok = world.near(t)
        return ok, "" if ok else f"I am not at {world.name(t)}"
    if name == "visible":
        ok = world.is_visible(t)
        return ok, "" if ok else f"I can't see {world.name(t)}"
    if name == "holding":
        ok = world.holding == t
        return ok, "" if ok else f"I am not holding {world.name(t)}"
    if name == "openable":
        ok = t in world.state.doors or t in world.state.containers
        return ok, "" if ok else f"{world.name(t)} does not open"
    if name in ("closed", "open"):
        ok = world.is_open(t) == (name == "open")
        state = "closed" if name == "open" else "open"
        return ok, "" if ok else f"{world.name(t)} is already {state}"
    if name == "device":
        ok = t in world.state.devices
        return ok, "" if ok else f"{world.name(t)} does not switch on or off"
    raise WorldError(f"unknown precondition {name!r}")
