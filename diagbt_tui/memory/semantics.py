"""What a primitive needs and what it changes, as skills/primitives.yaml declares it.

Each primitive may carry a `means:` mapping; the disambiguator's repairs, the answers and
the speech read these declarations instead of naming primitives. Values name one of the
skill's parameters ("target") or a thing of the world by category (`{role: dock}`: the
world file's thing with `categories: [dock]`).

    - name: switch_on
      params: [{name: target, type: device}]   # a primitive's type may be a category
      means:
        needs: {near: target}
        sets: {target: "on"}

Keys of `means` (all optional):

    needs:     what must hold before the step; the dialogue repairs or asks for it
      near:      a parameter or {role: R}: the robot goes there first
      holding:   a parameter: the gripper must hold it (fetched first)
      free_hand: true: the gripper must be empty (else: "shall I put X down?")
      found:     a parameter: where it is must be known (else asked, or searched)
    at:        a parameter or {role: R}: the robot drives there (doors on the way opened)
    holds:     a parameter: the gripper holds it afterwards (a pick)
    puts:      {param: place}: the held thing leaves the gripper for that place
    sets:      {param: state}: the thing is in that state afterwards ("open", "on", ...);
               one in that state already makes the step done at once
    sees:      a parameter: the robot has seen it afterwards (a search)
    leaves:    a parameter: the robot leaves that room for one next to it
    looks:     true: it reports what is in sight where it is (a closed container there
               is opened first)
    says:      a parameter: the step says that text aloud
    waits:     a parameter: the step waits that many seconds where it is
    checks:    conditions only, what they test: {at: P}, {in_room: P}, {holds: P},
               {sees: P}, {knows: P}, {state: {P: S}}, {lies: {P: Q}}, {battery: low},
               {blocked: true}

`Meanings.of(skills)` indexes the declarations; the dialogue asks it "which primitive
drives?" or "what does `open` set?", never a name.
"""

from __future__ import annotations

import enum
from collections.abc import Iterable, Mapping
from dataclasses import dataclass, field
from typing import TYPE_CHECKING, Any, Protocol

from diagbt_tui.errors import DiagbtError

if TYPE_CHECKING:
    from diagbt_tui.bt.spec import Node
    from diagbt_tui.memory.skill import Skill


#: The states of what opens, as the world's facts say them (a door, a container).
OPEN = "open"
CLOSED = "closed"


class _Categorised(Protocol):
    """An entity as the roles need it (language/entities.py's Entity is one)."""

    @property
    def id(self) -> str: ...
    @property
    def kind(self) -> str: ...
    @property
    def categories(self) -> tuple[str, ...]: ...


def roles_of(entities: Iterable[_Categorised]) -> dict[str, str]:
    """Each category (and the kind `user`) to the id of the first thing that has it:
    the world's dock, its user. roles_of(apartment) -> {"dock": "charging_dock", ...}."""
    out: dict[str, str] = {}
    for entity in entities:
        for role in (*entity.categories, *(("user",) if entity.kind == "user" else ())):
            out.setdefault(role, entity.id)
    return out


@dataclass(frozen=True)
class Ref:
    """A parameter of the step (`param`) or the world's thing of a category (`role`)."""

    param: str = ""
    role: str = ""

    def resolve(self, args: Mapping[str, Any], roles: Mapping[str, str]) -> str:
        """The entity id it names in a call: `args[param]` or the id of the role's thing
        ("" when the call or the world has none). Ref(role="dock") -> "charging_dock"."""
        if self.param:
            value = args.get(self.param)
            return value if isinstance(value, str) else ""
        return roles.get(self.role, "")


class Check(enum.Enum):
    """What a condition tests."""

    AT = "at"  #: the robot is at the thing
    IN_ROOM = "in_room"  #: the robot is in the room
    HOLDS = "holds"  #: the gripper holds the thing
    SEES = "sees"  #: the thing is in sight
    KNOWS = "knows"  #: where the thing is is known
    STATE = "state"  #: the thing is in a state ("on", "open")
    LIES = "lies"  #: a thing lies on, in or at another
    BATTERY = "battery"  #: the battery is low
    BLOCKED = "blocked"  #: something blocks the way


@dataclass(frozen=True)
class Checks:
    """A condition's test: `kind`, the parameter it is about, and a value (a state, or
    the second parameter of `lies`)."""

    kind: Check
    param: str = ""
    value: str = ""


@dataclass(frozen=True)
class Semantics:
    """One primitive's declaration (every field empty: it needs and changes nothing the
    dialogue models, like `say` or `wait`)."""

    near: Ref | None = None
    holding: str = ""
    free_hand: bool = False
    found: str = ""
    at: Ref | None = None
    holds: str = ""
    puts: tuple[str, Ref] | None = None
    sets: Mapping[str, str] = field(default_factory=dict)
    sees: str = ""
    leaves: str = ""
    looks: bool = False
    says: str = ""
    waits: str = ""
    checks: Checks | None = None

    def to_dict(self) -> dict[str, Any]:
        """The YAML form (`means:`), empty fields left out."""
        needs: dict[str, Any] = {}
        if self.near is not None:
            needs["near"] = _ref_dict(self.near)
        for key in ("holding", "found"):
            if getattr(self, key):
                needs[key] = getattr(self, key)
        if self.free_hand:
            needs["free_hand"] = True
        out: dict[str, Any] = {"needs": needs} if needs else {}
        if self.at is not None:
            out["at"] = _ref_dict(self.at)
        for key in ("holds", "sees", "leaves", "says", "waits"):
            if getattr(self, key):
                out[key] = getattr(self, key)
        if self.puts is not None:
            out["puts"] = {self.puts[0]: _ref_dict(self.puts[1])}
        if self.sets:
            out["sets"] = dict(self.sets)
        if self.looks:
            out["looks"] = True
        if self.checks is not None:
            out["checks"] = _checks_dict(self.checks)
        return out


def _ref_dict(ref: Ref) -> Any:
    return ref.param or {"role": ref.role}


def _checks_dict(checks: Checks) -> dict[str, Any]:
    kind = checks.kind.value
    if checks.kind in (Check.STATE, Check.LIES):
        return {kind: {checks.param: checks.value}}
    if checks.kind is Check.BATTERY:
        return {kind: "low"}
    if checks.kind is Check.BLOCKED:
        return {kind: True}
    return {kind: checks.param}


# --- reading ---------------------------------------------------------------------

_NEEDS = ("near", "holding", "free_hand", "found")
_KEYS = ("needs", "at", "holds", "puts", "sets", "sees", "leaves", "looks", "says", "waits",
         "checks")


def parse_semantics(data: Any, params: Iterable[str], skill: str) -> Semantics:
    """A `means:` mapping checked against the skill's parameters; DiagbtError naming the
    key that is wrong. parse_semantics({"sets": {"target": "on"}}, ["target"], "x")."""
    names = tuple(params)
    where = f"skill {skill!r}: means"

    def fail(message: str) -> DiagbtError:
        return DiagbtError(f"{where}: {message}")

    def param(value: Any, key: str) -> str:
        if not isinstance(value, str) or value not in names:
            known = ", ".join(names) or "none"
            raise fail(f"{key!r} must name a parameter (the parameters: {known}), got {value!r}")
        return value

    def ref(value: Any, key: str) -> Ref:
        if isinstance(value, Mapping):
            role = value.get("role")
            if set(value) != {"role"} or not isinstance(role, str) or not role.strip():
                raise fail(f"{key!r} must be a parameter or {{role: CATEGORY}}, got {value!r}")
            return Ref(role=role.strip())
        return Ref(param=param(value, key))

    def pairs(value: Any, key: str) -> dict[str, str]:
        if not isinstance(value, Mapping) or not value or not all(
                isinstance(v, str) and v.strip() for v in value.values()):
            raise fail(f"{key!r} must map parameters to words, such as {{target: open}} "
                        "(quote \"on\" and \"off\": YAML reads them as true and false)")
        return {param(k, key): str(v).strip() for k, v in value.items()}

    if data is None:
        return Semantics()
    if not isinstance(data, Mapping):
        raise fail("must be a mapping (needs, at, holds, puts, sets, ...)")
    for key in data:
        if key not in _KEYS:
            raise fail(f"unknown key {key!r} (known: {', '.join(_KEYS)})")
    needs = data.get("needs") or {}
    if not isinstance(needs, Mapping):
        raise fail("'needs' must be a mapping (near, holding, free_hand, found)")
    for key in needs:
        if key not in _NEEDS:
            raise fail(f"unknown need {key!r} (known: {', '.join(_NEEDS)})")
    for key in ("free_hand", "looks"):
        flag = needs.get(key, False) if key == "free_hand" else data.get(key, False)
        if not isinstance(flag, bool):
            raise fail(f"{key!r} must be true or false")
    puts = data.get("puts")
    if puts is not None and (not isinstance(puts, Mapping) or len(puts) != 1):
        raise fail("'puts' must be one {thing: place}, such as {object: target}")
    return Semantics(
        near=ref(needs["near"], "near") if "near" in needs else None,
        holding=param(needs["holding"], "holding") if "holding" in needs else "",
        free_hand=bool(needs.get("free_hand", False)),
        found=param(needs["found"], "found") if "found" in needs else "",
        at=ref(data["at"], "at") if "at" in data else None,
        holds=param(data["holds"], "holds") if "holds" in data else "",
        puts=(None if puts is None else
              (param(next(iter(puts)), "puts"), ref(next(iter(puts.values())), "puts"))),
        sets=pairs(data["sets"], "sets") if "sets" in data else {},
        sees=param(data["sees"], "sees") if "sees" in data else "",
        leaves=param(data["leaves"], "leaves") if "leaves" in data else "",
        looks=bool(data.get("looks", False)),
        says=param(data["says"], "says") if "says" in data else "",
        waits=param(data["waits"], "waits") if "waits" in data else "",
        checks=_parse_checks(data["checks"], param, fail) if "checks" in data else None,
    )


def _parse_checks(value: Any, param: Any, fail: Any) -> Checks:
    kinds = ", ".join(c.value for c in Check)
    if not isinstance(value, Mapping) or len(value) != 1:
        raise fail(f"'checks' must be one test ({kinds})")
    key, arg = next(iter(value.items()))
    try:
        kind = Check(key)
    except ValueError:
        raise fail(f"unknown test {key!r} (known: {kinds})") from None
    if kind in (Check.STATE, Check.LIES):
        if not isinstance(arg, Mapping) or len(arg) != 1:
            raise fail(f"'{key}' must be one {{parameter: value}}")
        subject, what = next(iter(arg.items()))
        return Checks(kind, param(subject, key), param(what, key) if kind is Check.LIES
                      else str(what))
    if kind is Check.BATTERY:
        if arg != "low":
            raise fail("'battery' can only be low")
        return Checks(kind)
    if kind is Check.BLOCKED:
        if arg is not True:
            raise fail("'blocked' must be true")
        return Checks(kind)
    return Checks(kind, param(arg, key))


# --- asking the declarations ----------------------------------------------------------


@dataclass(frozen=True)
class Meanings:
    """The declarations of a skill set, indexed: which primitive does what.

    >>> m = Meanings.of(store.all())
    >>> m.drive                     # the primitive that drives to a thing
    ('go_to', 'target')
    """

    by_name: Mapping[str, Semantics]
    params: Mapping[str, tuple[str, ...]]
    roles: Mapping[str, str] = field(default_factory=dict)  # category -> the world's id

    @classmethod
    def of(cls, skills: Iterable[Skill], roles: Mapping[str, str] | None = None) -> Meanings:
        """The primitives of `skills` (learned skills declare nothing); `roles` (from
        `roles_of(entities)`) resolves `{role: R}` to the world's thing."""
        by_name: dict[str, Semantics] = {}
        params: dict[str, tuple[str, ...]] = {}
        for skill in skills:
            if skill.kind != "skill":
                by_name[skill.name] = skill.means
                params[skill.name] = skill.param_names
        return cls(by_name, params, dict(roles or {}))

    def acts_at(self, node: Node) -> str:
        """The thing a step is done at (`needs: {near: ...}`), "" if none: open(fridge)
        -> "fridge", give(cup) -> "user". A step done at the world's thing of another role
        (charge, at the dock) is done where the step does not say: "" then."""
        near = self.of_step(node.name).near
        if near is None or (near.role and near.role != "user"):
            return ""
        return near.resolve(node.arg_map, self.roles)

    def putting(self, obj: str, place: str) -> Node:
        """The step that puts the held `obj` at `place` (a place the step names)."""
        return self.step(lambda s: s.puts is not None and bool(s.puts[1].param), obj, place)

    def drives(self) -> frozenset[str]:
        """The primitives that drive to a thing (`at:`)."""
        return self.named(lambda s: s.at is not None)

    def says(self, text: str) -> Node:
        """The step that says `text` aloud."""
        return self.step(lambda s: bool(s.says), text)

    def is_wait(self, node: Node) -> bool:
        """Whether `node` only waits (`waits:`)."""
        return bool(self.of_step(node.name).waits)

    def of_step(self, name: str) -> Semantics:
        """The declaration of `name` (an empty one for a learned skill or an unknown name)."""
        return self.by_name.get(name, _NONE)

    def first(self, test: Any) -> tuple[str, Semantics] | None:
        """The first primitive (file order) whose declaration passes `test`."""
        return next(((n, s) for n, s in self.by_name.items() if test(s)), None)

    def named(self, test: Any) -> frozenset[str]:
        """Every primitive whose declaration passes `test`."""
        return frozenset(n for n, s in self.by_name.items() if test(s))

    def step(self, test: Any, *values: str) -> Node:
        """A call of the first primitive passing `test`, its parameters given `values` in
        order: step(lambda s: s.at is not None, "kitchen") -> go_to(target=kitchen).
        DiagbtError when no primitive declares it."""
        from diagbt_tui.bt.spec import action

        found = self.first(test)
        if found is None:
            raise DiagbtError("no primitive declares that (skills/primitives.yaml `means:`)")
        name = found[0]
        return action(name, **dict(zip(self.params[name], values, strict=False)))

    def drive_to(self, target: str) -> Node:
        """The step that drives to `target`."""
        return self.step(lambda s: s.at is not None and bool(s.at.param), target)

    def take(self, obj: str) -> Node:
        """The step that picks `obj` up."""
        return self.step(lambda s: bool(s.holds), obj)

    def setting(self, state: str, target: str) -> Node:
        """The step that leaves `target` in `state` ("open" -> open(target))."""
        return self.step(lambda s: state in s.sets.values() and len(s.sets) == 1, target)

    def checking(self, kind: Check, value: str = "") -> str | None:
        """The condition that tests `kind` (and, for a state, that state)."""
        found = self.first(lambda s: s.checks is not None and s.checks.kind is kind
                           and (not value or s.checks.value == value))
        return found[0] if found else None

    def condition(self, kind: Check, *values: str, state: str = "") -> Node:
        """The check of `kind` (a state: the one testing `state`) on `values`, its
        parameters in order: condition(Check.HOLDS, "cup") -> holding(object=cup)."""
        from diagbt_tui.bt.spec import condition

        name = self.checking(kind, state)
        if name is None:
            raise DiagbtError(f"no condition declares `checks: {{{kind.value}: ...}}`")
        return condition(name, **dict(zip(self.params[name], values, strict=False)))

    def state_of(self, name: str) -> str:
        """The one state a step sets ("" if it sets none or several): open -> "open"."""
        sets = self.of_step(name).sets
        return next(iter(sets.values())) if len(sets) == 1 else ""


_NONE = Semantics()
