"""What is stored, printed and run is one tree: a taught "each room" is a for_each node
that `diagbt run` runs from the printed tree to the end `say --run` reaches, and the steps
the robot adds to a taught skill (a give's pick and drive) are in its file as repairs."""

from __future__ import annotations

import json
from pathlib import Path

import pytest
import yaml

from diagbt_tui.bt.canonical import from_dict as tree_from_dict
from diagbt_tui.bt.spec import Node
from diagbt_tui.cli import main
from diagbt_tui.commands.replay import open_session
from diagbt_tui.commands.tree_files import write_self_contained
from diagbt_tui.language.encoder import MiniLMEncoder
from diagbt_tui.memory.store import SkillStore
from diagbt_tui.world.world import World
from tests.bt.btcpp_harness import run_in_btcpp
from tests.bt.differential import run_ours
from tests.bt.scripting import Script


def _teach(skills: Path, encoder: MiniLMEncoder, *said: str) -> None:
    session = open_session("apartment", 0, skills, encoder)
    for text in said:
        session.say(text)


def _json(capsys: pytest.CaptureFixture[str]) -> dict:  # type: ignore[type-arg]
    return json.loads(capsys.readouterr().out.strip().splitlines()[-1])


def test_the_printed_find_tree_runs_to_the_end_say_run_reaches(
        tmp_path: Path, encoder: MiniLMEncoder, capsys: pytest.CaptureFixture[str]) -> None:
    skills = tmp_path / "skills"
    _teach(skills, encoder, "find my phone", "go to each room and look for it",
           "then pick it up", "done", "yes")
    stored = yaml.safe_load((skills / "find.yaml").read_text(encoding="utf-8"))["tree"]
    loop = stored["children"][0]
    assert loop["type"] == "for_each" and loop["over"] == "rooms"
    assert loop["stop_on"] == "success"
    main(["say", "find my phone", "--json", "--skills", str(skills)])
    printed = tmp_path / "find_my_phone.json"
    printed.write_text(json.dumps(_json(capsys)["tree"]), encoding="utf-8")
    main(["say", "find my phone", "--run", "--json", "--skills", str(skills), "--seed", "0"])
    said = _json(capsys)
    main(["run", str(printed), "--json", "--skills", str(skills), "--seed", "0"])
    ran = _json(capsys)
    assert said["status"] == ran["status"] == "SUCCESS", (said["said"], ran.get("failed"))
    assert ran["world"] == said["world"]
    assert said["world"]["holding"] == "phone"
    _visits_the_rooms_alike_in_btcpp(tree_from_dict(json.loads(printed.read_text())), skills)


def _visits_the_rooms_alike_in_btcpp(tree: Node, skills: Path) -> None:
    """The printed tree exported to BT.CPP XML drives to the rooms in the order our engine
    does, the phone found in the bedroom (every look before it fails)."""
    store = SkillStore(user_dir=skills)
    find = store.get("find")
    assert find is not None
    rooms = list(World.load("apartment").members("rooms"))
    looks = ["F"] * rooms.index("bedroom") + ["S"]
    xml = write_self_contained({"Main": tree}, "Main", {"find": find}.get, World.load("apartment"))
    ours, theirs = (Script(runs={"look_for(object=phone)": list(looks)}) for _ in "ab")
    assert run_ours(tree, {"find": find}, ours) == run_in_btcpp(xml, theirs) == "SUCCESS"
    drives = [[c for k, c in log if k == "start" and c.startswith("go_to")]
              for log in (ours.log, theirs.log)]
    assert drives[0] == drives[1]
    visited = [c for c in drives[0] if c[len("go_to(target="):-1] in rooms]
    assert visited == [f"go_to(target={r})" for r in rooms[: rooms.index("bedroom") + 1]]


def test_a_taught_skills_file_holds_the_steps_the_robot_adds(
        tmp_path: Path, encoder: MiniLMEncoder) -> None:
    skills = tmp_path / "skills"
    _teach(skills, encoder, "make coffee", "yes", "switch on the microwave", "bring me the cup",
           "done", "yes")
    tree = yaml.safe_load((skills / "make_coffee.yaml").read_text(encoding="utf-8"))["tree"]
    steps = [(c["name"], c["args"], c.get("repair", "")) for c in tree["children"]]
    assert [(n, a) for n, a, _ in steps] == [
        ("go_to", {"target": "microwave"}), ("switch_on", {"target": "microwave"}),
        ("go_to", {"target": "cup"}), ("pick", {"object": "cup"}), ("go_to", {"target": "user"}),
        ("give", {"object": "cup"})]
    assert [bool(r) for _, _, r in steps] == [True, False, True, True, True, False]
    assert steps[3][2] == "to have the cup in hand"
