"""`diagbt export` and `diagbt run` of a `say --json` answer that holds no tree say so,
with its kind: "... holds no tree: its kind is info", never "a node needs a type"."""

from __future__ import annotations

import json
from pathlib import Path

import pytest

from diagbt_tui.cli import main


@pytest.mark.parametrize("command", [["export", "--format", "text"], ["run"]])
@pytest.mark.parametrize("kind", ["info", "question", "unknown", "error"])
def test_an_answer_without_a_tree_is_said_to_hold_none(
        tmp_path: Path, capsys: pytest.CaptureFixture[str], command: list[str], kind: str) -> None:
    answer = tmp_path / "answer.json"
    answer.write_text(json.dumps({"kind": kind, "text": "The tv is off."}), encoding="utf-8")
    assert main([command[0], str(answer), *command[1:]]) == 2
    err = capsys.readouterr().err
    assert f"holds no tree: its kind is {kind}" in err and "a node needs a type" not in err


def test_say_help_lists_every_reply_kind_with_its_fields(
        capsys: pytest.CaptureFixture[str]) -> None:
    with pytest.raises(SystemExit):
        main(["say", "--help"])
    out = " ".join(capsys.readouterr().out.split())
    for kind in ("tree {text, tree", "question {text, options, about}", "unknown {text, clause}",
                 "info {text}", "error {text}"):
        assert kind in out
