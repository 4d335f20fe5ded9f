"""The robot's primitive skills as py_trees behaviours over a World.

Each follows py_trees' lifecycle: `__init__` only configures (a tree can be built and
drawn with no motion started), `initialise` starts the work, `update` never blocks and
returns a Status, `terminate` cancels the motion it started, and `feedback_message`
says in plain words what is happening or why it failed. Actions take simulated time
(the world's clock), so a tree shows them RUNNING for a while.

`register_primitives(world, registry)` binds every name of skills/primitives.yaml.

    registry = register_primitives(world, Registry())
    # a pick leaf: RUNNING "picking up the cup" for a second, then SUCCESS "picked up
    # the cup", or FAILURE at once with why: "the cup is out of reach (2.9 m away)"
"""

from __future__ import annotations

import math
from collections.abc import Callable, Mapping
from dataclasses import dataclass

import py_trees
from py_trees.common import Status

from diagbt_tui.bt.registry import Registry
from diagbt_tui.bt.spec import HERE_ROOM, ArgValue
from diagbt_tui.errors import WorldError
from diagbt_tui.world.state import MotionState
from diagbt_tui.world.world import BATTERY_LOW, World

#: Seconds a blocked drive keeps RUNNING (obstacle_ahead true) before it fails.
BLOCKED_GIVE_UP = 3.0
PICK_SECONDS = 1.0
PLACE_SECONDS = 1.0
OPEN_SECONDS = 1.0
SWITCH_SECONDS = 0.5
BACK_OFF = 0.5
BACK_OFF_SECONDS = 2.5


class WorldBehaviour(py_trees.behaviour.Behaviour):
    """A behaviour bound to a world and to the (entity id) arguments of its leaf."""

    # what initialise() starts; None until then, so terminate() before a tick is safe
    _motion: object | None = None
    _reason: str | None = None
    _start: float = 0.0

    def __init__(self, name: str, world: World, **args: ArgValue) -> None:
        super().__init__(name)
        self.world = world
        self.args = args

    def entity(self, key: str) -> str:
        """The argument `key` as an entity id ("me" -> user, "{here:room}" -> the robot's
        room now); WorldError if unknown."""
        value = str(self.args[key])
        if value == HERE_ROOM:
            if self.world.robot_room is None:
                raise WorldError("I'm between rooms")
            return self.world.robot_room
        return self.world.resolve(value)

    def done(self, status: Status, message: str) -> Status:
        self.feedback_message = message
        return status

    def fail(self, message: str) -> Status:
        return self.done(Status.FAILURE, message)

    def stop_own_motion(self) -> None:
        """Stop the motion this behaviour started, if it is still the world's motion."""
        if self._motion is not None and self.world.driving.motion is self._motion:
            self.world.driving.stop()

    def terminate(self, new_status: Status) -> None:
        """Cancel what `initialise` started (a drive, a spin, a back-off)."""
        self.stop_own_motion()


# --- actions ---------------------------------------------------------------------


class GoTo(WorldBehaviour):
    """Drive to a room, furniture, a known object, a door or the user."""

    place_param = "target"

    def initialise(self) -> None:
        self._reason: str | None = None
        self._motion = None
        try:
            place = self.entity(self.place_param)
        except WorldError as err:
            self._reason = str(err)
            return
        self.start(place)

    def start(self, target: str) -> None:
        """Start driving to `target` (the reason it cannot is kept for `update`)."""
        self._name = self.world.name(target)
        self._reason = self.world.driving.start_go_to(target)
        self._motion = self.world.driving.motion
        self.feedback_message = f"driving to {self._name}"

    def update(self) -> Status:
        if self._reason:
            return self.fail(self._reason)
        m = self.world.driving.motion
        if m is None or m is not self._motion:
            return self.fail("my drive was stopped")
        if m.state is MotionState.ARRIVED:
            return self.done(Status.SUCCESS, f"arrived at {self._name}")
        if m.state is MotionState.FLAT:
            return self.fail("my battery is empty")
        if m.state is MotionState.BLOCKED and m.blocked_since is not None:
            blocker = _plain(self.world, m.blocker)
            waited = self.world.time - m.blocked_since
            if waited >= BLOCKED_GIVE_UP:
                self.world.driving.stop()
                return self.fail(f"blocked by {blocker}")
            return self.done(Status.RUNNING, f"blocked by {blocker}, waiting ({waited:.0f} s)")
        left = self.world.driving.remaining()
        return self.done(Status.RUNNING, f"driving to {self._name} ({left:.1f} m left)")


class LeaveRoom(GoTo):
    """Leave a room for the room next to it that is nearest by an open way ("leave the
    kitchen"); done at once when the robot is not in it."""

    place_param = "room"

    def initialise(self) -> None:
        self._outside = ""
        super().initialise()

    def start(self, room: str) -> None:
        if self.world.kind(room) != "room":
            self._reason = f"{self.world.name(room)} is not a room"
            return
        if self.world.robot_room != room:
            self._outside = f"I am not in {self.world.name(room)}"
            return
        self._reason = self.world.driving.start_leave(room)
        self._motion = motion = self.world.driving.motion
        self._name = motion.goal if motion and not self._reason else ""
        self.feedback_message = f"leaving {self.world.name(room)} for {self._name}"

    def update(self) -> Status:
        if self._outside:
            return self.done(Status.SUCCESS, self._outside)
        return super().update()


class Timed(WorldBehaviour):
    """An action that checks, takes `seconds` of sim time, then acts (checking again)."""

    seconds = 1.0

    def check(self) -> str | None:  # why it cannot be done, or None
        return None

    def act(self) -> str:  # do it; the feedback to show afterwards
        return "done"

    def doing(self) -> str:
        return "working"

    def initialise(self) -> None:
        self._start = self.world.time
        try:
            self._reason = self.check()
        except (WorldError, KeyError) as err:
            self._reason = str(err).strip("'")
        if not self._reason:
            self.begin()

    def begin(self) -> None:
        """Start anything visible at once (speech)."""

    def update(self) -> Status:
        if self._reason:
            return self.fail(self._reason)
        if self.world.time - self._start < self.seconds - 1e-9:
            return self.done(Status.RUNNING, self.doing())
        try:
            reason = self.check()
            if reason:
                return self.fail(reason)
            return self.done(Status.SUCCESS, self.act())
        except WorldError as err:
            return self.fail(str(err))


class Place(Timed):
    """Put the held object on or in a target ("put the cup on the counter"), give it to the
    user when the target is the user, or put it down in a room."""

    seconds = PLACE_SECONDS

    def check(self) -> str | None:
        return self.world.handling.can_place(self.entity("object"), self.entity("target"))

    def doing(self) -> str:
        return f"putting {self.world.name(self.entity('object'))} on {self._target()}"

    def _target(self) -> str:
        return self.world.name(self.entity("target"))

    def act(self) -> str:
        obj, target = self.entity("object"), self.entity("target")
        self.world.handling.place(obj, target)
        where = "in" if self.world.container_of(obj) else "on"
        if self.world.kind(target) == "user":
            return f"gave {self.world.name(obj)} to you"
        if self.world.kind(target) == "room":
            where = "down in"
        return f"put {self.world.name(obj)} {where} {self._target()}"


class ChangeState(Timed):
    """Open / close a door or container, switch a device on / off: one check, one act.

    A thing already in the state asked for is a success at once ("the tv was already
    off"): the step's goal holds, so "switch off everything" goes on past it."""

    want = True
    doing_word = "changing"
    done_word = "changed"
    state_word = "changed"

    def refusal(self, target: str) -> str | None:  # why the world refuses, or None
        raise NotImplementedError

    def apply(self, target: str) -> None:
        raise NotImplementedError

    def holds(self, target: str) -> bool:  # the state asked for holds already
        raise NotImplementedError

    def initialise(self) -> None:
        try:
            self._held = self.holds(self.entity("target"))
        except (WorldError, KeyError):
            self._held = False
        super().initialise()

    def update(self) -> Status:
        if self._held:
            name = self.world.name(self.entity("target"))
            return self.done(Status.SUCCESS, f"{name} was already {self.state_word}")
        return super().update()

    def check(self) -> str | None:
        return self.refusal(self.entity("target"))

    def doing(self) -> str:
        return f"{self.doing_word} {self.world.name(self.entity('target'))}"

    def act(self) -> str:
        target = self.entity("target")
        self.apply(target)
        return f"{self.done_word} {self.world.name(target)}"


class OpenClose(ChangeState):
    """Open (`want` True) or close a door or a container the robot is at."""

    seconds = OPEN_SECONDS

    def refusal(self, target: str) -> str | None:
        return self.world.handling.can_open(target, self.want)

    def apply(self, target: str) -> None:
        self.world.handling.set_open(target, self.want)

    def holds(self, target: str) -> bool:
        known = target in self.world.state.doors or target in self.world.state.containers
        return known and self.world.is_open(target) == self.want


class Open(OpenClose):
    """Says "opening the fridge", then "opened the fridge"."""

    want, doing_word, done_word, state_word = True, "opening", "opened", "open"


class Close(OpenClose):
    """Says "closing the fridge", then "closed the fridge"."""

    want, doing_word, done_word, state_word = False, "closing", "closed", "closed"


class Switch(ChangeState):
    """Switch a device the robot is at on (`want` True) or off."""

    seconds = SWITCH_SECONDS

    def refusal(self, target: str) -> str | None:
        return self.world.handling.can_switch(target, self.want)

    def apply(self, target: str) -> None:
        self.world.handling.switch(target, self.want)

    def holds(self, target: str) -> bool:
        return self.world.state.devices.get(target) == self.want


class SwitchOn(Switch):
    """Says "switching on the tv", then "switched on the tv"."""

    want, doing_word, done_word, state_word = True, "switching on", "switched on", "on"


class SwitchOff(Switch):
    """Says "switching off the tv", then "switched off the tv"."""

    want, doing_word, done_word, state_word = False, "switching off", "switched off", "off"


@dataclass(frozen=True)
class Errand:
    """A timed action on the arguments `params`: `refusal(world)` is the `can_...` check
    that says why it cannot, `act(world)` does it; `doing` and `did` are said with the
    arguments' names: Errand(2.0, ("object",), ..., "filling {object} with water", ...)
    says "filling the kettle with water"."""

    seconds: float
    params: tuple[str, ...]
    refusal: Callable[[World], Callable[..., str | None]]
    act: Callable[[World], Callable[..., None]]
    doing: str
    did: str


class ErrandBehaviour(Timed):
    """The behaviour of an `Errand` (`errand` is set by `_errand` for each leaf)."""

    errand: Errand

    def ids(self) -> list[str]:
        return [self.entity(p) for p in self.errand.params]

    def words(self, template: str) -> str:
        names = {p: self.world.name(i) for p, i in zip(self.errand.params, self.ids(),
                                                         strict=True)}
        return template.format(**names)

    def check(self) -> str | None:
        return self.errand.refusal(self.world)(*self.ids())

    def doing(self) -> str:
        return self.words(self.errand.doing)

    def act(self) -> str:
        self.errand.act(self.world)(*self.ids())
        return self.words(self.errand.did)


#: The errands of `world/handling.py` and `world/chores.py`, by leaf name.
ERRANDS: dict[str, Errand] = {
    "pick": Errand(PICK_SECONDS, ("object",), lambda w: w.handling.can_pick,
                   lambda w: w.handling.pick, "picking up {object}", "picked up {object}"),
    "give": Errand(PLACE_SECONDS, ("object",), lambda w: w.handling.can_give,
                   lambda w: w.handling.give, "handing {object} to you", "gave {object} to you"),
    "fill": Errand(2.0, ("object",), lambda w: w.chores.can_fill, lambda w: w.chores.fill,
                   "filling {object} with water", "filled {object} with water"),
    "pour": Errand(1.5, ("object", "target"), lambda w: w.chores.can_pour,
                   lambda w: w.chores.pour, "pouring {object} into {target}",
                   "poured {object} into {target}"),
    "empty": Errand(1.0, ("object",), lambda w: w.chores.can_empty, lambda w: w.chores.empty,
                    "emptying {object} into the sink", "emptied {object}"),
    "throw_away": Errand(PLACE_SECONDS, ("object",), lambda w: w.chores.can_throw_away,
                         lambda w: w.chores.throw_away, "throwing {object} in the bin",
                         "threw {object} away"),
    "water": Errand(2.0, ("target",), lambda w: w.chores.can_water, lambda w: w.chores.water,
                    "watering {target}", "watered {target}"),
    "wipe": Errand(3.0, ("target",), lambda w: w.chores.can_wipe, lambda w: w.chores.wipe,
                   "wiping {target}", "wiped {target} clean"),
    "wash": Errand(3.0, ("object",), lambda w: w.chores.can_wash, lambda w: w.chores.wash,
                   "washing {object}", "washed {object}"),
}


def _errand(leaf: str) -> tuple[type[ErrandBehaviour], tuple[str, ...]]:
    """The behaviour class of the errand `leaf` and its parameters, for `ACTIONS`."""
    errand = ERRANDS[leaf]

    class _Errand(ErrandBehaviour):
        seconds = errand.seconds

    _Errand.errand = errand
    return _Errand, errand.params


class Boil(WorldBehaviour):
    """Switch a kettle on and wait until its water is hot (it then clicks off)."""

    def initialise(self) -> None:
        self._reason = None
        try:
            self._obj = self.entity("object")
            if not self.world.state.hot.get(self._obj):
                self.world.chores.start_boil(self._obj)
        except WorldError as err:
            self._reason = str(err)

    def update(self) -> Status:
        if self._reason:
            return self.fail(self._reason)
        name = self.world.name(self._obj)
        if self.world.state.hot.get(self._obj):
            return self.done(Status.SUCCESS, f"{name} has boiled")
        if not self.world.state.devices.get(self._obj):
            return self.fail(f"{name} was switched off before it boiled")
        return self.done(Status.RUNNING, f"boiling {name}")


class Say(Timed):
    """Say a text; takes about a second (longer texts a little longer)."""

    def initialise(self) -> None:
        self.seconds = min(3.0, 0.6 + 0.04 * len(str(self.args.get("text", ""))))
        super().initialise()

    def begin(self) -> None:
        self.world.handling.say(str(self.args.get("text", "")))

    def doing(self) -> str:
        return f'saying "{self.args.get("text", "")}"'

    def act(self) -> str:
        return f'said "{self.args.get("text", "")}"'


class ReportSeen(Timed):
    """Say which things are in sight now (not counting what it holds): a plan's step
    that lets the user see through the robot's eyes."""

    def begin(self) -> None:
        held = self.world.state.holding
        seen = [self.world.name(o.id) for o in self.world.layout.objects
                if o.id != held and self.world.is_visible(o.id)]
        self._text = f"I can see {_listed(seen)}." if seen else \
            "I can't see anything I know from here."
        self.world.handling.say(self._text)

    def doing(self) -> str:
        return "looking around"

    def act(self) -> str:
        return f'said "{self._text}"'


def _listed(names: list[str]) -> str:
    return names[0] if len(names) == 1 else f"{', '.join(names[:-1])} and {names[-1]}"


class Wait(Timed):
    """Wait `seconds` of sim time ("waiting (2.0 s left)"); a number that is not a finite,
    non-negative count of seconds fails at once and says so."""

    def initialise(self) -> None:
        try:
            self.seconds = float(self.args.get("seconds", 1.0))
            bad = not (math.isfinite(self.seconds) and self.seconds >= 0)  # 1e400 is inf
        except (TypeError, ValueError):
            bad = True
        super().initialise()
        if bad:
            self._reason = f"I can't wait {self.args.get('seconds')!r} seconds"

    def doing(self) -> str:
        left = self.seconds - (self.world.time - self._start)
        return f"waiting ({left:.1f} s left)"

    def act(self) -> str:
        return f"waited {self.seconds:g} s"


class LookFor(WorldBehaviour):
    """Turn around on the spot until the object is in sight."""

    def initialise(self) -> None:
        self._reason: str | None = None
        self._motion = None
        try:
            self._obj = self.entity("object")
            if self.world.kind(self._obj) != "object":
                self._reason = f"{self.world.name(self._obj)} is not something I look for"
        except WorldError as err:
            self._reason = str(err)
            return
        if not self._reason and not self.world.is_visible(self._obj):
            self.world.driving.start_spin()
            self._motion = self.world.driving.motion

    def update(self) -> Status:
        if self._reason:
            return self.fail(self._reason)
        name = self.world.name(self._obj)
        if self.world.is_visible(self._obj):
            self.stop_own_motion()
            return self.done(Status.SUCCESS, f"I see {name} {self._where()}")
        m = self.world.driving.motion
        if m is None or m is not self._motion or m.state is MotionState.ARRIVED:
            room = self.world.robot_room
            here = self.world.name(room) if room else "here"
            return self.fail(f"I looked around {here} but can't see {name}")
        return self.done(Status.RUNNING, f"looking around for {name}")

    def _where(self) -> str:
        where = self.world.location(self._obj)
        if where == "robot":
            return "in my gripper"
        if self.world.kind(where) == "room":
            return f"in {self.world.name(where)}"
        inside = self.world.container_of(self._obj) is not None
        return f"{'in' if inside else 'on'} {self.world.name(where)}"


class Charge(WorldBehaviour):
    """Charge at the dock until the battery is full."""

    def initialise(self) -> None:
        self._last = self.world.time

    def update(self) -> Status:
        if not self.world.handling.at_dock():
            return self.fail(self.world.handling.not_at_dock())
        now = self.world.time
        self.world.handling.charge(now - self._last)
        self._last = now
        if self.world.battery >= 100.0:
            return self.done(Status.SUCCESS, "the battery is full")
        return self.done(Status.RUNNING, f"charging ({self.world.battery:.0f} %)")


class AvoidObstacle(WorldBehaviour):
    """Back away from what blocks the way and remember it, so the next plan goes around."""

    def initialise(self) -> None:
        self._motion = None
        self._start = self.world.time
        self._blocker = self.world.blocked_by
        if self._blocker is None:
            return
        if self._blocker in self.world.bodies.obstacles:
            self.world.driving.learn_obstacle(self._blocker)
        else:
            self.world.state.blocked_by = None
        self.world.driving.start_back_off(BACK_OFF)
        self._motion = self.world.driving.motion

    def update(self) -> Status:
        if self._blocker is None:
            return self.done(Status.SUCCESS, "nothing is in my way")
        name = _plain(self.world, self._blocker)
        m = self.world.driving.motion
        finished = (m is None or m is not self._motion
                    or m.state in (MotionState.ARRIVED, MotionState.BLOCKED))
        if finished or self.world.time - self._start >= BACK_OFF_SECONDS:
            self.stop_own_motion()
            return self.done(Status.SUCCESS, f"I will drive around {name}")
        return self.done(Status.RUNNING, f"backing away from {name}")


# --- conditions ------------------------------------------------------------------


class Condition(WorldBehaviour):
    """A check that never changes the world: SUCCESS or FAILURE at once, with why."""

    def holds(self) -> tuple[bool, str]:
        raise NotImplementedError

    def update(self) -> Status:
        try:
            ok, message = self.holds()
        except (WorldError, KeyError) as err:
            return self.fail(str(err).strip("'"))
        return self.done(Status.SUCCESS if ok else Status.FAILURE, message)


def _condition(test: Callable[[World, Mapping[str, str]], tuple[bool, str]],
               params: tuple[str, ...]) -> type[Condition]:
    class _Check(Condition):
        def holds(self) -> tuple[bool, str]:
            ids = {p: self.entity(p) for p in params}
            return test(self.world, ids)

    return _Check


def _in_room(w: World, a: Mapping[str, str]) -> tuple[bool, str]:
    room = a["room"]
    if w.kind(room) != "room":
        return False, f"{w.name(room)} is not a room"
    ok = w.robot_room == room
    return ok, f"I am {'' if ok else 'not '}in {w.name(room)}"


def _near(w: World, a: Mapping[str, str]) -> tuple[bool, str]:
    ok = w.near(a["target"])
    return ok, f"I am {'' if ok else 'not '}at {w.name(a['target'])}"


def _holding(w: World, a: Mapping[str, str]) -> tuple[bool, str]:
    ok = w.holding == a["object"]
    return ok, f"I am {'' if ok else 'not '}holding {w.name(a['object'])}"


def _visible(w: World, a: Mapping[str, str]) -> tuple[bool, str]:
    ok = w.is_visible(a["object"])
    return ok, f"I {'can' if ok else 'cannot'} see {w.name(a['object'])}"


def _knows(w: World, a: Mapping[str, str]) -> tuple[bool, str]:
    ok = w.knows(a["object"])
    return ok, f"I {'know' if ok else 'do not know'} where {w.name(a['object'])} is"


def _is_open(w: World, a: Mapping[str, str]) -> tuple[bool, str]:
    ok = w.is_open(a["target"])
    return ok, f"{w.name(a['target'])} is {'open' if ok else 'closed'}"


def _is_on(w: World, a: Mapping[str, str]) -> tuple[bool, str]:
    ok = w.is_on(a["target"])
    return ok, f"{w.name(a['target'])} is {'on' if ok else 'off'}"


def _object_on(w: World, a: Mapping[str, str]) -> tuple[bool, str]:
    obj, target = a["object"], a["target"]
    if w.kind(obj) != "object":
        return False, f"{w.name(obj)} is not an object"
    ok = w.object_on(obj, target)
    return ok, f"{w.name(obj)} is {'' if ok else 'not '}on {w.name(target)}"


def _is_full(w: World, a: Mapping[str, str]) -> tuple[bool, str]:
    held = w.chores.contents(a["object"])
    name = w.name(a["object"])
    return held is not None, f"{name} holds {held}" if held else f"{name} is empty"


def _is_hot(w: World, a: Mapping[str, str]) -> tuple[bool, str]:
    ok = w.state.hot.get(a["object"], False)
    return ok, f"{w.name(a['object'])} is {'hot' if ok else 'cold'}"


def _is_clean(w: World, a: Mapping[str, str]) -> tuple[bool, str]:
    target = a["target"]
    if target not in w.state.dirty:
        return False, f"{w.name(target)} is neither clean nor dirty"
    ok = not w.state.dirty[target]
    return ok, f"{w.name(target)} is {'clean' if ok else 'dirty'}"


def _battery_low(w: World, a: Mapping[str, str]) -> tuple[bool, str]:
    ok = w.battery < BATTERY_LOW
    return ok, f"the battery is {'low' if ok else 'fine'} ({w.battery:.0f} %)"


def _obstacle_ahead(w: World, a: Mapping[str, str]) -> tuple[bool, str]:
    blocker = w.blocked_by
    if blocker is None:
        return False, "nothing is in my way"
    return True, f"{_one(w, blocker)} is in my way"


def _one(world: World, eid: str | None) -> str:
    """An obstacle as one of its kind, as in "a box is in my way" ("something" for what
    is no obstacle)."""
    name = _plain(world, eid)
    if eid is None or eid not in world.bodies.obstacles:
        return name
    return f"{'an' if name[:1] in 'aeiou' else 'a'} {name}"


def _plain(world: World, eid: str | None) -> str:
    """An obstacle's bare name, as in "blocked by box"."""
    if eid is None or eid not in world.bodies.obstacles:
        return "something"
    return next(o.name for o in world.layout.obstacles if o.id == eid)


# --- registering -----------------------------------------------------------------

ACTIONS: dict[str, tuple[type[WorldBehaviour], tuple[str, ...]]] = {
    "go_to": (GoTo, ("target",)),
    "leave_room": (LeaveRoom, ("room",)),
    "pick": _errand("pick"),
    "place": (Place, ("object", "target")),
    "give": _errand("give"),
    "open": (Open, ("target",)),
    "close": (Close, ("target",)),
    "switch_on": (SwitchOn, ("target",)),
    "switch_off": (SwitchOff, ("target",)),
    "look_for": (LookFor, ("object",)),
    "say": (Say, ("text",)),
    "report_seen": (ReportSeen, ()),
    "wait": (Wait, ("seconds",)),
    "charge": (Charge, ()),
    "avoid_obstacle": (AvoidObstacle, ()),
    "fill": _errand("fill"),
    "pour": _errand("pour"),
    "empty": _errand("empty"),
    "boil": (Boil, ("object",)),
    "throw_away": _errand("throw_away"),
    "water": _errand("water"),
    "wipe": _errand("wipe"),
    "wash": _errand("wash"),
}

CONDITIONS: dict[str, tuple[type[WorldBehaviour], tuple[str, ...]]] = {
    "in_room": (_condition(_in_room, ("room",)), ("room",)),
    "near": (_condition(_near, ("target",)), ("target",)),
    "holding": (_condition(_holding, ("object",)), ("object",)),
    "is_visible": (_condition(_visible, ("object",)), ("object",)),
    "knows_location": (_condition(_knows, ("object",)), ("object",)),
    "is_open": (_condition(_is_open, ("target",)), ("target",)),
    "is_on": (_condition(_is_on, ("target",)), ("target",)),
    "object_on": (_condition(_object_on, ("object", "target")), ("object", "target")),
    "battery_low": (_condition(_battery_low, ()), ()),
    "is_full": (_condition(_is_full, ("object",)), ("object",)),
    "is_hot": (_condition(_is_hot, ("object",)), ("object",)),
    "is_clean": (_condition(_is_clean, ("target",)), ("target",)),
    "obstacle_ahead": (_condition(_obstacle_ahead, ()), ()),
}


def _factory(
    leaf: str, cls: type[WorldBehaviour], params: tuple[str, ...], world: World
) -> Callable[[str, Mapping[str, ArgValue]], py_trees.behaviour.Behaviour]:
    def make(node_name: str, args: Mapping[str, ArgValue]) -> py_trees.behaviour.Behaviour:
        return cls(node_name, world, **_arguments(leaf, params, args))

    return make


def _arguments(leaf: str, params: tuple[str, ...], args: Mapping[str, ArgValue]) -> dict:  # type: ignore[type-arg]
    """The leaf's arguments by parameter name; a lone unnamed-looking value fills a lone param."""
    out = dict(args)
    missing = [p for p in params if p not in out]
    if missing and len(params) == 1 and len(args) == 1:
        out = {params[0]: next(iter(args.values()))}
        missing = []
    if missing and not (leaf == "wait" and missing == ["seconds"]) and leaf != "say":
        raise WorldError(f"{leaf} needs {', '.join(missing)}")
    return out


def register_primitives(world: World, registry: Registry) -> Registry:
    """Bind every primitive action and condition to behaviours over `world`."""
    for leaf, (cls, params) in ACTIONS.items():
        registry.action(leaf, _factory(leaf, cls, params, world))
    for leaf, (cls, params) in CONDITIONS.items():
        registry.condition(leaf, _factory(leaf, cls, params, world))
    return registry
