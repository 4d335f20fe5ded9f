"""Skill files and the skill memory: bombs, backtracking patterns, odd names, leftovers."""

from __future__ import annotations

import time
from pathlib import Path

import pytest

from diagbt_tui.memory.patterns import SEARCH_SECONDS, SkillPattern, pattern_problem
from diagbt_tui.memory.skillfile import read_skill_file
from diagbt_tui.memory.store import SkillStore

TREE = "tree: {type: action, name: say, args: {text: hi}}\n"


def _store(tmp_path: Path, files: dict[str, str]) -> SkillStore:
    memory = tmp_path / "memory"
    memory.mkdir(exist_ok=True)
    for name, text in files.items():
        (memory / name).write_text(text, encoding="utf-8")
    return SkillStore(user_dir=memory)


def test_an_alias_bomb_in_a_skill_file_is_skipped_with_its_line(tmp_path: Path) -> None:
    bomb = "name: boom\nkind: skill\n" + TREE + "provenance:\n  a: &a [x, x, x, x, x, x, x, x]\n" \
        + "".join(f"  {chr(98 + i)}: &{chr(98 + i)} [{', '.join([f'*{chr(97 + i)}'] * 8)}]\n"
                  for i in range(9))
    assert len(bomb) < 900
    store = _store(tmp_path, {"boom.yaml": bomb})
    (problem,) = store.problems
    assert str(problem) == f"{tmp_path / 'memory' / 'boom.yaml'}:6: YAML aliases are not " \
        "allowed (*a)"


def test_a_50_mb_skill_file_is_refused_by_the_size_cap(tmp_path: Path) -> None:
    memory = tmp_path / "memory"
    memory.mkdir()
    with (memory / "huge.yaml").open("wb") as fh:
        fh.truncate(50 * 1024 * 1024)
    started = time.perf_counter()
    (problem,) = SkillStore(user_dir=memory).problems
    assert "is larger than 8 MB" in str(problem) and time.perf_counter() - started < 5


@pytest.mark.parametrize(("pattern", "message"), [
    ("(unclosed", "is not a valid regular expression"),
    ("^(a|aa)+$", "backtracks for too long"),
    ("(x+x+)+y", "backtracks for too long"),
])
def test_a_broken_or_backtracking_pattern_is_reported_with_its_line(
        tmp_path: Path, pattern: str, message: str) -> None:
    path = tmp_path / "p.yaml"
    path.write_text(f"name: p\nkind: skill\n{TREE}patterns:\n  - {pattern!r}\n",
                    encoding="utf-8")
    (problem,) = read_skill_file(path).problems
    assert message in problem.message and problem.line == 4, str(problem)


def test_a_pattern_search_is_bounded_whatever_the_text() -> None:
    slow = SkillPattern.compile("^(a|aa)+$")
    started = time.perf_counter()
    assert slow.search("a" * 60 + "b") is None
    assert time.perf_counter() - started < 40 * SEARCH_SECONDS + 1
    assert slow.off and slow.search("aa") is None  # switched off after timing out
    assert pattern_problem("^(a+)+$") == ""  # the regex engine does not backtrack on it


@pytest.mark.parametrize("name", ["find\n", "two words", "semi;colon", "x" * 250])
def test_a_skill_name_the_memory_cannot_hold_is_refused(tmp_path: Path, name: str) -> None:
    path = tmp_path / "n.yaml"
    path.write_text(f"name: {name!r}\nkind: skill\n{TREE}", encoding="utf-8")
    (problem,) = read_skill_file(path).problems
    assert "name" in problem.message and problem.line == 1


def test_the_store_sweeps_its_own_stale_temporary_files_at_start_up(tmp_path: Path) -> None:
    store = _store(tmp_path, {"find.yaml": f"name: find\nkind: skill\n{TREE}"})
    memory = store.user_dir
    stale = [memory / ".find.yaml.k2j1x9.tmp", memory / ".tidy.yaml.abcd.tmp"]
    for path in stale:
        path.write_text("half a skill", encoding="utf-8")
    other = memory / "notes.tmp"
    other.write_text("not ours", encoding="utf-8")
    again = SkillStore(user_dir=memory)
    assert not any(p.exists() for p in stale) and other.exists()
    assert again.get("find") is not None and not again.problems
