"""A shared transcript's skills come only from what it carries or from `--skills`.

`learned_at_start: ["../../../some/where/pwned"]` created `some/where/pwned.yaml`;
an absolute `skills:` folder was copied wholesale, following links; a recorded
session replayed in an empty folder went green while replaying something else.
"""

from __future__ import annotations

import os
from pathlib import Path

import pytest

from diagbt_tui.dialogue.replay import missing_skill, seed_memory
from diagbt_tui.dialogue.transcript import parse_transcript
from diagbt_tui.errors import FileFormatError
from diagbt_tui.memory.store import SkillStore
from tests.hostile.conftest import diagbt, one_line

# each case starts a second process: run by `make test`, not `make check`
pytestmark = pytest.mark.slow

SKILL = "name: {n}\nkind: skill\ntree: {{type: action, name: say, args: {{text: hi}}}}\n"


def _transcript(tmp_path: Path, head: str) -> tuple[Path, str]:
    path = tmp_path / "shared" / "t.yaml"
    path.parent.mkdir(parents=True, exist_ok=True)
    text = f"diagbt_transcript: 1\n{head}turns:\n  - user: hello\n"
    path.write_text(text, encoding="utf-8")
    return path, text


def _files_under(root: Path) -> set[str]:
    return {str(p.relative_to(root)) for p in root.rglob("*")}


@pytest.mark.parametrize("name", ["../../../some/where/pwned", "/tmp/pwned", "a/b", "x\n",
                                  ".hidden", ""])
def test_a_learned_at_start_name_that_is_a_path_is_refused_at_its_line(
        tmp_path: Path, name: str) -> None:
    path, text = _transcript(tmp_path, f"skills: mem\nlearned_at_start: [{name!r}]\n")
    with pytest.raises(FileFormatError) as caught:
        parse_transcript(text, path)
    assert "learned_at_start must be a list of skill names" in caught.value.message
    assert caught.value.line == 3


@pytest.mark.parametrize("folder", ["/etc", "../elsewhere", "mem/../../x", "~"])
def test_a_skills_folder_that_is_a_path_is_refused(tmp_path: Path, folder: str) -> None:
    path, text = _transcript(tmp_path, f"skills: {folder!r}\n")
    transcript = parse_transcript(text, path)
    before = _files_under(tmp_path)
    with pytest.raises(FileFormatError, match="must be 'shipped' or the name of a folder"):
        seed_memory(transcript, str(tmp_path / "tmp"), path)
    assert _files_under(tmp_path) == before


def test_a_skills_folder_that_is_a_link_or_a_loop_is_refused(tmp_path: Path) -> None:
    path, text = _transcript(tmp_path, "skills: mem\n")
    (path.parent / "mem").symlink_to("/etc")
    with pytest.raises(FileFormatError, match="is not a folder beside the transcript"):
        seed_memory(parse_transcript(text, path), str(tmp_path), path)
    (path.parent / "mem").unlink()
    (path.parent / "mem").symlink_to(path.parent / "mem")  # a loop
    (tmp_path / "t2").mkdir()
    with pytest.raises(FileFormatError, match="is not a folder beside the transcript"):
        seed_memory(parse_transcript(text, path), str(tmp_path / "t2"), path)


def test_only_regular_skill_files_the_transcript_names_are_copied(tmp_path: Path) -> None:
    path, text = _transcript(tmp_path, "skills: mem\nlearned_at_start: [find]\n")
    mem = path.parent / "mem"
    mem.mkdir()
    (mem / "find.yaml").write_text(SKILL.format(n="find"), encoding="utf-8")
    (mem / "later.yaml").write_text(SKILL.format(n="later"), encoding="utf-8")
    (mem / "secret.yaml").symlink_to("/etc/passwd")
    os.mkfifo(mem / "pipe.yaml")
    (tmp_path / "run").mkdir()
    target = seed_memory(parse_transcript(text, path), str(tmp_path / "run"), path)
    assert sorted(p.name for p in target.iterdir()) == ["find.yaml"]


def test_a_transcript_that_embeds_its_skills_brings_them(tmp_path: Path) -> None:
    head = ("learned_at_start: [find]\nskills_at_start:\n  find: {name: find, kind: skill, "
            "tree: {type: action, name: say, args: {text: hi}}}\n")
    path, text = _transcript(tmp_path, head)
    transcript = parse_transcript(text, path)
    target = seed_memory(transcript, str(tmp_path), path)
    store = SkillStore(user_dir=target)
    assert missing_skill(transcript, store) == ""
    assert store.get("find") is not None


def test_a_missing_or_different_skill_is_named_not_replayed_around(tmp_path: Path) -> None:
    head = ("learned_at_start: [find]\nskills_at_start:\n  find: {name: find, kind: skill, "
            "tree: {type: action, name: say, args: {text: hi}}}\n")
    path, text = _transcript(tmp_path, head)
    transcript = parse_transcript(text, path)
    empty = SkillStore(user_dir=tmp_path / "empty")
    assert missing_skill(transcript, empty) == (
        "the transcript starts with skill 'find', which is not in the memory")
    other = tmp_path / "other"
    other.mkdir()
    (other / "find.yaml").write_text(SKILL.format(n="find").replace("hi", "bye"),
                                     encoding="utf-8")
    assert "is not the one the transcript started with" in missing_skill(
        transcript, SkillStore(user_dir=other))


#: Headless with --check, and in the app with --tui (refused before the app starts).
MODES = ["--check", "--tui"]


@pytest.mark.budget(180)
@pytest.mark.parametrize("mode", MODES)
def test_replay_refuses_a_skill_missing_from_the_folder_in_one_line(
        tmp_path: Path, mode: str) -> None:
    path, _ = _transcript(tmp_path, "learned_at_start: [find]\n")
    line = one_line(diagbt("replay", str(path), mode, "--skills",
                           str(tmp_path / "empty"), timeout=170))
    assert line == (f"diagbt: {path}: the transcript starts with skill 'find', which is not "
                    "in the memory")


@pytest.mark.budget(180)
@pytest.mark.parametrize("mode", MODES)
def test_replay_refuses_a_world_that_changed(tmp_path: Path, mode: str) -> None:
    path, _ = _transcript(tmp_path, f"world_sha256: {'ab' * 32}\n")
    line = one_line(diagbt("replay", str(path), mode, timeout=170))
    assert line.endswith("the world file of 'apartment' is not the one the transcript was "
                         "recorded in (its content changed)")
