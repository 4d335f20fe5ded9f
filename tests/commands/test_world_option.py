"""`--world` in the commands: a tree runs in the office, export checks a tree's things
against a world, and say answers in the office's own names."""

from __future__ import annotations

import json
from pathlib import Path

import pytest

from diagbt_tui.cli import main

TREE = """\
type: sequence
children:
  - {type: action, name: go_to, args: {target: office_fridge}}
  - {type: action, name: open, args: {target: office_fridge}}
  - {type: action, name: go_to, args: {target: power_station}}
  - {type: action, name: charge}
"""


def test_run_runs_a_tree_in_the_office(tmp_path: Path,
                                       capsys: pytest.CaptureFixture[str]) -> None:
    tree = tmp_path / "tree.yaml"
    tree.write_text(TREE)
    assert main(["run", str(tree), "--world", "office", "--json"]) == 0
    doc = json.loads(capsys.readouterr().out)
    assert doc["world"]["containers"]["office_fridge"] == "open"
    assert doc["world"]["robot_near"] == "power_station"


def test_export_checks_the_things_of_the_world(tmp_path: Path,
                                               capsys: pytest.CaptureFixture[str]) -> None:
    tree = tmp_path / "tree.yaml"
    tree.write_text(TREE)
    assert main(["export", str(tree), "--world", "office", "-f", "text"]) == 0
    assert "open(office_fridge)" in capsys.readouterr().out
    assert main(["export", str(tree), "--world", "apartment", "-f", "text"]) == 2
    err = capsys.readouterr().err
    assert f"{tree}:3: node 0.0 (go_to): target='office_fridge' is nothing of world" in err


def test_say_grounds_words_in_the_office(capsys: pytest.CaptureFixture[str]) -> None:
    assert main(["say", "--world", "office", "--json", "open the fridge"]) == 0
    doc = json.loads(capsys.readouterr().out)
    assert doc["kind"] == "tree"
    assert "office_fridge" in json.dumps(doc["tree"])
