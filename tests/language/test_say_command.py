"""`diagbt say`: the JSON contract on stdout, a file of instructions, and --run."""

from __future__ import annotations

import json
from pathlib import Path

import pytest

from diagbt_tui.cli import main


def _lines(capsys: pytest.CaptureFixture[str]) -> list[dict]:  # type: ignore[type-arg]
    out = capsys.readouterr().out
    return [json.loads(line) for line in out.splitlines() if line.strip()]


def test_an_ambiguous_mug_is_asked_about(capsys: pytest.CaptureFixture[str],
                                         tmp_path: Path) -> None:
    code = main(["say", "bring me the mug", "--json", "--skills", str(tmp_path)])
    (doc,) = _lines(capsys)
    assert code == 1
    assert doc["kind"] == "question" and doc["options"] == ["red_mug", "blue_mug"]
    assert doc["text"] == "Which mug do you mean: the red mug or the blue mug?"


def test_a_file_gives_one_json_object_a_line(capsys: pytest.CaptureFixture[str],
                                             tmp_path: Path) -> None:
    lines = tmp_path / "say.txt"
    lines.write_text("go to the kitchen\n\nfly to the moon\n\x00\x01\nturn on the telly\n",
                     encoding="utf-8")
    main(["say", "--file", str(lines), "--json", "--skills", str(tmp_path)])
    docs = _lines(capsys)
    assert [d["kind"] for d in docs] == ["tree", "unknown", "error", "tree"]
    assert docs[3]["tree"] == {"type": "action", "name": "switch_on", "args": {"target": "tv"}}


def test_run_gets_the_bowl(capsys: pytest.CaptureFixture[str], tmp_path: Path) -> None:
    code = main(["say", "go to the kitchen and get a bowl", "--run", "--json",
                 "--skills", str(tmp_path)])
    (doc,) = _lines(capsys)
    assert code == 0
    assert doc["status"] == "SUCCESS" and doc["world"]["holding"] == "bowl"
    assert doc["text"] == "I'll go to the kitchen and pick up the bowl."


def test_a_missing_file_is_one_line_and_status_2(capsys: pytest.CaptureFixture[str]) -> None:
    code = main(["say", "--file", "/nonexistent/x.txt"])
    err = capsys.readouterr().err
    assert code == 2 and "/nonexistent/x.txt" in err and "Traceback" not in err
