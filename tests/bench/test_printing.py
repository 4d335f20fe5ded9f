"""A benchmark prints its figures as one JSON document or as aligned lines."""

from __future__ import annotations

import json

import pytest

from diagbt_tui.bench.printing import print_results


def test_figures_print_as_one_json_document(capsys: pytest.CaptureFixture[str]) -> None:
    print_results({"load_after": 0.5, "say_file_ratio": 3.1}, as_json=True, width=36)
    assert json.loads(capsys.readouterr().out) == {"load_after": 0.5, "say_file_ratio": 3.1}


def test_figures_print_one_a_line_with_their_values_aligned(
        capsys: pytest.CaptureFixture[str]) -> None:
    print_results({"load_after": 0.5, "terminal_model_ready_s": 2}, as_json=False, width=24)
    assert capsys.readouterr().out.splitlines() == [
        f"{'load_after':24s} 0.5", f"{'terminal_model_ready_s':24s} 2"]
