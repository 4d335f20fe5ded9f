"""Reading a sentence without the clauses teachers give no step for (dropped.py)."""

from __future__ import annotations

import pytest

from diagbt_tui.errors import FileFormatError
from diagbt_tui.learning.dropped import without
from diagbt_tui.learning.rules import RuleMemory


def test_a_left_out_clause_takes_the_connector_said_before_it_along():
    clauses = ["interrupt the assembly", "request help", "there is danger"]
    assert without(clauses, "P & P if P", [False, False, True]) == (
        ["interrupt the assembly", "request help"], "P & P")
    assert without(clauses, "P & P if P ~par", [True, False, False]) == (
        ["request help", "there is danger"], "P if P ~par")


def test_a_key_that_is_not_one_connector_between_clauses_is_left_as_it_is():
    assert without(["a", "b"], "P & & P", [False, True]) == (["a", "b"], "P & & P")
    assert without(["a", "b"], "P & P", [True, True]) == (["a", "b"], "P & P")


def test_a_rule_memory_whose_left_out_clauses_are_not_a_mapping_is_reported(tmp_path):
    path = tmp_path / "rules.yaml"
    path.write_text("rules: []\nclauses_without_step: [oops]\n", encoding="utf-8")
    with pytest.raises(FileFormatError):
        RuleMemory.load(path)
