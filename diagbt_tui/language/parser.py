"""Step 1 of Algorithm 1: split an instruction into clauses and connectives.

The connectives are data (`skills/grammar.yaml`); this module only normalises the text
and applies the rules top-down: sentences first, then the first rule whose pattern
matches a span, recursively on its groups. The result is a small structure tree
(`Struct`) whose leaves are `Clause`s; grounding maps the clauses to skills and the
combiner turns the structure into candidate behavior trees.
"""

from __future__ import annotations

import re
import unicodedata
from collections.abc import Callable
from dataclasses import dataclass, field

from diagbt_tui.language.grammar import Grammar, Rule, load_grammar

_KEEP = re.compile(r"[^a-z0-9_ ,;:.!?']+")
_PUNCT_SPACE = re.compile(r"\s*([,;:.!?])(?:\s*[,;:.!?])*\s*")
_SPACES = re.compile(r"\s+")
_INNER_PUNCT = re.compile(r"\s*[:;.!?]\s*")
_MAX_DEPTH = 40


@dataclass(frozen=True)
class Clause:
    """One step or check of the instruction, in normalised words."""

    text: str
    start: int
    role: str = "do"  # "do": a step to perform; "check": a condition to test
    index: int = -1  # position among the clauses, in the order they were written


@dataclass(frozen=True)
class Struct:
    """A node of the parsed structure: a clause, or an op over parts."""

    op: str  # "clause" or one of grammar.OPS
    children: tuple[Struct, ...] = ()
    clause: Clause | None = None
    count: int | None = None  # repeat times, retry attempts, timeout seconds
    rule: str = ""  # the grammar rule that built it
    words: str = ""  # the span of text it covers
    node_type: str = ""  # explicit descriptions: sequence | fallback | parallel

    def clauses(self) -> list[Clause]:
        if self.clause is not None:
            return [self.clause]
        return [c for child in self.children for c in child.clauses()]

    def next_steps(self) -> dict[int, tuple[Clause, ...]]:
        """The steps after each step in one sequence, as long as they come next in the
        words too: "open and close the fridge" gives {0: ("close the fridge",)} (a step that
        is only a verb takes its thing from them, see Grounder.ground_clause); "close the
        fridge after opening" gives nothing, its steps being in the other order."""
        out: dict[int, tuple[Clause, ...]] = {}
        if self.op == "sequence":
            run: list[Clause] = []
            for c in (*(c.clause for c in self.children), None):
                if c is None or c.role != "do" or (run and c.index != run[-1].index + 1):
                    out.update({a.index: tuple(run[k + 1:]) for k, a in enumerate(run[:-1])})
                    run = []
                if c is not None and c.role == "do":
                    run.append(c)
        for child in self.children:
            out.update(child.next_steps())
        return out


@dataclass(frozen=True)
class ParsedInstruction:
    """What the parser makes of one instruction."""

    text: str
    normalised: str
    clauses: list[Clause] = field(default_factory=list)
    structure: Struct | None = None
    problem: str = ""  # "", "empty", "no_words", "too_long", "too_many_clauses",
    # "negative_number", "too_large_number"


def normalise(text: str, grammar: Grammar) -> str:
    """Lower case, ASCII words and sentence punctuation only, contractions expanded.

    Accents are taken off, not the letters they sit on: "say héllo to José" says "hello
    to jose", never "h llo to jos".
    """
    text = unicodedata.normalize("NFKC", text).replace("\u2019", "'").replace("\u2018", "'")
    text = "".join(ch for ch in unicodedata.normalize("NFKD", text)
                   if not unicodedata.combining(ch))
    text = "".join(" " if unicodedata.category(ch)[0] == "C" else ch for ch in text).lower()
    for pattern, replacement in grammar.rewrites:
        text = pattern.sub(replacement, text)
    text = _KEEP.sub(" ", text).replace("'", " ")
    text = _PUNCT_SPACE.sub(lambda m: m.group(1) + " ", text)
    return _SPACES.sub(" ", text).strip(" ,;:")


class Parser:
    """Applies a grammar to instructions."""

    def __init__(self, grammar: Grammar | None = None, waits: bool = True) -> None:
        """`waits`: the skills can wait (the grammar's `wait_step`), so "go to the couch
        for 5 minutes" waits there; without, the time stays words of the step ("cook for
        8 minutes" in a kitchen whose skills have no wait)."""
        self.grammar = grammar or load_grammar()
        self.waits = waits

    def parse(self, text: str) -> ParsedInstruction:
        g = self.grammar
        if not text or not text.strip():
            return ParsedInstruction(text, "", problem="empty")
        if len(text) > g.limit("max_chars", 2000):
            return ParsedInstruction(text, "", problem="too_long")
        number = g.number_problem(text)
        if number:  # "repeat -5 times", "wait 1e309 s": refused, never run
            return ParsedInstruction(text, "", problem=number)
        norm = normalise(text, g)
        if not re.search(r"[a-z][a-z]|\b[ai]\b", norm):  # "x", or "é☃ 你好" read as "e"
            return ParsedInstruction(text, norm, problem="no_words")
        sentences = self._sentences(norm)
        parts = [_no_empty(p) for p in self._join_sentences(sentences)]
        structure = parts[0] if len(parts) == 1 else self._sequence(parts, "sentences", norm)
        clauses = sorted(structure.clauses(), key=lambda c: c.start)
        if len(clauses) > g.limit("max_clauses", 12):
            return ParsedInstruction(text, norm, problem="too_many_clauses")
        order = {id(c): i for i, c in enumerate(clauses)}
        structure = _number(structure, order)
        return ParsedInstruction(text, norm, sorted(structure.clauses(), key=lambda c: c.index),
                                 structure)

    # --- sentences -----------------------------------------------------------------
    def _sentences(self, norm: str) -> list[tuple[str, int]]:
        out: list[tuple[str, int]] = []
        pos = 0
        for piece in self.grammar.sentence_split.split(norm):
            start = norm.find(piece, pos)
            pos = start + len(piece)
            body = piece.strip().rstrip(".!?;: ").strip()
            if not body or body in self.grammar.sentence_fillers:
                continue
            joiners = self.grammar.sentence_joiners
            if out and any(re.match(rf"{re.escape(j)}\b", body) for j in joiners):
                prev, prev_start = out[-1]
                out[-1] = (f"{prev}, {body}", prev_start)
                continue
            out.append((body, start))
        return out or [(norm, 0)]

    def _join_sentences(self, sentences: list[tuple[str, int]]) -> list[Struct]:
        """Each sentence parsed; one that only begins something continues into the next:
        "Generate a parallel node. Add child nodes A and B.", "If the door is closed. Open
        it." (a check alone would be a step of its own, not the guard of the next one)."""
        parts = [self._span(s, start, "do", 0) for s, start in sentences]
        for k in range(len(parts) - 2, -1, -1):
            (text, start), (following, _) = sentences[k], sentences[k + 1]
            if parts[k].op == "explicit" and not parts[k].children:
                joined = f"{text} {following}"
            elif self._waits_for_step(parts[k], text):
                joined = f"{text}, {following}"
            else:
                continue
            sentences[k:k + 2] = [(joined, start)]
            parts[k:k + 2] = [self._span(joined, start, "do", 0)]
        return parts

    def _waits_for_step(self, part: Struct, text: str) -> bool:
        """A sentence that opens a condition ("if the door is closed") and holds no step."""
        openers = self.grammar.sentence_conditions
        if part.op not in ("check", "clause") or not openers:
            return False
        return re.match(rf"(?:{'|'.join(map(re.escape, openers))})\b", text) is not None

    # --- spans ---------------------------------------------------------------------
    def _span(self, text: str, start: int, role: str, depth: int) -> Struct:
        text = text.strip(" ,;:")
        if depth < _MAX_DEPTH:
            for rule in self.grammar.rules:
                if role not in rule.roles:
                    continue
                built = self._apply(rule, text, start, role, depth)
                if built is not None:
                    return built
        text = _INNER_PUNCT.sub(" ", text).strip()
        return Struct("clause", clause=Clause(text, start, role), words=text)

    def _apply(self, rule: Rule, text: str, start: int, role: str, depth: int) -> Struct | None:
        m = rule.pattern.match(text)
        if m is None:
            return None
        groups = {k: v.strip(" ,;:") for k, v in m.groupdict().items() if v is not None}
        if any(not groups.get(k) for k in groups if k != "rest"):
            return None
        count = None
        if "n" in groups:
            count = self._count(groups["n"], groups.get("unit"))
            if count is None or count < 1:
                return None

        connective = _connective(text, m)

        def sub(name: str, sub_role: str = role) -> Struct:
            return self._span(groups[name], start + m.start(name), sub_role, depth + 1)

        op = rule.op
        if op == "same":
            return sub("a")
        if op == "join":  # "take the cup from the counter to the sink": a and b, one step
            joined = " ".join(groups[p] for p in rule.parts if p in groups)
            return self._span(joined, start + m.start(rule.parts[0]), role, depth + 1)
        if op == "go_first":  # "go check the stove": a check is made from where the robot
            go = self._span(f"go to {groups['thing']}", start + m.start("thing"), role,
                            depth + 1)  # is, so going to the thing is a step of its own
            return self._sequence([go, sub("a")], rule.name, connective)
        if op == "go_check_each":
            return self._go_check_each(groups, start + m.start("things"), role, depth,
                                       rule.name, connective, sub)
        if op == "explicit":
            return self._explicit(rule, groups, start + m.start("rest"), depth, text)
        if op == "check":
            return _make("check", [sub("cond", "check")], rule.name, connective)
        if op == "shared_state":  # "the tv and the stove are off": each of them is
            first = self._span(f"{groups['a']} is {groups['state']}", start + m.start("a"),
                               role, depth + 1)
            rest = self._span(f"{groups['b']} are {groups['state']}", start + m.start("b"),
                              role, depth + 1)
            return _make("sequence", [first, rest], rule.name, connective)
        if op == "each_thing":
            return self._each_thing(groups, start + m.start("things"), role, depth, rule.name,
                                    connective, sub)
        if op == "for_time":
            step_at = start + m.start("a" if "a" in groups else "thing")
            return self._for_time(groups, step_at, start + m.start("n"), role, depth, rule.name,
                                  connective)
        if op == "after_time":  # "switch off the tv in 10 minutes": wait, then do it
            if not self.waits:
                return None
            wait = self._span(f"wait {groups['n']} {groups['unit']}", start + m.start("n"),
                              role, depth + 1)
            return _make("sequence", [wait, sub("a")], rule.name, connective)
        if op == "ensure":  # "make sure the fridge is closed": the check, else the step
            step = self.grammar.ensure_steps.get(groups["state"])
            if step is None:
                return None
            do = self._span(step.format(thing=groups["thing"]), start + m.start("thing"), role,
                            depth + 1)
            ensured = _make("ensure", [sub("cond", "check"), do], rule.name, connective)
            if "b" not in groups:
                return ensured
            return _make("sequence", [ensured, sub("b")], rule.name, connective)
        if op in ("if", "unless"):
            guarded = _make(op, [sub("cond", "check"), sub("a")], rule.name, connective)
            if "b" not in groups:
                return guarded
            # "if the tv is on turn it off, then go to the kitchen": the plan goes on
            return self._sequence([guarded, sub("b")], rule.name, connective)
        if op == "if_else":
            return _make(op, [sub("cond", "check"), sub("a"), sub("b")], rule.name, connective)
        if op == "until":
            return _make(op, [sub("a"), sub("cond", "check")], rule.name, connective)
        if op == "wait_until" and "thing" in groups:  # "wait for the fridge to close"
            state = groups.get("state") or self.grammar.changes.get(groups.get("change", ""))
            if not state:
                return None
            cond = self._span(f"{groups['thing']} is {state}", start + m.start("thing"),
                              "check", depth + 1)
            return _make(op, [cond], rule.name, connective)
        if op in ("wait_until", "wait_while"):
            return _make(op, [sub("cond", "check")], rule.name, connective)
        if op in ("repeat", "retry", "timeout"):
            return _make(op, [sub("a")], rule.name, connective, count=count)
        # a `cond` group is a check wherever it stands ("while the battery is not low")
        parts = [sub(p, "check" if p == "cond" else role) for p in rule.parts if p in groups]
        if op == "sequence":
            return self._sequence(parts, rule.name, connective)
        return _make(op, parts, rule.name, connective)

    def _each_thing(self, groups: dict[str, str], at: int, role: str, depth: int, rule: str,
                    words: str, sub: Callable[[str], Struct]) -> Struct:
        """The steps done to each thing in turn, thing by thing (one gripper: "pick up and
        bring me the keys and the remote" hands over the keys before it picks up the
        remote): "switch on and off the tv and the stove" is on and off the tv, then the
        stove; "take the keys and the remote to the couch" takes each there (the `tail`
        goes with the last step); "pick up the keys and the remote and take them to the
        couch" takes each there after picking it up (`them`: said of each); "switch the tv
        and the stove on and off" (`particles`: each with the verb). The plan goes on with
        `c`."""
        split = self.grammar.list_split
        steps = [step for step, _ in _pieces(groups.get("steps", ""), split)]
        if steps and "particles" in groups:  # "switch the tv and the stove on and off"
            particles = [p for p, _ in _pieces(groups["particles"], split)]
            steps = [f"{steps[0]} {particles[0]}", *particles[1:]]
        steps = self._verbs(steps)
        parts: list[Struct] = []
        for thing, offset in _pieces(groups["things"], split):
            said = [f"{step} {thing}" for step in steps]
            if said and "tail" in groups:
                said[-1] = f"{said[-1]} {groups['tail']}"
            if "them" in groups:
                said.append(re.sub(r"\bthem\b", thing, groups["them"]))
            # in the order said, before the next thing's words: index k of `at + offset + k`
            parts += [self._span(t, at + offset + k, role, depth + 1) for k, t in enumerate(said)]
        if "c" in groups:
            parts.append(sub("c"))
        return self._sequence(parts, rule, words)

    def _go_check_each(self, groups: dict[str, str], at: int, role: str, depth: int,
                       rule: str, words: str, sub: Callable[[str], Struct]) -> Struct:
        """"go check the stove and the tv": to each thing in turn, and check it there; a
        check that does not hold is what it found, not a failure that ends the plan
        (`go_on`): with the stove off the robot still goes on to check the tv.
        The plan goes on with `c`."""
        parts: list[Struct] = []
        for thing, offset in _pieces(groups["things"], self.grammar.list_split):
            go = self._span(f"go to {thing}", at + offset, role, depth + 1)
            check = self._span(f"{groups['steps']} {thing}", at + offset + 1, role, depth + 1)
            parts += [go, _make("go_on", [check], rule, words)]
        if "c" in groups:
            parts.append(sub("c"))
        return self._sequence(parts, rule, words)

    def _verbs(self, steps: list[str]) -> list[str]:
        """Each step's words; one that is only particles is said with the verb before it
        ("switch on and off": "switch off")."""
        particles = self.grammar.word_set("particles")
        out: list[str] = []
        for step in steps:
            words = step.split()
            if out and all(w in particles for w in words):
                words = [w for w in out[-1].split() if w not in particles] + words
            out.append(" ".join(words))
        return out

    def _for_time(self, groups: dict[str, str], first: int, at: int, role: str, depth: int,
                  rule: str, words: str) -> Struct | None:
        """"turn on the tv for 10 seconds": do it, wait, undo it (`undo_steps`); "leave the
        tv on for 10 minutes" the same (a `thing` and its `state`: the step of
        `ensure_steps`); "go to the couch for 5 minutes", with nothing to undo: do it and
        wait there that long, when the robot can wait at all. None (the step keeps its
        words) for a step the time belongs to ("wait for 10 seconds", "say hello for 10
        seconds": `timed_steps`). A search ("look for the keys for 10 seconds",
        `bounded_steps`) ends by itself: the time is its limit, timeout(step)."""
        step = groups.get("a")
        if step is None:
            state = self.grammar.ensure_steps.get(groups.get("state", ""))
            step = state.format(thing=groups["thing"]) if state else None
        if step is None:
            return None
        if "a" in groups and self._starts_with(step, "bounded_steps"):  # a search: at most
            count = self._count(groups["n"], groups.get("unit"))
            return _make("timeout", [self._span(step, first, role, depth + 1)], rule, words,
                         count=count)
        undo = self.grammar.undo_of(step)
        if undo is None and (not self.waits or self._starts_with(step, "timed_steps")):
            return None
        wait = self._span(f"wait {groups['n']} {groups['unit']}", at, role, depth + 1)
        after = [] if undo is None else [self._span(undo, at, role, depth + 1)]
        return _make("sequence", [self._span(step, first, role, depth + 1), wait, *after],
                     rule, words)

    def _starts_with(self, step: str, words_of: str) -> bool:
        """Whether `step` starts with one of the grammar's `words_of` list."""
        words = self.grammar.words.get(words_of, ())
        return bool(words) and re.match(
            rf"(?:{'|'.join(map(re.escape, words))})\b", step) is not None

    def _sequence(self, parts: list[Struct], rule: str, words: str) -> Struct:
        """The steps in order; a step after a guarded one that is about what it handled
        ("if you see the remote pick it up, then give it to me": words `back_references`)
        is guarded with it: the thing it says "it" of was only handled if the check held.
        The plan goes on, unguarded, from the first step that says none of them."""
        flat = _make("sequence", parts, rule, words)
        steps: list[Struct] = []
        for step in flat.children:
            guarded = steps[-1] if steps else None
            if guarded is not None and guarded.op == "if" and self._refers_back(step):
                cond, body = guarded.children
                body = _make("sequence", [body, step], guarded.rule, guarded.words)
                steps[-1] = Struct("if", (cond, body), rule=guarded.rule, words=guarded.words)
            else:
                steps.append(step)
        if len(steps) == len(flat.children):
            return flat
        return steps[0] if len(steps) == 1 else Struct("sequence", tuple(steps), rule=flat.rule,
                                                       words=flat.words)

    def _refers_back(self, step: Struct) -> bool:
        words = self.grammar.words.get("back_references", ())
        if step.clause is None or step.clause.role != "do" or not words:
            return False
        return re.search(rf"\b(?:{'|'.join(map(re.escape, words))})\b",
                         step.clause.text) is not None

    def _count(self, n: str, unit: str | None) -> int | None:
        """A count, or seconds when a time unit follows ("2 minutes" is 120)."""
        count = self.grammar.number(n)
        if count is None or unit is None:
            return count
        per = self.grammar.unit_seconds(unit)
        return None if per is None else count * per

    def _explicit(self, rule: Rule, groups: dict[str, str], start: int, depth: int,
                  text: str) -> Struct | None:
        node_type = self.grammar.explicit_types.get(groups.get("type", ""))
        if node_type is None:
            return None
        original = groups.get("rest", "")
        children = self._explicit_children(original, start, depth)
        words = text[: len(text) - len(original)].strip(" ,;:") if original else text
        return Struct("explicit", tuple(children), rule=rule.name, words=words,
                      node_type=node_type)

    def _explicit_children(self, rest: str, start: int, depth: int) -> list[Struct]:
        """The children of a described node; "..., and a sequence node with A and B"
        inside them is a nested node of its own."""
        g = self.grammar
        if g.explicit_tail is not None:
            rest = g.explicit_tail.sub("", rest)
        nested = list(g.explicit_nested.finditer(rest)) if g.explicit_nested else []
        nested = [m for m in nested if g.explicit_types.get(m.group("type"))]
        head = rest[: nested[0].start()] if nested else rest
        children = self._explicit_leaves(head, start, depth)
        for k, m in enumerate(nested):
            end = nested[k + 1].start() if k + 1 < len(nested) else len(rest)
            inner = self._explicit_children(rest[m.end():end], start + m.end(), depth + 1)
            if inner and depth < _MAX_DEPTH:
                children.append(Struct("explicit", tuple(inner), rule="explicit_nested",
                                       words=m.group(0).strip(" ,"),
                                       node_type=g.explicit_types[m.group("type")]))
        return children

    def _explicit_leaves(self, original: str, start: int, depth: int) -> list[Struct]:
        rest = original
        for filler in self.grammar.explicit_fillers:
            rest = filler.sub(" ", rest)
        children = []
        pos = 0
        for piece in (p.strip(" ,;:") for p in self.grammar.explicit_split.split(rest)):
            if piece:
                at = original.find(piece, pos)
                at = pos if at < 0 else at
                pos = at + len(piece)
                children.append(self._span(piece, start + at, "do", depth + 1))
        return children


def _no_empty(s: Struct) -> Struct:
    """A described node with no children left is just words (grounding says so)."""
    if s.op == "explicit" and not s.children:
        return Struct("clause", clause=Clause(s.words, 0, "do"), words=s.words)
    if not s.children:
        return s
    return Struct(s.op, tuple(_no_empty(c) for c in s.children), s.clause, s.count, s.rule,
                  s.words, s.node_type)


def _pieces(text: str, split: re.Pattern[str]) -> list[tuple[str, int]]:
    """The items of a list ("the keys, the book and the remote") and where each starts."""
    out: list[tuple[str, int]] = []
    pos = 0
    for m in (*split.finditer(text), None):
        end = len(text) if m is None else m.start()
        chunk = text[pos:end]
        if chunk.strip():
            out.append((chunk.strip(), pos + len(chunk) - len(chunk.lstrip())))
        pos = len(text) if m is None else m.end()
    return out


def _connective(text: str, m: re.Match[str]) -> str:
    """The words of a span that no group took: "and", "if , then", "unless"."""
    keep = [True] * len(text)
    for name, value in m.groupdict().items():
        if value is not None and name not in ("n", "unit", "type"):
            for i in range(m.start(name), m.end(name)):
                keep[i] = False
    words = " ".join("".join(ch if k else " " for ch, k in zip(text, keep, strict=True)).split())
    return words or text


def _make(op: str, parts: list[Struct], rule: str, words: str, count: int | None = None) -> Struct:
    """A struct over parts; nested sequences (fallbacks, parallels) are flattened, and
    their connectives joined: "go, get and bring" says ", and"."""
    if op in ("sequence", "fallback", "parallel"):
        flat: list[Struct] = []
        joined = [words]
        for p in parts:
            if p.op == op:
                flat.extend(p.children)
                joined.append(p.words)
            else:
                flat.append(p)
        parts = flat
        words = " / ".join(dict.fromkeys(w for w in joined if w))
    return Struct(op, tuple(parts), rule=rule, words=words, count=count)


def _number(s: Struct, order: dict[int, int]) -> Struct:
    """Give each clause its index in written order (the order references resolve in)."""
    if s.clause is not None:
        c = s.clause
        return Struct("clause", clause=Clause(c.text, c.start, c.role, order[id(c)]), words=s.words)
    return Struct(s.op, tuple(_number(ch, order) for ch in s.children), None, s.count, s.rule,
                  s.words, s.node_type)


def parse(text: str, grammar: Grammar | None = None) -> ParsedInstruction:
    """Parse one instruction with `grammar` (the shipped one by default)."""
    return Parser(grammar).parse(text)
