"""The transcript format: loading checks every field and names the line; dumping round-trips."""

from __future__ import annotations

import dataclasses

import pytest

from diagbt_tui.dialogue.transcript import (
    ExpectTurn,
    Transcript,
    UserTurn,
    WaitTurn,
    dump_transcript,
    parse_transcript,
    skill_digest,
    start_meta,
    world_digest,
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


FIND = {"name": "find", "kind": "skill", "params": [{"name": "object", "type": "object"}],
        "tree": {"type": "action", "name": "look_for", "args": {"object": "{object}"}},
        "provenance": {"source": "taught", "date": "2026-12-24"}, "version": 1}


def test_a_saved_header_names_embeds_and_digests_each_skill_and_the_world() -> None:
    meta = start_meta({"find": FIND}, "apartment")
    assert meta["learned_at_start"] == ["find"]
    assert meta["skills_at_start"] == {"find": FIND}
    assert meta["skills_sha256"] == {"find": skill_digest(FIND)}
    assert meta["world_sha256"] == world_digest("apartment")
    text = dump_transcript(Transcript(meta=meta))
    assert parse_transcript(text).meta == meta  # it loads as it was written


def test_a_skills_digest_is_of_what_the_skill_does_not_when_it_was_saved() -> None:
    later = {**FIND, "provenance": {"source": "taught", "date": "2027-01-01"}, "version": 2}
    assert skill_digest(later) == skill_digest(FIND)
    respelled = {**FIND, "params": {"object": "object"}}  # the same skill, written otherwise
    assert skill_digest(respelled) == skill_digest(FIND)
    other = {**FIND, "tree": {"type": "action", "name": "say", "args": {"text": "hi"}}}
    assert skill_digest(other) != skill_digest(FIND)


@pytest.mark.parametrize("value", ["{find: abc}", "[find]", "{'../x': " + "a" * 64 + "}",
                                   "{find: " + "G" * 64 + "}"])
def test_a_skills_sha256_that_is_no_map_of_digests_is_refused_at_its_line(value: str) -> None:
    text = f"diagbt_transcript: 1\nskills_sha256: {value}\nturns: []\n"
    with pytest.raises(FileFormatError) as caught:
        parse_transcript(text, "t.yaml")
    assert "skills_sha256 must map skill names to SHA-256 hex digests" in caught.value.message
    assert caught.value.line == 2
