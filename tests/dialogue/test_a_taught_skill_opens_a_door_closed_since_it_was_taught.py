"""A taught skill passes each door on its way in whatever state the door is when it runs:
taught while the bathroom door stood open, its file holds a guard for that door ("open
it if it is closed"), so `diagbt run` of it in a world where the door is shut opens it,
and so does its BT.CPP export ticked in BehaviorTree.CPP."""

from __future__ import annotations

import json
from pathlib import Path

import pytest
import yaml

from diagbt_tui.bt.canonical import to_dict
from diagbt_tui.bt.spec import subtree
from diagbt_tui.cli import main
from diagbt_tui.commands.replay import open_session
from diagbt_tui.commands.tree_files import write_self_contained
from diagbt_tui.language.encoder import MiniLMEncoder
from diagbt_tui.memory.store import SkillStore
from diagbt_tui.world.world import World
from tests.bt.btcpp_harness import run_in_btcpp
from tests.bt.differential import run_ours
from tests.bt.scripting import Script


def _taught_with_the_bathroom_door_open(skills: Path, encoder: MiniLMEncoder) -> None:
    session = open_session("apartment", 0, skills, encoder)
    session.say("go to the bathroom")
    for _ in range(600):
        if not session.busy:
            break
        session.step(0.1)
    assert session.facts()["doors"]["bathroom_door"] == "open"
    for text in ("let me teach you how to freshen up", "go to the bathroom sink",
                 "say all fresh", "done", "yes"):
        session.say(text)
    assert SkillStore(user_dir=skills).get("freshen_up") is not None


def test_a_taught_skill_opens_a_door_closed_since_it_was_taught(
        tmp_path: Path, encoder: MiniLMEncoder, capsys: pytest.CaptureFixture[str]) -> None:
    skills = tmp_path / "skills"
    _taught_with_the_bathroom_door_open(skills, encoder)
    call = tmp_path / "call.yaml"
    call.write_text(yaml.safe_dump(to_dict(subtree("freshen_up"))), encoding="utf-8")
    capsys.readouterr()
    main(["run", str(call), "--json", "--skills", str(skills), "--seed", "0"])
    ran = json.loads(capsys.readouterr().out.strip().splitlines()[-1])
    assert World.load("apartment", 0).facts()["doors"]["bathroom_door"] == "closed"
    assert ran["status"] == "SUCCESS", ran.get("failed")
    assert ran["world"]["doors"]["bathroom_door"] == "open"
    assert ran["world"]["robot_near"] == "bathroom_sink"


@pytest.mark.parametrize("door", ["open", "closed"])
def test_a_taught_skills_btcpp_export_opens_the_door_only_when_it_is_closed(
        tmp_path: Path, encoder: MiniLMEncoder, door: str) -> None:
    skills = tmp_path / "skills"
    _taught_with_the_bathroom_door_open(skills, encoder)
    store = SkillStore(user_dir=skills)
    freshen = store.get("freshen_up")
    assert freshen is not None
    call = subtree("freshen_up")
    xml = write_self_contained({"Main": call}, "Main", store.get, World.load("apartment"))
    runs = {"is_open(target=bathroom_door)": ["S" if door == "open" else "F"]}
    ours, theirs = Script(runs=dict(runs)), Script(runs=dict(runs))
    assert run_ours(call, {"freshen_up": freshen}, ours) == run_in_btcpp(xml, theirs) == "SUCCESS"
    assert ours.log == theirs.log
    opened = ("start", "open(target=bathroom_door)") in theirs.log
    assert opened == (door == "closed")
    assert theirs.log[-1] == ("start", "say(text=all fresh)")
