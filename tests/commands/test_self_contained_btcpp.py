"""A BT.CPP file carries every tree it needs: export writes the skills a tree calls,
run and import read every BehaviorTree of a file, with SubTree ports from the model."""

from __future__ import annotations

import xml.etree.ElementTree as ET
from pathlib import Path

import pytest

from diagbt_tui.bt import spec as s
from diagbt_tui.bt.btcpp import read_btcpp
from diagbt_tui.cli import main
from diagbt_tui.memory.skill import Param, Skill
from diagbt_tui.memory.store import SkillStore

TWO_TREES = """<root BTCPP_format="4" main_tree_to_execute="Main">
  <BehaviorTree ID="Main">
    <Sequence>
      <SubTree ID="visit" place="kitchen"/>
      <say text="done"/>
    </Sequence>
  </BehaviorTree>
  <BehaviorTree ID="visit" _description="go somewhere and say so">
    <Sequence>
      <go_to target="{place}"/>
      <say text="here"/>
    </Sequence>
  </BehaviorTree>
  <TreeNodesModel>
    <SubTree ID="visit"><input_port name="place" type="place"/></SubTree>
  </TreeNodesModel>
</root>
"""


def test_run_uses_the_second_tree_of_the_file(tmp_path: Path,
                                              capsys: pytest.CaptureFixture[str]) -> None:
    path = tmp_path / "two.xml"
    path.write_text(TWO_TREES, encoding="utf-8")
    code = main(["run", str(path), "--skills", str(tmp_path / "empty"), "--json"])
    out = capsys.readouterr().out
    assert code == 0, out
    assert '"robot_room": "kitchen"' in out


def test_export_keeps_the_second_tree_of_the_file(tmp_path: Path,
                                                 capsys: pytest.CaptureFixture[str]) -> None:
    path = tmp_path / "two.xml"
    path.write_text(TWO_TREES, encoding="utf-8")
    assert main(["export", str(path), "-f", "btcpp", "--skills", str(tmp_path / "e")]) == 0
    trees = read_btcpp(capsys.readouterr().out)
    assert set(trees) == {"Main", "visit"}
    assert main(["export", str(path), "-f", "yaml", "--skills", str(tmp_path / "e")]) == 2
    assert "calls visit, defined in this file" in capsys.readouterr().err


def test_skills_import_reads_parameters_from_the_subtree_ports(
        tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    path = tmp_path / "two.xml"
    path.write_text(TWO_TREES.replace('<go_to target="{place}"/>', '<go_to target="hall"/>'),
                    encoding="utf-8")
    memory = tmp_path / "skills"
    assert main(["skills", "import", str(path), "--skills", str(memory)]) == 0, \
        capsys.readouterr().out
    visit = SkillStore(user_dir=memory)["visit"]
    assert visit.params == (Param("place", "place"),)  # declared, though no step uses it
    assert visit.description == "go somewhere and say so"


def test_export_writes_every_learned_skill_a_tree_calls(
        tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    memory = tmp_path / "skills"
    store = SkillStore(user_dir=memory)
    store.save(Skill("inner", "skill", params=(Param("object", "object"),),
                     tree=s.action("look_for", object="{object}"),
                     provenance={"source": "taught"}))
    store.save(Skill("outer", "skill", params=(Param("object", "object"),),
                     tree=s.sequence(s.action("go_to", target="kitchen"),
                                     s.subtree("inner", object="{object}")),
                     provenance={"source": "taught"}))
    path = tmp_path / "t.yaml"
    path.write_text("{type: subtree, name: outer, args: {object: keys}}\n")
    assert main(["export", str(path), "-f", "btcpp", "--skills", str(memory)]) == 0
    xml = capsys.readouterr().out
    assert set(read_btcpp(xml)) == {"MainTree", "outer", "inner"}
    root = ET.fromstring(xml)
    assert root.get("main_tree_to_execute") == "MainTree"
    ports = {e.get("ID"): [p.attrib for p in e] for e in root.findall("TreeNodesModel/SubTree")}
    assert ports == {"inner": [{"name": "object", "type": "object"}],
                     "outer": [{"name": "object", "type": "object"}]}


def test_a_loop_over_the_rooms_is_written_as_the_worlds_rooms(
        tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    from diagbt_tui.world.world import World

    path = tmp_path / "t.yaml"
    path.write_text("{type: for_each, over: rooms, children: "
                    "[{type: action, name: go_to, args: {target: '{item}'}}]}\n")
    assert main(["export", str(path), "-f", "btcpp"]) == 0
    loop = ET.fromstring(capsys.readouterr().out).find("BehaviorTree/LoopString")
    assert loop is not None
    assert loop.get("queue") == ";".join(World.load("apartment").members("rooms"))
    assert loop.get("value") == "{item}" and loop.get("_description") == "over: rooms"
