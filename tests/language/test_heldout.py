"""Held-out instructions (heldout.yaml), never used for tuning: the accuracy is printed
and must stay at or above 80 %."""

from __future__ import annotations

from pathlib import Path
from typing import Any

import yaml

from diagbt_tui.language.understand import Understander
from diagbt_tui.memory.skill import Skill

HELDOUT = yaml.safe_load((Path(__file__).parent / "heldout.yaml").read_text(encoding="utf-8"))


def test_held_out_accuracy_is_at_least_80_percent(
        understander: Understander, primitives: list[Skill], check_case: Any) -> None:
    misses = []
    for case in HELDOUT:
        ok, why = check_case(case, understander, primitives)
        if not ok:
            misses.append(f"{case['say']!r}: {why}")
    accuracy = 1 - len(misses) / len(HELDOUT)
    print(f"held-out accuracy {accuracy:.0%} ({len(HELDOUT) - len(misses)}/{len(HELDOUT)})")
    for miss in misses:
        print("  miss:", miss)
    assert accuracy >= 0.8, misses
