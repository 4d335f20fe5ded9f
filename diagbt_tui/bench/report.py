"""Turn protocol runs into the figures: results.json (the issue's shape), report.md, plots."""

from __future__ import annotations

import json
from collections import Counter
from collections.abc import Sequence
from pathlib import Path
from typing import Any

import numpy as np

from diagbt_tui.atomic import atomic_write_text
from diagbt_tui.bench import metrics
from diagbt_tui.bench.ceiling import NEAR, exact_if_parsed
from diagbt_tui.bench.mdibt_data import PAPER_NAMES
from diagbt_tui.bench.protocols import ScenarioRun
from diagbt_tui.bt.spec import Node

#: The paper's Table I (parsed, plausible), our scenario names; inc cooking = sep cooking.
PAPER = {
    "sep": {"cooking": (0.980, 0.784), "logistics": (0.988, 0.827),
            "assembly": (0.981, 0.914), "cleaning": (0.997, 0.874)},
    "inc": {"cooking": (0.980, 0.784), "logistics": (0.960, 0.792),
            "assembly": (0.915, 0.880), "cleaning": (0.967, 0.857)},
}
PAPER_RULES_END = 512
LLM_NOTE = (
    "No LLM is used in any of these runs (the paper's runs kept ChatGPT connected). "
    "'plausible' uses our encoder (all-MiniLM-L6-v2), not the paper's BERT model, "
    "which cannot be loaded here."
)


def results(mode: str, runs: Sequence[ScenarioRun], wall_seconds: float) -> dict[str, Any]:
    """Every figure in exactly the issue's JSON shape (fractions 0..1, "llm": false)."""
    scenarios = {}
    for run in runs:
        latencies = np.array([o.latency_ms for o in run.outcomes] or [0.0])
        scenarios[run.scenario.name] = {
            "overall": metrics.summarise(run.outcomes),
            "levels": {str(lv): metrics.summarise([o for o in run.outcomes if o.level == lv])
                       for lv in (1, 2, 3)},
            "rules_start": run.rules_start,
            "rules_end": run.rules_end,
            "latency_ms": {"p50": round(float(np.percentile(latencies, 50)), 2),
                           "p95": round(float(np.percentile(latencies, 95)), 2)},
        }
    every = [o for run in runs for o in run.outcomes]
    return {"mode": mode, "llm": False, "scenarios": scenarios,
            "overall": metrics.summarise(every), "wall_seconds": round(wall_seconds, 1)}


def details(runs: Sequence[ScenarioRun]) -> dict[str, Any]:
    """What results.json leaves out: rule curves, rule kinds, answer sources, noise fixed."""
    return {
        run.scenario.name: {
            "rules_after_each": [o.rules_after for o in run.outcomes],
            "rules_by_kind_end": run.rules_by_kind,
            "answers_by_rule_kind": run.hits,
            "answers_by_source": dict(Counter(o.source for o in run.outcomes)),
            "exact_by_source": dict(Counter(o.source for o in run.outcomes if o.exact)),
            "normalised_on_load": dict(run.scenario.normalised),
            "parsed_if_named_nodes_count": _parsed_with_named(run),
            "a_tree_at_all": round(sum(o.ours is not None for o in run.outcomes)
                                   / max(1, len(run.outcomes)), 4),
            "wrong": [{"index": o.index, "level": o.level, "source": o.source, "text": o.text,
                       "ours": show(o.ours), "truth": show(o.truth),
                       "similarity": round(o.similarity, 3)}
                      for o in run.outcomes if not o.exact],
        }
        for run in runs
    }


def data_ceiling(runs: Sequence[ScenarioRun]) -> dict[str, Any]:
    """What the labels themselves allow, per scenario and level (see bench/ceiling.py)."""
    from diagbt_tui.bench import ceiling
    from diagbt_tui.bench.protocols import pack_skills
    from diagbt_tui.language.encoder import shared_encoder

    out = {}
    for run in runs:
        pack = pack_skills(run.scenario.name)
        out[run.scenario.name] = ceiling.scenario_ceiling(
            run.scenario.pairs[:len(run.outcomes)], [s.name for s in pack], shared_encoder(),
            {s.name: str(s.kind) for s in pack})
    return out


def ceiling_table(ceilings: dict[str, Any]) -> list[str]:
    lines = ["| scenario | level | n | truth would be parsed | truth reachable | "
             "same text, same tree | same wording with names as slots, same shape | "
             "near-identical text, same tree | best exact this allows (est.) | "
             "truth renames a spelled node |",
             "|---|---|---|---|---|---|---|---|---|---|"]
    for name, levels in ceilings.items():
        for level, m in levels.items():
            best = _best_allowed(m)
            lines.append(f"| {name} | {level} | {m['n']} | {pct(m['truth_parsed'])} | "
                         f"{pct(m['reachable'])} | "
                         f"{_agreement(m['repeat_agreement'], m['repeat_pairs'])} | "
                         f"{_agreement(m.get('shape_agreement'), m.get('shape_pairs', 0))} | "
                         f"{_agreement(m.get('near_agreement'), m.get('near_pairs', 0))} | "
                         f"{pct(best) if best is not None else '-'} | "
                         f"{m['renamed'] if level in ('1', 'all') else '-'} |")
    return lines


def _agreement(rate: float | None, pairs: int) -> str:
    return f"{pct(rate)} ({pairs} pairs)" if rate is not None else "-"


def _best_allowed(m: dict[str, Any]) -> float | None:
    """One level's estimated best exact score: the lower of `near_bound` and
    `reachable`, or None where no near-identical pairs bound it."""
    bound = m.get("near_bound")
    return None if bound is None else min(bound, m["reachable"])


def estimated_best(ceilings: dict[str, Any], level: str) -> float | None:
    """The best exact score the labels allow, estimated per scenario and level as the
    lower of `reachable` and `near_bound` (see bench/ceiling.py), pooled by size. Level 1
    has no near bound: within "all" it counts as `reachable`, an optimistic reading."""
    if level == "1":
        return None
    rows = [c[lv] for c in ceilings.values()
            for lv in (("1", "2", "3") if level == "all" else (level,))]
    if not rows or not any("near_pairs" in r for r in rows):  # no encoder was given
        return None
    best = [_best_allowed(r) for r in rows]
    return sum((float(r["reachable"]) if b is None else b) * r["n"]
               for b, r in zip(best, rows, strict=True)) / max(1, sum(r["n"] for r in rows))


def exact_if_parsed_everywhere(res: dict[str, Any], ceilings: dict[str, Any],
                               level: str, parsed_goal: float = 0.99) -> float | None:
    """The best exact score on `level` (or "all") of a system that keeps `parsed` at
    `parsed_goal` in every scenario (`ceiling.exact_if_parsed`, pooled): where it is
    below an exact target, the two targets cannot both be met."""
    sc = res["scenarios"]
    if not sc or any("truth_parsed_n" not in ceilings.get(name, {}).get(level, {})
                     for name in sc):
        return None
    right = sum(exact_if_parsed(ceilings[name], m["overall"]["n"], level, parsed_goal)
                for name, m in sc.items())
    n = sum((m["overall"] if level == "all" else m["levels"][level])["n"] for m in sc.values())
    return right / max(1, n)


def _pooled(rows: Sequence[dict[str, Any]], key: str) -> float:
    """A rate over several groups, weighted by their sizes."""
    n = sum(r["n"] for r in rows)
    return sum(r[key] * r["n"] for r in rows) / max(1, n)


def targets_table(mode: str, res: dict[str, Any], ceilings: dict[str, Any]) -> list[str]:
    """The issue's targets beside ours and, where the labels bound them, what the truth
    itself allows (see bench/ceiling.py)."""
    lines = ["| target | ours | met | what the labels allow |", "|---|---|---|---|"]
    sc = res["scenarios"]

    def row(what: str, ours: float | str, met: bool, allow: str = "") -> None:
        shown = pct(ours) if isinstance(ours, float) else ours
        lines.append(f"| {what} | {shown} | {'yes' if met else 'no'} | {allow} |")

    for name, m in sc.items():
        truth = ceilings.get(name, {}).get("all", {}).get("truth_parsed")
        row(f"parsed >= 99 % ({name})", m["overall"]["parsed"], m["overall"]["parsed"] >= 0.99,
            f"the truth itself would score {pct(truth)} %" if truth is not None else "")
    for name, m in sc.items():
        row(f"plausible >= 95 % ({name})", m["overall"]["plausible"],
            m["overall"]["plausible"] >= 0.95)
    if mode == "sep":
        def reachable(level: str) -> str:
            rows = [c[level] for c in ceilings.values()]
            if not rows:
                return ""
            said = ("truth reachable (every node known or spelled): "
                    f"{pct(_pooled(rows, 'reachable'))} %")
            pairs = [{"n": r["repeat_pairs"], "a": r["repeat_agreement"] or 0.0} for r in rows]
            if sum(p["n"] for p in pairs):
                said += (f"; identical instructions, same tree: {pct(_pooled(pairs, 'a'))} % "
                         f"of {sum(p['n'] for p in pairs)} pairs")
            shapes = [{"n": r.get("shape_pairs") or 0, "a": r.get("shape_agreement") or 0.0}
                      for r in rows] if level == "1" else []
            if sum(p["n"] for p in shapes):
                said += (f"; same wording with names as slots, same shape: "
                         f"{pct(_pooled(shapes, 'a'))} % of {sum(p['n'] for p in shapes)} pairs")
            joint = exact_if_parsed_everywhere(res, ceilings, level) \
                if level in ("1", "all") else None
            if joint is not None:
                said += (f"; with parsed >= 99 % in every scenario, at most {pct(joint)} % "
                         "(a bound, not an estimate)")
            best = estimated_best(ceilings, level)
            if best is not None:
                said += (f"; best exact near-identical instructions allow (est."
                         f"{', level 1 taken as reachable' if level == 'all' else ''}): "
                         f"{pct(best)} %")
            return said

        row("exact >= 80 % overall", res["overall"]["exact"], res["overall"]["exact"] >= 0.8,
            reachable("all"))
        for level, goal in (("1", 0.98), ("2", 0.60)):
            exact = _pooled([m["levels"][level] for m in sc.values()], "exact")
            row(f"exact >= {goal:.0%} on level {level}".replace("%", " %"), exact, exact >= goal,
                reachable(level))
    if mode == "inc":
        last = list(sc.values())[-1]
        row("fewer than 512 rules at the end", str(last["rules_end"]), last["rules_end"] < 512)
    if mode == "sep" and len(sc) == 4:
        row("full sep run within 10 minutes", f"{res['wall_seconds']:.0f} s",
            res["wall_seconds"] <= 600)
    return lines


def conflicting_targets(mode: str, res: dict[str, Any], ceilings: dict[str, Any]) -> list[str]:
    """A paragraph when the labels make two of the issue's sep targets exclusive."""
    joint = exact_if_parsed_everywhere(res, ceilings, "1") if mode == "sep" else None
    if joint is None or joint >= 0.98:
        return []
    return ["", f"parsed >= 99 % in every scenario and exact >= 98 % on level 1 cannot both "
            f"be met: an answer equal to a truth that uses a node not yet taught (nor in the "
            f"pack) is not parsed, and at most 1 % of a scenario may be unparsed, so a "
            f"system that meets the parsed target gets at most {pct(joint)} % of level 1 "
            f"exact. We keep the exact answer (the name the instruction spells, as the truth "
            f"does) and miss the parsed target."]


def _parsed_with_named(run: ScenarioRun) -> float:
    """parsed, counting as capabilities the node names the instruction itself spells out."""
    return round(sum(o.parsed_named for o in run.outcomes) / max(1, len(run.outcomes)), 4)


def pct(x: float) -> str:
    return f"{100 * x:.1f}"


def table_i(mode: str, res: dict[str, Any], det: dict[str, Any] | None = None) -> list[str]:
    """The paper's Table I layout: one column per scenario, the paper's row beside ours
    (with `det`, also our parsed as the paper counted it, so the two rows compare)."""
    names = list(res["scenarios"])
    head = "| | " + " | ".join(f"{n} ({PAPER_NAMES[n]})" for n in names) + " |"
    lines = [head, "|---" * (len(names) + 1) + "|"]
    paper = PAPER.get(mode, {})
    if paper:
        lines.append("| paper parsed (LLM on) | " + " | ".join(
            pct(paper[n][0]) if n in paper else "-" for n in names) + " |")
        lines.append("| paper plausible (LLM on) | " + " | ".join(
            pct(paper[n][1]) if n in paper else "-" for n in names) + " |")
    if det:
        lines.append("| ours parsed as the paper counted (a tree came out) | " + " | ".join(
            pct(det[n]["a_tree_at_all"]) for n in names) + " |")
    for key in ("parsed", "plausible", "exact", "tree_similarity"):
        label = "parsed (every leaf a capability)" if key == "parsed" else key
        lines.append(f"| ours {label} | " + " | ".join(
            pct(res["scenarios"][n]["overall"][key]) for n in names) + " |")
    lines.append("| ours rules start -> end | " + " | ".join(
        f"{res['scenarios'][n]['rules_start']} -> {res['scenarios'][n]['rules_end']}"
        for n in names) + " |")
    lines.append("| ours latency p50 / p95 ms | " + " | ".join(
        f"{res['scenarios'][n]['latency_ms']['p50']:.1f} / "
        f"{res['scenarios'][n]['latency_ms']['p95']:.1f}" for n in names) + " |")
    return lines


def level_table(res: dict[str, Any]) -> list[str]:
    lines = ["| scenario | level | n | parsed | plausible | exact | tree similarity |",
             "|---|---|---|---|---|---|---|"]
    for name, sc in res["scenarios"].items():
        for level, m in [*sc["levels"].items(), ("all", sc["overall"])]:
            lines.append(f"| {name} | {level} | {m['n']} | {pct(m['parsed'])} | "
                         f"{pct(m['plausible'])} | {pct(m['exact'])} | "
                         f"{pct(m['tree_similarity'])} |")
    m = res["overall"]
    lines.append(f"| all | all | {m['n']} | {pct(m['parsed'])} | {pct(m['plausible'])} | "
                 f"{pct(m['exact'])} | {pct(m['tree_similarity'])} |")
    return lines


def show(node: Node | None) -> str:
    """A one-line tree: `fallback(a, sequence(b, c))`."""
    if node is None:
        return "(none)"
    if node.is_leaf:
        return node.name
    return f"{node.type.value}({', '.join(show(c) for c in node.children)})"


def misses(runs: Sequence[ScenarioRun], per_level: int = 4) -> list[str]:
    """The kinds of instruction we get wrong most often, with a sample of each."""
    lines = ["| scenario | level | instruction | ours | truth |", "|---|---|---|---|---|"]
    for run in runs:
        for level in (1, 2, 3):
            wrong = [o for o in run.outcomes if o.level == level and not o.exact]
            wrong.sort(key=lambda o: o.similarity)
            step = max(1, len(wrong) // per_level)
            for o in wrong[::step][:per_level]:
                text = o.text.replace("|", "/")
                text = text if len(text) <= 110 else text[:107] + "..."
                lines.append(f"| {run.scenario.name} | {level} | {text} | `{show(o.ours)}` | "
                             f"`{show(o.truth)}` |")
    return lines


def markdown(mode: str, res: dict[str, Any], det: dict[str, Any], runs: Sequence[ScenarioRun],
             plots: Sequence[str], command: str, ceilings: dict[str, Any]) -> str:
    out = [f"# MDI-BT, mode `{mode}`", "", LLM_NOTE, "", f"Command: `{command}`  ",
           f"Wall time: {res['wall_seconds']:.0f} s.", "", "## Table I (the paper's layout)", ""]
    out += table_i(mode, res, det)
    out += ["", "parsed as the paper counted it (a tree came out at all): " + ", ".join(
        f"{name} {pct(d['a_tree_at_all'])} %" for name, d in det.items()) + "."]
    out += ["", "## Per level", ""] + level_table(res)
    out += ["", "## The issue's targets", ""] + targets_table(mode, res, ceilings)
    out += conflicting_targets(mode, res, ceilings)
    out += ["", "## Rules", ""]
    for name, d in det.items():
        out.append(f"- {name}: by kind at the end {d['rules_by_kind_end']}; answers by source "
                   f"{d['answers_by_source']}, exact by source {d['exact_by_source']}; "
                   f"noise fixed on load {d['normalised_on_load']}; parsed if node names the "
                   f"instruction spells out count as capabilities: "
                   f"{pct(d['parsed_if_named_nodes_count'])} %.")
    out += ["", "## What the data allows (the labels alone, no system)", "",
            "`truth would be parsed`: the truth's own leaves are capabilities at its turn "
            "(the pack plus every earlier truth). `truth reachable`: the same, also "
            "counting names the instruction spells. `same text, same tree`: of the pairs "
            "of instructions with identical words, how many have equal trees. "
            "`near-identical text, same tree` (levels 2 and 3): the same over pairs whose "
            f"texts' embeddings have cosine >= {NEAR}. `best exact this allows (est.)`: if "
            "a wording's trees are draws from one distribution p, no answer is right more "
            "often than max(p) <= sqrt(agreement); shown as the lower of that and "
            "`truth reachable`. `same wording with names as slots, same shape` (level 1): "
            "the same over pairs whose words match once each spelled node name is a slot "
            "with its kind, comparing the trees over those slots. "
            "`renames`: level-1 truths that drop a node name the instruction spells and "
            "use one it does not. The bound `with parsed >= 99 % in every scenario` in the "
            "targets table counts every parsed truth plus as many reachable unparsed ones "
            "as 1 % of the scenario allows.", ""]
    out += ceiling_table(ceilings)
    out += ["", "## Plots", ""] + [f"![{p}]({p})" for p in plots]
    out += ["", "## What we get wrong (a sample, lowest tree similarity first)", ""]
    out += misses(runs)
    return "\n".join(out) + "\n"


def write(folder: Path, mode: str, runs: Sequence[ScenarioRun], wall_seconds: float,
          command: str) -> dict[str, Any]:
    """results.json, details.json, report.md and the PNGs in `folder`; returns results."""
    from diagbt_tui.bench import plots

    folder.mkdir(parents=True, exist_ok=True)
    res = results(mode, runs, wall_seconds)
    det = details(runs)
    ceilings = data_ceiling(runs)
    atomic_write_text(folder / "results.json", json.dumps(res, indent=2) + "\n")
    atomic_write_text(folder / "details.json",
                      json.dumps({**det, "data_ceiling": ceilings}, indent=1) + "\n")
    names = plots.write_plots(folder, mode, res, det)
    text = markdown(mode, res, det, runs, names, command, ceilings)
    atomic_write_text(folder / "report.md", text)
    return res
