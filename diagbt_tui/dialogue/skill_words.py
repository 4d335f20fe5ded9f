"""Reading words against the skill memory (the session's half for it).

The understander is built over the skills and rebuilt whenever the memory changes (a
lesson saved, a synonym added); each reading gets the turn's context ("it" is the last
object a plan handled, "the door" one of the things named before). A lesson asked for
("let me teach you how to make tea") or needed first (dialogue.yaml's `learn_first`) is
found here too.
"""

from __future__ import annotations

import dataclasses
import re
from collections.abc import Mapping
from typing import TYPE_CHECKING, Any

from diagbt_tui.bt.spec import HERE_ROOM, Node, NodeType
from diagbt_tui.dialogue import resolve
from diagbt_tui.dialogue.asking_the_user import has_verb
from diagbt_tui.dialogue.conversation import Conversation
from diagbt_tui.dialogue.disambiguator import EVERYTHING_ANSWERED, Disambiguator
from diagbt_tui.dialogue.phrases import Phrases, normalise
from diagbt_tui.dialogue.teacher import Parsed
from diagbt_tui.errors import DiagbtError
from diagbt_tui.language.encoder import Encoder
from diagbt_tui.language.entities import Entity
from diagbt_tui.language.merger import Merger
from diagbt_tui.memory.skill import Skill

#: What a lesson may teach without a verb: one word that can only be the skill's name.
_ONE_NAME = re.compile(r"[a-z][a-z0-9_\-]*[0-9_\-][a-z0-9_\-]*|[a-z][a-z0-9]*")

if TYPE_CHECKING:
    from diagbt_tui.language.understand import Context


class SkillWords:
    """The session's reading of words; `Session` provides the state and the helpers
    declared here (declared for the type checker only, so no stand-in shadows the real one)."""

    disambiguator: Disambiguator
    encoder: Encoder
    entities: list[Entity]
    last_understanding: Any
    merger: Merger
    phrases: Phrases
    store: Any
    transcript_name: str | None
    habits: list[str]
    _knowledge: Any
    _understander: Any

    _step_asked: tuple[str, str, tuple[str, ...]] | None = None  # a lesson's "which door?"

    conversation: Conversation

    if TYPE_CHECKING:
        def _learnable(self, clause: str) -> bool:
            raise NotImplementedError

        def facts(self) -> dict[str, Any]:
            raise NotImplementedError

        def _name_of(self, entity_id: str) -> str:
            raise NotImplementedError

    def _contrast_rest(self, text: str) -> str | None:
        """What to do otherwise, if `text` is a contrast ("if you don't see it, tell me")."""
        match = self.merger.classify(text)
        return match.rest if match is not None and match.kind == "contrast" else None

    def _lesson_said(self, text: str) -> str | None:
        """What "let me teach you how to make tea" teaches ("make tea"; the phrase book's
        `teach_intro`); None for any other words, or nothing after them."""
        said = normalise(text)
        for intro in sorted(self.phrases.words.get("teach_intro", ()), key=len, reverse=True):
            rest = said[len(intro):].strip()
            # a task with a verb, or one word that can only be the name ("chore1": it
            # was taught as let_teach_how_to, which then caught every later lesson)
            if said.startswith(intro + " ") and (has_verb(rest) or _ONE_NAME.fullmatch(rest)):
                return rest
        return None

    def _learn_first(self, request: str) -> str | None:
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

    def _graph(self) -> Any:
        """The knowledge graph of the skill memory (rebuilt after the memory changes)."""
        from diagbt_tui.memory.graph import KnowledgeGraph

        if self._knowledge is None:
            self._knowledge = KnowledgeGraph.from_store(self.store)
        return self._knowledge

    def _skills(self) -> list[Skill]:
        return list(self.store.all())

    def _build_understander(self) -> None:
        from diagbt_tui.language.understand import Understander

        self._knowledge = None  # the memory changed: the graph is rebuilt on next use
        self._understander = Understander(self._skills(), self.entities, self.encoder)

    def _understand(self, text: str, resolved: Mapping[str, str] | None = None,
                    context: Context | None = None) -> Any:
        """What the language layer makes of `text`, read against the conversation (or
        `context`, for a lesson's step)."""
        from diagbt_tui.language.understand import Context

        if context is None:
            talk = self.conversation
            context = Context(last_object=talk.last_object, resolved=dict(resolved or {}),
                              earlier=tuple(talk.earlier), group=talk.group)
        try:
            understood = self._understander.understand(text, context)
        except DiagbtError as err:
            return Parsed("error", None, str(err))
        self.last_understanding = understood
        return understood

    def _parse_step(self, text: str, it: str | None) -> Parsed:
        asked, self._step_asked = self._step_asked, None
        chosen = self._step_chosen(text, asked) if asked is not None else None
        said = chosen or ""
        text = chosen or text
        from diagbt_tui.language.understand import Context

        # a lesson's "it" is its own thing (`it`), never the tv of a turn before
        lesson = Context(last_object=it or self.conversation.last_object, resolved={},
                         earlier=(), group=self.conversation.group)
        understood = self._understand(text, context=lesson)
        kind = understood.kind
        here = self._here_room_step(understood) if kind == "question" else None
        if here is not None:  # "leave the room": the robot's room when the step runs
            return Parsed("tree", here, text, said)
        problem: Any = getattr(understood, "problem", None)
        if kind == "question" and getattr(problem, "kind", "") == "ambiguous" and problem.options:
            self._step_asked = (text, str(problem.about), tuple(problem.options))
        if kind == "tree":
            return Parsed("tree", understood.tree, understood.text, said)
        if kind == "unknown":
            clause = str(getattr(understood, "clause", "") or text)
            if not self._learnable(clause):  # "maybe", "the red one": no step to teach
                return Parsed("error", None, text)
            return Parsed("unknown", None, clause)
        return Parsed(kind, None, understood.text)

    def _step_chosen(self, text: str, asked: tuple[str, str, tuple[str, ...]]) -> str | None:
        """"3", "the bedroom one" or "the bedroom door" right after a lesson asked which
        door a step meant: that step with the one chosen ("open the bedroom door"; it was
        "I didn't understand the step '3'", or a drive to the door); None for a step."""
        step, about, options = asked
        if has_verb(text):
            return None
        choice = resolve.choose(text, options, self.entities, self.facts(), self.phrases)
        if choice is None:
            return None
        return resolve.substitute(step, about, self._name_of(choice))

    def _here_room_step(self, understood: Any) -> Node | None:
        """A lesson's "leave the room" (the phrase book's `this_room` for a skill of its
        `here_room_steps`): the step with the room it is in when it runs, which no
        question can tell; None for any other question."""
        problem = getattr(understood, "problem", None)
        skill = self.store.get(str(getattr(problem, "skill", "") or ""))
        if (problem is None or problem.kind != "ambiguous" or skill is None
                or skill.name not in self.phrases.words.get("here_room_steps", ())
                or normalise(problem.about) not in self.phrases.words.get("this_room", ())):
            return None
        return Node(skill.node_type if skill.node_type is not NodeType.SUBTREE
                    else NodeType.ACTION, name=skill.name, args=((problem.param, HERE_ROOM),))

    def _remember_objects(self, tree: Node) -> None:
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

    def _save_skill(self, skill: Skill) -> Skill:
        """Store a taught skill with the steps its run needs in the tree, each marked as a
        repair (a give's pick and drive, a guard for each door on the way, open or closed
        now): the file holds what runs, in whatever state the doors are when it does."""
        if skill.tree is not None:
            guards = self.disambiguator.guards_for(skill.params)
            checked = self.disambiguator.check(skill.tree, EVERYTHING_ANSWERED, guards=guards)
            if checked.tree is not None and checked.conflict is None:
                skill = dataclasses.replace(skill, tree=self._with_habits(checked.tree))
        saved: Skill = self.store.save(skill)
        self._build_understander()
        return saved

    def _with_habits(self, tree: Node) -> Node:
        """`tree` with the guards of each habit on now, marked as repairs: a skill taught
        while the robot avoids obstacles avoids them wherever it runs."""
        for name in self.habits:
            habit = self.merger.habits[name]
            why = self.phrases.say("habit_in_skill", habit=habit.says)
            tree = self.merger.guard(tree, habit, why=why).tree
        return tree

    def _add_synonym(self, name: str, phrase: str) -> Skill:
        added: Skill = self.store.add_synonym(name, phrase)
        self._build_understander()
        return added

    def _provenance(self) -> dict[str, str]:
        try:
            from diagbt_tui.memory.store import taught_provenance

            return dict(taught_provenance(self.transcript_name))
        except ImportError:
            return {"source": "taught"}
