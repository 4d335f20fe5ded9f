"""`diagbt bench NAME`: each benchmark is a module of diagbt_tui.bench with
`HELP`, `add_arguments(parser)` and `run(args) -> int`."""

from __future__ import annotations

import argparse
import importlib

HELP = "run a benchmark: speed, mdi-bt, world, tui, start, household, synonyms"

#: benchmark name -> module under diagbt_tui.bench
BENCHMARKS = {
    "speed": "speed",
    "mdi-bt": "mdibt",
    "world": "world_rtf",
    "tui": "tui_perf",
    "start": "start",
    "household": "household",
    "synonyms": "synonyms",
}


def add_arguments(parser: argparse.ArgumentParser) -> None:
    sub = parser.add_subparsers(dest="benchmark", metavar="BENCHMARK", required=True)
    for name, module_name in BENCHMARKS.items():
        module = importlib.import_module(f"diagbt_tui.bench.{module_name}")
        command = sub.add_parser(name, help=module.HELP, description=module.HELP)
        module.add_arguments(command)
        command.set_defaults(_bench=module.run)


def run(args: argparse.Namespace) -> int:
    return int(args._bench(args) or 0)
