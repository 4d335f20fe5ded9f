"""What the robot does with liquids, heat, rubbish, plants and dirt: fill, pour, empty,
boil, throw_away, water, wipe and wash, each with the `can_...` check that says why it
cannot, and the heating of what lies on or in a heater that is on.

Which things take part is the world file's: a `vessel` holds a liquid, a `tap` gives
water (and is where things are emptied and washed), a `bin` takes rubbish, a `plant` is
watered, a `heater` that is on heats what is on or in it (or, an object, what it holds),
a `dish` or a `surface` is clean or dirty. An action refused raises its `can_...` reason
as a `WorldError` and changes nothing, as in `handling.py`.

    chores = Chores(places, state)
    chores.can_fill("kettle")           # "I am not holding the kettle"
"""

from __future__ import annotations

from diagbt_tui.world.handling import refuse_if
from diagbt_tui.world.places import Places
from diagbt_tui.world.state import State

#: Seconds a heater must be on to make what it heats hot.
HEAT_SECONDS = 4.0


class Chores:
    """Liquids, heat, rubbish, plants and cleaning, over the world's `State`."""

    def __init__(self, places: Places, state: State) -> None:
        self.places = places
        self.state = state

    # --- what is what -------------------------------------------------------------
    def contents(self, obj: str) -> str | None:
        """The liquid a vessel holds, None when it is empty (or no vessel)."""
        return self.state.contents.get(obj)

    def _at_one(self, category: str, what: str) -> str | None:
        """Why the robot is not at a thing of `category` ("I am not at a tap"), or None."""
        places = self.places.with_category(category)
        if not places:
            return f"there is no {what} in this world"
        if not any(self.places.near(p) for p in places):
            return f"I am not at {self.places.name(places[0]) if len(places) == 1 else 'a ' + what}"
        return None

    def _holding_vessel(self, obj: str) -> str | None:
        refusal = self.places.why_not_holding(obj)
        if refusal:
            return refusal
        if "vessel" not in self.places.categories(obj):
            return f"{self.places.name(obj)} does not hold liquids"
        return None

    # --- liquids ------------------------------------------------------------------
    def can_fill(self, obj: str) -> str | None:
        """Why `obj` cannot be filled with water at the tap now, or None."""
        refusal = self._holding_vessel(obj) or self._at_one("tap", "tap")
        if refusal:
            return refusal
        held = self.contents(obj)
        if held not in (None, "water"):
            return f"{self.places.name(obj)} already holds {held}"
        return None

    def fill(self, obj: str) -> None:
        refuse_if(self.can_fill(obj))
        self.state.contents[obj] = "water"
        self.state.hot[obj] = False
        self.state.dirty[obj] = False

    def can_pour(self, obj: str, target: str) -> str | None:
        """Why the held `obj` cannot be poured into `target` (a vessel, a plant, a tap)."""
        refusal = self._holding_vessel(obj)
        if refusal:
            return refusal
        if self.contents(obj) is None:
            return f"{self.places.name(obj)} is empty"
        if target == obj:
            return f"I can't pour {self.places.name(obj)} into itself"
        kinds = self.places.categories(target)
        if "vessel" not in kinds and "plant" not in kinds and "tap" not in kinds:
            return f"I can't pour anything into {self.places.name(target)}"
        other = self.contents(target)
        if other is not None and other != self.contents(obj):
            return f"{self.places.name(target)} already holds {other}"
        return self.places.why_not_at(target)

    def pour(self, obj: str, target: str) -> None:
        refuse_if(self.can_pour(obj, target))
        liquid = self.contents(obj)
        kinds = self.places.categories(target)
        if "plant" in kinds:
            self.state.watered[target] = liquid == "water"
        elif "vessel" in kinds:
            self.state.contents[target] = liquid
            self.state.hot[target] = self.state.hot.get(obj, False)
        self.state.contents[obj] = None

    def can_empty(self, obj: str) -> str | None:
        """Why the held `obj` cannot be emptied into the sink now (empty already: None)."""
        return self._holding_vessel(obj) or (
            None if self.contents(obj) is None else self._at_one("tap", "sink"))

    def empty(self, obj: str) -> None:
        refuse_if(self.can_empty(obj))
        self.state.contents[obj] = None

    def can_boil(self, obj: str) -> str | None:
        """Why `obj` (a kettle: a vessel that heats) cannot be boiled now, or None."""
        kinds = self.places.categories(obj)
        if "heater" not in kinds or "vessel" not in kinds:
            return f"{self.places.name(obj)} is not something I can boil"
        if self.contents(obj) is None:
            return f"{self.places.name(obj)} is empty"
        return self.places.why_not_at(obj)

    def start_boil(self, obj: str) -> None:
        """Switch the kettle on; `warm` makes its water hot and switches it off."""
        refuse_if(self.can_boil(obj))
        self.state.devices[obj] = True

    # --- rubbish, plants, cleaning -------------------------------------------------
    def can_throw_away(self, obj: str) -> str | None:
        return self.places.why_not_holding(obj) or self._at_one("bin", "bin")

    def throw_away(self, obj: str) -> None:
        refuse_if(self.can_throw_away(obj))
        bin_id = next(b for b in self.places.with_category("bin") if self.places.near(b))
        self.state.holding = None
        self.state.location[obj] = bin_id
        self.state.inside[obj] = bin_id in self.state.containers  # a bin with a lid opens
        self.state.positions[obj] = self.places.furniture[bin_id].rect.centre

    def can_water(self, target: str) -> str | None:
        """Why `target` cannot be watered now: a plant, the robot at it, water in hand."""
        if "plant" not in self.places.categories(target):
            return f"{self.places.name(target)} is not a plant"
        held = self.state.holding
        if held is None or self.contents(held) != "water":
            return "I am not holding any water"
        return self.places.why_not_at(target)

    def water(self, target: str) -> None:
        refuse_if(self.can_water(target))
        self.state.watered[target] = True
        self.state.contents[str(self.state.holding)] = None

    def can_wipe(self, target: str) -> str | None:
        if target not in self.state.dirty:
            return f"{self.places.name(target)} is not something I can wipe"
        return self.places.why_not_at(target)

    def wipe(self, target: str) -> None:
        refuse_if(self.can_wipe(target))
        self.state.dirty[target] = False

    def can_wash(self, obj: str) -> str | None:
        if obj not in self.state.dirty:
            return f"{self.places.name(obj)} is not something I can wash"
        return self.places.why_not_holding(obj) or self._at_one("tap", "sink")

    def wash(self, obj: str) -> None:
        refuse_if(self.can_wash(obj))
        self.state.dirty[obj] = False
        if obj in self.state.contents:
            self.state.contents[obj] = None

    # --- heat ---------------------------------------------------------------------
    def heated_by(self, heater: str) -> list[str]:
        """What a heater heats: an object heater what it holds (itself), furniture what
        lies on or in it."""
        if heater not in self.places.furniture:
            return [heater] if self.contents(heater) is not None else []
        return [o for o, where in self.state.location.items() if where == heater]

    def warm(self, seconds: float) -> None:
        """Heat, for `seconds`, what every heater that is on heats; a kettle whose water
        has boiled switches itself off."""
        for heater in self.places.with_category("heater"):
            if not self.state.devices.get(heater):
                continue
            for obj in self.heated_by(heater):
                self.state.warming[obj] = self.state.warming.get(obj, 0.0) + seconds
                if self.state.warming[obj] >= HEAT_SECONDS - 1e-9:
                    self.state.hot[obj] = True
                    self.state.warming[obj] = 0.0
                    if obj == heater:
                        self.state.devices[heater] = False

    def temperature(self, obj: str) -> str:
        return "hot" if self.state.hot.get(obj) else "cold"

