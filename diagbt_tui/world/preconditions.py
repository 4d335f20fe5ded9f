"""The preconditions of skills/primitives.yaml, evaluated against a world.

The disambiguator asks `World.check("near(object)", {"object": "cup"})`; this module
holds what each name means (see the list at the top of skills/primitives.yaml): a
precondition holds, or it does not with the words that say why.

    evaluate(world, "holding", "cup")   # (False, "I am not holding the cup")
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
    if name == "water_in_hand":
        held = world.holding
        ok = held is not None and world.chores.contents(held) == "water"
        return ok, "" if ok else "I am not holding any water"
    if name == "at_dock":
        ok = world.handling.at_dock()
        return ok, "" if ok else world.handling.not_at_dock()
    t = need()
    if name == "known":
        ok = world.knows(t)
        return ok, "" if ok else f"I don't know where {world.name(t)} is"
    if name == "reachable":
        return _unless(world.driving.can_go_to(t))
    if name == "near":
        return _unless(world.places.why_not_at(t))
    if name == "visible":
        ok = world.is_visible(t)
        return ok, "" if ok else f"I can't see {world.name(t)}"
    if name == "holding":
        return _unless(world.places.why_not_holding(t))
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
    if name == "vessel":
        ok = "vessel" in world.places.categories(t)
        return ok, "" if ok else f"{world.name(t)} does not hold liquids"
    if name == "has_liquid":
        ok = world.chores.contents(t) is not None
        return ok, "" if ok else f"{world.name(t)} is empty"
    if name == "plant":
        ok = "plant" in world.places.categories(t)
        return ok, "" if ok else f"{world.name(t)} is not a plant"
    if name == "cleanable":
        ok = t in world.state.dirty
        return ok, "" if ok else f"{world.name(t)} is not something I can clean"
    raise WorldError(f"unknown precondition {name!r}")


def _unless(reason: str | None) -> tuple[bool, str]:
    """A precondition that holds unless the world gives a reason against it."""
    return reason is None, reason or ""


def evaluate_category(world: World, name: str, category: str) -> tuple[bool, str]:
    """A precondition on the world's things of a category: `at_a(tap)`."""
    if name != "at_a":
        raise WorldError(f"unknown precondition {name!r}")
    places = world.places.with_category(category)
    ok = any(world.near(p) for p in places)
    return ok, "" if ok else f"I am not at a {category}"
