"""`diagbt run TREE_FILE`: the JSON of issue 3, its exit codes, the time limit, and the
same facts byte for byte from two separate processes with the same seed."""

from __future__ import annotations

import json
import os
import subprocess
import sys
from pathlib import Path

import pytest

from diagbt_tui.cli import main

WORLD_KEYS = {"robot_room", "robot_near", "holding", "battery", "objects", "doors",
              "devices", "containers", "known", "last_seen", "contents", "temperature", "clean",
              "plants"}
OBJECTS = {"red_mug", "cup", "bowl", "blue_mug", "spoon", "plate", "pot", "apple", "book",
           "remote", "pillow", "keys", "towel", "phone"}

SERVE = """type: sequence
children:
  - {type: action, name: go_to, args: {target: counter}}
  - {type: action, name: pick, args: {object: bowl}}
  - {type: action, name: go_to, args: {target: me}}
  - {type: action, name: give, args: {object: bowl}}
  - {type: action, name: go_to, args: {target: kitchen_table}}
  - {type: action, name: pick, args: {object: spoon}}
  - {type: action, name: go_to, args: {target: living_room}}
  - {type: action, name: place, args: {object: spoon, target: living_room}}
  - {type: action, name: go_to, args: {target: shelf}}
  - {type: action, name: pick, args: {object: book}}
"""


def write(tmp_path: Path, text: str, name: str = "tree.yaml") -> Path:
    path = tmp_path / name
    path.write_text(text, encoding="utf-8")
    return path


def run_json(capsys: pytest.CaptureFixture[str], *argv: str) -> tuple[int, dict]:  # type: ignore[type-arg]
    code = main(["run", *argv, "--json"])
    return code, json.loads(capsys.readouterr().out)


def test_the_json_has_exactly_four_keys_and_says_where_each_object_is(
    tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    code, doc = run_json(capsys, str(write(tmp_path, SERVE)))
    assert code == 0
    assert list(doc) == ["status", "sim_seconds", "failed", "world"]
    assert doc["status"] == "SUCCESS" and doc["failed"] is None
    world = doc["world"]
    assert set(world) == WORLD_KEYS and set(world["objects"]) >= OBJECTS
    assert world["holding"] == "book" and world["robot_near"] == "shelf"
    assert world["robot_room"] == "living_room" and 0 < world["battery"] < 100
    where = world["objects"]
    assert where["book"] == "robot"  # held
    assert where["bowl"] == "user"  # given
    assert where["spoon"] == "living_room"  # on the floor of a room
    assert where["apple"] == "fridge" and where["phone"] == "bed" and where["cup"] == "counter"
    assert world["doors"] == {"kitchen_door": "open", "living_room_door": "open",
                              "bedroom_door": "closed", "bathroom_door": "closed"}
    assert world["devices"] == {"stove": "off", "microwave": "off", "tv": "off", "lamp": "off",
                                "console": "off", "kettle": "off"}
    assert world["containers"] == {"fridge": "closed", "microwave": "closed",
                                   "wardrobe": "closed", "bathroom_cabinet": "closed",
                                   "pantry": "closed", "drawer": "closed", "freezer": "closed"}
    assert world["known"]["phone"] is False
    assert all(world["known"][o] for o in OBJECTS - {"phone"})


def test_a_failure_names_the_failed_node_and_its_feedback_and_exits_1(
    tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    tree = write(tmp_path, "{type: action, name: go_to, args: {target: phone}}\n")
    code, doc = run_json(capsys, str(tree))
    assert code == 1 and doc["status"] == "FAILURE"
    assert doc["failed"] == {"id": "0", "node": "go_to(target=phone)",
                             "feedback": "I don't know where the phone is"}


def test_the_time_limit_stops_a_running_tree_and_exits_3(
    tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    tree = write(tmp_path, "{type: action, name: wait, args: {seconds: 100}}\n")
    code, doc = run_json(capsys, str(tree), "--max-sim-seconds", "5")
    assert code == 3 and doc["status"] == "RUNNING" and doc["sim_seconds"] == 5.0


@pytest.mark.parametrize(("text", "argv", "message"), [
    ("{type: action, name: fly, args: {to: moon}}\n", [], "tree.yaml:1: unknown node(s): fly"),
    ("type: sequence\nchildren:\n  - {type: action, name: wait}\n  - {type: action, name: fly}\n",
     [], "tree.yaml:4: unknown node(s): fly (line 4)"),
    ("{type: action, name: go_to\n", [], "tree.yaml:2: not valid YAML"),
    ("{type: action, name: wait}\n", ["--max-sim-seconds", "0"], "must be a positive number"),
    ("{type: action, name: wait}\n", ["--max-sim-seconds", "nan"], "must be a positive number"),
    ("{type: action, name: wait}\n", ["--max-sim-seconds", "inf"], "must be a positive number"),
    # a step whose arguments do not fit its skill is refused before anything runs, with
    # its line: go_to(destination=kitchen) does not drive, wait(seconds=soon) does not wait
    ("type: sequence\nchildren:\n  - {type: action, name: go_to, args: {target: kitchen}}\n"
     "  - {type: action, name: pick}\n", [], "tree.yaml:4: pick needs 'object' (it takes object)"),
    ("{type: action, name: go_to, args: {destination: kitchen}}\n", [],
     "tree.yaml:1: go_to has no argument 'destination' (it takes target)"),
    ("{type: action, name: go_to, args: {target: kitchen, speed: 3}}\n", [],
     "go_to has no argument 'speed'"),
    ("type: sequence\nchildren:\n  - {type: action, name: wait, args: {seconds: soon}}\n", [],
     "tree.yaml:3: wait: seconds must be a number, got 'soon'"),
    ("name: hide\nkind: skill\nparams: [{name: object, type: object}]\ntree:\n"
     "  type: sequence\n  children:\n  - {type: action, name: pick, args: {object: '{object}'}}\n",
     [], "tree.yaml:7: pick: {object} is a skill's parameter, not a value here"),
])
def test_bad_input_is_one_line_and_exit_2(
    tmp_path: Path, capsys: pytest.CaptureFixture[str], text: str, argv: list[str],
    message: str,
) -> None:
    assert main(["run", str(write(tmp_path, text)), *argv]) == 2
    captured = capsys.readouterr()
    assert captured.out == "" and message in captured.err
    assert len(captured.err.strip().splitlines()) == 1 and "Traceback" not in captured.err


@pytest.mark.slow
def test_the_same_seed_gives_byte_identical_facts_in_two_processes(tmp_path: Path) -> None:
    tree = write(tmp_path, SERVE)
    env = {**os.environ, "PYTHONHASHSEED": "random"}
    outs = [
        subprocess.run([sys.executable, "-m", "diagbt_tui", "run", str(tree), "--json",
                        "--seed", "7"], capture_output=True, check=True, env=env).stdout
        for _ in range(2)
    ]
    assert outs[0] == outs[1] and json.loads(outs[0])["status"] == "SUCCESS"


def test_the_readme_tree_goes_around_the_box_into_the_bedroom(
    tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    readme = (Path(__file__).parents[2] / "README.md").read_text(encoding="utf-8")
    block = readme.split("```yaml\n", 1)[1].split("```", 1)[0]
    code, doc = run_json(capsys, str(write(tmp_path, block)))
    assert code == 0 and doc["world"]["robot_room"] == "bedroom"
    assert doc["world"]["doors"]["bedroom_door"] == "open"
    assert f"SUCCESS after {doc['sim_seconds']:g} simulated seconds" in readme


def test_a_btcpp_file_may_use_the_primitives_without_declaring_them(
    tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    tree = write(tmp_path, '<root BTCPP_format="4"><BehaviorTree ID="MainTree">'
                 '<go_to target="kitchen"/></BehaviorTree></root>', "tree.xml")
    code, doc = run_json(capsys, str(tree))  # go_to is a primitive, known undeclared
    assert code == 0 and doc["world"]["robot_room"] == "kitchen"


def test_skills_picks_the_folder_a_subtree_comes_from(
    tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    skills = tmp_path / "skills"
    skills.mkdir()
    (skills / "fetch_keys.yaml").write_text(
        "name: fetch_keys\nkind: skill\ndescription: get the keys\ntree:\n  type: sequence\n"
        "  children:\n  - {type: action, name: go_to, args: {target: keys}}\n"
        "  - {type: action, name: pick, args: {object: keys}}\n", encoding="utf-8")
    tree = write(tmp_path, "{type: subtree, name: fetch_keys}\n")
    code, doc = run_json(capsys, str(tree), "--skills", str(skills))
    assert code == 0 and doc["world"]["holding"] == "keys"


def test_a_subtree_whose_skill_file_was_skipped_says_why(
    tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    skills = tmp_path / "skills"
    skills.mkdir()
    (skills / "tidy.yaml").write_text("name: tidy\nkind: skill\ntree:\n  type: sequence\n"
                                      "  children:\n  - {type: action, name: vacuum}\n",
                                      encoding="utf-8")
    tree = write(tmp_path, "{type: subtree, name: tidy}\n")
    code = main(["run", str(tree), "--skills", str(skills)])
    err = capsys.readouterr().err
    said = f"{skills / 'tidy.yaml'}:6: skill 'tidy': calls vacuum, which no primitive"
    assert code == 2 and f"diagbt: warning: skipped {said}" in err
    assert (f"diagbt: {tree}:1: unknown node(s): tidy (line 1); tidy was skipped when the "
            f"memory was read: {said}") in err  # why it is unknown, not "no such skill"
