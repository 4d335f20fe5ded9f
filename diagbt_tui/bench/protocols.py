"""The three MDI-BT protocols: zero, sep and inc (prequential: score first, then learn).

A scenario is a skill pack (`skills/mdi-bt/<scenario>/`), read with the same
`SkillStore` as the apartment's skills. Each instruction goes to the learned-rule
memory first, then to the shared `Understander` (the apartment's parser, grounding
and combiner) when it is available, then to the rule memory's clause-by-clause
fallback (an imperative that names its steps goes to the fallback before the parser;
the fallback also answers an explicit description whose parse leaves out a node name
the description spells). After scoring, in `sep` and `inc`, a wrong or missing tree is
handed with the correct one to the learner, as a teacher would in the dialogue; a
right one counts as a vote for the rule that gave it, or, when the parser or the
fallback gave it, is learned as a rule itself (`RuleMemory.learn` on our tree):
nobody corrected it.
"""

from __future__ import annotations

import logging
import time
from collections.abc import Callable, Iterable, Sequence
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import yaml

from diagbt_tui import paths
from diagbt_tui.bench import metrics
from diagbt_tui.bench.context import DialogueContext
from diagbt_tui.bench.mdibt_data import SCENARIOS, Pair, Scenario, load_scenario
from diagbt_tui.bt.spec import Node
from diagbt_tui.errors import DiagbtError
from diagbt_tui.learning.rules import Match, RuleMemory
from diagbt_tui.memory.skill import Skill

log = logging.getLogger(__name__)
MODES = ("zero", "sep", "inc")


def pack_dir(scenario: str) -> Path:
    return paths.shipped_skills_dir() / "mdi-bt" / scenario


def pack_skills(scenario: str) -> list[Skill]:
    """The scenario's skills, through the same store the apartment uses."""
    from diagbt_tui.memory.store import SkillStore

    folder = pack_dir(scenario)
    if not folder.is_dir():
        raise DiagbtError(f"no skill pack {folder} (run: diagbt skills import-diagbt ...)")
    store = SkillStore(shipped=[folder], user_dir=folder / "_no_learned_skills")
    return [s for s in store.all() if s.kind in ("action", "condition")]


def pack_rules(scenario: str) -> dict[str, Any]:
    path = pack_dir(scenario) / "rules.yaml"
    try:
        return yaml.safe_load(path.read_text(encoding="utf-8")) or {}
    except (OSError, yaml.YAMLError) as err:
        raise DiagbtError(f"{path}: cannot read the pack's rules: {err}") from None


_UNDERSTANDER: list[Any] = []


def _understander_class() -> Any:
    """The shared parser's class, or None if this checkout has none (looked up once)."""
    if not _UNDERSTANDER:
        found: Any = None
        try:
            from diagbt_tui.language.understand import Understander

            found = Understander
        except ImportError as err:  # no shared parser: rules and fallback only
            log.warning("Understander not available (%s)", err)
        _UNDERSTANDER.append(found)
    return _UNDERSTANDER[0]


@dataclass
class Pipeline:
    """Rules, then the shared parser, then the fallback: one instruction -> one tree."""

    base_skills: list[Skill]
    memory: RuleMemory
    encoder: Any
    use_understander: bool = True
    _understander: Any = None
    _understander_version: int = -1
    _skills: list[Skill] = field(default_factory=list)
    _skills_version: int = -1
    context: DialogueContext = field(default_factory=DialogueContext)
    use_context: bool = True

    def skills(self) -> list[Skill]:
        if self._skills_version != self.memory.version:
            self._skills = self.memory.extend_skills(self.base_skills)
            self._skills_version = self.memory.version
        return self._skills

    def capabilities(self) -> set[str]:
        return {s.name for s in self.skills()}

    last_match: Match | None = None

    def answer(self, text: str) -> tuple[Node | None, str]:
        tree, source = self._answer(text)
        if self.use_context:
            tree = self.context.apply(text, tree)
        return tree, source

    def _answer(self, text: str) -> tuple[Node | None, str]:
        skills = self.skills()
        found = self.last_match = self.memory.explain(text, skills)
        if found is not None:
            return found.tree, found.rule.kind
        if self.memory.is_imperative(text, skills):
            # no rule for its shape: its clauses in the order said, as teachers mostly
            # write them (sep: 7 more right answers than the parser's reading, 5 of them
            # at level 2)
            tree = self.memory.fallback(text, skills)
            if tree is not None:
                return tree, "fallback"
        tree = self._understand(text, skills)
        if tree is not None and self._keeps_names(text, tree, skills):
            return tree, "understander"
        # a parse that leaves out a node the description spells: the fallback keeps them all
        # (sep: the parser was right for 1 of 14 such level-1 instructions)
        spelled = self.memory.fallback(text, skills)
        if spelled is not None:
            return spelled, "fallback"
        return (tree, "understander") if tree is not None else (None, "none")

    def _keeps_names(self, text: str, tree: Node, skills: list[Skill]) -> bool:
        leaves = {leaf.name for leaf in tree.leaves()}
        return all(name in leaves for name in self.memory.spelled_names(text, skills))

    def _understand(self, text: str, skills: list[Skill]) -> Node | None:
        if not self.use_understander:
            return None
        cls = _understander_class()
        if cls is None:
            return None
        if self._understander is None or self._understander_version != self.memory.version:
            self._understander = cls(skills, [], self.encoder)
            self._understander_version = self.memory.version
        try:
            result = self._understander.understand(text, None)
        except DiagbtError:
            return None
        tree = getattr(result, "tree", None)
        return tree if isinstance(tree, Node) else None


@dataclass
class ScenarioRun:
    """One scenario's outcomes with the rule counts before and after."""

    scenario: Scenario
    outcomes: list[metrics.Outcome]
    rules_start: int
    rules_end: int
    rules_by_kind: dict[str, int]
    hits: dict[str, int]


Progress = Callable[[int], None]


def run_scenario(
    scenario: Scenario, pipeline: Pipeline, learn: bool, limit: int | None = None,
    progress: Progress | None = None,
) -> ScenarioRun:
    """Prequential run over one scenario: answer, score, then (if `learn`) teach."""
    rules_start = pipeline.memory.count()
    hits_before = dict(pipeline.memory.hits)
    outcomes = []
    pairs: Sequence[Pair] = scenario.pairs[:limit] if limit else scenario.pairs
    _prewarm(pairs, pipeline)
    for pair in pairs:
        caps = pipeline.capabilities()
        start = time.perf_counter()
        ours, source = pipeline.answer(pair.text)
        latency = (time.perf_counter() - start) * 1000.0
        is_exact = metrics.exact(ours, pair.tree)
        if learn and not is_exact and pair.tree is not None:
            pipeline.memory.learn(pair.text, pair.tree, pipeline.skills())
        elif learn and is_exact and pipeline.last_match is not None:
            pipeline.memory.confirm(pipeline.last_match)  # the answer stood: one more vote
        elif learn and is_exact and ours is not None:
            # the parser's or the fallback's answer stood: learned as if taught (explicit
            # descriptions too: +11 right answers in sep over imperatives and goals only)
            pipeline.memory.learn(pair.text, ours, pipeline.skills())
        # the turn ends with the teacher's tree where one was given, else with ours
        pipeline.context.push(pair.tree if learn and pair.tree is not None else ours)
        outcomes.append(metrics.Outcome(
            scenario=scenario.name, index=pair.index, level=pair.level, text=pair.text,
            truth=pair.tree, ours=ours, source=source,
            parsed=metrics.is_parsed(ours, caps), exact=is_exact,
            similarity=metrics.tree_similarity(ours, pair.tree),
            latency_ms=latency, rules_after=pipeline.memory.count(),
            parsed_named=metrics.is_parsed_named(ours, caps, pair.text),
        ))
        if progress:
            progress(1)
    _score_plausible(outcomes, pairs, pipeline.encoder)
    hits = {k: v - hits_before.get(k, 0) for k, v in pipeline.memory.hits.items()}
    return ScenarioRun(scenario, outcomes, rules_start, pipeline.memory.count(),
                       pipeline.memory.count_by_kind(), hits)


def _prewarm(pairs: Sequence[Pair], pipeline: Pipeline) -> None:
    """Encode in a few big batches what the run will embed one by one (the encoder's
    cache then answers): instruction clauses, goals, the truths' node names and XML.
    The truths' texts only fill a cache; no answer is read from them."""
    texts: list[str] = []
    for pair in pairs:
        texts += pipeline.memory.texts_for(pair.text)
        texts.append(metrics.to_xml(pair.tree))
        if pair.tree is not None:
            texts += [leaf.name.replace("_", " ") for leaf in pair.tree.leaves()]
    texts = [t for t in dict.fromkeys(texts) if t]
    if texts:
        pipeline.encoder.encode(texts)


def _score_plausible(outcomes: list[metrics.Outcome], pairs: Sequence[Pair], encoder: Any) -> None:
    """The paper's measure, in one encoder batch: both trees rendered the same way."""
    ours = [metrics.to_xml(o.ours) for o in outcomes]
    truth = [metrics.to_xml(p.tree) for p in pairs]
    for outcome, cosine in zip(outcomes, metrics.plausibility(encoder, ours, truth), strict=True):
        outcome.cosine = float(cosine)


def run_protocol(
    mode: str, scenarios: Iterable[str] = SCENARIOS, limit: int | None = None,
    encoder: Any = None, progress: Progress | None = None, data_root: Path | None = None,
    use_understander: bool = True,
) -> list[ScenarioRun]:
    """Run `mode` over `scenarios` (in the given order; `inc` carries memory over)."""
    if mode not in MODES:
        raise DiagbtError(f"unknown mode {mode!r} (known: {', '.join(MODES)})")
    if encoder is None:
        from diagbt_tui.language.encoder import shared_encoder

        encoder = shared_encoder()
    runs: list[ScenarioRun] = []
    memory: RuleMemory | None = None
    for name in scenarios:
        scenario = load_scenario(name, data_root)
        rules = pack_rules(name)
        if memory is None or mode != "inc":
            memory = RuleMemory.from_pack_rules(rules, encoder)
        else:
            _add_missing_initial(memory, rules)
        pipeline = Pipeline(pack_skills(name), memory, encoder, use_understander)
        runs.append(run_scenario(scenario, pipeline, learn=mode != "zero", limit=limit,
                                 progress=progress))
    return runs


def _add_missing_initial(memory: RuleMemory, rules: dict[str, Any]) -> None:
    """inc: a new scenario's initial rules join the memory unless already there."""
    fresh = RuleMemory.from_pack_rules(rules)
    have = {(r.kind, r.key) for r in memory.rules}
    memory.rules.extend(r for r in fresh.rules if (r.kind, r.key) not in have)
