"""Reading words against the skill memory: `SkillReader`.

The understander is built over the skills and rebuilt whenever the memory changes (a
lesson saved, a synonym added); each reading gets the conversation's context ("it" is
the last object a plan handled, "the door" one of the things named before). A lesson
asked for ("let me teach you how to make tea") or needed first (dialogue.yaml's
`learn_first`) is found here too:

    reader.lesson_said("let me teach you how to make tea")   # "make tea"
"""

from __future__ import annotations

import dataclasses
import re
from collections.abc import Callable, Mapping, Sequence
from typing import TYPE_CHECKING, Any

from diagbt_tui.bt.spec import HERE_ROOM, Node, NodeType
from diagbt_tui.dialogue import resolve
from diagbt_tui.dialogue.answered import ALL_ANSWERED
from diagbt_tui.dialogue.conversation import Conversation
from diagbt_tui.dialogue.disambiguator import Disambiguator
from diagbt_tui.dialogue.lesson import Parsed
from diagbt_tui.dialogue.phrases import Phrases, name_of, normalise
from diagbt_tui.dialogue.skill_memory import SkillMemory
from diagbt_tui.dialogue.task_words import NOT_A_VERB, has_verb, learnable
from diagbt_tui.errors import DiagbtError
from diagbt_tui.language.encoder import Encoder
from diagbt_tui.language.entities import Entity
from diagbt_tui.language.merger import Merger
from diagbt_tui.memory.skill import Skill

if TYPE_CHECKING:  # both load slowly: at the first reading, not at import
    from diagbt_tui.language.understand import Context, Understander, Understanding
    from diagbt_tui.memory.graph import KnowledgeGraph

#: What a lesson may teach without a verb: one word that can only be the skill's name.
_ONE_NAME = re.compile(r"[a-z][a-z0-9_\-]*[0-9_\-][a-z0-9_\-]*|[a-z][a-z0-9]*")


class SkillReader:
    """What the language layer makes of the user's words, over the skill memory as it is."""

    def __init__(self, store: SkillMemory, entities: Sequence[Entity], encoder: Encoder,
                 phrases: Phrases, merger: Merger, disambiguator: Disambiguator,
                 conversation: Conversation, facts: Callable[[], dict[str, Any]],
                 transcript_name: str | None = None) -> None:
        self.store = store
        self.entities = list(entities)
        self.names = {e.id: e.name for e in self.entities}
        self.encoder = encoder
        self.phrases = phrases
        self.merger = merger
        self.disambiguator = disambiguator
        self.conversation = conversation
        self.facts = facts
        self.transcript_name = transcript_name
        self.last_understanding: Understanding | None = None  # parse_ms, runner-up margin
        self._knowledge: KnowledgeGraph | None = None
        self._step_asked: tuple[str, str, tuple[str, ...]] | None = None  # "which door?"
        self.understander = self._understander()

    def contrast_rest(self, text: str) -> str | None:
        """What to do otherwise, if `text` is a contrast ("if you don't see it, tell me")."""
        match = self.merger.classify(text)
        return match.rest if match is not None and match.kind == "contrast" else None

    def lesson_said(self, text: str) -> str | None:
        """What "let me teach you how to make tea" teaches ("make tea"; the phrase book's
        `teach_intro`); None for any other words, or nothing after them."""
        said = normalise(text)
        for intro in sorted(self.phrases.words.get("teach_intro", ()), key=len, reverse=True):
            rest = said[len(intro):].strip()
            # a task with a verb, or one word that can only be the name ("chore1")
            if said.startswith(intro + " ") and (has_verb(rest) or _ONE_NAME.fullmatch(rest)):
                return rest
        return None

    def learn_first(self, request: str) -> str | None:
        """The clause of `request` whose verb must be taught first (see dialogue.yaml).

        The type-B decision asks the knowledge graph: a verb that names a learned skill
        is known; one that only names a primitive by synonym is still to be taught.
        """
        if not self.phrases.learn_first:
            return None
        graph = self._graph()
        for clause in resolve.clauses(request):
            words = normalise(clause)
            for verb in self.phrases.learn_first:
                if not (words == verb or words.startswith(verb + " ")):
                    continue
                learned = [n for n in graph.lookup(verb)
                           if (s := self.store.get(n)) is not None and s.kind == "skill"]
                if not learned:
                    return clause
        return None

    def _graph(self) -> KnowledgeGraph:
        """The knowledge graph of the skill memory (rebuilt after the memory changes)."""
        from diagbt_tui.memory.graph import KnowledgeGraph

        if self._knowledge is None:
            self._knowledge = KnowledgeGraph.from_store(self.store)
        return self._knowledge

    def skills(self) -> list[Skill]:
        return list(self.store.all())

    def verbs(self) -> set[str]:
        """The first words of every action's and skill's name and synonyms ("go", "pick",
        "charge"). A check's words are states ("the X is open"), not verbs: with them
        "the bedroom door", an answer, would read as a task of its own."""
        verbs = set()
        for skill in self.skills():
            if skill.kind == "condition":
                continue
            for phrase in (skill.name.replace("_", " "), *skill.synonyms):
                first = normalise(phrase).split()[:1]
                verbs.update(first)
        return verbs - NOT_A_VERB

    def rebuild(self) -> None:
        """The memory changed: read against it from now on."""
        self.understander = self._understander()

    def _understander(self) -> Understander:
        from diagbt_tui.language.understand import Understander

        self._knowledge = None  # the graph is rebuilt on next use
        return Understander(self.skills(), self.entities, self.encoder)

    def understand(self, text: str, resolved: Mapping[str, str] | None = None,
                   context: Context | None = None) -> Understanding:
        """What the language layer makes of `text`, read against the conversation (or
        `context`, for a lesson's step)."""
        from diagbt_tui.language.understand import Context, Understanding

        if context is None:
            talk = self.conversation
            context = Context(last_object=talk.last_object, resolved=dict(resolved or {}),
                              earlier=tuple(talk.earlier), group=talk.group)
        try:
            understood = self.understander.understand(text, context)
        except DiagbtError as err:
            return Understanding("error", str(err))
        self.last_understanding = understood
        return understood

    def parse_step(self, text: str, it: str | None) -> Parsed:
        """A lesson's step as the teacher reads it (`it`: the lesson's own "it")."""
        from diagbt_tui.language.understand import Context

        asked, self._step_asked = self._step_asked, None
        chosen = self._step_chosen(text, asked) if asked is not None else None
        said = chosen or ""
        text = chosen or text
        # a lesson's "it" is its own thing (`it`), never the tv of a turn before
        lesson = Context(last_object=it or self.conversation.last_object, resolved={},
                         earlier=(), group=self.conversation.group)
        understood = self.understand(text, context=lesson)
        kind = understood.kind
        here = self._here_room_step(understood) if kind == "question" else None
        if here is not None:  # "leave the room": the robot's room when the step runs
            return Parsed("tree", here, text, said)
        problem = understood.problem
        if kind == "question" and problem is not None and problem.kind == "ambiguous" \
                and problem.options:
            self._step_asked = (text, str(problem.about), tuple(problem.options))
        if kind == "tree":
            return Parsed("tree", understood.tree, understood.text, said)
        if kind == "unknown":
            clause = understood.clause or text
            if not learnable(clause, self.phrases):  # "maybe", "the red one": nothing to teach
                return Parsed("error", None, text)
            return Parsed("unknown", None, clause)
        return Parsed(kind, None, understood.text)

    def _step_chosen(self, text: str, asked: tuple[str, str, tuple[str, ...]]) -> str | None:
        """"3", "the bedroom one" or "the bedroom door" right after a lesson asked which
        door a step meant: that step with the one chosen ("open the bedroom door"); None
        for a step."""
        step, about, options = asked
        if has_verb(text):
            return None
        choice = resolve.choose(text, options, self.entities, self.facts(), self.phrases)
        if choice is None:
            return None
        return resolve.substitute(step, about, name_of(self.names, choice))

    def _here_room_step(self, understood: Understanding) -> Node | None:
        """A lesson's "leave the room" (the phrase book's `this_room` for a skill of its
        `here_room_steps`): the step with the room it is in when it runs, which no
        question can tell; None for any other question."""
        problem = understood.problem
        skill = self.store.get(problem.skill if problem is not None else "")
        if (problem is None or problem.kind != "ambiguous" or skill is None
                or skill.name not in self.phrases.words.get("here_room_steps", ())
                or normalise(problem.about) not in self.phrases.words.get("this_room", ())):
            return None
        return Node(skill.node_type if skill.node_type is not NodeType.SUBTREE
                    else NodeType.ACTION, name=skill.name, args=((problem.param, HERE_ROOM),))

    def remember_objects(self, tree: Node) -> None:
        """Who "it" is next turn: the last object the plan handles, and every thing it
        names (a device, door or container fits "turn it off", "close it"); "them" is
        all it names, when several."""
        named = [v for leaf in tree.leaves() for v in leaf.arg_map.values()
                 if any(e.id == v and e.kind not in ("room", "user") for e in self.entities)]
        self.conversation.group = tuple(dict.fromkeys(str(v) for v in named))
        for leaf in tree.leaves():
            for value in leaf.arg_map.values():
                entity = next((e for e in self.entities if e.id == value), None)
                if entity is None or entity.kind in ("room", "user"):
                    continue
                self.conversation.mention(entity.id, entity.kind == "object")

    def save_skill(self, skill: Skill) -> Skill:
        """Store a taught skill with the steps its run needs in the tree, each marked as a
        repair (a give's pick and drive, a guard for each door on the way, open or closed
        now): the file holds what runs, in whatever state the doors are when it does."""
        if skill.tree is not None:
            guards = self.disambiguator.guards_for(skill.params)
            checked = self.disambiguator.check(skill.tree, ALL_ANSWERED, guards=guards)
            if checked.tree is not None and checked.conflict is None:
                skill = dataclasses.replace(skill, tree=self._with_habits(checked.tree))
        saved = self.store.save(skill)
        self.rebuild()
        return saved

    def _with_habits(self, tree: Node) -> Node:
        """`tree` with the guards of each habit on now, marked as repairs: a skill taught
        while the robot avoids obstacles avoids them wherever it runs."""
        for name in self.conversation.habits:
            habit = self.merger.habits[name]
            why = self.phrases.say("habit_in_skill", habit=habit.says)
            tree = self.merger.guard(tree, habit, why=why).tree
        return tree

    def add_synonym(self, name: str, phrase: str) -> Skill:
        added = self.store.add_synonym(name, phrase)
        self.rebuild()
        return added

    def provenance(self) -> dict[str, str]:
        from diagbt_tui.memory.store import taught_provenance

        return dict(taught_provenance(self.transcript_name))
