"""The `means:` declarations of primitives: read into Semantics, wrong ones reported."""

from __future__ import annotations

from pathlib import Path

import pytest

from diagbt_tui.errors import DiagbtError
from diagbt_tui.memory.semantics import Check, Meanings, Ref, parse_semantics
from diagbt_tui.memory.skillfile import read_skill_file
from diagbt_tui.memory.store import SkillStore


def test_every_shipped_primitive_with_a_place_declares_what_it_means(tmp_path: Path) -> None:
    meanings = Meanings.of(SkillStore(user_dir=tmp_path).all())
    assert meanings.drive_to("kitchen").name == "go_to"
    assert meanings.take("cup").arg_map == {"object": "cup"}
    assert meanings.setting("open", "fridge").name == "open"
    assert meanings.of_step("charge").near == Ref(role="dock")
    assert meanings.checking(Check.STATE, "on") == "is_on"
    assert meanings.of_step("give").puts == ("object", Ref(role="user"))


def test_a_declaration_round_trips_through_its_yaml_form() -> None:
    data = {"needs": {"near": "target", "free_hand": True}, "sets": {"target": "watered"},
            "says": "target"}
    means = parse_semantics(data, ["target"], "water")
    assert means.to_dict() == data
    assert parse_semantics(means.to_dict(), ["target"], "water") == means


@pytest.mark.parametrize(("data", "says"), [
    ({"needs": {"near": "thing"}}, "'near' must name a parameter"),
    ({"sets": {"target": True}}, "quote \"on\""),
    ({"opens": "target"}, "unknown key 'opens'"),
    ({"needs": {"close": "target"}}, "unknown need 'close'"),
    ({"checks": {"colour": "target"}}, "unknown test 'colour'"),
    ({"needs": {"near": {"room": "dock"}}}, "{role: CATEGORY}"),
])
def test_a_wrong_declaration_names_what_is_wrong(data: dict, says: str) -> None:
    with pytest.raises(DiagbtError, match="skill 'x': means") as err:
        parse_semantics(data, ["target"], "x")
    assert says in str(err.value)


def test_a_wrong_declaration_in_a_file_is_reported_with_its_line(tmp_path: Path) -> None:
    path = tmp_path / "pack.yaml"
    path.write_text("skills:\n  - name: water\n    kind: action\n"
                    "    params: [{name: target, type: any}]\n"
                    "    means: {sets: {plant: wet}}\n")
    result = read_skill_file(path)
    assert not result.skills
    assert result.problems[0].line == 5
    assert "'sets' must name a parameter" in str(result.problems[0])
