"""`diagbt say --file`: each line is answered as if it were the only one. What the lines
share (the skills' and entities' indexes, the world at its start) carries nothing from
one line to the next, so the same lines in another order give the same answers, and
each the answer it gets alone."""

from __future__ import annotations

import json
from pathlib import Path

import pytest

from diagbt_tui.cli import main

#: a plan, a question, an unknown verb, a phrasal verb split, one step for each of
#: several things, two steps, a pronoun with nothing before it, a check, a bad line
LINES = (
    "open the fridge",
    "open it",
    "bring me the mug",
    "fly to the moon",
    "turn the tv on",
    "close all the doors",
    "go to the bedroom and turn off the lamp",
    "pick up the red mug",
    "is the tv on?",
    "\x00\x01",
)


def _answers(lines: list[str], folder: Path, capsys: pytest.CaptureFixture[str],
             name: str) -> list[dict]:  # type: ignore[type-arg]
    path = folder / f"{name}.txt"
    path.write_text("\n".join(lines) + "\n", encoding="utf-8")
    main(["say", "--file", str(path), "--json", "--skills", str(folder / "skills")])
    docs = [json.loads(line) for line in capsys.readouterr().out.splitlines() if line.strip()]
    assert len(docs) == len(lines)
    for doc in docs:
        doc.pop("parse_ms", None)  # wall-clock time
    return docs


def test_the_same_lines_in_another_order_get_the_same_answers(
        capsys: pytest.CaptureFixture[str], tmp_path: Path) -> None:
    forward = _answers(list(LINES), tmp_path, capsys, "forward")
    backward = _answers(list(reversed(LINES)), tmp_path, capsys, "backward")
    assert forward == list(reversed(backward))
    kinds = {d["kind"] for d in forward}
    assert {"tree", "question", "unknown", "error"} <= kinds  # the lines differ in kind


def test_each_line_gets_the_answer_it_gets_alone(capsys: pytest.CaptureFixture[str],
                                                 tmp_path: Path) -> None:
    together = _answers(list(LINES), tmp_path, capsys, "together")
    alone = [_answers([line], tmp_path, capsys, f"alone{i}")[0]
             for i, line in enumerate(LINES)]
    assert together == alone
    # "open it" names nothing: the fridge of the line before is no antecedent
    assert together[1]["kind"] != "tree"
