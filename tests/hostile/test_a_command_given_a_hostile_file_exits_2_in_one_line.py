"""`diagbt` commands, each in its own process with a deadline, on hostile paths.

A pipe named on the command line blocked run, export, replay and say --file for ever;
/dev/zero grew past 3.5 GB; `--out /dev/full` replaced the device node. Each now ends
in one line and exit status 2, and nothing is written but the target.
"""

from __future__ import annotations

import os
import stat
from pathlib import Path

import pytest

from tests.hostile.conftest import diagbt, one_line

# each case starts a second process: run by `make test`, not `make check`
pytestmark = pytest.mark.slow

TREE = "{type: action, name: say, args: {text: hi}}\n"


@pytest.fixture
def fifo(tmp_path: Path) -> Path:
    path = tmp_path / "t.yaml"
    os.mkfifo(path)
    return path


@pytest.mark.budget(120)
@pytest.mark.parametrize("command", [["export"], ["run"], ["replay"], ["say", "--file"],
                                     ["skills", "import"]])
def test_a_pipe_on_the_command_line_is_refused_not_waited_on(fifo: Path,
                                                             command: list[str]) -> None:
    line = one_line(diagbt(*command, str(fifo), timeout=100))
    assert line == f"diagbt: {fifo}: is not a regular file (a pipe, socket or device)"


@pytest.mark.budget(60)
def test_dev_zero_and_a_yaml_link_to_it_are_refused(tmp_path: Path) -> None:
    link = tmp_path / "zero.yaml"
    link.symlink_to("/dev/zero")
    for path in ("/dev/zero", str(link)):
        assert one_line(diagbt("export", path, timeout=50)).endswith(
            "is not a regular file (a pipe, socket or device)")


@pytest.mark.budget(60)
def test_out_onto_a_pipe_or_a_link_to_a_device_is_refused_and_left_alone(
        tmp_path: Path, fifo: Path) -> None:
    tree = tmp_path / "tree.yaml"
    tree.write_text(TREE, encoding="utf-8")
    full = tmp_path / "full"
    full.symlink_to("/dev/full")
    for target in (fifo, full):
        line = one_line(diagbt("export", str(tree), "--out", str(target), timeout=50))
        assert line.startswith(f"diagbt: {target}: cannot write: ") and "regular file" in line
    assert stat.S_ISFIFO(fifo.lstat().st_mode) and full.is_symlink()
    assert stat.S_ISCHR(os.stat("/dev/full").st_mode)
    assert sorted(p.name for p in tmp_path.iterdir()) == ["full", "t.yaml", "tree.yaml"]


@pytest.mark.budget(60)
def test_a_size_cap_is_said_and_a_flag_raises_it(tmp_path: Path) -> None:
    tree = tmp_path / "tree.yaml"
    tree.write_text(TREE + "#" * (2 * 1024 * 1024), encoding="utf-8")
    line = one_line(diagbt("--max-file-mb", "1", "export", str(tree), timeout=50))
    assert "is larger than 1 MB, the most diagbt reads (raise it with --max-file-mb" in line
    done = diagbt("--max-file-mb", "3", "export", str(tree), timeout=50)
    assert done.returncode == 0 and "name: say" in done.stdout


@pytest.mark.budget(60)
@pytest.mark.parametrize(("text", "message"), [
    ("type: timeout\nseconds: .nan\nchildren: [" + TREE.strip() + "]\n",
     ":2: '.nan' is not a finite number"),
    ("type: timeout\nseconds: .inf\nchildren: [" + TREE.strip() + "]\n",
     ":2: '.inf' is not a finite number"),
    ("type: action\nname: [go_to]\n", ":1: tree: name must be text, got a list"),
    ("a: &a [x, x]\nb: [*a, *a]\n", ":2: YAML aliases are not allowed (*a)"),
], ids=["nan", "inf", "list-name", "alias"])
def test_a_bad_tree_file_is_one_line_for_export_and_run(tmp_path: Path, text: str,
                                                         message: str) -> None:
    tree = tmp_path / "t.yaml"
    tree.write_text(text, encoding="utf-8")
    for command in ("export", "run"):
        assert one_line(diagbt(command, str(tree), "-f", "btcpp", timeout=50)
                        if command == "export" else diagbt(command, str(tree), timeout=50)
                        ).endswith(message)


@pytest.mark.budget(60)
def test_ten_thousand_nested_sequences_in_xml_are_one_line_for_skills_import(
        tmp_path: Path) -> None:
    xml = tmp_path / "deep.xml"
    xml.write_text('<root BTCPP_format="4"><BehaviorTree ID="deep">' + "<Sequence>" * 10_000
                   + '<Action ID="say" text="hi"/>' + "</Sequence>" * 10_000
                   + "</BehaviorTree></root>", encoding="utf-8")
    line = one_line(diagbt("skills", "import", str(xml), timeout=50,
                           env={"DIAGBT_SKILLS": str(tmp_path / "memory")}))
    assert line.endswith("nested too deeply (more than 100 levels)")


@pytest.mark.budget(60)
def test_import_diagbt_refuses_a_pipe_and_names_the_loader_would_reject(tmp_path: Path) -> None:
    folder = tmp_path / "memory"
    (folder / "actions").mkdir(parents=True)
    good = '<action name="{n}"><explanation>x</explanation></action>'
    (folder / "actions" / "pick.xml").write_text(good.format(n="pick"), encoding="utf-8")
    os.mkfifo(folder / "actions" / "stuck.xml")
    line = one_line(diagbt("skills", "import-diagbt", str(folder), "--out",
                           str(tmp_path / "pack"), timeout=50))
    assert line.endswith("stuck.xml: is not a regular file (a pipe, socket or device)")
    (folder / "actions" / "stuck.xml").unlink()
    for bad in ("two words", "semi;colon", "x" * 250):
        path = folder / "actions" / f"{bad}.xml"
        path.write_text(good.format(n=bad), encoding="utf-8")
        line = one_line(diagbt("skills", "import-diagbt", str(folder), "--out",
                               str(tmp_path / "pack"), timeout=50))
        assert "cannot be a skill name" in line and str(folder / "actions") in line
        path.unlink()
    assert not (tmp_path / "pack").exists()
