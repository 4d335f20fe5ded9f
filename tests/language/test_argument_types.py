"""A skill's parameter type decides what can fill it: "open the tv" is refused the way
"switch on the bed" is, because open/close take a door or a container (their target's
type is the union door|container in skills/primitives.yaml)."""

from __future__ import annotations

import json
from pathlib import Path

import pytest

from diagbt_tui.cli import main
from diagbt_tui.language.entities import Entity, fits, kinds_of
from diagbt_tui.language.understand import Understander


def _say(text: str, capsys: pytest.CaptureFixture[str], tmp_path: Path) -> dict:  # type: ignore[type-arg]
    main(["say", text, "--json", "--skills", str(tmp_path)])
    (line,) = [ln for ln in capsys.readouterr().out.splitlines() if ln.strip()]
    return json.loads(line)  # type: ignore[no-any-return]


def _calls(tree: dict) -> list[tuple[str, dict]]:  # type: ignore[type-arg]
    own = [(tree["name"], tree.get("args", {}))] if tree["type"] == "action" else []
    return own + [c for child in tree.get("children", []) for c in _calls(child)]


@pytest.mark.parametrize("verb", ["open", "close"])
def test_the_tv_is_neither_a_door_nor_a_container(
        verb: str, capsys: pytest.CaptureFixture[str], tmp_path: Path) -> None:
    doc = _say(f"{verb} the tv", capsys, tmp_path)
    assert doc == {"kind": "error", "text": f"I can't {verb} the tv: that needs a door or "
                   "container. Say it again with the one you mean."}


def test_opening_the_tv_is_refused_like_switching_on_the_bed(
        capsys: pytest.CaptureFixture[str], tmp_path: Path) -> None:
    bed = _say("switch on the bed", capsys, tmp_path)
    tv = _say("open the tv", capsys, tmp_path)
    assert bed["kind"] == tv["kind"] == "error"
    assert bed["text"].startswith("I can't switch on the bed: that needs a device.")
    assert tv["text"].startswith("I can't open the tv: that needs a door or container.")
    assert bed["text"].split(". ", 1)[1] == tv["text"].split(". ", 1)[1]  # same advice


@pytest.mark.parametrize(("text", "target"), [("open the fridge", "fridge"),
                                              ("open the bedroom door", "bedroom_door"),
                                              ("open the microwave", "microwave")])
def test_doors_and_containers_still_open_and_close(
        text: str, target: str, capsys: pytest.CaptureFixture[str], tmp_path: Path) -> None:
    doc = _say(text, capsys, tmp_path)
    assert doc["kind"] == "tree"
    verb = text.split()[0]
    assert (verb, {"target": target}) in _calls(doc["tree"])


def test_the_understander_names_the_kinds_it_needs(understander: Understander) -> None:
    result = understander.understand("open the tv")
    assert result.kind == "question" and result.question_type == "missing_argument"
    assert result.problem is not None and result.problem.param_type == "door or container"


def test_a_union_type_takes_what_any_of_its_types_takes() -> None:
    door = Entity("front_door", "front door", "door", (), ("openable",))
    fridge = Entity("fridge", "fridge", "furniture", (), ("container", "device"))
    tv = Entity("tv", "tv", "furniture", (), ("device",))
    assert kinds_of("door|container") == kinds_of("door or container") == ("door", "container")
    assert [fits(e, "door or container") for e in (door, fridge, tv)] == [True, True, False]
    assert [fits(e, "door|container") for e in (door, fridge, tv)] == [True, True, False]
    assert fits(tv, "device") and not fits(tv, "door")
