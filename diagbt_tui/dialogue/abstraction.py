"""A lesson's steps as a parameterized skill: its name, its parameters, its words.

The things the taught request names become parameters, and every step's argument
naming one of them says the parameter instead:

    abstract("find my phone", entities)   # ("find", [Param("object", "object")],
                                          #  {"phone": "object"})
    abstract_node(look_for(object="phone"), {"phone": "object"})
    # look_for(object="{object}")

Only the parameters the steps use are kept (`settle` names the skill by those), and
the read-back says the request with each in words (`in_words`: "find something").
"""

from __future__ import annotations

import re
from collections.abc import Iterator, Sequence

from diagbt_tui.bt.spec import ArgValue, Node
from diagbt_tui.dialogue.lesson import Lesson, used_values
from diagbt_tui.dialogue.step_words import IT, PRONOUN_WORDS
from diagbt_tui.dialogue.wording import mentions, you_form
from diagbt_tui.language.entities import Entity
from diagbt_tui.memory.skill import Param, Skill

NAME_CHARS = 60  # a learned skill's name is its file's name: far below a file system's 255 bytes
_STOP_WORDS = frozenset({"the", "my", "a", "an", "your", "our", "this", "that", "please", "some"})
_PARAM_WORDS = {"object": "something", "place": "somewhere", "room": "a room",
                "door": "a door"}
_DETERMINER = re.compile(r"\b(?:the|my|a|an|your|this|that|our)\s+$")


def new_lesson(request: str, clause: str, depth: int, entities: Sequence[Entity],
               taken: set[str], replace: str | None = None) -> Lesson:
    """The lesson of `clause`, named and parameterized from its words, under a name no
    skill in `taken` has; with `replace`, a new version of that learned skill."""
    name, params, binding = abstract(clause, entities)
    if replace is not None:
        return Lesson(request, clause, replace, params, binding, depth, replaces=True)
    if name in taken:
        name = next(free_names(name, taken))
    return Lesson(request, clause, name, params, binding, depth)


def abstract(clause: str, entities: Sequence[Entity]) -> tuple[str, list[Param], dict[str, str]]:
    """Name, parameters and entity -> parameter binding of the skill `clause` teaches,
    before its steps are known: "find my phone" -> `find`, `object`, {phone: object}.

    A parameter may come from a thing, room or door the clause names, or a piece of
    furniture it names so that only one fits ("set the kitchen table"); the person
    ("make me a coffee") and furniture named by a word several share ("set the table")
    are no parameter. `settle` later keeps only the parameters the steps use."""
    params: list[Param] = []
    binding: dict[str, str] = {}
    for start, end, entity in mentions(clause, entities):
        if not _may_be_param(clause[start:end], entity, entities) or entity.id in binding:
            continue
        kind = entity.kind if entity.kind in ("room", "object", "door") else "place"
        name = kind if kind not in {p.name for p in params} else f"{kind}{len(params) + 1}"
        binding[entity.id] = name
        params.append(Param(name, kind))
    return skill_name(clause, entities, set(binding)), params, binding


def _may_be_param(said: str, entity: Entity, entities: Sequence[Entity]) -> bool:
    """Whether `entity`, named by the words `said`, can become a parameter (see `abstract`)."""
    if entity.kind == "user":
        return False
    if entity.kind in ("room", "object", "door"):
        return True
    words = said.lower()
    return not any(other.id != entity.id and words in other.words() for other in entities)


def skill_name(clause: str, entities: Sequence[Entity], params: set[str]) -> str:
    """The skill's name: the clause's verb phrase without the things that are its
    parameters (`params`, entity ids, or words one of them is called by) or the person;
    another thing it names stays, with its "the": "find my phone" -> find, "set the
    table" -> set_the_table, "make me a coffee" -> make_coffee."""
    text = clause.lower()
    words: list[str] = []
    at = 0
    bound = [e for e in entities if e.id in params]
    for start, end, entity in mentions(clause, entities):
        plain = re.findall(r"[a-z]+", text[at:start])
        is_param = entity.id in params or any(text[start:end] in e.words() for e in bound)
        if not is_param and entity.kind != "user":
            ends_in_the = bool(plain) and plain[-1] == "the"
            words += [w for w in plain if w not in _STOP_WORDS] + (["the"] if ends_in_the else [])
            words += [w for w in re.findall(r"[a-z]+", text[start:end])
                      if w == "the" or w not in _STOP_WORDS]
        else:
            words += [w for w in plain if w not in _STOP_WORDS]
        at = end
    words += [w for w in re.findall(r"[a-z]+", text[at:]) if w not in _STOP_WORDS]
    words = [w for w in words if w not in PRONOUN_WORDS]  # "it" is the parameter
    return "_".join(words)[:NAME_CHARS].rstrip("_") or "task"


def settle(lesson: Lesson, entities: Sequence[Entity], taken: set[str]) -> None:
    """Name the skill by the parameters its steps use (`Lesson.used_params`): "make me a
    coffee" whose steps name nobody is `make_coffee`, "get ready for bed" whose steps do
    not use the bed is `get_ready_for_bed`. A new version of a learned skill keeps its
    name."""
    if lesson.replaces:
        return
    kept = {p.name for p in lesson.used_params}
    params = {e for e, n in lesson.binding.items() if n in kept}
    name = skill_name(lesson.clause, entities, params)
    lesson.name = name if name not in taken else next(free_names(name, taken))


def in_words(lesson: Lesson, entities: Sequence[Entity]) -> str:
    """The skill as the read-back says it: the request with each parameter in words,
    "find my phone" -> "find something", "search the whole house for it" (it being the
    parameter) -> "search the whole house for something"; what is no parameter stays
    as said ("set the table", "make you a coffee")."""
    kept = {p.name: p.type for p in lesson.used_params}
    text = lesson.clause.strip().rstrip(".!?")
    found = mentions(text, entities)
    for start, end, entity in reversed(found):
        param = param_of(text[start:end].lower(), entity, lesson, entities)
        if param in kept:
            head = _DETERMINER.sub("", text[:start])
            text = head + _PARAM_WORDS.get(kept.pop(param), "something") + text[end:]
    for kind in kept.values():  # a parameter said as "it": the parent's thing
        text = IT.sub(_PARAM_WORDS.get(kind, "something"), text, count=1)
    return you_form(text)


def param_of(said: str, entity: Entity, lesson: Lesson,
             entities: Sequence[Entity]) -> str | None:
    """The parameter a mention of `entity` (by the words `said`) stands for, if any:
    its own, or that of the bound thing the same words name ("the mug": the blue mug
    the steps chose)."""
    if entity.id in lesson.binding:
        return lesson.binding[entity.id]
    return next((name for e in entities if e.id in lesson.binding and said in e.words()
                 for name in (lesson.binding[e.id],)), None)


def keep_chosen(lesson: Lesson, named: Sequence[str], entities: Sequence[Entity]) -> None:
    """Bind a parameter to the thing a step chose among those the lesson's words fit:
    "clean the mug" (the red mug or the blue one), then "pick up the blue mug" makes the
    blue mug the parameter's example, so "clean the red mug" later picks up the red one.
    Only while no step has used the parameter yet ("pick it up" took the first one)."""
    used = used_values(lesson)
    for start, end, entity in mentions(lesson.clause, entities):
        param = lesson.binding.get(entity.id)
        if param is None or "{" + param + "}" in used:
            continue
        words = lesson.clause[start:end].lower()
        chosen = next((e for e in named if e != entity.id and e not in lesson.binding
                       and any(x.id == e and words in x.words() for x in entities)), None)
        if chosen is not None:
            del lesson.binding[entity.id]
            lesson.binding[chosen] = param
            lesson.it = chosen if lesson.it in (None, entity.id) else lesson.it


def abstract_node(node: Node, binding: dict[str, str]) -> Node:
    """`node` with every argument naming a bound entity replaced by "{param}"."""
    if node.is_leaf:
        args: dict[str, ArgValue] = {
            k: ("{" + binding[v] + "}" if isinstance(v, str) and v in binding else v)
            for k, v in node.args
        }
        return node.with_args(**args)
    return node.with_children([abstract_node(c, binding) for c in node.children])


def free_names(base: str, taken: set[str]) -> Iterator[str]:
    """base_2, base_3, ...: the names after `base` that no skill has yet."""
    n = 2
    while True:
        if f"{base}_{n}" not in taken:
            yield f"{base}_{n}"
        n += 1


def inherit_it(child: Lesson, parent: Lesson) -> None:
    """A nested lesson whose step says "it" ("search the whole house for it") and names
    nothing is about the parent's thing: it takes the parent's parameter, so its own
    steps can say "it" too and the parent calls it with that thing."""
    if child.binding or not IT.search(child.clause.lower()) or not parent.binding:
        return
    entity, name = next(iter(parent.binding.items()))
    kind = next((p.type for p in parent.params if p.name == name), "object")
    child.binding[entity] = name
    child.params.append(Param(name, kind))


def describe_lesson(lesson: Lesson) -> str:
    """One line saying what the skill does: "find an object"."""
    verb = lesson.name.replace("_", " ")
    nouns = " ".join(f"a {p.type}" if p.type != "object" else "an object"
                     for p in lesson.used_params)
    return f"{verb} {nouns}".strip()


def synonym_phrase(lesson: Lesson) -> str:
    """The words to record for an existing skill: the whole clause when it names nothing."""
    return (lesson.clause.strip().lower() if not lesson.used_params
            else lesson.name.replace("_", " "))


def skill_text(skill: Skill) -> str:
    """What a skill does, in words to compare by meaning: its description, else its name."""
    return skill.description or skill.name.replace("_", " ")
