"""Every transcript in tests/transcripts/ replays green with `diagbt replay --check`.

The Fig. 6 story is two transcripts sharing one memory folder; the second half runs in a
new process, as a user coming back the next day would.
"""

from __future__ import annotations

import os
import shutil
import subprocess
import sys
from pathlib import Path

import pytest

from diagbt_tui.cli import main

TRANSCRIPTS = Path(__file__).resolve().parents[1] / "transcripts"
ALONE = sorted(p for p in TRANSCRIPTS.glob("*.yaml") if not p.name.startswith("fig6_"))


@pytest.mark.parametrize("path", ALONE, ids=lambda p: p.stem)
def test_the_transcript_replays_green(path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    code = main(["replay", str(path), "--check"])  # learned skills go to a temporary memory
    out = capsys.readouterr().out
    assert code == 0, out
    assert "all expectations hold" in out


def test_a_corrupt_skill_file_is_reported_and_left_byte_identical(
        tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    memory = tmp_path / "skills"
    shutil.copytree(TRANSCRIPTS / "memory_corrupt", memory)
    broken = memory / "tidy_up.yaml"
    before = broken.read_bytes()
    code = main(["replay", str(TRANSCRIPTS / "corrupt_memory.yaml"), "--check",
                 "--skills", str(memory)])
    out = capsys.readouterr().out
    assert code == 0, out
    assert f"{broken}:" in out  # reported with its path and line
    assert (memory / "dance.yaml").is_file()  # the memory still learns
    assert broken.read_bytes() == before


@pytest.mark.slow
def test_a_skill_taught_in_one_replay_is_used_by_a_new_process(
        tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    memory = tmp_path / "skills"
    code = main(["replay", str(TRANSCRIPTS / "fig6_part1.yaml"), "--check",
                 "--skills", str(memory)])
    assert code == 0, capsys.readouterr().out
    assert (memory / "find.yaml").is_file()
    env = {**os.environ, "HF_HUB_OFFLINE": "1", "TRANSFORMERS_OFFLINE": "1"}
    second = subprocess.run(
        [sys.executable, "-m", "diagbt_tui", "replay", str(TRANSCRIPTS / "fig6_part2.yaml"),
         "--check", "--skills", str(memory)],
        capture_output=True, text=True, env=env, timeout=300,
    )
    assert second.returncode == 0, second.stdout + second.stderr
    assert "find the keys" in second.stdout


def test_the_second_half_alone_fails_without_the_learned_skill(
        tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    code = main(["replay", str(TRANSCRIPTS / "fig6_part2.yaml"), "--check",
                 "--skills", str(tmp_path / "empty")])
    assert code == 1
    assert "skill 'find' is not in the memory" in capsys.readouterr().out
