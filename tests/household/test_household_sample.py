"""A sample of the household corpus (every 16th entry, both parts): no crash, no
put-down message for an unknown thing, and most of what the world can serve ends in the
expected state. The whole corpus runs in `diagbt bench household`."""

from __future__ import annotations

from pathlib import Path

import pytest

from diagbt_tui.bench.household import load_corpus, one_turns, run_entry, summary

SAMPLE_EVERY = 16


@pytest.fixture(scope="module")
def outcomes(tmp_path_factory: pytest.TempPathFactory) -> list:  # type: ignore[type-arg]
    turns = one_turns(str(tmp_path_factory.mktemp("skills")))
    return [run_entry(turns, e) for e in load_corpus()[::SAMPLE_EVERY]]


def test_the_corpus_is_at_least_300_instructions_with_a_held_out_part() -> None:
    entries = load_corpus()
    assert len(entries) >= 300
    assert {e.kind for e in entries} == {"tree", "question", "unknown", "info"}
    held = [e for e in entries if e.held_out]
    assert len(held) == len(entries) // 4 and all(e.index % 4 == 3 for e in held)


def test_a_sample_of_the_corpus_runs_without_a_crash_or_a_put_down_message(
        outcomes: list) -> None:  # type: ignore[type-arg]
    crashed = [(o.entry.say, o.crash) for o in outcomes if o.crash]
    assert not crashed
    assert not [o.entry.say for o in outcomes if o.put_down and o.entry.kind != "tree"]


def test_most_of_what_the_world_can_serve_ends_in_the_expected_state(
        outcomes: list) -> None:  # type: ignore[type-arg]
    figures = summary(outcomes)
    missed = [(o.entry.say, o.misses) for o in outcomes if o.entry.state and not o.reached]
    assert figures["servable"] >= 10
    assert figures["reached_percent"] >= 75, missed


def test_the_corpus_file_is_where_the_bench_reads_it() -> None:
    assert Path(__file__).with_name("corpus.yaml").is_file()
