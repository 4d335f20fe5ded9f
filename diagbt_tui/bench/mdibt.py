"""`diagbt bench mdi-bt`: reproduce the DiaGBT paper's Table I and Fig. 7 on MDI-BT.

    diagbt bench mdi-bt --scenario all --mode sep --report out/
"""

from __future__ import annotations

import argparse
import json
import sys
import time
from pathlib import Path
from typing import TYPE_CHECKING

from diagbt_tui.errors import DiagbtError

if TYPE_CHECKING:
    from diagbt_tui.bench.protocols import ScenarioRun

HELP = "MDI-BT (the DiaGBT paper's data): parsed, plausible, exact, tree similarity, rules"


def add_arguments(parser: argparse.ArgumentParser) -> None:
    parser.add_argument("--scenario", default="all",
                        help="cooking, logistics, assembly, cleaning or all (default)")
    parser.add_argument("--mode", default="sep", choices=("zero", "sep", "inc"),
                        help="zero: nothing learned; sep: learn per scenario; "
                             "inc: learning carries over (default sep)")
    parser.add_argument("--report", metavar="DIR", help="write report.md, results.json, plots")
    parser.add_argument("--limit", type=int, metavar="N", help="only the first N per scenario")
    parser.add_argument("--json", action="store_true", help="print results.json to stdout")
    parser.add_argument("--no-understander", action="store_true",
                        help="rules and fallback only (an ablation)")


def run(args: argparse.Namespace) -> int:
    from diagbt_tui.bench import protocols, report
    from diagbt_tui.bench.mdibt_data import SCENARIOS, load_scenario

    names = list(SCENARIOS) if args.scenario == "all" else [args.scenario]
    for name in names:
        if name not in SCENARIOS:
            raise DiagbtError(f"unknown scenario {name!r} (known: {', '.join(SCENARIOS)}, all)")
    if args.limit is not None and args.limit < 1:
        raise DiagbtError("--limit must be at least 1")
    total = sum(min(len(load_scenario(n).pairs), args.limit or 10**9) for n in names)
    started = time.perf_counter()
    runs = _with_progress(args, names, total, protocols)
    wall = time.perf_counter() - started
    res = report.results(args.mode, runs, wall)
    if args.report:
        command = "diagbt bench mdi-bt " + " ".join(sys.argv[3:]) if len(sys.argv) > 3 else ""
        report.write(Path(args.report), args.mode, runs, wall, command or _command(args))
    if args.json:
        print(json.dumps(res, indent=2))
    else:
        print("\n".join(report.table_i(args.mode, res, report.details(runs))))
        print(report.LLM_NOTE)
    return 0


def _command(args: argparse.Namespace) -> str:
    parts = ["diagbt bench mdi-bt", f"--scenario {args.scenario}", f"--mode {args.mode}"]
    if args.report:
        parts.append(f"--report {args.report}")
    if args.limit:
        parts.append(f"--limit {args.limit}")
    return " ".join(parts)


def _with_progress(args: argparse.Namespace, names: list[str], total: int,
                   protocols: object) -> list[ScenarioRun]:
    from rich.console import Console
    from rich.progress import BarColumn, MofNCompleteColumn, Progress, TimeRemainingColumn

    from diagbt_tui.bench.protocols import run_protocol

    with Progress("[progress.description]{task.description}", BarColumn(),
                  MofNCompleteColumn(), TimeRemainingColumn(),
                  console=Console(stderr=True), transient=True) as bar:
        task = bar.add_task(f"MDI-BT {args.mode}", total=total)
        return run_protocol(args.mode, names, limit=args.limit,
                            progress=lambda n: bar.advance(task, n),
                            use_understander=not args.no_understander)
