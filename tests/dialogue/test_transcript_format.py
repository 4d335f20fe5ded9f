"""The transcript format: loading checks every field and names the line; dumping round-trips."""

from __future__ import annotations

import dataclasses

import pytest

from diagbt_tui.dialogue.transcript import (
    ExpectTurn,
    UserTurn,
    WaitTurn,
    dump_transcript,
    parse_transcript,
)
from diagbt_tui.errors import FileFormatError

GOOD = """\
diagbt_transcript: 1
world: apartment
seed: 3
skills: shipped
turns:
  - user: go to the bedroom
    at: 1.5
    robot: I'll open the bedroom door and go to the bedroom.
  - user: yes
  - user: no
  - wait: idle
  - wait: 5
  - expect:
      reply: {kind: question, contains: which}
      status: SUCCESS
      world: {robot_room: bedroom, objects: {phone: user}}
      skills: {has: [find]}
"""


def test_a_transcript_loads_with_every_kind_of_turn() -> None:
    t = parse_transcript(GOOD)
    assert (t.world, t.seed, t.skills) == ("apartment", 3, "shipped")
    first = t.turns[0]
    assert isinstance(first, UserTurn) and first.at == 1.5 and first.robot is not None
    assert [t.turns[1].text, t.turns[2].text] == ["yes", "no"]  # type: ignore[union-attr]
    assert isinstance(t.turns[3], WaitTurn) and t.turns[3].idle
    assert isinstance(t.turns[4], WaitTurn) and t.turns[4].seconds == 5.0
    assert isinstance(t.turns[5], ExpectTurn) and t.turns[5].checks["status"] == "SUCCESS"


def test_dumping_and_loading_gives_the_same_transcript() -> None:
    t = parse_transcript(GOOD)
    again = parse_transcript(dump_transcript(t))

    def plain(turns: tuple[object, ...]) -> list[object]:
        return [dataclasses.replace(turn, line=None) for turn in turns]  # type: ignore[type-var]

    assert plain(again.turns) == plain(t.turns)
    assert (again.world, again.seed, again.skills) == (t.world, t.seed, t.skills)


@pytest.mark.parametrize(
    ("text", "message", "line"),
    [
        ("turns: []\n", "diagbt_transcript: 1", 1),
        ("diagbt_transcript: 1\nturns:\n  - wait: soon\n", "wait is 'idle' or seconds", 3),
        ("diagbt_transcript: 1\nturns:\n  - user: hi\n    at: -1\n", "'at' must be", 3),
        ("diagbt_transcript: 1\nturns:\n  - expect: {colour: red}\n", "unknown expectation", 3),
        ("diagbt_transcript: 1\nturns:\n  - expect: {status: DONE}\n", "unknown status", 3),
        ("diagbt_transcript: 1\nturns:\n  - shout: hi\n", "expected one of", 3),
        ("diagbt_transcript: 1\nturns: [\n", "not valid YAML", None),
    ],
)
def test_a_bad_transcript_is_one_clear_error_with_its_line(text: str, message: str,
                                                           line: int | None) -> None:
    with pytest.raises(FileFormatError) as caught:
        parse_transcript(text, "t.yaml")
    assert message in str(caught.value)
    if line is not None:
        assert caught.value.line == line
