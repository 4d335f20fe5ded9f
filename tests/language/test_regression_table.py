"""Every instruction of regression.yaml gives the tree (or question, unknown, error)
written there by hand."""

from __future__ import annotations

from pathlib import Path
from typing import Any

import pytest
import yaml

from diagbt_tui.language.understand import Understander
from diagbt_tui.memory.skill import Skill

TABLE = yaml.safe_load((Path(__file__).parent / "regression.yaml").read_text(encoding="utf-8"))


def _id(case: dict[str, Any]) -> str:
    return str(case["say"])[:50] or "<empty>"


@pytest.mark.parametrize("case", TABLE, ids=[_id(c) for c in TABLE])
def test_instruction_gives_the_expected_answer(
    case: dict[str, Any], understander: Understander, primitives: list[Skill],
    check_case: Any,
) -> None:
    ok, why = check_case(case, understander, primitives)  # conftest.check_case
    assert ok, why


def test_the_table_is_large_enough() -> None:
    assert len(TABLE) >= 80
