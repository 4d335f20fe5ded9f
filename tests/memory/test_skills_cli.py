"""`diagbt skills ...` end to end through diagbt_tui.cli.main, on tmp memory folders."""

from __future__ import annotations

import io
import json
import xml.etree.ElementTree as ET
from pathlib import Path

import pytest
from memory_samples import fetch_skill, find_skill

from diagbt_tui.bt.btcpp import read_btcpp
from diagbt_tui.cli import main
from diagbt_tui.memory.store import SkillStore

FIND_AND_FETCH_XML = """\
<root BTCPP_format="4" main_tree_to_execute="fetch_it">
  <BehaviorTree ID="search">
    <Fallback>
      <is_visible object="{thing}"/>
      <Sequence>
        <go_to target="{where}"/>
        <look_for object="{thing}"/>
      </Sequence>
    </Fallback>
  </BehaviorTree>
  <BehaviorTree ID="fetch_it">
    <Sequence>
      <SubTree ID="search" thing="{thing}" where="kitchen"/>
      <pick object="{thing}"/>
      <say text="I have the {thing}"/>
    </Sequence>
  </BehaviorTree>
</root>
"""


def run(capsys: pytest.CaptureFixture[str], *argv: str) -> tuple[int, str, str]:
    code = main(["skills", *argv])
    out, err = capsys.readouterr()
    return code, out, err


@pytest.fixture
def memory(tmp_path: Path) -> Path:
    folder = tmp_path / "memory"
    store = SkillStore(user_dir=folder)
    store.save(find_skill())
    store.save(fetch_skill())
    return folder


def test_list_shows_shipped_and_learned(capsys: pytest.CaptureFixture[str], memory: Path) -> None:
    code, out, _ = run(capsys, "list", "--skills", str(memory))
    assert code == 0
    assert "go_to" in out and "find" in out and "taught on" in out
    code, out, _ = run(capsys, "--skills", str(memory), "list", "--json")
    rows = {r["name"]: r for r in json.loads(out)}
    assert rows["fetch"]["kind"] == "skill" and rows["fetch"]["source"] == "taught"
    assert rows["go_to"]["params"] == [{"name": "target", "type": "place"}]
    assert rows["find"]["path"] == str(memory / "find.yaml")


def test_the_memory_folder_comes_from_the_environment(
    capsys: pytest.CaptureFixture[str], memory: Path, monkeypatch: pytest.MonkeyPatch
) -> None:
    monkeypatch.setenv("DIAGBT_SKILLS", str(memory))
    _, out, _ = run(capsys, "list", "--json")
    assert "fetch" in {r["name"] for r in json.loads(out)}


def test_show_prints_yaml_and_a_text_tree(capsys: pytest.CaptureFixture[str], memory: Path) -> None:
    code, out, _ = run(capsys, "show", "fetch", "--skills", str(memory))
    assert code == 0
    assert "name: fetch" in out and "version: 1" in out
    assert "find({object})" in out and "pick({object})" in out  # the text tree
    code, out, _ = run(capsys, "show", "go_to", "--skills", str(memory), "--json")
    assert json.loads(out)["kind"] == "action"


def test_errors_are_one_line_and_exit_2(capsys: pytest.CaptureFixture[str], memory: Path) -> None:
    code, out, err = run(capsys, "show", "fnd", "--skills", str(memory))
    assert code == 2 and err == "diagbt: no skill called 'fnd' (did you mean find?)\n"
    code, _, err = run(capsys, "rm", "go_to", "--skills", str(memory))
    assert code == 2 and err.count("\n") == 1 and "shipped" in err
    code, _, err = run(capsys, "import", str(memory / "nope.yaml"), "--skills", str(memory))
    assert code == 2 and err.count("\n") == 1 and "no such file" in err


def test_rm_asks_when_another_skill_uses_it(
    capsys: pytest.CaptureFixture[str], memory: Path, monkeypatch: pytest.MonkeyPatch
) -> None:
    monkeypatch.setattr("sys.stdin", io.StringIO("n\n"))
    code, out, _ = run(capsys, "rm", "find", "--skills", str(memory))
    assert code == 1 and "find is used by fetch. Remove it anyway? [y/N]" in out
    assert (memory / "find.yaml").exists()
    monkeypatch.setattr("sys.stdin", io.StringIO(""))  # no answer (EOF) means no
    assert run(capsys, "rm", "find", "--skills", str(memory))[0] == 1
    monkeypatch.setattr("sys.stdin", io.StringIO("y\n"))
    code, out, _ = run(capsys, "rm", "find", "--skills", str(memory))
    assert code == 0 and "removed find" in out and not (memory / "find.yaml").exists()
    code, out, _ = run(capsys, "rm", "fetch", "--skills", str(memory))  # unused: no question
    assert code == 0 and "[y/N]" not in out


def test_rm_yes_does_not_ask(capsys: pytest.CaptureFixture[str], memory: Path) -> None:
    code, out, _ = run(capsys, "rm", "find", "--yes", "--skills", str(memory))
    assert code == 0 and "[y/N]" not in out and not (memory / "find.yaml").exists()


def test_import_btcpp_makes_each_tree_a_skill_with_typed_parameters(
    capsys: pytest.CaptureFixture[str], tmp_path: Path
) -> None:
    folder = tmp_path / "mem"
    source = tmp_path / "trees.xml"
    source.write_text(FIND_AND_FETCH_XML, encoding="utf-8")
    code, out, err = run(capsys, "import", str(source), "--skills", str(folder))
    assert code == 0, err
    store = SkillStore(user_dir=folder)
    search, fetch = store["search"], store["fetch_it"]
    assert [(p.name, p.type) for p in search.params] == [("thing", "object"), ("where", "place")]
    assert [(p.name, p.type) for p in fetch.params] == [("thing", "object")]
    assert fetch.provenance["source"] == "imported" and fetch.provenance["file"] == "trees.xml"
    tree = store.expand("fetch_it", {"thing": "keys"})
    assert tree.children[2].arg("text") == "I have the keys"
    # importing again is refused unless --replace, which makes a new version
    code, _, err = run(capsys, "import", str(source), "--skills", str(folder))
    assert code == 2 and "already exists; use --replace" in err
    assert run(capsys, "import", str(source), "--replace", "--skills", str(folder))[0] == 0
    assert SkillStore(user_dir=folder)["search"].version == 2


def test_import_btcpp_with_unknown_nodes_lists_them(
    capsys: pytest.CaptureFixture[str], tmp_path: Path
) -> None:
    source = tmp_path / "bad.xml"
    source.write_text('<root BTCPP_format="4"><BehaviorTree ID="x"><Sequence><fly/><teleport/>'
                      "</Sequence></BehaviorTree></root>", encoding="utf-8")
    code, _, err = run(capsys, "import", str(source), "--skills", str(tmp_path / "m"))
    assert code == 2 and "fly, teleport" in err and err.count("\n") == 1
    assert not (tmp_path / "m").exists() or not list((tmp_path / "m").glob("*.yaml"))


def test_export_btcpp_is_one_groot_file_with_every_node_modelled(
    capsys: pytest.CaptureFixture[str], memory: Path, tmp_path: Path
) -> None:
    out_file = tmp_path / "skills.xml"
    code, out, _ = run(capsys, "export", "--out", str(out_file), "--skills", str(memory))
    assert code == 0 and "wrote 2 skills" in out
    text = out_file.read_text(encoding="utf-8")
    root = ET.fromstring(text)
    assert root.get("BTCPP_format") == "4"
    assert {t.get("ID") for t in root.findall("BehaviorTree")} == {"fetch", "find"}
    model = root.find("TreeNodesModel")
    assert model is not None
    entries = {(e.tag, e.get("ID")): [p.get("name") for p in e.findall("input_port")]
               for e in model}
    assert entries[("SubTree", "find")] == ["object"]
    assert entries[("Action", "go_to")] == ["target"]
    assert entries[("Condition", "is_visible")] == ["object"]
    assert ("Action", "switch_on") in entries  # every primitive, used or not
    store = SkillStore(user_dir=memory)
    assert read_btcpp(text, str(out_file)) == {"fetch": store["fetch"].tree,
                                               "find": store["find"].tree}


def test_export_then_import_round_trips(
    capsys: pytest.CaptureFixture[str], memory: Path, tmp_path: Path
) -> None:
    for fmt in ("btcpp", "yaml"):
        exported = tmp_path / f"all.{'xml' if fmt == 'btcpp' else 'yaml'}"
        assert run(capsys, "export", "--format", fmt, "--out", str(exported),
                   "--skills", str(memory))[0] == 0
        other = tmp_path / f"other-{fmt}"
        code, _, err = run(capsys, "import", str(exported), "--skills", str(other))
        assert code == 0, err
        a, b = SkillStore(user_dir=memory), SkillStore(user_dir=other)
        for name in ("find", "fetch"):
            assert b[name].tree == a[name].tree and b[name].params == a[name].params
            assert b[name].provenance["source"] == "imported"


def test_export_dot_and_mermaid_draw_every_learned_tree(
    capsys: pytest.CaptureFixture[str], memory: Path
) -> None:
    _, dot, _ = run(capsys, "export", "--format", "dot", "--skills", str(memory))
    assert dot.startswith("digraph skills {") and dot.count("subgraph cluster_") == 2
    assert 'label="fetch(object: object)"' in dot
    _, mermaid, _ = run(capsys, "export", "--format", "mermaid", "--skills", str(memory))
    assert mermaid.startswith("flowchart TD") and mermaid.count("  end\n") == 2


def test_export_with_nothing_learned_says_so(
    capsys: pytest.CaptureFixture[str], tmp_path: Path
) -> None:
    code, _, err = run(capsys, "export", "--skills", str(tmp_path / "empty"))
    assert code == 2 and "no learned skills to export" in err


def test_graph_prints_uses_and_users(capsys: pytest.CaptureFixture[str], memory: Path) -> None:
    code, out, _ = run(capsys, "graph", "--skills", str(memory))
    assert code == 0
    assert "fetch(object: object)  [skill, taught]\n  uses: find, pick" in out
    assert "used by: fetch" in out
    _, dot, _ = run(capsys, "graph", "--format", "dot", "--skills", str(memory))
    assert '"skill:fetch" -> "skill:find"' in dot


def test_a_corrupt_file_is_reported_and_left_alone(
    capsys: pytest.CaptureFixture[str], memory: Path
) -> None:
    broken = memory / "broken.yaml"
    broken.write_text("name: broken\nkind: skill\ntree: {type: sequence}\n", encoding="utf-8")
    before = broken.read_bytes()
    code, out, err = run(capsys, "list", "--skills", str(memory))
    assert code == 0 and "fetch" in out
    assert f"skipped {broken}:3: skill 'broken': bad tree: a sequence needs at least one" in err
    run(capsys, "rm", "find", "--yes", "--skills", str(memory))
    assert broken.read_bytes() == before


def test_import_refuses_calls_nobody_provides(
    capsys: pytest.CaptureFixture[str], tmp_path: Path
) -> None:
    source = tmp_path / "fly.xml"
    source.write_text('<root BTCPP_format="4"><BehaviorTree ID="soar"><Sequence>'
                      '<fly height="{h}"/><say text="wheee"/></Sequence></BehaviorTree>'
                      '<TreeNodesModel><Action ID="fly"><input_port name="height"/></Action>'
                      "</TreeNodesModel></root>", encoding="utf-8")
    code, out, err = run(capsys, "import", str(source), "--skills", str(tmp_path / "m"))
    # refused, not saved to be skipped at every start: "calls fly, which no ... provides"
    assert code == 2 and "imported" not in out
    assert err == ("diagbt: soar: step 0.0: calls fly, which no primitive or learned skill "
                   "provides\n")
    assert not list((tmp_path / "m").glob("*.yaml"))


def test_list_says_when_and_where_a_skill_was_taught(
    capsys: pytest.CaptureFixture[str], tmp_path: Path
) -> None:
    import dataclasses

    from diagbt_tui.memory.store import taught_provenance

    folder = tmp_path / "m"
    skill = dataclasses.replace(find_skill(), provenance=taught_provenance("/x/fig6.yaml"))
    SkillStore(user_dir=folder).save(skill)
    _, out, _ = run(capsys, "list", "--skills", str(folder))
    assert "in fig6.yaml" in out and "taught on" in out


def test_an_import_that_cannot_be_saved_whole_saves_nothing(
    capsys: pytest.CaptureFixture[str], tmp_path: Path
) -> None:
    source = tmp_path / "loop.yaml"
    source.write_text("skills:\n"
                      "  - {name: ping, kind: skill, tree: {type: subtree, name: pong}}\n"
                      "  - {name: pong, kind: skill, tree: {type: subtree, name: ping}}\n",
                      encoding="utf-8")
    memory = tmp_path / "m"
    code, out, err = run(capsys, "import", str(source), "--skills", str(memory))
    assert code == 2 and "would call itself" in err
    assert "imported" not in out
    assert not list(memory.glob("*.yaml"))


def test_an_import_beside_an_unreadable_file_of_that_name_saves_nothing(
    capsys: pytest.CaptureFixture[str], tmp_path: Path
) -> None:
    memory = tmp_path / "m"
    memory.mkdir()
    broken = memory / "pong.yaml"
    broken.write_text("name: pong\n  tree: [\n", encoding="utf-8")
    source = tmp_path / "two.yaml"
    say = "tree: {type: action, name: say, args: {text: hi}}"
    source.write_text(f"skills:\n  - {{name: ping, kind: skill, {say}}}\n"
                      f"  - {{name: pong, kind: skill, {say}}}\n", encoding="utf-8")
    code, _, err = run(capsys, "import", str(source), "--skills", str(memory))
    assert code == 2 and f"{broken}:2" in err
    assert sorted(p.name for p in memory.glob("*.yaml")) == ["pong.yaml"]


def test_a_skill_calling_what_nobody_has_is_said_by_list_and_check(
    capsys: pytest.CaptureFixture[str], memory: Path
) -> None:
    tidy = memory / "tidy.yaml"
    tidy.write_text("name: tidy\nkind: skill\ntree:\n  type: sequence\n  children:\n"
                    "    - {type: subtree, name: fetch, args: {object: sock}}\n"
                    "    - {type: action, name: vacuum}\n", encoding="utf-8")
    before = tidy.read_bytes()
    said = f"skipped {tidy}:7: skill 'tidy': calls vacuum, which no primitive or learned skill"
    code, out, err = run(capsys, "list", "--skills", str(memory))
    assert code == 0 and "fetch" in out and "tidy" not in out and said in err
    code, out, err = run(capsys, "check", "--skills", str(memory))
    assert code == 1 and err == ""
    assert out.splitlines()[0].startswith(said)
    assert out.splitlines()[-1] == f"2 learned skills in {memory}, 1 skipped"
    code, _, err = run(capsys, "show", "tidy", "--skills", str(memory))
    assert code == 2 and "tidy was skipped when the memory was read: " in err
    assert tidy.read_bytes() == before
    tidy.unlink()
    code, out, _ = run(capsys, "check", "--skills", str(memory))
    assert code == 0 and out == f"2 learned skills in {memory}, 0 skipped\n"


def test_check_json_gives_each_skipped_file_for_tools(
    capsys: pytest.CaptureFixture[str], memory: Path
) -> None:
    tidy = memory / "tidy.yaml"  # `list --json` says nothing of it: its shape is kept
    tidy.write_text("name: tidy\nkind: skill\ntree: {type: action, name: vacuum}\n",
                    encoding="utf-8")
    code, out, _ = run(capsys, "check", "--json", "--skills", str(memory))
    assert code == 1 and json.loads(out) == {
        "folder": str(memory), "learned": 2,
        "skipped": [{"path": str(tidy), "line": 3, "message": "skill 'tidy': calls vacuum, "
                     "which no primitive or learned skill provides"}]}
    tidy.unlink()
    code, out, _ = run(capsys, "check", "--json", "--skills", str(memory))
    assert code == 0 and json.loads(out)["skipped"] == []


def test_a_skill_left_calling_a_removed_one_can_still_be_removed(
    capsys: pytest.CaptureFixture[str], memory: Path
) -> None:
    assert run(capsys, "rm", "find", "--yes", "--skills", str(memory))[0] == 0
    code, out, err = run(capsys, "list", "--skills", str(memory))
    assert "calls find, which no primitive or learned skill provides" in err
    code, out, _ = run(capsys, "rm", "fetch", "--skills", str(memory))
    assert code == 0 and "removed fetch" in out and not (memory / "fetch.yaml").exists()


@pytest.mark.parametrize(("name", "data", "words"), [
    ("cafe.xml", b'<root><BehaviorTree ID="caf\xe9"><say text="x"/></BehaviorTree></root>',
     ":1: is not UTF-8 text (byte 27)"),  # a message, no internal error
    ("two words.xml", b'<root><BehaviorTree ID="a b"><say text="x"/></BehaviorTree></root>',
     ": 'a b' cannot be a skill name (letters, digits, _ -); rename the tree"),
    ("folder.yaml", None, ": is a directory, not a file"),  # not "no such file"
    ("long.yaml", ("skills:\n  - {name: " + "w" * 150 + ", kind: skill, tree: {type: action, "
                   "name: say, args: {text: x}}}\n").encode(),
     f":2: skill '{'w' * 150}': the name has 150 characters; at most 100"),
    ("long.xml",
     b'<root><BehaviorTree ID="' + b"w" * 150 + b'"><say text="x"/></BehaviorTree></root>',
     f": {'w' * 24}...: the name has 150 characters; at most 100; rename the tree"),
])
def test_an_import_of_an_unusable_file_is_one_line_and_saves_nothing(
    capsys: pytest.CaptureFixture[str], tmp_path: Path, name: str, data: bytes | None,
    words: str
) -> None:
    source = tmp_path / name
    if data is None:
        source.mkdir()
    else:
        source.write_bytes(data)
    code, out, err = run(capsys, "import", str(source), "--skills", str(tmp_path / "m"))
    assert code == 2 and out == "" and err == f"diagbt: {source}{words}\n"
    assert not (tmp_path / "m").exists() or not list((tmp_path / "m").iterdir())


def test_an_import_whose_skill_calls_another_of_it_wrongly_saves_nothing(
    capsys: pytest.CaptureFixture[str], tmp_path: Path
) -> None:
    source = tmp_path / "two.yaml"
    source.write_text(
        "skills:\n"
        "  - {name: hide, kind: skill, tree: {type: subtree, name: stash, args: {thing: a}}}\n"
        "  - name: stash\n    kind: skill\n    params: [{name: object, type: object}]\n"
        "    tree: {type: action, name: pick, args: {object: '{object}'}}\n", encoding="utf-8")
    memory = tmp_path / "m"
    code, out, err = run(capsys, "import", str(source), "--skills", str(memory))
    # nothing saved: saved, hide would be skipped at every start
    assert code == 2 and out == "" and err == (
        "diagbt: hide: step 0: stash has no argument 'thing' (it takes object)\n")
    assert not memory.exists() or not list(memory.glob("*.yaml"))


def test_a_name_with_control_characters_is_said_on_one_line_without_terminal_codes(
    capsys: pytest.CaptureFixture[str], tmp_path: Path
) -> None:
    memory = tmp_path / "m"
    memory.mkdir()
    (memory / "a\nb.yaml").write_text("name: a\n", encoding="utf-8")
    (memory / "c.yaml").write_text('name: c\nkind: skill\ntree: {type: action, name: "say'
                                   '\\nhi\\u001b[31m"}\n', encoding="utf-8")
    code, out, _ = run(capsys, "check", "--skills", str(memory))
    assert code == 1 and "\x1b" not in out and out.splitlines() == [
        f"skipped {memory}/a\\nb.yaml:1: learned skill 'a' has no tree (kind: skill)",
        f"skipped {memory / 'c.yaml'}:3: skill 'c': calls say\\nhi\\x1b[31m, which no "
        "primitive or learned skill provides",
        f"0 learned skills in {memory}, 2 skipped"]
