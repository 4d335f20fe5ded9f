"""Searching beyond the current room is not look_for, and "try to X" is X.

look_for turns around in the room the robot is in (skills/primitives.yaml); "find X"
(searching the home) is unknown until taught. So "try to find the phone" and "look
everywhere for the keys" are not understood, never grounded as look_for, which would do
less than asked. The attempt prefix and the scope words are data in skills/grammar.yaml.
"""

from __future__ import annotations

import json
from pathlib import Path

import pytest

from diagbt_tui.cli import main


def _say(text: str, capsys: pytest.CaptureFixture[str], skills: Path) -> dict:  # type: ignore[type-arg]
    main(["say", text, "--json", "--skills", str(skills)])
    (line,) = [ln for ln in capsys.readouterr().out.splitlines() if ln.strip()]
    return json.loads(line)  # type: ignore[no-any-return]


def _calls(tree: dict) -> list[str]:  # type: ignore[type-arg]
    own = [tree["name"]] if tree["type"] in ("action", "subtree") else []
    return own + [c for child in tree.get("children", []) for c in _calls(child)]


@pytest.mark.parametrize("text", [
    "try to find the phone",
    "please try to find the phone",
    "could you try to find my phone",
    "look everywhere for the keys",
    "look for the keys everywhere",
    "search everywhere for the remote",
    "look for the keys in every room",
    "look for the remote all over the apartment",
    "look for the phone in the whole house",
])
def test_a_search_beyond_the_room_is_not_understood(
        text: str, capsys: pytest.CaptureFixture[str], tmp_path: Path) -> None:
    doc = _say(text, capsys, tmp_path)
    assert doc["kind"] == "unknown", doc


def test_the_attempt_prefix_is_dropped_from_what_the_robot_asks_about(
        capsys: pytest.CaptureFixture[str], tmp_path: Path) -> None:
    doc = _say("try to find the phone", capsys, tmp_path)
    assert doc["text"] == "I don't know how to find the phone yet."


def test_look_for_in_the_room_still_grounds(
        capsys: pytest.CaptureFixture[str], tmp_path: Path) -> None:
    doc = _say("look for the remote", capsys, tmp_path)
    assert doc["kind"] == "tree"
    assert _calls(doc["tree"]) == ["look_for"]


def test_try_up_to_n_times_is_still_a_retry(
        capsys: pytest.CaptureFixture[str], tmp_path: Path) -> None:
    doc = _say("try to open the bedroom door up to 3 times", capsys, tmp_path)
    assert doc["kind"] == "tree"
    (retry,) = [n for n in _walk(doc["tree"]) if n["type"] == "retry"]
    assert retry["attempts"] == 3
    assert "open" in _calls(retry)


def test_try_to_find_grounds_to_a_learned_find(
        capsys: pytest.CaptureFixture[str], tmp_path: Path) -> None:
    (tmp_path / "find.yaml").write_text(
        "name: find\nkind: skill\nparams: [{name: object, type: object}]\n"
        "description: search the home room by room until the object is found\n"
        "synonyms: [find, search the house for]\n"
        "tree: {type: sequence, children: [{type: action, name: look_for,"
        " args: {object: '{object}'}}]}\n", encoding="utf-8")
    doc = _say("try to find the phone", capsys, tmp_path)
    assert doc["kind"] == "tree", doc
    assert _calls(doc["tree"]) == ["find"]


def _walk(tree: dict) -> list[dict]:  # type: ignore[type-arg]
    return [tree] + [n for child in tree.get("children", []) for n in _walk(child)]


@pytest.mark.parametrize(("text", "room"), [
    ("look for the keys in the kitchen", "kitchen"),
    ("look for the remote in the bedroom", "bedroom"),
    ("scan the bathroom for the towel", "bathroom"),
])
def test_a_room_only_search_in_a_named_room_goes_there_first(
        text: str, room: str, capsys: pytest.CaptureFixture[str], tmp_path: Path) -> None:
    doc = _say(text, capsys, tmp_path)
    assert doc["kind"] == "tree", doc
    calls = _calls(doc["tree"])
    assert calls[-1] == "look_for" and "go_to" in calls
    gos = [n for n in _walk(doc["tree"]) if n.get("name") == "go_to"]
    assert gos[-1]["args"]["target"] == room
    # the search itself is for the thing, not the room
    (look,) = [n for n in _walk(doc["tree"]) if n.get("name") == "look_for"]
    assert room not in look["args"].values()
