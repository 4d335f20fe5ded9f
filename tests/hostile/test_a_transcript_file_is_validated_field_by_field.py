"""Transcripts from someone else: each wrong field is one line with the file's line.

No wrong field raises (TypeError, OverflowError, UnicodeDecodeError, RecursionError) or
is replayed as something else: `user: [a, b]` is refused, never the text "['a', 'b']".
"""

from __future__ import annotations

from pathlib import Path

import pytest

from diagbt_tui.dialogue.transcript import MAX_WAIT_SECONDS, load_transcript, parse_transcript
from diagbt_tui.errors import FileFormatError

HEAD = "diagbt_transcript: 1\nworld: apartment\nturns:\n"


@pytest.mark.parametrize(("turns", "message", "line"), [
    ("  - user: hi\n    user: ho\n", "'user' is given twice", 5),
    ("  - user: [a, b]\n", "turn 1: 'user' must be text, got ['a', 'b']", 4),
    ("  - user: {a: b}\n", "turn 1: 'user' must be text", 4),
    ("  - user: hi\n    robot: [x]\n", "turn 1: 'robot' must be text", 4),
    ("  - expect: {reply: 7}\n", "expect: reply must be text or {kind, contains}, got 7", 4),
    ("  - expect: {reply: {contains: 7}}\n", "reply.contains must be text or a list", 4),
    ("  - expect: {tree: {has: 5}}\n", "tree.has must be a list of node labels, got 5", 4),
    ("  - expect: {tree: {count: 3}}\n", "tree.count must be {name: NAME, is: N}", 4),
    ("  - expect: {skills: {has: 1}}\n", "skills.has must be a list of names, got 1", 4),
    ("  - expect: {skills: {problems: x}}\n", "skills.problems must be a whole number", 4),
    ("  - expect: {asked: 3}\n", "asked must be true or false", 4),
    ("  - expect: {world: 3}\n", "world must be a mapping", 4),
    ("  - wait: .inf\n", "'.inf' is not a finite number", 4),
    ("  - wait: .nan\n", "'.nan' is not a finite number", 4),
    ("  - user: hi\n    at: .nan\n", "'.nan' is not a finite number", 5),
    ("  - user: hi\n    at: -.inf\n", "'-.inf' is not a finite number", 5),
    ("  - wait: 1000000000\n", f"longer than {MAX_WAIT_SECONDS:g} sim seconds", 4),
    ("  - user: hi\n    at: 99999999\n", "lies more than 3600 sim seconds after", 4),
    ("  - wait: -1\n", "wait is 'idle' or seconds, got -1", 4),
], ids=["duplicate", "user-list", "user-map", "robot-list", "reply-7", "contains-7",
        "tree-has-5", "tree-count", "skills-has-1", "problems", "asked", "world", "wait-inf",
        "wait-nan", "at-nan", "at-inf", "wait-huge", "at-huge", "wait-negative"])
def test_a_wrong_turn_is_one_line_with_its_line(turns: str, message: str, line: int) -> None:
    with pytest.raises(FileFormatError) as caught:
        parse_transcript(HEAD + turns, "t.yaml")
    assert message in caught.value.message and caught.value.line == line, str(caught.value)


@pytest.mark.parametrize(("text", "message", "line"), [
    ("diagbt_transcript: 1\nturns: &t [{user: hi}]\nagain: *t\n", "aliases are not allowed", 3),
    ("diagbt_transcript: 1\nbonus: 1\nturns: []\n", "a transcript has no field 'bonus'", 2),
    ("diagbt_transcript: 1\nseed: .inf\n", "'.inf' is not a finite number", 2),
    ("diagbt_transcript: 1\nworld: [a]\n", "world must be a name", 2),
    ("diagbt_transcript: 1\nturns: " + "[" * 20_000 + "]" * 20_000 + "\n", "nest", 2),
], ids=["alias", "unknown-key", "seed-inf", "world-list", "deep"])
def test_a_wrong_header_is_one_line_with_its_line(text: str, message: str, line: int) -> None:
    with pytest.raises(FileFormatError) as caught:
        parse_transcript(text, "t.yaml")
    assert message in caught.value.message and caught.value.line == line, str(caught.value)


def test_latin1_and_binary_bytes_are_named_with_their_line(tmp_path: Path) -> None:
    path = tmp_path / "t.yaml"
    path.write_bytes(b"diagbt_transcript: 1\nturns:\n  - user: caf\xe9\n")
    with pytest.raises(FileFormatError, match="is not UTF-8 text") as caught:
        load_transcript(path)
    assert caught.value.line == 3
    path.write_bytes(b"diagbt_transcript: 1\n\x00\x01\x02")
    with pytest.raises(FileFormatError, match="is a binary file"):
        load_transcript(path)
