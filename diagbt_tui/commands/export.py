"""`diagbt export` (not built yet)."""

from __future__ import annotations

import argparse

HELP = "export (not built yet)"


def add_arguments(parser: argparse.ArgumentParser) -> None:
    parser.add_argument("rest", nargs="*")


def run(args: argparse.Namespace) -> int:
    print("diagbt export is not built yet")
    return 0
