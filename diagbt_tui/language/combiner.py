"""Step 3 of Algorithm 1: candidate trees, said back in English, nearest one kept.

The parsed structure and each clause's readings allow a small set of trees (every
reading of every clause, combined by the connectives' ops). They are pruned (a check
slot only takes checks, leaves stay leaves, enumeration only up to `max_elements`
leaves, at most `max_candidates` trees), back-translated with the templates, embedded
in ONE batch together with the instruction, and the nearest wins; a reading's prior
(how much weaker its lexical evidence was) is added to its similarity. With a single
candidate there is nothing to compare and no encoder call at all.

Every node carries a note: which words produced it and by which rule or synonym.
"""

from __future__ import annotations

import itertools
from collections.abc import Callable, Mapping, Sequence
from dataclasses import dataclass, field

import numpy as np

from diagbt_tui.bt import spec
from diagbt_tui.bt.spec import ArgValue, Node, NodeType
from diagbt_tui.language.encoder import Encoder
from diagbt_tui.language.grammar import Grammar
from diagbt_tui.language.grounding import Grounding
from diagbt_tui.language.parser import Struct
from diagbt_tui.language.templates import Names, Templates

Path = tuple[int, ...]


@dataclass(frozen=True)
class Note:
    """Why a node is there: the words and the rule, synonym or similarity behind it."""

    path: Path
    words: str
    by: str
    score: float


@dataclass(frozen=True)
class Candidate:
    tree: Node
    prior: float = 0.0
    notes: tuple[Note, ...] = ()
    text: str = ""
    score: float = 0.0


@dataclass
class Combination:
    best: Candidate
    candidates: list[Candidate] = field(default_factory=list)
    margin: float | None = None
    encoder_calls: int = 0


def _shift(notes: Sequence[Note], prefix: Path) -> list[Note]:
    return [Note(prefix + n.path, n.words, n.by, n.score) for n in notes]


def _is_check(node: Node) -> bool:
    if node.type is NodeType.CONDITION:
        return True
    if node.type in (NodeType.INVERTER, NodeType.SEQUENCE, NodeType.FALLBACK):
        return all(_is_check(c) for c in node.children)
    return False


class Combiner:
    """Builds and scores the candidate trees of one parsed instruction."""

    def __init__(self, grammar: Grammar, templates: Templates,
                 encoder_factory: Callable[[], Encoder] | None = None,
                 names: Names | None = None, naive: bool = False) -> None:
        self.grammar = grammar
        self.templates = templates
        self.encoder_factory = encoder_factory
        self.names = names or {}
        self.naive = naive
        self.max_candidates = grammar.limit("max_candidates", 24)
        self.max_elements = grammar.limit("max_elements", 8)
        self.until_attempts = grammar.limit("until_attempts", 10)
        self.until_wait = grammar.limit("until_wait_seconds", 3)
        self.while_pause = grammar.limit("while_pause_seconds", 2)
        self.encoder_calls = 0  # encode() calls made, for encoders that count nothing

    def combine(self, instruction: str, structure: Struct,
                groundings: Mapping[int, list[Grounding]]) -> Combination:
        """The candidate nearest `instruction` (every grounding must be ok)."""
        single = len(groundings) > self.max_elements
        self._readings = {k: (v[:1] if single else v) for k, v in groundings.items()}
        candidates = self.variants(structure, "do")
        unique: dict[Node, Candidate] = {}
        for c in sorted(candidates, key=lambda c: -c.prior):
            unique.setdefault(c.tree, c)
        candidates = list(unique.values())[: self.max_candidates]
        if not candidates:
            raise ValueError("no candidate tree")
        if len(candidates) == 1 or self.encoder_factory is None:
            best = candidates[0]
            return Combination(best, candidates, None, 0)
        return self._score(instruction, candidates)

    # --- scoring -------------------------------------------------------------------
    def _score(self, instruction: str, candidates: list[Candidate]) -> Combination:
        assert self.encoder_factory is not None
        encoder = self.encoder_factory()
        texts = [self.templates.back_translate(c.tree, self.names) for c in candidates]
        if self.naive:
            rows = [encoder.encode([t])[0] for t in [instruction, *texts]]
            vectors = np.asarray(rows)
            calls = len(rows)
        else:
            vectors = encoder.encode([instruction, *texts])
            calls = 1
        self.encoder_calls += calls
        sims = vectors[1:] @ vectors[0]
        scored = [Candidate(c.tree, c.prior, c.notes, t, float(s) + c.prior)
                  for c, t, s in zip(candidates, texts, sims, strict=True)]
        scored.sort(key=lambda c: -c.score)
        margin = round(scored[0].score - scored[1].score, 4)
        return Combination(scored[0], scored, margin, calls)

    # --- enumeration -------------------------------------------------------------------
    def variants(self, s: Struct, slot: str) -> list[Candidate]:
        if s.op == "clause":
            assert s.clause is not None
            out = [self._leaf(g) for g in self._readings.get(s.clause.index, []) if g.ok]
            if slot == "check":
                checks = [c for c in out if _is_check(c.tree)]
                out = checks or out
            return out
        if s.op == "check":
            return self.variants(s.children[0], "check")
        slots = _slots(s.op, s.children)
        per_child = [self.variants(c, slot if sl == "same" else sl)
                     for c, sl in zip(s.children, slots, strict=True)]
        out = []
        for combo in itertools.islice(itertools.product(*per_child), self.max_candidates * 4):
            built = self._build(s, list(combo))
            if built is not None:
                out.append(built)
        return out

    def _leaf(self, g: Grounding) -> Candidate:
        assert g.skill is not None
        prior = g.score - 1.0 if g.score <= 1.0 else 0.0
        node, notes = self._one(g, g.args)
        if g.each:  # "close all the doors": the step for each door, in order
            kids = [self._only_if(g, thing, *self._one(g, args))
                    for thing, args in zip(g.group, g.each, strict=True)]
            node = Node(NodeType.SEQUENCE, children=tuple(n for n, _ in kids))
            notes = [Note((), g.clause.text, f"{g.by}, for each", g.score),
                     *(n for k, (_, ns) in enumerate(kids) for n in _shift(ns, (k,)))]
        room_step = self.grammar.room_step()
        if g.place and room_step is not None:
            skill, param = room_step
            go = Node(NodeType.ACTION, name=skill, args=((param, g.place),))
            where = "in the robot's room only" if g.skill.scope == "room" else "where the robot is"
            why = f"{g.skill.name} acts {where} (scope: {g.skill.scope}): go there first"
            notes = [Note((), g.clause.text, why, 1.0), Note((0,), g.clause.text, why, 1.0),
                     *_shift(notes, (1,))]
            node = Node(NodeType.SEQUENCE, children=(go, node))
        return Candidate(node, prior, tuple(notes))

    @staticmethod
    def _one(g: Grounding, args: tuple[tuple[str, ArgValue], ...]) -> tuple[Node, list[Note]]:
        """The grounded step with `args`, inverted when its check was negated."""
        assert g.skill is not None
        node = Node(g.skill.node_type, name=g.skill.name, args=args)
        notes = [Note((), g.clause.text, g.by, g.score)]
        if g.negated:
            node = spec.inverter(node)
            notes = [Note((), g.negation, f"negation '{g.negation}'", 1.0), *_shift(notes, (0,))]
        return node, notes

    def _only_if(self, g: Grounding, thing: str, node: Node,
                 notes: list[Note]) -> tuple[Node, list[Note]]:
        """A step for one of several things asked for in a state ("close the open doors"),
        done only if that thing is in it: when(is_open(door), close(door))."""
        checks = [self.grammar.state_checks[s] for s in g.only if s in self.grammar.state_checks]
        if not checks or g.skill is None or g.skill.kind == "condition":
            return node, notes
        for name, param, holds in checks:
            check = Node(NodeType.CONDITION, name=name, args=((param, thing),))
            cond = check if holds else spec.inverter(check)
            why = f"only if it is {' and '.join(g.only)} ('{g.clause.text}')"
            checked = [Note(path, g.clause.text, why, 1.0)
                       for path in ((0,), (0, 0))[:1 if holds else 2]]
            notes = [Note((), g.clause.text, why, 1.0), *checked, *_shift(notes, (1,)),
                     _NOTHING]
            node = spec.when(cond, node)
        return node, notes

    def _build(self, s: Struct, kids: list[Candidate]) -> Candidate | None:
        if not kids:
            return None
        prior = sum(k.prior for k in kids)
        op = s.op
        note = Note((), s.words, f"rule '{s.rule}' ({op})", 1.0)
        if op == "sequence":  # "make sure the doors are closed, then ...": one step list
            kids = [k for kid, part in zip(kids, s.children, strict=True)
                    for k in (_spread(kid, part) if part.op == "ensure" else [kid])]
        if op == "fallback" and len(kids) == 2 and _is_when(kids[0].tree):
            # "if C X, otherwise Y" split at "otherwise" first: if_then_else(C, X, Y)
            cond, then = _part(kids[0], 0), _part(kids[0], 1)
            return _compose(NodeType.IF_THEN_ELSE, [cond, then, kids[1]], note, prior)
        if op in ("sequence", "fallback", "parallel", "explicit"):
            kind = NodeType(s.node_type) if op == "explicit" else NodeType(op)
            return _compose(kind, kids, note, prior)
        if op in ("if", "unless"):
            cond = kids[0] if op == "if" else _negate(kids[0])
            return _when(s, cond, _spread(kids[1], s.children[1]), prior)
        if op == "if_else":
            then = _body(s, _spread(kids[1], s.children[1]))
            return _compose(NodeType.IF_THEN_ELSE, [kids[0], then, kids[2]], note, prior)
        if op == "until":
            body = _compose(NodeType.SEQUENCE, [*_spread(kids[0], s.children[0]), kids[1]],
                            Note((), s.words, f"rule '{s.rule}' (until)", 1.0), 0.0)
            return _decorate(spec.retry(body.tree, self.until_attempts), body, note, prior)
        if op == "wait_until":
            return self._wait_until(s, kids[0], note, prior)
        if op == "while":
            step, cond = kids
            if not _is_check(cond.tree):  # "say hello while you drive": at the same time
                note = Note((), s.words, f"rule '{s.rule}' (parallel)", 1.0)
                return _compose(NodeType.PARALLEL, kids, note, prior)
            return self._while(s, cond, [*_spread(step, s.children[0]), self._pause(s)], prior)
        if op == "wait_while":
            return self._while(s, kids[0], [self._pause(s)], prior)
        if op == "ensure":  # holds already, or the step brings it about
            return _ensure(kids[0], kids[1], note, prior)
        if op == "go_on":  # a check along the way: what it found, the plan goes on
            return _decorate(spec.force_success(kids[0].tree), kids[0], note, prior)
        if op in ("repeat", "retry", "timeout"):
            n = s.count or 1
            child = kids[0]
            node = {"repeat": lambda: spec.repeat(child.tree, n),
                    "retry": lambda: spec.retry(child.tree, n),
                    "timeout": lambda: spec.timeout(child.tree, float(n))}[op]()
            return _decorate(node, child, note, prior)
        return None

    def _pause(self, s: Struct) -> Candidate:
        """The wait between two rounds of a while loop (`while_pause_seconds`)."""
        step = self.grammar.wait_step()
        if step is None:
            raise ValueError("the grammar has no wait_step for 'while'")
        name, param = step
        why = f"rule '{s.rule}' (wait {self.while_pause} s before the next round)"
        return Candidate(Node(NodeType.ACTION, name=name, args=((param, self.while_pause),)),
                         0.0, (Note((), s.words, why, 1.0),))

    def _while(self, s: Struct, cond: Candidate, steps: list[Candidate],
               prior: float) -> Candidate:
        """"while C, X" = while_do_else(C, keep_running_until_failure(sequence(X, pause)),
        always_success): X again and again while C holds, C checked every tick (a running
        X is halted when C stops holding); SUCCESS once C does not hold, FAILURE if X
        fails. "while the tv is off, wait" is the same loop with only the pause."""
        why = Note((), s.words, f"rule '{s.rule}' (while: again and again while the check "
                   "holds, done when it does not)", 1.0)
        body = _body(s, steps)
        again = _decorate(spec.keep_running_until_failure(body.tree), body,
                          Note((), s.words, f"rule '{s.rule}' (again while it holds)", 1.0),
                          0.0)
        return _compose(NodeType.WHILE_DO_ELSE, [cond, again, _always()], why, prior)

    def _wait_until(self, s: Struct, cond: Candidate, note: Note, prior: float) -> Candidate:
        """"wait until Y": "keep waiting a few seconds until Y", as bounded as the other
        until forms (the wait step and its seconds are the grammar's)."""
        step = self.grammar.wait_step()
        if step is None:
            raise ValueError("the grammar has no wait_step for 'wait until'")
        name, param = step
        wait = Candidate(Node(NodeType.ACTION, name=name, args=((param, self.until_wait),)),
                         0.0, (Note((), s.words, f"rule '{s.rule}' (wait {self.until_wait} s)",
                                    1.0),))
        body = _compose(NodeType.SEQUENCE, [wait, cond],
                        Note((), s.words, f"rule '{s.rule}' (until)", 1.0), 0.0)
        return _decorate(spec.retry(body.tree, self.until_attempts), body, note, prior)


def _slots(op: str, children: Sequence[Struct]) -> list[str]:
    """Which children of an op are checks (an if's first part, an until's last)."""
    n = len(children)
    if op in ("if", "unless", "if_else", "ensure"):
        return ["check"] + ["do"] * (n - 1)
    if op == "until":
        return ["do", "check"]
    if op == "while":
        return ["same", "check"]
    if op in ("wait_until", "wait_while", "go_on"):
        return ["check"]
    return ["same"] * n


def _spread(kid: Candidate, struct: Struct) -> list[Candidate]:
    """A step list said as one part ("if X, Y and Z") joins its parent's children."""
    if struct.op not in ("sequence", "ensure") or kid.tree.type is not NodeType.SEQUENCE:
        return [kid]
    out = [_part(kid, i) for i in range(len(kid.tree.children))]
    if out:
        out[0] = Candidate(out[0].tree, kid.prior, out[0].notes)
    return out


def _ensure(check: Candidate, step: Candidate, note: Note, prior: float) -> Candidate:
    """"make sure X" is "if not X, the step that brings X about": when(not X, Y), nothing
    to do when X holds already ("make sure the tv is off" = "if the tv is on, switch it
    off"); with a plural ("make sure the doors are closed") the check and the step are one
    per thing, and each thing is seen to on its own."""
    checks, steps = check.tree.children, step.tree.children
    paired = (check.tree.type is step.tree.type is NodeType.SEQUENCE
              and len(checks) == len(steps) > 1)
    if not paired:
        return _if_not(check, step, note, prior)
    each = [_if_not(_part(check, i), _part(step, i), note, 0.0) for i in range(len(checks))]
    return _compose(NodeType.SEQUENCE, each, note, prior)


def _if_not(check: Candidate, step: Candidate, note: Note, prior: float) -> Candidate:
    """when(not X, Y): Y only when X does not hold yet."""
    return _compose(NodeType.IF_THEN_ELSE,
                    [_negate(check, Note((), note.words, "make sure: only if not yet", 1.0)),
                     step, _always()], note, prior)


def _part(whole: Candidate, i: int) -> Candidate:
    """Child `i` of a candidate's tree, with the notes about it."""
    notes = tuple(Note(n.path[1:], n.words, n.by, n.score) for n in whole.notes
                  if n.path[:1] == (i,))
    return Candidate(whole.tree.children[i], 0.0, notes)


#: The note of a conditional's third child: what it does when its check does not hold.
_NOTHING = Note((2,), "", "nothing to do when the check does not hold", 1.0)


def _is_when(node: Node) -> bool:
    """when(C, X): an if_then_else whose else is nothing to do."""
    return (node.type is NodeType.IF_THEN_ELSE and len(node.children) == 3
            and node.children[2].type is NodeType.ALWAYS_SUCCESS)


def _always() -> Candidate:
    """The else branch of "X if C": always_success, nothing to do."""
    return Candidate(spec.always_success(), 0.0, (Note((), "", _NOTHING.by, 1.0),))


def _body(s: Struct, steps: list[Candidate]) -> Candidate:
    """The guarded steps as one child: the step itself, or a sequence of them."""
    if len(steps) == 1:
        return steps[0]
    return _compose(NodeType.SEQUENCE, steps,
                    Note((), s.words, f"rule '{s.rule}' (the guarded steps)", 1.0), 0.0)


def _when(s: Struct, cond: Candidate, steps: list[Candidate], prior: float) -> Candidate:
    """when(C, X) = if_then_else(C, X, always_success): "X if C", "if C, X", "unless C, X".
    When C does not hold there is nothing to do (SUCCESS), alone or as a step of a longer
    plan; a failure of X still fails it."""
    why = Note((), s.words, f"rule '{s.rule}' ({s.op}: nothing to do when the check fails)",
               1.0)
    return _compose(NodeType.IF_THEN_ELSE, [cond, _body(s, steps), _always()], why, prior)


def _compose(kind: NodeType, kids: list[Candidate], note: Note, prior: float) -> Candidate:
    notes = [note]
    for i, k in enumerate(kids):
        notes.extend(_shift(k.notes, (i,)))
    node = Node(kind, children=tuple(k.tree for k in kids))
    return Candidate(node, prior, tuple(notes))


def _decorate(node: Node, child: Candidate, note: Note, prior: float) -> Candidate:
    return Candidate(node, prior, (note, *_shift(child.notes, (0,))))


def _negate(c: Candidate, why: Note | None = None) -> Candidate:
    """not X; not (not X) is X again. `why`: the inverter's note (default: 'unless')."""
    if c.tree.type is NodeType.INVERTER:
        inner = _part(c, 0)
        return Candidate(inner.tree, c.prior, inner.notes)
    why = why or Note((), "unless", "negation 'unless'", 1.0)
    return Candidate(spec.inverter(c.tree), c.prior, (why, *_shift(c.notes, (0,))))


def combine(instruction: str, structure: Struct, groundings: Mapping[int, list[Grounding]],
            grammar: Grammar | None = None, templates: Templates | None = None,
            encoder: Encoder | None = None, names: Names | None = None) -> Combination:
    """Candidates of one parsed, grounded instruction, nearest first (see Combiner)."""
    from diagbt_tui.language.grammar import load_grammar
    from diagbt_tui.language.templates import load_templates

    factory = (lambda: encoder) if encoder is not None else None
    combiner = Combiner(grammar or load_grammar(), templates or load_templates(), factory, names)
    return combiner.combine(instruction, structure, groundings)
