"""`diagbt export`, end to end: the issue's YAML becomes BT.CPP XML Groot2 can open,
the XML reads back to the same tree, and a bad file is one line with exit status 2."""

from __future__ import annotations

import subprocess
import sys
import xml.etree.ElementTree as ET
from pathlib import Path

import pytest

from diagbt_tui.bt import spec as s
from diagbt_tui.bt.btcpp import read_btcpp, read_main_tree
from diagbt_tui.bt.files import load_tree
from diagbt_tui.cli import main
from diagbt_tui.memory.skill import Param, Skill
from diagbt_tui.memory.store import SkillStore

#: The tree of issue 2, exactly as the issue writes it (one copy, shared by the tests).
EXAMPLE_TEXT = (Path(__file__).parents[1] / "bt" / "example_tree.yaml").read_text(encoding="utf-8")

DIAGBT = Path(sys.executable).with_name("diagbt")


@pytest.fixture
def tree_file(tmp_path: Path, monkeypatch: pytest.MonkeyPatch) -> Path:
    """The issue's tree, with the `find` skill it calls in the learned-skill folder."""
    memory = tmp_path / "skills"
    SkillStore(user_dir=memory).save(Skill(
        "find", "skill", params=(Param("object", "object"),), description="find a thing",
        tree=s.action("look_for", object="{object}"), provenance={"source": "taught"}))
    monkeypatch.setenv("DIAGBT_SKILLS", str(memory))
    path = tmp_path / "tree.yaml"
    path.write_text(EXAMPLE_TEXT, encoding="utf-8")
    return path


def test_a_tree_exports_to_btcpp_that_reads_back_equal(
    tree_file: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    assert main(["export", str(tree_file), "--format", "btcpp"]) == 0
    xml = capsys.readouterr().out
    root = ET.fromstring(xml)
    assert root.tag == "root" and root.get("BTCPP_format") == "4"
    assert root.get("main_tree_to_execute") == "MainTree"
    model = root.find("TreeNodesModel")
    assert model is not None
    listed = {(entry.tag, entry.get("ID")) for entry in model}
    assert listed == {("Action", "go_to"), ("Action", "open"), ("Action", "look_for"),
                      ("Action", "say"), ("Condition", "is_open"), ("SubTree", "find")}
    assert read_main_tree(xml) == load_tree(tree_file)
    assert read_btcpp(xml)["find"] == s.action("look_for", object="{object}")
    port = model.find("SubTree/input_port")
    assert port is not None and port.attrib == {"name": "object", "type": "object"}


def test_out_writes_the_file_and_its_suffix_picks_the_format(
    tree_file: Path, tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    out = tmp_path / "tree.xml"
    assert main(["export", str(tree_file), "--out", str(out)]) == 0
    assert capsys.readouterr().out == ""
    assert load_tree(out) == load_tree(tree_file)
    back = tmp_path / "back.yaml"
    assert main(["export", str(out), "-o", str(back)]) == 0
    assert back.read_text(encoding="utf-8") == EXAMPLE_TEXT
    assert sorted(p.name for p in tmp_path.iterdir()) == [
        "back.yaml", "skills", "tree.xml", "tree.yaml"]


@pytest.mark.parametrize(("fmt", "start"), [
    ("yaml", "type: sequence\n"), ("json", '{\n  "type": "sequence"'),
    ("dot", 'digraph "behavior_tree" {'), ("mermaid", "flowchart TD\n"),
    ("text", "→ sequence\n├── ? fallback\n│   ├── is_open(bedroom_door)?\n"),
])
def test_every_format_is_written_to_stdout(
    tree_file: Path, capsys: pytest.CaptureFixture[str], fmt: str, start: str
) -> None:
    assert main(["export", str(tree_file), "-f", fmt]) == 0
    assert capsys.readouterr().out.startswith(start)


def test_a_malformed_file_is_one_line_with_path_and_line(
    tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    bad = tmp_path / "bad.yaml"
    bad.write_text(EXAMPLE_TEXT.replace("{type: action, name: go_to, args: {target: bedroom}}",
                                         "{type: action, name: go_to, children: [{type: x}]}"))
    assert main(["export", str(bad), "--format", "btcpp"]) == 2
    captured = capsys.readouterr()
    assert captured.out == ""
    assert captured.err == f"diagbt: {bad}:7: tree.children[1].children[0]: unknown node type " \
                           "'x' (known: sequence, fallback, parallel, inverter, repeat, retry, " \
                           "timeout, force_success, action, condition, subtree, " \
                           "reactive_sequence, reactive_fallback, if_then_else, " \
                           "while_do_else, switch, delay, keep_running_until_failure, " \
                           "run_once, for_each, always_success, always_failure, sleep)\n"


def test_a_tree_btcpp_cannot_hold_is_one_line(
    tmp_path: Path, capsys: pytest.CaptureFixture[str], monkeypatch: pytest.MonkeyPatch
) -> None:
    memory = tmp_path / "skills"
    SkillStore(user_dir=memory).save(Skill(
        "tag", "skill", params=(Param("name", "text"),), tree=s.action("say", text="{name}"),
        provenance={"source": "taught"}))
    path = tmp_path / "t.json"
    path.write_text('{"type": "subtree", "name": "tag", "args": {"name": "kitchen"}}')
    assert main(["export", str(path), "-f", "btcpp", "--skills", str(memory)]) == 2
    err = capsys.readouterr().err
    assert err.count("\n") == 1 and "cannot write as btcpp" in err and "'name'" in err


def test_export_refuses_an_unknown_argument_with_the_message_run_gives(
    tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    path = tmp_path / "t.yaml"
    path.write_text("{type: action, name: go_to, args: {destination: kitchen}}\n")
    assert main(["run", str(path)]) == 2
    refused_by_run = capsys.readouterr().err
    assert main(["export", str(path), "-f", "btcpp"]) == 2
    refused_by_export = capsys.readouterr().err
    assert "go_to has no argument 'destination'" in refused_by_run
    assert refused_by_export == refused_by_run


@pytest.mark.slow
@pytest.mark.skipif(not DIAGBT.exists(), reason="the console script is not installed")
def test_the_installed_command_reports_a_missing_file_without_a_traceback(tmp_path: Path) -> None:
    missing = tmp_path / "nope.yaml"
    done = subprocess.run([str(DIAGBT), "export", str(missing)], capture_output=True,
                          text=True, timeout=120, check=False)
    assert done.returncode == 2
    assert done.stderr == f"diagbt: {missing}: no such file\n" and done.stdout == ""


@pytest.mark.parametrize("document", [
    # a learned skill's file ("tree: a node needs a type" before)
    "name: hide\nkind: skill\nparams: [{name: object, type: object}]\ntree:\n"
    "  type: sequence\n  children:\n  - {type: action, name: pick, args: {object: '{object}'}}\n"
    "  - {type: action, name: go_to, args: {target: bedroom}}\n",
    # what `diagbt say --json` prints
    '{"kind": "tree", "text": "I\'ll hide it.", "tree": {"type": "sequence", "children": ['
    '{"type": "action", "name": "pick", "args": {"object": "{object}"}}, '
    '{"type": "action", "name": "go_to", "args": {"target": "bedroom"}}]}, "parse_ms": 1.0}',
])
def test_a_document_that_holds_a_tree_exports_its_tree(
    tmp_path: Path, capsys: pytest.CaptureFixture[str], document: str
) -> None:
    path = tmp_path / "doc.yaml"
    path.write_text(document, encoding="utf-8")
    assert main(["export", str(path), "-f", "text"]) == 0
    assert capsys.readouterr().out == "→ sequence\n├── pick({object})\n└── go_to(bedroom)\n"


def test_an_error_in_a_skill_files_tree_names_its_line(
    tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    path = tmp_path / "hide.yaml"
    path.write_text("name: hide\nkind: skill\ntree:\n  type: sequence\n  children:\n"
                    "  - {type: condition, name: x, children: [{type: action, name: y}]}\n",
                    encoding="utf-8")
    assert main(["export", str(path)]) == 2
    assert f"{path}:6: tree.children[0]:" in capsys.readouterr().err
