"""Learned rules: instructions abstracted into templates that give trees.

A teacher's correction (an instruction and the tree it should have given) is turned
into a rule that generalises, not a memorised sentence where that can be helped:

- `structure`: an explicit description ("create a selector node and add child nodes
  a_b and c_d") becomes its structure key (`C N N`, see `structure.py`) and a tree
  template over the slots (`$c0($n0, $n1)`); any sentence with the same key gives the
  template filled with its own names.
- `clauses`: an imperative ("grab the parts, position them, and then assemble them")
  becomes its clause key (`P & P & P`, see `clauses.py`) and a tree template over the
  clauses; each clause is grounded to the nearest node, and the taught clause texts
  become new synonyms of their nodes. A shape whose teachings all disagree (no tree
  taught more often than another) reads its clauses in the order said.
- `goal`: a task goal whose steps are not named ("perform the task: cook dinner")
  maps to its taught tree by nearest meaning (the paper's ambiguous rules); a goal
  taught again in other words is a vote, and the tree taught most often answers.
- `sentence`: what cannot be abstracted (a tree with nodes no clause names) is
  memorised, matched only by the same words -- only with `memorise=True`: on MDI-BT
  such rules almost never match again and would only inflate the memory.
- `split` and `steps`: the initial rules of a DiaGBT pack (a regex with one group per
  clause; a goal with its step list).

Learning adds at most one rule per correction (a `rule.LearnedRule`), plus synonyms and new
node names; a correction that an existing rule already covers only adds a vote. Nothing here runs
an instruction before it is scored: the caller calls `match` first, then `learn`.
"""

from __future__ import annotations

import logging
import re
from collections.abc import Mapping, Sequence
from dataclasses import dataclass, field, replace
from pathlib import Path
from typing import Any

import numpy as np

from diagbt_tui.bt.spec import Node, NodeType
from diagbt_tui.errors import FileFormatError
from diagbt_tui.language.encoder import Encoder
from diagbt_tui.learning.clause_model import ClauseModel, training_set
from diagbt_tui.learning.clauses import (
    clauses_of,
    gist_of,
    is_modifier,
    phrase_slots,
    plain_template,
    split_template,
)
from diagbt_tui.learning.dropped import DroppedClauses, without
from diagbt_tui.learning.rule import LearnedRule
from diagbt_tui.learning.structure import (
    WORD_RE,
    bind_controllers,
    declared_controller,
    description,
    named_controller,
    segments_template,
    structure,
)
from diagbt_tui.memory.skill import Skill

log = logging.getLogger(__name__)

_GOAL_RE = re.compile(
    r"^(?:(?:execution|execute|perform|performing)\s+(?:the\s+)?task(?:\s+of)?|"
    r"task\s+execution|execution\s+task)\s*:?\s*"
)
NEAR_SPELLING = 90  # rapidfuzz ratio above which a named node is a misspelling of a known one
IN_ORDER_SLACK = 0.1  # mean cosine an in-order clause->leaf reading may lose to the best one
FINE_VOTES = 1  # votes a fine structure rule needs to answer before its coarse one
GOAL_MATCH = 0.85  # cosine above which a taught goal is reused
GOAL_SAME = 0.75  # cosine above which a taught goal is a vote in the nearest one, not a new goal
#: weight of a leaf's log share of the taught trees' leaves when a clause is grounded by
#: meaning: between two near texts, the step teachers use more often wins
LEAF_PRIOR = 0.05
#: an untaught clause's leaf: the cosine of the leaf's nearest text, plus MODEL_WEIGHT times
#: the clause model's score, plus MODEL_PRIOR times the leaf's log share (sep, all 4,521:
#: 68.52 % exact with the nearest text alone; 69.01 % so; 69.17 % with the model alone,
#: which then reads "assemble the parts" as grab_parts once "grab the parts" is taught)
MODEL_WEIGHT = 0.3
MODEL_PRIOR = 0.1


def norm_text(text: str) -> str:
    """Lower case, one space, no quotes or final punctuation: the form rules see."""
    text = re.sub(r"[\"'`]", "", text.lower())
    text = re.sub(r"\s+", " ", text).strip()
    return text.rstrip(" .!?;,")


def goal_of(text: str) -> str | None:
    """The goal of a type-B instruction ("perform the task: X" -> "x"), else None."""
    m = _GOAL_RE.match(norm_text(text))
    return norm_text(text)[m.end():] if m else None


@dataclass
class Match:
    """What `RuleMemory.explain` found: the tree and the rule that gave it."""

    tree: Node
    rule: LearnedRule
    #: the clauses the tree's leaves were grounded from, with their leaves (clause rules)
    grounded: tuple[tuple[str, str], ...] = ()


@dataclass
class _Vocab:
    """The nodes the rules can name, with their texts embedded once."""

    kinds: dict[str, NodeType]
    initial: frozenset[str]  # the pack's own node names (single words count as names)
    texts: list[str]
    owners: list[str]
    vectors: np.ndarray


@dataclass
class RuleMemory:
    """The learned-rule memory: `match` before the parser, `learn` after scoring."""

    encoder: Encoder | None = None
    rules: list[LearnedRule] = field(default_factory=list)
    aliases: dict[str, str] = field(default_factory=dict)  # phrase or token -> node name
    taught: dict[str, str] = field(default_factory=dict)  # new node name -> action|condition
    #: a named token -> the leaf names teachers wrote for it, with counts (misspellings)
    spellings: dict[str, dict[str, int]] = field(default_factory=dict)
    #: a taught clause -> the leaves teachers gave it, with counts; its alias is the most
    #: voted one (noisy teachers give one clause several leaves)
    clause_votes: dict[str, dict[str, int]] = field(default_factory=dict)
    #: a leaf name -> how many taught or confirmed trees used it
    leaf_counts: dict[str, int] = field(default_factory=dict)
    hits: dict[str, int] = field(default_factory=dict)  # rule kind -> times it answered
    #: an untaught clause's leaf, by a model of all teachings (see clause_model.py)
    clause_model: ClauseModel = field(default_factory=ClauseModel, repr=False)
    #: taught clauses the taught tree had no step for, left out of like sentences
    dropped: DroppedClauses = field(default_factory=DroppedClauses, repr=False)
    memorise: bool = False  # keep `sentence` rules (they only ever match their own words)
    version: int = 0  # bumped by every learn(), so cached vocabularies are rebuilt
    _vocab: _Vocab | None = field(default=None, repr=False)
    _vocab_key: tuple[Any, ...] = field(default=(), repr=False)
    _goals: tuple[list[int], np.ndarray] | None = field(default=None, repr=False)

    # --- building -------------------------------------------------------------------
    @classmethod
    def from_pack_rules(cls, data: Mapping[str, Any], encoder: Encoder | None = None) -> RuleMemory:
        """Start from a pack's `rules.yaml` (unambiguous + ambiguous initial rules)."""
        memory = cls(encoder=encoder)
        memory.add_initial(data)
        return memory

    def add_initial(self, data: Mapping[str, Any]) -> None:
        for entry in data.get("unambiguous") or ():
            tree = split_template(str(entry.get("intent", "")), str(entry.get("demo", "")))
            self.rules.append(LearnedRule("split", str(entry.get("pattern", "")), tree, "initial"))
        for entry in data.get("ambiguous") or ():
            steps = tuple(str(s) for s in entry.get("steps") or ())
            goal = goal_of(str(entry.get("instruction", ""))) or norm_text(
                str(entry.get("instruction", ""))
            )
            self.rules.append(LearnedRule("steps", goal, None, "initial", steps=steps))
        self._goals = None

    def count(self) -> int:
        """Rules in memory (the paper's Fig. 7 measure); synonyms are not rules."""
        return len(self.rules)

    def count_by_kind(self) -> dict[str, int]:
        out: dict[str, int] = {}
        for rule in self.rules:
            out[rule.kind] = out.get(rule.kind, 0) + 1
        return out

    # --- persistence ----------------------------------------------------------------
    def to_dict(self) -> dict[str, Any]:
        return {
            "rules": [r.to_dict() for r in self.rules],
            "aliases": dict(self.aliases),
            "taught": dict(self.taught),
            "spellings": {k: dict(v) for k, v in self.spellings.items()},
            "clause_votes": {k: dict(v) for k, v in self.clause_votes.items()},
            "leaf_counts": dict(self.leaf_counts),
            "clauses_without_step": self.dropped.to_dict(),
        }

    def save(self, path: Path) -> None:
        import yaml

        from diagbt_tui.atomic import atomic_write_text

        atomic_write_text(Path(path), yaml.safe_dump(self.to_dict(), sort_keys=False))

    @classmethod
    def load(cls, path: Path, encoder: Encoder | None = None) -> RuleMemory:
        import yaml

        try:
            data = yaml.safe_load(Path(path).read_text(encoding="utf-8")) or {}
            return cls(
                encoder=encoder,
                rules=[LearnedRule.from_dict(r) for r in data.get("rules") or ()],
                aliases={str(k): str(v) for k, v in (data.get("aliases") or {}).items()},
                taught={str(k): str(v) for k, v in (data.get("taught") or {}).items()},
                spellings={str(k): {str(n): int(c) for n, c in v.items()}
                           for k, v in (data.get("spellings") or {}).items()},
                clause_votes={str(k): {str(n): int(c) for n, c in v.items()}
                              for k, v in (data.get("clause_votes") or {}).items()},
                leaf_counts={str(k): int(v) for k, v in (data.get("leaf_counts") or {}).items()},
                dropped=DroppedClauses.from_dict(data.get("clauses_without_step")),
            )
        except (OSError, yaml.YAMLError, KeyError, TypeError, ValueError) as err:
            raise FileFormatError(path, f"not a rule memory: {err}") from None

    def texts_for(self, text: str) -> list[str]:
        """Every text `match` or `learn` may embed for `text`: a caller can encode them
        for many instructions in one batch first (the encoder caches them)."""
        t = norm_text(text)
        goal = goal_of(t)
        out = [goal] if goal else []
        out += clauses_of(goal or t)[0]
        out += clauses_of(declared_controller(goal or t)[1])[0]
        out += [w.replace("_", " ") for w in WORD_RE.findall(t) if "_" in w]
        return out

    # --- the skills as the rest of diagbt sees them ------------------------------------
    def extend_skills(self, skills: Sequence[Skill]) -> list[Skill]:
        """`skills` with the learned synonyms added, plus the node names a teacher taught."""
        by_name: dict[str, list[str]] = {}
        for phrase, name in self.aliases.items():
            if " " in phrase:
                by_name.setdefault(name, []).append(phrase)
        out = []
        for skill in skills:
            extra = [p for p in by_name.get(skill.name, []) if p not in skill.synonyms]
            out.append(replace(skill, synonyms=(*skill.synonyms, *extra)) if extra else skill)
        known = {s.name for s in skills}
        for name, kind in self.taught.items():
            if name not in known:
                out.append(Skill(
                    name=name, kind=kind, description=name.replace("_", " "),
                    synonyms=tuple(by_name.get(name, [])), provenance={"source": "taught"},
                ))
        return out

    # --- matching -------------------------------------------------------------------
    def match(self, text: str, skills: Sequence[Skill]) -> Node | None:
        """The tree a rule gives for `text`, or None (then the parser is asked)."""
        found = self.explain(text, skills)
        return found.tree if found else None

    def explain(self, text: str, skills: Sequence[Skill]) -> Match | None:
        vocab = self._vocabulary(skills)
        t = norm_text(text)
        explicit = bool(description(t, vocab.initial)[1])
        declared, body = (None, t) if explicit else declared_controller(t)
        root = None if explicit else declared or named_controller(t)
        finders = ((self._by_sentence, self._by_structure) if explicit else
                   (self._by_sentence, self._by_goal, self._by_clauses, self._by_split))
        for finder in finders:
            found = finder(t if finder in (self._by_sentence, self._by_clauses) else body, vocab)
            if found is not None:
                self.hits[found.rule.kind] = self.hits.get(found.rule.kind, 0) + 1
                if root:
                    found = replace(found, tree=_with_root(found.tree, root))
                return found
        return None

    def spelled_names(self, text: str, skills: Sequence[Skill]) -> list[str]:
        """The node names an explicit description spells, read as the rules read them
        (respelled where teachers or the pack say so); [] for any other sentence."""
        vocab = self._vocabulary(skills)
        return [self._ground_name(n, vocab) for n in description(norm_text(text), vocab.initial)[1]]

    def is_imperative(self, text: str, skills: Sequence[Skill]) -> bool:
        """`text` names its steps (neither an explicit description nor a task goal)."""
        t = norm_text(text)
        return goal_of(t) is None and not description(t, self._vocabulary(skills).initial)[1]

    def fallback(self, text: str, skills: Sequence[Skill]) -> Node | None:
        """Last resort: every clause grounded to its nearest node, in a sequence (in a
        parallel when the sentence says they happen at the same time)."""
        vocab = self._vocabulary(skills)
        key, names, controllers = description(norm_text(text), vocab.initial)
        if names:  # an explicit description: each controller over the nodes named after it
            grounded = [self._ground_name(n, vocab) for n in names]
            return self._fill(segments_template(key), grounded, controllers, [], vocab)
        declared, body = declared_controller(goal_of(text) or norm_text(text))
        clauses, key = clauses_of(body)
        clauses, key = self._kept(clauses, key)
        if not clauses:
            return None
        template = plain_template(len(clauses), key, declared or named_controller(body))
        return self._fill(template, [], [], self._ground_phrases(clauses, vocab), vocab)

    def _by_sentence(self, t: str, vocab: _Vocab) -> Match | None:
        for rule in self.rules:
            if rule.kind == "sentence" and rule.key == t:
                tree = self._fill(rule.tree, [], [], [], vocab)
                if tree is not None:
                    return Match(tree, rule)
        return None

    def _by_structure(self, t: str, vocab: _Vocab) -> Match | None:
        key, names, controllers = structure(t, vocab.initial)
        if not names:
            return None
        coarse = best = self._best(self.rules, "structure", key)
        for finer in (structure(t, vocab.initial, fine=True)[0],
                      structure(t, vocab.initial, mid=True)[0]):
            rule = self._best(self.rules, "structure", finer)
            # a finer shape whose teachings disagree does not outvote the coarse one
            if rule is not None and (coarse is None or _decided(rule)):
                best = rule
                break
        if best is None:
            return None
        grounded = [self._ground_name(n, vocab) for n in names]
        for template in best.trees():
            tree = self._fill(template, grounded, controllers, [], vocab)
            if tree is not None:
                return Match(tree, best)
        return None

    def _by_goal(self, t: str, vocab: _Vocab) -> Match | None:
        goal = goal_of(t)
        if goal is None or self.encoder is None:
            return None
        index, vectors = self._goal_index()
        if not index:
            return None
        sims = vectors @ self.encoder.encode([goal])[0]
        order = np.argsort(-sims)
        for i in order:
            rule = self.rules[index[int(i)]]
            if rule.kind == "goal" and sims[i] >= GOAL_MATCH:
                tree = self._fill(rule.tree, [], [], [], vocab)
                if tree is not None:
                    return Match(tree, rule)
            if rule.kind == "steps" and sims[i] >= GOAL_MATCH and rule.steps:
                leaves = [self._leaf(n, vocab)
                          for n in self._ground_phrases([norm_text(s) for s in rule.steps], vocab)]
                return Match(Node(NodeType.SEQUENCE, children=tuple(leaves)), rule)
        return None

    def _by_clauses(self, t: str, vocab: _Vocab) -> Match | None:
        declared, body = declared_controller(goal_of(t) or t)  # a goal: its words, as fallback
        clauses, key = clauses_of(body)
        decl = " ~decl" if declared else ""
        found = self._clause_reading(clauses, key + decl, vocab)
        kept, kept_key = self._kept(clauses, key)
        if found is not None and set(kept) >= {c for c, _ in found.grounded}:
            return found  # its template already leaves them out
        if len(kept) < len(clauses):  # read as the sentence without them, if that is known
            return self._clause_reading(kept, kept_key + decl, vocab) or found
        return found

    def _kept(self, clauses: list[str], key: str) -> tuple[list[str], str]:
        """The clauses (and key) without those like taught clauses that had no step."""
        if self.encoder is None or len(clauses) < 2:
            return clauses, key
        return without(clauses, key, self.dropped.predict(clauses, self._encode))

    def _clause_reading(self, clauses: list[str], key: str, vocab: _Vocab) -> Match | None:
        best = self._best(self.rules, "clauses", key)
        if best is None:
            return None
        grounded = self._ground_phrases(clauses, vocab)
        if not _decided(best):  # its teachings all disagree: the clauses as they are said
            plain = LearnedRule("clauses", key, plain_template(len(clauses), key), "plain")
            tree = self._fill(plain.tree, [], [], grounded, vocab)
            if tree is not None:
                return Match(tree, plain, tuple(zip(clauses, grounded, strict=True)))
        for template in best.trees():
            tree = self._fill(template, [], [], grounded, vocab)
            if tree is not None:
                used = sorted(phrase_slots(template))
                return Match(tree, best, tuple((clauses[i], grounded[i]) for i in used))
        return None

    def _by_split(self, t: str, vocab: _Vocab) -> Match | None:
        for rule in self.rules:
            if rule.kind != "split" or rule.tree is None:
                continue
            m = _search(rule.key, t)
            if m is None:
                continue
            groups = [norm_text(g) for g in m.groups() if g and not is_modifier(g)]
            tree = self._fill(rule.tree, [], [], self._ground_phrases(groups, vocab), vocab)
            if tree is not None:
                return Match(tree, rule)
        return None

    @staticmethod
    def _best(rules: Sequence[LearnedRule], kind: str, key: str) -> LearnedRule | None:
        best: LearnedRule | None = None
        for rule in rules:
            if rule.kind == kind and rule.key == key and (best is None or rule.votes > best.votes):
                best = rule
        return best

    # --- learning -------------------------------------------------------------------
    def confirm(self, found: Match) -> None:
        """The answer a rule gave stood (nobody corrected it): one more vote for the tree
        template it used, so corrections from noisy data cannot outvote what works."""
        rule = found.rule
        if rule.kind in ("structure", "clauses") and rule.source == "learned":
            rule.votes += 1
        elif rule.source == "plain":  # the plain reading of a contested shape stood
            self._add_vote(rule.kind, rule.key, rule.tree)
        for clause, leaf in found.grounded:  # and for each clause's leaf
            self._vote_clause(clause, leaf)
        self._count_leaves(found.tree)

    def learn(self, text: str, tree: Node | None, skills: Sequence[Skill] = ()) -> str:
        """Learn from a taught (text, tree) pair; returns what was learned, for a log.
        The clause model is brought up to date here, after the lesson, not in an answer."""
        learned = self._learn(text, tree, skills)
        self._refresh_model(self._vocabulary(self.extend_skills(skills)))
        return learned

    def _learn(self, text: str, tree: Node | None, skills: Sequence[Skill]) -> str:
        if tree is None:
            return "nothing (no tree)"
        self.version += 1
        self._count_leaves(tree)
        for leaf in tree.leaves():
            if leaf.name not in {s.name for s in skills} and leaf.name not in self.taught:
                self.taught[leaf.name] = leaf.type.value
        vocab = self._vocabulary(skills)
        t = norm_text(text)
        goal = goal_of(t)
        self.version += 1
        if goal is not None:
            return self._learn_goal(goal, tree)
        key, names, controllers = description(t, vocab.initial)
        if names:
            template = self._structure_template(tree, names, controllers, vocab, key)
            if template is not None:
                fine = structure(t, vocab.initial, fine=True)[0]
                self._refine(key, fine, template)
                self._refine_mid(key, structure(t, vocab.initial, mid=True)[0], template)
                learned = self._add_vote("structure", key, template)
                coarse = self._best(self.rules, "structure", key)
                if coarse is not None and fine != key and fine not in coarse.shapes:
                    coarse.shapes = (*coarse.shapes, fine)
                return learned
        declared, body = declared_controller(t)
        clauses, ckey = clauses_of(body)
        ckey += " ~decl" if declared else ""
        template = self._clause_template(tree, clauses, vocab)
        if template is not None:
            return self._add_vote("clauses", ckey, template)
        if self.memorise:
            self.rules.append(LearnedRule("sentence", t, _literal(tree)))
            return "sentence"
        return "no rule (nothing in the sentence names its nodes)"

    def _refine(self, key: str, fine: str, template: Any) -> None:
        """A finer shape (the coarse key with its relation words) becomes a rule of its
        own only once its coarse rule gives another tree; after that it keeps voting."""
        coarse = self._best(self.rules, "structure", key)
        if fine == key or coarse is None:
            return
        known = self._best(self.rules, "structure", fine) is not None
        wider = bool(set(coarse.shapes) - {fine})  # the coarse rule covers other shapes too
        if known or (wider and coarse.tree != template):
            self._add_vote("structure", fine, template)

    def _refine_mid(self, key: str, mid: str, template: Any) -> None:
        """The coarse key with the words before each later controller ("C N and a C N" /
        "C N and add a C N": siblings or nested) becomes a rule once its coarse rule
        gives another tree; after that it keeps voting."""
        coarse = self._best(self.rules, "structure", key)
        if mid == key or coarse is None:
            return
        if self._best(self.rules, "structure", mid) is not None or coarse.tree != template:
            self._add_vote("structure", mid, template)

    def _add_vote(self, kind: str, key: str, template: Any) -> str:
        """One rule per sentence shape: a new tree for a known shape is a vote in it."""
        for rule in self.rules:
            if rule.kind == kind and rule.key == key:
                rule.vote(template)
                return f"{kind} vote"
        self.rules.append(LearnedRule(kind, key, template))
        return kind

    def _learn_goal(self, goal: str, tree: Node) -> str:
        if self.encoder is not None:
            index, vectors = self._goal_index()
            if index:
                sims = vectors @ self.encoder.encode([goal])[0]
                i = int(np.argmax(sims))
                rule = self.rules[index[i]]
                if rule.kind == "goal" and sims[i] >= GOAL_SAME:
                    rule.vote(_literal(tree))
                    return "goal vote"
        self.rules.append(LearnedRule("goal", goal, _literal(tree)))
        self._goals = None
        return "goal"

    def _structure_template(
        self, tree: Node, names: list[str], controllers: list[str], vocab: _Vocab,
        key: str = "",
    ) -> Any:
        grounded = [self._ground_name(n, vocab) for n in names]
        leaves = list(tree.leaves())
        slot_of: dict[int, int] = {}
        used: set[int] = set()
        for li, leaf in enumerate(leaves):
            for j, (raw, g) in enumerate(zip(names, grounded, strict=True)):
                if j not in used and leaf.name in (raw, g):
                    slot_of[li] = j
                    used.add(j)
                    break
        free_leaves = [li for li in range(len(leaves)) if li not in slot_of]
        free_slots = [j for j in range(len(names)) if j not in used]
        if free_leaves and len(free_leaves) == len(free_slots):
            for li, j in zip(free_leaves, free_slots, strict=True):
                slot_of[li] = j
                self.aliases[names[j]] = leaves[li].name  # e.g. position_parts -> positioning_parts
        for li, j in slot_of.items():
            votes = self.spellings.setdefault(names[j], {})
            votes[leaves[li].name] = votes.get(leaves[li].name, 0) + 1
        if len(slot_of) != len(leaves):
            return None  # a node no name in the sentence stands for: memorise instead
        bound = iter(bind_controllers(tree, slot_of, controllers, key))
        counter = iter(range(len(leaves)))

        def build(node: Node) -> Any:
            if node.is_leaf:
                li = next(counter)
                return f"$n{slot_of[li]}" if li in slot_of else _literal(node)
            j = next(bound)
            kind = node.type.value if j is None else f"$c{j}"
            return {"type": kind, "children": [build(c) for c in node.children]}

        return build(tree)

    def _clause_template(self, tree: Node, clauses: list[str], vocab: _Vocab) -> Any:
        leaves = list(tree.leaves())
        if not clauses or not leaves or self.encoder is None or len(leaves) > len(clauses):
            return None
        from scipy.optimize import linear_sum_assignment

        sims = self._encode(clauses) @ self._leaf_matrix([lf.name for lf in leaves], vocab).T
        rows, cols = linear_sum_assignment(-sims)
        clause_of = {int(c): int(r) for r, c in zip(rows, cols, strict=True)}
        n = len(leaves)
        if n == len(clauses) and np.trace(sims) >= sims[rows, cols].sum() - IN_ORDER_SLACK * n:
            clause_of = {i: i for i in range(n)}  # steps are written in the order they run
        if len(clause_of) != len(leaves):
            return None
        self.dropped.observe(clauses, set(clause_of.values()))
        # one step taught for several clauses ("interrupt the operation when encountering
        # obstacles"): the template keeps the clause nearest the step; the clause is no
        # synonym of it (the rest of the sentence said more than the step)
        if n > 1 or len(clauses) == 1:
            for li, leaf in enumerate(leaves):
                self._vote_clause(clauses[clause_of[li]], leaf.name)
        counter = iter(range(len(leaves)))

        def build(node: Node) -> Any:
            if node.is_leaf:
                return f"$p{clause_of[next(counter)]}"
            return {"type": node.type.value, "children": [build(c) for c in node.children]}

        return build(tree)

    def _gist_votes(self) -> dict[str, dict[str, int]]:
        """The clause votes summed over clauses with the same gist (see `gist_of`)."""
        out: dict[str, dict[str, int]] = {}
        for clause, votes in self.clause_votes.items():
            merged = out.setdefault(gist_of(clause), {})
            for leaf, n in votes.items():
                merged[leaf] = merged.get(leaf, 0) + n
        return out

    def _count_leaves(self, tree: Node) -> None:
        for leaf in tree.leaves():
            self.leaf_counts[leaf.name] = self.leaf_counts.get(leaf.name, 0) + 1

    def _leaf_prior(self, vocab: _Vocab) -> np.ndarray:
        """Per vocabulary text: the prior of its leaf (add-one, so a leaf nobody taught
        yet still has a share)."""
        return self._prior_of(vocab.owners, vocab)

    def _vote_clause(self, clause: str, leaf: str) -> None:
        """One more teaching of `leaf` for `clause`; the clause's synonym is the leaf
        taught most often for it (the latest one on a tie)."""
        votes = self.clause_votes.setdefault(clause, {})
        votes[leaf] = votes.get(leaf, 0) + 1
        current = self.aliases.get(clause)
        if current is None or votes[leaf] >= votes.get(current, 0):
            self.aliases[clause] = leaf

    # --- grounding ------------------------------------------------------------------
    def _named_leaf(self, phrase: str, vocab: _Vocab) -> str | None:
        """The node a clause names by its name ("execute the execution_steps"), if one."""
        named = [w for w in WORD_RE.findall(phrase) if "_" in w]
        return self._ground_name(named[0], vocab) if len(named) == 1 else None

    def _ground_name(self, token: str, vocab: _Vocab) -> str:
        votes = None if token in vocab.initial else self.spellings.get(token)
        if votes:  # what teachers wrote for this name before (a pack's own name stays)
            written = max(votes.items(), key=lambda nv: (nv[1], nv[0] == token))[0]
            if written in vocab.kinds:
                return written
        if token in vocab.kinds:
            return token
        if token in self.aliases and self.aliases[token] in vocab.kinds:
            return self.aliases[token]
        from rapidfuzz import process
        from rapidfuzz.fuzz import ratio

        # only towards the pack's own names: a near name a teacher taught ("grab_ingredients"
        # for "grab_ingredient") is, in MDI-BT, always another node the truth keeps verbatim
        own = [name for name in vocab.kinds if name in vocab.initial]
        best = process.extractOne(token, own, scorer=ratio, score_cutoff=NEAR_SPELLING)
        if best is not None:
            return str(best[0])
        return token  # a node the instruction names and the robot does not have (yet)

    def _ground_phrases(self, phrases: list[str], vocab: _Vocab) -> list[str]:
        out: list[str | None] = [self.aliases.get(p) for p in phrases]
        if self.clause_votes:
            gist = self._gist_votes()
            for i, p in enumerate(phrases):
                # a taught clause or an untaught one: the majority over its gist decides
                votes = gist.get(gist_of(p)) if p in self.clause_votes or out[i] is None else None
                if votes:
                    out[i] = max(votes.items(), key=lambda nv: nv[1])[0]
        out = [n if n in vocab.kinds else None for n in out]
        for i, p in enumerate(phrases):
            out[i] = self._named_leaf(p, vocab) or out[i]
        todo = [i for i, n in enumerate(out) if n is None]
        if todo and self.encoder is not None and vocab.texts:
            for i, leaf in zip(todo, self._classify([phrases[i] for i in todo], vocab),
                               strict=True):
                out[i] = leaf if leaf in vocab.kinds else None
            todo = [i for i, n in enumerate(out) if n is None]
        if todo:
            if self.encoder is None or not vocab.texts:
                names = list(vocab.kinds)
                for i in todo:
                    out[i] = names[0] if names else None
            else:
                sims = self._encode([phrases[i] for i in todo]) @ vocab.vectors.T
                sims = sims + self._leaf_prior(vocab)
                for row, i in enumerate(todo):
                    out[i] = vocab.owners[int(np.argmax(sims[row]))]
        return [n or "" for n in out]

    def _classify(self, phrases: list[str], vocab: _Vocab) -> list[str | None]:
        """The leaf for each untaught phrase by the nearest text, the clause model and the
        leaf prior together (None each while the model has too little to go on)."""
        self._refresh_model(vocab)
        found = self.clause_model.scores(self._encode(phrases))
        if found is None:
            return [None] * len(phrases)
        classes, scores = found
        scores = scores.reshape(len(phrases), -1)
        if scores.shape[1] == 1:  # two leaves: one column, positive for the second
            scores = np.hstack([-scores, scores])
        scores = MODEL_WEIGHT * scores + self._nearest_text(phrases, classes, vocab)
        prior = self._prior_of(classes, vocab, MODEL_PRIOR)
        return [classes[int(np.argmax(row + prior))] for row in scores]

    def _refresh_model(self, vocab: _Vocab) -> None:
        if self.encoder is None or not vocab.texts:
            return
        leaves = frozenset(vocab.kinds)
        teachings = sum(sum(v.values()) for v in self.clause_votes.values())
        self.clause_model.refresh(teachings, leaves, lambda: training_set(
            vocab.vectors, vocab.owners, self.clause_votes, self._encode, leaves))

    def _nearest_text(self, phrases: list[str], names: list[str], vocab: _Vocab) -> np.ndarray:
        """Per phrase and leaf, the cosine of the leaf's text nearest the phrase."""
        sims = self._encode(phrases) @ vocab.vectors.T
        owners = np.array(vocab.owners)
        return np.stack([sims[:, owners == n].max(axis=1) if (owners == n).any()
                         else np.full(len(phrases), -1.0) for n in names], axis=1)

    def _prior_of(self, names: Sequence[str], vocab: _Vocab,
                  weight: float = LEAF_PRIOR) -> np.ndarray:
        """`weight` times the log share of each leaf among the taught trees' leaves."""
        total = sum(self.leaf_counts.get(n, 0) for n in vocab.kinds) + len(vocab.kinds)
        shares = np.array([(self.leaf_counts.get(n, 0) + 1) / total for n in names])
        prior: np.ndarray = (weight * np.log(shares)).astype(np.float32)
        return prior

    def _leaf_matrix(self, names: list[str], vocab: _Vocab) -> np.ndarray:
        """One row per node name: the best-matching of its texts is what counts, so we
        use the mean of its text vectors (cheap, and robust to one odd synonym)."""
        rows = []
        for name in names:
            idx = [i for i, o in enumerate(vocab.owners) if o == name]
            if idx:
                v = vocab.vectors[idx].mean(axis=0)
            else:
                v = self._encode([name.replace("_", " ")])[0]
            rows.append(v / (np.linalg.norm(v) or 1.0))
        return np.asarray(rows, dtype=np.float32)

    def _leaf(self, name: str, vocab: _Vocab) -> Node:
        return Node(vocab.kinds.get(name, NodeType.ACTION), name=name)

    def _fill(
        self, template: Any, names: list[str], controllers: list[str], phrases: list[str],
        vocab: _Vocab,
    ) -> Node | None:
        try:
            return self._build(template, names, controllers, phrases, vocab)
        except (IndexError, KeyError, ValueError, TypeError):
            return None

    def _build(
        self, t: Any, names: list[str], controllers: list[str], phrases: list[str],
        vocab: _Vocab,
    ) -> Node:
        if isinstance(t, str):
            pool = names if t.startswith("$n") else phrases
            name = pool[int(t[2:])]
            if not name:
                raise ValueError("empty slot")
            return self._leaf(name, vocab)
        if "leaf" in t:
            return Node(NodeType(t.get("kind", "action")), name=str(t["leaf"]))
        kind = str(t["type"])
        if kind.startswith("$c"):
            kind = controllers[int(kind[2:])]
        kids: list[Node] = []
        for child in t["children"]:
            node = self._build(child, names, controllers, phrases, vocab)
            named = isinstance(child, str) and child.startswith("$n")  # "two x_y nodes"
            if named or not (kids and node.is_leaf and kids[-1] == node):  # two clauses, one step
                kids.append(node)
        return Node(NodeType(kind), children=tuple(kids))

    def _vocabulary(self, skills: Sequence[Skill]) -> _Vocab:
        key = (tuple(s.name for s in skills), self.version, len(self.aliases))
        if self._vocab is not None and key == self._vocab_key:
            return self._vocab
        kinds = {s.name: s.node_type for s in skills if s.kind in ("action", "condition")}
        for name, kind in self.taught.items():
            kinds.setdefault(name, NodeType(kind))
        texts: list[str] = []
        owners: list[str] = []
        for skill in skills:
            if skill.name in kinds:
                for text in (skill.name.replace("_", " "), skill.description, *skill.synonyms):
                    if text:
                        texts.append(norm_text(text))
                        owners.append(skill.name)
        for name in self.taught:
            texts.append(name.replace("_", " "))
            owners.append(name)
        for phrase, name in self.aliases.items():
            if name in kinds:
                texts.append(phrase.replace("_", " "))
                owners.append(name)
        vectors = (self._encode(texts) if self.encoder is not None and texts
                   else np.zeros((len(texts), 1), dtype=np.float32))
        initial = frozenset(s.name for s in skills if s.name not in self.taught)
        self._vocab = _Vocab(kinds, initial, texts, owners, vectors)
        self._vocab_key = key
        return self._vocab

    def _goal_index(self) -> tuple[list[int], np.ndarray]:
        index = [i for i, r in enumerate(self.rules) if r.kind in ("goal", "steps")]
        if self._goals is None or self._goals[0] != index:
            vectors = (self._encode([self.rules[i].key for i in index]) if index
                       else np.zeros((0, 1), dtype=np.float32))
            self._goals = (index, vectors)
        return self._goals

    def _encode(self, texts: Sequence[str]) -> np.ndarray:
        assert self.encoder is not None
        return np.asarray(self.encoder.encode(list(texts)), dtype=np.float32)


# --- helpers ---------------------------------------------------------------------------


def _decided(rule: LearnedRule) -> bool:
    """The rule's most voted tree has more votes than any other taught for its key
    (and at least FINE_VOTES): a tie between teachings is no evidence."""
    runner_up = max((v for _, v in rule.others), default=0)
    return rule.votes >= FINE_VOTES and rule.votes > runner_up


def _with_root(tree: Node, kind: str) -> Node:
    """`tree` under the controller the sentence declared (its root replaced)."""
    if tree.is_composite:
        return Node(NodeType(kind), children=tree.children)
    return tree


def _search(pattern: str, text: str) -> re.Match[str] | None:
    try:
        return re.search(pattern, text)
    except re.error:
        return None


def _literal(node: Node) -> Any:
    if node.is_leaf:
        return {"leaf": node.name, "kind": node.type.value}
    return {"type": node.type.value, "children": [_literal(c) for c in node.children]}
