"""`diagbt bench synonyms`: what a skill with very many synonyms costs an instruction.

A learned skill `chore` is given N synonyms (100, 10,000, 100,000 by default: half of
them starting with one shared verb, the worst case for the index by first word, half
with a word of their own). For each N, with the shipped skills and the apartment's
entities and the real encoder, it times building the understander, the first
instruction no synonym matches (which builds the similarity matrix), a second one,
and one that a synonym matches; once with the grounder as it is (at most
`EMBEDDED_PER_SKILL` texts of a skill embedded) and once the old way (every text
embedded), in the same run. The old way at 100,000 synonyms takes many minutes, so
it is run only up to `--old-up-to` synonyms (default 10,000).

    diagbt bench synonyms --sizes 100 10000 100000 --json
"""

from __future__ import annotations

import argparse
import json
import tempfile
import time
from typing import Any

HELP = "grounding cost with 100 / 10,000 / 100,000 synonyms, old path vs new"

UNMATCHED = ("sing me a song about the sea", "paint the ceiling purple")


def add_arguments(parser: argparse.ArgumentParser) -> None:
    parser.add_argument("--sizes", type=int, nargs="+", default=[100, 10_000, 100_000],
                        help="numbers of synonyms (default: 100 10000 100000)")
    parser.add_argument("--old-up-to", type=int, default=10_000, metavar="N",
                        help="run the old path only up to N synonyms (default 10000)")
    parser.add_argument("--json", action="store_true", help="print one JSON document")


def synonyms(count: int, tag: str) -> tuple[str, ...]:
    """`count` distinct phrases; `tag` keeps them out of the encoder's cache of a run
    before. Even ones share the verb "tidy", odd ones start with a word of their own."""
    return tuple(f"tidy the {tag} nook {i}" if i % 2 == 0 else f"zq{i}{tag} the nook"
                 for i in range(count))


def measure(count: int, old: bool, encoder: Any) -> dict[str, Any]:
    """The timings for one size and one path (see the module docstring)."""
    from diagbt_tui.bt.spec import action
    from diagbt_tui.language.grounding import EMBEDDED_PER_SKILL
    from diagbt_tui.language.understand import Context, Understander
    from diagbt_tui.memory.skill import Skill
    from diagbt_tui.memory.store import SkillStore
    from diagbt_tui.world.world import World

    tag = f"{'o' if old else 'n'}{count}"
    chore = Skill(name="chore", kind="skill", description="do the chore",
                  synonyms=synonyms(count, tag), tree=action("say", text="done"),
                  provenance={"source": "taught"})
    store = SkillStore(user_dir=tempfile.mkdtemp(prefix="diagbt-bench-"))
    skills = [*store.all(), chore]
    entities = list(World.load("apartment").entities())
    started = time.perf_counter()
    understander = Understander(skills, entities, encoder,
                                embedded_per_skill=None if old else EMBEDDED_PER_SKILL)
    built = time.perf_counter() - started
    times = {"build_s": built}
    for key, text in (("first_unmatched_s", UNMATCHED[0]), ("second_unmatched_s", UNMATCHED[1]),
                      ("matched_s", f"tidy the {tag} nook 2")):
        started = time.perf_counter()
        result = understander.understand(text, Context())
        times[key] = time.perf_counter() - started
        if key == "matched_s":
            times["matched_ok"] = result.kind == "tree"
    return {"synonyms": count, "path": "old" if old else "new", **times}


def run(args: argparse.Namespace) -> int:
    from diagbt_tui.commands import check_positive
    from diagbt_tui.language.encoder import shared_encoder

    for size in args.sizes:
        check_positive(size, "--sizes")
    encoder = shared_encoder()
    measure(1, False, encoder)  # the model load and the shipped skills' texts: not measured
    rows = []
    for size in args.sizes:
        rows.append(measure(size, False, encoder))
        if size <= args.old_up_to:
            rows.append(measure(size, True, encoder))
    if args.json:
        print(json.dumps({"rows": rows}, indent=2))
        return 0
    print(f"{'synonyms':>9} {'path':>4} {'build s':>8} {'1st unmatched s':>16} "
          f"{'2nd unmatched s':>16} {'matched s':>10}")
    for row in rows:
        print(f"{row['synonyms']:>9} {row['path']:>4} {row['build_s']:>8.2f} "
              f"{row['first_unmatched_s']:>16.2f} {row['second_unmatched_s']:>16.3f} "
              f"{row['matched_s']:>10.3f}" + ("" if row["matched_ok"] else "  (no tree)"))
    return 0

