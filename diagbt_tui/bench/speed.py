"""`diagbt bench speed`: instruction-to-tree latency, optimised against naive.

A fixed set of 1- to 4-clause apartment instructions (shipped primitives, the
apartment's entities, plus one learned skill `find(object)` as after the paper's
Fig. 6 lesson, so that some instructions have several candidate trees to compare).
After a warm-up on other sentences (model loaded, skill texts embedded), each
instruction is understood once, the first time it is seen: its own embedding is
never in the cache. The naive run is the same algorithm with no cache and no
batching: the skill texts are embedded again whenever a clause needs similarity,
and every candidate is embedded with its own encoder call.
"""

from __future__ import annotations

import argparse
import json
import statistics
import tempfile
import time
from collections.abc import Sequence
from typing import Any

HELP = "instruction-to-tree latency (p50/p95/max, instructions/s), optimised vs naive"

#: The measured set: 1 to 4 clauses, every connective, synonyms and paraphrases.
INSTRUCTIONS: tuple[str, ...] = (
    "go to the kitchen",
    "pick up the red mug",
    "turn on the telly",
    "charge yourself",
    "bring me the remote",
    "stroll over to the bathroom",
    "fetch me the book",
    "find the keys",
    "open the bedroom door, then go to the bedroom",
    "go to the kitchen and get a bowl",
    "if the tv is on, switch it off",
    "put the blue mug on the coffee table",
    "look for the phone while saying searching",
    "try to open the fridge up to 3 times",
    "keep looking for the remote until you see it",
    "say hello twice",
    "close the wardrobe unless it is closed",
    "find my phone and bring it to me",
    "go to the couch and pick up the pillow",
    "if the bathroom door is not open, open it",
    "create a parallel node with two children, look for the phone and say searching",
    "add a selector with is_open bedroom_door and open bedroom_door",
    "wander into the hallway and wait 5 seconds",
    "go to the kitchen, open the fridge and take the apple",
    "first go to the shelf, then grab the book and give it to me",
    "if the fridge is open then take the apple else open the fridge",
    "go to the bedroom. Otherwise, say the way is blocked.",
    "go to the counter, pick up the cup, go to the sink and put it on the sink",
    "walk to the desk, find the remote, and hand it to me",
    "if your battery is low, go to the charging dock and charge",
    "turn on the stove and open the fridge at the same time",
    "after going to the couch, pick up the pillow and put it on the bed",
    "switch off the tv if it is on, then go to the kitchen",
    "go to the hallway, take the keys, come to me and give them to me",
    "navigate to the living room and find the book",
    "when you see the phone, pick it up and bring it to me",
    "look for the towel, otherwise tell me you can not see it",
    "go to the kitchen table, grab the plate and find the spoon",
    "repeat say ready 3 times",
    "go to the couch within 60 seconds",
)

#: Warm-up sentences (different words, so the measured ones are not cached).
WARM_UP: tuple[str, ...] = (
    "go to the bathroom", "grab the towel", "open the microwave and look for the plate",
    "if the stove is on, turn it off", "travel to the nightstand", "find the towel",
    "say done", "wait 3 seconds and then say ready", "drift towards the shoe rack",
    "keep waiting 2 seconds until the tv is on",
)


#: Paraphrases no synonym covers (and the skill they mean), and verbs no skill has.
PARAPHRASES = {
    "stroll over to the bathroom": "go_to", "wander into the hallway": "go_to",
    "drive over to the couch": "go_to", "hurry to the kitchen": "go_to",
    "power down the stove": "switch_off", "snatch up the towel": "pick",
    "power up the telly": "switch_on",
    "kill the stove": "switch_off", "shout hello": "say", "grab hold of the remote": "pick",
}
NOT_SKILLS = ("clean the kitchen", "eat the apple", "paint the bedroom", "cook dinner",
              "break the cup", "fold the towel", "wash the dishes", "fly to the moon",
              "water the plants", "iron my shirt", "feed the cat", "sing a song")


def add_arguments(parser: argparse.ArgumentParser) -> None:
    parser.add_argument("--json", action="store_true", help="print one JSON document")
    parser.add_argument("--no-naive", action="store_true",
                        help="skip the naive baseline (it re-embeds the skill texts; ~10 s)")
    parser.add_argument("--world", default="apartment", help="world for the entities")


def run(args: argparse.Namespace) -> int:
    report = measure(args.world, naive=not args.no_naive)
    if args.json:
        print(json.dumps(report))
    else:
        print(format_report(report))
    return 0


def _learned_find() -> Any:
    from diagbt_tui.memory.skill import Skill

    return Skill.from_dict({
        "name": "find", "kind": "skill", "params": [{"name": "object", "type": "object"}],
        "description": "go to each room and look for something until it is found",
        "synonyms": ["find"], "examples": ["find my phone"],
        "tree": {"type": "fallback", "children": [
            {"type": "sequence", "children": [
                {"type": "action", "name": "go_to", "args": {"target": room}},
                {"type": "action", "name": "look_for", "args": {"object": "{object}"}}]}
            for room in ("living_room", "bedroom", "kitchen")]},
        "provenance": {"source": "taught", "date": "bench"},
    })


def measure(world: str = "apartment", naive: bool = True) -> dict[str, Any]:
    """Run the set optimised (and naive) and return every figure."""
    from diagbt_tui.language.encoder import MiniLMEncoder, UncachedEncoder
    from diagbt_tui.language.understand import Understander
    from diagbt_tui.memory.store import SkillStore
    from diagbt_tui.world.layout import entities, load_layout

    with tempfile.TemporaryDirectory() as empty:
        skills = [*SkillStore(None, user_dir=empty).all(), _learned_find()]
    things = entities(load_layout(world))
    encoder = MiniLMEncoder(vectors_on_disk=False)  # each instruction seen the first time
    fast = Understander(skills, things, encoder)
    fast.warm()
    for text in WARM_UP:
        fast.understand(text)
    report: dict[str, Any] = {
        "instructions": len(INSTRUCTIONS), "warm_up": len(WARM_UP),
        "optimised": _run_set(fast, INSTRUCTIONS, encoder),
    }
    report["similarity"] = similarity_ablation(fast)
    if naive:
        slow = Understander(skills, things, UncachedEncoder(encoder), naive=True)
        report["naive"] = _run_set(slow, INSTRUCTIONS, encoder)
        report["ratio"] = {k: round(report["naive"][k] / max(report["optimised"][k], 1e-9), 1)
                           for k in ("p50_ms", "p95_ms", "max_ms")}
    return report


def similarity_ablation(u: Any) -> dict[str, Any]:
    """Grounding by similarity on the whole clause vs the clause without the things it
    names (what the grounding does), at the grammar's threshold."""
    from diagbt_tui.language.grounding import tokens

    g = u.grounder
    out: dict[str, Any] = {"threshold": g.threshold}
    for mode in ("whole_clause", "without_entities"):
        masked = mode == "without_entities"

        def text(t: str, masked: bool = masked) -> str:
            return g.similarity_text(tokens(t)) if masked else t

        hits = sum(1 for t, want in PARAPHRASES.items()
                   if (found := g.nearest_skill(text(t)))[0] == want and found[1] >= g.threshold)
        false = sum(1 for t in NOT_SKILLS if g.nearest_skill(text(t))[1] >= g.threshold)
        out[mode] = {"paraphrases_grounded": hits, "paraphrases": len(PARAPHRASES),
                     "unknown_verbs_grounded": false, "unknown_verbs": len(NOT_SKILLS)}
    return out


def _run_set(u: Any, texts: Sequence[str], encoder: Any) -> dict[str, Any]:
    """Each text once; `encoder.forward_calls` counts model forward passes (the naive
    run's UncachedEncoder adds its passes to the same counter)."""
    times: list[float] = []
    kinds: dict[str, int] = {}
    calls: list[int] = []
    started = time.perf_counter()
    for text in texts:
        before = encoder.forward_calls
        t0 = time.perf_counter()
        result = u.understand(text)
        times.append((time.perf_counter() - t0) * 1000)
        kinds[result.kind] = kinds.get(result.kind, 0) + 1
        calls.append(encoder.forward_calls - before)
    wall = time.perf_counter() - started
    ordered = sorted(times)
    return {
        "p50_ms": round(statistics.median(ordered), 2),
        "p95_ms": round(ordered[min(len(ordered) - 1, int(0.95 * len(ordered)))], 2),
        "max_ms": round(ordered[-1], 2),
        "instructions_per_second": round(len(texts) / wall, 1),
        "forward_passes_mean": round(sum(calls) / len(calls), 2),
        "no_encoder_share": round(sum(1 for c in calls if c == 0) / len(calls), 2),
        "kinds": kinds,
    }


def format_report(r: dict[str, Any]) -> str:
    lines = [f"diagbt bench speed: {r['instructions']} apartment instructions (1-4 clauses), "
             f"after a warm-up of {r['warm_up']}",
             "",
             "| run | p50 ms | p95 ms | max ms | instr/s | forward passes/instr | no encoder |",
             "| --- | ---: | ---: | ---: | ---: | ---: | ---: |"]
    for name in ("optimised", "naive"):
        if name in r:
            x = r[name]
            lines.append(f"| {name} | {x['p50_ms']:.1f} | {x['p95_ms']:.1f} | {x['max_ms']:.1f} "
                         f"| {x['instructions_per_second']:.1f} | {x['forward_passes_mean']:.2f} "
                         f"| {x['no_encoder_share']:.0%} |")
    if "ratio" in r:
        q = r["ratio"]
        lines += ["", f"naive / optimised: p50 x{q['p50_ms']}, p95 x{q['p95_ms']}, "
                      f"max x{q['max_ms']}"]
    lines += ["", f"answers (optimised): {r['optimised']['kinds']}"]
    if "similarity" in r:
        sim = r["similarity"]
        lines += ["", f"similarity grounding at threshold {sim['threshold']}:",
                  "| embedded text | paraphrases grounded | verbs no skill has, grounded anyway |",
                  "| --- | ---: | ---: |"]
        for mode, label in (("whole_clause", "whole clause"),
                            ("without_entities", "clause without the things it names")):
            x = sim[mode]
            lines.append(f"| {label} | {x['paraphrases_grounded']}/{x['paraphrases']} | "
                         f"{x['unknown_verbs_grounded']}/{x['unknown_verbs']} |")
    return "\n".join(lines)
