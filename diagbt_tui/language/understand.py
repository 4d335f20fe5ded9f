"""From an instruction to a behavior tree, offline: the paper's Algorithm 1.

    u = Understander(skills, entities)          # encoder: shared all-MiniLM-L6-v2
    r = u.understand("go to the kitchen and get a bowl")
    r.kind, r.text, r.tree, r.explain           # "tree", "I'll go to the kitchen and ..."

Parse (parser.py, connectives as data in skills/grammar.yaml), ground each clause
(grounding.py: patterns and synonyms first, embeddings only when those fail), combine
(combiner.py: candidates said back with skills/templates.yaml, one embedding batch),
explain (every node: the words, the rule or synonym, the score; the margin over the
runner-up). A problem in any clause stops before combining and becomes the answer: a
question (an ambiguous or unknown reference, a missing argument) or "unknown" (a step
no skill covers: type B, the dialogue's teaching flow).

Tree conventions (the regression table in tests/language/ follows them):
- "X and Y", "X, then Y", "X. Y.", "first X then Y", "X before Y", "after X, Y",
  "Y after X": sequence(X, Y); nested step lists are flattened.
- "if/when X, Y", "Y if X", "Y only if X": when(X, Y) = if_then_else(X, Y,
  always_success): Y when X holds, otherwise nothing to do (SUCCESS); "if X, Y and Z" is
  when(X, sequence(Y, Z)); "Y and Z but only if X" guards both; "only if X" alone is a
  check. A negated check ("is not open", "is closed", "you don't see") is
  inverter(condition).
- "Y unless X" / "unless X, Y": when(inverter(X), Y), the same as "if not X, Y".
- "X, otherwise Y" / "X, if that fails Y": fallback(X, Y);
  "if X then Y else Z", "if X Y, otherwise Z": if_then_else(X, Y, Z).
- "X while Y", "X and Y at the same time": parallel(X, Y) (all must succeed);
  "while Y, X": parallel(X, Y) too (the main step first), when Y is a step.
- "while C, X", "X while C" with C a check: while_do_else(C, keep_running_until_failure(
  sequence(X, wait(while_pause_seconds))), always_success): X again and again while C
  holds, SUCCESS when it stops; "while the tv is off, wait" loops the pause alone.
- A conditional step of a longer plan is skipped when its check fails, and the plan
  goes on: "go to X and pick Y if Z" is sequence(go_to X, when(Z, pick Y)), as a lone
  "if Z, Y" is when(Z, Y) (the dialogue says what it found: "Nothing to do: the tv is
  not on"). Without a comma
  ("if X Y, then Z", "if X Y and if W V") the guarded step ends at a comma or before the
  next "and if"; "If X. Y." reads "if X, Y"; a condition with no step is a check. A
  step after the guarded one that says "it" of what it handled is guarded with it: "if
  you see the remote pick it up, then give it to me" is when(X, sequence(pick, give)) (the
  grammar's `back_references`); the plan goes on from the first step that does not.
- "repeat X 3 times", "X twice": repeat(X, times=3); "try X up to 3 times":
  retry(X, attempts=3); "keep X until Y": retry(sequence(X, Y), attempts=10);
  "wait until Y", "wait for Y to be on": retry(sequence(wait(3), Y), attempts=10);
  "X within 30 seconds": timeout(X, 30), "within 2 minutes": timeout(X, 120).
  "turn on the tv for 10 seconds": sequence(switch_on, wait(10), switch_off) (the
  grammar's `undo_steps`); a step with nothing to undo is done and then waited after:
  "go to the couch for 5 minutes" is sequence(go_to(couch), wait(300)); a step the time
  belongs to keeps it ("wait for 10 seconds", "say hello for 10 seconds": `timed_steps`),
  and with no wait skill every such step keeps it ("cook for 8 minutes"). One step over
  several things for a time is the step for each, the wait, the undoing for each.
- "take X to <place>" puts X there (place), "take X to me" hands it over (give);
  "take X and Y to <place>" takes each there (the verb and the place go with each thing),
  and so does "pick up X and Y and take them to <place>" (the step that says them is done
  for each, after the steps before it: sequence(pick X, place X, pick Y, place Y));
  "take me to / lead me to X" goes to X; "come back", "come here" go to the user.
  A thing the user asks to have is handed over: "get the remote for me" (no place said),
  "i want the remote", "can i have the keys" are give (the give skill's `patterns`).
- In a check, "X or Y" is fallback(X, Y) and "X and Y" sequence(X, Y); a state said once
  for several things holds for each: "the tv and the stove are off".
- A head noun said once for two names is said for each before parsing: "close the
  kitchen and bedroom doors" is "close the kitchen door and the bedroom door"
  (`EntityIndex.distribute`, only when both name things), and so is a determiner said
  once: "take the keys and remote to the couch" is "... the keys and the remote ..." (not
  before a word a step starts with: "go to the kitchen and dock" docks). A question
  about two things is one question: "are the tv and the stove off?".
- "make sure X is <state>" is when(not X, the step that brings it about): "make sure the
  tv is off" is "if the tv is on, switch it off", when(is_on(tv), switch_off(tv)), one
  such step per thing for "make sure the doors are closed" (the grammar's
  `ensure_steps`); a state with no step there stays a check.
- Explicit descriptions ("create a selector with A and B"): that node with those
  children, each child grounded like any clause (snake_case names are names).
- "X but first Y": sequence(Y, X); "either X or Y": fallback(X, Y).
- A step that only names things borrows the previous step's verb: "open the bathroom
  door and the bedroom door" opens both; and what it does not name: "put the cup on the
  kitchen table and the plate" puts both there.
- A step that is only its verb takes the first thing a step after it names that fits
  what it lacks: "open and (then) close the fridge" is sequence(open(fridge),
  close(fridge)), "pick up and bring me the keys" picks them up and hands them over,
  "repeat opening and closing the fridge 2 times" repeats both; only in a sequence, in
  written order ("close the fridge after opening" asks what to open), and nothing is
  taken that does not fit ("open and go to the kitchen" asks what to open). Several
  verbs for several things are each verb for each thing, thing by thing (one gripper):
  "switch on and off the tv and the stove" is sequence(switch_on(tv), switch_off(tv),
  switch_on(stove), switch_off(stove)); particles after several things go with the verb
  for each: "turn the tv and the stove off", "switch the tv and the stove on and off".
- A prohibition ("do not go to the kitchen") is never turned into a tree: kind
  "unknown" with a message (a tree can only say what to do).
- A plural or a quantifier means each thing that fits: "close all the doors", "close the
  doors", "close every door" is sequence(close(d) for each door), doors after the other
  things ("close everything" shuts no door it must pass again); a check over them holds
  when it holds for each; "them" after it is each of them too. A state before a name is
  no name: "the open door" is a door (when several fit, the question carries the state
  and the dialogue asks among those the world shows open); with a plural the state is
  checked at run time: "close the open doors" is sequence(when(is_open(d), close(d)) for
  each door) (the grammar's `state_checks`).
- A yes/no question is a check: "is the fridge closed?" is inverter(is_open(fridge)),
  "can you see the keys?" is_visible(keys) (the session answers once it ran).
- "it"/"them"/"that" refer to the last entity named (in this instruction, else the
  dialogue's `Context.last_object`, else its `Context.earlier` things, most recent
  first) that fits the parameter's type.

`runner_up_margin` is None when the instruction allowed a single tree (nothing was
compared, no encoder call); `Context.resolved` carries answers to earlier questions
("the mug" -> "red_mug", "the unicorn" -> "keys", "it" -> "book").
"""

from __future__ import annotations

import logging
import threading
import time
from collections.abc import Mapping, Sequence
from dataclasses import dataclass, field
from typing import Any

from diagbt_tui.bt.canonical import to_dict
from diagbt_tui.bt.spec import Node, NodeType
from diagbt_tui.errors import DiagbtError
from diagbt_tui.language.combiner import Combination, Combiner
from diagbt_tui.language.encoder import Encoder, shared_encoder
from diagbt_tui.language.entities import Entity
from diagbt_tui.language.grammar import Grammar, load_grammar
from diagbt_tui.language.grounding import (
    EMBEDDED_PER_SKILL,
    Grounder,
    Grounding,
    Problem,
    References,
)
from diagbt_tui.language.parser import ParsedInstruction, Parser
from diagbt_tui.language.templates import Templates, load_templates
from diagbt_tui.memory.skill import Skill

KINDS = ("tree", "question", "unknown", "error")
log = logging.getLogger(__name__)


@dataclass(frozen=True)
class Context:
    """Dialogue state the session passes in: who "it" is, answers already given."""

    last_object: str | None = None
    resolved: Mapping[str, str] = field(default_factory=dict)  # "the mug" -> "red_mug"
    # things of earlier turns, most recent first: "it" when last_object does not fit the
    # step ("turn it off" after "turn the tv on", the last object being the apple)
    earlier: tuple[str, ...] = ()
    # the things the last plan named, when several: "them" in "open them" after "close the
    # kitchen door and the living room door" opens both doors
    group: tuple[str, ...] = ()


@dataclass(frozen=True)
class Explanation:
    """Why node `node_id` is in the tree."""

    node_id: str
    words: str
    by: str
    score: float

    def to_json(self) -> dict[str, Any]:
        return {"node": self.node_id, "words": self.words, "by": self.by,
                "score": round(self.score, 3)}


@dataclass
class Understanding:
    """The answer to one instruction."""

    kind: str  # tree | question | unknown | error
    text: str  # what the robot says
    tree: Node | None = None
    explain: list[Explanation] = field(default_factory=list)
    runner_up_margin: float | None = None
    parse_ms: float = 0.0
    options: list[str] = field(default_factory=list)  # questions: entity ids
    about: str = ""  # questions: the words asked about
    question_type: str = ""  # ambiguous | unknown_entity | missing_argument
    clause: str = ""  # unknown: the words no skill covers
    problem: Problem | None = None
    parsed: ParsedInstruction | None = None
    groundings: list[list[Grounding]] = field(default_factory=list)
    candidates: list[tuple[str, float]] = field(default_factory=list)
    last_object: str | None = None  # the last entity named, for the next turn's "it"
    encoder_calls: int = 0

    def to_json(self) -> dict[str, Any]:
        """The `diagbt say --json` contract."""
        out: dict[str, Any] = {"kind": self.kind, "text": self.text}
        if self.kind == "tree" and self.tree is not None:
            out["tree"] = to_dict(self.tree)
            out["parse_ms"] = round(self.parse_ms, 2)
            out["explain"] = [e.to_json() for e in self.explain]
            out["runner_up_margin"] = self.runner_up_margin
            return out
        if self.kind == "question":
            out.update(options=list(self.options), about=self.about,
                       question_type=self.question_type)
        elif self.kind == "unknown":
            out["clause"] = self.clause
        return out


class Understander:
    """Instructions to trees over one skill list and one world's entities."""

    def __init__(self, skills: Sequence[Skill], entities: Sequence[Entity],
                 encoder: Encoder | None = None, grammar: Grammar | None = None,
                 templates: Templates | None = None, naive: bool = False,
                 embedded_per_skill: int | None = EMBEDDED_PER_SKILL) -> None:
        """`naive`: the benchmark's baseline (no skill-text cache, one call per text);
        `embedded_per_skill`: see Grounder (None: the old, unbounded way)."""
        self.grammar = grammar or load_grammar()
        self.templates = templates or load_templates()
        self._encoder = encoder
        wait = self.grammar.wait_step()
        self.parser = Parser(self.grammar, waits=wait is not None and any(
            s.name == wait[0] for s in skills))
        self.grounder = Grounder(skills, entities, self.grammar, None, naive=naive,
                                 embedded_per_skill=embedded_per_skill)
        self.grounder.encoder = _Lazy(self)
        names = {eid: self.grounder.index.display(eid) for eid in self.grounder.index.entities}
        self.names = names
        self.combiner = Combiner(self.grammar, self.templates, self.encoder, names, naive)
        self._lock = threading.Lock()  # one instruction at a time (a UI worker, a replay)

    @property
    def skills(self) -> list[Skill]:
        return self.grounder.skills

    def encoder(self) -> Encoder:
        if self._encoder is None:
            self._encoder = shared_encoder()
        return self._encoder

    def _forwards(self) -> int:
        """Model forward passes so far (the benchmark's measure of encoder cost)."""
        count = getattr(self._encoder, "forward_calls", None)
        if isinstance(count, int):
            return count
        return self.grounder.encoder_calls + self.combiner.encoder_calls

    def warm(self) -> None:
        """Load the model and embed the skill texts now, not at the first odd clause."""
        self.grounder.warm()

    def understand(self, text: str, context: Context | None = None) -> Understanding:
        """Never raises on any text: bad input gives kind "error" or "unknown"."""
        started = time.perf_counter()
        try:
            with self._lock:
                result = self._understand(text if isinstance(text, str) else str(text),
                                          context or Context())
        except RecursionError:
            result = Understanding("error", self.templates.phrase("too_long", limit=len(text)))
        except (DiagbtError, ValueError) as err:  # a tree the parts could not make
            log.warning("no tree for %r: %s", text[:200], err)
            result = Understanding("error", self.templates.phrase("no_tree"))
        result.parse_ms = (time.perf_counter() - started) * 1000
        return result

    def _understand(self, text: str, context: Context) -> Understanding:
        parsed = self.parser.parse(self.grounder.distribute(text))
        if parsed.problem:
            limit = {"too_long": self.grammar.limit("max_chars", 2000),
                     "too_many_clauses": self.grammar.limit("max_clauses", 12),
                     "too_large_number": self.grammar.max_number}
            return Understanding("error", self.templates.phrase(
                parsed.problem, limit=limit.get(parsed.problem, 0)), parsed=parsed)
        assert parsed.structure is not None
        refs = References(last_object=context.last_object, earlier=context.earlier,
                          resolved={k.lower(): v for k, v in context.resolved.items()},
                          group=tuple(context.group))
        forwards = self._forwards()
        self.grounder.prefetch(parsed.clauses)
        groundings: list[list[Grounding]] = []
        last = context.last_object
        following = parsed.structure.next_steps()
        for clause in parsed.clauses:
            readings = self.grounder.ground_clause(clause, refs, following.get(clause.index, ()))
            groundings.append(readings)
            last = refs.history[-1] if refs.history else context.last_object
            if not readings[0].ok:  # the first problem is the answer; stop here
                answer = self._problem(readings[0])
                answer.parsed, answer.groundings, answer.last_object = parsed, groundings, last
                answer.encoder_calls = self._forwards() - forwards
                return answer
        by_index = {c.index: g for c, g in zip(parsed.clauses, groundings, strict=True)}
        combination = self.combiner.combine(parsed.normalised, parsed.structure, by_index)
        answer = self._tree(combination)
        answer.parsed, answer.groundings, answer.last_object = parsed, groundings, last
        answer.encoder_calls = self._forwards() - forwards
        return answer

    def _tree(self, c: Combination) -> Understanding:
        best = c.best
        plan = self.templates.back_translate(best.tree, self.names)
        explain = [Explanation(_node_id(n.path), n.words, n.by, n.score) for n in best.notes]
        if c.margin is not None:
            explain = [Explanation(e.node_id, e.words, e.by, best.score)
                       if e.node_id == "0" and e.by.startswith("rule") else e for e in explain]
        explain.sort(key=lambda e: [int(p) for p in e.node_id.split(".")])
        said = self.templates.phrase("tree", plan=plan)
        cond, comma, rest = plan.partition(", ")
        if _only_checks(best.tree):  # "is the tv on?": "I'll check the tv is on."
            said = self.templates.phrase("tree_checks", plan=plan)
        elif plan.startswith("if ") and comma and not rest.startswith("otherwise"):
            said = self.templates.phrase("tree_guarded", cond=cond, plan=rest)
        return Understanding(
            "tree", _sentence(said), best.tree, explain,
            c.margin, candidates=[(x.text, round(x.score, 4)) for x in c.candidates if x.text])

    def _problem(self, g: Grounding) -> Understanding:
        p = g.problem
        assert p is not None
        t = self.templates
        if p.kind == "prohibition":
            said = t.phrase("prohibition", clause=t.user_view(p.about))
            return Understanding("unknown", said, clause=p.about, problem=p,
                                 question_type="prohibition")
        if p.kind == "unknown_check":  # "turn off the tv when you leave": no such check
            said = t.phrase("unknown_check", clause=t.user_view(p.about))
            return Understanding("error", said, clause=p.about, problem=p)
        if p.kind == "not_on":  # "put the cup next to the plate": no such placement
            said = t.phrase("not_on", where=t.user_view(p.about))
            return Understanding("error", said, clause=g.clause.text, problem=p)
        if p.kind == "not_understood":
            said = t.phrase("not_understood", clause=t.user_view(p.about))
            return Understanding("unknown", said, clause=p.about, problem=p)
        displays = [self.names.get(o, o) for o in p.options]
        word = _strip(p.about, self.grounder.index.determiners)
        if p.kind == "ambiguous":
            noun = word.split()[-1] if word else "one"
            said = t.phrase("ambiguous", noun=noun, options=t.options(displays))
        elif p.kind == "unknown_entity":
            key = "unknown_entity_near" if displays else "unknown_entity"
            said = t.phrase(key, word=word, options=t.options(displays))
        else:
            kind = p.param_type if p.param_type not in ("any", "place") else "thing or place"
            said = t.phrase("missing_argument", words=t.user_view(p.about), type=kind)
            said = said.replace(" a o", " an o").replace(" a a", " an a")
        return Understanding("question", said, options=list(p.options), about=p.about,
                             question_type=p.kind, problem=p)


class _Lazy:
    """The encoder, created on first use (bad input never loads the model)."""

    def __init__(self, owner: Understander) -> None:
        self.owner = owner

    def encode(self, texts: Sequence[str]) -> Any:
        return self.owner.encoder().encode(texts)


def _only_checks(node: Node) -> bool:
    """A plan that only checks: conditions, negated or in a sequence (a question)."""
    if node.type is NodeType.CONDITION:
        return True
    if node.type is NodeType.INVERTER:
        return node.child.type is NodeType.CONDITION
    return node.type is NodeType.SEQUENCE and all(_only_checks(c) for c in node.children)


def _node_id(path: tuple[int, ...]) -> str:
    return ".".join(["0", *map(str, path)])


def _sentence(text: str) -> str:
    return text[:1].upper() + text[1:] if text else text


def _strip(words: str, determiners: frozenset[str]) -> str:
    parts = words.split()
    while parts and parts[0] in determiners:
        parts = parts[1:]
    return " ".join(parts)
