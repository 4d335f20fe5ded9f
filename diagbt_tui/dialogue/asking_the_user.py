"""Asking the user, when a request cannot run as said (the session's half for it).

Which one of several things is meant ("the door": the one on the way, else asked), what
an unknown word names, whether to put down what the gripper holds or search for a thing
nobody has seen, a step of the wrong kind ("switch on the bed", said, not asked), a
misspelled verb ("swich on the tv": "Did you mean ...?"), and words no skill covers
(taught at once, or offered to be learned). Each question is left as `Pending`.
"""

from __future__ import annotations

import re
from collections.abc import Mapping, Sequence
from typing import TYPE_CHECKING, Any

from diagbt_tui.bt.spec import Node
from diagbt_tui.dialogue import resolve
from diagbt_tui.dialogue.conversation import Conversation
from diagbt_tui.dialogue.disambiguator import Conflict, ConflictKind, Disambiguator
from diagbt_tui.dialogue.gathering import room_of
from diagbt_tui.dialogue.phrases import Phrases, capitalised, join_words, normalise
from diagbt_tui.dialogue.putting import steps_before
from diagbt_tui.dialogue.questions import (
    ConflictQuestion,
    LessonUnderWay,
    OfferToTeach,
    Question,
    Respell,
    UnknownName,
    WhichOne,
    yes_no,
)
from diagbt_tui.dialogue.reply import Reply, ReplyKind
from diagbt_tui.dialogue.speech import PlanSpeaker
from diagbt_tui.dialogue.teacher import Teacher, mentions, you_form
from diagbt_tui.language.encoder import Encoder
from diagbt_tui.language.entities import Entity
from diagbt_tui.language.parser import normalise as parser_normalise
from diagbt_tui.language.references import tokens
from diagbt_tui.memory.semantics import Meanings
from diagbt_tui.memory.skill import Skill

#: A question to the robot ("what are you doing", "how do you open the fridge") is neither
#: a task to run nor one to learn.
QUESTION_WORDS = frozenset({"what", "where", "who", "why", "how"})
#: rapidfuzz ratio above which an unknown first word is a misspelled verb ("swich", "opne")
RESPELL_SCORE = 75
NOT_A_VERB = frozenset({"the", "a", "an", "that", "this", "it", "one", "my", "your", "no",
                        "yes", "not", "which", "on", "in", "from", "with", "at"}) | QUESTION_WORDS
#: First words of a clause no skill covers that is still nothing to learn ("I don't know",
#: "maybe", "the green one"): no verb.
NOT_TO_LEARN = NOT_A_VERB | {"i", "we", "you", "maybe", "perhaps"}
#: The answer words of skills/dialogue.yaml: a clause that is one is never a skill's name.
DIALOGUE_WORDS = ("yes", "no", "done", "skip", "nevermind", "dont_know")


class AskingTheUser:
    """The robot's questions to the user; `Session` provides the state and the helpers
    declared here (declared for the type checker only, so no stand-in shadows the real one)."""

    disambiguator: Disambiguator
    encoder: Encoder
    meanings: Meanings
    entities: list[Entity]
    names: dict[str, str]
    pending: Question | None
    phrases: Phrases
    speaker: PlanSpeaker
    teacher: Teacher
    _understander: Any

    conversation: Conversation

    if TYPE_CHECKING:
        def start_lesson(self, lesson: LessonUnderWay, clause: str,
                         replace: str | None = None) -> list[Reply]:
            raise NotImplementedError

        def facts(self) -> dict[str, Any]:
            raise NotImplementedError

        def _dispatch(self, said: str) -> list[Reply]:
            raise NotImplementedError

        def _doors_on_way(self, target: str) -> list[str]:
            raise NotImplementedError

        def _name_of(self, entity_id: str) -> str:
            raise NotImplementedError

        def _skills(self) -> list[Skill]:
            raise NotImplementedError

        def _understand(self, text: str, resolved: Mapping[str, str] | None = None,
                        context: Any = None) -> Any:
            raise NotImplementedError

    def _ask_which(self, request: str, understood: Any) -> list[Reply]:
        options = tuple(getattr(understood, "options", ()) or ())
        about = str(getattr(understood, "about", "") or "")
        if getattr(understood, "question_type", "") == "missing_argument":
            return [self._wrong_thing(request, understood)]
        if not options or getattr(understood, "question_type", "") == "unknown_entity" or (
                not any(o in self.names for o in options)):
            problem = getattr(understood, "problem", None)
            return self._ask_unknown_entity(request, about, options,
                                            str(getattr(problem, "param_type", "") or ""))
        problem = getattr(understood, "problem", None)
        states = tuple(getattr(problem, "states", ()) or ())
        options = resolve.in_states(options, states, self.facts())
        if states and len(options) == 1:  # "close the open door" and one door is open
            said = resolve.substitute(request, about, self._name_of(options[0]))
            if said != request:
                return self._dispatch(said)
        here = self._room_meant(understood, about, options)
        if here is not None:  # "leave the room": the one the robot is in then
            # "get out of here" says "this room" only once rewritten (skills/grammar.yaml)
            for words in (request, parser_normalise(request, self._understander.grammar)):
                said = resolve.substitute(words, about, self._name_of(here))
                if said != words:
                    return self._dispatch(said)
        on_way = self._on_the_way(request, options)
        if len(on_way) == 1:  # "go to the bedroom and close the door behind you"
            said = resolve.substitute(request, about, self._name_of(on_way[0]))
            if said != request:
                return self._dispatch(said)
        options = tuple(on_way) or options  # only the doors on the way are meant
        means = self.meanings.of_step(str(getattr(problem, "skill", "")))
        why = {o: None if on_way else  # the drive changes them: not as they are now
               resolve.not_meant(o, means, str(getattr(problem, "param", "")), self.facts())
               for o in options}
        meant = tuple(o for o in options if why[o] is None)
        if not meant:  # "pick up the mug" with both mugs handed over: said, not asked
            return self._none_meant(why)
        if len(meant) == 1 and len(options) > 1:  # "open the door" and one door is shut
            said = resolve.substitute(request, about, self._name_of(meant[0]))
            if said != request:
                return self._dispatch(said)
        options = meant
        self.pending = WhichOne(request, about, options)
        labels = tuple(self.speaker.the(o) for o in options)
        noun = normalise(about).split()[-1] if about else "one"
        text = self.phrases.say("which", about=noun, choices=join_words(list(labels), "or"))
        return [Reply(ReplyKind.QUESTION, text, labels, options)]

    def _none_meant(self, why: Mapping[str, tuple[str, str] | None]) -> list[Reply]:
        """What rules out every option, one line per reason: "You have the red mug and
        the blue mug: I can't take things from a person.", "The fridge is already closed."."""
        by_reason: dict[tuple[str, str], list[str]] = {}
        for option, reason in why.items():
            if reason is not None:
                by_reason.setdefault(reason, []).append(self.speaker.the(option))
        replies = []
        for (key, state), things in by_reason.items():
            key = "already_states" if key == "already_state" and len(things) > 1 else key
            text = self.phrases.say(key, thing=join_words(things), state=state)
            replies.append(Reply(ReplyKind.INFO, capitalised(text)))
        return replies

    def _room_meant(self, understood: Any, about: str, options: Sequence[str]) -> str | None:
        """Among rooms, the phrase book's `this_room` ("leave the room", "get out of this
        room") is the room the plan has the robot in at that step (it asked which of the
        rooms whose names end in "room", never the hallway it was in); None for other
        words, a drive to a room ("go to the room" is still asked), or a place the plan
        cannot tell (after leaving a room for one of several)."""
        by_id = {e.id: e for e in self.entities}
        if (normalise(about) not in self.phrases.words.get("this_room", ()) or not options
                or any(getattr(by_id.get(o), "kind", "") != "room" for o in options)):
            return None
        drive = self._understander.grammar.room_step()
        skill = getattr(getattr(understood, "problem", None), "skill", "")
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
        index = self._understander.grounder.index
        places = [m.ids[0] for m in index.mentions(tokens(normalise(request)), frozenset())
                  if len(m.ids) == 1 and index.entities[m.ids[0]].kind != "door"]
        doors = dict.fromkeys(d for place in places for d in self._doors_on_way(place))
        fits = [d for d in doors if d in options]
        said = f" {normalise(request)} "
        if fits and any(f" {w} " in said for w in self.phrases.words.get("behind", ())):
            return fits[-1:]  # the last door passed is the one behind it
        return fits if len(options) > 1 else []

    def _wrong_thing(self, request: str, understood: Any) -> Reply:
        """A step whose thing is of the wrong kind ("switch on the bed"): say so, ask nothing."""
        problem = getattr(understood, "problem", None)
        kind = str(getattr(problem, "param_type", "") or "")
        kind = "thing or place" if kind in ("", "any", "place") else kind
        if kind == "number":  # "wait", "go to the couch and wait there": a time is missing
            skill = str(getattr(problem, "skill", "") or you_form(request).strip())
            return Reply(ReplyKind.ERROR,
                         self.phrases.say("needs_number", verb=skill.replace("_", " ")))
        if not mentions(request, self.entities):  # "switch on": nothing named at all
            if not has_verb(request):  # "it's dark in here": no step at all
                return Reply(ReplyKind.ERROR, self.phrases.say("not_understood", text=request))
            verb = you_form(request).strip()
            return Reply(ReplyKind.ERROR, self.phrases.say("needs_thing", verb=capitalised(verb),
                                                   kind=kind))
        need = f"an {kind}" if kind[:1] in "aeiou" else f"a {kind}"
        step = str(getattr(problem, "about", "") or request)  # the step, not the whole request
        if set(normalise(step).split()[:1]) & NOT_A_VERB:  # "the bathroom": no verb
            return Reply(ReplyKind.ERROR,
                         self.phrases.say("what_to_do_with", thing=you_form(step)))
        return Reply(ReplyKind.ERROR,
                     self.phrases.say("wrong_thing", what=you_form(step), need=need))

    def _ask_unknown_entity(self, request: str, about: str, options: Sequence[str],
                            arg_type: str = "") -> list[Reply]:
        word = resolve.strip_article(about) or about
        index = self._understander.grounder.index
        unlike = (index.not_plural_of.get(normalise(word), set())
                  if normalise(word) in self._understander.grammar.word_set("not_plurals")
                  else None)
        near = tuple(o for o in options if o in self.names) or tuple(
            resolve.nearest_entities(word, self.entities, self.encoder, arg_type=arg_type,
                                     unlike=unlike))
        self.pending = UnknownName(request, about, near)
        labels = tuple(self.speaker.the(o) for o in near)
        if near:
            text = self.phrases.say("unknown_entity", word=word,
                                    choices=join_words(list(labels), "or"))
        else:
            text = self.phrases.say("unknown_entity_none", word=word)
        return [Reply(ReplyKind.QUESTION, text, labels, near)]

    def _ask_conflict(self, conflict: Conflict, tree: Node, request: str,
                      answered: set[tuple[str, str]]) -> list[Reply]:
        self.pending = ConflictQuestion(request, conflict=conflict, tree=tree,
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

    def _unknown(self, request: str, understood: Any) -> list[Reply]:
        clause = str(getattr(understood, "clause", "") or request)
        words = normalise(clause).split()
        if not self._learnable(clause):  # "the green one", "{a: [1]}", "done": no verb
            return [Reply(ReplyKind.ERROR, self.phrases.say("not_understood", text=request))]
        respelled = self._respelled(request, words[0])
        if respelled is not None:  # "swich on the tv": a known verb misspelled, not a lesson
            self.pending = Respell(request, about=respelled, options=(clause,))
            return [yes_no(self.phrases.say("did_you_mean_verb", text=respelled))]
        return self._offer_to_learn(request, clause)

    def _offer_to_learn(self, request: str, clause: str) -> list[Reply]:
        """A clause no skill covers: teach it at once when it names things, else ask."""
        named = self._it_named(clause)
        if named != clause:  # "find it" after "Shall I look for the phone?": find the phone
            request, clause = resolve.substitute(request, clause, named), named
        if mentions(clause, self.entities):
            return self.start_lesson(LessonUnderWay(request), clause)
        self.pending = OfferToTeach(request, about=clause)
        text = self.phrases.say("cant_do", what=you_form(clause),
                                abilities=join_words(list(self.phrases.abilities)))
        return [yes_no(text)]

    def _poorly_read(self, request: str, understood: Any) -> str | None:
        """The step of `request` to offer to learn when the question about it only comes
        from a verb the step merely starts with: the step has words no skill or thing
        explains ("get ready for bed": pick, with "ready" left over), its skill was only
        guessed by similarity ("set the table" is no "set down"), or it names a thing
        nobody knows indefinitely and like no known name ("get some air"). None for a
        question worth asking: "switch on the bed", "put the table", "get the unicorn"."""
        problem = getattr(understood, "problem", None)
        skill = next((s for s in self._skills()
                      if s.name == str(getattr(problem, "skill", "") or "")), None)
        if problem is None or skill is None or skill.kind == "condition":
            return None
        about = normalise(str(problem.about))
        if problem.kind == "unknown_entity":
            indefinite = set(self.phrases.words.get("indefinite", ()))
            step = next((c for c in resolve.clauses(request) if about in normalise(c)), "")
            return step if (step and not problem.options and about.split()[:1]
                            and about.split()[0] in indefinite) else None
        if problem.kind != "missing_argument" or getattr(problem, "param_type", "") in (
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
        grammar, index = self._understander.grammar, self._understander.grounder.index
        known = (grammar.word_set("stop") | grammar.word_set("particles") | index.determiners
                 | {w for pronoun in index.pronouns for w in pronoun})  # "drop them"
        rest = " ".join(words[verb:])
        for start, end, _ in reversed(mentions(rest, self.entities)):
            rest = rest[:start] + " " + rest[end:]
        return any(w not in known for w in rest.split())

    def _learnable(self, clause: str) -> bool:
        """Whether a clause no skill covers could be taught: it starts with a verb and is
        no word of the dialogue itself ("done", "skip", "never mind")."""
        return (has_verb(clause) and not self.phrases.starts_with_word("yes_no_question", clause)
                and not any(self.phrases.is_word(kind, clause) for kind in DIALOGUE_WORDS))

    def _respelled(self, request: str, first: str) -> str | None:
        """`request` with its unknown first verb respelled as the nearest known one, if
        that reads as a plan ("swich on the tv" -> "switch on the tv"); else None."""
        from rapidfuzz import fuzz, process

        verbs = self._verbs()
        if first in verbs or len(first) < 3:
            return None
        grammar = self._understander.grammar
        verbs = {v for v in verbs if not grammar.opposite(first, v)}  # "lock" is no "unlock"
        best = process.extractOne(first, sorted(verbs), scorer=fuzz.ratio,
                                  score_cutoff=RESPELL_SCORE)
        if best is None:
            return None
        fixed = re.sub(rf"\b{re.escape(first)}\b", str(best[0]), request, count=1,
                       flags=re.IGNORECASE)
        understood = self._understand(fixed)
        if understood.kind != "tree" or understood.tree is None:
            return None
        used = {str(v) for leaf in understood.tree.leaves() for v in leaf.arg_map.values()}
        named = {e.id for _, _, e in mentions(fixed, self.entities)}
        return fixed if named <= used else None  # "dock the bedroom door" drops the door

    def _verbs(self) -> set[str]:
        """The first words of every action's and skill's name and synonyms ("go", "pick",
        "charge"). A check's words are states ("the X is open"), not verbs: with them
        "the bedroom door", an answer, would read as a task of its own."""
        verbs = set()
        for skill in self._skills():
            if skill.kind == "condition":
                continue
            for phrase in (skill.name.replace("_", " "), *skill.synonyms):
                first = normalise(phrase).split()[:1]
                verbs.update(first)
        return verbs - NOT_A_VERB


def has_verb(clause: str) -> bool:
    """Whether an unknown clause starts like an action one could teach ("dance", not
    "the green one" or "I don't know")."""
    words = normalise(clause).split()
    return bool(words) and words[0] not in NOT_TO_LEARN and words[0].isalpha()
