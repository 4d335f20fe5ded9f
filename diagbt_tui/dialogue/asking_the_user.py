"""The robot's questions to the user, when a request cannot run as said: `Asker`.

Which one of several things is meant ("the door": the one on the way, else asked), what
an unknown word names, whether to put down what the gripper holds or search for a thing
nobody has seen, a step of the wrong kind ("switch on the bed", said, not asked), a
misspelled verb ("swich on the tv": "Did you mean ...?"), and words no skill covers
(taught at once, or offered to be learned). Each question is left on the conversation:

    asker.ask_which("close the door", understood)   # conversation.question: WhichOne(...)
"""

from __future__ import annotations

import re
from collections.abc import Callable, Mapping, Sequence
from typing import Any

from diagbt_tui.bt.spec import Node
from diagbt_tui.dialogue import resolve
from diagbt_tui.dialogue.conversation import Conversation
from diagbt_tui.dialogue.disambiguator import Conflict, ConflictKind, Disambiguator
from diagbt_tui.dialogue.gathering import room_of
from diagbt_tui.dialogue.phrases import Phrases, capitalised, join_words, name_of, normalise
from diagbt_tui.dialogue.putting import steps_before
from diagbt_tui.dialogue.questions import (
    ConflictQuestion,
    OfferToTeach,
    Respell,
    UnknownName,
    WhichOne,
    yes_no,
)
from diagbt_tui.dialogue.reply import Reply, ReplyKind
from diagbt_tui.dialogue.skill_words import SkillReader
from diagbt_tui.dialogue.speech import PlanSpeaker
from diagbt_tui.dialogue.task_words import NOT_A_VERB, has_verb, learnable
from diagbt_tui.dialogue.turns import Turns
from diagbt_tui.dialogue.user_answers import UserAnswers
from diagbt_tui.dialogue.wording import mentions, you_form
from diagbt_tui.dialogue.world_access import DialogueWorld, doors_on_way
from diagbt_tui.language.encoder import Encoder
from diagbt_tui.language.entities import Entity
from diagbt_tui.language.parser import normalise as parser_normalise
from diagbt_tui.language.references import tokens
from diagbt_tui.language.understand import Understanding
from diagbt_tui.memory.semantics import Meanings
from diagbt_tui.memory.skill import Skill

#: rapidfuzz ratio above which an unknown first word is a misspelled verb ("swich", "opne")
RESPELL_SCORE = 75


class Asker:
    """Asks the user about a request of the conversation that cannot run as said."""

    def __init__(self, conversation: Conversation, world: DialogueWorld,
                 entities: Sequence[Entity], *, reader: SkillReader, answering: UserAnswers,
                 disambiguator: Disambiguator, encoder: Encoder, phrases: Phrases,
                 speaker: PlanSpeaker, meanings: Meanings,
                 facts: Callable[[], dict[str, Any]], turns: Turns) -> None:
        self.conversation = conversation
        self.world = world
        self.entities = list(entities)
        self.names = {e.id: e.name for e in self.entities}
        self.reader, self.answering, self.disambiguator = reader, answering, disambiguator
        self.encoder, self.phrases, self.speaker = encoder, phrases, speaker
        self.meanings, self.facts, self.turns = meanings, facts, turns

    def _the(self, entity_id: str) -> str:
        return name_of(self.names, entity_id)

    def _doors_on_way(self, target: str) -> list[str]:
        return doors_on_way(self.world, target)

    def _learnable(self, clause: str) -> bool:
        return learnable(clause, self.phrases)

    def ask_which(self, request: str, understood: Understanding) -> list[Reply]:
        options = tuple(understood.options)
        about = understood.about
        problem = understood.problem
        if understood.question_type == "missing_argument":
            return [self._wrong_thing(request, understood)]
        if not options or understood.question_type == "unknown_entity" or (
                not any(o in self.names for o in options)):
            return self.ask_unknown_entity(request, about, options,
                                           problem.param_type if problem is not None else "")
        states = problem.states if problem is not None else ()
        options = resolve.in_states(options, states, self.facts())
        if states and len(options) == 1:  # "close the open door" and one door is open
            said = resolve.substitute(request, about, self._the(options[0]))
            if said != request:
                return self.turns.dispatch(said)
        here = self._room_meant(understood, about, options)
        if here is not None:  # "leave the room": the one the robot is in then
            # "get out of here" says "this room" only once rewritten (skills/grammar.yaml)
            for words in (request, parser_normalise(request, self.reader.understander.grammar)):
                said = resolve.substitute(words, about, self._the(here))
                if said != words:
                    return self.turns.dispatch(said)
        on_way = self._on_the_way(request, options)
        if len(on_way) == 1:  # "go to the bedroom and close the door behind you"
            said = resolve.substitute(request, about, self._the(on_way[0]))
            if said != request:
                return self.turns.dispatch(said)
        options = tuple(on_way) or options  # only the doors on the way are meant
        means = self.meanings.of_step(problem.skill if problem is not None else "")
        param = problem.param if problem is not None else ""
        why = {o: None if on_way else  # the drive changes them: not as they are now
               resolve.not_meant(o, means, param, self.facts())
               for o in options}
        meant = tuple(o for o in options if why[o] is None)
        if not meant:  # "pick up the mug" with both mugs handed over: said, not asked
            return self._none_meant(why)
        if len(meant) == 1 and len(options) > 1:  # "open the door" and one door is shut
            said = resolve.substitute(request, about, self._the(meant[0]))
            if said != request:
                return self.turns.dispatch(said)
        options = meant
        self.conversation.question = WhichOne(request, about, options)
        labels = tuple(self.speaker.the(o) for o in options)
        noun = normalise(about).split()[-1] if about else "one"
        text = self.phrases.say("which", about=noun, choices=join_words(list(labels), "or"))
        return [Reply(ReplyKind.QUESTION, text, labels, options)]

    def _none_meant(self, why: Mapping[str, tuple[str, str] | None]) -> list[Reply]:
        """What rules out every option, one line per reason: "You have the red mug and
        the blue mug: I can't take things from a person.", "The fridge is already closed."."""
        notes = [(reason[0], option, reason[1]) for option, reason in why.items()
                 if reason is not None]
        return [Reply(ReplyKind.INFO, text) for text in self.speaker.notes(notes)]

    def _room_meant(self, understood: Understanding, about: str,
                    options: Sequence[str]) -> str | None:
        """Among rooms, the phrase book's `this_room` ("leave the room", "get out of this
        room") is the room the plan has the robot in at that step, the hallway too; None
        for other words, a drive to a room ("go to the room" is still asked), or a place the plan
        cannot tell (after leaving a room for one of several)."""
        by_id = {e.id: e for e in self.entities}
        if (normalise(about) not in self.phrases.words.get("this_room", ()) or not options
                or any(o not in by_id or by_id[o].kind != "room" for o in options)):
            return None
        drive = self.reader.understander.grammar.room_step()
        skill = understood.problem.skill if understood.problem is not None else ""
        if drive is not None and skill == drive[0]:
            return None
        before = steps_before(understood)
        if before is None:
            return None
        _, spot = self.disambiguator.after(before)
        room = room_of(spot, self.entities)
        if room is None and not before:
            room = str(self.facts().get("robot_room") or "") or None
        return room

    def _on_the_way(self, request: str, options: Sequence[str]) -> list[str]:
        """The doors of `options` on the way to the places `request` names ("go to the
        bedroom and close the door": the bedroom door), nearest first; only the last
        when the door is the one "behind" the robot (the phrase book's `behind`), none
        when no door or just one is an option."""
        index = self.reader.understander.grounder.index
        places = [m.ids[0] for m in index.mentions(tokens(normalise(request)), frozenset())
                  if len(m.ids) == 1 and index.entities[m.ids[0]].kind != "door"]
        doors = dict.fromkeys(d for place in places for d in self._doors_on_way(place))
        fits = [d for d in doors if d in options]
        said = f" {normalise(request)} "
        if fits and any(f" {w} " in said for w in self.phrases.words.get("behind", ())):
            return fits[-1:]  # the last door passed is the one behind it
        return fits if len(options) > 1 else []

    def _wrong_thing(self, request: str, understood: Understanding) -> Reply:
        """A step whose thing is of the wrong kind ("switch on the bed"): say so, ask nothing."""
        problem = understood.problem
        kind = problem.param_type if problem is not None else ""
        kind = "thing or place" if kind in ("", "any", "place") else kind
        if kind == "number":  # "wait", "go to the couch and wait there": a time is missing
            skill = (problem.skill if problem is not None else "") or you_form(request).strip()
            return Reply(ReplyKind.ERROR,
                         self.phrases.say("needs_number", verb=skill.replace("_", " ")))
        if not mentions(request, self.entities):  # "switch on": nothing named at all
            if not has_verb(request):  # "it's dark in here": no step at all
                return Reply(ReplyKind.ERROR, self.phrases.say("not_understood", text=request))
            verb = you_form(request).strip()
            return Reply(ReplyKind.ERROR, self.phrases.say("needs_thing", verb=capitalised(verb),
                                                   kind=kind))
        need = f"an {kind}" if kind[:1] in "aeiou" else f"a {kind}"
        step = (problem.about if problem is not None else "") or request  # the step alone
        if set(normalise(step).split()[:1]) & NOT_A_VERB:  # "the bathroom": no verb
            return Reply(ReplyKind.ERROR,
                         self.phrases.say("what_to_do_with", thing=you_form(step)))
        return Reply(ReplyKind.ERROR,
                     self.phrases.say("wrong_thing", what=you_form(step), need=need))

    def ask_unknown_entity(self, request: str, about: str, options: Sequence[str],
                            arg_type: str = "") -> list[Reply]:
        word = resolve.strip_article(about) or about
        index = self.reader.understander.grounder.index
        unlike = (index.not_plural_of.get(normalise(word), set())
                  if normalise(word) in self.reader.understander.grammar.word_set("not_plurals")
                  else None)
        near = tuple(o for o in options if o in self.names) or tuple(
            resolve.nearest_entities(word, self.entities, self.encoder, arg_type=arg_type,
                                     unlike=unlike))
        self.conversation.question = UnknownName(request, about, near)
        labels = tuple(self.speaker.the(o) for o in near)
        if near:
            text = self.phrases.say("unknown_entity", word=word,
                                    choices=join_words(list(labels), "or"))
        else:
            text = self.phrases.say("unknown_entity_none", word=word)
        return [Reply(ReplyKind.QUESTION, text, labels, near)]

    def ask_conflict(self, conflict: Conflict, tree: Node, request: str,
                      answered: set[tuple[str, str]]) -> list[Reply]:
        self.conversation.question = ConflictQuestion(request, conflict=conflict, tree=tree,
                               answered=set(answered))
        self._remember_asked(conflict.subject)  # "no", then "find it": the thing asked about
        thing = self.speaker.the(conflict.subject)
        if conflict.kind is ConflictKind.HOLDING_OTHER:
            now = self.facts().get("holding") == conflict.held  # or a step before picks it
            text = self.phrases.say("holding_other" if now else "holding_other_then",
                                    held=self.speaker.the(conflict.held))
        elif conflict.kind is ConflictKind.EMPTY_VESSEL:
            text = self.phrases.say("empty_vessel", thing=thing)
        else:
            text = self.phrases.say("unknown_place", thing=thing)
        return [yes_no(text)]

    def _it_named(self, clause: str) -> str:
        """`clause` with its "it" (the phrase book's `it`) said as the last thing talked
        about, when it names nothing else; else `clause` as it is."""
        it = self.conversation.last_object
        words = "|".join(re.escape(w) for w in self.phrases.words.get("it", ()))
        if it is None or not words or mentions(clause, self.entities):
            return clause
        return re.sub(rf"\b(?:{words})\b", self.speaker.the(it), clause, count=1,
                      flags=re.IGNORECASE)

    def _remember_asked(self, thing: str) -> None:
        """Who "it" is after a question about `thing`, answered or dropped."""
        if any(e.id == thing and e.kind == "object" for e in self.entities):
            self.conversation.mention(thing, is_object=True)

    def unknown(self, request: str, understood: Understanding) -> list[Reply]:
        clause = understood.clause or request
        words = normalise(clause).split()
        if not self._learnable(clause):  # "the green one", "{a: [1]}", "done": no verb
            return [Reply(ReplyKind.ERROR, self.phrases.say("not_understood", text=request))]
        respelled = self._respelled(request, words[0])
        if respelled is not None:  # "swich on the tv": a known verb misspelled, not a lesson
            self.conversation.question = Respell(request, about=respelled, options=(clause,))
            return [yes_no(self.phrases.say("did_you_mean_verb", text=respelled))]
        return self.offer_to_learn(request, clause)

    def offer_to_learn(self, request: str, clause: str) -> list[Reply]:
        """A clause no skill covers: teach it at once when it names things, else ask."""
        named = self._it_named(clause)
        if named != clause:  # "find it" after "Shall I look for the phone?": find the phone
            request, clause = resolve.substitute(request, clause, named), named
        if mentions(clause, self.entities):
            return self.answering.start_lesson(request, clause)
        self.conversation.question = OfferToTeach(request, about=clause)
        text = self.phrases.say("cant_do", what=you_form(clause),
                                abilities=join_words(list(self.phrases.abilities)))
        return [yes_no(text)]

    def poorly_read(self, request: str, understood: Understanding) -> str | None:
        """The step of `request` to offer to learn when the question about it only comes
        from a verb the step merely starts with: the step has words no skill or thing
        explains ("get ready for bed": pick, with "ready" left over), its skill was only
        guessed by similarity ("set the table" is no "set down"), or it names a thing
        nobody knows indefinitely and like no known name ("get some air"). None for a
        question worth asking: "switch on the bed", "put the table", "get the unicorn"."""
        problem = understood.problem
        skill = next((s for s in self.reader.skills()
                      if s.name == (problem.skill if problem is not None else "")), None)
        if problem is None or skill is None or skill.kind == "condition":
            return None
        about = normalise(str(problem.about))
        if problem.kind == "unknown_entity":
            indefinite = set(self.phrases.words.get("indefinite", ()))
            step = next((c for c in resolve.clauses(request) if about in normalise(c)), "")
            return step if (step and not problem.options and about.split()[:1]
                            and about.split()[0] in indefinite) else None
        if problem.kind != "missing_argument" or problem.param_type in (
                "number", "text") or not self._learnable(about):
            return None
        return about if self._words_left(about, skill) else None

    def _words_left(self, step: str, skill: Skill) -> bool:
        """Whether `step` says more than `skill`'s verb at its start, things, determiners,
        particles and stop words; True when it starts with none of the skill's verbs."""
        words = step.split()
        verb = max((n for p in (skill.name.replace("_", " "), *skill.synonyms)
                    if words[:(n := len(p.split()))] == normalise(p).split()), default=0)
        if not verb:
            return True
        grammar, index = self.reader.understander.grammar, self.reader.understander.grounder.index
        known = (grammar.word_set("stop") | grammar.word_set("particles") | index.determiners
                 | {w for pronoun in index.pronouns for w in pronoun})  # "drop them"
        rest = " ".join(words[verb:])
        for start, end, _ in reversed(mentions(rest, self.entities)):
            rest = rest[:start] + " " + rest[end:]
        return any(w not in known for w in rest.split())

    def _respelled(self, request: str, first: str) -> str | None:
        """`request` with its unknown first verb respelled as the nearest known one, if
        that reads as a plan ("swich on the tv" -> "switch on the tv"); else None."""
        from rapidfuzz import fuzz, process

        verbs = self.reader.verbs()
        if first in verbs or len(first) < 3:
            return None
        grammar = self.reader.understander.grammar
        verbs = {v for v in verbs if not grammar.opposite(first, v)}  # "lock" is no "unlock"
        best = process.extractOne(first, sorted(verbs), scorer=fuzz.ratio,
                                  score_cutoff=RESPELL_SCORE)
        if best is None:
            return None
        fixed = re.sub(rf"\b{re.escape(first)}\b", str(best[0]), request, count=1,
                       flags=re.IGNORECASE)
        understood = self.reader.understand(fixed)
        if understood.kind != "tree" or understood.tree is None:
            return None
        used = {str(v) for leaf in understood.tree.leaves() for v in leaf.arg_map.values()}
        named = {e.id for _, _, e in mentions(fixed, self.entities)}
        return fixed if named <= used else None  # "dock the bedroom door" drops the door
