"""Numbers from a person or a file are bounded; a negative one is refused, not flipped.

"within 1 followed by 309 zeros seconds" and "wait 1000001 seconds" are too large,
"repeat -5 times" is negative: each is refused with its problem, never run.
"""

from __future__ import annotations

import math

import pytest
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from diagbt_tui.bt.canonical import from_dict
from diagbt_tui.errors import TreeSpecError
from diagbt_tui.language.grammar import load_grammar
from diagbt_tui.language.parser import Parser

BIG = "1" + "0" * 309


@pytest.fixture(scope="module")
def parser() -> Parser:
    return Parser(load_grammar())


@pytest.mark.parametrize(("text", "problem"), [
    (f"go to the kitchen within {BIG} seconds", "too_large_number"),
    (f"wait {BIG} seconds", "too_large_number"),
    (f"say hello {BIG} times", "too_large_number"),
    ("wait 1000001 seconds", "too_large_number"),
    ("repeat -5 times: say hello", "negative_number"),
    ("wait -1 seconds", "negative_number"),
    ("say hello \u22123 times", "negative_number"),
    ("wait 5 seconds", ""),
    ("say hello 3 times", ""),
    ("wait 1000000 seconds", ""),
], ids=["within-huge", "wait-huge", "times-huge", "over-max", "repeat-negative",
        "wait-negative", "minus-sign", "wait-5", "times-3", "at-max"])
def test_a_count_or_time_outside_the_bounds_is_a_problem_not_a_crash(
        parser: Parser, text: str, problem: str) -> None:
    assert parser.parse(text).problem == problem


@pytest.mark.parametrize("value", [math.nan, math.inf, -math.inf])
def test_a_timeout_of_nan_or_infinity_is_refused_at_validation(value: float) -> None:
    with pytest.raises(TreeSpecError, match="seconds must be a finite number"):
        from_dict({"type": "timeout", "seconds": value,
                   "children": [{"type": "action", "name": "say"}]})


@settings(max_examples=150, deadline=None, suppress_health_check=[HealthCheck.too_slow])
@given(number=st.one_of(st.integers(min_value=-10**400, max_value=10**400),
                        st.floats(allow_nan=True, allow_infinity=True)),
       template=st.sampled_from(["wait {} seconds", "say hello {} times",
                                 "go to the kitchen within {} seconds", "repeat {} times: wait",
                                 "try {} times to open the fridge", "in {} minutes go to bed"]))
def test_any_number_in_an_instruction_parses_or_is_refused(parser: Parser, number: float,
                                                           template: str) -> None:
    parsed = parser.parse(template.format(number))
    assert parsed.problem in ("", "negative_number", "too_large_number", "no_words")
    for clause in parsed.clauses:
        assert clause.text


@settings(max_examples=60, deadline=None, suppress_health_check=[HealthCheck.too_slow])
@given(depth=st.integers(min_value=1, max_value=400),
       opener=st.sampled_from(["(", "[", "{", "if it rains ", "first ", "and then "]))
def test_deep_nesting_in_an_instruction_parses_or_is_refused(parser: Parser, depth: int,
                                                             opener: str) -> None:
    text = opener * depth + "go to the kitchen" + {"(": ")", "[": "]", "{": "}"}.get(
        opener, "") * depth
    parsed = parser.parse(text)
    assert parsed.problem in ("", "too_long", "too_many_clauses", "no_words")
