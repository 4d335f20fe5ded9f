"""Files no reader may trust: pipes, devices, huge, binary, alias bombs, deep, odd numbers.

Each goes through `diagbt_tui.loading`, the one path every reader uses, and is refused
with one FileFormatError naming the path (and the line, where there is one), fast.
"""

from __future__ import annotations

import os
from pathlib import Path

import pytest

from diagbt_tui.bt.files import load_tree
from diagbt_tui.errors import FileFormatError
from diagbt_tui.loading import Limits, load_yaml, parse_json, parse_xml, read_text
from tests.files import write_file

ALIAS_BOMB = "a: &a [x, x, x, x, x, x, x, x, x]\n" + "".join(
    f"{chr(98 + i)}: &{chr(98 + i)} [{', '.join([f'*{chr(97 + i)}'] * 9)}]\n" for i in range(9))


def _refused(path: Path) -> FileFormatError:
    with pytest.raises(FileFormatError) as caught:
        load_yaml(path)
    assert str(caught.value).startswith(str(path)), str(caught.value)
    return caught.value


def test_a_pipe_is_refused_before_a_byte_is_read(tmp_path: Path) -> None:
    fifo = tmp_path / "tree.yaml"
    os.mkfifo(fifo)
    assert "is not a regular file" in _refused(fifo).message


@pytest.mark.parametrize("device", ["/dev/zero", "/dev/null", "/dev/urandom"])
def test_a_device_and_a_link_to_one_are_refused(tmp_path: Path, device: str) -> None:
    link = tmp_path / "skill.yaml"
    link.symlink_to(device)
    assert "is not a regular file" in _refused(Path(device)).message
    assert "is not a regular file" in _refused(link).message


def test_a_file_over_the_size_cap_is_refused_unread_and_the_cap_can_be_raised(
        tmp_path: Path, monkeypatch: pytest.MonkeyPatch) -> None:
    big = tmp_path / "skills.yaml"
    with big.open("wb") as fh:  # 50 MB, sparse: the size is all that is read
        fh.truncate(50 * 1024 * 1024)
    assert "is larger than 8 MB" in _refused(big).message
    small = write_file(tmp_path, "t.yaml", "type: action\nname: go_to\n" + "#" * 2_000_000)
    monkeypatch.setenv("DIAGBT_MAX_FILE_MB", "1")
    assert "is larger than 1 MB" in _refused(small).message
    monkeypatch.setenv("DIAGBT_MAX_FILE_MB", "3")
    assert load_yaml(small).data == {"type": "action", "name": "go_to"}


@pytest.mark.parametrize(("content", "message", "line"), [
    (b"type: action\nname: caf\xe9\n", "is not UTF-8 text (byte 22)", 2),
    (b"\x89PNG\r\n\x1a\n\x00\x00", "is a binary file", 3),
    (b"\xff\xfe\x00t\x00y", "is a binary file", 1),
])
def test_text_that_is_not_utf8_is_named_with_its_line(tmp_path: Path, content: bytes,
                                                      message: str, line: int) -> None:
    err = _refused(write_file(tmp_path, "t.yaml", content))
    assert message in err.message and err.line == line


def test_an_alias_bomb_is_refused_at_its_first_alias(tmp_path: Path) -> None:
    assert len(ALIAS_BOMB) < 1000
    err = _refused(write_file(tmp_path, "bomb.yaml", ALIAS_BOMB))
    assert err.message == "YAML aliases are not allowed (*a)" and err.line == 2


def test_an_alias_to_itself_is_refused(tmp_path: Path) -> None:
    err = _refused(write_file(tmp_path, "t.yaml", "type: sequence\nchildren: &c [*c]\n"))
    assert err.message == "YAML aliases are not allowed (*c)"


@pytest.mark.parametrize("text", ["[" * 20_000 + "]" * 20_000,
                                  "a:\n" + "".join("  " * i + f"k{i}:\n" for i in range(1, 400)),
                                  "- " * 5000 + "x\n"], ids=["flow", "block", "dashes"])
def test_nesting_deeper_than_the_limit_is_refused_without_recursing(tmp_path: Path,
                                                                    text: str) -> None:
    err = _refused(write_file(tmp_path, "deep.yaml", text))
    assert "nest" in err.message and err.line is not None  # libyaml's or ours


@pytest.mark.parametrize(("text", "message", "line"), [
    ("type: action\nname: a\nname: b\n", "'name' is given twice", 3),
    ("x: 1\ny:\n  seconds: .nan\n", "'.nan' is not a finite number", 3),
    ("seconds: -.inf\n", "'-.inf' is not a finite number", 1),
    ("seconds: 1.0e+400\n", "'1.0e+400' is not a finite number", 1),
    ("times: " + "9" * 400 + "\n", "is too large a number (more than 20 digits)", 1),
    ("a: 1\n---\na: 2\n", "expected one YAML document", 2),
], ids=["duplicate", "nan", "inf", "overflow", "digits", "two-documents"])
def test_duplicate_keys_non_finite_and_huge_numbers_are_refused_at_their_line(
        tmp_path: Path, text: str, message: str, line: int) -> None:
    err = _refused(write_file(tmp_path, "t.yaml", text))
    assert message in err.message and err.line == line, str(err)


@pytest.mark.parametrize(("text", "message"), [
    ('{"seconds": NaN}', "NaN is not a finite number"),
    ('{"seconds": Infinity}', "Infinity is not a finite number"),
    ('{"seconds": 1e400}', "1e400 is not a finite number"),
    ('{"a": 1,\n "a": 2}', "'a' is given twice"),
    ("[" * 5000 + "]" * 5000, "nested too deeply"),
], ids=["nan", "infinity", "overflow", "duplicate", "deep"])
def test_json_keeps_the_same_rules(text: str, message: str) -> None:
    with pytest.raises(FileFormatError, match=message):
        parse_json(text, "t.json")


def test_xml_entities_and_depth_are_refused() -> None:
    laughs = ('<?xml version="1.0"?><!DOCTYPE r [<!ENTITY a "aaaaaaaaaa">'
              '<!ENTITY b "&a;&a;&a;&a;&a;&a;&a;&a;&a;&a;">]><root>&b;</root>')
    with pytest.raises(FileFormatError, match="entity declarations are not allowed"):
        parse_xml(laughs, "t.xml")
    deep = "<root>" + "<Sequence>" * 10_000 + "</Sequence>" * 10_000 + "</root>"
    with pytest.raises(FileFormatError, match="nested too deeply"):
        parse_xml(deep, "t.xml")


@pytest.mark.slow
@pytest.mark.budget(90)
def test_a_tree_of_100000_nodes_is_refused_at_once(tmp_path: Path) -> None:
    leaves = "".join("  - {type: action, name: say, args: {text: hi}}\n" for _ in range(100_000))
    path = write_file(tmp_path, "big.yaml", "type: sequence\nchildren:\n" + leaves)
    with pytest.raises(FileFormatError, match="holds more than 200,000 values"):
        load_tree(path)


def test_the_limits_say_what_they_are() -> None:
    limits = Limits.current()
    assert (limits.max_bytes, limits.max_depth, limits.max_digits, limits.max_values) == (
        8 * 1024 * 1024, 100, 20, 200_000)


def test_a_directory_is_one_line(tmp_path: Path) -> None:
    with pytest.raises(FileFormatError, match="is a directory"):
        read_text(tmp_path)
