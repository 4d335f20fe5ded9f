"""Back-translation: a tree said in plain English, from templates kept as data.

The combiner embeds these sentences to pick the candidate nearest the instruction,
and the robot says them ("I'll go to the kitchen and pick up the bowl."). Templates
live in `skills/templates.yaml`; a skill with no template is said by its name's words.
"""

from __future__ import annotations

import re
from collections.abc import Mapping
from dataclasses import dataclass, field
from functools import lru_cache
from pathlib import Path
from typing import Any

import yaml

from diagbt_tui import paths
from diagbt_tui.bt.spec import Node, NodeType, StopOn
from diagbt_tui.errors import FileFormatError

Names = Mapping[str, str]


@dataclass(frozen=True)
class Agreement:
    """Number agreement: "the keys are on the shoe rack", not "the keys is".

    A name is plural when its last word ends in one of `plural` and in none of
    `singular` ("keys", not "glass" or "bus"); a verb right after a placeholder that
    names a plural thing takes its plural form (`verbs`), and so does a pronoun written
    as the placeholder's format spec, `{held:it}` ("it", "them"; `pronouns`). Data from
    a phrase file's `agreement` section, so a world with "scissors" or "glasses" needs
    no code.
    """

    verbs: Mapping[str, str]
    plural: tuple[str, ...] = ("s",)
    singular: tuple[str, ...] = ("ss", "us", "is")
    pronouns: Mapping[str, str] = field(default_factory=lambda: {"it": "them"})

    @classmethod
    def from_data(cls, data: object) -> Agreement:
        section = data if isinstance(data, Mapping) else {}
        return cls({str(k): str(v) for k, v in (section.get("verbs") or {}).items()},
                   tuple(str(e) for e in section.get("plural_endings") or ("s",)),
                   tuple(str(e) for e in section.get("singular_endings") or ("ss", "us", "is")),
                   {str(k): str(v) for k, v in
                    (section.get("pronouns") or {"it": "them"}).items()})

    def pronoun(self, name: str, singular: str) -> str:
        """The pronoun `singular` ("it") for the thing called `name` ("them" for "the keys")."""
        return self.pronouns.get(singular, singular) if self.is_plural(name) else singular

    def is_plural(self, name: str) -> bool:
        words = name.lower().split()
        last = words[-1] if words else ""
        return (len(last) > 2 and last.endswith(self.plural)
                and not last.endswith(self.singular))

    def apply(self, template: str, values: Mapping[str, object]) -> str:
        """`template` with the verbs after plural placeholders made plural."""
        for key, value in values.items():
            if not isinstance(value, str) or not self.is_plural(value):
                continue
            for one, many in self.verbs.items():
                template = re.sub(rf"\{{{re.escape(key)}\}} {re.escape(one)}\b",
                                  f"{{{key}}} {many}", template)
        return template


class Templates:
    """The loaded template file, with the functions that use it."""

    def __init__(self, data: Mapping[str, Any]) -> None:
        self.leaves: dict[str, str] = dict(data.get("leaves") or {})
        self.conditions: dict[str, list[str]] = {
            k: list(v) for k, v in (data.get("conditions") or {}).items()}
        self.defaults: dict[str, Any] = dict(data.get("defaults") or {})
        self.shapes: dict[str, str] = dict(data.get("shapes") or {})
        self.phrases: dict[str, str] = dict(data.get("phrases") or {})
        self.perspective: dict[str, str] = {
            str(k): str(v) for k, v in (data.get("perspective") or {}).items()}
        self.agreement = Agreement.from_data(data.get("agreement"))

    # --- robot phrases ------------------------------------------------------------------
    def phrase(self, key: str, **values: object) -> str:
        return _format(self.phrases.get(key, key), values)

    def options(self, displays: list[str]) -> str:
        """"the red mug or the blue mug"; "a, b or c"."""
        if len(displays) <= 1:
            return "".join(displays)
        join = self.phrases.get("options_join", ", ")
        return join.join(displays[:-1]) + self.phrases.get("options_or", " or ") + displays[-1]

    def user_view(self, words: str) -> str:
        """The user's words as the robot says them back: "my phone" -> "your phone"."""
        return " ".join(self.perspective.get(w, w) for w in words.split())

    # --- trees --------------------------------------------------------------------------
    def back_translate(self, node: Node, names: Names | None = None) -> str:
        """`node` in plain English, entities by their display names."""
        return _Say(self, names or {}).node(node)

    def branch_label(self, node: Node, names: Names | None = None) -> str:
        """An if_then_else's label: "if the fridge is open: close the fridge; otherwise
        nothing"."""
        return _Say(self, names or {}).branch_label(node)


class _Say:
    def __init__(self, t: Templates, names: Names) -> None:
        self.t = t
        self.names = names

    def entity(self, value: object) -> str:
        text = str(value)
        if text in self.names:
            return self.names[text]
        if text.startswith("{") and text.endswith("}"):  # a loop's item: "go to it"
            return str(self.t.defaults.get("item", "it"))
        if isinstance(value, str) and ("_" in text or (text.isidentifier() and text.islower())):
            return _format(self.t.defaults.get("entity", "the {name}"),
                           {"name": text.replace("_", " ")})
        return text

    def leaf(self, node: Node, negated: bool = False) -> str:
        values: dict[str, object] = {k: self._arg(k, v) for k, v in node.args}
        if "seconds" in values:
            values["duration"] = duration(values["seconds"])
        words = node.name.replace("_", " ")
        args = self.t.defaults.get("args_join", " and ").join(str(v) for v in values.values())
        values.update(words=words, args=args, name=node.name)
        if node.type is NodeType.CONDITION:
            forms = self.t.conditions.get(node.name) or self.t.defaults.get(
                "condition", ["{words} {args}", "not {words} {args}"])
            form = self.t.agreement.apply(forms[1 if negated else 0], values)
            return _format(form, values).strip()
        if negated:
            return _format(self.t.shapes.get("inverter", "not {child}"),
                           {"child": self.leaf(node)})
        template = self.t.leaves.get(node.name) or self.t.defaults.get("action", "{words} {args}")
        return _format(self.t.agreement.apply(template, values), values).strip()

    def _arg(self, key: str, value: object) -> str:
        if key in ("text", "seconds") or not isinstance(value, str):
            return str(value)
        return self.entity(value)

    def cond(self, node: Node) -> str:
        """A check: a condition, its negation, or checks joined by and / or."""
        if node.type is NodeType.CONDITION:
            return self.leaf(node)
        if node.type is NodeType.INVERTER and node.child.type is NodeType.CONDITION:
            return self.leaf(node.child, negated=True)
        if node.type is NodeType.SEQUENCE and all(_is_check(c) for c in node.children):
            return self.s("cond_join", " and ").join(self.cond(c) for c in node.children)
        if node.type is NodeType.FALLBACK and all(_is_check(c) for c in node.children):
            return self.s("cond_or", " or ").join(self.cond(c) for c in node.children)
        return self.node(node)

    def s(self, key: str, default: str) -> str:
        return self.t.shapes.get(key, default)

    def node(self, node: Node) -> str:
        t = node.type
        if node.is_leaf:
            return self.leaf(node)
        if t is NodeType.ALWAYS_SUCCESS:
            return self.s("nothing", "nothing")
        if t is NodeType.IF_THEN_ELSE:
            return self.conditional(node)
        if t is NodeType.FOR_EACH:
            return self.loop(node)
        if t is NodeType.WHILE_DO_ELSE:
            return self.while_loop(node)
        if t is NodeType.INVERTER:
            if node.child.type is NodeType.CONDITION:
                return self.leaf(node.child, negated=True)
            return _format(self.s("inverter", "not {child}"), {"child": self.node(node.child)})
        if t is NodeType.SEQUENCE:
            return self.sequence(node)
        if t is NodeType.FALLBACK:
            return self.fallback(node)
        if t is NodeType.PARALLEL:
            parts = [self.node(c) for c in node.children]
            if len(parts) == 2:
                return _format(self.s("parallel", "{first} while {rest}"),
                               {"first": parts[0], "rest": parts[1]})
            return _format(self.s("parallel_long", "at the same time {all}"),
                           {"all": self.join(parts)})
        return self.decorator(node)

    def conditional(self, node: Node) -> str:
        """if_then_else in words: "if C, X" (no else, or nothing to do otherwise), "if C, X,
        otherwise Y"; a 2-child one is a guard that fails, said the same way."""
        cond, then = node.children[0], node.children[1]
        values = {"cond": self.cond(cond), "then": self.node(then)}
        if len(node.children) == 2 or node.children[2].type is NodeType.ALWAYS_SUCCESS:
            return _format(self.s("guard", "if {cond}, {then}"), values)
        values["else"] = self.node(node.children[2])
        return _format(self.s("guard_else", "if {cond}, {then}, otherwise {else}"), values)

    def while_loop(self, node: Node) -> str:
        """while_do_else in words: "while the fridge is open, say 'hello' and wait 2
        seconds again and again", "wait while the tv is off" (the loop of a pause only);
        any other one "while C, X, otherwise Y" (no else: "otherwise fail")."""
        cond, do, *rest = node.children
        values = {"cond": self.cond(cond), "then": self.node(do),
                  "else": self.node(rest[0]) if rest else self.s("fail", "fail")}
        if rest and rest[0].type is NodeType.ALWAYS_SUCCESS \
                and do.type is NodeType.KEEP_RUNNING_UNTIL_FAILURE:
            if _only_waits(do.child):
                return _format(self.s("wait_while", "wait while {cond}"), values)
            values["child"] = self.node(do.child)
            return _format(self.s("while_loop", "while {cond}, {child} again and again"),
                           values)
        return _format(self.s("while_else", "while {cond}, {then}, otherwise {else}"), values)

    def branch_label(self, node: Node) -> str:
        """An if_then_else as the plan pane labels it: "if the fridge is open: close the
        fridge; otherwise nothing" (a 2-child one: "...; otherwise fail")."""
        cond, then, *rest = node.children
        otherwise = self.node(rest[0]) if rest else self.s("fail", "fail")
        return _format(self.s("branch_label", "if {cond}: {then}; otherwise {else}"),
                       {"cond": self.cond(cond), "then": self.node(then), "else": otherwise})

    def loop(self, node: Node) -> str:
        """for_each in words: "for each room: go to it and look for the phone"."""
        values = {"set": set_words(node.over), "child": self.node(node.child),
                  "var": node.var}
        key = "for_each_until" if node.stop_on is StopOn.SUCCESS else "for_each"
        default = ("{child}, trying each of {set} until one succeeds"
                   if key == "for_each_until" else "for each of {set}: {child}")
        return _format(self.s(key, default), values)

    def decorator(self, node: Node) -> str:
        t = node.type
        child = node.child
        if t is NodeType.RETRY and child.type is NodeType.SEQUENCE and len(child.children) > 1 \
                and _is_check(child.children[-1]):
            cond = self.cond(child.children[-1])
            if len(child.children) == 2 and _only_waits(child.children[0]):
                return _format(self.s("wait_until", "wait until {cond}"), {"cond": cond})
            body = self.node(child.with_children(child.children[:-1])) \
                if len(child.children) > 2 else self.node(child.children[0])
            return _format(self.s("until", "keep trying to {child} until {cond}"),
                           {"child": body, "cond": cond})
        values = {"child": self.node(child), "times": node.times, "attempts": node.attempts,
                  "seconds": f"{node.seconds:g}" if node.seconds is not None else "",
                  "duration": duration(node.seconds) if node.seconds is not None else ""}
        key = {NodeType.REPEAT: "repeat", NodeType.RETRY: "retry", NodeType.TIMEOUT: "timeout",
               NodeType.FORCE_SUCCESS: "force_success",
               NodeType.KEEP_RUNNING_UNTIL_FAILURE: "keep_running"}.get(t, "")
        if not key:
            return self.node(child)
        if t is NodeType.REPEAT and node.times == 1:
            key = "repeat_once"
        return _format(self.s(key, "{child}"), values)

    def sequence(self, node: Node) -> str:
        kids = list(node.children)
        if kids and all(_is_check(c) for c in kids):  # checks only: "X and Y", not "if X, Y"
            return self.cond(node)
        if len(kids) > 1 and _is_check(kids[0]):
            checks = []
            while len(kids) > 1 and _is_check(kids[0]):
                checks.append(self.cond(kids.pop(0)))
            then = self.join([self.node(c) for c in kids])
            return _format(self.s("guard", "if {cond}, {then}"),
                           {"cond": self.s("cond_join", " and ").join(checks), "then": then})
        return self.join([self.node(c) for c in kids])

    def fallback(self, node: Node) -> str:
        kids = list(node.children)
        first = kids[0]
        if len(kids) == 2 and _is_check(first) and not _is_check(kids[1]):
            if first.type is NodeType.INVERTER:  # a step done only if a check holds
                return _format(self.s("if_step", "{then} if {cond}"),
                               {"then": self.node(kids[1]), "cond": self.cond(first.child)})
            return _format(self.s("unless", "{then} unless {cond}"),
                           {"then": self.node(kids[1]), "cond": self.cond(first)})
        parts = [self.node(c) for c in kids]
        return self.s("fallback_join", ", otherwise ").join(parts)

    def join(self, parts: list[str]) -> str:
        if len(parts) == 1:
            return parts[0]
        last = self.s("sequence_last", " and ") if len(parts) == 2 else self.s(
            "sequence_last_long", ", and then ")
        return self.s("sequence_join", ", ").join(parts[:-1]) + last + parts[-1]


def set_words(over: str) -> str:
    """A for_each's set as words: "rooms" -> "the rooms", "things_at:kitchen_table" -> "the
    things at the kitchen table", "a;b" -> "a, b"."""
    if ";" in over:
        return ", ".join(part.strip().replace("_", " ") for part in over.split(";") if part)
    head, _, place = over.partition(":")
    words = head.replace("_", " ")
    return f"the {words} {place.replace('_', ' ')}".strip() if place else f"the {words}"


def _is_check(node: Node) -> bool:
    if node.type is NodeType.CONDITION:
        return True
    if node.type is NodeType.INVERTER:
        return _is_check(node.child)
    if node.type in (NodeType.SEQUENCE, NodeType.FALLBACK):
        return all(_is_check(c) for c in node.children)
    return False


class _Default(dict):  # type: ignore[type-arg]
    def __missing__(self, key: str) -> str:
        return ""



def duration(seconds: object) -> str:
    """A length of time as a person says it: "1 second", "20 seconds", "2 minutes",
    "1 hour" (whole minutes and hours only; "90 seconds" stays in seconds)."""
    try:
        value = float(str(seconds))
    except ValueError:
        return f"{seconds} seconds"
    for size, unit in ((3600, "hour"), (60, "minute"), (1, "second")):
        if value >= size and value % size == 0:
            n = int(value // size)
            return f"{n} {unit}" if n == 1 else f"{n} {unit}s"
    return f"{value:g} seconds"

def _format(template: str, values: Mapping[str, object]) -> str:
    try:
        return " ".join(template.format_map(_Default(values)).split())
    except (ValueError, IndexError, KeyError):
        return template


def default_templates_path() -> Path:
    return paths.shipped_skills_dir() / "templates.yaml"


@lru_cache(maxsize=8)
def load_templates(path: str | None = None) -> Templates:
    """Read a template file (the shipped one by default); cached per path."""
    where = Path(path) if path else default_templates_path()
    try:
        data = yaml.safe_load(where.read_text(encoding="utf-8"))
    except OSError as err:
        raise FileFormatError(where, f"cannot read: {err.strerror}") from None
    except yaml.YAMLError:
        raise FileFormatError(where, "not valid YAML") from None
    if not isinstance(data, Mapping):
        raise FileFormatError(where, "a template file is a mapping")
    return Templates(data)


def back_translate(node: Node, names: Names | None = None,
                   templates: Templates | None = None) -> str:
    """`node` in plain English with the shipped templates: "open the bedroom door and ..."."""
    return (templates or load_templates()).back_translate(node, names)


def _only_waits(node: Node) -> bool:
    """A step that takes nothing but a time (`wait(seconds)`): "wait until X" is said
    of a retry of it and a check."""
    return node.is_leaf and bool(node.args) and {k for k, _ in node.args} == {"seconds"}
