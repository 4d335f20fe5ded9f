"""Teaching a new skill by dialogue (the paper's Algorithm 2), as a state machine.

A lesson starts from an instruction that grounds to no skill ("find my phone"). The
robot asks for the steps; each answer is split into steps and each step parsed as an
ordinary instruction. A step that is itself unknown starts a nested lesson (up to
`max_depth` deep). "done" ends the list; the robot reads the steps back, numbered,
and the user confirms or fixes one ("no, step 2 is go to the bedroom"). Before saving,
the new skill is compared by meaning with the learned ones: a near-duplicate is offered
as a synonym instead. The things the instruction named become parameters ("my phone"
-> `{object}`), and "each room" becomes a quantifier the session expands at run time.
"""

from __future__ import annotations

import dataclasses
import itertools
import re
from collections.abc import Callable, Iterator, Sequence
from dataclasses import dataclass, field
from enum import StrEnum

import numpy as np

from diagbt_tui.bt.spec import ArgValue, Node, NodeType, fallback, sequence
from diagbt_tui.dialogue.phrases import Phrases, join_words, normalise, numbered
from diagbt_tui.errors import UnreadableSkillFileError
from diagbt_tui.language.encoder import Encoder
from diagbt_tui.language.entities import Entity
from diagbt_tui.memory.semantics import Meanings
from diagbt_tui.memory.skill import Param, Skill

#: The quantifier placeholder: one copy of its branch per room, expanded at run time.
EACH_ROOM = "{each:room}"
SIMILAR = 0.86
_STOP_WORDS = frozenset({"the", "my", "a", "an", "your", "our", "this", "that", "please", "some"})
_QUANTIFIED = [
    re.compile(r"^(?:go to|go into|visit|check|search|go through|look in|search in|drive to)\s+"
               r"(?:each|every|all(?: of)?(?: the)?)\s+rooms?"
               r"(?:\s*(?:,|and)\s*(?:then\s+)?(?P<body>.+))?$"),
    re.compile(r"^(?P<body>.+?)\s+in\s+(?:each|every|all(?: of)?(?: the)?)\s+rooms?$"),
]
#: "search every room for it": the each-room search for that thing.
_SEARCH_EACH = re.compile(
    r"^(?:search|check|look in|look through|look around|search in|go through)\s+"
    r"(?:each|every|all(?: of)?(?: the)?)\s+rooms?\s+for\s+(?P<thing>.+)$")
_STEP_SPLIT = re.compile(
    r"(?:[.;!?]+\s*|\s*,?\s*\b(?:and then|then|after that|afterwards|next|finally|first)\b,?\s*"
    r"|\s*,\s*(?=(?:and )?(?:if you (?:don't|do not|can't|cannot|couldn't)"
    r"|otherwise|if it's not)\b))"
)
_FIX = re.compile(r"^(?:no,?\s*)?step\s+(?P<n>\d+)\s+(?:is|should be|=|:)\s*(?P<text>.+)$")
_IT = re.compile(r"\b(?:it|them|that one)\b")
_PRONOUN_WORDS = frozenset({"it", "them", "one"})
_PRONOUNS = {"my": "your", "me": "you", "i": "you", "mine": "yours", "myself": "yourself"}


@dataclass(frozen=True)
class Parsed:
    """A step as the language layer read it."""

    kind: str  # tree | question | unknown | error
    tree: Node | None = None
    text: str = ""
    said: str = ""  # the step to read back when not the words said ("3" -> "open the ...")


#: Parses one instruction; the second argument is the entity "it" refers to.
ParseFn = Callable[[str, "str | None"], Parsed]


class LessonState(StrEnum):
    """What a lesson waits for."""

    STEPS = "steps"  #: the next step, or "that's it"
    CONFIRM = "confirm"  #: yes or no to the read-back of the steps
    WHICH_STEP = "which_step"  #: which step of the read-back is wrong ("2")
    SIMILAR = "similar"  #: yes or no to "that sounds like <a known skill>"


class TeachStep(StrEnum):
    """Where a lesson is after the user's words."""

    QUESTION = "question"  #: it asks for more (the next step, or "is that right?")
    SAVED = "saved"  #: the skill is saved
    CANCELLED = "cancelled"  #: the lesson was given up


@dataclass
class Lesson:
    """One skill being taught (a stack of them when a step needs its own lesson)."""

    request: str
    clause: str
    name: str
    params: list[Param]
    binding: dict[str, str]  # entity id -> parameter name
    depth: int = 0
    steps: list[Node] = field(default_factory=list)
    texts: list[str] = field(default_factory=list)
    state: LessonState = LessonState.STEPS
    fixing: int | None = None  # "which step is wrong?" "2": the step to say again
    similar_to: str | None = None
    waiting_step: str | None = None  # the parent step a nested lesson is for
    after: list[str] = field(default_factory=list)  # the parent's steps said after that one
    replaces: bool = False  # a new version of the learned skill `name` (the old one failed)
    refused: bool = False  # the last step said was not taken ("skip" leaves just it out)
    it: str | None = None  # the last thing a step named: what "it" is in the next one

    @property
    def what(self) -> str:
        return you_form(self.clause)

    @property
    def used_params(self) -> list[Param]:
        """The parameters the steps use: only these are the saved skill's."""
        used = _used_values(self)
        return [p for p in self.params if "{" + p.name + "}" in used]


@dataclass(frozen=True)
class TeachReply:
    """What the teacher says, and what the session should do next."""

    text: str
    kind: TeachStep = TeachStep.QUESTION
    skill: Skill | None = None
    run: str | None = None  # the request to run now that the skill exists
    synonym_of: str | None = None


class Teacher:
    """The lesson stack and its transitions."""

    def __init__(
        self,
        phrases: Phrases,
        entities: Sequence[Entity],
        parse: ParseFn,
        skills: Callable[[], Sequence[Skill]],
        encoder: Encoder,
        save: Callable[[Skill], Skill],
        add_synonym: Callable[[str, str], Skill],
        max_depth: int = 2,
        provenance: Callable[[], dict[str, str]] | None = None,
        contrast: Callable[[str], str | None] | None = None,
    ) -> None:
        self.phrases = phrases
        self.entities = list(entities)
        self.parse = parse
        self.skills = skills
        self.encoder = encoder
        self.save = save
        self.add_synonym = add_synonym
        self.max_depth = max_depth
        self.provenance = provenance or (lambda: {"source": "taught"})
        self.contrast = contrast or (lambda text: None)
        self._said_as = ""  # the last step parsed, as to read back (Parsed.said)
        self.stack: list[Lesson] = []

    @property
    def active(self) -> bool:
        return bool(self.stack)

    @property
    def lesson(self) -> Lesson:
        return self.stack[-1]

    def cancel(self) -> None:
        self.stack.clear()

    # --- starting ----------------------------------------------------------------------
    def start(self, request: str, clause: str, replace: str | None = None) -> TeachReply:
        """Begin a lesson for `clause` (the part of `request` no skill covers); with
        `replace`, the lesson is a new version of that learned skill (it failed)."""
        self.stack = [self._lesson(request, clause, 0, replace)]
        key = "teach_again" if replace else "teach_start"
        return TeachReply(self.phrases.say(key, what=self.lesson.what))

    def _lesson(self, request: str, clause: str, depth: int,
                replace: str | None = None) -> Lesson:
        name, params, binding = abstract(clause, self.entities)
        if replace is not None:
            return Lesson(request, clause, replace, params, binding, depth, replaces=True)
        taken = {s.name for s in self.skills()}
        if name in taken:
            name = next(_free_names(name, taken))
        return Lesson(request, clause, name, params, binding, depth)

    # --- answers -----------------------------------------------------------------------
    def answer(self, text: str) -> TeachReply:
        """Move the lesson on with the user's answer."""
        lesson = self.lesson
        if lesson.state is LessonState.CONFIRM:
            return self._confirm(text)
        if lesson.state is LessonState.SIMILAR:
            return self._similar(text)
        if lesson.state is LessonState.WHICH_STEP:
            return self._which_step(text)
        return self._steps(text)

    def _steps(self, text: str) -> TeachReply:
        lesson = self.lesson
        if not lesson.steps and self.phrases.is_word("no", text):  # "What first?" "No."
            return self._dont_know()
        if self.phrases.is_word("done", text):
            return self._done()
        if self.phrases.is_word("skip", text):
            return self._skip()
        if self.phrases.is_word("dont_know", text):
            return self._dont_know()
        if self.phrases.is_word("abilities", text):  # "what can you do": what steps can be
            return TeachReply(self.phrases.say(
                "teach_abilities", abilities=join_words(list(self.phrases.abilities))))
        if self.phrases.is_word("yes", text) or self.phrases.is_word("thanks", text):
            # "ok", "thanks" are no steps to learn
            key = "teach_more" if lesson.steps else "teach_need_step"
            return TeachReply(self.phrases.say(key))
        fix = _FIX.match(text.strip().lower().rstrip(".!")) or _FIX.match(normalise(text))
        if fix:  # "no, step 2 is ..." before the list is read back
            return self._fix_step(int(fix.group("n")), fix.group("text").strip(), False)
        return self._add_steps(split_steps(text)) or TeachReply(self.phrases.say("teach_more"))

    def _done(self) -> TeachReply:
        """The list is complete: read it back (or ask for a first step)."""
        lesson = self.lesson
        if not lesson.steps:
            return TeachReply(self.phrases.say("teach_need_step"))
        lesson.state = LessonState.CONFIRM
        return TeachReply(self._readback())

    def _skip(self) -> TeachReply:
        """"skip" leaves out the step just refused; in a nested lesson with none refused
        and no steps yet, it leaves out the step that lesson is for, so the lesson above
        goes on (the way out of a nested lesson the docs promise)."""
        lesson = self.lesson
        if lesson.refused or lesson.depth == 0 or lesson.steps:
            lesson.refused = False
            return TeachReply(self.phrases.say("teach_more"))
        self.stack.pop()
        problem = self._add_steps(lesson.after)
        if problem is not None:
            return problem
        return TeachReply(self.phrases.say("teach_skipped", step=you_form(lesson.clause),
                                           parent=self.lesson.what))

    def take_back(self) -> TeachReply | None:
        """"undo" in a lesson: the last step told is taken back (at the read-back too),
        and a nested lesson with no step yet goes with the step it was for; None when
        there is nothing to take back."""
        lesson = self.lesson
        if lesson.steps:
            lesson.steps.pop()
            step = lesson.texts.pop()
        elif lesson.depth > 0:
            self.stack.pop()
            step = lesson.waiting_step or lesson.clause
        else:
            return None
        self.lesson.state, self.lesson.refused = LessonState.STEPS, False
        self.lesson.it = _it_after(self.lesson, len(self.lesson.steps), self.entities)
        return TeachReply(self.phrases.say("teach_took_back", step=you_form(step)))

    def _dont_know(self) -> TeachReply:
        """"I don't know": with no step yet there is nothing to learn (a nested lesson
        leaves out the step it is for, as "skip" does); after some, they are kept."""
        lesson = self.lesson
        if lesson.steps:
            return TeachReply(self.phrases.say("teach_dont_know"))
        if lesson.depth > 0:
            lesson.refused = False
            return self._skip()
        self.stack.clear()
        return TeachReply(self.phrases.say("teach_cancelled"), TeachStep.CANCELLED)

    def _fix_step(self, number: int, text: str, read_back: bool) -> TeachReply:
        """Replace step `number` (1-based) with `text`, read again every later step that
        says "it" (it may now be another thing), and say the changed steps; then read the
        list back or ask for more: "pick up the book", "put it on the shelf", "step 1 is
        pick up the remote" -> step 2 puts the remote on the shelf."""
        lesson = self.lesson
        count = len(lesson.steps)
        if not 1 <= number <= count:
            return TeachReply(self.phrases.say("teach_no_such_step", number=number, count=count))
        lesson.it = _it_after(lesson, number - 1, self.entities)
        problem = self._add_step(text, at=number - 1)
        if problem is not None:
            return problem
        changed = [(number, self._with_it(lesson.texts[number - 1], lesson))]
        for index in range(number, count):
            said = lesson.texts[index]
            if _IT.search(said.lower()) and ";" not in said:
                before = lesson.steps[index]
                problem = self._add_step(said, at=index)
                if problem is not None:
                    return problem
                if lesson.steps[index] != before:
                    changed.append((index + 1, self._with_it(said, lesson)))
            else:
                lesson.it = _it_after(lesson, index + 1, self.entities)
        lesson.state = LessonState.CONFIRM if read_back else LessonState.STEPS
        fixed = " ".join(self.phrases.say("teach_step_now", number=n, step=you_form(t))
                         for n, t in changed)
        rest = self._readback() if read_back else self.phrases.say("teach_more")
        return TeachReply(f"{fixed} {rest}")

    def _with_it(self, said: str, lesson: Lesson) -> str:
        """A step's words with "it" named: "put it on the shelf" -> "put the remote on
        the shelf" (when the remote is what "it" is now)."""
        thing = next((e for e in self.entities if e.id == lesson.it), None)
        return said if thing is None else _IT.sub(f"the {thing.name}", said, count=1)

    def _add_steps(self, steps: list[str]) -> TeachReply | None:
        """Add steps in order; stop at the first that needs a question (a nested lesson
        keeps the rest to add once it is learned). "ok" between steps is no step, and a
        list that ends in "done" ("..., then pick it up, done") is read back."""
        steps = [s for s in steps if not self.phrases.is_word("yes", s)]
        finished = False
        if steps and self.phrases.is_word("done", steps[-1]):
            steps, finished = steps[:-1], True
        elif steps and (head := self._without_done(steps[-1])) is not None:
            steps, finished = [*steps[:-1], head], True
        for index, step in enumerate(steps):
            depth = len(self.stack)
            problem = self._add_step(step)
            self.lesson.refused = problem is not None and len(self.stack) == depth
            if problem is not None:
                if len(self.stack) > depth:
                    self.lesson.after = steps[index + 1:] + (["done"] if finished else [])
                return problem
        return self._done() if finished else None

    def _without_done(self, step: str) -> str | None:
        """"pick it up, done" -> "pick it up"; None if `step` does not end in a done word."""
        said = step.strip().rstrip(".!")
        for sep in (",", " and "):
            head, found, tail = said.rpartition(sep)
            if found and head.strip(" ,") and self.phrases.is_word("done", tail):
                return head.strip(" ,")
        return None

    def _add_step(self, text: str, at: int | None = None) -> TeachReply | None:
        """Parse one step into the lesson; a question back if it cannot be used."""
        lesson = self.lesson
        otherwise = self.contrast(text)
        if otherwise is not None and lesson.steps and at is None:
            return self._add_otherwise(text, otherwise)
        node, problem = self._parse_step(text)
        if node is None:
            return problem
        text = self._said_as or text  # "the bedroom one" after "which door?": the step
        if at is None:
            lesson.steps.append(node)
            lesson.texts.append(text)
        else:
            lesson.steps[at] = node
            lesson.texts[at] = text
        return None

    def _add_otherwise(self, text: str, rest: str) -> TeachReply | None:
        """"if you don't see it, tell me": a fallback round the step before."""
        lesson = self.lesson
        if normalise(rest) in ("tell me", "let me know", "tell me so"):
            node: Node | None = Meanings.of(self.skills()).says(
                self.phrases.say("tell_not_found", thing="it"))
        else:
            node, problem = self._parse_step(rest)
            if node is None:
                return problem
        assert node is not None
        lesson.steps[-1] = fallback(lesson.steps[-1], node)
        lesson.texts[-1] = f"{lesson.texts[-1]}; {text}"
        return None

    def _parse_step(self, text: str) -> tuple[Node | None, TeachReply | None]:
        lesson = self.lesson
        it = lesson.it or next(iter(lesson.binding), None)
        body_text, quantified = quantifier(text)
        parsed = self.parse(body_text, it) if body_text else Parsed("tree", None)
        self._said_as = parsed.said if parsed.said and not quantified else ""
        if parsed.kind == "unknown" and self._is_own(parsed.text or body_text, None):
            return None, TeachReply(self.phrases.say("teach_self_step", text=text))
        if parsed.kind == "unknown" and self.phrases.starts_with_word("yes_no_question", text):
            return None, TeachReply(self.phrases.say("teach_step_unclear", text=text))
        if parsed.kind == "unknown":
            return None, self._nested(text, parsed.text or body_text)
        if parsed.kind == "question":
            return None, TeachReply(self.phrases.say("teach_step_ambiguous", text=text,
                                                     question=parsed.text))
        if parsed.kind != "tree":
            return None, TeachReply(self.phrases.say("teach_step_unclear", text=text))
        if parsed.tree is not None and self._is_own("", parsed.tree):
            return None, TeachReply(self.phrases.say("teach_self_step", text=text))
        steps = _steps(parsed.tree) if parsed.tree is not None else []
        things = {e.id for e in self.entities if e.kind == "object"}
        named = [v for s in steps for leaf in s.leaves() for v in leaf.arg_map.values()
                 if isinstance(v, str) and v in things]
        if named:  # "pick up the pillow", then "put it on the bed": the pillow
            lesson.it = named[-1]
        if quantified:
            # "look for it in each room" searches (stops at the room where it is found);
            # "say hello in each room" visits every room.
            means = Meanings.of(self.skills())
            searching = any(means.of_step(leaf.name).sees for s in steps for leaf in s.leaves())
            visit = sequence(means.drive_to(EACH_ROOM), *steps)
            steps = [fallback(visit) if searching else sequence(visit)]
        _keep_chosen(lesson, named, self.entities)
        abstracted = [abstract_node(s, lesson.binding) for s in steps]
        node = abstracted[0] if len(abstracted) == 1 else sequence(*abstracted)
        return node, None

    def _is_own(self, clause: str, tree: Node | None) -> bool:
        """Whether a step is a skill being taught (the lesson's own, or one it is a step
        of): an unknown `clause` with its name ("find it" in the lesson of "find my
        phone"), or a `tree` that calls it (relearning "find": "find it")."""
        own = {lesson.name for lesson in self.stack}
        own |= {abstract(lesson.clause, self.entities)[0] for lesson in self.stack}
        if tree is None:
            name = abstract(clause, self.entities)[0]
            bare = "_".join(w for w in name.split("_") if w not in _PRONOUN_WORDS)
            return name in own or bare in own
        by_name = {s.name: s for s in self.skills()}
        calls = [leaf.name for leaf in tree.leaves() if leaf.type is NodeType.SUBTREE]
        seen: set[str] = set()
        while calls:
            name = calls.pop()
            if name in own:
                return True
            skill = by_name.get(name)
            if name in seen or skill is None or skill.tree is None:
                continue
            seen.add(name)
            calls += [leaf.name for leaf in skill.tree.leaves() if leaf.type is NodeType.SUBTREE]
        return False

    def _nested(self, step: str, clause: str) -> TeachReply:
        lesson = self.lesson
        if lesson.depth + 1 > self.max_depth:
            return TeachReply(self.phrases.say("teach_too_deep"))
        child = self._lesson(step, clause, lesson.depth + 1)
        child.waiting_step = step
        _inherit_it(child, lesson)
        self.stack.append(child)
        return TeachReply(self.phrases.say("teach_nested", what=child.what))

    # --- confirming ----------------------------------------------------------------------
    def _readback(self) -> str:
        """The steps numbered, under the skill's settled name and parameters."""
        lesson = self.lesson
        settle(lesson, self.entities, {s.name for s in self.skills()})
        said = [you_form(t) for t in lesson.texts]
        return self.phrases.say("teach_readback", what=in_words(lesson, self.entities),
                                steps=numbered(said))

    def _confirm(self, text: str) -> TeachReply:
        fix = _FIX.match(text.strip().lower().rstrip(".!")) or _FIX.match(normalise(text))
        if fix:
            return self._fix_step(int(fix.group("n")), fix.group("text").strip(), True)
        if self.phrases.is_word("yes", text):
            return self._check_novelty()
        if self.phrases.starts_with_word("no", text):
            self.lesson.state = LessonState.WHICH_STEP
            return TeachReply(self.phrases.say("teach_which_step"))
        return TeachReply(self.phrases.say("yes_no"))

    def _which_step(self, text: str) -> TeachReply:
        """After "no" at the read-back: "step 2 is ..." fixes that step; "2" asks what
        step 2 should be, and the next answer is that step; "yes" (it was right after all)
        saves, as at the read-back."""
        lesson = self.lesson
        said = normalise(text)
        fix = _FIX.match(text.strip().lower().rstrip(".!")) or _FIX.match(said)
        if fix:
            return self._fix_step(int(fix.group("n")), fix.group("text").strip(), True)
        number = re.fullmatch(r"(?:step\s+)?(?:number\s+)?(\d+)", said)
        if number and lesson.fixing is None:
            count = len(lesson.steps)
            if not 1 <= int(number.group(1)) <= count:
                return TeachReply(self.phrases.say("teach_no_such_step",
                                                   number=int(number.group(1)), count=count))
            lesson.fixing = int(number.group(1))
            return TeachReply(self.phrases.say("teach_step_again", number=lesson.fixing))
        if lesson.fixing is not None:
            at, lesson.fixing = lesson.fixing, None
            return self._fix_step(at, text.strip(), True)
        if self.phrases.is_word("yes", text):
            lesson.state = LessonState.CONFIRM
            return self._check_novelty()
        return TeachReply(self.phrases.say("teach_which_step"))

    def _check_novelty(self) -> TeachReply:
        lesson = self.lesson
        if lesson.replaces:  # it is meant to be that skill, better
            return self._save()
        other = self._nearest(lesson)
        if other is not None:
            lesson.state, lesson.similar_to = LessonState.SIMILAR, other
            return TeachReply(self.phrases.say("teach_similar", other=other.replace("_", " "),
                                               phrase=_synonym_phrase(lesson)))
        return self._save()

    def _nearest(self, lesson: Lesson) -> str | None:
        """A learned skill that means the same (same tree, or words above SIMILAR)."""
        tree = self._tree(lesson)
        learned = [s for s in self.skills() if s.kind == "skill" and s.tree is not None]
        for skill in learned:
            if skill.tree == tree:
                return skill.name
        if not learned:
            return None
        mine = describe_lesson(lesson)
        texts = [mine] + [skill_text(s) for s in learned]
        vectors = np.asarray(self.encoder.encode(texts))
        scores = vectors[1:] @ vectors[0]
        best = int(np.argmax(scores))
        return learned[best].name if float(scores[best]) >= SIMILAR else None

    def _similar(self, text: str) -> TeachReply:
        lesson = self.lesson
        other = lesson.similar_to or ""
        if self.phrases.is_word("yes", text):
            phrase = _synonym_phrase(lesson)
            self.add_synonym(other, phrase)
            said = self.phrases.say("teach_synonym_saved", phrase=phrase,
                                    other=other.replace("_", " "))
            return self._finish(None, said, synonym_of=other)
        if self.phrases.starts_with_word("no", text):
            return self._save()
        return TeachReply(self.phrases.say("yes_no"))

    # --- saving -----------------------------------------------------------------------------
    def _tree(self, lesson: Lesson) -> Node:
        return lesson.steps[0] if len(lesson.steps) == 1 else sequence(*lesson.steps)

    def _save(self) -> TeachReply:
        lesson = self.lesson
        verb = lesson.name.replace("_", " ")
        skill = Skill(
            name=lesson.name,
            kind="skill",
            params=tuple(lesson.used_params),
            description=describe_lesson(lesson),
            synonyms=(verb,),
            examples=(lesson.clause,),
            tree=self._tree(lesson),
            provenance=self.provenance(),
        )
        try:
            saved = self.save(skill)
        except UnreadableSkillFileError as err:  # a broken file of that name: keep the lesson
            return self._save_as_other(skill, str(err))
        except Exception as err:  # noqa: BLE001 - a store error is said, not raised
            return self._save_failed(str(err))
        return self._finish(saved, self.phrases.say("teach_saved", what=lesson.what))

    def _save_failed(self, reason: str) -> TeachReply:
        """The memory could not be written (a full disk, a folder that is a file): the
        lesson stays read back, so "yes" once that is fixed saves it; nothing is lost."""
        self.lesson.state = LessonState.CONFIRM
        return TeachReply(self.phrases.say("teach_save_failed", reason=reason))

    def _save_as_other(self, skill: Skill, reason: str) -> TeachReply:
        """Save a lesson whose name's file cannot be read under the next free name (the
        broken file stays as it is; the words that called it still do: its synonyms)."""
        for name in itertools.islice(_free_names(skill.name, {s.name for s in self.skills()}), 8):
            try:
                saved = self.save(dataclasses.replace(skill, name=name))
            except UnreadableSkillFileError:
                continue
            except Exception as err:  # noqa: BLE001 - a store error is said, not raised
                reason = str(err)
                break
            said = self.phrases.say("teach_saved_as", what=self.lesson.what, reason=reason,
                                    name=name)
            return self._finish(saved, said)
        return self._save_failed(reason)

    def _as_taught(self, lesson: Lesson) -> str:
        """The request to run once taught, with a parameter's thing named as the steps
        chose it among those its words fit: "clean the mug" taught with the blue mug runs
        "clean the blue mug". A thing that is no parameter stays as said ("set the
        table")."""
        kept = {p.name for p in lesson.used_params}
        text = lesson.request
        for start, end, _ in reversed(mentions(text, self.entities)):
            words = text[start:end].lower()
            sharing = [e for e in self.entities if words in e.words()]
            meant = [e for e in sharing if lesson.binding.get(e.id) in kept]
            if len(sharing) > 1 and len(meant) == 1 and words != meant[0].name:
                text = text[:start] + meant[0].name + text[end:]
        return text

    def _finish(self, skill: Skill | None, said: str, synonym_of: str | None = None) -> TeachReply:
        done = self.stack.pop()
        if not self.stack:
            return TeachReply(said, TeachStep.SAVED, skill, run=self._as_taught(done),
                              synonym_of=synonym_of)
        parent = self.lesson
        step = done.waiting_step or done.clause
        problem = self._add_steps([step, *done.after])
        if problem is not None:
            return TeachReply(f"{said} {problem.text}", skill=skill)
        back = self.phrases.say("teach_back_in", what=done.what, parent=parent.what)
        return TeachReply(back, skill=skill)


# --- pure helpers ----------------------------------------------------------------------


def you_form(text: str) -> str:
    """"find my phone" as the robot says it back: "find your phone"."""
    return " ".join(_PRONOUNS.get(w, w) for w in text.strip().rstrip(".!?").split())


def split_steps(text: str) -> list[str]:
    """"first go to each room and look for it, then pick it up" -> two steps."""
    parts = [p.strip(" ,") for p in _STEP_SPLIT.split(text.strip())]
    return [p for p in parts if p]


def quantifier(text: str) -> tuple[str, bool]:
    """The step without its "each room" quantifier, and whether it had one."""
    said = text.strip().lower().rstrip(".!")
    search = _SEARCH_EACH.fullmatch(said)
    if search:
        return f"look for {search.group('thing')}", True
    for pattern in _QUANTIFIED:
        found = pattern.fullmatch(said)
        if found:
            return (found.group("body") or "").strip(), True
    return text, False


def mentions(text: str, entities: Sequence[Entity]) -> list[tuple[int, int, Entity]]:
    """Entities named in `text` (longest names first, no overlaps), as (start, end, entity)."""
    said = text.lower()
    found: list[tuple[int, int, Entity]] = []
    words = sorted(((w, e) for e in entities for w in e.words()), key=lambda p: -len(p[0]))
    for word, entity in words:
        for m in re.finditer(rf"\b{re.escape(word)}\b", said):
            if all(m.end() <= s or m.start() >= e for s, e, _ in found):
                found.append((m.start(), m.end(), entity))
    return sorted(found, key=lambda t: t[0])


NAME_CHARS = 60  # a learned skill's name is its file's name: far below a file system's 255 bytes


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
    words = [w for w in words if w not in _PRONOUN_WORDS]  # "it" is the parameter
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
    lesson.name = name if name not in taken else next(_free_names(name, taken))


_PARAM_WORDS = {"object": "something", "place": "somewhere", "room": "a room",
                "door": "a door"}
_DETERMINER = re.compile(r"\b(?:the|my|a|an|your|this|that|our)\s+$")


def in_words(lesson: Lesson, entities: Sequence[Entity]) -> str:
    """The skill as the read-back says it: the request with each parameter in words,
    "find my phone" -> "find something", "search the whole house for it" (it being the
    parameter) -> "search the whole house for something"; what is no parameter stays
    as said ("set the table", "make you a coffee")."""
    kept = {p.name: p.type for p in lesson.used_params}
    text = lesson.clause.strip().rstrip(".!?")
    found = mentions(text, entities)
    for start, end, entity in reversed(found):
        param = _param_of(text[start:end].lower(), entity, lesson, entities)
        if param in kept:
            head = _DETERMINER.sub("", text[:start])
            text = head + _PARAM_WORDS.get(kept.pop(param), "something") + text[end:]
    for kind in kept.values():  # a parameter said as "it": the parent's thing
        text = _IT.sub(_PARAM_WORDS.get(kind, "something"), text, count=1)
    return you_form(text)


def _param_of(said: str, entity: Entity, lesson: Lesson,
              entities: Sequence[Entity]) -> str | None:
    """The parameter a mention of `entity` (by the words `said`) stands for, if any:
    its own, or that of the bound thing the same words name ("the mug": the blue mug
    the steps chose)."""
    if entity.id in lesson.binding:
        return lesson.binding[entity.id]
    return next((name for e in entities if e.id in lesson.binding and said in e.words()
                 for name in (lesson.binding[e.id],)), None)


def _used_values(lesson: Lesson) -> set[str]:
    """Every argument the lesson's steps so far give, as text ("{object}" for a parameter)."""
    return {str(v) for step in lesson.steps for leaf in step.leaves()
            for v in leaf.arg_map.values()}


def _keep_chosen(lesson: Lesson, named: Sequence[str], entities: Sequence[Entity]) -> None:
    """Bind a parameter to the thing a step chose among those the lesson's words fit:
    "clean the mug" (the red mug or the blue one), then "pick up the blue mug" makes the
    blue mug the parameter's example, so "clean the red mug" later picks up the red one.
    Only while no step has used the parameter yet ("pick it up" took the first one)."""
    used = _used_values(lesson)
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


def _free_names(base: str, taken: set[str]) -> Iterator[str]:
    """base_2, base_3, ...: the names after `base` that no skill has yet."""
    n = 2
    while True:
        if f"{base}_{n}" not in taken:
            yield f"{base}_{n}"
        n += 1


def _it_after(lesson: Lesson, count: int, entities: Sequence[Entity]) -> str | None:
    """What "it" is after the lesson's first `count` steps: the last thing they name
    (a parameter stands for its bound thing); None when they name none."""
    things = {e.id for e in entities if e.kind == "object"}
    bound = {"{" + name + "}": entity for entity, name in lesson.binding.items()}
    it: str | None = None
    for step in lesson.steps[:count]:
        for leaf in step.leaves():
            for value in leaf.arg_map.values():
                value = bound.get(str(value), value)
                if isinstance(value, str) and value in things:
                    it = value
    return it


def _inherit_it(child: Lesson, parent: Lesson) -> None:
    """A nested lesson whose step says "it" ("search the whole house for it") and names
    nothing is about the parent's thing: it takes the parent's parameter, so its own
    steps can say "it" too and the parent calls it with that thing."""
    if child.binding or not _IT.search(child.clause.lower()) or not parent.binding:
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


def _synonym_phrase(lesson: Lesson) -> str:
    """The words to record for an existing skill: the whole clause when it names nothing."""
    return (lesson.clause.strip().lower() if not lesson.used_params
            else lesson.name.replace("_", " "))


def skill_text(skill: Skill) -> str:
    return skill.description or skill.name.replace("_", " ")


def _steps(node: Node) -> list[Node]:
    return list(node.children) if node.type is NodeType.SEQUENCE else [node]
